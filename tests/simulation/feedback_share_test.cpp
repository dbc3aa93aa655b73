// The feedback share (simulation/feedback_share.hpp) is computed with the controller's model
// linearised about rest (docs/tss.md#start-up-cost). Against the IDC itself on every sample (the
// loop below, as the share was measured before), on every manipulator scenario of the
// repository: the same statistic to within a relative 1e-6 on every joint, torque and torque
// rate (the largest difference is printed).

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "control/inverse_dynamics_controller.hpp"
#include "estimation/joint_state_estimator.hpp"
#include "scenario/yaml_map.hpp"
#include "sensor/position_sensor.hpp"
#include "simulation/controller_dynamics.hpp"
#include "simulation/feedback_share.hpp"
#include "support/scenario_files.hpp"

namespace tss::test {
namespace {

// The share with the IDC evaluated on every sample at the estimate.
simulation::FeedbackShare share_with_the_controller(const scenario::ManipulatorScenario& s, int samples) {
  const Eigen::Index n = s.dof();
  sensor::PositionSensor sensor(simulation::feedback_share_sensor(s));
  estimation::JointStateEstimator estimator(s.estimator);
  control::InverseDynamicsController controller(*s.model, s.controller);
  path::JointReference rest(n);
  rest.q = s.initial;
  const Eigen::VectorXd still = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd holding(n), tau(n), previous(n), measured(n);
  controller.compute(rest, s.initial, still, holding);
  previous = holding;
  estimator.reset(s.initial);
  simulation::FeedbackShare share;
  share.torque.setZero(n);
  share.torque_rate.setZero(n);
  const double T = s.header.sample_time;
  for (int k = 0; k < samples; ++k) {
    sensor.measure(s.initial, measured);
    estimator.update(measured, controller.acceleration_command());
    controller.compute(rest, estimator.position(), estimator.velocity(), tau);
    share.torque = share.torque.cwiseMax((tau - holding).cwiseAbs());
    share.torque_rate = share.torque_rate.cwiseMax(((tau - previous) / T).cwiseAbs());
    previous = tau;
  }
  return share;
}

double largest_relative_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return ((a - b).array().abs() / b.array().abs().max(1e-300)).maxCoeff();
}

TEST(FeedbackShare, LinearisedAboutRestIsTheControllersStatistic) {
  double worst_torque = 0, worst_rate = 0;
  int scenarios = 0;
  for (const auto& entry : std::filesystem::directory_iterator(testing::source_dir() / "scenarios/manipulator")) {
    if (entry.path().extension() != ".yaml") continue;
    const auto s = scenario::read_manipulator_scenario(scenario::load_yaml_file(entry.path()), entry.path());
    const simulation::FeedbackShare linearised = simulation::measure_feedback_share(s);
    const simulation::FeedbackShare exact = share_with_the_controller(s, 2000);
    const double torque = largest_relative_difference(linearised.torque, exact.torque);
    const double rate = largest_relative_difference(linearised.torque_rate, exact.torque_rate);
    EXPECT_LT(torque, 1e-6) << entry.path().filename();
    EXPECT_LT(rate, 1e-6) << entry.path().filename();
    worst_torque = std::max(worst_torque, torque);
    worst_rate = std::max(worst_rate, rate);
    ++scenarios;
  }
  EXPECT_GT(scenarios, 0);
  std::printf("feedback share, linearised vs the IDC on %d scenarios: torque within %.3g, torque rate within %.3g "
              "(relative)\n",
              scenarios, worst_torque, worst_rate);
}

// The profile TSS scales the share measured at the initial configuration by the size of
// M(q) times the feedback's acceleration command elsewhere on the path (scaling/feedback_reserve.hpp).
// Against the share measured there (the same noise, the arm held at rest at f(u) instead), at
// 11 points of every scaled scenario's path: measured within 1.2 times the scaled share (the
// reserve's factor), and never above the reserve the TSS holds back.
TEST(FeedbackShare, ScalesWithTheMassMatrixAlongThePath) {
  double worst = 0, least = 1e300;
  std::string where;
  int points = 0;
  for (const auto& file : testing::scaled_scenario_files()) {
    auto s = scenario::read_manipulator_scenario(scenario::load_yaml_file(file), file);
    const simulation::FeedbackShare at_start = simulation::measure_feedback_share(s);
    simulation::ControllerDynamics model(*s.model, s.controller);
    const scaling::FeedbackReserve reserve = simulation::feedback_reserve(*s.path, model, at_start);
    const Eigen::Index n = s.dof();
    Eigen::MatrixXd M(n, n);
    const auto size = [&](const Eigen::VectorXd& q) {
      model.mass_matrix(q, M);
      return Eigen::VectorXd((M * at_start.acceleration.asDiagonal()).rowwise().norm());
    };
    const Eigen::VectorXd measured_size = size(s.initial);
    path::PathPoint point(n);
    for (int k = 0; k <= 10; ++k) {
      s.path->evaluate(s.path->length() * k / 10, point);
      s.initial = point.f;
      const simulation::FeedbackShare there = simulation::measure_feedback_share(s);
      const Eigen::VectorXd ratio = size(point.f).cwiseQuotient(measured_size);
      for (Eigen::Index i = 0; i < n; ++i) {
        const double scaled = at_start.torque[i] * ratio[i];
        const double share = there.torque[i] / scaled;
        EXPECT_LE(share, 1.2) << file.filename() << " joint " << i + 1 << " at u = " << k << "/10 of u_f";
        EXPECT_LE(there.torque[i], reserve.torque[i])
            << file.filename() << " joint " << i + 1 << " at u = " << k << "/10 of u_f";
        if (share > worst) {
          worst = share;
          where = file.filename().string() + " joint " + std::to_string(i + 1) + " at " + std::to_string(k) + "/10";
        }
        least = std::min(least, share);
      }
      ++points;
    }
  }
  std::printf("feedback share along the path, measured / scaled from the start, at %d points: %.3f to %.3f (%s)\n",
              points, least, worst, where.c_str());
}

}  // namespace
}  // namespace tss::test
