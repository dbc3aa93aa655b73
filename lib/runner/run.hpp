#pragma once
// Entry points behind the `tss` command: load a scenario of any kind, run it, write its
// outputs (docs/contracts.md#outputs) whole or not at all.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/trace.hpp"
#include "scenario/scenario.hpp"

namespace tss::runner {

struct RunOptions {
  std::filesystem::path output_dir;  // empty: results/runs/<name>/ under the working directory
  bool plots = false;
  bool video = false;
  bool trace = true;  // false: no trace.csv (summary.json and figures only); the run is the same
};

// What a run produced. run_scenario holds the whole trace; tss run streams it to trace.csv
// and keeps only what the figures need (a min/max envelope, decimated when long).
struct ScenarioRun {
  std::string name;
  io::Trace trace;
  std::string summary_json;
  long samples = 0;        // rows the run made (trace may hold fewer when decimated)
  bool decimated = false;  // trace is an io::EnvelopeTraceSink envelope, not every row
  std::vector<std::string> notes;  // what the run ignored or cannot hold (summary.json has them too)
};

struct RunReport {
  std::string name;
  std::filesystem::path output_dir;
  std::vector<std::filesystem::path> files;  // written, in order
  std::vector<std::string> notes;            // what the run ignored or cannot hold (summary.json has them too)
};

// A scenario file read and checked once (its kind's reader, and the trace size limit), not
// yet run. Running, plotting, checking and the figures all take it; none reads the file again.
struct LoadedScenario {
  scenario::Scenario scenario;
  long samples = 0;
  std::size_t columns = 0;  // of its trace
  const scenario::Header& header() const { return scenario::header_of(scenario); }
};

// Throws io::InputError for a bad scenario. root: the file, already loaded.
LoadedScenario load_scenario(const std::filesystem::path& scenario);
LoadedScenario load_scenario(const scenario::YamlMap& root, const std::filesystem::path& scenario);

// Runs a scenario, the whole trace in memory (tss check, tss figures, tests).
ScenarioRun run_scenario(const LoadedScenario& scenario);
ScenarioRun run_scenario(const std::filesystem::path& scenario);  // load_scenario, then run

// Loads the scenario, then runs it with trace.csv written as the rows are made, summary.json
// and the figures into a staging folder that replaces the output folder at the end (see
// OutputFolder: locked, complete or absent). Throws io::InputError before anything is written,
// io::OutputError if the folder is unwritable, locked or the disk too small or full,
// io::Interrupted on SIGINT/SIGTERM (nothing left behind).
RunReport run_scenario_file(const std::filesystem::path& scenario, const RunOptions& options);

// Loads and checks a scenario without running it; returns "kind name: N samples".
std::string validate_scenario_file(const std::filesystem::path& scenario);

}  // namespace tss::runner
