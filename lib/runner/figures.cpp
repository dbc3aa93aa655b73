#include "runner/figures.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <system_error>
#include <thread>

#include <yaml-cpp/yaml.h>

#include "filter/factory.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/output_error.hpp"
#include "plots/phase_plane_figure.hpp"
#include "plots/thesis_figures.hpp"
#include "render/progress_bar.hpp"
#include "runner/check.hpp"
#include "runner/filter_run.hpp"
#include "runner/run.hpp"
#include "scenario/yaml_map.hpp"

namespace tss::runner {

namespace {

namespace fs = std::filesystem;

struct FigureJob {
  std::string name;
  std::string file;                                   // in the output folder
  std::function<void(const fs::path& path)> write;  // makes and writes the file
};

// A filter scenario, read once for every job that uses it.
std::shared_ptr<const scenario::FilterScenario> read_filter(const fs::path& file) {
  return std::make_shared<const scenario::FilterScenario>(
      scenario::read_filter_scenario(scenario::load_yaml_file(file), file));
}

// A filter scenario's figure: its four panels for the given filters.
void write_filter_figure(const scenario::FilterScenario& s, const std::vector<std::string>& filters,
                         const std::string& jerk_title, const fs::path& out) {
  plots::write_filter_figure(run_filter_scenario(s).trace, filters, jerk_title, out);
}

// Two YAML documents equal except for the keys `name` and `scaling` of the root mapping.
bool same_nodes(const YAML::Node& a, const YAML::Node& b, bool root) {
  if (a.Type() != b.Type()) return false;
  switch (a.Type()) {
    case YAML::NodeType::Scalar: return a.Scalar() == b.Scalar();
    case YAML::NodeType::Sequence:
      if (a.size() != b.size()) return false;
      for (std::size_t i = 0; i < a.size(); ++i) {
        if (!same_nodes(a[i], b[i], false)) return false;
      }
      return true;
    case YAML::NodeType::Map: {
      std::map<std::string, YAML::Node> left, right;
      for (const auto& entry : a) left.emplace(entry.first.Scalar(), entry.second);
      for (const auto& entry : b) right.emplace(entry.first.Scalar(), entry.second);
      if (root) {
        for (const char* key : {"name", "scaling"}) {
          left.erase(key);
          right.erase(key);
        }
      }
      if (left.size() != right.size()) return false;
      for (const auto& [key, value] : left) {
        const auto other = right.find(key);
        if (other == right.end() || !same_nodes(value, other->second, false)) return false;
      }
      return true;
    }
    default: return true;
  }
}

// A manipulator scenario, parsed once: its document (to find pairs) and the scenario read from it.
struct ManipulatorFile {
  YAML::Node document;
  std::shared_ptr<const LoadedScenario> loaded;
  const scenario::ManipulatorScenario& scenario() const {
    return std::get<scenario::ManipulatorScenario>(loaded->scenario);
  }
};

std::vector<ManipulatorFile> manipulator_files(const fs::path& dir) {
  std::vector<ManipulatorFile> files;
  if (!fs::is_directory(dir)) return files;
  for (const fs::path& file : find_scenarios(dir)) {
    const scenario::YamlMap root = scenario::load_yaml_file(file);
    YAML::Node document = YAML::Clone(root.document());  // before reading: look-ups must not show in it
    auto loaded = std::make_shared<const LoadedScenario>(load_scenario(root, file));
    if (!std::holds_alternative<scenario::ManipulatorScenario>(loaded->scenario)) continue;
    files.push_back({std::move(document), std::move(loaded)});
  }
  return files;
}

// A ch.2 figure of the runs of files, labelled by whether they scale and with which method.
void write_scaling_figure(const std::vector<ManipulatorFile>& files, const fs::path& out) {
  std::vector<ScenarioRun> runs;
  for (const ManipulatorFile& file : files) runs.push_back(run_scenario(*file.loaded));
  std::vector<plots::ScalingColumn> columns;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const scenario::ManipulatorScenario& s = files[i].scenario();
    const std::string label = !s.scaling ? std::string("without scaling")
                                         : std::string("with scaling, ") + scaling::method_name(s.scaling_settings.method) + " method";
    columns.push_back({runs[i].trace, s, label});
  }
  plots::write_scaling_figure(columns, out);
}

// A figure that more than one job writes: made by the first, whose file the others copy.
class OnceFigure {
 public:
  explicit OnceFigure(std::function<void(const fs::path&)> make) : make_(std::move(make)) {}
  void write(const fs::path& out) {
    if (!made_.empty() && made_ != out) {
      std::ifstream in(made_, std::ios::binary);
      const std::string bytes(std::istreambuf_iterator<char>(in), {});
      if (in && !bytes.empty()) {
        io::write_file_atomically(out, bytes);
        return;
      }
    }
    make_(out);  // the first, or the file made before is gone
    made_ = out;
  }

 private:
  std::function<void(const fs::path&)> make_;
  fs::path made_;
};

// The same file with its TSS's method set.
ManipulatorFile with_method(const ManipulatorFile& file, scaling::ScalingMethod method) {
  LoadedScenario loaded = *file.loaded;
  std::get<scenario::ManipulatorScenario>(loaded.scenario).scaling_settings.method = method;
  return {file.document, std::make_shared<const LoadedScenario>(std::move(loaded))};
}

std::string without_suffix(const std::string& name, const std::string& suffix) {
  if (name.size() > suffix.size() &&
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
    return name.substr(0, name.size() - suffix.size());
  }
  return name;
}

std::vector<FigureJob> plan(const fs::path& scenarios_dir) {
  std::vector<FigureJob> jobs;
  const fs::path table = scenarios_dir / "filter" / "table-1-1.yaml";
  const fs::path test_case = scenarios_dir / "filter" / "test-case.yaml";
  if (fs::exists(table)) {
    jobs.push_back({"fig-1-16", "fig-1-16.png", [s = read_filter(table)](const fs::path& out) {
                      write_filter_figure(*s, {"zm2002", "proposed"}, "jerk d3x/dt3", out);
                    }});
  }
  const auto test_case_scenario = fs::exists(test_case) ? read_filter(test_case) : nullptr;
  if (test_case_scenario) {
    jobs.push_back({"fig-1-17", "fig-1-17.png", [s = test_case_scenario](const fs::path& out) {
                      write_filter_figure(*s, {"proposed"}, "jerk u", out);
                    }});
  }

  const std::vector<ManipulatorFile> files = manipulator_files(scenarios_dir / "manipulator");
  std::vector<bool> paired(files.size(), false);
  for (std::size_t a = 0; a < files.size(); ++a) {
    if (files[a].scenario().scaling) continue;
    for (std::size_t b = 0; b < files.size(); ++b) {
      if (paired[b] || !files[b].scenario().scaling || !same_nodes(files[a].document, files[b].document, true)) {
        continue;
      }
      paired[a] = paired[b] = true;
      const std::string name = "fig-2-" + without_suffix(files[a].scenario().header.name, "-noscale");
      // The same pair with each TSS method: fig-2-<base>-profile, which an earlier default
      // (reactive) made the other method's, and fig-2-<base>-reactive where the scenario picks
      // the profile method. Where the scenario picks the profile method, fig-2-<base> and
      // fig-2-<base>-profile are one figure: made once, copied for the other.
      const auto main_figure = std::make_shared<OnceFigure>([unscaled = files[a], scaled = files[b]](const fs::path& out) {
        write_scaling_figure({unscaled, scaled}, out);
      });
      const bool picks_profile = files[b].scenario().scaling_settings.method == scaling::ScalingMethod::profile;
      const auto profile_figure =
          picks_profile ? main_figure
                        : std::make_shared<OnceFigure>([unscaled = files[a],
                                                        scaled = with_method(files[b], scaling::ScalingMethod::profile)](
                                                           const fs::path& out) { write_scaling_figure({unscaled, scaled}, out); });
      jobs.push_back({name, name + ".png", [main_figure](const fs::path& out) { main_figure->write(out); }});
      jobs.push_back({name + "-profile", name + "-profile.png",
                      [profile_figure](const fs::path& out) { profile_figure->write(out); }});
      if (picks_profile) {
        jobs.push_back({name + "-reactive", name + "-reactive.png",
                        [unscaled = files[a], scaled = with_method(files[b], scaling::ScalingMethod::reactive)](
                            const fs::path& out) { write_scaling_figure({unscaled, scaled}, out); }});
      }
      // The phase plane where the limits stay as they start (the oracle and the profile are
      // made for the limits at t = 0).
      if (files[b].scenario().limits.size() == 1) {
        const std::string pair = without_suffix(files[a].scenario().header.name, "-noscale");
        jobs.push_back({"phase-plane-" + pair, "phase-plane-" + pair + ".png", [scaled = files[b], pair](const fs::path& out) {
                          plots::write_phase_plane_figure(simulation::phase_plane(scaled.scenario()),
                                                          pair + ": u' against u", out);
                        }});
      }
      break;
    }
  }
  // Without any pair, ch.2 still gets a figure: each manipulator scenario alone.
  const bool any_pair = std::find(paired.begin(), paired.end(), true) != paired.end();
  for (std::size_t i = 0; i < files.size() && !any_pair; ++i) {
    const std::string name = "fig-2-" + files[i].scenario().header.name;
    jobs.push_back({name, name + ".png", [file = files[i]](const fs::path& out) { write_scaling_figure({file}, out); }});
  }

  if (test_case_scenario) {
    jobs.push_back({"timing", "timing.md", [s = test_case_scenario](const fs::path& out) {
                      const std::string text = timing_markdown(*s, measure_filter_timing(*s));
                      io::write_file_atomically(out, text);
                    }});
  }
  return jobs;
}

std::string cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      const std::size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  }
  return "unknown CPU";
}

std::string compiler() {
#if defined(__clang__)
  std::string name = "Clang " __clang_version__;
#elif defined(__GNUC__)
  std::string name = "GCC " __VERSION__;
#else
  std::string name = "unknown compiler";
#endif
#ifdef NDEBUG
  return name + ", optimised build (NDEBUG)";
#else
  return name + ", debug build (assertions on)";
#endif
}

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

}  // namespace

std::vector<std::string> figure_names(const fs::path& scenarios_dir) {
  std::vector<std::string> names;
  for (const FigureJob& job : plan(scenarios_dir)) names.push_back(job.name);
  return names;
}

std::vector<fs::path> write_figures(const FiguresOptions& options) {
  std::vector<FigureJob> jobs = plan(options.scenarios_dir);
  if (!options.names.empty()) {
    std::vector<FigureJob> chosen;
    for (const std::string& wanted : options.names) {
      const std::string name = fs::path(wanted).stem().string();
      const auto found = std::find_if(jobs.begin(), jobs.end(),
                                      [&](const FigureJob& job) { return job.name == name; });
      if (found == jobs.end()) {
        std::string known;
        for (const FigureJob& job : jobs) known += (known.empty() ? "" : ", ") + job.name;
        throw io::InputError({"<command line>", 0, 0}, "figures",
                             "unknown figure '" + wanted + "' (known: " + known + ")");
      }
      if (std::none_of(chosen.begin(), chosen.end(),
                       [&](const FigureJob& job) { return job.name == name; })) {
        chosen.push_back(*found);
      }
    }
    jobs = std::move(chosen);
  }

  io::create_output_folder(options.output_dir, options.output_dir.string());
  std::vector<fs::path> written;
  render::ProgressBar progress("figures", jobs.size());
  for (const FigureJob& job : jobs) {
    const fs::path path = options.output_dir / job.file;
    job.write(path);
    written.push_back(path);
    progress.update(written.size());
  }
  progress.finish();
  return written;
}

std::vector<FilterTiming> measure_filter_timing(const scenario::FilterScenario& s, int repetitions,
                                                long batch_steps) {
  const double T = s.header.sample_time;
  const long samples = s.header.sample_count();
  std::vector<filter::Reference> references;
  std::vector<filter::Bounds> bounds;
  references.reserve(static_cast<std::size_t>(samples));
  bounds.reserve(static_cast<std::size_t>(samples));
  for (long k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * T;
    references.push_back(s.reference_at(t));
    bounds.push_back(s.bounds.at(t));
  }

  std::vector<FilterTiming> timings;
  double checksum = 0;  // keeps the steps observable
  for (const std::string& name : s.filters) {
    std::vector<double> per_step;
    double total_ns = 0;
    for (int r = 0; r < repetitions; ++r) {
      const auto filter = filter::make_filter(name, T, s.initial);
      for (long first = 0; first + batch_steps <= samples; first += batch_steps) {
        const auto start = std::chrono::steady_clock::now();
        for (long k = first; k < first + batch_steps; ++k) {
          const auto i = static_cast<std::size_t>(k);
          checksum += filter->step(references[i], bounds[i]).jerk;
        }
        const auto end = std::chrono::steady_clock::now();
        const double ns = std::chrono::duration<double, std::nano>(end - start).count();
        total_ns += ns;
        per_step.push_back(ns / static_cast<double>(batch_steps));
      }
    }
    FilterTiming timing{name, 0, 0, batch_steps, static_cast<long>(per_step.size())};
    if (!per_step.empty()) {
      const auto middle = per_step.begin() + static_cast<std::ptrdiff_t>(per_step.size() / 2);
      std::nth_element(per_step.begin(), middle, per_step.end());
      timing.median_ns = *middle;
      timing.mean_ns = total_ns / static_cast<double>(per_step.size() * static_cast<std::size_t>(batch_steps));
    }
    timings.push_back(timing);
  }
  volatile double sink = checksum;
  static_cast<void>(sink);
  return timings;
}

std::string timing_markdown(const scenario::FilterScenario& s,
                            const std::vector<FilterTiming>& timings) {
  std::string md = "# Filter evaluation time per sample\n\n";
  md += "Measured by `tss figures` on " + cpu_model() + " (" +
        std::to_string(std::thread::hardware_concurrency()) + " logical CPUs), " + compiler() +
        ".\n\n";
  md += "| filter | median per sample | mean per sample | thesis, mean (Intel Core2 Duo @ 3.00 GHz) |\n";
  md += "|---|---:|---:|---:|\n";
  for (const FilterTiming& t : timings) {
    md += "| " + t.filter + " | " + format("%.3f µs", t.median_ns * 1e-3) + " | " +
          format("%.3f µs", t.mean_ns * 1e-3) + " | " +
          (t.filter == "proposed" ? "5.24 µs" : "—") + " |\n";
  }
  const long batches = timings.empty() ? 0 : timings.front().batches;
  const long steps = timings.empty() ? 0 : timings.front().batch_steps;
  md += "\nScenario `" + s.header.name + "` (" + std::to_string(s.header.sample_count()) +
        " samples, T = " + format("%g", s.header.sample_time) + " s), each filter run " +
        std::to_string(steps > 0 ? batches / (s.header.sample_count() / steps) : 0) +
        " times from its start; `step()` timed with `std::chrono::steady_clock` in " +
        std::to_string(batches) + " batches of " + std::to_string(steps) +
        " consecutive samples, references and bounds computed beforehand. The median is over "
        "the batches' mean time per step; the mean is over every timed step (batches where the "
        "filter rests on the reference are much cheaper than transients). The thesis reports an average for its filter only "
        "(the baseline zm2002 is the sampled continuous-time law of Zanasi and Morselli, 2002).\n";
  return md;
}

}  // namespace tss::runner
