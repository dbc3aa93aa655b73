// tss sweep end to end through the real binary: the table against each run's summary.json and
// its statistics recomputed, outputs independent of --jobs, a run's trace byte-identical to
// tss run of its expanded scenario, plan/collect with GNU parallel and the Slurm script, bad
// files, and SIGINT leaving nothing behind.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <regex>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/shell.hpp"
#include "sweep/table.hpp"
#include "sweep_fixture.hpp"

extern char** environ;

namespace tss::sweep {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// 2 bases x 2 disturbances x `draws` draws of short runs.
std::string sweep_text(int draws) {
  return "name: e2e\n"
    "base: [short-noscale.yaml, short-scaled.yaml]\n"
    "draws: " + std::to_string(draws) + "\n"
    "seed: 5\n"
    "axes:\n"
    "  seed: random\n"
    "  mass_scale: {uniform: [0.9, 1.1]}\n"
    "  disturbance: [none, {steps: [{t: 0.3, joint: 1, torque: 5}], noise: {seed: 3, std: [1, 0.5], bandwidth: 20}}]\n";
}

std::string tss(const std::string& arguments) { return std::string(TSS_BINARY) + " " + arguments; }

json read_json(const fs::path& file) { return json::parse(test::read_file(file)); }

struct Workspace {
  test::TempDir dir;
  fs::path sweep;
  explicit Workspace(int draws = 2) {
    test::write_short_bases(dir);
    sweep = dir.write("e2e.sweep.yaml", sweep_text(draws));
  }
};

double figure(const json& row, const char* name) {
  return row.at(name).is_null() ? std::nan("") : row.at(name).get<double>();
}

// One sweep on one and on two workers: the same outputs byte for byte; each row holds its run's
// summary.json; the statistics are those of the rows; a kept trace is tss run's.
TEST(SweepRun, TableHoldsEachRunsSummaryTheSameForAnyJobs) {
  Workspace w;
  const fs::path one = w.dir.path() / "one", out = w.dir.path() / "two";
  ASSERT_EQ(test::shell(tss("sweep " + w.sweep.string() + " -o " + one.string() + " --jobs 1")).status, 0);
  const test::ShellResult r = test::shell(tss("sweep " + w.sweep.string() + " -o " + out.string() + " --jobs 2 --traces"));
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* file : {"table.csv", "table.json", "runs.png", "mass_scale.png", "disturbance.png"}) {
    EXPECT_EQ(test::read_file(one / "results" / file), test::read_file(out / "results" / file)) << file;
  }
  EXPECT_NE(r.output.find("sweep: 8 runs, 0 failed, 0 missing"), std::string::npos) << r.output;
  const json table = read_json(out / "results" / "table.json");
  ASSERT_EQ(table.at("runs").size(), 8u);
  EXPECT_TRUE(table.at("failed").empty());
  std::map<std::string, std::vector<double>> torque, motion;
  for (const json& row : table.at("runs")) {
    const std::string id = row.at("id");
    EXPECT_EQ(row.at("status"), "ok");
    const json summary = read_json(out / "runs" / id / "summary.json");
    EXPECT_EQ(summary.at("name"), id);
    EXPECT_EQ(figure(row, "torque_excess"), summary.at("violations").at("max").at("torque").get<double>());
    EXPECT_EQ(figure(row, "jerk_excess"), summary.at("violations").at("max").at("jerk").get<double>());
    EXPECT_EQ(figure(row, "motion_time"), summary.at("motion_time").get<double>());
    double tracking = 0;
    for (const json& e : summary.at("max_tracking_error")) tracking = std::max(tracking, e.get<double>());
    EXPECT_EQ(figure(row, "tracking_error"), tracking);
    EXPECT_FALSE(fs::exists(one / "runs" / id / "trace.csv"));  // without --traces
    torque[row.at("base")].push_back(figure(row, "torque_excess"));
    motion[row.at("base")].push_back(figure(row, "motion_time"));
    // The expanded scenario holds the row's axis values.
    const std::string scenario = test::read_file(out / "scenarios" / (id + ".yaml"));
    EXPECT_NE(scenario.find("seed: " + std::to_string(row.at("seed").get<long>())), std::string::npos) << scenario;
  }
  // Unscaled, the time law is followed: the motion ends just before 0.5 s (u within 1e-4 of
  // u_f) whatever the model error; scaled, the TSS slows it down and the torque excess is smaller.
  for (const double t : motion["short-noscale"]) EXPECT_EQ(t, motion["short-noscale"][0]);
  EXPECT_GT(motion["short-noscale"][0], 0.45);
  EXPECT_LE(motion["short-noscale"][0], 0.5);
  // (Measured with the profile method: 0.575-0.604 s; 0.67-0.71 s before its candidate of rest
  // where u_d stops, docs/tss.md#online.)
  for (const double t : motion["short-scaled"]) EXPECT_GT(t, 1.1 * motion["short-noscale"][0]);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_LT(torque["short-scaled"][i], torque["short-noscale"][i]);
  // The statistics are those of the rows.
  for (const auto& [base, values] : torque) {
    const json& s = table.at("statistics").at(base).at("torque_excess");
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(s.at("count"), 4);
    EXPECT_EQ(s.at("min").get<double>(), sorted.front());
    EXPECT_EQ(s.at("max").get<double>(), sorted.back());
    EXPECT_DOUBLE_EQ(s.at("median").get<double>(), (sorted[1] + sorted[2]) / 2);
    EXPECT_DOUBLE_EQ(s.at("p95").get<double>(), sorted[2] + 0.85 * (sorted[3] - sorted[2]));
  }
  // table.csv has the same rows.
  const std::string csv = test::read_file(out / "results" / "table.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 9);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "index,id,base,seed,mass_scale,disturbance,status,velocity_excess,acceleration_excess,jerk_excess,"
            "torque_excess,torque_rate_excess,motion_time,tracking_error,saturated_samples");
  for (const char* png : {"runs.png", "mass_scale.png", "disturbance.png"}) {
    EXPECT_EQ(test::read_file(out / "results" / png).substr(0, 8), "\x89PNG\r\n\x1a\n") << png;
  }
  EXPECT_FALSE(fs::exists(out / "results" / "seed.png"));
  // The run's trace is tss run's trace of the same expanded scenario, byte for byte.
  const std::string id = "0005-short-scaled";
  const fs::path single = w.dir.path() / "single";
  ASSERT_EQ(test::shell(tss("run " + (out / "scenarios" / (id + ".yaml")).string() + " -o " + single.string())).status, 0);
  const std::string trace = test::read_file(single / "trace.csv");
  EXPECT_GT(trace.size(), 100'000u);
  EXPECT_EQ(trace, test::read_file(out / "runs" / id / "trace.csv"));
}

TEST(SweepRun, PlanRunsWithGnuParallelAndCollectsTheSameTable) {
  Workspace w(1);  // 4 runs
  const fs::path plan = w.dir.path() / "plan", local = w.dir.path() / "local";
  ASSERT_EQ(test::shell(tss("sweep " + w.sweep.string() + " -o " + local.string())).status, 0);
  const test::ShellResult planned = test::shell(tss("sweep " + w.sweep.string() + " --plan " + plan.string()));
  ASSERT_EQ(planned.status, 0) << planned.output;
  const std::string jobs = test::read_file(plan / "jobs.txt");
  ASSERT_EQ(std::count(jobs.begin(), jobs.end(), '\n'), 4);
  // The Slurm script: valid bash, one array index per job line.
  EXPECT_EQ(test::shell("bash -n " + (plan / "sbatch.sh").string()).status, 0);
  std::smatch match;
  const std::string sbatch = test::read_file(plan / "sbatch.sh");
  ASSERT_TRUE(std::regex_search(sbatch, match, std::regex("#SBATCH --array=1-([0-9]+)\n")));
  EXPECT_EQ(match[1], "4");
  EXPECT_NE(sbatch.find("#SBATCH --job-name=tss-e2e\n"), std::string::npos) << sbatch;
  // Array task 2 runs job line 2 (run 0001).
  const test::ShellResult task = test::shell("SLURM_ARRAY_TASK_ID=2 bash " + (plan / "sbatch.sh").string());
  ASSERT_EQ(task.status, 0) << task.output;
  EXPECT_TRUE(fs::exists(plan / "runs" / "0001-short-noscale" / "summary.json"));
  // Line 1 with xargs, each line one sh -c command.
  const test::ShellResult first = test::shell("head -n 1 " + (plan / "jobs.txt").string() + " | xargs -d '\\n' -n 1 -P 2 sh -c");
  ASSERT_EQ(first.status, 0) << first.output;
  EXPECT_TRUE(fs::exists(plan / "runs" / "0000-short-noscale" / "summary.json"));
  EXPECT_FALSE(fs::exists(plan / "runs" / "0000-short-noscale" / "trace.csv"));  // tss run --no-trace
  // All of them with GNU parallel, two at a time, the jobs file as it is.
  const test::ShellResult ran = test::shell("parallel --will-cite -j 2 < " + (plan / "jobs.txt").string());
  ASSERT_EQ(ran.status, 0) << ran.output;
  const test::ShellResult collected = test::shell(tss("sweep --collect " + plan.string()));
  ASSERT_EQ(collected.status, 0) << collected.output;
  for (const char* file : {"table.csv", "table.json", "runs.png", "mass_scale.png", "disturbance.png"}) {
    EXPECT_EQ(test::read_file(plan / "results" / file), test::read_file(local / "results" / file)) << file;
  }
  // A run that did not finish is listed, and collect fails.
  fs::remove_all(plan / "runs" / "0003-short-scaled");
  const test::ShellResult partial = test::shell(tss("sweep --collect " + plan.string()));
  EXPECT_EQ(partial.status, 1) << partial.output;
  EXPECT_NE(partial.output.find("MISSING   0003-short-scaled"), std::string::npos) << partial.output;
  const json table = read_json(plan / "results" / "table.json");
  EXPECT_EQ(table.at("missing"), json::array({"0003-short-scaled"}));
  EXPECT_EQ(table.at("runs").at(3).at("status"), "missing");
  EXPECT_TRUE(table.at("runs").at(3).at("torque_excess").is_null());
  EXPECT_EQ(table.at("statistics").at("short-scaled").at("runs"), 2);
  EXPECT_EQ(table.at("statistics").at("short-scaled").at("torque_excess").at("count"), 1);
  // A summary that does not read is a failed run.
  w.dir.write("plan/runs/0000-short-noscale/summary.json", "{\"name\": ");
  const test::ShellResult failed = test::shell(tss("sweep --collect " + plan.string()));
  EXPECT_EQ(failed.status, 1) << failed.output;
  EXPECT_NE(failed.output.find("FAILED    0000-short-noscale: "), std::string::npos) << failed.output;
  EXPECT_EQ(read_json(plan / "results" / "table.json").at("failed"), json::array({"0000-short-noscale"}));
}

TEST(SweepRun, BadInputIsALocatedExit2) {
  Workspace w;
  const fs::path bad = w.dir.write("bad.sweep.yaml", "name: bad\nbase: short-scaled.yaml\naxes:\n  speed: [1, -1]\n");
  const test::ShellResult r = test::shell(tss("sweep " + bad.string() + " -o " + (w.dir.path() / "o").string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(bad.string() + ":4:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("key 'axes.speed[1]'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(w.dir.path() / "o"));
  EXPECT_EQ(test::shell(tss("sweep --collect " + w.dir.path().string())).status, 2);  // not a plan folder
  EXPECT_EQ(test::shell(tss("sweep")).status, 2);
  // A folder holding something a sweep does not write is refused, not replaced.
  fs::create_directories(w.dir.path() / "mine");
  w.dir.write("mine/notes.txt", "keep");
  const test::ShellResult refused = test::shell(tss("sweep " + w.sweep.string() + " -o " + (w.dir.path() / "mine").string()));
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.output.find("which a sweep does not write"), std::string::npos) << refused.output;
  EXPECT_EQ(test::read_file(w.dir.path() / "mine" / "notes.txt"), "keep");
}

TEST(SweepRun, SigintLeavesNothingBehind) {
  Workspace w;
  const fs::path sweep = w.dir.write("long.sweep.yaml",
                                     "name: long\nbase: short-scaled.yaml\ndraws: 200\nseed: 1\naxes:\n  seed: random\n");
  const fs::path out = w.dir.path() / "out", log = w.dir.path() / "log.txt";
  std::vector<std::string> args{TSS_BINARY, "sweep", sweep.string(), "-o", out.string(), "--jobs", "2"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, TSS_BINARY, &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  const fs::path first = out.string() + ".tmp-" + std::to_string(pid) + "/runs/0000-short-scaled/summary.json";
  const auto start = std::chrono::steady_clock::now();
  while (!fs::exists(first) && std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_TRUE(fs::exists(first)) << "the sweep never finished a run";
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << test::read_file(log);
  EXPECT_NE(test::read_file(log).find("interrupted by SIGINT"), std::string::npos) << test::read_file(log);
  fs::remove(log);
  for (const auto& entry : fs::directory_iterator(w.dir.path())) {
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(name.ends_with(".yaml")) << "left behind: " << name;
  }
}

}  // namespace
}  // namespace tss::sweep
