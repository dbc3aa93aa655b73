#include "simulation/trajectory_scaling.hpp"

#include <vector>

#include "io/input_error.hpp"
#include "scaling/profile_scaling_system.hpp"
#include "scaling/trajectory_scaling_system.hpp"
#include "simulation/controller_dynamics.hpp"
#include "simulation/feedback_share.hpp"

namespace tss::simulation {

scaling::JointLimits to_scaling_limits(const scenario::JointLimits& in) {
  const auto n = static_cast<Eigen::Index>(in.velocity.size());
  scaling::JointLimits out;
  const auto split = [n](const scenario::JointLimits::Intervals& intervals, Eigen::VectorXd& lo, Eigen::VectorXd& hi) {
    lo.resize(n);
    hi.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) std::tie(lo[i], hi[i]) = intervals[static_cast<std::size_t>(i)];
  };
  split(in.velocity, out.velocity_min, out.velocity_max);
  split(in.acceleration, out.acceleration_min, out.acceleration_max);
  split(in.jerk, out.jerk_min, out.jerk_max);
  split(in.torque, out.torque_min, out.torque_max);
  split(in.torque_rate, out.torque_rate_min, out.torque_rate_max);
  scaling::validate(out, n);
  return out;
}

std::unique_ptr<path::ParameterSource> make_trajectory_scaling(const scenario::ManipulatorScenario& s) {
  // The schedule as vectors, converted once: the control loop must not allocate.
  scaling::LimitSchedule limits;
  try {
    for (const auto& row : s.limits.rows()) limits.add(row.t, to_scaling_limits(row.value));
  } catch (const std::invalid_argument& error) {
    throw io::InputError({s.file.string(), 0, 0}, "limits", error.what());
  }
  if (s.scaling_settings.method == scaling::ScalingMethod::profile) {
    // The feedback's share at rest, with a fifth more for the longer run (its largest value over
    // 2000 samples is about 3.5 standard deviations).
    const FeedbackShare share = measure_feedback_share(s);
    scaling::FeedbackReserve reserve{1.2 * share.torque, 1.2 * share.torque_rate};
    simulation::ControllerDynamics dynamics(*s.model, s.controller);
    return std::make_unique<scaling::ProfileScalingSystem>(s.path, dynamics, std::move(limits), std::move(reserve),
                                                           s.header.sample_time, s.scaling_settings);
  }
  const Eigen::Index n = s.dof();
  return std::make_unique<scaling::TrajectoryScalingSystem>(
      s.path, std::make_unique<simulation::ControllerDynamics>(*s.model, s.controller),
      Eigen::Map<const Eigen::VectorXd>(s.controller.kp.data(), n),
      Eigen::Map<const Eigen::VectorXd>(s.controller.kd.data(), n), std::move(limits), s.header.sample_time,
      s.scaling_settings);
}

}  // namespace tss::simulation
