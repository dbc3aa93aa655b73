#include "simulation/trajectory_scaling.hpp"

#include <utility>
#include <vector>

#include "io/input_error.hpp"
#include "scaling/trajectory_scaling_system.hpp"
#include "simulation/controller_dynamics.hpp"

namespace tss::simulation {

std::unique_ptr<scaling::ProfileScalingSystem> make_profile_scaling(const scenario::ManipulatorScenario& s,
                                                                    const FeedbackShare& share) {
  simulation::ControllerDynamics dynamics(*s.model, s.controller);
  scaling::FeedbackReserve reserve = feedback_reserve(*s.path, dynamics, share);
  // The TSS's own copy of the schedule, checked when the scenario was read.
  return std::make_unique<scaling::ProfileScalingSystem>(s.path, dynamics, s.limits, std::move(reserve),
                                                         s.header.sample_time, s.scaling_settings);
}

namespace {

std::unique_ptr<path::ParameterSource> make_reactive_scaling(const scenario::ManipulatorScenario& s) {
  const Eigen::Index n = s.dof();
  return std::make_unique<scaling::TrajectoryScalingSystem>(
      s.path, std::make_unique<simulation::ControllerDynamics>(*s.model, s.controller),
      Eigen::Map<const Eigen::VectorXd>(s.controller.kp.data(), n),
      Eigen::Map<const Eigen::VectorXd>(s.controller.kd.data(), n), s.limits, s.header.sample_time,
      s.scaling_settings);
}

}  // namespace

std::unique_ptr<path::ParameterSource> make_trajectory_scaling(const scenario::ManipulatorScenario& s) {
  // The reactive method does not use the share: it is measured for the profile method only.
  if (s.scaling_settings.method == scaling::ScalingMethod::profile) {
    return make_profile_scaling(s, measure_feedback_share(s));
  }
  return make_reactive_scaling(s);
}

std::unique_ptr<path::ParameterSource> make_trajectory_scaling(const scenario::ManipulatorScenario& s,
                                                               const FeedbackShare& share) {
  if (s.scaling_settings.method == scaling::ScalingMethod::profile) return make_profile_scaling(s, share);
  return make_reactive_scaling(s);
}

}  // namespace tss::simulation
