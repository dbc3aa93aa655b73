#include "simulation/torque_disturbance.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tss::simulation {

TorqueDisturbance::TorqueDisturbance(const scenario::DisturbanceSettings& settings, Eigen::Index dof, double sample_time)
    : settings_(settings),
      noise_std_(Eigen::VectorXd::Zero(dof)),
      noise_state_(Eigen::VectorXd::Zero(dof)),
      normal_(settings.noise ? settings.noise->seed : 0) {
  for (const scenario::TorqueStep& step : settings_.steps) {
    if (step.joint < 0 || step.joint >= dof) throw std::invalid_argument("disturbance: step on a joint the arm lacks");
  }
  if (settings_.noise) {
    if (static_cast<Eigen::Index>(settings_.noise->std.size()) != dof || !(settings_.noise->bandwidth > 0)) {
      throw std::invalid_argument("disturbance: noise needs one std per joint and a positive bandwidth");
    }
    noise_std_ = Eigen::Map<const Eigen::VectorXd>(settings_.noise->std.data(), dof);
    decay_ = std::exp(-2 * std::numbers::pi * settings_.noise->bandwidth * sample_time);
    drive_ = std::sqrt(1 - decay_ * decay_);
  }
}

void TorqueDisturbance::sample(long k, double t, Eigen::VectorXd& out) {
  out.setZero();
  for (const scenario::TorqueStep& step : settings_.steps) {
    if (step.t <= t + 1e-12) out[step.joint] += step.torque;
  }
  if (!settings_.noise) return;
  for (Eigen::Index i = 0; i < out.size(); ++i) {
    const double n = normal_.next();
    // The first sample starts in the stationary distribution, so the std holds from t = 0.
    noise_state_[i] = k == 0 ? noise_std_[i] * n : decay_ * noise_state_[i] + drive_ * noise_std_[i] * n;
    out[i] += noise_state_[i];
  }
}

}  // namespace tss::simulation
