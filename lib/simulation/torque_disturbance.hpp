#pragma once
// The external torque disturbance of a scenario (scenario/disturbance_settings.hpp), sampled once per
// control period and held over it like the commanded torque. The noise is a first-order
// Gauss-Markov process discretised exactly at the control period T:
//   d_k = a d_{k-1} + sqrt(1 - a^2) sigma n_k,  a = exp(-2 pi bandwidth T),  d_0 = sigma n_0,
// so its standard deviation is sigma at every sample; n_k comes from GaussianSource (the
// sensor's portable generator), one draw per joint and sample in joint order.

#include <Eigen/Core>

#include "scenario/disturbance_settings.hpp"
#include "sensor/position_sensor.hpp"

namespace tss::simulation {

class TorqueDisturbance {
 public:
  TorqueDisturbance(const scenario::DisturbanceSettings& settings, Eigen::Index dof, double sample_time);

  // The disturbance torque [N m] over [t_k, t_k + T) of sample k (k = 0, 1, ... in order).
  // Allocates nothing.
  void sample(long k, double t, Eigen::VectorXd& out);

 private:
  scenario::DisturbanceSettings settings_;
  Eigen::VectorXd noise_std_, noise_state_;
  double decay_ = 0, drive_ = 0;
  sensor::GaussianSource normal_;
};

}  // namespace tss::simulation
