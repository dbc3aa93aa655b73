// Self-tests of the optimality oracle against closed-form continuous minimum times and
// structural facts of the discrete problem.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "support/oracle.hpp"

namespace tss::oracle {
namespace {

constexpr double kT = 0.01;  // docs/filter.md#optimality-oracle: 10 ms keeps the LPs small

// Time to go from rest to velocity V (or back) as fast as possible with acceleration bound A
// and jerk bound J: a trapezoidal acceleration if A is reached, a triangular one otherwise.
double velocity_change_time(double V, double A, double J) {
  return V >= A * A / J ? V / A + A / J : 2 * std::sqrt(V / J);
}

// Continuous minimum time of a rest-to-rest move of length h > 0 that cruises at V: accelerate
// with (A_acc, J), cruise, decelerate with (A_dec, J). Each velocity change is symmetric about
// its midpoint, so it covers V/2 times its duration. NaN when h is too short to cruise.
double double_s_time(double h, double V, double A_acc, double A_dec, double J) {
  const double t_acc = velocity_change_time(V, A_acc, J);
  const double t_dec = velocity_change_time(V, A_dec, J);
  const double ramps = V * (t_acc + t_dec) / 2;
  return h >= ramps ? (t_acc + t_dec) + (h - ramps) / V : std::nan("");
}

TEST(Oracle, JerkOnlyRestToRestMatchesContinuousMinimumTime) {
  // Jerk +U, -U, +U for t, 2t, t: the velocity peaks at U t^2 and h = 2 U t^3, so the
  // minimum time is 4 t = cbrt(32 h / U).
  const double U = 5;
  for (const double h : {0.2, 1.0}) {
    const OracleProblem p{kT, {}, {h, 0, 0}, {-1e3, 1e3, -1e3, 1e3, -U, U}};
    const int n = minimum_samples(p, 1000);
    const double t_min = std::cbrt(32 * h / U);
    std::printf("jerk only, h = %g: N* = %d (%.3f s), continuous %.4f s\n", h, n, n * kT, t_min);
    // A zero-order-hold jerk is a continuous jerk, so the discrete time cannot be shorter.
    EXPECT_GE(n * kT, t_min - 1e-9);
    EXPECT_LE(n * kT, t_min + 2 * kT);
  }
}

TEST(Oracle, DoubleSRestToRestMatchesContinuousMinimumTime) {
  struct Case {
    double h;
    filter::Bounds b;
  };
  const Case cases[] = {
      {1.0, {-1, 0.65, -2, 1.6, -5, 5}},   // Table 1.1: S+ is reached, S- is not
      {-1.0, {-1, 0.65, -2, 1.6, -5, 5}},  // the other direction: both acceleration bounds reached
      {3.0, {-2, 1.5, -3, 2.0, -10, 10}},
  };
  for (const Case& c : cases) {
    const OracleProblem p{kT, {}, {c.h, 0, 0}, c.b};
    const int n = minimum_samples(p, 1000);
    const bool up = c.h > 0;
    const double t_min = double_s_time(std::abs(c.h), up ? c.b.dx_max : -c.b.dx_min,
                                       up ? c.b.ddx_max : -c.b.ddx_min,
                                       up ? -c.b.ddx_min : c.b.ddx_max, c.b.dddx_max);
    std::printf("double S, h = %g: N* = %d (%.3f s), continuous %.4f s\n", c.h, n, n * kT, t_min);
    ASSERT_TRUE(std::isfinite(t_min));
    // The velocity bound holds at samples only, so the discrete time may be a little shorter.
    EXPECT_NEAR(n * kT, t_min, 2 * kT);
  }
}

TEST(Oracle, FeasibilityIsMonotoneInTheHorizon) {
  std::mt19937 rng(20021);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto in = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  int reached = 0;
  for (int trial = 0; trial < 6; ++trial) {
    filter::Bounds b;
    b.dx_min = in(-2, -0.5);
    b.dx_max = in(0.5, 2);
    b.ddx_min = in(-4, -1);
    b.ddx_max = in(1, 4);
    b.dddx_min = in(-30, -10);
    b.dddx_max = in(10, 30);
    const filter::State start{in(-0.2, 0.2), in(0.3 * b.dx_min, 0.3 * b.dx_max),
                              in(0.3 * b.ddx_min, 0.3 * b.ddx_max)};
    // |ddr| <= 0.1 keeps dr(t) inside the velocity bounds over the 1 s searched.
    const filter::Reference ref{in(-0.3, 0.3), in(0.5 * b.dx_min, 0.5 * b.dx_max), in(-0.1, 0.1)};
    const OracleProblem p{kT, start, ref, b};
    const int max_samples = 100;
    const int n_star = minimum_samples(p, max_samples);
    if (n_star >= 0) ++reached;
    std::printf("trial %d: N* = %d\n", trial, n_star);
    const int last = n_star < 0 ? 30 : std::min(max_samples, n_star + 15);
    for (int n = 0; n <= last; ++n) {
      EXPECT_EQ(feasible_in(p, n), n_star >= 0 && n >= n_star) << "trial " << trial << ", N = " << n;
    }
  }
  EXPECT_GE(reached, 5);  // the starts are well inside the bounds, so nearly all are viable
}

// Long horizons are where a badly conditioned LP reports feasible problems infeasible.
TEST(Oracle, LongerHorizonsThanTheMinimumStayFeasible) {
  const OracleProblem p{kT, {}, {-1, 0, 0}, {-1, 0.65, -2, 1.6, -5, 5}};
  const int n_star = minimum_samples(p, 1000);
  ASSERT_GT(n_star, 0);
  EXPECT_FALSE(feasible_in(p, n_star - 1));
  for (const int extra : {1, 7, 63, 64, 150, 300}) {
    EXPECT_TRUE(feasible_in(p, n_star + extra)) << "N = " << n_star + extra;
  }
}

TEST(Oracle, StartOnTheReferenceNeedsNoSamples) {
  const filter::Bounds b{-1, 0.65, -2, 1.6, -5, 5};
  const filter::Reference ramp{0.4, 0.3, 0.0}, parabola{-2.0, -0.5, 0.2};
  EXPECT_EQ(minimum_samples(OracleProblem{kT, {0.4, 0.3, 0.0}, ramp, b}, 100), 0);
  EXPECT_EQ(minimum_samples(OracleProblem{kT, {-2.0, -0.5, 0.2}, parabola, b}, 100), 0);
  // Staying on it is feasible for any later horizon (u = 0 follows the parabola).
  EXPECT_TRUE(feasible_in(OracleProblem{kT, {-2.0, -0.5, 0.2}, parabola, b}, 37));
}

TEST(Oracle, SmallGenericOffsetIsCancelledDeadBeatInThreeSamples) {
  // The triple integrator has controllability index 3: a generic offset needs exactly three
  // jerks, and a small one needs jerks within the bounds.
  const filter::Bounds b{-1, 1, -2, 2, -5, 5};
  const OracleProblem p{kT, {1e-7, -2e-6, 3e-4}, {}, b};
  EXPECT_EQ(minimum_samples(p, 100), 3);
}

TEST(Oracle, InfeasibleProblemsReportNone) {
  const filter::Bounds b{-1, 0.65, -2, 1.6, -5, 5};
  // One period of full braking removes T^2/2 U of velocity only: R+ is violated at k = 1.
  EXPECT_EQ(minimum_samples(OracleProblem{kT, {0, 1.0, 0}, {1, 0, 0}, b}, 200), -1);
  // A reference faster than R+ can never be tracked.
  EXPECT_EQ(minimum_samples(OracleProblem{kT, {}, {0, 0.8, 0}, b}, 200), -1);
  // Too far for the horizon allowed.
  EXPECT_EQ(minimum_samples(OracleProblem{kT, {}, {10, 0, 0}, b}, 50), -1);
}

TEST(Oracle, BoundScheduleLiesBetweenItsLooserAndTighterConstantBounds) {
  const filter::Bounds loose{-1, 0.65, -2, 1.6, -5, 5}, tight{-1, 0.56, -2, 1.6, -5, 5};
  const filter::Reference step{1, 0, 0};
  const int n_loose = minimum_samples(OracleProblem{kT, {}, step, loose}, 1000);
  const int n_tight = minimum_samples(OracleProblem{kT, {}, step, tight}, 1000);
  // R+ drops from 0.65 to 0.56 at 1.2 s, while cruising (thesis Table 1.1).
  std::vector<filter::Bounds> schedule(120, loose);
  schedule.push_back(tight);
  const int n_sched = minimum_samples(ScheduledOracleProblem{kT, {}, step, schedule}, 1000);
  std::printf("R+ 0.65: N* = %d, 0.56: N* = %d, 0.65 then 0.56 at 1.2 s: N* = %d\n", n_loose,
              n_tight, n_sched);
  EXPECT_LT(n_loose, n_tight);
  EXPECT_GE(n_sched, n_loose);
  EXPECT_LE(n_sched, n_tight);
  // A one-entry schedule is the constant problem.
  EXPECT_EQ(minimum_samples(ScheduledOracleProblem{kT, {}, step, {loose}}, 1000), n_loose);
}

}  // namespace
}  // namespace tss::oracle
