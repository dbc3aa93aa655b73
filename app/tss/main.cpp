// The `tss` command (docs/contracts.md#command-line): parses the command line and calls the library.
// Exit status: 0 success, 1 a comparison or check failed, 2 bad input or usage, 130/143 stopped
// by SIGINT/SIGTERM.

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "io/input_error.hpp"
#include "io/interrupt.hpp"
#include "io/output_error.hpp"
#include "io/trace_compare.hpp"
#include "runner/check.hpp"
#include "runner/figures.hpp"
#include "runner/run.hpp"
#include "sweep/sweep.hpp"
#include "tss_version.hpp"

namespace {

constexpr int kSuccess = 0;
constexpr int kFailed = 1;
constexpr int kBadInput = 2;

// Edit distance with adjacent transpositions counted once ("rnu" is one edit from "run").
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

// The first word that is not an option must be a subcommand (tss has no global option taking
// a value). Returns an error message for an unknown one, naming the nearest subcommand when it
// is a plausible typo, or "" when the command line is fine so far.
std::string unknown_subcommand(int argc, char** argv, const std::vector<std::string>& known) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view word = argv[i];
    if (word.empty() || word.front() == '-') continue;
    if (std::find(known.begin(), known.end(), word) != known.end()) return "";
    std::string nearest;
    std::size_t best = 0;
    for (const std::string& name : known) {
      const std::size_t distance = edit_distance(word, name);
      if (nearest.empty() || distance < best) nearest = name, best = distance;
    }
    std::string message = "unknown subcommand '" + std::string(word) + "'";
    if (best <= std::max<std::size_t>(2, nearest.size() / 3)) return message + "; did you mean '" + nearest + "'?";
    message += " (subcommands:";
    for (const std::string& name : known) message += " " + name;
    return message + ")";
  }
  return "";
}

int run_command(const std::string& scenario, const tss::runner::RunOptions& options) {
  const tss::runner::RunReport report = tss::runner::run_scenario_file(scenario, options);
  for (const auto& note : report.notes) std::fprintf(stderr, "tss: note: %s\n", note.c_str());
  for (const auto& file : report.files) std::printf("wrote %s\n", file.string().c_str());
  return kSuccess;
}

// tss sweep: run here, plan for another engine, or collect what it ran. Exit status 1 when a
// run failed or (collect) a run is missing.
int sweep_command(const std::string& sweep_file, const tss::sweep::SweepOptions& options, const std::string& plan_dir,
                  const std::string& collect_dir) {
  tss::sweep::SweepReport report;
  if (!collect_dir.empty()) {
    report = tss::sweep::collect_sweep(collect_dir);
  } else if (!plan_dir.empty()) {
    tss::sweep::PlanOptions plan;
    plan.output_dir = plan_dir;
    plan.traces = options.traces;
    std::error_code error;
    plan.tss_executable = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error) plan.tss_executable = "tss";
    report = tss::sweep::plan_sweep(sweep_file, plan);
  } else {
    report = tss::sweep::run_sweep(sweep_file, options);
  }
  for (const auto& file : report.files) std::printf("wrote %s\n", file.string().c_str());
  if (!plan_dir.empty()) {
    std::printf("planned %ld runs in %s (jobs.txt: one tss run per line; sbatch.sh: a Slurm array)\n", report.runs,
                report.output_dir.string().c_str());
    return kSuccess;
  }
  for (const auto& id : report.missing) std::printf("MISSING   %s\n", id.c_str());
  for (const auto& id : report.failed) std::printf("FAILED    %s\n", id.c_str());
  std::printf("sweep: %ld runs, %zu failed, %zu missing\n", report.runs, report.failed.size(), report.missing.size());
  return report.failed.empty() && report.missing.empty() ? kSuccess : kFailed;
}

int compare_command(const std::string& a, const std::string& b, const tss::io::CompareOptions& options,
                    bool verbose) {
  const tss::io::Trace trace_a = tss::io::read_trace_csv(a);
  const tss::io::Trace trace_b = tss::io::read_trace_csv(b);
  // A name in neither trace is a typo, not a column to skip: refuse it, naming every one.
  std::vector<std::string> unknown;
  const auto check_known = [&](const std::string& option, const std::string& column) {
    if (trace_a.find_column(column) < 0 && trace_b.find_column(column) < 0) {
      unknown.push_back(option + " " + column);
    }
  };
  for (const auto& entry : options.per_column) check_known("--column", entry.first);
  for (const auto& column : options.ignore) check_known("--ignore", column);
  if (!unknown.empty()) {
    std::string list;
    for (const auto& item : unknown) list += (list.empty() ? "" : ", ") + ("'" + item + "'");
    throw tss::io::InputError({"<command line>", 0, 0}, "",
                              "column(s) in neither " + a + " nor " + b + ": " + list);
  }
  const tss::io::CompareResult result = tss::io::compare_traces(trace_a, trace_b, options);
  std::fputs(tss::io::format_report(result, {a, b, verbose}).c_str(), stdout);
  return result.same ? kSuccess : kFailed;
}

// Exit status: 2 when a scenario is invalid or two share a name (bad input), else 1 when a
// trace differs, a golden is missing or one is left without a scenario, else 0.
int check_command(const tss::runner::CheckOptions& options) {
  using Outcome = tss::runner::CheckEntry::Outcome;
  int failed = 0, passed = 0, updated = 0;
  bool bad_input = false;
  for (const auto& entry : tss::runner::check_goldens(options)) {
    const char* name = entry.name.c_str();
    switch (entry.outcome) {
      case Outcome::same:
        std::printf("same      %s\n", name);
        ++passed;
        break;
      case Outcome::updated:
        std::printf("updated   %s\n", name);
        ++updated;
        break;
      case Outcome::missing_golden:
        std::printf("MISSING   %s (no golden; run tss check --update %s)\n", name, name);
        ++failed;
        break;
      case Outcome::differ:
        std::printf("DIFFER    %s\n%s\n", name, entry.report.c_str());
        ++failed;
        break;
      case Outcome::invalid:
        std::printf("INVALID   %s: %s\n", entry.scenario.string().c_str(), entry.report.c_str());
        ++failed;
        bad_input = true;
        break;
      case Outcome::duplicate_name:
        std::printf("DUPLICATE %s: %s %s\n", name, entry.scenario.string().c_str(), entry.report.c_str());
        ++failed;
        bad_input = true;
        break;
      case Outcome::orphan_golden:
        std::printf("ORPHAN    %s: %s (delete it, or restore the scenario)\n", entry.scenario.string().c_str(),
                    entry.report.c_str());
        ++failed;
        break;
    }
  }
  if (options.update) {
    std::printf("check --update: %d updated, %d failed\n", updated, failed);
  } else {
    std::printf("check: %d passed, %d failed\n", passed, failed);
  }
  if (bad_input) return kBadInput;
  return failed == 0 ? kSuccess : kFailed;
}

int tss_main(int argc, char** argv) {
  CLI::App app{"tss: testbench for online trajectory generation and scaling"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("tss ") + TSS_VERSION + " (" + TSS_GIT_DESCRIBE + ")",
                       "print the version and the git description of the build, and exit");

  std::string scenario;
  tss::runner::RunOptions run_options;
  std::string output_dir;
  CLI::App* run = app.add_subcommand("run", "run a scenario and write trace.csv and summary.json");
  run->add_option("scenario", scenario, "scenario file (YAML)")->required();
  run->add_option("-o,--output", output_dir, "output folder (default: results/runs/<name>/)");
  run->add_flag("--plots", run_options.plots, "also write PNG figures");
  run->add_flag("--video", run_options.video, "also write an MP4 video");
  bool no_trace = false;
  run->add_flag("--no-trace", no_trace, "write summary.json (and figures) without trace.csv");

  std::string sweep_file, plan_dir, collect_dir;
  tss::sweep::SweepOptions sweep_options;
  CLI::App* sweep = app.add_subcommand("sweep", "run a scenario over many seeds, model errors, speeds, disturbances");
  sweep->add_option("sweep_file", sweep_file, "sweep file (YAML)");
  sweep->add_option("-o,--output", sweep_options.output_dir, "output folder (default: results/sweeps/<name>/)");
  sweep->add_option("--jobs", sweep_options.jobs, "runs at once (default: the core count)")->check(CLI::PositiveNumber);
  sweep->add_flag("--traces", sweep_options.traces, "keep every run's trace.csv");
  auto* plan_option = sweep->add_option("--plan", plan_dir, "write the expanded scenarios and a jobs file into DIR");
  auto* collect_option = sweep->add_option("--collect", collect_dir, "merge the finished runs of a plan folder DIR");
  plan_option->excludes(collect_option);
  collect_option->excludes("sweep_file");
  collect_option->excludes("--jobs");
  collect_option->excludes("--traces");
  collect_option->excludes("-o");
  plan_option->excludes("--jobs");
  plan_option->excludes("-o");

  CLI::App* validate = app.add_subcommand("validate", "check a scenario without running it");
  validate->add_option("scenario", scenario, "scenario file (YAML)")->required();

  std::string trace_a, trace_b;
  tss::io::CompareOptions compare_options;
  std::vector<std::string> column_tolerances;
  bool verbose = false;
  CLI::App* compare = app.add_subcommand("compare", "compare two traces; exit 1 when they differ");
  compare->add_option("a", trace_a, "first trace (CSV)")->required();
  compare->add_option("b", trace_b, "second trace (CSV)")->required();
  compare->add_option("--rtol", compare_options.overall.rtol, "relative tolerance")
      ->check(CLI::NonNegativeNumber);
  compare->add_option("--atol", compare_options.overall.atol, "absolute tolerance")
      ->check(CLI::NonNegativeNumber);
  compare->add_option("--column", column_tolerances, "per-column tolerance NAME=RTOL,ATOL (repeatable)");
  compare->add_option("--ignore", compare_options.ignore, "column to leave out (repeatable)");
  compare->add_flag("-v,--verbose", verbose, "summarise every column");

  tss::runner::CheckOptions check_options;
  CLI::App* check = app.add_subcommand("check", "run every scenario and compare with its golden trace");
  check->add_flag("--update", check_options.update, "rewrite the golden traces instead");
  check->add_option("names", check_options.names, "scenario names to check or update (default: all)");
  check->add_option("--scenarios", check_options.scenarios_dir, "scenario folder (default: scenarios)");
  check->add_option("--golden", check_options.golden_dir, "golden folder (default: results/golden)");

  tss::runner::FiguresOptions figures_options;
  CLI::App* figures = app.add_subcommand("figures", "regenerate the thesis figures and timing.md");
  figures->add_option("names", figures_options.names, "figures to make (default: all)");
  figures->add_option("-o,--output", figures_options.output_dir, "output folder (default: results/figures)");
  figures->add_option("--scenarios", figures_options.scenarios_dir, "scenario folder (default: scenarios)");

  std::vector<std::string> subcommands;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    subcommands.push_back(sub->get_name());
  }
  if (const std::string message = unknown_subcommand(argc, argv, subcommands); !message.empty()) {
    std::fprintf(stderr, "tss: error: %s\n", message.c_str());
    return kBadInput;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? kSuccess : kBadInput;
  }

  try {
    if (*run) {
      run_options.output_dir = output_dir;
      run_options.trace = !no_trace;
      return run_command(scenario, run_options);
    }
    if (*validate) {
      std::printf("%s: ok (%s)\n", scenario.c_str(), tss::runner::validate_scenario_file(scenario).c_str());
      return kSuccess;
    }
    if (*compare) {
      compare_options.per_column = tss::io::parse_column_tolerances(column_tolerances);
      return compare_command(trace_a, trace_b, compare_options, verbose);
    }
    if (*check) return check_command(check_options);
    if (*sweep) {
      if (collect_dir.empty() && sweep_file.empty()) {
        throw tss::io::InputError({"<command line>", 0, 0}, "", "tss sweep needs a sweep file (or --collect DIR)");
      }
      return sweep_command(sweep_file, sweep_options, plan_dir, collect_dir);
    }
    if (*figures) {
      for (const auto& file : tss::runner::write_figures(figures_options)) {
        std::printf("wrote %s\n", file.string().c_str());
      }
      return kSuccess;
    }
  } catch (const tss::io::InputError& error) {
    std::fprintf(stderr, "tss: error: %s\n", error.what());
    return kBadInput;
  } catch (const tss::io::OutputError& error) {
    std::fprintf(stderr, "tss: error: %s\n", error.what());
    return kBadInput;
  }
  return kBadInput;
}

}  // namespace

// Nothing escapes: whatever a subcommand throws ends as a message and exit status 2.
// SIGINT and SIGTERM stop a run cleanly (no file left): exit status 128 + signal (130, 143).
int main(int argc, char** argv) {
  tss::io::install_interrupt_handlers();
  try {
    const int status = tss_main(argc, argv);
    // A failure caused by the signal (e.g. ffmpeg stopped by the terminal's SIGINT) counts as it.
    if (const int signal = tss::io::interrupt_signal(); signal != 0 && status != kSuccess) {
      std::fprintf(stderr, "tss: %s\n", tss::io::Interrupted(signal).what());
      return 128 + signal;
    }
    return status;
  } catch (const tss::io::Interrupted& stopped) {
    std::fprintf(stderr, "tss: %s\n", stopped.what());
    return 128 + stopped.signal();
  } catch (const std::bad_alloc&) {
    std::fputs("tss: error: out of memory\n", stderr);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "tss: error: %s\n", error.what());
  } catch (...) {
    std::fputs("tss: error: unexpected failure (unknown exception)\n", stderr);
  }
  return kBadInput;
}
