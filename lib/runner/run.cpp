#include "runner/run.hpp"

#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <system_error>

#include <unistd.h>

#include "io/atomic_file.hpp"
#include "runner/filter_run.hpp"
#include "runner/run_figures.hpp"
#include "scenario/filter_scenario.hpp"
#include "scenario/manipulator_scenario.hpp"
#include "scenario/yaml_map.hpp"
#include "simulation/manipulator_run.hpp"
#include "simulation/trajectory_scaling.hpp"

namespace tss::runner {

namespace {

// The kinds of scenario this build runs, and how to read the kind key.
std::string read_kind(const scenario::YamlMap& root) {
  const std::string kind = root.text("kind");
  if (kind != "filter" && kind != "manipulator") {
    root.fail("kind", "expected 'filter' or 'manipulator', found '" + kind + "'");
  }
  return kind;
}

// A trace is held in memory until it is written; a run that would need more than this is
// refused before it starts (at 1 ms, about 7 million samples of a two-filter run).
constexpr double kMaxTraceBytes = 1024.0 * 1024 * 1024;

void require_trace_fits(const scenario::YamlMap& root, const scenario::Header& header, std::size_t columns) {
  const double samples = static_cast<double>(header.sample_count());
  const double bytes = samples * static_cast<double>(columns) * sizeof(double);
  if (bytes > kMaxTraceBytes) {
    char message[256];
    std::snprintf(message, sizeof message,
                  "%.0f samples x %zu columns need %.1f GB of trace memory, more than the %.0f GB limit; "
                  "shorten the run or lengthen sample_time",
                  samples, columns, bytes / 1e9, kMaxTraceBytes / (1024.0 * 1024 * 1024));
    root.fail("duration", message);
  }
}

std::size_t filter_trace_columns(const scenario::FilterScenario& s) { return 10 + 4 * s.filters.size(); }

std::size_t manipulator_columns(const scenario::ManipulatorScenario& s) {
  return simulation::manipulator_trace_columns(static_cast<long>(s.dof())).size();
}

// `--video` hands the frames to ffmpeg: find it before any work is done.
bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::string_view rest = path;
  while (true) {
    const std::size_t colon = rest.find(':');
    const std::string dir(rest.substr(0, colon));
    const std::filesystem::path candidate = std::filesystem::path(dir.empty() ? "." : dir) / program;
    std::error_code error;
    if (std::filesystem::is_regular_file(candidate, error) && ::access(candidate.c_str(), X_OK) == 0) return true;
    if (colon == std::string_view::npos) return false;
    rest.remove_prefix(colon + 1);
  }
}

std::filesystem::path prepare_output_dir(const RunOptions& options, const std::string& name) {
  const std::filesystem::path dir =
      options.output_dir.empty() ? std::filesystem::path("results") / "runs" / name : options.output_dir;
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error || !std::filesystem::is_directory(dir)) {
    throw OutputError("cannot create output folder " + dir.string() + ": " +
                      (error ? error.message() : "a file of that name exists"));
  }
  return dir;
}

template <typename Write>
void write_output(RunReport& report, const std::string& file, const Write& write) {
  const std::filesystem::path path = report.output_dir / file;
  try {
    write(path);
  } catch (const std::runtime_error& error) {
    throw OutputError(error.what());
  }
  report.files.push_back(path);
}

}  // namespace

ScenarioRun run_scenario(const std::filesystem::path& file) {
  const scenario::YamlMap root = scenario::load_yaml_file(file);
  const std::string kind = read_kind(root);
  if (kind == "manipulator") {
    const scenario::ManipulatorScenario s = scenario::read_manipulator_scenario(root, file);
    require_trace_fits(root, s.header, manipulator_columns(s));
    simulation::ManipulatorRunResult run = s.scaling ? simulation::run_manipulator(s, simulation::make_trajectory_scaling(s))
                                                     : simulation::run_manipulator(s);
    std::string summary = simulation::manipulator_summary_json(run.summary);
    return {kind, s.header.name, std::move(run.trace), std::move(summary)};
  }
  const scenario::FilterScenario s = scenario::read_filter_scenario(root, file);
  require_trace_fits(root, s.header, filter_trace_columns(s));
  FilterRun run = run_filter_scenario(s);
  // The summary reads the trace (its row count): make it before the trace is moved away.
  std::string summary = filter_summary_json(s, run);
  return {kind, s.header.name, std::move(run.trace), std::move(summary)};
}

RunReport run_scenario_file(const std::filesystem::path& file, const RunOptions& options) {
  if (options.video && !on_path("ffmpeg")) {
    throw io::InputError({"<command line>", 0, 0}, "--video",
                         "needs ffmpeg, which is not on PATH; install it (Debian: apt-get install ffmpeg) "
                         "or run without --video");
  }
  const ScenarioRun run = run_scenario(file);
  RunReport report{run.name, prepare_output_dir(options, run.name), {}};
  write_output(report, "trace.csv", [&](const auto& path) { io::write_trace_csv(run.trace, path); });
  write_output(report, "summary.json",
               [&](const auto& path) { io::write_file_atomically(path, run.summary_json); });
  if (options.plots) {
    try {
      for (const auto& path : write_run_plots(run, file, report.output_dir)) report.files.push_back(path);
    } catch (const std::runtime_error& error) {
      throw OutputError(error.what());
    }
  }
  if (options.video) {
    write_output(report, "video.mp4", [&](const auto&) { write_run_video(run, file, report.output_dir); });
  }
  return report;
}

std::string validate_scenario_file(const std::filesystem::path& file) {
  const scenario::YamlMap root = scenario::load_yaml_file(file);
  const std::string kind = read_kind(root);
  scenario::Header header;
  if (kind == "manipulator") {
    const scenario::ManipulatorScenario s = scenario::read_manipulator_scenario(root, file);
    require_trace_fits(root, s.header, manipulator_columns(s));
    header = s.header;
  } else {
    const scenario::FilterScenario s = scenario::read_filter_scenario(root, file);
    require_trace_fits(root, s.header, filter_trace_columns(s));
    header = s.header;
  }
  return kind + " " + header.name + ": " + std::to_string(header.sample_count()) + " samples";
}

}  // namespace tss::runner
