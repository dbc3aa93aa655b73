#pragma once
// `tss sweep` (docs/contracts.md#sweep-files): one manipulator scenario over many sensor seeds,
// noise levels, model errors, limit scales, speeds and disturbances. Either run here on --jobs
// threads, each run exactly as `tss run` runs the expanded scenario, or planned as a folder of
// expanded scenarios with a jobs file for GNU parallel, xargs or a Slurm array, and collected
// afterwards. Both end in the same table (CSV, JSON, statistics) and box plots.

#include <filesystem>
#include <string>
#include <vector>

namespace tss::sweep {

struct SweepOptions {
  std::filesystem::path output_dir;  // empty: results/sweeps/<name>/
  unsigned jobs = 0;                 // worker threads; 0: the core count
  bool traces = false;               // keep each run's trace.csv (a few MB a run)
};

struct PlanOptions {
  std::filesystem::path output_dir;      // the plan folder (required)
  std::filesystem::path tss_executable;  // written into every job line
  bool traces = false;                   // jobs write trace.csv too
};

struct SweepReport {
  std::filesystem::path output_dir;
  std::vector<std::filesystem::path> files;  // the table and the plots
  long runs = 0;
  std::vector<std::string> failed;   // run ids that ended in an error (with the message)
  std::vector<std::string> missing;  // collect: run ids without a finished run
};

// Reads the sweep file, runs every combination and writes DIR whole or not at all (also on
// SIGINT/SIGTERM: io::Interrupted). Throws io::InputError (bad sweep file, or an expanded
// scenario that does not read) before anything is written, runner::OutputError.
SweepReport run_sweep(const std::filesystem::path& sweep_file, const SweepOptions& options);

// Writes the plan folder whole or not at all: plan.json, scenarios/<id>.yaml, jobs.txt (one
// `tss run` command per line) and sbatch.sh (a Slurm array over jobs.txt). Every expanded
// scenario is read and checked first.
SweepReport plan_sweep(const std::filesystem::path& sweep_file, const PlanOptions& options);

// Merges the finished runs of a plan folder into DIR/results/ (table and plots, whole or not
// at all); lists the runs without a summary as missing.
SweepReport collect_sweep(const std::filesystem::path& plan_dir);

}  // namespace tss::sweep
