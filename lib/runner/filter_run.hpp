#pragma once
// Runs a scenario of kind "filter": every listed filter on the same reference and bounds,
// sample by sample, into the trace of docs/contracts.md#filter-trace-columns and a summary of what happened.

#include <string>
#include <vector>

#include "io/trace.hpp"
#include "scenario/filter_scenario.hpp"

namespace tss::runner {

// Largest excess over each bound, 0 when the bound always held.
struct BoundViolations {
  double dx_min = 0, dx_max = 0, ddx_min = 0, ddx_max = 0, dddx_min = 0, dddx_max = 0;
};

struct BreakpointReach {
  double t = 0;               // when the reference started its new segment [s]
  double settle_time = -1;    // time after t until |x - r| stays within 1e-6 (relative), -1: never
  double exact_time = -1;     // time after t until x, dx, ddx stay equal to r, dr, ddr within 1e-9
};

struct FilterSummary {
  std::string name;
  BoundViolations violations;
  std::vector<BreakpointReach> reach;
  long jerk_sign_changes = 0;
  double mean_step_ns = 0;
  double max_step_ns = 0;
};

struct FilterRun {
  io::Trace trace;
  std::vector<FilterSummary> filters;
};

FilterRun run_filter_scenario(const scenario::FilterScenario& scenario);

// summary.json contents for a filter run.
std::string filter_summary_json(const scenario::FilterScenario& scenario, const FilterRun& run);

// Summary statistics recomputed from a trace for filter F (also used by tests and figures).
FilterSummary summarize_filter_trace(const io::Trace& trace, const std::string& filter,
                                     const std::vector<double>& breakpoints);

}  // namespace tss::runner
