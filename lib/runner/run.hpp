#pragma once
// Entry points behind the `tss` command: load a scenario of any kind, run it, write its
// outputs (docs/contracts.md#outputs) whole or not at all.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/trace.hpp"

namespace tss::runner {

struct RunOptions {
  std::filesystem::path output_dir;  // empty: results/runs/<name>/ under the working directory
  bool plots = false;
  bool video = false;
};

// What a run produced, before anything is written.
struct ScenarioRun {
  std::string kind;
  std::string name;
  io::Trace trace;
  std::string summary_json;
};

struct RunReport {
  std::string name;
  std::filesystem::path output_dir;
  std::vector<std::filesystem::path> files;  // written, in order
};

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Loads and runs a scenario in memory. Throws io::InputError for a bad scenario.
ScenarioRun run_scenario(const std::filesystem::path& scenario);

// run_scenario, then writes trace.csv, summary.json (and figures) into the output folder.
// Throws io::InputError before anything is written, OutputError if the folder is unwritable.
RunReport run_scenario_file(const std::filesystem::path& scenario, const RunOptions& options);

// Loads and checks a scenario without running it; returns "kind name: N samples".
std::string validate_scenario_file(const std::filesystem::path& scenario);

}  // namespace tss::runner
