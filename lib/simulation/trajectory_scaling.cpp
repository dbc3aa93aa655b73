#include "simulation/trajectory_scaling.hpp"

#include <array>
#include <functional>
#include <future>
#include <utility>

#include "io/input_error.hpp"
#include "scaling/trajectory_scaling_system.hpp"
#include "simulation/controller_dynamics.hpp"

namespace tss::simulation {

namespace {

// The profile TSS with the reserve made on a second thread (`reserve`, e.g. after measuring the
// share there) meanwhile the table along the path is made on both cores: the controller's model
// here and a copy of its own on a third thread, each taking the next block of nodes when it is
// free (docs/tss.md#start-up-cost).
std::unique_ptr<scaling::ProfileScalingSystem> profile_scaling(
    const scenario::ManipulatorScenario& s, const std::function<scaling::FeedbackReserve()>& reserve) {
  std::future<scaling::FeedbackReserve> held_back = std::async(std::launch::async, reserve);
  ControllerDynamics dynamics(*s.model, s.controller), second(*s.model, s.controller);
  const std::array<scaling::DynamicsModel*, 2> models{&dynamics, &second};
  scaling::PathDynamicsTable table(*s.path, models, s.scaling_settings.profile_intervals);
  // The TSS's own copy of the schedule, checked when the scenario was read.
  return std::make_unique<scaling::ProfileScalingSystem>(s.path, std::move(table), dynamics, s.limits,
                                                         held_back.get(), s.header.sample_time, s.scaling_settings);
}

std::unique_ptr<path::ParameterSource> make_reactive_scaling(const scenario::ManipulatorScenario& s) {
  const Eigen::Index n = s.dof();
  return std::make_unique<scaling::TrajectoryScalingSystem>(
      s.path, std::make_unique<simulation::ControllerDynamics>(*s.model, s.controller),
      Eigen::Map<const Eigen::VectorXd>(s.controller.kp.data(), n),
      Eigen::Map<const Eigen::VectorXd>(s.controller.kd.data(), n), s.limits, s.header.sample_time,
      s.scaling_settings);
}

}  // namespace

std::unique_ptr<scaling::ProfileScalingSystem> make_profile_scaling(const scenario::ManipulatorScenario& s,
                                                                    const FeedbackShare& share) {
  return profile_scaling(s, [&] { return feedback_reserve(s, share); });
}

std::unique_ptr<path::ParameterSource> make_trajectory_scaling(const scenario::ManipulatorScenario& s) {
  // The reactive method does not use the share: it is measured for the profile method only (its
  // own model and filters, so on the reserve's thread).
  if (s.scaling_settings.method == scaling::ScalingMethod::profile) {
    return profile_scaling(s, [&] { return feedback_reserve(s, measure_feedback_share(s)); });
  }
  return make_reactive_scaling(s);
}

std::unique_ptr<path::ParameterSource> make_trajectory_scaling(const scenario::ManipulatorScenario& s,
                                                               const FeedbackShare& share) {
  if (s.scaling_settings.method == scaling::ScalingMethod::profile) return make_profile_scaling(s, share);
  return make_reactive_scaling(s);
}

}  // namespace tss::simulation
