#include "filter/stopping.hpp"

#include <algorithm>
#include <cmath>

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

// Displacement of the final arc that starts at acceleration -s ju T (on the arc: m = floor(s)
// samples of +ju, then one sample of jerk beta ju, beta = s - m, that lands on (0, 0)).
double final_arc(double s, double ju, double T) {
  const double m = exact_floor(s);
  const double beta = s - m;
  return ju * T * T * T * (m * m * m * kSixth + beta * (m * m / 2 + m / 2 + kSixth));
}

// Fastest stop of a positive motion from (v, a): braking at -jd, acceleration floor -room.
Stop stop_positive(double v, double a, double jd, double ju, double room, double T) {
  const double floor_a = -std::max(room, -a);  // a state beyond the floor holds where it is
  const double arc_scale = ju * T * T;
  const double inverse = 1 / (jd * ju * T);
  const double inv_jd_T = ju * inverse, inv_ju_T = jd * inverse, inv_T = jd * ju * inverse;
  // Whether the sample from state i (i samples of -jd from (v, a)) is itself a -jd sample:
  // the next acceleration stays above the floor and the next state above the final arc.
  const auto full_brake = [&](double i) {
    const double a_i = a - i * jd * T;
    const double c_i = v + i * T * a - i * i * jd * T * T / 2 + T * a_i / 2;
    const double a_next = a_i - jd * T;
    if (a_next < floor_a) return false;
    const double s_next = -a_next * inv_ju_T;
    return s_next <= 0 || unit_braking_room(s_next) * arc_scale <= c_i;
  };
  // Phase 1 length. Riding the hold or the final arc it is 0 (one test); otherwise start from
  // the continuous-time switching time (peak deceleration from the velocity balance, as in the
  // continuous stop) and correct it by whole samples: the predicate is monotone (true, then
  // false), and the estimate is within a few samples.
  double n1 = 0;
  if (full_brake(0)) {
    const double peak = std::max(floor_a, -std::sqrt(std::max(0.0, (v + a * a * (T / 2) * inv_jd_T) *
                                                                 (2 * jd * ju / (jd + ju)))));
    n1 = std::max(1.0, exact_floor((a - peak) * inv_jd_T));
    for (int k = 0; k < precision::max_sample_corrections && full_brake(n1); ++k) n1 += 1;
    for (int k = 0; k < precision::max_sample_corrections && n1 > 1 && !full_brake(n1 - 1); ++k) n1 -= 1;
  }
  Motion s = hold_jerk({0, v, a}, -jd, n1, T);

  // Transition sample: onto the floor or onto the final arc, whichever comes first. The arc
  // needs more than the floor when c exceeds hold_room.
  double c = s.v + T * s.a / 2;
  const double hold_room = unit_braking_room(-floor_a * inv_ju_T) * arc_scale;
  double n2 = -1;  // no hold
  if (c > hold_room) {
    // On the floor: hold it while the arc stays out of reach, then the second transition.
    const double floor_jerk = (floor_a - s.a) * inv_T;
    s = hold_jerk(s, floor_jerk, 1, T);
    c = s.v + T * s.a / 2;
    n2 = c >= hold_room ? exact_floor((c - hold_room) / (-floor_a * T)) + 1 : 0;
    s = hold_jerk(s, 0, n2, T);
    c = s.v + T * s.a / 2;
  }
  const double arc_a = std::max(floor_a, -braking_acceleration(std::max(0.0, c), ju, T));
  const double arc_jerk = (arc_a - s.a) * inv_T;
  s = hold_jerk(s, arc_jerk, 1, T);
  const double first = n1 > 0 ? -jd : (n2 >= 0 ? (floor_a - a) * inv_T : arc_jerk);
  return {s.e + final_arc(-arc_a * inv_ju_T, ju, T), first, n1 + n2 + 2 - arc_a * inv_ju_T};
}

}  // namespace

double braking_room(double w, double J, double T) { return J * T * T * unit_braking_room(w / (J * T)); }

double braking_acceleration(double c, double J, double T) {
  const double room = c / (J * T * T);
  double m = exact_floor((std::sqrt(1 + 8 * room) - 1) / 2);
  // Guard the floor against rounding of the square root (at most one step either way).
  if ((m + 1) * (m + 2) / 2 <= room) m += 1;
  if (m > 0 && m * (m + 1) / 2 > room) m -= 1;
  const double beta = std::clamp((room - m * (m + 1) / 2) / (m + 1), 0.0, 1.0);
  return (m + beta) * J * T;
}

Stop fastest_stop(double de, double dde, const StopLimits& limits, double T) {
  // Positive motion: (de, dde) on or above the pair of final arcs through the origin (the
  // +ju arc for dde <= 0, the mirrored -jd arc for dde > 0).
  const double c = de + T * dde / 2;
  const bool positive =
      dde <= 0 ? c >= limits.jerk_up * T * T * unit_braking_room(-dde / (limits.jerk_up * T) - 1)
               : -c < limits.jerk_down * T * T * unit_braking_room(dde / (limits.jerk_down * T) - 1);
  if (positive) return stop_positive(de, dde, limits.jerk_down, limits.jerk_up, limits.room_down, T);
  const Stop mirrored = stop_positive(-de, -dde, limits.jerk_up, limits.jerk_down, limits.room_up, T);
  return {-mirrored.offset, -mirrored.first_jerk, mirrored.samples};
}

}  // namespace tss::filter
