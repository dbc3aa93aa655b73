#include "scaling/bounds_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>

#include "checks.hpp"
#include "models.hpp"
#include "paths.hpp"

namespace tss::scaling {
namespace {

using test::acceleration_excess;
using test::excess;
using test::jerk_excess;
using test::velocity_excess;

// M = diag(m), h = 0: torques are hand-computable.
class DiagonalModel final : public DynamicsModel {
 public:
  explicit DiagonalModel(Eigen::VectorXd m) : m_(std::move(m)) {}
  Eigen::Index dof() const override { return m_.size(); }
  void mass_matrix(const Eigen::VectorXd&, Eigen::MatrixXd& M) override { M = m_.asDiagonal(); }
  void bias(const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& h) override { h.setZero(); }
  void inverse_dynamics(const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd& ddq,
                        Eigen::VectorXd& tau) override {
    tau = m_.cwiseProduct(ddq);
  }

 private:
  Eigen::VectorXd m_;
};

BoundsOptions default_options() {
  BoundsOptions o;
  o.max_speed = 10;
  o.max_acceleration = 100;
  o.max_jerk = 1000;
  o.braking_deceleration = 1;
  o.jerk_reserve = 1;
  return o;
}

// What the filter accepts (docs/filter.md#problem and filter/types.hpp), plus R- = 0.
void expect_valid_for_filter(const filter::Bounds& b) {
  EXPECT_EQ(b.dx_min, 0);
  EXPECT_GE(b.dx_max, 0);
  EXPECT_LT(b.ddx_min, 0);
  EXPECT_GE(b.ddx_max, 0);
  EXPECT_LT(b.dddx_min, 0);
  EXPECT_GT(b.dddx_max, 0);
  for (double x : {b.dx_max, b.ddx_min, b.ddx_max, b.dddx_min, b.dddx_max}) EXPECT_TRUE(std::isfinite(x));
}

// The controller state of exact tracking at (du, ddu) on the path point, no feedback.
ControllerState tracking(const PathPoint& p, double du, double ddu) {
  ControllerState st;
  st.resize(p.f.size());
  st.q = p.f;
  st.dq = p.df * du;
  st.ddq = p.ddf * (du * du) + p.df * ddu;
  return st;
}

TorqueAlongPath torque_of(const PathPoint& p, double du, double ddu, const ControllerState& st,
                          DynamicsModel& model) {
  TorqueAlongPath t;
  t.resize(model.dof());
  TorqueAlongPathBuilder(model.dof()).build(p, du, ddu, st, model, t);
  return t;
}

// Largest relative excess of any limit at the corners of the braking box
// u'' in {-s, 0}, u''' in {-w, w}, at speed v, under the speed model.
double box_excess(const PathPoint& p, const TorqueAlongPath& t, const JointLimits& lim, double v, double s,
                  double w) {
  double worst = -1;
  for (double ddu : {-s, 0.0}) {
    for (double dddu : {-w, w}) {
      for (Eigen::Index i = 0; i < p.df.size(); ++i) {
        worst = std::max(worst, excess(p.ddf[i] * v * v + p.df[i] * ddu, lim.acceleration_min[i],
                                       lim.acceleration_max[i]));
        worst = std::max(worst, excess(t.a[i] * ddu + t.b0[i] + t.b2[i] * v * v, lim.torque_min[i],
                                       lim.torque_max[i]));
        worst = std::max(worst, excess(p.dddf[i] * v * v * v + 3 * p.ddf[i] * v * ddu + p.df[i] * dddu,
                                       lim.jerk_min[i], lim.jerk_max[i]));
        worst = std::max(worst, excess(t.a[i] * dddu + t.r0[i] + (t.r1[i] + t.r1_ddu[i] * ddu) * v +
                                           t.r3[i] * v * v * v,
                                       lim.torque_rate_min[i], lim.torque_rate_max[i]));
      }
    }
  }
  return worst;
}

std::unique_ptr<DynamicsModel> make_model(Eigen::Index n) {
  if (n == 2) return std::make_unique<test::TwoLinkArm>();
  return std::make_unique<test::SyntheticModel>(n, 99);
}

test::SinePath random_path(Eigen::Index n, std::mt19937& rng) {
  std::uniform_real_distribution<double> uni(-1, 1);
  test::SinePath path;
  path.center = Eigen::VectorXd::NullaryExpr(n, [&] { return uni(rng); });
  path.amplitude = Eigen::VectorXd::NullaryExpr(n, [&] { return 1.2 * uni(rng); });
  path.omega = Eigen::VectorXd::NullaryExpr(n, [&] { return 0.5 + 2 * std::abs(uni(rng)); });
  path.phase = Eigen::VectorXd::NullaryExpr(n, [&] { return 3 * uni(rng); });
  return path;
}

class RandomStates : public ::testing::TestWithParam<int> {};

// (i) Any u' in [R-, R+], u'' in [S-, S+] (at the current u') and u''' in [U-, U+] (at the
// current u', u'') keeps every joint limit, unless the status says (b) was applied; each
// bound is tight: a limit is active there unless it is a ceiling or the cap. Random states,
// random asymmetric limits, estimate and feedback off the desired motion.
TEST_P(RandomStates, BoundsAreSoundAndTight) {
  const Eigen::Index n = GetParam();
  auto model = make_model(n);
  const BoundsOptions options = default_options();
  const BoundsEstimator estimator(n, options);
  TorqueAlongPathBuilder builder(n);
  test::Storage storage(n);
  auto& [t, p, st] = storage;
  std::mt19937 rng(1234 + static_cast<unsigned>(n));
  std::uniform_real_distribution<double> uni(-1, 1), unit(0, 1);
  int ok = 0, capped = 0, acc_bad = 0, jerk_bad = 0;
  const double tol = 1e-11;
  for (int k = 0; k < 400; ++k) {
    const JointLimits lim = test::random_limits(n, rng, 40);
    validate(lim, n);
    random_path(n, rng).at(3 * uni(rng), p);
    const double du = 2.5 * unit(rng), ddu = 6 * uni(rng);
    st = tracking(p, du, ddu);
    for (Eigen::Index i = 0; i < n; ++i) {
      st.q[i] += 0.02 * uni(rng);
      st.dq[i] += 0.1 * uni(rng);
      st.ddq[i] += 0.5 * uni(rng);
      st.feedback[i] = 2 * uni(rng);
      st.feedback_rate[i] = 20 * uni(rng);
    }
    builder.build(p, du, ddu, st, *model, t);
    const BoundsEstimate e = estimator.estimate(p, du, ddu, t, lim);
    const filter::Bounds& b = e.bounds;
    expect_valid_for_filter(b);
    if (e.status == BoundsStatus::ok) ++ok;

    // Velocity: every u' in [0, R+] is within limits; R+ is tight unless ceiling or capped.
    EXPECT_LE(velocity_excess(p, lim, b.dx_max), tol);
    EXPECT_LE(b.dx_max, e.velocity_bound);
    if (has(e.status, BoundsStatus::velocity_capped)) {
      ++capped;
      EXPECT_LT(b.dx_max, e.velocity_bound);
    } else {
      EXPECT_EQ(b.dx_max, e.velocity_bound);
      if (b.dx_max < options.max_speed) {
        EXPECT_GE(velocity_excess(p, lim, b.dx_max), -tol);
      }
    }

    if (has(e.status, BoundsStatus::acceleration_infeasible)) {
      ++acc_bad;
    } else {
      for (double x : {b.ddx_min, b.ddx_max, b.ddx_min + unit(rng) * (b.ddx_max - b.ddx_min)}) {
        EXPECT_LE(acceleration_excess(p, t, lim, du, x), tol) << x;
      }
      if (b.ddx_max < options.max_acceleration) {
        EXPECT_GE(acceleration_excess(p, t, lim, du, b.ddx_max), -tol);
      }
      if (b.ddx_min > -options.max_acceleration) {
        EXPECT_GE(acceleration_excess(p, t, lim, du, b.ddx_min), -tol);
      }
    }
    if (has(e.status, BoundsStatus::jerk_infeasible)) {
      ++jerk_bad;
    } else {
      for (double x : {b.dddx_min, b.dddx_max, b.dddx_min + unit(rng) * (b.dddx_max - b.dddx_min)}) {
        EXPECT_LE(jerk_excess(p, t, lim, du, ddu, x), tol) << x;
      }
      if (b.dddx_max < options.max_jerk) {
        EXPECT_GE(jerk_excess(p, t, lim, du, ddu, b.dddx_max), -tol);
      }
      if (b.dddx_min > -options.max_jerk) {
        EXPECT_GE(jerk_excess(p, t, lim, du, ddu, b.dddx_min), -tol);
      }
    }
  }
  std::printf("dof %d: ok %d, velocity_capped %d, acceleration_infeasible %d, jerk_infeasible %d of 400\n",
              static_cast<int>(n), ok, capped, acc_bad, jerk_bad);
  EXPECT_GE(ok, 100);
  EXPECT_GE(capped, 20);
}

// (a) The cap: for every speed in [0, R+] the speed model admits the whole braking box, and
// just above a cap some limit fails at a corner of the box.
TEST_P(RandomStates, CapKeepsTheBrakingBoxAdmissible) {
  const Eigen::Index n = GetParam();
  auto model = make_model(n);
  // A large braking box and tight torque-rate limits, so that every term of the conditions
  // matters.
  BoundsOptions options = default_options();
  options.braking_deceleration = 10;
  options.jerk_reserve = 20;
  const BoundsEstimator estimator(n, options);
  PathPoint p;
  p.resize(n);
  std::mt19937 rng(77 + static_cast<unsigned>(n));
  std::uniform_real_distribution<double> uni(-1, 1), unit(0, 1);
  int checked = 0;
  for (int k = 0; k < 1000; ++k) {
    JointLimits lim = test::random_limits(n, rng, 40);
    lim.torque_rate_min /= 5;
    lim.torque_rate_max /= 5;
    random_path(n, rng).at(3 * uni(rng), p);
    const double du = 2.5 * unit(rng), ddu = 3 * uni(rng);
    const ControllerState st = tracking(p, du, ddu);
    const TorqueAlongPath t = torque_of(p, du, ddu, st, *model);
    const double s = options.braking_deceleration, w = options.jerk_reserve;
    // The box within its share of every condition's budget at rest, so not scaled down (the
    // budget is affine in the box's scale: a box 1 / share times as large fits at rest).
    constexpr double share = BoundsEstimator::kReserveShare;
    if (box_excess(p, t, lim, 0, s / share, w / share) > 0) continue;
    const BoundsEstimate e = estimator.estimate(p, du, ddu, t, lim);
    for (int j = 0; j <= 100; ++j) {
      ASSERT_LE(box_excess(p, t, lim, e.bounds.dx_max * j / 100, s, w), 1e-10) << j;
    }
    if (has(e.status, BoundsStatus::velocity_capped)) {
      ++checked;
      EXPECT_GT(box_excess(p, t, lim, e.bounds.dx_max * (1 + 1e-6), s, w), 0);
    }
  }
  EXPECT_GE(checked, 20);
}

INSTANTIATE_TEST_SUITE_P(Dof, RandomStates, ::testing::Values(2, 6));

// (a) Where the braking box would take more than its share of a condition's budget at rest, it is
// scaled down to that share: by hand, one joint along q = u with the torque a u'' + b2 v^2 + b1 v + b0
// of the speed model and no other binding limit.
TEST(BoundsEstimator, BrakingBoxTakesAtMostItsShareOfTheBudget) {
  BoundsOptions options = default_options();
  options.max_speed = 20;
  options.braking_deceleration = 8;
  const BoundsEstimator estimator(1, options);
  PathPoint p(1);
  p.df << 1;
  TorqueAlongPath t;
  t.resize(1);
  t.a << -0.2382;  // braking (u'' < 0) raises the torque by 0.2382 s N m
  t.b1 << 0.2564;
  JointLimits lim;
  lim.velocity_min = Eigen::VectorXd::Constant(1, -40);
  lim.velocity_max = Eigen::VectorXd::Constant(1, 40);
  lim.acceleration_min = Eigen::VectorXd::Constant(1, -1e4);
  lim.acceleration_max = Eigen::VectorXd::Constant(1, 1e4);
  lim.jerk_min = Eigen::VectorXd::Constant(1, -1e6);
  lim.jerk_max = Eigen::VectorXd::Constant(1, 1e6);
  lim.torque_min = Eigen::VectorXd::Constant(1, -100);  // (the lower side never binds)
  lim.torque_max = Eigen::VectorXd::Constant(1, 6);
  lim.torque_rate_min = Eigen::VectorXd::Constant(1, -1e6);
  lim.torque_rate_max = Eigen::VectorXd::Constant(1, 1e6);
  const double taken = 0.2382 * options.braking_deceleration;  // what the full box takes of the upper torque budget
  // Joint 2 of a random planar2 spline where the cap crawled (the centrifugal term helps): a
  // budget at rest of 1.916 N m, of which the box took 1.906. The box's share leaves 0.575, above
  // the 0.173 that -0.0952 v^2 + 0.2564 v reaches at most: no cap (it was 0.039 u/s).
  t.b2 << -0.0952;
  t.b0 << 6 - 1.916;
  EXPECT_EQ(estimator.speed_cap_at(p, t, lim), 20);
  // Rising (b2 > 0): the cap is the root of b2 v^2 + b1 v = budget, with the budget at rest B less
  // the box, or less the box's share of B where the box takes more; so it moves continuously with B.
  t.b2 << 0.1;
  for (int k = 1; k <= 400; ++k) {
    const double budget = 0.01 * k;  // at rest
    t.b0 << 6 - budget;
    const double left = budget - std::min(taken, BoundsEstimator::kReserveShare * budget);
    const double expected = 2 * left / (0.2564 + std::sqrt(0.2564 * 0.2564 + 4 * 0.1 * left));
    EXPECT_NEAR(estimator.speed_cap_at(p, t, lim), std::min(20.0, expected), 1e-12) << budget;
  }
}

// (ii) Asymmetric limits, each bound set by a different limit, by hand.
TEST(BoundsEstimator, AsymmetricLimitsByHand) {
  DiagonalModel model(Eigen::Vector2d(1, 1));
  PathPoint p;
  p.resize(2);
  p.df << 2, -1;
  JointLimits lim = test::uniform_limits(2, 1, 1, 1, 100, 1000);
  lim.velocity_min << -1, -0.5;
  lim.velocity_max << 3, 2;  // R+ = min(3 / 2, -0.5 / -1)
  lim.acceleration_min << -4, -1;
  lim.acceleration_max << 6, 5;  // u'' in [-2, 3] and [-5, 1]
  lim.jerk_min << -10, -30;
  lim.jerk_max << 20, 8;  // u''' in [-5, 10] and [-8, 30]
  const BoundsEstimator estimator(2, default_options());
  const double du = 0.3;
  TorqueAlongPath t = torque_of(p, du, 0, tracking(p, du, 0), model);
  BoundsEstimate e = estimator.estimate(p, du, 0, t, lim);
  EXPECT_EQ(e.status, BoundsStatus::ok);
  EXPECT_DOUBLE_EQ(e.bounds.dx_max, 0.5);
  EXPECT_DOUBLE_EQ(e.bounds.ddx_min, -2);
  EXPECT_DOUBLE_EQ(e.bounds.ddx_max, 1);
  EXPECT_DOUBLE_EQ(e.bounds.dddx_min, -5);
  EXPECT_DOUBLE_EQ(e.bounds.dddx_max, 10);

  // Torque binding instead: tau = a u'' with a = (2, -1).
  lim.torque_min << -1, -0.3;  // u'' >= -0.5 and u'' <= 0.3
  lim.torque_rate_min << -1000, -2;
  lim.torque_rate_max << 3, 1000;  // u''' <= 1.5 and u''' <= 2
  e = estimator.estimate(p, du, 0, t, lim);
  EXPECT_EQ(e.status, BoundsStatus::ok);
  EXPECT_DOUBLE_EQ(e.bounds.ddx_min, -0.5);
  EXPECT_DOUBLE_EQ(e.bounds.ddx_max, 0.3);
  EXPECT_DOUBLE_EQ(e.bounds.dddx_min, -5);
  EXPECT_DOUBLE_EQ(e.bounds.dddx_max, 1.5);
}

// The 2-link arm pointing up (q1 = pi/2, q2 = pi/2) on the straight line f' = (1, 1): the
// centrifugal torque on joint 1, C(q, f') f' = -3 m2 l1 l2 (per u'^2), grows with speed.
struct UprightArm {
  test::TwoLinkArm arm;
  PathPoint p;
  JointLimits lim = test::uniform_limits(2, 10, 50, 500, 12, 1000);
  UprightArm() {
    test::LinePath line{Eigen::Vector2d(std::numbers::pi / 2, std::numbers::pi / 2), Eigen::Vector2d(1, 1)};
    p.resize(2);
    line.at(0, p);
  }
};

// (iii) At high speed the naive u'' interval excludes 0 (the path demands acceleration):
// flagged, the filter still gets valid bounds containing every feasible value, and the cap
// is where the braking box stops fitting; at the cap the interval contains it again.
TEST(BoundsEstimator, HighSpeedIntervalExcludesZero) {
  UprightArm s;
  const BoundsOptions options = default_options();
  const BoundsEstimator estimator(2, options);
  const double du = 4;
  const TorqueAlongPath t = torque_of(s.p, du, 0, tracking(s.p, du, 0), s.arm);
  // The naive interval, from the torques alone (accelerations allow |u''| <= 50).
  const double lo = (s.lim.torque_min[0] - t.b[0]) / t.a[0];
  const double hi = std::min((s.lim.torque_max[0] - t.b[0]) / t.a[0], (s.lim.torque_max[1] - t.b[1]) / t.a[1]);
  ASSERT_GT(lo, 0);
  ASSERT_LT(lo, hi);
  const BoundsEstimate e = estimator.estimate(s.p, du, 0, t, s.lim);
  EXPECT_TRUE(has(e.status, BoundsStatus::acceleration_infeasible));
  EXPECT_TRUE(has(e.status, BoundsStatus::velocity_capped));
  EXPECT_FALSE(has(e.status, BoundsStatus::jerk_infeasible));
  expect_valid_for_filter(e.bounds);
  EXPECT_DOUBLE_EQ(e.bounds.ddx_min, -options.braking_deceleration);
  EXPECT_DOUBLE_EQ(e.bounds.ddx_max, hi);

  // Cap by hand: joint 1's lower torque limit with u'' = -s, b0 = g(q)_1 = -m2 g0 l2,
  // b2 = -3 m2 l1 l2, a_1 = M11 + M12.
  const test::TwoLinkArm& a = s.arm;
  const double b0 = -a.m2 * a.gravity * a.l2, b2 = -3 * a.m2 * a.l1 * a.l2;
  const double a1 = (a.m1 + a.m2) * a.l1 * a.l1 + 2 * a.m2 * a.l2 * a.l2;
  const double cap = std::sqrt((b0 - s.lim.torque_min[0] - a1 * options.braking_deceleration) / -b2);
  EXPECT_NEAR(e.bounds.dx_max, cap, 1e-12 * cap);
  EXPECT_LT(e.bounds.dx_max, du);

  // Just below the cap, tracking at that speed: 0 and the braking deceleration are admissible.
  const double v = cap * (1 - 1e-9);
  const TorqueAlongPath tv = torque_of(s.p, v, 0, tracking(s.p, v, 0), s.arm);
  const BoundsEstimate ev = estimator.estimate(s.p, v, 0, tv, s.lim);
  EXPECT_FALSE(has(ev.status, BoundsStatus::acceleration_infeasible));
  EXPECT_FALSE(has(ev.status, BoundsStatus::jerk_infeasible));
  EXPECT_LE(ev.bounds.ddx_min, -options.braking_deceleration * (1 - 1e-6));
  EXPECT_GE(ev.bounds.ddx_max, 0);
}

// (iii) The interval empty: joint 1 needs u'' >= lo, joint 2 needs u'' <= hi < lo. The filter
// gets [hi, lo] (least violation of either), which brakes.
TEST(BoundsEstimator, HighSpeedIntervalEmpty) {
  UprightArm s;
  s.lim.torque_max[1] = -2;  // joint 2 must push down hard
  const BoundsEstimator estimator(2, default_options());
  const double du = 4;
  const TorqueAlongPath t = torque_of(s.p, du, 0, tracking(s.p, du, 0), s.arm);
  const double lo = (s.lim.torque_min[0] - t.b[0]) / t.a[0];
  const double hi = (s.lim.torque_max[1] - t.b[1]) / t.a[1];
  ASSERT_GT(lo, hi);
  ASSERT_LT(hi, -1);
  const BoundsEstimate e = estimator.estimate(s.p, du, 0, t, s.lim);
  EXPECT_TRUE(has(e.status, BoundsStatus::acceleration_infeasible));
  expect_valid_for_filter(e.bounds);
  // Contradicting constraints: only the braking reserve [-s, 0] is handed on.
  EXPECT_DOUBLE_EQ(e.bounds.ddx_min, -estimator.options().braking_deceleration);
  EXPECT_DOUBLE_EQ(e.bounds.ddx_max, 0);
}

// (iii) The jerk interval excludes 0: f''' u'^3 alone exceeds the jerk limit.
TEST(BoundsEstimator, HighSpeedJerkExcludesZero) {
  test::TwoLinkArm arm;
  PathPoint p;
  p.resize(2);
  p.f << 0.3, 0.8;
  p.df << 1, 0.5;
  p.dddf << 2, 0;
  const JointLimits lim = test::uniform_limits(2, 10, 100, 20, 1e4, 1e6);
  const BoundsOptions options = default_options();
  const BoundsEstimator estimator(2, options);
  const double du = 3;  // jerk of joint 1 at u''' = 0: 2 * 27 = 54 > 20
  const TorqueAlongPath t = torque_of(p, du, 0, tracking(p, du, 0), arm);
  const BoundsEstimate e = estimator.estimate(p, du, 0, t, lim);
  EXPECT_TRUE(has(e.status, BoundsStatus::jerk_infeasible));
  EXPECT_FALSE(has(e.status, BoundsStatus::acceleration_infeasible));
  expect_valid_for_filter(e.bounds);
  // The feasible set is [-74, -34] for joint 1 and [-40, 40] for joint 2: kept.
  EXPECT_DOUBLE_EQ(e.bounds.dddx_min, -40);
  EXPECT_DOUBLE_EQ(e.bounds.dddx_max, options.jerk_reserve);
  // Cap: f''' v^3 <= 20 - |f'| w.
  EXPECT_NEAR(e.bounds.dx_max, std::cbrt((20 - options.jerk_reserve) / 2), 1e-10);
}

// A constraint that u'' cannot change (f'_i = 0) already violated: flagged, still valid.
TEST(BoundsEstimator, ViolationIndependentOfAccelerationIsFlagged) {
  DiagonalModel model(Eigen::Vector2d(1, 1));
  PathPoint p;
  p.resize(2);
  p.df << 0, 1;
  p.ddf << 1, 0;
  const JointLimits lim = test::uniform_limits(2, 10, 5, 500, 100, 1000);
  const BoundsEstimator estimator(2, default_options());
  const double du = 3;  // f''_1 u'^2 = 9 > 5 whatever u''
  const BoundsEstimate e = estimator.estimate(p, du, 0, torque_of(p, du, 0, tracking(p, du, 0), model), lim);
  EXPECT_TRUE(has(e.status, BoundsStatus::acceleration_infeasible));
  expect_valid_for_filter(e.bounds);
  EXPECT_NEAR(e.bounds.dx_max, std::sqrt(5.0), 1e-12);
}

// (iv) A joint with f'_i = 0 does not limit u', however tight its velocity limit.
TEST(BoundsEstimator, JointWithZeroTangentDoesNotLimitSpeed) {
  test::TwoLinkArm arm;
  test::LinePath line{Eigen::Vector2d(0.3, 0.4), Eigen::Vector2d(0, 1.5)};
  PathPoint p;
  p.resize(2);
  line.at(0, p);
  JointLimits lim = test::uniform_limits(2, 1, 50, 500, 100, 1e4);
  lim.velocity_min << -1e-3, -2;
  lim.velocity_max << 1e-3, 3;
  const BoundsEstimator estimator(2, default_options());
  const double du = 0.5;
  const TorqueAlongPath t = torque_of(p, du, 0, tracking(p, du, 0), arm);
  BoundsEstimate e = estimator.estimate(p, du, 0, t, lim);
  EXPECT_EQ(e.status, BoundsStatus::ok);
  EXPECT_DOUBLE_EQ(e.bounds.dx_max, 2);
  lim.velocity_min[0] = -1e-9;
  lim.velocity_max[0] = 1e-9;
  const BoundsEstimate e2 = estimator.estimate(p, du, 0, t, lim);
  EXPECT_EQ(e2.bounds.dx_max, e.bounds.dx_max);
  EXPECT_EQ(e2.bounds.ddx_min, e.bounds.ddx_min);
  EXPECT_EQ(e2.bounds.ddx_max, e.bounds.ddx_max);
}

// With no joint constraining a derivative the ceilings of the options are returned.
TEST(BoundsEstimator, CeilingsWhenUnconstrained) {
  DiagonalModel model(Eigen::Vector2d(0, 0));  // massless: no torque depends on u
  PathPoint p;
  p.resize(2);
  const JointLimits lim = test::uniform_limits(2, 1, 1, 1, 1, 1);
  const BoundsOptions o = default_options();
  const BoundsEstimate e =
      BoundsEstimator(2, o).estimate(p, 1, 0, torque_of(p, 1, 0, tracking(p, 1, 0), model), lim);
  EXPECT_EQ(e.status, BoundsStatus::ok);
  EXPECT_EQ(e.bounds.dx_max, o.max_speed);
  EXPECT_EQ(e.bounds.ddx_min, -o.max_acceleration);
  EXPECT_EQ(e.bounds.ddx_max, o.max_acceleration);
  EXPECT_EQ(e.bounds.dddx_min, -o.max_jerk);
  EXPECT_EQ(e.bounds.dddx_max, o.max_jerk);
}

TEST(BoundsEstimator, InvalidOptionsAndSizesThrow) {
  BoundsOptions o = default_options();
  EXPECT_NO_THROW(BoundsEstimator(2, o));
  EXPECT_THROW(BoundsEstimator(0, o), std::invalid_argument);
  o.max_jerk = std::numeric_limits<double>::infinity();
  EXPECT_THROW(BoundsEstimator(2, o), std::invalid_argument);
  o = default_options();
  o.braking_deceleration = 0;
  EXPECT_THROW(BoundsEstimator(2, o), std::invalid_argument);
  o = default_options();
  o.jerk_reserve = 2 * o.max_jerk;
  EXPECT_THROW(BoundsEstimator(2, o), std::invalid_argument);

  PathPoint p;
  p.resize(2);
  TorqueAlongPath t;
  t.resize(2);
  EXPECT_THROW(BoundsEstimator(3, default_options()).estimate(p, 0, 0, t, test::uniform_limits(3, 1, 1, 1, 1, 1)),
               std::invalid_argument);
}

}  // namespace
}  // namespace tss::scaling
