#include "filter/velocity_guard.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "filter/precision.hpp"
#include "filter/stopping.hpp"

namespace tss::filter {

namespace {

// Largest next acceleration w from which a velocity bound can still be met exactly in discrete
// time, given c = bound - v - T a / 2 (the room left if w were 0; the next velocity is
// v + T (a + w) / 2) and braking at rate J > 0.
//
// The states that brake onto the bound without crossing it at any sample are: the one-step
// landings v = bound - T w / 2 (0 <= w <= J T, final jerk -w/T), and the states that reach
// one of those after m samples of jerk -J: the discrete braking arc of stopping.hpp.
// This replaces the continuous arc v + a^2 / (2J), which sampled chatters.
// Returns +infinity when the limit is above reach (room = braking_room(reach, J, T), given
// only for reach > 0), the largest next acceleration the caller can produce anyway (the common
// case far from the bound, which then needs no square root).
double discrete_acceleration_limit(double c, double J, double T, double velocity_scale, double reach, double room) {
  if (bound_out_of_reach(c, velocity_scale, reach, room)) return std::numeric_limits<double>::infinity();
  // Cruising on the bound: rounding of v must not turn into an alternating jerk.
  if (std::abs(c) <= precision::snap_ulps * std::numeric_limits<double>::epsilon() * velocity_scale) {
    return 0;
  }
  if (c < 0) return 2 * c / T;  // w < 0: the next sample lands exactly on the bound
  return braking_acceleration(c, J, T);
}

// Largest next acceleration for the upper velocity bound r_max (+infinity if above reach):
// braking at rate jd from below; from above (after the bound dropped) the mirror image with
// rate ju, so that the velocity returns to r_max in minimum time without undershooting it
// (any reach: braking_room of an infinite reach is NaN, which no room c is at least).
double upper_acceleration_limit(double v, double a, double r_max, double jd, double ju, double T,
                                double reach, double room) {
  const double scale = std::max(std::max(1.0, std::abs(v)), std::abs(r_max));
  if (v <= r_max) return discrete_acceleration_limit(r_max - v - T * a / 2, jd, T, scale, reach, room);
  const double infinity = std::numeric_limits<double>::infinity();
  return -discrete_acceleration_limit(v - r_max + T * a / 2, ju, T, scale, infinity, std::nan(""));
}

// Intersect [lower, upper] with [lo, hi] when possible; otherwise keep the end of the current
// interval nearest to the requested one (full effort toward it).
void restrict_to(JerkInterval& i, double lo, double hi) {
  if (lo > i.upper) {
    i.lower = i.upper;
  } else if (hi < i.lower) {
    i.upper = i.lower;
  } else {
    i.lower = std::max(i.lower, lo);
    i.upper = std::min(i.upper, hi);
  }
}

}  // namespace

namespace {

// viable_acceleration with its jerk part given.
ViableAcceleration with_reach(double ddx, const JerkInterval& jerk, const Bounds& b, double T) {
  const double reach_up = ddx + T * jerk.upper, reach_down = -(ddx + T * jerk.lower);
  return {ddx, jerk, reach_up, reach_down, reach_up > 0 ? braking_room(reach_up, -b.dddx_min, T) : 0,
          reach_down > 0 ? braking_room(reach_down, b.dddx_max, T) : 0};
}

}  // namespace

ViableAcceleration viable_acceleration(double ddx, const Bounds& b, double T) {
  // Jerk bound: hard. Then the acceleration bound at the next sample.
  JerkInterval jerk{b.dddx_min, b.dddx_max};
  restrict_to(jerk, (b.ddx_min - ddx) / T, (b.ddx_max - ddx) / T);
  return with_reach(ddx, jerk, b, T);
}

double acceleration_margin(double jerk, double T) {
  const double margin = jerk * T * (1 + 0x1p-50);
  return margin >= 0x1p-1000 ? margin : std::numeric_limits<double>::infinity();
}

ViableAcceleration viable_acceleration(double ddx, const Bounds& b, double T, double rise, double fall) {
  JerkInterval jerk{b.dddx_min, b.dddx_max};
  if (!(b.ddx_max - ddx >= rise && ddx - b.ddx_min >= fall)) {
    restrict_to(jerk, (b.ddx_min - ddx) / T, (b.ddx_max - ddx) / T);
  }
  return with_reach(ddx, jerk, b, T);
}

JerkInterval viable_jerk_interval(double dx, const ViableAcceleration& part, const Bounds& b, double T) {
  // Both bounds out of reach (the common case): the limits below would be -inf and +inf, and
  // restricting to (-inf, inf) keeps the interval.
  if (velocity_bounds_out_of_reach(dx, part, b, T)) return part.jerk;
  const double jd = -b.dddx_min;
  const double ju = b.dddx_max;
  const double ddx = part.ddx;
  // Velocity viability at the next sample (lower side by mirroring the upper one).
  const double w_max = upper_acceleration_limit(dx, ddx, b.dx_max, jd, ju, T, part.reach_up, part.room_up);
  const double w_min = -upper_acceleration_limit(-dx, -ddx, -b.dx_min, ju, jd, T, part.reach_down, part.room_down);
  JerkInterval interval = part.jerk;
  restrict_to(interval, (w_min - ddx) / T, (w_max - ddx) / T);
  return interval;
}

JerkInterval viable_jerk_interval(double dx, double ddx, const Bounds& b, double T) {
  return viable_jerk_interval(dx, viable_acceleration(ddx, b, T), b, T);
}

}  // namespace tss::filter
