// The fastest uniform slow-down (simulation/uniform_slowdown.hpp) on the two-link arm: the torque
// case needs k > 1 and holds its limits there but not 1 % faster; a feasible law needs none.

#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "scenario/yaml_map.hpp"
#include "simulation/manipulator_run.hpp"
#include "simulation/uniform_slowdown.hpp"

namespace tss::test {
namespace {

using namespace simulation;

scenario::ManipulatorScenario load(const char* name) {
  const auto file = std::filesystem::path(TSS_SOURCE_DIR "/scenarios/manipulator") / name;
  return scenario::read_manipulator_scenario(scenario::load_yaml_file(file), file);
}

double excess_at(const scenario::ManipulatorScenario& s, double k) {
  const auto slow = slowed_down(s, k);
  return limit_excess(slow, simulation::run_manipulator(slow).trace, {});
}

TEST(UniformSlowdown, TorqueCaseNeedsASlowerLaw) {
  const auto s = load("planar2-torque-noscale.yaml");
  const auto found = fastest_uniform_slowdown(s);
  ASSERT_TRUE(found.has_value());
  // Measured: k = 1.347 (end at 0.674 s; the TOPP-RA oracle needs 0.398 s of motion, the TSS 0.70 s to
  // within 1 % of u_f).
  std::printf("planar2-torque: fastest uniform slow-down k = %.4f, u_d reaches u_f at %.4f s\n", found->slowdown,
              found->end_time);
  EXPECT_GT(found->slowdown, 1.05);
  EXPECT_LE(excess_at(s, found->slowdown), 0);
  EXPECT_GT(excess_at(s, found->slowdown / 1.01), 0);
  EXPECT_DOUBLE_EQ(found->end_time, found->slowdown * s.time_law->end_time());
}

TEST(UniformSlowdown, PumaTorqueCase) {
  const auto s = load("puma560-torque-noscale.yaml");
  const auto found = fastest_uniform_slowdown(s);
  ASSERT_TRUE(found.has_value());
  // Measured: k = 1.108 (end at 1.441 s; oracle 0.697 s with the joints' friction, TSS 1.07 s to
  // within 1 %).
  std::printf("puma560-torque: fastest uniform slow-down k = %.4f, u_d reaches u_f at %.4f s\n", found->slowdown,
              found->end_time);
  EXPECT_GT(found->slowdown, 1.05);
}

TEST(UniformSlowdown, FeasibleLawIsLeftAlone) {
  const auto found = fastest_uniform_slowdown(load("planar2-line.yaml"));
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->slowdown, 1.0);
}

TEST(UniformSlowdown, SlowedScenarioCoversTheLaw) {
  const auto s = load("planar2-torque-noscale.yaml");
  const auto slow = slowed_down(s, 3);
  EXPECT_FALSE(slow.scaling);
  EXPECT_GE(slow.header.duration, 3 * s.time_law->end_time() + 0.3 - 1e-12);
  EXPECT_NEAR(slow.time_law->sample(3 * 0.2).u, s.time_law->sample(0.2).u, 1e-12);
  EXPECT_EQ(s.time_law->end_time(), 0.5);  // the original is untouched
}

}  // namespace
}  // namespace tss::test
