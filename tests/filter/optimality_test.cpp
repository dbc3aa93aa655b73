// Minimum time, judged by the optimality oracle (docs/filter.md#optimality-oracle): over seeded random cases the
// proposed filter lands on the reference in the LP's minimum number of samples N*, or one more.
//
// Why one more is allowed: the LP bounds the velocity only at the samples, and in a few cases
// (2 of these 1000) its minimum cruises at a velocity bound with an acceleration alternating in
// sign every sample, which puts the velocity above the bound between samples and gains a
// fraction of a sample. The filter does not chatter (property 6), so it cannot follow.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include <gtest/gtest.h>

#include "filter/jerk_filter.hpp"
#include "random_cases.hpp"
#include "support/oracle.hpp"

namespace tss::filter {
namespace {

constexpr double kT = 0.01;        // docs/filter.md#optimality-oracle: keeps N small for the LP
constexpr int kHorizon = 1500;     // samples
constexpr int kCases = 1000;
constexpr double kBoundTolerance = 1e-9;  // the oracle's own relaxation of every bound

struct FilterRun {
  int landed = -1;          // samples until the state equals the reference (and stays for 50 more)
  bool within_bounds = true;
};

bool within(double value, double lo, double hi) {
  return value >= lo - kBoundTolerance * (1 + std::abs(lo)) &&
         value <= hi + kBoundTolerance * (1 + std::abs(hi));
}

FilterRun run_filter(const testing::Case& c) {
  JerkFilter filter(kT, c.start);
  Reference ref = c.reference;
  FilterRun run;
  int landed = -1;
  for (int k = 0; k < kHorizon; ++k) {
    const Sample s = filter.step(ref, c.bounds);
    // What the LP constrains: the jerk, and the state at every sample after the start.
    run.within_bounds = run.within_bounds && within(s.jerk, c.bounds.dddx_min, c.bounds.dddx_max) &&
                        (k == 0 || (within(s.state.dx, c.bounds.dx_min, c.bounds.dx_max) &&
                                    within(s.state.ddx, c.bounds.ddx_min, c.bounds.ddx_max)));
    if (testing::on_reference(s.state, ref, 1e-9)) {
      if (landed < 0) landed = k;
      if (k - landed >= 50) {
        run.landed = landed;
        return run;
      }
    } else {
      landed = -1;
    }
    ref = advance(ref, kT);
  }
  return run;
}

TEST(FilterOptimality, WithinOneSampleOfTheOracleOnRandomCases) {
  testing::CaseGenerator generator(20261213);
  std::map<int, int> histogram;  // filter samples - N*  ->  count
  int worst = 0;
  for (int cases = 0; cases < kCases; ++cases) {
    const testing::Case c = generator.draw(kHorizon * kT);
    const FilterRun run = run_filter(c);
    ASSERT_GE(run.landed, 0) << "no convergence in case " << cases;
    // Within the LP's constraints, the filter's own trajectory is a witness that N = landed is
    // feasible; walk down from there to N* (the gap is small: one LP per case, mostly).
    ASSERT_TRUE(run.within_bounds) << "case " << cases;
    const oracle::OracleProblem problem{kT, c.start, c.reference, c.bounds};
    int gap = 0;
    while (gap < 10 && run.landed - gap - 1 >= 0 && oracle::feasible_in(problem, run.landed - gap - 1)) ++gap;
    if (gap == 10) gap = run.landed - oracle::minimum_samples(problem, run.landed);
    ++histogram[gap];
    worst = std::max(worst, gap);
    if (gap > 0) {
      std::printf("case %d: gap %d  start (%g, %g, %g)  ref (%g, %g, %g)  bounds [%g %g] [%g %g] [%g %g]\n",
                  cases, gap, c.start.x, c.start.dx, c.start.ddx, c.reference.r, c.reference.dr,
                  c.reference.ddr, c.bounds.dx_min, c.bounds.dx_max, c.bounds.ddx_min, c.bounds.ddx_max,
                  c.bounds.dddx_min, c.bounds.dddx_max);
    }
  }
  std::printf("filter samples - N* over %d cases:\n", kCases);
  for (const auto& [gap, count] : histogram) std::printf("  %3d: %d\n", gap, count);
  EXPECT_LE(worst, 1);
}

}  // namespace
}  // namespace tss::filter
