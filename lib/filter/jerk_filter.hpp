#pragma once
// The discrete-time jerk-limited filter of thesis ch.1 (docs/filter.md#the-step-in-order).
//
// Tracks a reference made of steps, ramps and parabolas in minimum time under asymmetric,
// time-varying bounds on velocity, acceleration and jerk, with a zero-order-hold jerk.
// Each step(), in this order:
//  1. on the reference already (error at the rounding floor, precision::snap_ulps) and jerk 0
//     viable (the reference's parabola is not about to cross a velocity bound): stay on it
//     exactly, jerk 0;
//  2. if the reference can be landed on exactly in three samples within every bound
//     (dead-beat), take the first of those three jerks;
//  3. else if it can be landed on in four samples (a one-parameter family: the first jerk is
//     free, the other three are the dead-beat of the state it leads to), take the feasible
//     first jerk nearest to the braking-surface jerk of 4.;
//  4. otherwise ride the discrete braking surface sigma = e + fastest_stop(de, dde).offset = 0
//     of stopping.hpp, clamped to the viable interval of velocity_guard.hpp: on the surface
//     the stop's own jerk (it keeps the next state on the surface exactly, so the stop lands
//     on the reference at its last sample); off it the jerk that puts the next state on it
//     (sigma of the next state is increasing in the jerk), which far from it is a full-bound
//     jerk. The jerk is bang, zero, or one intermediate value on each phase change of the
//     stop: no chattering, and the landing is as early as the discrete dynamics allow.
// step() has no allocation and no unbounded loop.
//
// Fast path (Decision::fast, the default): the same decision, bit for bit, without re-deriving
// what cannot have changed. Every shortcut is either a memo keyed bit for bit on all the
// inputs of a pure computation, or a test proven to give the answer of the computation it
// skips (a three- or four-sample landing is refused as soon as the first jerk it would need is
// out of bounds, or when the error is provably too far from the reference for any landing in
// four samples within the jerk bound; the velocity bounds are out of reach, so the viable
// interval is the acceleration part's). The bounds are compared with the last sample's once
// per step; what depends on them alone (the jerk limits, the far test's threshold, the stop's
// constants) is kept until they change, and the memos made under them are cleared then. The
// viable interval is kept in two parts: what depends on the acceleration (of the state, of the
// reference) and the velocity terms. Cruising (a sample off the braking surface that took the
// full-bound jerk toward it, and a next sample with the same velocity, acceleration, reference
// slope and curvature and bounds: at a velocity bound, at a jerk or acceleration bound with the
// state unchanged, toward a far reference) re-checks only what depends on the position; resting
// on the reference checks its feasibility against the kept limits, the on-reference test, and on
// a parabola whether its slope is within an interval where the velocity bounds were proven out
// of reach. Far off the braking surface, the full-bound jerk toward it is taken when bounds on the
// next state's stop offset already put it beyond the tolerance, without the stop (the stop-bound
// test).
// Riding the braking surface is not shortcut: whether the state is still on it to the tolerance
// needs the stop's offset, whose rounding cannot be predicted; the stop only guesses its sample
// counts from the last sample's stop, and uses a guess only where it is checked. Decision::full
// runs the whole decision every sample (for tests).

#include <array>

#include "filter/stopping.hpp"
#include "filter/trajectory_filter.hpp"
#include "filter/velocity_guard.hpp"

namespace tss::filter {

class JerkFilter final : public TrajectoryFilter {
 public:
  // Whether step() may reuse what it derived at the last sample (same outputs bit for bit).
  enum class Decision { fast, full };

  // sample_time T > 0 [s]; initial state of the output.
  JerkFilter(double sample_time, const State& initial, Decision decision = Decision::fast);

  Sample step(const Reference& reference, const Bounds& bounds) override;
  void reset(const State& state) override {
    state_ = state;
    side_ = SurfaceSide::on;
    cruise_.valid = false;
  }
  const State& state() const override { return state_; }
  // Samples decided by the cruise path since construction (a statistic for tests and benchmarks).
  long cruise_samples() const { return cruise_samples_; }
  // Samples found off the braking surface from a bound on the stop, without the stop (a
  // statistic for tests and benchmarks).
  long stop_bound_samples() const { return stop_bound_samples_; }
  double sample_time() const override { return T_; }

 private:
  // Jerks (u0, u1, u2) that bring the error state to zero in exactly three samples.
  std::array<double, 3> dead_beat(double e, double de, double dde) const;
  bool dead_beat_feasible(const std::array<double, 3>& jerks, const Reference& reference,
                          const Bounds& bounds) const;
  // The interval of first jerks for which a four-sample landing stays within every bound;
  // lower > upper when there is none.
  std::array<double, 2> four_sample_landing(const Reference& reference, const Bounds& bounds) const;
  double surface_jerk(const Reference& reference, const Bounds& bounds);
  // fastest_stop, remembering the last answer: cruising (at a velocity bound, or toward a
  // far reference) asks for the same stop sample after sample.
  const Stop& cached_stop(double de, double dde, const StopLimits& limits);

  // Where the last braking-surface step found the state; only a hint of which evaluation to
  // try first (the result does not depend on it).
  enum class SurfaceSide { on, below, above };

  double T_;
  State state_;
  SurfaceSide side_ = SurfaceSide::on;
  struct StopQuery {
    double de = 0, dde = 0;
    StopLimits limits;
    Stop stop;
    bool valid = false;
  } last_stop_;
  std::array<std::array<double, 3>, 3> dead_beat_gain_{};  // -[A²B AB B]⁻¹ A³

  // integrate(s, jerk, T_), bit for bit, with its constants T^2/2 and T^3/6 computed once.
  State integrate_one(const State& s, double jerk) const {
    return {s.x + T_ * s.dx + half_T2_ * s.ddx + sixth_T3_ * jerk, s.dx + T_ * s.ddx + half_T2_ * jerk,
            s.ddx + T_ * jerk};
  }
  double half_T2_ = 0, sixth_T3_ = 0;

  // The jerk of the whole decision, before the rounding residue is zeroed.
  double decide_full(const Reference& reference, const Bounds& bounds);
  // Decision::fast, after the cruise and resting tests of step() failed: the rest of the same
  // decision (feasible: reference_feasible).
  double decide_fast(const Reference& reference, const Bounds& bounds, bool feasible);
  // step() with decide_fast(); not inlined, so that the registers the decision needs are not
  // saved on step()'s resting and cruising paths.
  [[gnu::noinline]] Sample decided_step(const Reference& reference, const Bounds& bounds, bool feasible);
  // The decided jerk, its rounding residue zeroed, applied.
  Sample finish(double jerk, const Bounds& bounds);
  // Decision::fast only: the cruise decision again, or false (then decide_fast()).
  bool cruise(const Reference& reference, double& jerk);
  // The parts of too_far_to_land's test that do not depend on the positions x and r.
  struct FarTerms {
    double e4_part = 0;       // E4 - e, E4 = e + 4 T de + 8 T^2 dde
    double scale_e_rest = 0;  // a_e - |x| - |r|
    double sum_rest = 0;      // S - g_e a_e
    double slack_rest = 0;    // T a_de + T^2 a_dde
  };
  // What depends only on the bounds (and T).
  struct BoundsTerms {
    double jerk_low = 0, jerk_high = 0;  // within()'s limits for a jerk
    double unit_jerk = 1;                // max(1, J), J the larger jerk bound
    double far_threshold = 0;            // 145/6 T^3 J
    double sum_limit = 0;                // too_far_to_land's guard: S at most this
  };
  BoundsTerms bounds_terms(const Bounds& bounds) const;
  FarTerms far_terms(const Reference& reference, double de, double dde, const BoundsTerms& terms) const;
  // Proven: no four-sample landing within the jerk bounds exists from this error
  // (four_sample_landing would return an empty interval).
  bool too_far_to_land(double e, double x, double r, const FarTerms& terms, const BoundsTerms& bounds) const;
  // dead_beat(e, de, dde)[0] outside the jerk bounds: the first test of dead_beat_feasible.
  bool dead_beat_first_jerk_out(double e, double de, double dde, const BoundsTerms& bounds) const;
  // Decision::fast: the bounds memo made for these bounds (the memos made under the last ones
  // cleared).
  void use_bounds(const Bounds& bounds);
  JerkInterval viable_state_interval(const Bounds& bounds);
  // within_interval(0, viable_jerk_interval(dr, ddr)) or ddr == 0: jerk 0 keeps the reference
  // viable.
  bool zero_jerk_viable(const Reference& reference, const Bounds& bounds);
  void use_reference_acceleration(double ddr, const Bounds& bounds);
  // zero_jerk_viable for ddr != 0 tested in full, and the memo's interval of dr widened.
  bool zero_jerk_viable_tested(const Reference& reference, const Bounds& bounds);

  bool fast_ = true;
  long cruise_samples_ = 0, stop_bound_samples_ = 0;
  // Column maxima of |dead_beat_gain_|, enlarged by the gain's measured relative error
  // gain_error_ (against a long double inverse), for the error bound of too_far_to_land.
  std::array<double, 3> gain_column_max_{};
  double gain_error_ = 1;

  // Decision::fast: what depends only on the bounds, made again when they change bit for bit.
  // The memos below are made under these bounds: cleared with them, so not keyed on them.
  struct BoundsMemo {
    Bounds bounds;
    BoundsTerms terms;
    StopConstants stop;  // of the stop limits' jerks, for cached_stop: made at its second stop
    int stops = 0;       // stops made under these bounds, up to 2
    double dx_low = 0, dx_high = 0, ddx_low = 0, ddx_high = 0;  // within()'s limits
    double rise = 0, fall = 0;  // viable_acceleration's margins (velocity_guard.hpp)
    bool valid = false;
  } bounds_memo_;
  // viable_acceleration of the reference's ddr and of the state's ddx, keyed on that ddx.
  struct AccelerationMemo {
    ViableAcceleration part;
    // Kept for the reference only: jerk 0 within part.jerk, and an interval of dr on which both
    // velocity bounds are proven out of reach (so the viable interval is part.jerk).
    bool zero_within = false;
    double certain_low = 0, certain_high = -1;
    bool valid = false;
  } reference_acceleration_, state_acceleration_;
  // The last sample's decision when it was the full-bound jerk toward the braking surface from
  // the side hint: everything it took that does not depend on the positions x and r.
  struct Cruise {
    double dx = 0, ddx = 0, dr = 0, ddr = 0;  // key (with the bounds of bounds_memo_)
    double de = 0, dde = 0;
    double u0_de = 0, u0_dde = 0;    // dead-beat first jerk: gain * de, gain * dde
    FarTerms far;
    bool feasible = false;           // reference_feasible
    double e1_part = 0;              // e1 - e of sigma_next(jerk)
    double offset = 0;               // of the stop from the next state
    double jerk = 0;                 // decided (before zeroing the residue)
    bool below = true;               // side of the surface: f < -tolerance wanted, or f > tolerance
    bool valid = false;
  } cruise_;
  // Set by surface_jerk when it returned the full-bound jerk from the side hint.
  struct CruiseCandidate {
    double e1_part = 0, offset = 0;
    bool valid = false;
  } candidate_;
};

}  // namespace tss::filter
