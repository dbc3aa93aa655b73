#pragma once
// Every numerical tolerance of the filters, in one place.

namespace tss::filter::precision {

// The output snaps onto the reference when the position error is below snap_ulps rounding
// units of max(1, |r|), the velocity error below that over T and the acceleration error below
// that over T^2: a dead-beat landing computed in floating point lands within this, and the
// rounding of x alone moves de and dde by that much through the 1/T^3 dead-beat gains.
// The braking surface is held to the same tolerance: the rounding of the state makes sigma
// drift along a stop by up to a few hundred units at T = 1 ms, and a stop that ends within the
// tolerance is snapped, where a stricter one would need a tiny extra stop (two jerk signs).
inline constexpr double snap_ulps = 1024;

// Feasibility checks of a candidate (dead-beat) trajectory accept this much excess,
// relative to max(1, |bound|), so that exact landings on a bound are not refused for rounding.
inline constexpr double bound_slack_relative = 1e-12;

// Jerks smaller than this fraction of the jerk range are rounding residue and output as 0.
inline constexpr double zero_jerk_relative = 1e-12;

// The jerk bounds the decision resolves at sample time T: |U| T of at least min_jerk_step
// (below it the stops' quadratics in (U T)^2 underflow and the output is NaN), and at most
// max_jerk_step_range times the acceleration range S+ - S- (the filter needs jerks of about
// (S+ - S-) / T, and a jerk below zero_jerk_relative of U is output as 0: at 1e12 the output stood
// still). Where bounds are read, both are checked (jerk_bound_resolved).
inline constexpr double min_jerk_step = 1e-150;
inline constexpr double max_jerk_step_range = 1e10;

constexpr bool jerk_bound_resolved(double jerk_bound, double acceleration_range, double T) {
  const double step = (jerk_bound < 0 ? -jerk_bound : jerk_bound) * T;
  return step >= min_jerk_step && step <= max_jerk_step_range * acceleration_range;
}

// Root search for the jerk that lands on the braking surface: stop when the bracket is below
// this fraction of the jerk range, or after max_root_iterations.
inline constexpr double root_relative = 1e-14;
inline constexpr int max_root_iterations = 60;

// The fastest stop (stopping.hpp) counts its first phase's whole samples from the continuous-
// time estimate, which is within a few samples of the discrete count; at most this many
// corrections either way.
inline constexpr int max_sample_corrections = 8;

}  // namespace tss::filter::precision
