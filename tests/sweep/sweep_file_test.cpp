// Sweep files (docs/contracts.md#sweep-files): how the axes expand into runs, what an expanded
// scenario holds (read back with the scenario reader), and located errors for bad files.

#include <set>

#include <gtest/gtest.h>

#include "support/expect_input_error.hpp"
#include "scenario/manipulator_scenario.hpp"
#include "scenario/yaml_map.hpp"
#include "sweep/sweep_file.hpp"
#include "sweep/sweep.hpp"
#include "sweep_fixture.hpp"

namespace tss::sweep {
namespace {

const char* const kSweep =
    "name: small\n"
    "base: [short-noscale.yaml, short-scaled.yaml]\n"
    "draws: 3\n"
    "seed: 17\n"
    "axes:\n"
    "  seed: random\n"
    "  noise_scale: [1, 2]\n"
    "  mass_scale: {uniform: [0.9, 1.1]}\n";

TEST(SweepFile, ExpandsBasesListsAndDraws) {
  test::TempDir dir;
  test::write_short_bases(dir);
  const SweepSpec spec = read_sweep_file(dir.write("s.sweep.yaml", kSweep));
  ASSERT_EQ(spec.bases.size(), 2u);
  ASSERT_EQ(spec.axes.size(), 3u);
  const std::vector<RunSpec> runs = expand(spec);
  ASSERT_EQ(runs.size(), 2u * 2u * 3u);
  std::set<std::string> ids;
  for (const RunSpec& run : runs) {
    ids.insert(run.id);
    EXPECT_EQ(run.base, static_cast<std::size_t>(run.index / 6));
    EXPECT_EQ(run.values[1], (run.index / 3) % 2 == 0 ? 1.0 : 2.0) << run.id;  // the list axis, then the draws
    EXPECT_GE(run.values[2], 0.9);
    EXPECT_LE(run.values[2], 1.1);
    EXPECT_EQ(run.values[0], std::floor(run.values[0]));
    // A draw is the same for every base and list combination (paired runs).
    const RunSpec& paired = runs[static_cast<std::size_t>(run.index % 3)];
    EXPECT_EQ(run.values[0], paired.values[0]);
    EXPECT_EQ(run.values[2], paired.values[2]);
  }
  EXPECT_EQ(ids.size(), runs.size());
  EXPECT_EQ(runs[7].id, "0007-short-scaled");
  EXPECT_NE(runs[0].values[2], runs[1].values[2]);  // three different draws
  // The same file expands to the same runs.
  const std::vector<RunSpec> again = expand(read_sweep_file(dir.path() / "s.sweep.yaml"));
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(again[i].values, runs[i].values);
}

TEST(SweepFile, ExpandedScenarioHoldsTheAxisValues) {
  test::TempDir dir;
  test::write_short_bases(dir);
  const SweepSpec spec = read_sweep_file(dir.write(
      "s.sweep.yaml",
      "name: all-axes\nbase: short-scaled.yaml\naxes:\n  seed: [42]\n  noise_scale: [3]\n  mass_scale: [1.25]\n"
      "  limit_scale: [0.5]\n  speed: [2]\n"
      "  disturbance: [none, {steps: [{t: 0.2, joint: 2, torque: 1.5}]}]\n"));
  const std::vector<RunSpec> runs = expand(spec);
  ASSERT_EQ(runs.size(), 2u);
  const auto base_file = dir.path() / "short-scaled.yaml";
  const auto base = scenario::read_manipulator_scenario(scenario::load_yaml_file(base_file), base_file);
  for (const RunSpec& run : runs) {
    const auto file = dir.write(run.id + ".yaml", expanded_scenario(spec, run));
    const auto s = scenario::read_manipulator_scenario(scenario::load_yaml_file(file), file);
    EXPECT_EQ(s.header.name, run.id);
    EXPECT_EQ(s.sensor.seed, 42u);
    EXPECT_EQ(s.sensor.noise_std[1], 3 * base.sensor.noise_std[1]);
    EXPECT_EQ(s.controller.mass_scale, 1.25);
    EXPECT_EQ(s.limits.at(0).torque_max[0], 0.5 * base.limits.at(0).torque_max[0]);
    EXPECT_EQ(s.limits.at(0).jerk_min[1], 0.5 * base.limits.at(0).jerk_min[1]);
    EXPECT_DOUBLE_EQ(s.time_law->end_time(), 0.1 + 0.4 / 2);
    EXPECT_EQ(s.disturbance.empty(), run.values[5] == 0);
    EXPECT_EQ(s.model_file, std::filesystem::path(TSS_SOURCE_DIR "/models/planar2.xml"));
  }
}

// Each bad file names its line and key.
TEST(SweepFile, BadFilesAreLocatedErrors) {
  test::TempDir dir;
  test::write_short_bases(dir);
  const auto check = [&](const std::string& text, int line, const std::string& key, const std::string& words) {
    const auto file = dir.write("bad.sweep.yaml", text);
    return test::fails_at([&] { read_sweep_file(file); }, file, line, key, words);
  };
  const std::string head = "name: bad\nbase: short-scaled.yaml\naxes:\n";
  EXPECT_TRUE(check(head + "  mass_scale: [1, 0]\n", 4, "axes.mass_scale[1]", "expected a scale > 0"));
  EXPECT_TRUE(check(head + "  speeed: [1]\n", 4, "axes.speeed", "unknown key"));
  EXPECT_TRUE(check(head + "  speed: {uniform: [2, 1]}\n", 4, "axes.speed.uniform", ""));
  EXPECT_TRUE(check(head + "  seed: [1, -2]\n", 4, "axes.seed[1]", "whole number from 0 to 9007199254740992"));
  // (2^53 + 1 would run as 2^53: held as a double.)
  EXPECT_TRUE(check(head + "  seed: [9007199254740992, 9007199254740993]\n", 4, "axes.seed[1]", "(2^53)"));
  EXPECT_TRUE(check(head + "  seed: random\n", 1, "draws", "missing required key"));
  EXPECT_TRUE(check(head + "  seed: [1]\ndraws: 3\n", 5, "draws", "only for random axes"));
  EXPECT_TRUE(check(head + "  disturbance: [3]\n", 4, "axes.disturbance[0]", "a disturbance block or none"));
  EXPECT_TRUE(check(head + "  disturbance: {random_seed: {steps: []}}\n", 4, "axes.disturbance.random_seed",
                    "'noise' map"));
  EXPECT_TRUE(check("name: bad\nbase: nowhere.yaml\naxes:\n  seed: [1]\n", 2, "base", "no scenario file"));
  EXPECT_TRUE(check("name: bad\nbase: [short-scaled.yaml, short-scaled.yaml]\naxes:\n  seed: [1]\n", 2, "base",
                    "two base scenarios are named 'short-scaled'"));
  EXPECT_TRUE(check("name: a/b\nbase: short-scaled.yaml\naxes:\n  seed: [1]\n", 1, "name", "plain file name"));
  EXPECT_TRUE(check("name: bad\nbase: short-scaled.yaml\naxes: {}\n", 3, "axes", "at least one axis"));
  dir.write("filter.yaml", test::read_file(TSS_SOURCE_DIR "/scenarios/filter/test-case.yaml"));
  EXPECT_TRUE(check("name: bad\nbase: filter.yaml\naxes:\n  seed: [1]\n", 2, "base", "needs a manipulator scenario"));
  // An error in a base scenario names the base scenario's own line.
  const auto broken = dir.write("broken.yaml", test::replaced(test::read_file(dir.path() / "short-scaled.yaml"),
                                                              "kp: [400, 400]", "kp: [400]"));
  const auto file = dir.write("bad.sweep.yaml", "name: bad\nbase: broken.yaml\naxes:\n  seed: [1]\n");
  EXPECT_TRUE(test::fails_at([&] { read_sweep_file(file); }, broken, 16, "controller.kp", "actuated joints"));
}

// A value that makes an expanded scenario invalid (torque limits beyond the actuator range) is
// reported at the sweep file's axes (the line of the first), naming the run, and nothing is
// written.
TEST(SweepFile, InvalidExpandedScenarioIsReportedAtTheAxes) {
  test::TempDir dir;
  test::write_short_bases(dir);
  const auto file = dir.write("big.sweep.yaml", "name: big\nbase: short-scaled.yaml\naxes:\n  limit_scale: [1, 2]\n");
  PlanOptions options;
  options.output_dir = dir.path() / "plan";
  options.tss_executable = "tss";
  EXPECT_TRUE(test::fails_at([&] { plan_sweep(file, options); }, file, 4, "axes",
                             "run 0001-short-scaled: the expanded scenario does not read"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "plan"));
}

}  // namespace
}  // namespace tss::sweep
