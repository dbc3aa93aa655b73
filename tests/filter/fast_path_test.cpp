// The fast path of JerkFilter (Decision::fast) against the whole decision every sample
// (Decision::full): the same inputs, the same outputs and state bit for bit, on random
// transients whose bounds and references change at random samples.

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "filter/jerk_filter.hpp"
#include "filter/stopping.hpp"
#include "random_cases.hpp"

// Every malloc of this program is counted, but not with the sanitizers.
#ifndef TSS_NO_MALLOC_COUNT
#include "support/malloc_counter.hpp"
#endif

namespace tss::filter {
namespace {

bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

bool same(const State& a, const State& b) { return same(a.x, b.x) && same(a.dx, b.dx) && same(a.ddx, b.ddx); }

struct Totals {
  long samples = 0, differing = 0, cruise = 0;
  long stop_bound = 0;     // samples found off the braking surface from bounds on the stop
  long parabola_rest = 0;  // samples on a parabola (ddr != 0) with jerk 0
  long jittered = 0;       // samples whose bounds differ from the last sample's
};

// One transient of len samples from a drawn case; at random samples the bounds are redrawn or
// scaled (tightened below the state too), or jittered every sample for a while (as the TSS's
// bounds move), the reference is redrawn, pushed beyond a velocity bound, turned into a
// parabola heading for a velocity bound (jerk 0 stops being viable on it), or re-evaluated from
// its parabola instead of advanced (not the predicted bits).
void run_transient(testing::CaseGenerator& g, double T, int len, Totals& totals) {
  const testing::Case c = g.draw(20);
  JerkFilter fast(T, c.start, JerkFilter::Decision::fast);
  JerkFilter full(T, c.start, JerkFilter::Decision::full);
  Reference ref = c.reference;
  Bounds b = c.bounds;
  int jitter = 0;  // samples of jittered bounds left
  for (int k = 0; k < len; ++k) {
    const Sample a = fast.step(ref, b);
    const Sample f = full.step(ref, b);
    ++totals.samples;
    if (ref.ddr != 0 && a.jerk == 0 && same(a.state, State{ref.r, ref.dr, ref.ddr})) ++totals.parabola_rest;
    if (!same(a.state, f.state) || !same(a.jerk, f.jerk) || !same(fast.state(), full.state())) {
      if (++totals.differing <= 5) {
        std::printf("differ at sample %d: jerk %.17g vs %.17g, state (%.17g %.17g %.17g) vs (%.17g %.17g %.17g)\n",
                    k, a.jerk, f.jerk, fast.state().x, fast.state().dx, fast.state().ddx, full.state().x,
                    full.state().dx, full.state().ddx);
      }
      return;
    }
    const double u = g.uniform(0, 1);
    if (u < 0.002) {
      b = g.bounds();
    } else if (u < 0.004) {
      const double s = g.uniform(0.3, 1.5);
      b.dx_min *= s;
      b.dx_max *= s;
      b.ddx_min *= s;
      b.ddx_max *= s;
    } else if (u < 0.006) {
      ref = g.reference(b, static_cast<testing::ReferenceShape>(k % 3), 5);
    } else if (u < 0.007) {
      ref = {ref.r, (k % 2 ? b.dx_max : b.dx_min) * g.uniform(1.1, 2), 0};  // unreachable: cruise at the bound
    } else if (u < 0.0075) {
      // Reset both mid-transient (and so the caches of the fast path).
      const State s{ref.r + g.uniform(-1, 1), 0, 0};
      fast.reset(s);
      full.reset(s);
    } else if (u < 0.0085) {
      // A parabola from within the velocity bounds toward one of them.
      const bool up = k % 2 == 0;
      ref = {ref.r, g.uniform(0.5, 0.95) * (up ? b.dx_max : b.dx_min), g.uniform(0.1, 0.5) * (up ? b.ddx_max : b.ddx_min)};
    } else if (u < 0.0095) {
      jitter = static_cast<int>(g.uniform(20, 400));
    }
    if (jitter > 0) {
      --jitter;
      ++totals.jittered;
      const double s = 1 + g.uniform(-1e-3, 1e-3);
      b.dx_max *= s;
      b.ddx_min *= s;
      b.dddx_max *= 2 - s;
    }
    if (u > 0.5 && u < 0.6) {
      ref = {ref.r + T * ref.dr + ref.ddr / 2 * T * T, ref.dr + ref.ddr * T, ref.ddr};
    } else {
      ref = advance(ref, T);
    }
  }
  totals.cruise += fast.cruise_samples();
  totals.stop_bound += fast.stop_bound_samples();
}

TEST(FilterFastPath, EqualsTheFullDecisionBitForBitOnRandomTransients) {
  testing::CaseGenerator generator(20261215);
  Totals totals;
  int transients = 0;
  while (totals.samples < 1000000) {
    const double T = generator.uniform(0, 1) < 0.5 ? 0.001 : 0.01;
    run_transient(generator, T, static_cast<int>(generator.uniform(200, 3000)), totals);
    ++transients;
  }
  std::printf("%d transients, %ld samples, %ld by the cruise path, %ld by the stop-bound test, %ld resting on a "
              "parabola, %ld with jittered bounds, %ld differing\n",
              transients, totals.samples, totals.cruise, totals.stop_bound, totals.parabola_rest, totals.jittered,
              totals.differing);
  EXPECT_EQ(totals.differing, 0);
  EXPECT_GE(totals.samples, 100000);
  EXPECT_GT(totals.cruise, totals.samples / 20) << "the fast path should be exercised";
  EXPECT_GT(totals.stop_bound, totals.samples / 10) << "the stop-bound test should be exercised";
  EXPECT_GT(totals.parabola_rest, totals.samples / 100) << "resting on parabolas should be exercised";
  EXPECT_GT(totals.jittered, totals.samples / 20) << "bounds that change every sample should be exercised";
}

// A long cruise at a velocity bound (a ramp faster than R+) and a long rest on a ramp: the
// cases the fast path is for, sample after sample.
TEST(FilterFastPath, EqualsTheFullDecisionWhileCruisingAndResting) {
  const double T = 0.001;
  const Bounds b{-2, 1.5, -4, 5, -30, 25};
  long cruise = 0;
  for (const Reference start : {Reference{3, 2.5, 0}, Reference{-3, -2.5, 0}, Reference{1, 0.5, 0}}) {
    JerkFilter fast(T, {0, 0, 0});
    JerkFilter full(T, {0, 0, 0}, JerkFilter::Decision::full);
    Reference ref = start;
    for (int k = 0; k < 20000; ++k) {
      const Sample a = fast.step(ref, b);
      const Sample f = full.step(ref, b);
      ASSERT_TRUE(same(a.state, f.state) && same(a.jerk, f.jerk)) << "sample " << k;
      ref = advance(ref, T);
    }
    cruise += fast.cruise_samples();
  }
  EXPECT_GT(cruise, 20000);
}

// Resting on parabolas that head for a velocity bound, from on the reference: the sample where
// jerk 0 stops being viable (the filter leaves the parabola to brake onto the bound) is the same.
TEST(FilterFastPath, EqualsTheFullDecisionLeavingAParabolaForAVelocityBound) {
  const Bounds b{-2, 1.5, -4, 5, -30, 25};
  for (const double T : {0.001, 0.01}) {
    for (const double ddr : {0.3, 0.05, -0.2, -1.1, 2.5}) {
      Reference ref{1, 0.2, ddr};
      JerkFilter fast(T, {ref.r, ref.dr, ref.ddr});
      JerkFilter full(T, {ref.r, ref.dr, ref.ddr}, JerkFilter::Decision::full);
      int resting = 0, left = -1;
      for (int k = 0; k < static_cast<int>(30 / T); ++k) {
        const Sample a = fast.step(ref, b);
        const Sample f = full.step(ref, b);
        ASSERT_TRUE(same(a.state, f.state) && same(a.jerk, f.jerk)) << "T " << T << " ddr " << ddr << " sample " << k;
        if (a.jerk == 0 && same(a.state, State{ref.r, ref.dr, ref.ddr})) {
          ++resting;
        } else if (left < 0) {
          left = k;
        }
        ref = advance(ref, T);
      }
      EXPECT_GT(resting, 10) << "T " << T << " ddr " << ddr;
      EXPECT_GT(left, 0) << "the reference should leave the bounds";
    }
  }
}

// The bounds on the stop's offset that the stop-bound test uses hold on random stops (states, bounds and
// sample times over many decades, zeros and subnormals among them), and are tight for many.
TEST(FilterFastPath, StopOffsetBoundsHoldOnRandomStops) {
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> unit(0, 1);
  const auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  const auto sign = [&] { return unit(rng) < 0.5 ? -1.0 : 1.0; };
  const double specials[] = {0.0, -0.0, 1e-300, -1e-300, 4.9e-324, 1.0, -1.0};
  const long count = 1000000;
  long bounded = 0, tight = 0, outside = 0;
  for (long i = 0; i < count; ++i) {
    const double T = i % 3 == 0 ? 1e-3 : (i % 3 == 1 ? 1e-2 : log_uniform(1e-5, 1e-1));
    StopLimits limits{log_uniform(1e-2, 1e5), log_uniform(1e-2, 1e5), log_uniform(1e-9, 1e3), log_uniform(1e-9, 1e3)};
    double de = sign() * log_uniform(1e-12, 1e4), dde = sign() * log_uniform(1e-10, 1e4);
    if (i % 2 == 0) {  // the filter's scales, accelerations up to and beyond the rooms
      limits = {log_uniform(1, 100), log_uniform(1, 100), log_uniform(0.1, 20), log_uniform(0.1, 20)};
      de = sign() * log_uniform(1e-6, 10);
      dde = i % 4 == 0 ? (unit(rng) < 0.5 ? limits.room_up : -limits.room_down) * 1.2 * unit(rng)
                       : sign() * log_uniform(1e-6, 20);
    }
    if (i % 97 == 0) de = specials[i % 7];
    if (i % 89 == 0) dde = specials[(i / 7) % 7];
    if (i % 13 == 0) limits.jerk_down = limits.jerk_up;
    const StopConstants constants(limits.jerk_up, limits.jerk_down, T);
    const double offset = fastest_stop(de, dde, limits.room_up, limits.room_down, constants, Stop{}).offset;
    const double upper = stop_offset_upper_bound(de, dde, limits.room_up, limits.room_down, constants);
    const double lower = stop_offset_lower_bound(de, dde, limits.room_up, limits.room_down, constants);
    if (!(lower <= offset && offset <= upper) || !same(offset, fastest_stop(de, dde, limits, T).offset)) {
      if (++outside <= 5) {
        std::printf("outside: de %.17g dde %.17g limits (%.17g %.17g %.17g %.17g) T %.17g: %.17g not in "
                    "[%.17g, %.17g]\n",
                    de, dde, limits.jerk_up, limits.jerk_down, limits.room_up, limits.room_down, T, offset, lower,
                    upper);
      }
    }
    if (std::isfinite(upper) && std::isfinite(lower)) {
      ++bounded;
      if (upper - lower <= 0.1 * std::abs(offset)) ++tight;
    }
  }
  std::printf("%ld stops, %ld bounded both ways, %ld within 10 %% of the offset, %ld outside\n", count, bounded, tight,
              outside);
  EXPECT_EQ(outside, 0);
  EXPECT_GT(bounded, count / 2);
  EXPECT_GT(tight, count / 20);
}

// The stop is the same, bit for bit, whatever the last stop its sample counts are guessed from:
// one sample before along it (the guesses right), counts a sample off, far off (beyond
// max_sample_corrections), none, or not numbers; stops at the filter's scales and over many decades.
TEST(FilterFastPath, StopIsTheSameWhateverTheLastStop) {
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> unit(0, 1);
  const auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  const auto sign = [&] { return unit(rng) < 0.5 ? -1.0 : 1.0; };
  const long count = 200000;
  long differing = 0, with_first_phase = 0, with_hold = 0;
  for (long i = 0; i < count; ++i) {
    double T = i % 2 == 0 ? 1e-3 : log_uniform(1e-4, 1e-1);
    StopLimits limits{log_uniform(1, 100), log_uniform(1, 100), log_uniform(0.1, 20), log_uniform(0.1, 20)};
    double de = sign() * log_uniform(1e-6, 10), dde = sign() * log_uniform(1e-6, 20);
    if (i % 3 == 2) {  // over many decades, as StopOffsetBoundsHoldOnRandomStops
      T = log_uniform(1e-5, 1e-1);
      limits = {log_uniform(1e-2, 1e5), log_uniform(1e-2, 1e5), log_uniform(1e-9, 1e3), log_uniform(1e-9, 1e3)};
      de = sign() * log_uniform(1e-12, 1e4);
      dde = sign() * log_uniform(1e-10, 1e4);
    }
    const Stop plain = fastest_stop(de, dde, limits, T);
    if (plain.first_phase > 0) ++with_first_phase;
    if (plain.hold >= 1) ++with_hold;
    const StopConstants constants(limits.jerk_up, limits.jerk_down, T);
    const double off = std::floor(log_uniform(1, 40));
    // last.first_phase - 1 and last.hold (or last.hold - 1 without a first phase) are the guesses.
    for (const double first_phase : {plain.first_phase + 1, plain.first_phase, plain.first_phase + 2,
                                     plain.first_phase + 1 - off, plain.first_phase + 1 + off, 0.0, std::nan("")}) {
      for (const double hold : {plain.hold, plain.hold + 1, plain.hold - 1, plain.hold - off, plain.hold + off, -1.0,
                                std::nan("")}) {
        Stop last;
        last.first_phase = first_phase;
        last.hold = hold;
        const Stop s = fastest_stop(de, dde, limits.room_up, limits.room_down, constants, last);
        if (!same(s.offset, plain.offset) || !same(s.first_jerk, plain.first_jerk) || !same(s.samples, plain.samples) ||
            !same(s.first_phase, plain.first_phase) || !same(s.hold, plain.hold)) {
          if (++differing <= 5) {
            std::printf("differ: de %.17g dde %.17g T %.17g last (%.17g, %.17g): offset %.17g vs %.17g\n", de, dde, T,
                        first_phase, hold, s.offset, plain.offset);
          }
        }
      }
    }
  }
  std::printf("%ld stops, %ld with a first phase, %ld with a hold, %ld differing\n", count, with_first_phase, with_hold,
              differing);
  EXPECT_EQ(differing, 0);
  EXPECT_GT(with_first_phase, count / 10);
  EXPECT_GT(with_hold, count / 10);
}

// step() allocates nothing, on either decision, through transients, cruise, rest and resets.
#ifndef TSS_NO_MALLOC_COUNT
TEST(FilterFastPath, StepAllocatesNothing) {
  testing::CaseGenerator generator(3);
  long steps = 0, during = 0;
  for (int i = 0; i < 50; ++i) {
    const testing::Case c = generator.draw(20);
    JerkFilter fast(0.001, c.start);
    JerkFilter full(0.001, c.start, JerkFilter::Decision::full);
    Reference ref = c.reference;
    const long before = tss::test::malloc_calls.load();
    for (int k = 0; k < 4000; ++k) {
      if (k == 2000) ref = {ref.r, 2 * c.bounds.dx_max, 0};
      if (k == 3500) {
        fast.reset(c.start);
        full.reset(c.start);
      }
      fast.step(ref, c.bounds);
      full.step(ref, c.bounds);
      ref = advance(ref, 0.001);
      steps += 2;
    }
    during += tss::test::malloc_calls.load() - before;
  }
  EXPECT_EQ(during, 0) << "over " << steps << " steps";
  EXPECT_GT(tss::test::malloc_calls.load(), 0) << "the counter counts (the test framework allocates)";
}
#endif

}  // namespace
}  // namespace tss::filter
