#pragma once
// `tss figures` (docs/contracts.md#figures): regenerates the thesis' figures and the timing claim from the
// scenarios, on this machine.
//
// Figures (PNG, name = file name without extension):
// - fig-1-16: filter/table-1-1.yaml, proposed filter vs zm2002, x, dx/dt, d2x/dt2, jerk, bounds.
// - fig-1-17: filter/test-case.yaml, proposed filter only, x, dx/dt, d2x/dt2, u with bounds.
// - fig-2-<base>: for each pair of manipulator scenarios whose files differ only in `name` and
//   `scaling` (false/true), the run without scaling beside the run with it, on shared axes:
//   u_d and u (the delay), du/dt against R-, R+, and the joint velocities, accelerations,
//   jerks (backward differences of ddq_des) and torques mapped into their limits (-1 lower,
//   +1 upper). <base> is the unscaled scenario's
//   name without a trailing "-noscale". While the scenarios hold no such pair, every
//   manipulator scenario gets the same panels alone, fig-2-<name>.
// - timing (timing.md): the per-sample cost of each filter on test-case.yaml, median over
//   batches of steps timed with std::chrono, beside the thesis' 5.24 us.

#include <filesystem>
#include <string>
#include <vector>

#include "scenario/filter_scenario.hpp"

namespace tss::runner {

struct FiguresOptions {
  std::filesystem::path scenarios_dir = "scenarios";        // holds filter/ and manipulator/
  std::filesystem::path output_dir = "results/figures";
  std::vector<std::string> names;  // figures to make (with or without extension); empty: all
};

// Names of the figures the scenarios allow, in the order they are made.
std::vector<std::string> figure_names(const std::filesystem::path& scenarios_dir);

// Writes the selected figures into output_dir (created if needed), each file atomically, with
// a progress bar on stderr when it is a terminal; returns the files written. Throws
// io::InputError for an unknown name or a bad scenario before writing anything, io::OutputError
// if the folder is unwritable.
std::vector<std::filesystem::path> write_figures(const FiguresOptions& options);

// Per-sample evaluation time of one filter, measured on a scenario's reference and bounds.
struct FilterTiming {
  std::string filter;
  double median_ns = 0;    // median over batches of the mean time per step in a batch
  double mean_ns = 0;      // total time / steps, comparable with the thesis' average
  long batch_steps = 0;    // steps per batch
  long batches = 0;
};

// Runs each filter `repetitions` times over the whole scenario (references and bounds computed
// beforehand, so only step() is timed), in batches of batch_steps samples.
std::vector<FilterTiming> measure_filter_timing(const scenario::FilterScenario& scenario,
                                                int repetitions = 7, long batch_steps = 1000);

// The Markdown of timing.md: a table of the timings beside the thesis' figure, naming this
// machine's CPU (/proc/cpuinfo "model name") and the compiler.
std::string timing_markdown(const scenario::FilterScenario& scenario,
                            const std::vector<FilterTiming>& timings);

}  // namespace tss::runner
