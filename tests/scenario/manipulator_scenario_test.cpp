// Reading manipulator scenarios: a valid file, and bad ones that must throw io::InputError
// naming the file, the line and the key.

#include <fstream>

#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "support/scenario_files.hpp"

namespace tss {
namespace {

using testing::error_of;
using testing::expect_error;
using testing::load_scenario;
using testing::planar2_yaml;
using testing::replace;



TEST(ManipulatorScenario, ReadsAValidScenario) {
  const auto s = load_scenario("valid", planar2_yaml());
  EXPECT_EQ(s.header.name, "planar2-test");
  EXPECT_EQ(s.dof(), 2);
  EXPECT_EQ(s.physics_substeps, 4);
  EXPECT_EQ(s.path_type, "line");
  EXPECT_EQ(s.time_law_type, "quintic");
  EXPECT_DOUBLE_EQ(s.time_law->end_time(), 1.6);
  EXPECT_EQ(s.initial[0], -1.2);  // default: the path start
  EXPECT_EQ(s.limits.at(0).torque_min[1], -20.0);
  EXPECT_EQ(s.limits.at(0).torque_max[1], 20.0);
  EXPECT_FALSE(s.scaling);
  EXPECT_EQ(s.estimator.measurement_variance[0], 0.0);
}

TEST(ManipulatorScenario, ModelPathIsRelativeToTheScenarioFile) {
  const std::string text = replace(planar2_yaml(), "model: " + testing::model_path("planar2").string(),
                                   "model: ../planar2.xml");
  const auto dir = testing::write_scenario("relative", "x").parent_path() / "sub";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(testing::model_path("planar2"), dir.parent_path() / "planar2.xml",
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir / "s.yaml") << text;
  const auto s = scenario::read_manipulator_scenario(scenario::load_yaml_file(dir / "s.yaml"), dir / "s.yaml");
  EXPECT_EQ(s.model->nu, 2);
}

TEST(ManipulatorScenario, MissingModelFile) {
  const std::string text = replace(planar2_yaml(), testing::model_path("planar2").string(), "/nonexistent/arm.xml");
  expect_error("missing-model", text, "model", 5, "cannot load MuJoCo model '/nonexistent/arm.xml'");
}

TEST(ManipulatorScenario, BrokenModelFileReportsMuJoCosMessage) {
  const auto broken = testing::write_scenario("broken-model-xml", "").parent_path() / "broken.xml";
  std::ofstream(broken) << "<mujoco><worldbody><body><joint type=\"hinge\"/></body></worldbody>";
  const std::string text = replace(planar2_yaml(), testing::model_path("planar2").string(), broken.string());
  const io::InputError e = error_of("broken-model", text);
  EXPECT_EQ(e.key(), "model");
  EXPECT_EQ(e.where().line, 5);
  EXPECT_NE(std::string(e.what()).find("XML"), std::string::npos) << e.what();
}

TEST(ManipulatorScenario, WrongNumberOfJointsInLimits) {
  const std::string text = replace(planar2_yaml(), "velocity:     [[-2.5, 2.5], [-3.0, 3.0]]", "velocity:     [[-2.5, 2.5]]");
  expect_error("joints-limits", text, "limits.velocity", 26, "the model has 2 actuated joints, found 1");
}

TEST(ManipulatorScenario, WrongNumberOfJointsInGains) {
  const std::string text = replace(planar2_yaml(), "kp: [400, 400]", "kp: [400, 400, 400]");
  expect_error("joints-gains", text, "controller.kp", 14, "the model has 2 actuated joints, found 3");
}

TEST(ManipulatorScenario, PathOutsideTheJointRange) {
  const std::string text = replace(planar2_yaml(), "end: [0.6, -0.4]", "end: [0.6, -3.2]");
  expect_error("range", text, "path", 18, "leaves the range of joint 2");
}

TEST(ManipulatorScenario, NegativeNoise) {
  testing::Planar2Options options;
  options.noise_std = -1e-4;
  expect_error("noise", planar2_yaml(options), "sensor.noise_std", 8, "negative");
}

TEST(ManipulatorScenario, LowerBoundAboveUpper) {
  const std::string text = replace(planar2_yaml(), "[-50, 50]", "[50, -50]");
  expect_error("lower-upper", text, "limits.torque[0]", 29, "exceeds upper bound");
}

TEST(ManipulatorScenario, NonFiniteNumber) {
  const std::string text = replace(planar2_yaml(), "kd: [40, 40]", "kd: [40, .nan]");
  expect_error("nan", text, "controller.kd[1]", 15, "finite");
}

TEST(ManipulatorScenario, UnknownKey) {
  const std::string text = replace(planar2_yaml(), "  seed: 7\n", "  seed: 7\n  sede: 8\n");
  expect_error("unknown", text, "sensor.sede", 11, "unknown key");
}

// Seeds span the generators' range (the random-path tests draw them from a 64-bit engine), and
// nothing beyond it.
TEST(ManipulatorScenario, SeedsSpanTheGeneratorsRange) {
  const auto s = load_scenario("seed-max", replace(planar2_yaml(), "  seed: 7\n", "  seed: 18446744073709551615\n"));
  EXPECT_EQ(s.sensor.seed, 18446744073709551615ull);
  for (const char* bad : {"-1", "18446744073709551616", "7.5", "seven", "0x10"}) {
    expect_error("seed-bad", replace(planar2_yaml(), "  seed: 7\n", std::string("  seed: ") + bad + "\n"),
                 "sensor.seed", 10, "whole number in [0, 18446744073709551615]");
  }
}

TEST(ManipulatorScenario, WrongType) {
  const std::string text = replace(planar2_yaml(), "physics_substeps: 4", "physics_substeps: four");
  expect_error("type", text, "physics_substeps", 6, "whole number");
}

TEST(ManipulatorScenario, MissingKey) {
  const std::string text = replace(planar2_yaml(), "  travel_time: 1.5\n", "");
  expect_error("missing", text, "time_law", 22, "missing required key 'time_law.travel_time'");
}

TEST(ManipulatorScenario, ScalingNeedsStrictKinematicLimits) {
  std::string text = replace(planar2_yaml(), "scaling: false", "scaling: true");
  text = replace(text, "[-2.5, 2.5]", "[0, 2.5]");
  expect_error("scaling-strict", text, "limits", 26, "lower < 0 < upper");
}

TEST(ManipulatorScenario, ScalingOptionsAreChecked) {
  std::string text = replace(planar2_yaml(), "scaling: false",
                             "scaling: true\nscaling_options: {braking_deceleration: -1}");
  expect_error("scaling-options", text, "scaling_options.braking_deceleration", 32, "positive");
  text = replace(planar2_yaml(), "scaling: false", "scaling: true\nscaling_options: {colour: 1}");
  expect_error("scaling-unknown", text, "scaling_options.colour", 32, "unknown key");
  // A jerk bound the scaling filter cannot resolve against its acceleration range.
  text = replace(planar2_yaml(), "scaling: false", "scaling: true\nscaling_options: {max_jerk: 1e20}");
  expect_error("scaling-jerk", text, "scaling_options.max_jerk", 32, "2 max_acceleration");
}

TEST(ManipulatorScenario, LimitChangesKeepWhatTheyLeaveOut) {
  const std::string text = replace(planar2_yaml(), "scaling: false",
                                   "limit_changes:\n  - {t: 1.0, velocity: [[-1, 1], [-1.5, 1.5]]}\nscaling: false");
  const auto s = load_scenario("limit-changes", text);
  ASSERT_EQ(s.limits.size(), 2u);
  EXPECT_EQ(s.limits.at(0.5).velocity_max[0], 2.5);
  EXPECT_EQ(s.limits.at(1.0).velocity_max[0], 1.0);
  EXPECT_EQ(s.limits.at(2.0).velocity_min[1], -1.5);
  EXPECT_EQ(s.limits.at(2.0).torque_min, s.limits.at(0).torque_min);
  EXPECT_EQ(s.limits.at(2.0).torque_max, s.limits.at(0).torque_max);
  const std::string backwards = replace(planar2_yaml(), "scaling: false",
                                        "limit_changes:\n  - {t: 0, velocity: [[-1, 1], [-1, 1]]}\nscaling: false");
  expect_error("limit-changes-t", backwards, "limit_changes[0].t", 32, "increasing time");
}

TEST(ManipulatorScenario, CyclicPathWhoseDerivativeVanishes) {
  std::string text = replace(planar2_yaml(), "  type: line\n  start: [-1.2, 0.8]\n  end: [0.6, -0.4]\n",
                             "  type: cyclic\n  centre: [0, 0]\n  amplitude: [0.5, 0.5]\n  omega: 1\n  cycles: 1\n");
  text = replace(text, "  type: quintic\n", "  type: constant_speed\n  speed: 1\n  ramp_time: 0.5\n");
  text = replace(text, "  travel_time: 1.5\n", "");
  expect_error("cyclic-flat", text, "path", 18, "f'(u) vanishes");
}

TEST(ManipulatorScenario, TorqueLimitBeyondTheActuator) {
  const std::string text = replace(planar2_yaml(), "[-50, 50]", "[-70, 50]");
  expect_error("actuator", text, "limits.torque", 29, "exceeds the actuator range [-60, 60]");
}

TEST(ManipulatorScenario, InitialConfigurationOutsideTheRange) {
  const std::string text = replace(planar2_yaml(), "scaling: false", "initial: [3.5, 0]\nscaling: false");
  expect_error("initial", text, "initial", 31, "joint 1 starts at 3.5 rad, outside its range");
}

// A model without motors is fine (own_model_test.cpp); one with a free joint is not.
TEST(ManipulatorScenario, ModelWithAFreeJoint) {
  const auto xml = testing::write_scenario("free-joint-xml", "").parent_path() / "free_joint.xml";
  std::ofstream(xml) << "<mujoco><worldbody><body><freejoint name=\"j\"/>"
                        "<geom type=\"sphere\" size=\"0.1\"/></body></worldbody></mujoco>";
  const std::string text = replace(planar2_yaml(), testing::model_path("planar2").string(), xml.string());
  expect_error("free-joint", text, "model", 5, "hinge or slide");
}

TEST(ManipulatorScenario, ConstantSpeedRampsLongerThanThePath) {
  std::string text = replace(planar2_yaml(), "  type: quintic\n  travel_time: 1.5\n",
                             "  type: constant_speed\n  speed: 2\n  ramp_time: 1.5\n");
  expect_error("ramps", text, "time_law.ramp_time", 24, "more than the path length");
}

}  // namespace
}  // namespace tss
