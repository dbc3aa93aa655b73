#pragma once
// Optimality oracle for the jerk-limited filters (tests only; docs/filter.md#optimality-oracle, "The optimality
// oracle"). It answers: from a start state, in how few samples can the discrete triple
// integrator with zero-order-hold jerk land exactly on a parabolic reference and stay within
// the bounds on the way? Each question is a linear feasibility program solved with GLPK.
//
// The LP for a horizon of N samples (T = sample_time), a pure feasibility question:
//   variables  the jerks u_0 .. u_{N-1}, U-_k <= u_k <= U+_k, and the states
//              (x_k, dx_k, ddx_k), k = 1..N, bounded by R-_k <= dx_k <= R+_k and
//              S-_k <= ddx_k <= S+_k (the start, k = 0, is not constrained);
//   rows       the exact zero-order-hold discretisation (filter::integrate), one equality per
//              state component and period;
//   terminal   (x_N, dx_N, ddx_N) = reference at N·T, as column bounds.
// States are variables rather than eliminated into dense rows in u: the dense form (states as
// precomputed linear functions of u) is badly conditioned, and GLPK then reported feasible
// horizons infeasible (N = 256 of a step feasible from N = 193) or failed outright.
//
// Numerics: jerk is divided by U (the largest jerk bound), acceleration by T U, velocity by
// T^2 U and position by T^3 U, so every dynamics coefficient is 1, 1/2 or 1/6 and one sample
// of full jerk moves each normalised quantity by O(1). Every bound, terminal equalities
// included, is relaxed on both sides by 1e-9 (1 + |bound|) in these units: far above the
// rounding in forming it, so a feasible problem is not reported infeasible because of it, and
// far below what one sample of jerk changes, so N* is only affected at exact ties. GLPK's own
// primal tolerance (1e-7 relative on the rows) applies on top, with the same conclusion.
//
// Feasibility is monotone in N when the reference stays feasible (within the velocity and
// acceleration bounds) from the landing on: after landing, u = 0 follows the parabola. The
// searches below rely on this.

#include <vector>

#include "filter/types.hpp"

namespace tss::oracle {

struct OracleProblem {
  double sample_time = 0;       // T [s], > 0
  filter::State start;          // state at k = 0
  filter::Reference reference;  // at k = 0; a parabola r(t) = r + dr t + ddr t^2/2
  filter::Bounds bounds;        // in force at every sample
};

// The same with bounds that change: bounds[k] is in force at sample k (for the jerk u_k and
// for the state at k); the last entry holds for every later sample. Must not be empty.
struct ScheduledOracleProblem {
  double sample_time = 0;
  filter::State start;
  filter::Reference reference;
  std::vector<filter::Bounds> bounds;
};

// The reference parabola evaluated at time t [s] after k = 0.
filter::Reference reference_at(const filter::Reference& reference, double t);

// True when some admissible jerk sequence lands on the reference in exactly N >= 0 samples
// (N = 0: the start is already on the reference). Throws std::runtime_error if GLPK fails
// for a reason other than infeasibility.
bool feasible_in(const OracleProblem& problem, int N);
bool feasible_in(const ScheduledOracleProblem& problem, int N);

// The smallest N in [0, max_samples] with feasible_in true (exponential search, then
// bisection; assumes the monotonicity above), or -1 if there is none up to max_samples.
int minimum_samples(const OracleProblem& problem, int max_samples);
int minimum_samples(const ScheduledOracleProblem& problem, int max_samples);

}  // namespace tss::oracle
