// The tables of the profile scaling system against the model they tabulate: the torque along
// the path and its time derivative at random states, and the speed profile of a case with a
// closed-form answer.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "path/cyclic_path.hpp"
#include "path/line_path.hpp"
#include "scaling/path_dynamics.hpp"
#include "scaling/speed_profile.hpp"
#include "models.hpp"

namespace tss::scaling {
namespace {

// M(f) (f' u'' + f'' u'^2) + h(f, f' u'), straight from the model.
Eigen::VectorXd direct_torque(const path::Path& path, DynamicsModel& model, double u, double du, double ddu) {
  const Eigen::Index n = path.dof();
  path::PathPoint p(n);
  path.evaluate(u, p);
  Eigen::VectorXd tau(n);
  const Eigen::VectorXd dq = p.df * du, ddq = p.df * ddu + p.ddf * (du * du);
  model.inverse_dynamics(p.f, dq, ddq, tau);
  return tau;
}

path::CyclicPath curved_path() {
  Eigen::VectorXd centre(2), amplitude(2), phase(2);
  centre << 0.3, -0.5;
  amplitude << 0.8, 0.6;
  phase << 0.0, 1.0;
  return path::CyclicPath(centre, amplitude, phase, 1.5, 1.0);
}

TEST(PathDynamicsTable, TorqueAndRateMatchTheModelAtRandomStates) {
  const path::CyclicPath path = curved_path();
  test::TwoLinkArm arm;
  const PathDynamicsTable table(path, arm, 1000);
  PathTorque t(2);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> along(0, path.length()), speed(0, 3), accel(-20, 20), jerk(-300, 300);
  double worst_torque = 0, worst_rate = 0;
  for (int k = 0; k < 2000; ++k) {
    const double u = along(rng), du = speed(rng), ddu = accel(rng), dddu = jerk(rng);
    table.evaluate(u, t);
    const Eigen::VectorXd tau = direct_torque(path, arm, u, du, ddu);
    // tau' by a central difference of the model along the motion over +-h in time.
    const double h = 1e-6;
    const auto at = [&](double s) {
      return direct_torque(path, arm, u + du * s + ddu * s * s / 2 + dddu * s * s * s / 6,
                           du + ddu * s + dddu * s * s / 2, ddu + dddu * s);
    };
    const Eigen::VectorXd rate = (at(h) - at(-h)) / (2 * h);
    for (Eigen::Index i = 0; i < 2; ++i) {
      const double scale = 1 + std::abs(tau[i]);
      worst_torque = std::max(worst_torque, std::abs(t.torque(i, du, ddu) - tau[i]) / scale);
      worst_rate = std::max(worst_rate, std::abs(t.torque_rate(i, du, ddu, dddu) - rate[i]) / (1 + std::abs(rate[i])));
    }
  }
  std::printf("table of 1000 intervals: torque error %.3g, torque-rate error %.3g (relative to 1 + |value|)\n",
              worst_torque, worst_rate);
  EXPECT_LE(worst_torque, 1e-6);
  EXPECT_LE(worst_rate, 1e-4);
}

TEST(PathDynamicsTable, RejectsBadSizes) {
  const path::CyclicPath path = curved_path();
  test::SyntheticModel three(3, 1);
  EXPECT_THROW(PathDynamicsTable(path, three, 100), std::invalid_argument);
  test::TwoLinkArm arm;
  EXPECT_THROW(PathDynamicsTable(path, arm, 1), std::invalid_argument);
}

// One free mass on a line (M = m, no gravity): with acceleration limits [-A, A] and no other
// binding limit, the largest speed from which rest at u_f is reachable is sqrt(2 A' (u_f - u))
// with A' = (1 - margin) A; the grid is exact for this case.
class PointMass final : public DynamicsModel {
 public:
  Eigen::Index dof() const override { return 1; }
  void mass_matrix(const Eigen::VectorXd&, Eigen::MatrixXd& M) override { M(0, 0) = 2.0; }
  void bias(const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& h) override { h[0] = 0; }
  void inverse_dynamics(const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd& ddq,
                        Eigen::VectorXd& tau) override {
    tau[0] = 2.0 * ddq[0];
  }
};

JointLimits loose_limits(double acceleration, double torque) {
  JointLimits l;
  const auto pair = [](Eigen::VectorXd& lo, Eigen::VectorXd& hi, double v) {
    lo = Eigen::VectorXd::Constant(1, -v);
    hi = Eigen::VectorXd::Constant(1, v);
  };
  pair(l.velocity_min, l.velocity_max, 100);
  pair(l.acceleration_min, l.acceleration_max, acceleration);
  pair(l.jerk_min, l.jerk_max, 1e6);
  pair(l.torque_min, l.torque_max, torque);
  pair(l.torque_rate_min, l.torque_rate_max, 1e9);
  return l;
}

TEST(SpeedProfile, BrakingCurveOfAPointMass) {
  const path::LinePath line(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 2.0));
  PointMass mass;
  const PathDynamicsTable table(line, mass, 400);
  SpeedProfile profile;
  const std::vector<double> no_ceiling(401, 1e9);
  // Acceleration binds (A = 3), then torque binds (tau 4 on m = 2: 2 u/s^2).
  for (const auto& [acceleration, torque, expected] : {std::tuple{3.0, 100.0, 3.0}, std::tuple{50.0, 4.0, 2.0}}) {
    profile.compute(line, table, loose_limits(acceleration, torque), no_ceiling, {0.1, 1e3, 1e3});
    double worst = 0;
    for (double u = 0; u <= 2.0; u += 0.01) {
      const double exact = std::sqrt(2 * 0.9 * expected * (2.0 - u));
      worst = std::max(worst, std::abs(profile.max_speed(u) - exact));
    }
    EXPECT_LE(worst, 1e-6) << "acceleration " << acceleration << ", torque " << torque;
    EXPECT_EQ(profile.infeasible_nodes(), 0);
  }
  EXPECT_EQ(profile.max_speed(2.0), 0.0);  // past the last node's u: rest
}

TEST(SpeedProfile, GravityBeyondTheTorqueLimitIsReported) {
  const path::CyclicPath path = curved_path();
  test::TwoLinkArm arm;
  const PathDynamicsTable table(path, arm, 200);
  JointLimits limits = loose_limits(50, 0.5);
  for (Eigen::VectorXd* v : {&limits.velocity_min, &limits.velocity_max, &limits.acceleration_min,
                             &limits.acceleration_max, &limits.jerk_min, &limits.jerk_max, &limits.torque_min,
                             &limits.torque_max, &limits.torque_rate_min, &limits.torque_rate_max}) {
    *v = Eigen::VectorXd::Constant(2, (*v)[0]);
  }
  SpeedProfile profile;
  profile.compute(path, table, limits, std::vector<double>(201, 1e9), {0.05, 1e3, 1e3});
  EXPECT_GT(profile.infeasible_nodes(), 0);
}

}  // namespace
}  // namespace tss::scaling
