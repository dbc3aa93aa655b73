#pragma once
// Builds the Trajectory Scaling System of a manipulator scenario (scaling: true): the scenario's
// path, limits (with their changes) and settings, and the controller's own model for the
// torque along the path.

#include <memory>

#include "path/parameter_source.hpp"
#include "scaling/profile_scaling_system.hpp"
#include "scenario/manipulator_scenario.hpp"
#include "simulation/feedback_share.hpp"

namespace tss::simulation {

// share: the feedback share measured on the arm at rest (feedback_share.hpp), the one the run
// reports on, so that a run measures it once; the profile method holds back the
// feedback_reserve made of it on the controller's model, the reactive method does not use it.
std::unique_ptr<path::ParameterSource> make_trajectory_scaling(const scenario::ManipulatorScenario& scenario,
                                                               const FeedbackShare& share);
// The same with the share measured here.
std::unique_ptr<path::ParameterSource> make_trajectory_scaling(const scenario::ManipulatorScenario& scenario);

// The profile method's TSS of the scenario, whatever its scaling_options say.
std::unique_ptr<scaling::ProfileScalingSystem> make_profile_scaling(const scenario::ManipulatorScenario& scenario,
                                                                    const FeedbackShare& share);

}  // namespace tss::simulation
