#include "filter/stopping.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "filter/precision.hpp"

namespace tss::filter {

namespace {

// std::floor, bit for bit, without the library call (GCC calls floor() unless SSE4.1 is
// enabled, and the stop takes several floors per evaluation). Exact: for |x| < 2^52 the
// truncation toward zero and t - 1 are exact, and zeros keep their sign.
double exact_floor(double x) {
  if (x == 0) return x;                                 // floor(-0) = -0
  if (!(std::abs(x) < 0x1p52)) return std::floor(x);  // large (already whole), infinite or NaN
  const double t = static_cast<double>(static_cast<long long>(x));
  return t > x ? t - 1 : t;
}

// braking_room in units of J T^2 against s = acceleration / (J T). Continuous, increasing,
// 0 on [-1, 0].
double unit_braking_room(double s) {
  const double m = exact_floor(s);
  return (m + 1) * s - m * (m + 1) / 2;
}

constexpr double kSixth = 1.0 / 6;  // divisions are the cost of this file: multiply instead

struct Motion {
  double e = 0, v = 0, a = 0;
};

// n samples of constant jerk u are exactly the continuous motion over n T.
Motion hold_jerk(const Motion& m, double u, double n, double T) {
  const double t = n * T;
  return {m.e + t * (m.v + t * (m.a / 2 + t * u * kSixth)), m.v + t * (m.a + t * u / 2), m.a + t * u};
}

// hold_jerk(m, 0, n, T), bit for bit, for a normal m.a and a finite n T: the terms of the jerk
// are zeros, and a zero added to a nonzero value leaves it (m.a / 2 is nonzero too). Fewer
// operations on the path of the state after a hold.
Motion hold_acceleration(const Motion& m, double n, double T) {
  const double t = n * T;
  return {m.e + t * (m.v + t * (m.a / 2)), m.v + t * m.a, m.a};
}

// Displacement of the final arc that starts at acceleration -s ju T (on the arc: m = floor(s)
// samples of +ju, then one sample of jerk beta ju, beta = s - m, that lands on (0, 0));
// arc_scale_T = ju T^3. guess: a whole number, floor(s) when guess <= s < guess + 1 (then
// without the floor's latency; a zero s has its own sign, so it takes the floor too).
double final_arc(double s, double arc_scale_T, double guess) {
  const double m = guess <= s && s < guess + 1 && s != 0 ? guess : exact_floor(s);
  const double beta = s - m;
  return arc_scale_T * (m * m * m * kSixth + beta * (m * m / 2 + m / 2 + kSixth));
}

// m (m + 1) / 2 <= room < (m + 1) (m + 2) / 2: m is the whole part of the root of
// m (m + 1) / 2 = room (the sums are exact for a whole m below 2^26).
bool is_root_whole_part(double m, double room) {
  return m >= 0 && m * (m + 1) / 2 <= room && room < (m + 1) * (m + 2) / 2;
}

// braking_acceleration with J T^2 and its inverse given, and a guess of the whole part m of
// the root of m (m + 1) / 2 = room (any value: it is used only if found right). The guards below
// bring any estimate within one of m onto it. Without a right guess the square root is taken
// of c / (J T^2) by a product (not on the path of the division): for a room below 2^40 both that
// estimate and the one from the quotient are within 1e-3 of the root, so each is within one of
// m, and the guarded m (and every result) is the same; so is a guess found right.
double braking_acceleration(double c, double J, double T, double J_T2, double inv_J_T2, double guess,
                            double& whole) {
  const double room = c / J_T2;
  // Guard the estimate against rounding (at most one step either way).
  const auto guarded = [room](double m) {
    if ((m + 1) * (m + 2) / 2 <= room) m += 1;
    if (m > 0 && m * (m + 1) / 2 > room) m -= 1;
    return m;
  };
  // A right guess is its own guarded value: tested first, so that m does not wait for the guards
  // (select instructions on room).
  double m = guess;
  if (!(room < 0x1p40 && is_root_whole_part(m, room))) {
    m = guarded(guess);
    if (!(room < 0x1p40 && is_root_whole_part(m, room))) {
      const double estimate = c * inv_J_T2;
      m = guarded(exact_floor((std::sqrt(1 + 8 * (estimate < 0x1p40 ? estimate : room)) - 1) / 2));
    }
  }
  const double beta = std::clamp((room - m * (m + 1) / 2) / (m + 1), 0.0, 1.0);
  whole = m;
  return (m + beta) * J * T;
}

// max(floor_a, -sqrt(p)) for floor_a < 0, without the square root's latency when it is
// floor_a: with w = -floor_a, for p >= w^2 (1 + 4 eps) (w^2 rounded in the normal range, each
// rounding within half an ulp) p is at least w^2 (1 + 2 eps), so sqrt(p) and its rounding are
// at least w.
double peak_deceleration(double p, double floor_a) {
  const double w2 = floor_a * floor_a;
  if (w2 >= std::numeric_limits<double>::min() && p >= w2 * (1 + 4 * std::numeric_limits<double>::epsilon())) {
    return floor_a;
  }
  return std::max(floor_a, -std::sqrt(p));
}

// Whether the sample from state i (i samples of -jd from (v, a)) is itself a -jd sample of the
// stop of a positive motion: the next acceleration stays above the floor and the next state
// above the final arc. Inlined: the stop evaluates it up to 17 times.
[[gnu::always_inline]] inline bool full_brake(double i, double v, double a, double floor_a,
                                              const StopConstants::Direction& k) {
  const double jd = k.jd, T = k.T;
  const double a_i = a - i * jd * T;
  const double c_i = v + i * T * a - i * i * jd * T * T / 2 + T * a_i / 2;
  const double a_next = a_i - k.jd_T;
  if (a_next < floor_a) return false;
  const double s_next = -a_next * k.inv_ju_T;
  return s_next <= 0 || unit_braking_room(s_next) * k.arc_scale <= c_i;
}

// The first phase's sample count before its corrections: from the continuous-time switching
// time (peak deceleration from the velocity balance, as in the continuous stop). Inlined, as
// full_brake.
[[gnu::always_inline]] inline double first_phase_estimate(double v, double a, double floor_a,
                                                          const StopConstants::Direction& k) {
  const double p = std::max(0.0, (v + a * a * k.half_T * k.inv_jd_T) * k.peak_gain);
  const double peak = peak_deceleration(p, floor_a);
  return std::max(1.0, exact_floor((a - peak) * k.inv_jd_T));
}

// exact_floor(d / y) + 1 for d >= 0, y > 0, inv_y = 1 / y, without the division's latency
// (docs/filter.md#fast-path): q = d inv_y and the rounded quotient are each within 2 eps q of
// d / y, so when q is farther than 2^-48 (q + 1) from every whole number both have the floor of q
// (q - m and m + 1 - q are exact for q >= 1; for q < 1, 1 - q is within eps / 2); otherwise, and
// for a q too large or not a number, the quotient is taken. guess: any value; when the same test
// finds guess - 1 the floor of q, guess is the answer without the floor's latency.
double hold_samples(double d, double y, double inv_y, double guess) {
  const double q = d * inv_y;
  if (q < 0x1p40) {
    const double margin = 0x1p-48 * (q + 1);
    if (guess >= 1 && q - (guess - 1) > margin && guess - q > margin) return guess;
    const double m = exact_floor(q);
    if (q - m > margin && m + 1 - q > margin) return m + 1;
  }
  return exact_floor(d / y) + 1;
}

// Fastest stop of a positive motion from (v, a): braking at -jd, acceleration floor -room.
// kShortcuts (fastest_stop with StopConstants, the filter's Decision::fast): the same stop, bit
// for bit, by three shortcuts (docs/filter.md#fast-path): the first phase corrected from the
// caller's guess of its sample count when that is the estimate (first_phase_guess >= 1), the
// hold's sample count from a product (hold_samples, taking hold_guess when found right), and
// without a hold the final arc's whole part guessed from the acceleration (braking_acceleration
// uses a guess only if found right).
template <bool kShortcuts>
Stop stop_positive(double v, double a, double room, const StopConstants::Direction& k, double first_phase_guess,
                   double hold_guess) {
  const double jd = k.jd, T = k.T;
  const double floor_a = -std::max(room, -a);  // a state beyond the floor holds where it is
  const double inv_hold_step = kShortcuts ? 1 / (-floor_a * T) : 0;  // off the path of the hold
  const double arc_scale = k.arc_scale;
  const double inv_ju_T = k.inv_ju_T, inv_T = k.inv_T;
  // Phase 1 length. Riding the hold or the final arc it is 0 (one test); otherwise start from
  // the estimate and correct it by whole samples: the predicate is monotone (true, then false),
  // and the estimate is within a few samples.
  const auto corrected = [&](double n) {
    for (int j = 0; j < precision::max_sample_corrections && full_brake(n, v, a, floor_a, k); ++j) n += 1;
    for (int j = 0; j < precision::max_sample_corrections && n > 1 && !full_brake(n - 1, v, a, floor_a, k); ++j) {
      n -= 1;
    }
    return n;
  };
  double n1 = 0;
  if (full_brake(0, v, a, floor_a, k)) {
    const double estimate = first_phase_estimate(v, a, floor_a, k);
    if (kShortcuts && first_phase_guess >= 1) {
      // The same corrections from the same start when the guess is the estimate, and the rest of
      // the stop need not wait for the estimate's square root.
      n1 = corrected(first_phase_guess);
      if (!(first_phase_guess == estimate)) n1 = corrected(estimate);
    } else {
      n1 = corrected(estimate);
    }
  }
  Motion s = hold_jerk({0, v, a}, -jd, n1, T);

  // Transition sample: onto the floor or onto the final arc, whichever comes first. The arc
  // needs more than the floor when c exceeds hold_room.
  double c = s.v + T * s.a / 2;
  const double floor_s = -floor_a * inv_ju_T;
  const double hold_room = unit_braking_room(floor_s) * arc_scale;
  double n2 = -1;  // no hold
  // Of braking_acceleration's m: without a hold the arc starts one sample from s.a, mostly at
  // the whole part of -s.a / (ju T) (no guess for Decision::full).
  double arc_guess = kShortcuts ? exact_floor(-s.a * inv_ju_T) : -1;
  double arc_m = 0;       // braking_acceleration's m
  if (c > hold_room) {
    // On the floor: hold it while the arc stays out of reach, then the second transition.
    const double floor_jerk = (floor_a - s.a) * inv_T;
    s = hold_jerk(s, floor_jerk, 1, T);
    c = s.v + T * s.a / 2;
    if (kShortcuts) {
      n2 = c >= hold_room ? hold_samples(c - hold_room, -floor_a * T, inv_hold_step, hold_guess) : 0;
    } else {
      n2 = c >= hold_room ? exact_floor((c - hold_room) / (-floor_a * T)) + 1 : 0;
    }
    s = std::abs(s.a) >= std::numeric_limits<double>::min() && std::abs(n2) < 0x1p52 ? hold_acceleration(s, n2, T)
                                                                                     : hold_jerk(s, 0, n2, T);
    c = s.v + T * s.a / 2;
    // After the hold c is in [hold_room - w T, hold_room) (w = -floor_a, c falls by w T a
    // sample), whose root has the whole part floor(s) - 1 or floor(s), s = w / (ju T) (the
    // upper one when beta = s - floor(s) >= 1/2): a guess within one of it without the root.
    const double floor_m = exact_floor(floor_s);
    arc_guess = floor_s - floor_m >= 0.5 ? floor_m : floor_m - 1;
  }
  const double arc_a =
      std::max(floor_a, -braking_acceleration(std::max(0.0, c), k.ju, T, arc_scale, k.inv_arc_scale, arc_guess, arc_m));
  const double arc_jerk = (arc_a - s.a) * inv_T;
  s = hold_jerk(s, arc_jerk, 1, T);
  const double first = n1 > 0 ? -jd : (n2 >= 0 ? (floor_a - a) * inv_T : arc_jerk);
  // The final arc starts at s = m + beta of braking_acceleration (unless the floor binds), to
  // rounding: its floor is mostly m.
  return {s.e + final_arc(-arc_a * inv_ju_T, k.arc_scale_T, arc_m), first, n1 + n2 + 2 - arc_a * inv_ju_T, n1, n2};
}

StopConstants::Direction direction(double jd, double ju, double T) {
  StopConstants::Direction k;
  k.jd = jd;
  k.ju = ju;
  k.T = T;
  k.jd_T = jd * T;
  k.half_T = T / 2;
  k.arc_scale = ju * T * T;
  k.arc_scale_T = k.arc_scale * T;
  k.inv_arc_scale = 1 / k.arc_scale;
  const double inverse = 1 / (jd * ju * T);
  k.inv_jd_T = ju * inverse;
  k.inv_ju_T = jd * inverse;
  k.inv_T = jd * ju * inverse;
  k.peak_gain = 2 * jd * ju / (jd + ju);
  return k;
}

// The bounds below multiply by reciprocals (their rounding is within the bounds' margin).

// x(t) + max(v(t), 0)^2 / (2 w): how far t of jerk -jd from (v, a) and then a hold at -w until v
// is 0 move (the hold's displacement for any duration is at most that); half_inv_w = 1 / (2 w).
double braking_reach(double t, double v, double a, double jd, double half_inv_w) {
  const double v_t = std::max(v + t * (a - jd * t / 2), 0.0);
  return t * (v + t * (a / 2 - jd * t * kSixth)) + v_t * v_t * half_inv_w;
}

// The root of v + a t - jd t^2 / 2 where it rises through 0 (sign -1) or falls through 0 (sign 1);
// NaN when it has none. inv_jd = 1 / jd.
double velocity_root(double v, double a, double jd, double inv_jd, double sign) {
  return (a + sign * std::sqrt(a * a + 2 * jd * v)) * inv_jd;
}

// A lower bound on stop_positive(v, a, room, k).offset; -infinity where its conditions fail. The
// proof is at docs/filter.md#fast-path: the first phase lasts t in [t_lo, t_hi] (its estimate,
// corrected by at most max_sample_corrections, or 0 when its first sample is not a full brake),
// over which braking_reach is least at an end or where v(t) rises through 0; the hold ends once
// the final arc is within reach (from at most w^2 / (2 ju) + w T / 2 + ju T^2 / 8 of velocity),
// the two transition samples move at least -T (speed + T (a_max + w) / 2) each, the final arc at
// least 0; the margin 2^-20 M is as in the upper bound.
double positive_stop_lower_bound(double v, double a, double room, const StopConstants::Direction& k) {
  const double infinity = std::numeric_limits<double>::infinity();
  const double jd = k.jd, ju = k.ju, T = k.T;
  const double floor_a = -std::max(room, -a);  // as stop_positive
  const double w = -floor_a;
  const double a_up = std::max(a, 0.0);
  if (!(w >= 0x1p-500 && a_up <= 0x1p10 * w && jd * T <= 0x1p10 * w)) return -infinity;
  const double half_inv_w = 0.5 / w, inv_jd = k.inv_jd_T * T, inv_ju = k.inv_ju_T * T;
  double n_lo = 0, n_hi = 0;
  if (full_brake(0, v, a, floor_a, k)) {
    const double estimate = first_phase_estimate(v, a, floor_a, k);
    n_lo = std::max(1.0, estimate - precision::max_sample_corrections);
    n_hi = estimate + precision::max_sample_corrections;
  }
  const double t_lo = n_lo * T, t_hi = n_hi * T;
  double least = std::min(braking_reach(t_lo, v, a, jd, half_inv_w), braking_reach(t_hi, v, a, jd, half_inv_w));
  if (v < 0 && a * a + 2 * jd * v >= 0) {
    const double rise = std::clamp(velocity_root(v, a, jd, inv_jd, -1), t_lo, t_hi);
    least = std::min(least, braking_reach(rise, v, a, jd, half_inv_w));
  }
  const double a_max = std::max(a_up, w) + jd * t_hi;
  const double speed = std::abs(v) + std::max(a_up, w) * t_hi + jd * t_hi * t_hi + T * (a_max + w);
  const double hold_end = w * w * inv_ju / 2 + w * T / 2 + ju * T * T / 8 + T * (w + a_max) / 2;
  const double arc_samples = w * k.inv_ju_T + 1;
  const double duration = t_hi + 2 * speed * half_inv_w + (arc_samples + 4) * T;
  const double magnitude = speed * duration + ju * T * T * T * arc_samples * arc_samples * arc_samples;
  const double bound = least - (hold_end * hold_end + T * speed * (a_max + w)) * half_inv_w - 2 * T * speed -
                       T * T * (a_max + w) - 0x1p-20 * magnitude - 0x1p-1000;
  return bound >= -std::numeric_limits<double>::max() ? bound : -infinity;
}

// An upper bound on stop_positive(v, a, room, k).offset; +infinity where its
// conditions fail. The proof is at docs/filter.md#fast-path: with w = -floor_a and t_f = (a + w) / jd
// (when -jd brings a down to the floor), braking_reach is largest at t_f, or where v(t) falls
// through 0 before it (or at 0), so the first phase and the hold move at most that whatever their
// sample counts; the two transition samples move at most T (v_peak + T a+) each, the final arc at
// most ju T^3 (w / (ju T) + 1)^3 / 6; the margin 2^-20 M (M: the largest speed times the longest
// duration) exceeds the rounding of both computations.
double positive_stop_upper_bound(double v, double a, double room, const StopConstants::Direction& k) {
  const double infinity = std::numeric_limits<double>::infinity();
  const double jd = k.jd, ju = k.ju, T = k.T;
  const double w = std::max(room, -a);  // -floor_a of stop_positive: a >= -w
  const double a_up = std::max(a, 0.0);
  // w not small against the accelerations: their rounding stays small against w.
  if (!(w >= 0x1p-500 && a_up <= 0x1p10 * w && jd * T <= 0x1p10 * w)) return infinity;
  const double half_inv_w = 0.5 / w, inv_jd = k.inv_jd_T * T;
  const double t_f = (a + w) * inv_jd;
  double most = 0;  // braking_reach(0)
  if (v + t_f * (a - jd * t_f / 2) >= 0) {
    most = std::max(most, braking_reach(t_f, v, a, jd, half_inv_w));
  } else if (a * a + 2 * jd * v >= 0) {
    most = std::max(most, braking_reach(velocity_root(v, a, jd, inv_jd, 1), v, a, jd, half_inv_w));
  }
  const double v_peak = std::max(v + a_up * a_up * inv_jd / 2, 0.0);
  const double arc_samples = w * k.inv_ju_T + 1;
  // Magnitudes: t_max bounds the first phase (its estimate is at most (a + w) / (jd T), corrected
  // by at most max_sample_corrections), speed every velocity of the stop, duration the stop's.
  const double t_max = t_f + (precision::max_sample_corrections + 2) * T;
  const double speed = std::abs(v) + std::max(a_up, w) * t_max + jd * t_max * t_max + T * (a_up + 2 * w + jd * t_max);
  const double duration = t_max + 2 * speed * half_inv_w + (arc_samples + 4) * T;
  const double magnitude = speed * duration + ju * T * T * T * arc_samples * arc_samples * arc_samples;
  const double bound = most + (T * a_up * v_peak + T * T * a_up * a_up / 4) * half_inv_w + 2 * T * (v_peak + T * a_up) +
                       ju * T * T * T * arc_samples * arc_samples * arc_samples / 6 + 0x1p-20 * magnitude + 0x1p-1000;
  return bound <= std::numeric_limits<double>::max() ? bound : infinity;
}

}  // namespace

double braking_room(double w, double J, double T) { return J * T * T * unit_braking_room(w / (J * T)); }

double braking_acceleration(double c, double J, double T) {
  double whole = 0;
  return braking_acceleration(c, J, T, J * T * T, 1 / (J * T * T), -1, whole);
}

StopConstants::StopConstants(double jerk_up, double jerk_down, double T)
    : positive(direction(jerk_down, jerk_up, T)), negative(direction(jerk_up, jerk_down, T)) {}

namespace {

// Positive motion: (de, dde) on or above the pair of final arcs through the origin (the +ju arc
// for dde <= 0, the mirrored -jd arc for dde > 0); up_T = jerk_up T, up_T2 = jerk_up T^2, and
// down_T, down_T2 likewise.
bool positive_motion(double de, double dde, double T, double up_T, double up_T2, double down_T, double down_T2) {
  const double c = de + T * dde / 2;
  return dde <= 0 ? c >= up_T2 * unit_braking_room(-dde / up_T - 1)
                  : -c < down_T2 * unit_braking_room(dde / down_T - 1);
}

}  // namespace

Stop fastest_stop(double de, double dde, double room_up, double room_down, const StopConstants& k, const Stop& last) {
  // One sample after last along the same stop: one full brake fewer, or (without one) one hold
  // sample fewer.
  const double first_phase_guess = last.first_phase - 1;
  const double hold_guess = last.first_phase > 0 ? last.hold : last.hold - 1;
  // jerk_up T is negative.jd_T, jerk_up T^2 positive.arc_scale, and the other way round for
  // jerk_down.
  if (positive_motion(de, dde, k.positive.T, k.negative.jd_T, k.positive.arc_scale, k.positive.jd_T,
                      k.negative.arc_scale)) {
    return stop_positive<true>(de, dde, room_down, k.positive, first_phase_guess, hold_guess);
  }
  const Stop mirrored = stop_positive<true>(-de, -dde, room_up, k.negative, first_phase_guess, hold_guess);
  return {-mirrored.offset, -mirrored.first_jerk, mirrored.samples, mirrored.first_phase, mirrored.hold};
}

Stop fastest_stop(double de, double dde, const StopLimits& limits, double T) {
  // The constants of the direction the motion takes only.
  const double up = limits.jerk_up, down = limits.jerk_down;
  if (positive_motion(de, dde, T, up * T, up * T * T, down * T, down * T * T)) {
    return stop_positive<false>(de, dde, limits.room_down, direction(down, up, T), 0, 0);
  }
  const Stop mirrored = stop_positive<false>(-de, -dde, limits.room_up, direction(up, down, T), 0, 0);
  return {-mirrored.offset, -mirrored.first_jerk, mirrored.samples, mirrored.first_phase, mirrored.hold};
}

// fastest_stop's branches: the offset of a positive motion is stop_positive's, of a negative one
// the negated stop_positive of the mirrored motion.
double stop_offset_upper_bound(double de, double dde, double room_up, double room_down, const StopConstants& k) {
  if (positive_motion(de, dde, k.positive.T, k.negative.jd_T, k.positive.arc_scale, k.positive.jd_T,
                      k.negative.arc_scale)) {
    return positive_stop_upper_bound(de, dde, room_down, k.positive);
  }
  return -positive_stop_lower_bound(-de, -dde, room_up, k.negative);
}

double stop_offset_lower_bound(double de, double dde, double room_up, double room_down, const StopConstants& k) {
  if (positive_motion(de, dde, k.positive.T, k.negative.jd_T, k.positive.arc_scale, k.positive.jd_T,
                      k.negative.arc_scale)) {
    return positive_stop_lower_bound(de, dde, room_down, k.positive);
  }
  return -positive_stop_upper_bound(-de, -dde, room_up, k.negative);
}

}  // namespace tss::filter
