#pragma once
// Configuration of the external torque disturbance on the plant (plain data, read from the
// scenario's optional `disturbance` key, docs/contracts.md#kind-manipulator). The controller and
// the TSS do not know it: it acts on the simulated arm only.

#include <cstdint>
#include <optional>
#include <vector>

namespace tss::scenario {

// From t on, torque [N m] is added on one joint (steps add up; a pulse is two steps).
struct TorqueStep {
  double t = 0;      // [s], >= 0
  long joint = 0;    // 0-based joint index
  double torque = 0;  // [N m]
};

// Band-limited Gaussian noise per joint: white noise through a first-order low-pass of
// bandwidth [Hz], stationary standard deviation std [N m], one value per control period.
struct TorqueNoise {
  std::uint64_t seed = 0;
  std::vector<double> std;  // per joint, >= 0
  double bandwidth = 0;     // [Hz], > 0
};

struct DisturbanceSettings {
  std::vector<TorqueStep> steps;
  std::optional<TorqueNoise> noise;

  bool empty() const { return steps.empty() && !noise; }
};

}  // namespace tss::scenario
