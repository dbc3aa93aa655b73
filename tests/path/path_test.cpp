// Paths, time laws and the chain rule: analytic derivatives against central differences,
// interpolation and continuity properties, monotonic time laws that end at rest.

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "path/chain_rule.hpp"
#include "path/cyclic_path.hpp"
#include "path/line_path.hpp"
#include "path/spline_path.hpp"
#include "path/time_law.hpp"

namespace tss {
namespace {

using path::PathPoint;

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (const double x : values) v[i++] = x;
  return v;
}

// Each analytic derivative against a central difference of the one below it.
void expect_derivatives_consistent(const path::Path& p, double u) {
  const double h = 1e-5;
  PathPoint at(p.dof()), plus(p.dof()), minus(p.dof());
  p.evaluate(u, at);
  p.evaluate(u + h, plus);
  p.evaluate(u - h, minus);
  EXPECT_LT(((plus.f - minus.f) / (2 * h) - at.df).cwiseAbs().maxCoeff(), 1e-7) << "f' at u = " << u;
  EXPECT_LT(((plus.df - minus.df) / (2 * h) - at.ddf).cwiseAbs().maxCoeff(), 1e-6) << "f'' at u = " << u;
  EXPECT_LT(((plus.ddf - minus.ddf) / (2 * h) - at.dddf).cwiseAbs().maxCoeff(), 1e-5) << "f''' at u = " << u;
}

std::vector<Eigen::VectorXd> waypoints() {
  return {vec({0, 1.5, -1.5}), vec({0.5, 1.0, -1.2}), vec({1.0, 0.6, -0.6}), vec({0.6, 0.3, -0.3}),
          vec({0.2, 0.8, -0.1})};
}

TEST(Path, LineIsParametrisedByLength) {
  const path::LinePath line(vec({-1.2, 0.8}), vec({0.6, -0.4}));
  EXPECT_DOUBLE_EQ(line.length(), std::hypot(1.8, 1.2));
  PathPoint p(2);
  line.evaluate(line.length(), p);
  EXPECT_NEAR(p.f[0], 0.6, 1e-15);
  EXPECT_NEAR(p.f[1], -0.4, 1e-15);
  EXPECT_NEAR(p.df.norm(), 1.0, 1e-15);
  EXPECT_EQ(p.ddf.norm(), 0.0);
  expect_derivatives_consistent(line, 0.7);
  EXPECT_THROW(path::LinePath(vec({1, 2}), vec({1, 2})), std::invalid_argument);
}

TEST(Path, SplineInterpolatesWithContinuousSecondDerivative) {
  const auto points = waypoints();
  const path::SplinePath spline(points);
  const auto& knots = spline.knots();
  ASSERT_EQ(knots.size(), points.size());
  PathPoint left(3), right(3);
  for (std::size_t k = 0; k < knots.size(); ++k) {
    spline.evaluate(knots[k], left);
    EXPECT_LT((left.f - points[k]).cwiseAbs().maxCoeff(), 1e-12) << "waypoint " << k;
  }
  // f, f', f'' continuous across the inner knots; f''' jumps there but is constant in between.
  const double e = 1e-9;
  for (std::size_t k = 1; k + 1 < knots.size(); ++k) {
    spline.evaluate(knots[k] - e, left);
    spline.evaluate(knots[k] + e, right);
    EXPECT_LT((left.df - right.df).cwiseAbs().maxCoeff(), 1e-7);
    EXPECT_LT((left.ddf - right.ddf).cwiseAbs().maxCoeff(), 1e-6);
  }
  spline.evaluate(0.1 * knots[1], left);
  spline.evaluate(0.9 * knots[1], right);
  EXPECT_LT((left.dddf - right.dddf).cwiseAbs().maxCoeff(), 1e-12);
  // Natural ends.
  spline.evaluate(0, left);
  spline.evaluate(spline.length(), right);
  EXPECT_LT(left.ddf.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(right.ddf.cwiseAbs().maxCoeff(), 1e-12);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, spline.length());
  for (int i = 0; i < 20; ++i) expect_derivatives_consistent(spline, u(rng));
}

TEST(Path, CyclicHasAnalyticDerivatives) {
  const path::CyclicPath cyclic(vec({0.3, 0.5}), vec({0.8, 0.9}), vec({0, 1.2}), 1.5, 10);
  PathPoint p(2);
  cyclic.evaluate(2.0, p);
  EXPECT_NEAR(p.f[1], 0.5 + 0.9 * std::sin(1.5 * 2.0 + 1.2), 1e-15);
  for (const double u : {0.3, 2.0, 7.7}) expect_derivatives_consistent(cyclic, u);
}

TEST(Path, EvaluationClampsToTheDomain) {
  const path::SplinePath spline(waypoints());
  PathPoint a(3), b(3);
  spline.evaluate(spline.length() + 5, a);
  spline.evaluate(spline.length(), b);
  EXPECT_EQ(a.f, b.f);
  spline.evaluate(-1, a);
  spline.evaluate(0, b);
  EXPECT_EQ(a.f, b.f);
}

// breaks: times where u''' may jump (piecewise continuous), skipped by the difference checks.
void expect_time_law_consistent(const path::TimeLaw& law, double u_final, std::vector<double> breaks) {
  const double h = 1e-6;
  double previous = -1;
  for (double t = 0; t <= law.end_time() + 0.5; t += 0.01) {
    const auto s = law.sample(t);
    EXPECT_GE(s.u, previous) << "monotonic at t = " << t;
    EXPECT_GE(s.du, 0) << t;
    previous = s.u;
    breaks.push_back(law.end_time());
    const bool near_break =
        std::any_of(breaks.begin(), breaks.end(), [&](double b) { return std::abs(t - b) < 2 * h; });
    if (t > h && !near_break) {
      const auto plus = law.sample(t + h), minus = law.sample(t - h);
      EXPECT_NEAR((plus.u - minus.u) / (2 * h), s.du, 1e-6) << t;
      EXPECT_NEAR((plus.du - minus.du) / (2 * h), s.ddu, 1e-5) << t;
      EXPECT_NEAR((plus.ddu - minus.ddu) / (2 * h), s.dddu, 1e-3) << t;
    }
  }
  const auto end = law.sample(law.end_time());
  EXPECT_NEAR(end.u, u_final, 1e-12);
  EXPECT_EQ(end.du, 0);
  EXPECT_EQ(end.ddu, 0);
}

TEST(TimeLaw, QuinticGoesRestToRestInTheTravelTime) {
  const path::QuinticRestToRest law(2.0, 1.5, 0.25);
  EXPECT_DOUBLE_EQ(law.end_time(), 1.75);
  EXPECT_EQ(law.sample(0.2).u, 0);
  // Peak speed of the quintic: 15/8 u_f / T_f at mid-travel.
  EXPECT_NEAR(law.sample(1.0).du, 15.0 / 8 * 2.0 / 1.5, 1e-12);
  expect_time_law_consistent(law, 2.0, {0.25});
}

TEST(TimeLaw, ConstantSpeedRampsSmoothlyAndStopsAtTheEnd) {
  const path::SmoothConstantSpeed law(10.0, 4.0, 0.5, 0.1);
  EXPECT_DOUBLE_EQ(law.end_time(), 0.1 + 0.5 + 10.0 / 4.0);
  EXPECT_DOUBLE_EQ(law.sample(1.5).du, 4.0);
  EXPECT_EQ(law.sample(1.5).ddu, 0.0);
  // Continuity of u and u' where the ramps meet the cruise.
  for (const double t : {0.6, law.end_time() - 0.5}) {
    const auto a = law.sample(t - 1e-9), b = law.sample(t + 1e-9);
    EXPECT_NEAR(a.u, b.u, 1e-8);
    EXPECT_NEAR(a.du, b.du, 1e-6);
    EXPECT_NEAR(a.ddu, b.ddu, 1e-5);
  }
  expect_time_law_consistent(law, 10.0, {0.1, 0.6, law.end_time() - 0.5});
  EXPECT_THROW(path::SmoothConstantSpeed(1.0, 4.0, 0.5), std::invalid_argument);
}

// q_d(t) = f(u(t)) differentiated numerically in time equals the chain rule 2.8-2.10.
TEST(ChainRule, MatchesNumericalTimeDerivatives) {
  const path::SplinePath spline(waypoints());
  const path::QuinticRestToRest law(spline.length(), 2.0);
  const auto reference_at = [&](double t) {
    PathPoint p(3);
    path::JointReference r(3);
    const auto s = law.sample(t);
    spline.evaluate(s.u, p);
    path::apply_chain_rule(p, s, r);
    return r;
  };
  const double h = 1e-5;
  for (const double t : {0.3, 0.8, 1.1, 1.7}) {
    const auto r = reference_at(t), plus = reference_at(t + h), minus = reference_at(t - h);
    EXPECT_LT(((plus.q - minus.q) / (2 * h) - r.dq).cwiseAbs().maxCoeff(), 1e-7) << t;
    EXPECT_LT(((plus.dq - minus.dq) / (2 * h) - r.ddq).cwiseAbs().maxCoeff(), 1e-6) << t;
    EXPECT_LT(((plus.ddq - minus.ddq) / (2 * h) - r.dddq).cwiseAbs().maxCoeff(), 1e-4) << t;
  }
}

}  // namespace
}  // namespace tss
