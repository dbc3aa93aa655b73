#pragma once
// Builds the Trajectory Scaling System of a manipulator scenario (scaling: true): the scenario's
// path, limits (with their changes) and settings, and the controller's own model for the
// torque along the path.

#include <memory>

#include "path/parameter_source.hpp"
#include "scaling/profile_scaling_system.hpp"
#include "scenario/manipulator_scenario.hpp"

namespace tss::simulation {

std::unique_ptr<path::ParameterSource> make_trajectory_scaling(const scenario::ManipulatorScenario& scenario);

// The profile method's TSS of the scenario, whatever its scaling_options say: its feedback reserve
// measured on the arm at rest (feedback_share.hpp) with a fifth more.
std::unique_ptr<scaling::ProfileScalingSystem> make_profile_scaling(const scenario::ManipulatorScenario& scenario);

}  // namespace tss::simulation
