// Where the path cannot be held at rest within the TSS's torque range
// (simulation/holding_torque.hpp): a planar2 line whose shoulder holding torque is about
// 15-20 N m. With wide limits there is no note; with the shoulder's limits below that torque the
// note names joint 1 and the first u, from the path's start; narrowing by the reserve alone can
// make the note appear, and the profile method's margin is counted only for the profile method.

#include <gtest/gtest.h>

#include "simulation/holding_torque.hpp"
#include "support/scenario_files.hpp"

namespace tss::test {
namespace {

scenario::ManipulatorScenario planar2_with_shoulder_torque(double limit) {
  scenario::ManipulatorScenario s = testing::load_scenario("holding", testing::planar2_yaml());
  scaling::JointLimits limits = s.limits.at(0);
  limits.torque_min[0] = -limit;
  limits.torque_max[0] = limit;
  s.limits = {};
  s.limits.add(0.0, limits);
  return s;
}

bool names_joint(const std::vector<std::string>& notes, const std::string& joint) {
  for (const std::string& note : notes) {
    if (note.rfind(joint + ": holding the arm at rest at u = ", 0) == 0) return true;
  }
  return false;
}

TEST(HoldingTorque, WideLimitsGiveNoNote) {
  const auto s = planar2_with_shoulder_torque(1000);
  EXPECT_TRUE(simulation::holding_torque_notes(s, Eigen::VectorXd::Zero(s.dof())).empty());
}

TEST(HoldingTorque, ShoulderBelowItsHoldingTorqueIsNamedAtThePathsStart) {
  const auto s = planar2_with_shoulder_torque(1);
  const auto notes = simulation::holding_torque_notes(s, Eigen::VectorXd::Zero(s.dof()));
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_TRUE(names_joint(notes, "joint 1")) << notes[0];
  EXPECT_NE(notes[0].find("at u = 0 needs"), std::string::npos) << notes[0];
}

TEST(HoldingTorque, TheReserveNarrowsTheRange) {
  // A limit just above the largest holding torque on the path: no note without a reserve, a note
  // with one that takes the range below it.
  scenario::ManipulatorScenario s = planar2_with_shoulder_torque(1000);
  double largest = 0;
  for (double limit = 1000; limit > 0.01; limit *= 0.98) {
    s = planar2_with_shoulder_torque(limit);
    if (!simulation::holding_torque_notes(s, Eigen::VectorXd::Zero(s.dof())).empty()) {
      largest = limit;
      break;
    }
  }
  ASSERT_GT(largest, 0);
  s = planar2_with_shoulder_torque(largest / 0.98);
  const Eigen::Index n = s.dof();
  EXPECT_TRUE(simulation::holding_torque_notes(s, Eigen::VectorXd::Zero(n)).empty());
  EXPECT_FALSE(simulation::holding_torque_notes(s, Eigen::VectorXd::Constant(n, 0.05 * largest)).empty());
  // The profile method also holds back profile_margin (5 %) of the range.
  s.scaling = true;
  s.scaling_settings.method = scaling::ScalingMethod::reactive;
  EXPECT_TRUE(simulation::holding_torque_notes(s, Eigen::VectorXd::Zero(n)).empty());
  s.scaling_settings.method = scaling::ScalingMethod::profile;
  EXPECT_FALSE(simulation::holding_torque_notes(s, Eigen::VectorXd::Zero(n)).empty());
}

}  // namespace
}  // namespace tss::test
