#pragma once
// Runs a scenario of kind "filter": every listed filter on the same reference and bounds,
// sample by sample, into the trace of docs/contracts.md#filter-trace-columns and a summary of what happened.

#include <string>
#include <vector>

#include <span>

#include "io/trace.hpp"
#include "io/trace_sink.hpp"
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
  io::Trace trace;  // empty when the rows went to a sink
  std::vector<FilterSummary> filters;
  long samples = 0;
};

// The trace in memory (FilterRun::trace).
FilterRun run_filter_scenario(const scenario::FilterScenario& scenario);
// The rows handed to sink as they are made (begin, add_row per sample, end); the summary is
// accumulated on the way, so memory does not grow with the duration. Checks for SIGINT and
// SIGTERM every sample (io::throw_if_interrupted).
FilterRun run_filter_scenario(const scenario::FilterScenario& scenario, io::TraceSink& sink);

// The trace columns of a filter scenario.
std::vector<std::string> filter_trace_columns(const scenario::FilterScenario& scenario);

// FilterSummary of filter F accumulated row by row (summarize_filter_trace feeds it a trace).
class FilterSummaryAccumulator {
 public:
  FilterSummaryAccumulator(const std::vector<std::string>& columns, const std::string& filter,
                           std::vector<double> breakpoints);
  void add(std::span<const double> row);
  FilterSummary finish();

 private:
  struct Stay {  // a condition holding on every row from `since` to the latest
    bool holding = false;
    double since = 0;
    void add(bool holds, double t) {
      if (!holds) holding = false;
      else if (!holding) holding = true, since = t;
    }
  };
  void close_window();

  FilterSummary summary_;
  std::size_t x_, dx_, ddx_, jerk_, r_, dr_, ddr_;
  std::size_t bound_[6];
  double made_[6] = {};  // the bounds of the previous row (in force when its jerk was chosen)
  bool first_row_ = true;
  double last_jerk_sign_ = 0;
  std::vector<double> breakpoints_;
  long window_ = -1;     // breakpoint whose segment the latest row is in, -1 before the first
  bool window_has_rows_ = false;
  double window_first_t_ = 0;
  Stay settle_, exact_;
};

// summary.json contents for a filter run.
std::string filter_summary_json(const scenario::FilterScenario& scenario, const FilterRun& run);

// Summary statistics recomputed from a trace for filter F (also used by tests and figures).
FilterSummary summarize_filter_trace(const io::Trace& trace, const std::string& filter,
                                     const std::vector<double>& breakpoints);

}  // namespace tss::runner
