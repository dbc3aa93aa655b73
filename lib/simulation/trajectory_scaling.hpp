#pragma once
// Builds the Trajectory Scaling System of a manipulator scenario (scaling: true): the scenario's
// path, limits (with their changes) and settings, and the controller's own model for the
// torque along the path.

#include <memory>

#include "path/parameter_source.hpp"
#include "scenario/manipulator_scenario.hpp"

namespace tss::simulation {

std::unique_ptr<path::ParameterSource> make_trajectory_scaling(const scenario::ManipulatorScenario& scenario);

}  // namespace tss::simulation
