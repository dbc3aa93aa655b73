#pragma once
// Where the path cannot be held at rest within the torque range the TSS keeps
// (docs/tss.md#random-paths): the torque the controller commands to hold the arm still at f(u)
// (gravity, through its own model) against the limits in force at t = 0 less the feedback
// reserve, and, for the profile method, less its profile_margin as well. No scaled run moves
// through such a point (the profile method stops before it); the run says so.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "scenario/manipulator_scenario.hpp"

namespace tss::simulation {

// One line per joint whose holding torque leaves that range somewhere on the path: the first such
// u of `samples` + 1 evenly spaced ones (both ends included), the torque there and the range.
// reserve: the torque held back for the feedback on each side [N m].
std::vector<std::string> holding_torque_notes(const scenario::ManipulatorScenario& scenario,
                                              const Eigen::VectorXd& reserve, int samples = 400);

}  // namespace tss::simulation
