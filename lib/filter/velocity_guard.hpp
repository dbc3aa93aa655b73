#pragma once
// Which jerks keep the next sample's velocity and acceleration viable (docs/filter.md#viability-in-discrete-time,
// docs/filter.md#required-properties property 2).
//
// A state (v, a) is viable for the upper velocity bound R+ when braking at the full jerk U-
// (and one final partial jerk) brings the acceleration to zero with v <= R+ at every sample;
// symmetrically for R- with U+. The boundary is computed exactly in discrete time, so riding
// it is bang (full jerk) then one partial jerk landing on v = R+, a = 0: no chattering.

#include <algorithm>
#include <cmath>
#include <limits>

#include "filter/precision.hpp"
#include "filter/types.hpp"

namespace tss::filter {

struct JerkInterval {
  double lower = 0;
  double upper = 0;
};

// The jerks allowed at this sample for a state (dx, ddx) under bounds b and period T.
// Priorities when the state is not viable (bounds dropped): the jerk bound always holds;
// then the acceleration bound is restored at full jerk; then the velocity bound, approached
// without undershoot. Never returns an empty interval.
JerkInterval viable_jerk_interval(double dx, double ddx, const Bounds& b, double T);

// The same interval in two parts, for a caller that keeps the first one while ddx and the
// bounds stay (at rest on a parabola, cruising, holding an acceleration bound): what does not
// depend on dx, then the velocity terms. Bit for bit the interval above.
struct ViableAcceleration {
  double ddx = 0;
  JerkInterval jerk;  // the jerk bound restricted by the acceleration bound
  // The largest next accelerations toward each velocity bound (upward: toward R+, downward:
  // toward R-, sign flipped) and, when positive, the room braking from them needs.
  double reach_up = 0, reach_down = 0;
  double room_up = 0, room_down = 0;
};
ViableAcceleration viable_acceleration(double ddx, const Bounds& b, double T);
// viable_acceleration(ddx, b, T), bit for bit, without the acceleration bound's two quotients
// where it cannot restrict the jerk bound (docs/filter.md#fast-path): when S+ - ddx >= rise and
// ddx - S- >= fall, rise = acceleration_margin(U+, T) and fall = acceleration_margin(-U-, T),
// for a caller that keeps those per bounds.
ViableAcceleration viable_acceleration(double ddx, const Bounds& b, double T, double rise, double fall);
// J T rounded up past its rounding: at least J T exactly (+infinity where J T is not normal).
double acceleration_margin(double jerk, double T);
JerkInterval viable_jerk_interval(double dx, const ViableAcceleration& part, const Bounds& b, double T);

// Whether braking onto a velocity bound is out of reach: c = bound - v - T a / 2 (mirrored for
// the lower bound) is beyond the rounding of v (velocity_scale) and positive, and no smaller
// than the braking room of the largest reachable next acceleration (none when reach <= 0).
inline bool bound_out_of_reach(double c, double velocity_scale, double reach, double room) {
  return !(std::abs(c) <= precision::snap_ulps * std::numeric_limits<double>::epsilon() * velocity_scale) &&
         !(c < 0) && (reach <= 0 || c >= room);
}

// Whether the upper (lower) velocity bound cannot be reached from dx, as viable_jerk_interval
// tests it. While |dx| <= max(1, |bound|) the velocity scale is that constant and c is a rounded
// difference, non-increasing (non-decreasing) in dx: a test true at some dx there is true at
// every smaller (larger) dx there.
inline bool upper_bound_out_of_reach(double dx, const ViableAcceleration& part, const Bounds& b, double T) {
  return dx <= b.dx_max && bound_out_of_reach(b.dx_max - dx - T * part.ddx / 2,
                                              std::max(std::max(1.0, std::abs(dx)), std::abs(b.dx_max)),
                                              part.reach_up, part.room_up);
}
inline bool lower_bound_out_of_reach(double dx, const ViableAcceleration& part, const Bounds& b, double T) {
  return -dx <= -b.dx_min && bound_out_of_reach(-b.dx_min - -dx - T * -part.ddx / 2,
                                                std::max(std::max(1.0, std::abs(-dx)), std::abs(-b.dx_min)),
                                                part.reach_down, part.room_down);
}

// Whether neither velocity bound can be reached from dx: then viable_jerk_interval's interval is
// part.jerk.
inline bool velocity_bounds_out_of_reach(double dx, const ViableAcceleration& part, const Bounds& b, double T) {
  return upper_bound_out_of_reach(dx, part, b, T) && lower_bound_out_of_reach(dx, part, b, T);
}

}  // namespace tss::filter
