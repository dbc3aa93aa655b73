#pragma once
// Plain data exchanged with the jerk-limited filters (thesis ch.1). SI units: the filtered
// quantity x is in [unit], its derivatives in [unit/s], [unit/s^2], [unit/s^3].

namespace tss::filter {

// Asymmetric bounds on the derivatives of x. Valid when every min <= 0 <= max, finite,
// and the jerk interval is not degenerate (dddx_min < 0 < dddx_max).
struct Bounds {
  double dx_min = 0, dx_max = 0;      // velocity  R-, R+
  double ddx_min = 0, ddx_max = 0;    // acceleration S-, S+
  double dddx_min = 0, dddx_max = 0;  // jerk U-, U+
};

// A sample of the reference: a parabola locally (its third derivative is zero).
struct Reference {
  double r = 0, dr = 0, ddr = 0;
};

// State of the triple integrator at a sample time.
struct State {
  double x = 0, dx = 0, ddx = 0;
};

// What a filter step reports: the state at the current sample and the jerk it applies
// (held constant) until the next one.
struct Sample {
  State state;
  double jerk = 0;
};

// Exact zero-order-hold discretisation of the triple integrator over one period T.
constexpr State integrate(const State& s, double jerk, double T) {
  return {s.x + T * s.dx + T * T / 2 * s.ddx + T * T * T / 6 * jerk,
          s.dx + T * s.ddx + T * T / 2 * jerk, s.ddx + T * jerk};
}

// The reference advanced by one period along its parabola.
constexpr Reference advance(const Reference& ref, double T) {
  return {ref.r + T * ref.dr + T * T / 2 * ref.ddr, ref.dr + T * ref.ddr, ref.ddr};
}

// The parabola that meets, `horizon` on, the motion from s with a constant jerk (in value,
// slope and curvature), taken back to now. Handed to a filter as its reference: with horizon T it
// commands that jerk (the one-sample landing is the fastest there is), within the bounds the
// filter keeps; with horizon 3T, where the filter's three-sample landing ends, a reference moving
// with that jerk is followed with that jerk instead of riding a parabola's error ahead of it.
constexpr Reference landing_reference(const State& s, double jerk, double horizon) {
  return {s.x + horizon * horizon * horizon / 6 * jerk, s.dx - horizon * horizon / 2 * jerk, s.ddx + horizon * jerk};
}

}  // namespace tss::filter
