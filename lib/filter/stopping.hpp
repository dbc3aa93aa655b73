#pragma once
// The fastest discrete-time stop (docs/filter.md#discrete-braking-surface): how far the error e = x - r still moves while
// (de, dde) is brought to (0, 0) as fast as the jerk and acceleration bounds allow, with the
// jerk held over each period T.
//
// For a positive motion (one that must end coming down onto de = 0) the stop is the feedback
// law of velocity_guard.hpp with the bound 0 approached from above: jerk -jd while the next
// state stays above the final arc and above the acceleration floor, one transition sample, a
// hold on the floor, another transition sample onto the final arc, then +ju samples and one
// partial sample that lands exactly on (0, 0). Negative motions are the mirror image. Every
// phase has a constant jerk, so its displacement is closed form and fastest_stop is O(1).
// sigma = e + offset is the discrete braking surface: sigma = 0 means the stop lands exactly on
// the reference, and the stop's own first jerk keeps the next state on sigma = 0 (its remaining
// stop is the rest of the same sequence). Its sign tells on which side the stop would end.
// (The continuous-time surface e + D(de, dde) is not invariant under the sampled dynamics at
// the switching points; riding it costs samples at every phase change.)

namespace tss::filter {

struct StopLimits {
  double jerk_up = 0;     // U+ > 0
  double jerk_down = 0;   // -U- > 0
  double room_up = 0;     // S+ - ddr > 0: how far the error acceleration may rise
  double room_down = 0;   // ddr - S- > 0: how far it may fall
};

struct Stop {
  double offset = 0;      // displacement of e until (de, dde) = (0, 0)
  double first_jerk = 0;  // the stop's jerk for the coming sample
  double samples = 0;     // its duration, in samples (the last one partial)
  double first_phase = 0; // samples of its first phase (full brakes toward the floor), 0 if none
  double hold = -1;       // samples held on the acceleration floor, -1 if it does not reach it
};

// The fastest stop from (de, dde), sample time T > 0.
Stop fastest_stop(double de, double dde, const StopLimits& limits, double T);

// What fastest_stop derives from the jerk bounds and T alone (divisions among them), for a
// caller whose jerk bounds hold over many samples: the filter keeps one per bounds. Each value
// is computed as fastest_stop computes it, so the stop below is the one above bit for bit.
struct StopConstants {
  StopConstants() = default;
  StopConstants(double jerk_up, double jerk_down, double T);
  // One direction of motion: braking at -jd, the final arc at +ju (the negative motion is the
  // mirror image, jd and ju swapped).
  struct Direction {
    double jd = 0, ju = 0, T = 0;
    double jd_T = 0;                               // jd T
    double half_T = 0;                             // T / 2
    double arc_scale = 0, arc_scale_T = 0;         // ju T^2, ju T^3
    double inv_arc_scale = 0;                      // 1 / (ju T^2)
    double inv_jd_T = 0, inv_ju_T = 0, inv_T = 0;  // ju, jd and jd ju times 1 / (jd ju T)
    double peak_gain = 0;                          // 2 jd ju / (jd + ju)
  };
  Direction positive, negative;
};

// fastest_stop(de, dde, {jerk_up, jerk_down, room_up, room_down}, T) with the constants of
// (jerk_up, jerk_down, T), bit for bit, by the shortcuts of docs/filter.md#fast-path (the
// overload above takes none: the tests compare the two). last: any stop, whose sample counts
// guess this one's as if it were the stop one sample before along the same stop (riding the
// braking surface, the last sample's); a guess is used only where it is checked.
Stop fastest_stop(double de, double dde, double room_up, double room_down, const StopConstants& constants,
                  const Stop& last);

// Bounds on fastest_stop(de, dde, room_up, room_down, constants).offset from a few operations,
// without the stop (docs/filter.md#fast-path): at most the upper, at least the lower, each
// infinite where it cannot tell (an acceleration floor small against the accelerations). Far
// from the braking surface they are within a few samples' motion of the offset: the filter
// tells from them that a state is off the surface.
double stop_offset_upper_bound(double de, double dde, double room_up, double room_down, const StopConstants& constants);
double stop_offset_lower_bound(double de, double dde, double room_up, double room_down, const StopConstants& constants);

// The discrete braking arc at rate J > 0 and sample time T: from a velocity v above a bound
// (v > 0 relative to it), acceleration a and c = v + T a / 2 >= 0 (the next velocity if the next
// acceleration were 0), the most negative next acceleration -braking_acceleration(c) from
// which jerk +J samples and one partial sample land on (v, a) = (0, 0) with v >= 0 at every
// sample. Piecewise linear in c: with s = braking_acceleration / (J T) = m + beta,
// beta in [0, 1), c = J T^2 (m (m + 1) / 2 + (m + 1) beta).
double braking_acceleration(double c, double J, double T);

// Its inverse for w >= 0: the room c that next acceleration -w needs. Cheap (no square root),
// so a caller can tell whether an acceleration is within reach before computing the limit.
double braking_room(double w, double J, double T);

}  // namespace tss::filter
