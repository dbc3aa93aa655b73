#pragma once
// Configuration of the noisy joint position sensor (plain data, read from the scenario).

#include <cstdint>
#include <vector>

namespace tss::sensor {

struct SensorSettings {
  std::vector<double> noise_std;     // per joint: standard deviation of the Gaussian noise [rad], >= 0
  std::vector<double> quantisation;  // per joint: encoder resolution [rad], 0 = none
  std::uint64_t seed = 0;            // seeds the std::mt19937_64 noise generator
  // Faults, drawn from a generator of their own so the noise sequence does not change:
  double outlier_probability = 0;  // per joint and sample: the reading is off by +/- outlier_size
  double outlier_size = 0;         // [rad], >= 0
  double dropout_probability = 0;  // per joint and sample: no reading (NaN)
};

}  // namespace tss::sensor
