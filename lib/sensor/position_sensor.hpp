#pragma once
// Noisy joint position sensor: q_meas = quantise(q + n), n ~ N(0, sigma_i^2) independent per
// joint and sample; quantise rounds to the nearest multiple of the encoder resolution when one is
// set. The noise comes from std::mt19937_64 through a Box-Muller transform written here, so a
// seed gives the same measurements bit for bit on every platform.

#include <cstdint>
#include <random>

#include <Eigen/Core>

#include "sensor/sensor_settings.hpp"

namespace tss::sensor {

// Standard normal samples from std::mt19937_64 (Box-Muller, pairs cached).
class GaussianSource {
 public:
  explicit GaussianSource(std::uint64_t seed) : engine_(seed) {}
  double next();

 private:
  double uniform_open();  // in (0, 1)
  std::mt19937_64 engine_;
  double cached_ = 0;
  bool has_cached_ = false;
};

class PositionSensor {
 public:
  // noise_std and quantisation must have the same size, entries >= 0 (std::invalid_argument).
  explicit PositionSensor(const SensorSettings& settings);

  Eigen::Index dof() const { return noise_std_.size(); }
  // measured = the sensor reading of the true positions q; NaN where a reading dropped out.
  // Allocates nothing.
  void measure(const Eigen::VectorXd& q, Eigen::VectorXd& measured);

 private:
  Eigen::VectorXd noise_std_, quantisation_;
  GaussianSource noise_;
  double outlier_probability_, outlier_size_, dropout_probability_;
  std::mt19937_64 faults_;
};

}  // namespace tss::sensor
