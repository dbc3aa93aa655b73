#include "runner/check.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "io/input_error.hpp"
#include "io/interrupt.hpp"
#include "io/output_error.hpp"
#include "render/progress_bar.hpp"
#include "runner/run.hpp"
#include "scenario/yaml_map.hpp"

namespace tss::runner {

namespace {

// A scenario's name, read without running it; nullopt (and the error in `error`) when the file
// does not even read that far.
std::optional<std::string> peek_name(const std::filesystem::path& file, std::string& error) {
  try {
    const scenario::YamlMap root = scenario::load_yaml_file(file);
    return root.text("name");
  } catch (const io::InputError& e) {
    error = e.what();
    return std::nullopt;
  }
}

// A scenario read once, up front, or why it could not be.
struct ReadScenario {
  std::optional<LoadedScenario> loaded;
  std::string error;
};

ReadScenario read_for_check(const std::filesystem::path& file) {
  ReadScenario out;
  try {
    out.loaded.emplace(load_scenario(file));
  } catch (const io::Interrupted&) {
    throw;
  } catch (const std::exception& error) {  // InputError, or anything else reading threw
    out.error = error.what();
  }
  return out;
}

CheckEntry check_one(const std::filesystem::path& file, const std::string& name, const ReadScenario& read,
                     const CheckOptions& options) {
  CheckEntry entry{file, name, CheckEntry::Outcome::same, {}};
  if (!read.loaded) {
    entry.outcome = CheckEntry::Outcome::invalid;
    entry.report = read.error;
    return entry;
  }
  std::optional<ScenarioRun> run;
  try {
    run = run_scenario(*read.loaded);
  } catch (const io::OutputError&) {
    throw;
  } catch (const io::Interrupted&) {
    throw;
  } catch (const std::exception& error) {  // InputError, or anything else the run threw
    entry.outcome = CheckEntry::Outcome::invalid;
    entry.report = error.what();
    return entry;
  }
  entry.name = run->name;
  const std::filesystem::path golden_path = options.golden_dir / (run->name + ".csv");
  if (options.update) {
    const std::size_t every = std::max<std::size_t>(
        1, (run->trace.row_count() + options.max_golden_rows - 1) / options.max_golden_rows);
    io::write_trace_csv(io::decimate_rows(run->trace, every), golden_path, options.golden_digits);
    entry.outcome = CheckEntry::Outcome::updated;
    return entry;
  }
  if (!std::filesystem::exists(golden_path)) {
    entry.outcome = CheckEntry::Outcome::missing_golden;
    return entry;
  }
  io::Trace golden;
  try {
    golden = io::read_trace_csv(golden_path);
  } catch (const io::InputError& error) {
    entry.outcome = CheckEntry::Outcome::invalid;
    entry.report = error.what();
    return entry;
  }
  std::size_t every = 1;
  if (golden.row_count() > 1 && run->trace.row_count() > 1) {
    const double golden_step = golden.at(1, 0) - golden.at(0, 0);
    const double run_step = run->trace.at(1, 0) - run->trace.at(0, 0);
    every = static_cast<std::size_t>(std::max(1.0, std::round(golden_step / run_step)));
  }
  io::CompareOptions compare;
  compare.overall = options.tolerance;
  const io::CompareResult result = io::compare_traces(golden, io::decimate_rows(run->trace, every), compare);
  if (!result.same) {
    entry.outcome = CheckEntry::Outcome::differ;
    entry.report = io::format_report(result, {golden_path.string(), file.string() + " (this build)", false});
  }
  return entry;
}

}  // namespace

std::vector<std::filesystem::path> find_scenarios(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  if (!std::filesystem::is_directory(dir)) {
    throw io::InputError({dir.string(), 0, 0}, "", "scenario folder not found");
  }
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    // Sweep files (*.sweep.yaml, docs/contracts.md#sweep-files) name scenarios; they are not ones.
    const std::string file_name = entry.path().filename().string();
    const bool sweep = file_name.size() > 11 && file_name.ends_with(".sweep.yaml");
    if (entry.is_regular_file() && entry.path().extension() == ".yaml" && !sweep) out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<CheckEntry> check_goldens(const CheckOptions& options) {
  const auto scenarios = find_scenarios(options.scenarios_dir);
  if (scenarios.empty()) {
    throw io::InputError({options.scenarios_dir.string(), 0, 0}, "",
                         "no scenario files (*.yaml) in this folder: nothing to check");
  }

  // Every scenario read once, first: duplicates and unknown requested names are known before any
  // run. A file that does not read may still name itself.
  std::vector<CheckEntry> entries;
  std::vector<ReadScenario> read(scenarios.size());
  std::vector<std::optional<std::string>> names(scenarios.size());
  std::map<std::string, std::vector<std::size_t>> files_of;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    read[i] = read_for_check(scenarios[i]);
    if (read[i].loaded) {
      names[i] = read[i].loaded->header().name;
    } else {
      std::string error;
      names[i] = peek_name(scenarios[i], error);
    }
    if (names[i]) files_of[*names[i]].push_back(i);
  }
  std::vector<std::string> unknown;
  for (const auto& name : options.names) {
    if (!files_of.contains(name)) unknown.push_back("'" + name + "'");
  }
  if (!unknown.empty()) {
    std::string list;
    for (const auto& name : unknown) list += (list.empty() ? "" : ", ") + name;
    throw io::InputError({"<command line>", 0, 0}, "",
                         "no scenario under " + options.scenarios_dir.string() + " is named " + list);
  }
  const std::set<std::string> wanted(options.names.begin(), options.names.end());
  std::vector<std::size_t> selected;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    if (wanted.empty() || (names[i] && wanted.contains(*names[i]))) selected.push_back(i);
  }

  if (options.update) io::create_output_folder(options.golden_dir, options.golden_dir.string());
  render::ProgressBar progress("check", selected.size());  // drawn only on a terminal
  std::size_t done = 0;
  for (const std::size_t i : selected) {
    const std::filesystem::path& file = scenarios[i];
    if (names[i] && files_of[*names[i]].size() > 1) {
      std::string others;
      for (const std::size_t j : files_of[*names[i]]) {
        if (j != i) others += (others.empty() ? "" : ", ") + scenarios[j].string();
      }
      entries.push_back({file, *names[i], CheckEntry::Outcome::duplicate_name,
                         "same name as " + others + " (they would share " +
                             (options.golden_dir / (*names[i] + ".csv")).string() + ")"});
    } else {
      entries.push_back(check_one(file, names[i].value_or(file.stem().string()), read[i], options));
    }
    progress.update(++done);
  }
  progress.finish();

  // Goldens no scenario owns: a renamed or deleted scenario leaves one behind.
  if (wanted.empty() && std::filesystem::is_directory(options.golden_dir)) {
    std::vector<std::filesystem::path> orphans;
    for (const auto& entry : std::filesystem::directory_iterator(options.golden_dir)) {
      const auto& path = entry.path();
      if (entry.is_regular_file() && path.extension() == ".csv" && !files_of.contains(path.stem().string())) {
        orphans.push_back(path);
      }
    }
    std::sort(orphans.begin(), orphans.end());
    for (const auto& path : orphans) {
      entries.push_back({path, path.stem().string(), CheckEntry::Outcome::orphan_golden,
                         "no scenario under " + options.scenarios_dir.string() + " is named '" +
                             path.stem().string() + "'"});
    }
  }
  return entries;
}

}  // namespace tss::runner
