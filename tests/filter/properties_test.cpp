// The properties of docs/filter.md#required-properties, each checked on every sample of 100k seeded random cases
// (starts at rest and in motion, steps, ramps and parabolas, asymmetric bounds).

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "filter/jerk_filter.hpp"
#include "random_cases.hpp"

namespace tss::filter {
namespace {

constexpr double kT = 0.01;
constexpr int kHorizon = 6000;  // long enough for the slowest drawn case; runs stop on landing
constexpr int kCases = 100000;
constexpr double kTolerance = 1e-9;  // relative, on velocity and acceleration bounds
constexpr int kSettleSamples = 30;   // samples watched after landing

// Continuous-time viability (stricter than the filter's discrete one): braking the
// acceleration to zero at full jerk keeps the velocity within its bounds.
bool viable(const State& s, const Bounds& b) {
  return (s.ddx <= 0 || s.dx + s.ddx * s.ddx / (2 * -b.dddx_min) <= b.dx_max) &&
         (s.ddx >= 0 || s.dx - s.ddx * s.ddx / (2 * b.dddx_max) >= b.dx_min);
}

// Counts changes of the jerk's sign, zeros skipped.
class SignChanges {
 public:
  void add(double jerk) {
    if (jerk == 0) return;
    const double sign = jerk > 0 ? 1 : -1;
    if (last_ != 0 && sign != last_) ++count_;
    last_ = sign;
  }
  int count() const { return count_; }

 private:
  double last_ = 0;
  int count_ = 0;
};

bool above(double value, double bound) { return value > bound + kTolerance * std::max(1.0, std::abs(bound)); }
bool below(double value, double bound) { return value < bound - kTolerance * std::max(1.0, std::abs(bound)); }

struct Outcome {
  int landed = -1;          // first sample on the reference, -1 if never
  int sign_changes = 0;     // of the jerk, zeros skipped
  bool jerk_ok = true, velocity_ok = true, acceleration_ok = true, tracking_ok = true;
  double overshoot = 0;     // beyond a rest-to-rest target, in the direction of motion
};

// Runs one transient under constant bounds until kSettleSamples after landing.
Outcome run(const testing::Case& c) {
  JerkFilter filter(kT, c.start);
  Reference ref = c.reference;
  Outcome out;
  SignChanges signs;
  const double direction = c.reference.r >= c.start.x ? 1 : -1;
  const Bounds& b = c.bounds;
  for (int k = 0; k < kHorizon; ++k) {
    const Sample s = filter.step(ref, b);
    if (s.jerk < b.dddx_min || s.jerk > b.dddx_max) out.jerk_ok = false;
    if (k > 0) {
      if (above(s.state.dx, b.dx_max) || below(s.state.dx, b.dx_min)) out.velocity_ok = false;
      if (above(s.state.ddx, b.ddx_max) || below(s.state.ddx, b.ddx_min)) out.acceleration_ok = false;
    }
    signs.add(s.jerk);
    out.sign_changes = signs.count();
    out.overshoot = std::max(out.overshoot, direction * (s.state.x - c.reference.r));
    if (out.landed >= 0) {
      // Exact tracking: on the reference, jerk exactly zero.
      if (!testing::on_reference(s.state, ref, kTolerance) || s.jerk != 0) out.tracking_ok = false;
      if (k - out.landed >= kSettleSamples) break;
    } else if (testing::on_reference(s.state, ref, kTolerance)) {
      out.landed = k;
      if (s.jerk != 0) out.tracking_ok = false;
    }
    ref = advance(ref, kT);
  }
  return out;
}

void print_case(int i, const testing::Case& c, const char* what) {
  std::printf("case %d (%s): start (%.17g, %.17g, %.17g) ref (%.17g, %.17g, %.17g) bounds [%g %g] [%g %g] [%g %g]\n",
              i, what, c.start.x, c.start.dx, c.start.ddx, c.reference.r, c.reference.dr, c.reference.ddr,
              c.bounds.dx_min, c.bounds.dx_max, c.bounds.ddx_min, c.bounds.ddx_max, c.bounds.dddx_min,
              c.bounds.dddx_max);
}

TEST(FilterProperties, HoldOnEverySampleOfRandomTransients) {
  testing::CaseGenerator generator(7);
  int jerk_bad = 0, velocity_bad = 0, acceleration_bad = 0, tracking_bad = 0, unconverged = 0;
  int many_sign_changes = 0, overshoots = 0, rest_to_rest = 0;
  int sign_histogram[8] = {};
  for (int i = 0; i < kCases; ++i) {
    const testing::Case c = generator.draw(4 * kHorizon * kT);
    const Outcome o = run(c);
    jerk_bad += !o.jerk_ok;
    velocity_bad += !o.velocity_ok;
    acceleration_bad += !o.acceleration_ok;
    tracking_bad += !o.tracking_ok;
    if (o.landed < 0) {
      ++unconverged;
      if (unconverged <= 3) print_case(i, c, "no convergence");
    }
    ++sign_histogram[std::min(o.sign_changes, 7)];
    if (o.sign_changes > 4) {
      ++many_sign_changes;
      if (many_sign_changes <= 3) print_case(i, c, "sign changes");
    }
    const bool at_rest = c.start.dx == 0 && c.start.ddx == 0 && c.shape == testing::ReferenceShape::step;
    if (at_rest) {
      ++rest_to_rest;
      if (o.overshoot > kTolerance * std::max(1.0, std::abs(c.reference.r))) {
        ++overshoots;
        if (overshoots <= 3) print_case(i, c, "overshoot");
      }
    }
    if (!o.velocity_ok && velocity_bad <= 3) print_case(i, c, "velocity");
    if (!o.acceleration_ok && acceleration_bad <= 3) print_case(i, c, "acceleration");
    if (!o.tracking_ok && tracking_bad <= 3) print_case(i, c, "tracking");
  }
  std::printf("%d cases (%d rest-to-rest steps); jerk sign changes per transient:", kCases, rest_to_rest);
  for (int n = 0; n < 8; ++n) std::printf(" %d%s: %d", n, n == 7 ? "+" : "", sign_histogram[n]);
  std::printf("\n");
  EXPECT_EQ(jerk_bad, 0) << "jerk bound exceeded";
  EXPECT_EQ(velocity_bad, 0) << "velocity bound exceeded from a viable start";
  EXPECT_EQ(acceleration_bad, 0) << "acceleration bound exceeded from a viable start";
  EXPECT_EQ(unconverged, 0) << "reference not reached within the horizon";
  EXPECT_EQ(tracking_bad, 0) << "left the reference, or a non-zero jerk on it";
  EXPECT_EQ(many_sign_changes, 0) << "more than 4 jerk sign changes in one transient";
  EXPECT_EQ(overshoots, 0) << "overshoot on a rest-to-rest step";
}

// Bounds that only loosen during a transient keep every sample feasible; bounds that drop
// below the current state are regained with the jerk bound intact: an acceleration excess is
// removed at the full jerk, and once regained a bound is not lost again; tracking resumes.
TEST(FilterProperties, BoundChangesMidTransient) {
  testing::CaseGenerator generator(11);
  int jerk_bad = 0, loosened_bad = 0, not_recovered = 0, lost_again = 0, slow_acceleration_recovery = 0,
      unconverged = 0;
  for (int i = 0; i < kCases / 10; ++i) {
    testing::Case c = generator.draw(4 * kHorizon * kT);
    c.reference.ddr = 0;  // keep the reference feasible under the tighter bounds
    c.reference.dr *= 0.3;
    const int change_at = static_cast<int>(generator.uniform(1, 60));
    const bool loosen = generator.uniform(0, 1) < 0.3;
    const double scale = loosen ? generator.uniform(1.0, 2.0) : generator.uniform(0.3, 0.9);
    Bounds after = c.bounds;
    after.dx_min *= scale;
    after.dx_max *= scale;
    after.ddx_min *= scale;
    after.ddx_max *= scale;
    JerkFilter filter(kT, c.start);
    Reference ref = c.reference;
    bool violated = false, recovered = false;
    int landed = -1;
    // Tightened bounds can be slow (R- of a tenth of a unit per second): allow a long horizon.
    for (int k = 0; k < 4 * kHorizon && (landed < 0 || k < landed + kSettleSamples); ++k) {
      const Bounds& b = k < change_at ? c.bounds : after;
      const Sample s = filter.step(ref, b);
      if (s.jerk < b.dddx_min || s.jerk > b.dddx_max) ++jerk_bad;
      // The bounds the state was produced under:
      const Bounds& made = k <= change_at ? c.bounds : after;
      const bool outside = above(s.state.dx, made.dx_max) || below(s.state.dx, made.dx_min) ||
                           above(s.state.ddx, made.ddx_max) || below(s.state.ddx, made.ddx_min);
      if (k > 0 && outside) {
        if (loosen) ++loosened_bad;
        if (recovered) ++lost_again;
        violated = true;
      } else if (violated && viable(s.state, after)) {
        recovered = true;  // inside and able to stay inside
      }
      if (k >= change_at && above(s.state.ddx, after.ddx_max)) {
        const double full = std::max(after.dddx_min, (after.ddx_max - s.state.ddx) / kT);
        if (s.jerk > full + 1e-9 * std::abs(full)) ++slow_acceleration_recovery;
      }
      if (k >= change_at && below(s.state.ddx, after.ddx_min)) {
        const double full = std::min(after.dddx_max, (after.ddx_min - s.state.ddx) / kT);
        if (s.jerk < full - 1e-9 * std::abs(full)) ++slow_acceleration_recovery;
      }
      if (k > change_at && testing::on_reference(s.state, ref, kTolerance)) {
        if (landed < 0) landed = k;
      }
      ref = advance(ref, kT);
    }
    if (violated && !recovered) ++not_recovered;
    if (landed < 0) {
      ++unconverged;
      if (unconverged <= 3) print_case(i, c, "no convergence after a bound change");
    }
  }
  EXPECT_EQ(jerk_bad, 0);
  EXPECT_EQ(loosened_bad, 0) << "a bound exceeded although the bounds only loosened";
  EXPECT_EQ(not_recovered, 0) << "a dropped bound never regained";
  EXPECT_EQ(lost_again, 0) << "a regained bound lost again";
  EXPECT_EQ(slow_acceleration_recovery, 0) << "acceleration excess not removed at full jerk";
  EXPECT_EQ(unconverged, 0) << "tracking did not resume";
}

// A reference the bounds make unreachable (a ramp faster than R+ or R-): the filter follows
// as closely as the bounds allow, never exceeds them, settles on the velocity bound, and does
// not chatter.
// landing_reference (types.hpp) one period on commands a jerk: from a state well inside its bounds the filter
// lands on it in one sample with that jerk, then rests on it. 100k seeded cases.
TEST(FilterProperties, LandingReferenceCommandsItsJerk) {
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int wrong_jerk = 0, not_resting = 0, landed = 0, rested = 0;
  for (int i = 0; i < 100000; ++i) {
    Bounds b;
    b.dx_max = 0.1 + 10 * unit(rng), b.dx_min = -(0.1 + 10 * unit(rng));
    b.ddx_max = 1 + 100 * unit(rng), b.ddx_min = -(1 + 100 * unit(rng));
    b.dddx_max = 10 + 5000 * unit(rng), b.dddx_min = -(10 + 5000 * unit(rng));
    // Inside the bounds with room to brake at a tenth of the jerk bound.
    const double ddx = (unit(rng) - 0.5) * std::min(b.ddx_max, -b.ddx_min) / 4;
    const double room = ddx * ddx / (2 * 0.1 * std::min(b.dddx_max, -b.dddx_min));
    const double dx = b.dx_min / 4 + room + unit(rng) * (b.dx_max / 4 - b.dx_min / 4 - 2 * room);
    if (room > (b.dx_max - b.dx_min) / 8) continue;
    const State start{10 * (unit(rng) - 0.5), dx, ddx};
    // Small enough that the landing stays within S as well.
    const double jerk_range = std::min(std::min(b.dddx_max, -b.dddx_min) / 10, std::min(b.ddx_max, -b.ddx_min) / (4 * kT));
    const double jerk = (unit(rng) - 0.5) * jerk_range;
    Reference ref = landing_reference(start, jerk, kT);
    JerkFilter filter(kT, start);
    const Sample first = filter.step(ref, b);
    ++landed;
    if (std::abs(first.jerk - jerk) > 1e-9 * b.dddx_max) ++wrong_jerk;
    ref = advance(ref, kT);
    // (It rests on a reference whose parabola is not about to cross a velocity bound.)
    const double soon = ref.dr + 20 * kT * ref.ddr;
    if (!viable({ref.r, ref.dr, ref.ddr}, b) || soon > b.dx_max / 2 || soon < b.dx_min / 2) continue;
    ++rested;
    if (!testing::on_reference(filter.state(), ref, kTolerance) || filter.step(ref, b).jerk != 0) ++not_resting;
  }
  EXPECT_EQ(wrong_jerk, 0);
  EXPECT_EQ(not_resting, 0);
  std::printf("landing references one period on: %d landings, %d rests checked\n", landed, rested);
  EXPECT_GT(rested, 50000);
}

TEST(FilterProperties, UnreachableReferenceIsFollowedAtTheBounds) {
  testing::CaseGenerator generator(13);
  int violations = 0, not_at_bound = 0, chattering = 0;
  for (int i = 0; i < 2000; ++i) {
    testing::Case c = generator.draw(kHorizon * kT);
    c.start = {c.start.x, 0, 0};
    const double direction = generator.uniform(0, 1) < 0.5 ? 1 : -1;
    const double bound = direction > 0 ? c.bounds.dx_max : c.bounds.dx_min;
    c.reference = {c.reference.r, bound * generator.uniform(1.2, 3.0), 0};
    JerkFilter filter(kT, c.start);
    Reference ref = c.reference;
    SignChanges signs;
    double dx = 0;
    for (int k = 0; k < 1500; ++k) {
      const Sample s = filter.step(ref, c.bounds);
      if (s.jerk < c.bounds.dddx_min || s.jerk > c.bounds.dddx_max || above(s.state.dx, c.bounds.dx_max) ||
          below(s.state.dx, c.bounds.dx_min) || above(s.state.ddx, c.bounds.ddx_max) ||
          below(s.state.ddx, c.bounds.ddx_min)) {
        ++violations;
      }
      signs.add(s.jerk);
      dx = s.state.dx;
      ref = advance(ref, kT);
    }
    if (std::abs(dx - bound) > kTolerance * std::max(1.0, std::abs(bound))) ++not_at_bound;
    if (signs.count() > 4) ++chattering;
  }
  EXPECT_EQ(violations, 0);
  EXPECT_EQ(not_at_bound, 0) << "the velocity should settle on the bound the reference exceeds";
  EXPECT_EQ(chattering, 0);
}

}  // namespace
}  // namespace tss::filter
