#include "runner/run.hpp"

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string_view>
#include <system_error>

#include <unistd.h>

#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/threaded_trace_sink.hpp"
#include "io/interrupt.hpp"
#include "io/output_error.hpp"
#include "io/trace_sink.hpp"
#include "plots/run_plots.hpp"
#include "runner/filter_run.hpp"
#include "runner/output_folder.hpp"
#include "scenario/filter_scenario.hpp"
#include "scenario/manipulator_scenario.hpp"
#include "scenario/yaml_map.hpp"
#include "simulation/feedback_share.hpp"
#include "simulation/manipulator_run.hpp"
#include "simulation/trajectory_scaling.hpp"

namespace tss::runner {

namespace {

// trace.csv's numbers: the shortest text that reads back as the same double (std::to_chars).
constexpr int kTraceDigits = 0;

// A trace streams to disk as it is made, so memory does not bound it; its size on disk does:
// at most 1e9 numbers (samples x columns), about 24 GB of trace.csv, refused before the run.
constexpr double kMaxTraceNumbers = 1e9;
// Bytes of trace.csv per number, comma included, for the free-space check (a typical 17-digit
// number with its exponent; shorter numbers only make the file smaller).
constexpr double kBytesPerNumber = 24;

void require_trace_fits(const scenario::YamlMap& root, const scenario::Header& header, std::size_t columns) {
  const double samples = static_cast<double>(header.sample_count());
  const double numbers = samples * static_cast<double>(columns);
  if (numbers > kMaxTraceNumbers) {
    char message[320];
    std::snprintf(message, sizeof message,
                  "%.0f samples x %zu columns are %.3g numbers, more than the limit of 1e9 numbers in a trace "
                  "(about %.0f GB of trace.csv); shorten the run or lengthen sample_time",
                  samples, columns, numbers, kMaxTraceNumbers * kBytesPerNumber / 1e9);
    root.fail("duration", message);
  }
}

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

// Discards the rows: a run without trace.csv (`tss run --no-trace`, sweeps).
class DiscardingSink : public io::TraceSink {
 public:
  void begin(const std::vector<std::string>&, std::size_t) override {}
  void add_row(std::span<const double>) override {}
};

// Runs it, the rows going to sink; ScenarioRun::trace is left empty.
ScenarioRun run_loaded(const LoadedScenario& loaded, io::TraceSink& sink) {
  ScenarioRun out;
  out.name = loaded.header().name;
  out.samples = loaded.samples;
  out.summary_json = std::visit(
      scenario::Overloaded{
          [&](const scenario::FilterScenario& s) {
            return filter_summary_json(s, run_filter_scenario(s, sink));
          },
          [&](const scenario::ManipulatorScenario& s) {
            // Measured once, for the run's notes and the TSS's reserve.
            const simulation::FeedbackShare share = simulation::measure_feedback_share(s);
            auto source = s.scaling ? simulation::make_trajectory_scaling(s, share) : nullptr;
            const simulation::ManipulatorRunResult run = simulation::run_manipulator(s, share, std::move(source), sink);
            out.notes = run.summary.notes;
            return simulation::manipulator_summary_json(run.summary);
          }},
      loaded.scenario);
  return out;
}

std::string megabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MB", bytes / 1e6);
  return text;
}

}  // namespace

LoadedScenario load_scenario(const std::filesystem::path& file) {
  return load_scenario(scenario::load_yaml_file(file), file);
}

LoadedScenario load_scenario(const scenario::YamlMap& root, const std::filesystem::path& file) {
  LoadedScenario out{scenario::read_scenario(root, file)};
  out.columns = std::visit(scenario::Overloaded{[](const scenario::FilterScenario& s) {
                                                  return filter_trace_columns(s).size();
                                                },
                                                [](const scenario::ManipulatorScenario& s) {
                                                  return manipulator_columns(s);
                                                }},
                           out.scenario);
  require_trace_fits(root, out.header(), out.columns);
  out.samples = out.header().sample_count();
  return out;
}

ScenarioRun run_scenario(const std::filesystem::path& file) { return run_scenario(load_scenario(file)); }

ScenarioRun run_scenario(const LoadedScenario& loaded) {
  io::MemoryTraceSink sink;
  ScenarioRun run = run_loaded(loaded, sink);
  run.trace = std::move(sink.trace());
  return run;
}

RunReport run_scenario_file(const std::filesystem::path& file, const RunOptions& options) {
  if (options.video && !on_path("ffmpeg")) {
    throw io::InputError({"<command line>", 0, 0}, "--video",
                         "needs ffmpeg, which is not on PATH; install it (Debian: apt-get install ffmpeg) "
                         "or run without --video");
  }
  const LoadedScenario loaded = load_scenario(file);
  const std::filesystem::path dir =
      options.output_dir.empty() ? std::filesystem::path("results") / "runs" / loaded.header().name : options.output_dir;
  OutputFolder folder(dir);  // locked; files go to its staging folder until commit()
  const double needed = !options.trace ? 0.0 : static_cast<double>(loaded.samples) * static_cast<double>(loaded.columns) * kBytesPerNumber;
  const double free = folder.free_bytes();
  if (needed > free) {
    throw io::OutputError("trace.csv needs about " + megabytes(needed) + " (" + std::to_string(loaded.samples) +
                          " samples x " + std::to_string(loaded.columns) + " columns), but only " +
                          megabytes(free) + " are free where " + dir.string() + " goes");
  }
  RunReport report{loaded.header().name, dir, {}, {}};
  const std::filesystem::path& staging = folder.staging();
  ScenarioRun run;
  {
    std::optional<io::CsvTraceWriter> csv;
    std::optional<io::ThreadedTraceSink> writing;  // formats and writes trace.csv beside the loop
    DiscardingSink discard;
    if (options.trace) {
      csv.emplace(staging / "trace.csv", kTraceDigits);
      writing.emplace(*csv);
    }
    io::TraceSink& rows = writing ? static_cast<io::TraceSink&>(*writing) : discard;
    io::EnvelopeTraceSink envelope;  // what the figures are drawn from: bounded whatever the duration
    io::TeeTraceSink both({&rows, &envelope});
    const bool figures = options.plots || options.video;
    run = run_loaded(loaded, figures ? static_cast<io::TraceSink&>(both) : rows);
    if (figures) {
      run.trace = std::move(envelope.trace());
      run.decimated = envelope.decimated();
    }
  }
  report.notes = run.notes;
  if (options.trace) report.files.push_back(dir / "trace.csv");
  io::write_file_atomically(staging / "summary.json", run.summary_json);
  report.files.push_back(dir / "summary.json");
  if (options.plots) {
    for (const auto& path : plots::write_run_plots({run.trace, run.decimated}, loaded.scenario, staging)) report.files.push_back(dir / path.filename());
  }
  if (options.video) {
    io::throw_if_interrupted();
    report.files.push_back(dir / plots::write_run_video({run.trace, run.decimated}, loaded.scenario, staging).filename());
  }
  io::throw_if_interrupted();
  folder.commit();
  return report;
}

std::string validate_scenario_file(const std::filesystem::path& file) {
  const LoadedScenario loaded = load_scenario(file);
  return loaded.header().kind + " " + loaded.header().name + ": " + std::to_string(loaded.samples) + " samples";
}

}  // namespace tss::runner
