// Bring your own model (docs/manipulator.md#bring-your-own-model): a joint's torque goes through a
// motor of any gear, or as a generalised force where the joint has none; servos and other
// actuators are ignored with a note; saturation falls back to the scenario's torque limits.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "support/scenario_files.hpp"
#include "simulation/manipulator_run.hpp"
#include "simulation/trajectory_scaling.hpp"

namespace tss {
namespace {

const std::string kMotors =
    "    <motor name=\"m1\" joint=\"j1\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\"-60 60\"/>\n"
    "    <motor name=\"m2\" joint=\"j2\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\"-25 25\"/>\n";

// planar2.xml with its two motors replaced by `actuators`, written next to the test scenarios.
std::filesystem::path planar2_variant(const std::string& name, const std::string& actuators) {
  std::ifstream in(testing::model_path("planar2"));
  std::stringstream text;
  text << in.rdbuf();
  const std::filesystem::path file = testing::write_scenario(name, "").replace_extension(".xml");
  std::ofstream(file) << testing::replace(text.str(), kMotors, actuators);
  return file;
}

scenario::ManipulatorScenario on_model(const std::string& name, const std::filesystem::path& model,
                                       const std::string& extra = "") {
  testing::Planar2Options options;
  options.noise_std = 5e-5;
  options.jerk_psd = "[100, 100]";
  std::string text = testing::replace(testing::planar2_yaml(options), testing::model_path("planar2").string(),
                                      model.string());
  text = testing::replace(text, "scaling: false\n", extra.empty() ? "scaling: false\n" : extra);
  return testing::load_scenario(name, text);
}

double column_gap(const io::Trace& a, const io::Trace& b, const std::string& column) {
  double gap = 0;
  const std::size_t ca = a.column_index(column), cb = b.column_index(column);
  for (std::size_t k = 0; k < a.row_count(); ++k) gap = std::max(gap, std::abs(a.at(k, ca) - b.at(k, cb)));
  return gap;
}

// A geared motor (gear 50, ctrlrange +-1.2: the same +-60 N m) on joint 1; on joint 2 no motor but
// a position servo, which must be ignored: the arm moves as with the plain motors, on a scaled run
// (profile method) with sensor noise, to rounding.
TEST(OwnModel, GearedMotorAndGeneralisedForceMoveTheArmAsPlainMotors) {
  const std::string scaled = "scaling: true\nscaling_options: {method: profile}\n";
  const auto plain = on_model("own_plain", testing::model_path("planar2"), scaled);
  const auto own = on_model(
      "own_geared",
      planar2_variant("own_geared_model",
                      "    <motor name=\"m1\" joint=\"j1\" gear=\"50\" ctrllimited=\"true\" ctrlrange=\"-1.2 1.2\"/>\n"
                      "    <position name=\"servo2\" joint=\"j2\" kp=\"200\"/>\n"),
      scaled);
  EXPECT_TRUE(plain.model_note.empty());
  EXPECT_NE(own.model_note.find("servo2"), std::string::npos) << own.model_note;
  const auto a = simulation::run_manipulator(plain, simulation::make_trajectory_scaling(plain));
  const auto b = simulation::run_manipulator(own, simulation::make_trajectory_scaling(own));
  ASSERT_EQ(a.trace.row_count(), b.trace.row_count());
  for (const char* column : {"q.1", "q.2"}) EXPECT_LE(column_gap(a.trace, b.trace, column), 1e-9) << column;
  for (const char* column : {"tau.1", "tau.2"}) EXPECT_LE(column_gap(a.trace, b.trace, column), 1e-6) << column;
  // The arm did move: joint 1 from -1.2 to 0.6 rad along the path.
  const std::size_t q1 = b.trace.column_index("q.1");
  EXPECT_NEAR(b.trace.at(b.trace.row_count() - 1, q1) - b.trace.at(0, q1), 1.8, 1e-3);
  ASSERT_EQ(b.summary.notes.size(), 1u);
  EXPECT_EQ(b.summary.notes[0], own.model_note);
}

// No actuator at all: every torque is a generalised force, saturated at the scenario's torque
// limits (tight here, so that it saturates), and the saturated samples are counted.
TEST(OwnModel, WithoutActuatorsTheScenarioLimitsSaturate) {
  const auto s = on_model("own_bare", planar2_variant("own_bare_model", ""));
  auto tight = s;
  ASSERT_EQ(s.limits.size(), 1u);
  auto limits = s.limits.at(0);
  limits.torque_min = Eigen::Vector2d(-12, -4);
  limits.torque_max = Eigen::Vector2d(12, 4);
  tight.limits = {};
  tight.limits.add(0.0, limits);
  tight.controller.torque_min = {-12, -4};
  tight.controller.torque_max = {12, 4};
  const auto run = simulation::run_manipulator(tight);
  const io::Trace& t = run.trace;
  for (int j = 0; j < 2; ++j) {
    const std::size_t c = t.column_index("tau." + std::to_string(j + 1));
    double worst = 0;
    for (std::size_t k = 0; k < t.row_count(); ++k) worst = std::max(worst, std::abs(t.at(k, c)));
    EXPECT_LE(worst, j == 0 ? 12 : 4);
    EXPECT_GT(run.summary.saturated_samples[static_cast<std::size_t>(j)], 0) << "joint " << j + 1;
  }
}

// A joint that is neither a hinge nor a slide is a located error of the `model` key.
TEST(OwnModel, BallJointIsALocatedError) {
  std::ifstream in(testing::model_path("planar2"));
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = testing::replace(text.str(), kMotors, "");
  xml = testing::replace(xml, "<joint name=\"j2\" type=\"hinge\" axis=\"0 -1 0\" limited=\"true\" range=\"-2.8 2.8\"",
                         "<joint name=\"j2\" type=\"ball\"");
  const std::filesystem::path file = testing::write_scenario("own_ball_model", "").replace_extension(".xml");
  std::ofstream(file) << xml;
  try {
    on_model("own_ball", file);
    FAIL() << "a ball joint was accepted";
  } catch (const io::InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("model"), std::string::npos) << message;
    EXPECT_NE(message.find("hinge or slide"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace tss
