#pragma once
// The figures of `tss figures` (docs/contracts.md#figures), drawn from traces of runs that the
// caller makes (runner/figures.hpp holds which scenarios they come from).

#include <filesystem>
#include <string>
#include <vector>

#include "io/trace.hpp"
#include "scenario/manipulator_scenario.hpp"

namespace tss::plots {

// A filter scenario's figure (fig-1-16, fig-1-17): the four panels of filter_run_figure for the
// given filters, the jerk panel titled jerk_title, at a page figure's size.
void write_filter_figure(const io::Trace& trace, const std::vector<std::string>& filters,
                         const std::string& jerk_title, const std::filesystem::path& out);

// One column of a ch.2 figure: a manipulator run's whole trace (every row), the scenario it was
// made from, and what the column is called ("with scaling").
struct ScalingColumn {
  const io::Trace& trace;
  const scenario::ManipulatorScenario& scenario;
  std::string label;
};

// A ch.2 figure (fig-2-<name>): per column, u_d and u, du/dt against R-, R+, and the joint
// velocities, accelerations, jerks and torques mapped into their limits; two columns share
// their axes, so that they compare at a glance.
void write_scaling_figure(const std::vector<ScalingColumn>& columns, const std::filesystem::path& out);

}  // namespace tss::plots
