#include "sweep/sweep.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/interrupt.hpp"
#include "io/json.hpp"
#include "render/progress_bar.hpp"
#include "runner/output_folder.hpp"
#include "runner/run.hpp"
#include "sweep/plots.hpp"
#include "sweep/sweep_file.hpp"
#include "sweep/table.hpp"

namespace tss::sweep {

namespace fs = std::filesystem;

namespace {

// What a sweep or plan folder may hold (so that re-running replaces it, and nothing else).
bool sweep_entry(const fs::directory_entry& entry) {
  const std::string name = entry.path().filename().string();
  if (entry.is_regular_file()) return name == "plan.json" || name == "jobs.txt" || name == "sbatch.sh";
  return entry.is_directory() && (name == "scenarios" || name == "runs" || name == "results" || name == "logs");
}

bool results_entry(const fs::directory_entry& entry) {
  const fs::path& p = entry.path();
  return entry.is_regular_file() &&
         (p.filename() == "table.csv" || p.filename() == "table.json" || p.extension() == ".png");
}

// A word for a POSIX shell, quoted so that spaces and specials in paths survive.
std::string shell_word(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Slurm reads #SBATCH lines without a shell: a job name of plain characters only.
std::string job_name(const std::string& sweep_name) {
  std::string out = "tss-";
  for (const char c : sweep_name) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
    out += plain ? c : '_';
  }
  return out;
}

// An expanded scenario that does not read is a problem of the sweep file: reported at its axes.
io::InputError expanded_error(const SweepSpec& spec, const RunSpec& run, const io::InputError& error) {
  return io::InputError(spec.axes_where, "axes", "run " + run.id + ": the expanded scenario does not read: " + error.what());
}

// plan.json: what collect needs to rebuild the table without the sweep file.
void write_plan(const SweepSpec& spec, const std::vector<RunSpec>& runs, const fs::path& file) {
  io::AtomicFile out(file);
  io::JsonWriter head;
  head.begin_object();
  head.value("sweep", spec.name);
  head.value("sweep_file", spec.file.string());
  head.begin_array("bases");
  for (const BaseScenario& base : spec.bases) {
    head.begin_object();
    head.value("name", base.name);
    head.value("file", base.file.string());
    head.end_object();
  }
  head.end_array();
  head.begin_array("axes");
  for (const AxisSpec& axis : spec.axes) {
    head.begin_object();
    head.value("name", axis_name(axis.axis));
    head.value("random", axis.random);
    head.value("low", axis.low);
    head.value("high", axis.high);
    head.end_object();
  }
  head.end_array();
  // The object stays open: the runs follow, one a line, written as they are made.
  out.write(head.str() + ",\n  \"runs\": [");
  for (const RunSpec& run : runs) {
    io::JsonWriter row;
    row.begin_object();
    row.value("index", run.index);
    row.value("id", run.id);
    row.value("base", static_cast<long>(run.base));
    row.begin_array("values");
    for (const double v : run.values) row.value(v);
    row.end_array();
    row.end_object();
    std::string line = row.str();
    std::erase(line, '\n');
    out.write((run.index == 0 ? "\n    " : ",\n    ") + line);
  }
  out.write("\n  ]\n}\n");
  out.commit();
}

struct Plan {
  SweepSpec spec;
  std::vector<RunSpec> runs;
};

Plan read_plan(const fs::path& dir) {
  const fs::path file = dir / "plan.json";
  std::ifstream in(file);
  if (!in) throw io::InputError({file.string(), 0, 0}, "", "not a sweep plan folder: no readable plan.json");
  Plan plan;
  try {
    const nlohmann::json json = nlohmann::json::parse(in);
    plan.spec.file = json.at("sweep_file").get<std::string>();
    plan.spec.name = json.at("sweep").get<std::string>();
    for (const auto& base : json.at("bases")) {
      plan.spec.bases.push_back({base.at("file").get<std::string>(), base.at("name").get<std::string>(), {}});
    }
    for (const auto& axis : json.at("axes")) {
      AxisSpec spec;
      const std::string name = axis.at("name").get<std::string>();
      bool known = false;
      for (const Axis a : kAxes) {
        if (name == axis_name(a)) spec.axis = a, known = true;
      }
      if (!known) throw std::runtime_error("unknown axis '" + name + "'");
      spec.random = axis.at("random").get<bool>();
      spec.low = axis.at("low").get<double>();
      spec.high = axis.at("high").get<double>();
      plan.spec.axes.push_back(spec);
    }
    for (const auto& row : json.at("runs")) {
      RunSpec run;
      run.index = row.at("index").get<long>();
      run.id = row.at("id").get<std::string>();
      run.base = row.at("base").get<std::size_t>();
      for (const auto& v : row.at("values")) run.values.push_back(v.is_number() ? v.get<double>() : 0.0);
      if (run.base >= plan.spec.bases.size() || run.values.size() != plan.spec.axes.size() ||
          run.index != static_cast<long>(plan.runs.size())) {
        throw std::runtime_error("run " + run.id + " does not match the plan's bases and axes");
      }
      plan.runs.push_back(std::move(run));
    }
  } catch (const std::exception& error) {
    throw io::InputError({file.string(), 0, 0}, "", std::string("not a sweep plan: ") + error.what());
  }
  return plan;
}

std::vector<fs::path> write_results(const SweepSpec& spec, Table& table, const fs::path& dir) {
  std::vector<fs::path> files = table.finish();
  for (const fs::path& png : write_box_plots(spec, table.kept(), dir)) files.push_back(png);
  return files;
}

// The runs on worker threads, the rows written by the calling thread in run order. A worker
// starts run i only while i is fewer than `window` runs ahead of the last row written, so the
// results held at once are bounded by the runs in flight, not by the sweep.
void run_all(const SweepSpec& spec, const std::vector<RunSpec>& runs, const fs::path& staging, unsigned jobs,
             bool traces, Table& table) {
  std::mutex mutex;
  std::condition_variable changed;
  std::size_t next = 0, written = 0;
  const std::size_t window = 4 * static_cast<std::size_t>(jobs);
  std::map<std::size_t, RunResult> done;
  std::exception_ptr stop;  // an interruption or an expanded scenario that does not read

  // Ends the sweep: the first reason wins, the other workers stop before their next run.
  const auto stop_with = [&](std::exception_ptr reason) {
    std::lock_guard lock(mutex);
    if (!stop) stop = std::move(reason);
    changed.notify_all();
  };
  const auto worker = [&] {
    try {
      while (true) {
        std::size_t i = 0;
        std::string text;
        {
          std::unique_lock lock(mutex);
          changed.wait(lock, [&] { return stop || next >= runs.size() || next < written + window; });
          if (stop || next >= runs.size()) return;
          i = next++;
          text = expanded_scenario(spec, runs[i]);  // under the lock: the base documents are shared
        }
        const RunSpec& run = runs[i];
        RunResult result;
        try {
          const fs::path scenario = staging / "scenarios" / (run.id + ".yaml");
          io::write_file_atomically(scenario, text);
          runner::RunOptions options;
          options.output_dir = staging / "runs" / run.id;
          options.trace = traces;
          runner::run_scenario_file(scenario, options);
          result = read_run_summary(options.output_dir / "summary.json");
        } catch (const io::InputError& error) {
          stop_with(std::make_exception_ptr(expanded_error(spec, run, error)));
          return;
        } catch (const io::Interrupted&) {
          throw;
        } catch (const std::exception& error) {  // this run failed (e.g. its folder): the others go on
          result.status = RunStatus::failed;
          result.message = error.what();
          result.figures.fill(std::numeric_limits<double>::quiet_NaN());
        }
        std::lock_guard lock(mutex);
        done.emplace(i, std::move(result));
        changed.notify_all();
      }
    } catch (...) {  // an interruption, or a failure outside a run
      stop_with(std::current_exception());
    }
  };

  std::vector<std::thread> threads;
  render::ProgressBar bar("sweep", runs.size());
  {
    struct Joiner {  // joins the workers however this scope is left
      std::vector<std::thread>& threads;
      ~Joiner() {
        for (auto& t : threads) t.join();
      }
    } joiner{threads};
    for (unsigned j = 0; j < jobs; ++j) threads.emplace_back(worker);
    std::unique_lock lock(mutex);
    while (written < runs.size()) {
      changed.wait_for(lock, std::chrono::milliseconds(200), [&] { return stop || done.contains(written); });
      if (!stop && io::interrupt_signal() != 0) stop = std::make_exception_ptr(io::Interrupted(io::interrupt_signal()));
      if (stop) break;
      while (done.contains(written)) {
        const RunResult result = std::move(done.at(written));
        done.erase(written);
        lock.unlock();
        table.add(runs[written], result);
        lock.lock();
        ++written;
        changed.notify_all();
      }
      bar.update(written);
    }
    changed.notify_all();
  }
  if (stop) std::rethrow_exception(stop);
  bar.finish();
}

fs::path absolute_dir(const fs::path& dir) {
  fs::path out = fs::absolute(dir).lexically_normal();
  if (out.filename().empty()) out = out.parent_path();
  return out;
}

}  // namespace

SweepReport run_sweep(const fs::path& sweep_file, const SweepOptions& options) {
  const SweepSpec spec = read_sweep_file(sweep_file);
  const std::vector<RunSpec> runs = expand(spec);
  const fs::path dir = options.output_dir.empty() ? fs::path("results") / "sweeps" / spec.name : options.output_dir;
  unsigned jobs = options.jobs != 0 ? options.jobs : std::thread::hardware_concurrency();
  if (jobs == 0) jobs = 1;
  runner::OutputFolder folder(dir, sweep_entry, "a sweep");
  const fs::path& staging = folder.staging();
  SweepReport report;
  report.output_dir = folder.target();
  report.runs = static_cast<long>(runs.size());
  for (const char* sub : {"scenarios", "runs", "results"}) fs::create_directory(staging / sub);
  write_plan(spec, runs, staging / "plan.json");
  {
    Table table(spec, staging / "results");
    run_all(spec, runs, staging, jobs, options.traces, table);
    for (const fs::path& file : write_results(spec, table, staging / "results")) {
      report.files.push_back(folder.target() / "results" / file.filename());
    }
    report.failed = table.failed();
  }
  io::throw_if_interrupted();
  folder.commit();
  return report;
}

SweepReport plan_sweep(const fs::path& sweep_file, const PlanOptions& options) {
  const SweepSpec spec = read_sweep_file(sweep_file);
  const std::vector<RunSpec> runs = expand(spec);
  runner::OutputFolder folder(options.output_dir, sweep_entry, "a sweep plan");
  const fs::path& staging = folder.staging();
  const fs::path final_dir = folder.target();
  for (const char* sub : {"scenarios", "runs", "logs"}) fs::create_directory(staging / sub);
  write_plan(spec, runs, staging / "plan.json");
  io::AtomicFile jobs(staging / "jobs.txt");
  render::ProgressBar bar("plan", runs.size());
  for (const RunSpec& run : runs) {
    io::throw_if_interrupted();
    const fs::path scenario = staging / "scenarios" / (run.id + ".yaml");
    io::write_file_atomically(scenario, expanded_scenario(spec, run));
    try {
      runner::validate_scenario_file(scenario);
    } catch (const io::InputError& error) {
      throw expanded_error(spec, run, error);
    }
    std::string line = shell_word(options.tss_executable.string()) + " run " +
                       shell_word((final_dir / "scenarios" / (run.id + ".yaml")).string()) + " -o " +
                       shell_word((final_dir / "runs" / run.id).string());
    if (!options.traces) line += " --no-trace";
    jobs.write(line + "\n");
    bar.update(static_cast<std::size_t>(run.index) + 1);
  }
  jobs.commit();
  const std::string count = std::to_string(runs.size());
  io::write_file_atomically(
      staging / "sbatch.sh",
      "#!/bin/bash\n"
      "# Slurm job array over jobs.txt (written by tss sweep --plan): array task i runs line i.\n"
      "# Submit with: sbatch " + shell_word((final_dir / "sbatch.sh").string()) + "\n"
      "# (Slurm's MaxArraySize, 1001 by default, may need raising for more jobs.)\n"
      "#SBATCH --job-name=" + job_name(spec.name) + "\n"
      "#SBATCH --array=1-" + count + "\n"
      "#SBATCH --ntasks=1\n"
      "#SBATCH --cpus-per-task=1\n"
      "#SBATCH --output=" + (final_dir / "logs" / "%A_%a.out").string() + "\n"
      "set -euo pipefail\n"
      "line=$(sed -n \"${SLURM_ARRAY_TASK_ID}p\" " + shell_word((final_dir / "jobs.txt").string()) + ")\n"
      "exec bash -c \"$line\"\n");
  fs::permissions(staging / "sbatch.sh", fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
  bar.finish();
  io::throw_if_interrupted();
  folder.commit();
  SweepReport report;
  report.output_dir = final_dir;
  report.runs = static_cast<long>(runs.size());
  for (const char* file : {"plan.json", "jobs.txt", "sbatch.sh"}) report.files.push_back(final_dir / file);
  return report;
}

SweepReport collect_sweep(const fs::path& plan_dir) {
  const fs::path dir = absolute_dir(plan_dir);
  const Plan plan = read_plan(dir);
  runner::OutputFolder folder(dir / "results", results_entry, "sweep --collect");
  SweepReport report;
  report.output_dir = folder.target();
  report.runs = static_cast<long>(plan.runs.size());
  Table table(plan.spec, folder.staging());
  for (const RunSpec& run : plan.runs) {
    io::throw_if_interrupted();
    const fs::path summary = dir / "runs" / run.id / "summary.json";
    RunResult result;
    result.figures.fill(std::numeric_limits<double>::quiet_NaN());
    if (fs::is_regular_file(summary)) {
      try {
        result = read_run_summary(summary);
      } catch (const std::runtime_error& error) {
        result.status = RunStatus::failed;
        result.message = error.what();
      }
    }
    table.add(run, result);
  }
  for (const fs::path& file : write_results(plan.spec, table, folder.staging())) {
    report.files.push_back(folder.target() / file.filename());
  }
  report.failed = table.failed();
  report.missing = table.missing();
  io::throw_if_interrupted();
  folder.commit();
  return report;
}

}  // namespace tss::sweep
