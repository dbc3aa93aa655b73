// The baseline filter reproduces the behaviour docs/filter.md#baseline-zm2002 documents for it: it converges,
// overshoots the velocity and acceleration bounds slightly, and chatters.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "filter/zm2002_filter.hpp"

namespace tss::filter {
namespace {

struct Response {
  std::vector<Sample> samples;
  std::vector<Reference> references;
};

// Runs the filter for `count` samples on a reference moving along its parabola.
Response simulate(double T, State start, Reference reference, const Bounds& bounds, int count) {
  Zm2002Filter filter(T, start);
  Response run;
  run.samples.reserve(static_cast<std::size_t>(count));
  run.references.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    run.references.push_back(reference);
    run.samples.push_back(filter.step(reference, bounds));
    reference = advance(reference, T);
  }
  return run;
}

// Time of the first sample after which |x - r| stays below tol; negative if it never does.
double settling_time(const Response& run, double T, double tol) {
  for (std::size_t k = run.samples.size(); k-- > 0;) {
    if (std::abs(run.samples[k].state.x - run.references[k].r) >= tol) {
      return k + 1 < run.samples.size() ? static_cast<double>(k + 1) * T : -1.0;
    }
  }
  return 0.0;
}

// Sign changes of the jerk over the first `count` samples, ignoring zero samples in between.
int jerk_sign_changes(const Response& run, std::size_t count) {
  int changes = 0;
  double last = 0;
  for (std::size_t k = 0; k < std::min(count, run.samples.size()); ++k) {
    const Sample& s = run.samples[k];
    if (s.jerk == 0) continue;
    if (last != 0 && (s.jerk > 0) != (last > 0)) ++changes;
    last = s.jerk;
  }
  return changes;
}

const Bounds kTable11{-1.0, 0.65, -2.0, 1.6, -5.0, 5.0};

TEST(Zm2002Filter, UnitStepMatchesDocumentedBehaviour) {
  // 8 s: the documented count of about 1100 sign changes is over this run length, because
  // the law keeps chattering (a limit cycle of about 116 changes/s) after it has converged.
  const double T = 1e-3;
  const Response run = simulate(T, {}, {1.0, 0, 0}, kTable11, 8000);

  const double t_conv = settling_time(run, T, 1e-3);
  double dx_max = 0, ddx_max = 0, dx_min = 0, ddx_min = 0;
  for (const Sample& s : run.samples) {
    dx_max = std::max(dx_max, s.state.dx);
    dx_min = std::min(dx_min, s.state.dx);
    ddx_max = std::max(ddx_max, s.state.ddx);
    ddx_min = std::min(ddx_min, s.state.ddx);
  }
  const int changes = jerk_sign_changes(run, run.samples.size());
  const int transient_changes = jerk_sign_changes(run, static_cast<std::size_t>(t_conv / T));
  std::printf("zm2002 unit step: converged at %.3f s, dx in [%.5f, %.5f], ddx in [%.5f, %.5f], "
              "%d jerk sign changes in the transient, %d in 8 s\n",
              t_conv, dx_min, dx_max, ddx_min, ddx_max, transient_changes, changes);

  EXPECT_GT(t_conv, 1.8);
  EXPECT_LT(t_conv, 2.6);
  // Slightly beyond the bounds, by about one sample of jerk, and not far beyond.
  EXPECT_GT(dx_max, 0.65);
  EXPECT_LT(dx_max, 0.66);
  EXPECT_GT(ddx_max, 1.6);
  EXPECT_LT(ddx_max, 1.6 + 2 * 5.0 * T);
  EXPECT_GT(ddx_min, -2.0 - 2 * 5.0 * T);
  EXPECT_GT(dx_min, -1.0);
  EXPECT_GT(transient_changes, 200);
  EXPECT_GT(changes, 800);
  EXPECT_LT(changes, 1400);
  // Exact landing is impossible for it, but it does settle near the reference.
  EXPECT_NEAR(run.samples.back().state.x, 1.0, 1e-3);
  EXPECT_NEAR(run.samples.back().state.dx, 0.0, 1e-2);
}

TEST(Zm2002Filter, JerkNeverExceedsTheSmallerJerkBound) {
  const double T = 1e-3;
  const Bounds asymmetric{-1.5, 0.8, -2.5, 1.2, -8.0, 5.0};
  const Reference references[] = {{1.0, 0, 0}, {-2.0, 0, 0}, {0.5, 0.3, 0}, {0.0, -0.2, 0.05}};
  const State starts[] = {{}, {0.3, 0.5, -1.0}, {-1.0, -1.2, 2.0}};
  for (const Reference& ref : references) {
    for (const State& start : starts) {
      const Response run = simulate(T, start, ref, asymmetric, 4000);
      for (const Sample& s : run.samples) {
        ASSERT_TRUE(std::isfinite(s.state.x) && std::isfinite(s.state.dx) && std::isfinite(s.state.ddx));
        ASSERT_TRUE(s.jerk == 5.0 || s.jerk == 0.0 || s.jerk == -5.0) << s.jerk;
      }
    }
  }
}

TEST(Zm2002Filter, StateUpdateIsEulerOnAccelerationTrapezoidOnVelocityAndPosition) {
  const double T = 1e-3;
  const State start{0.2, -0.1, 0.4};
  Zm2002Filter filter(T, start);
  const Sample s = filter.step({1.0, 0, 0}, kTable11);
  EXPECT_EQ(s.state.x, start.x);
  EXPECT_EQ(s.jerk, 5.0);  // far below the reference, velocity and acceleration inside bounds
  const State& next = filter.state();
  EXPECT_DOUBLE_EQ(next.ddx, start.ddx + T * s.jerk);
  EXPECT_DOUBLE_EQ(next.dx, start.dx + T * start.ddx + T * T / 2 * s.jerk);
  EXPECT_DOUBLE_EQ(next.x, start.x + T * start.dx + T * T / 2 * start.ddx + T * T * T / 4 * s.jerk);
}

// The velocity bound acts on x, not on the error: the law must shift it by the ramp's slope.
TEST(Zm2002Filter, ConvergesToARampRespectingTheVelocityBoundOfX) {
  const double T = 1e-3;
  const Response run = simulate(T, {}, {0.5, 0.3, 0}, kTable11, 6000);
  const double t_conv = settling_time(run, T, 1e-3);
  double dx_max = 0;
  for (const Sample& s : run.samples) dx_max = std::max(dx_max, s.state.dx);
  std::printf("zm2002 ramp: converged at %.3f s, peak velocity %.5f\n", t_conv, dx_max);
  EXPECT_GT(t_conv, 0.0);
  EXPECT_LT(t_conv, 4.0);
  EXPECT_GT(dx_max, 0.6);
  EXPECT_LT(dx_max, 0.66);
}

}  // namespace
}  // namespace tss::filter
