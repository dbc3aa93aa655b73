#pragma once
// Time-optimal path parameterisation by reachability analysis (a reference for
// the TSS: the test oracle of its motion time and the phase-plane figure): the TOPP-RA idea of
// H. Pham and Q.-C. Pham, "A New Approach to Time-Optimal Path Parameterization Based on
// Reachability Analysis", IEEE Transactions on Robotics 34(3), 2018. Own implementation.
//
// On a uniform grid u_i = i Δ, i = 0..N, of [0, u_f], with x = u'^2 and ü = u'' constant on
// each interval (so x_{i+1} = x_i + 2 Δ ü_i), the constraints at grid point i are
//   acceleration  f' ü + f'' x in [qdd-, qdd+],
//   torque        a ü + b x + d sqrt(x) + c in [tau-, tau+],   a = M f', b = M f'' + C(f, f') f',
//                 c = g(f), d = the part of h(f, f' u') linear in u' (viscous damping),
//   velocity      f' sqrt(x) in [qd-, qd+] (u' >= 0: the sign of f'_j picks the side),
// and where the model has joint friction (DynamicsModel::joint_friction), the torque carries
// F_j sat(f'_j sqrt(x) / v) as the commanded torque does (fed forward or supplied by the
// feedback): without it, the oracle bounded a motion the arm's torque limits cannot make
// (puma560-torque2x: the TSS's profile, which counts the friction, lay about 35 % below it).
// Jerk and torque rate are ignored, so the time is a lower bound on any jerk-limited motion
// (up to the grid: constraints hold at grid points only; see profile_excess at midpoints).
// Backward pass: K_N = {0} (rest at the end), K_i = {x : some ü is admissible at i and
// x + 2 Δ ü lies in K_{i+1}}; forward pass from rest takes the largest admissible ü each time.
//
// The damping term d sqrt(x): on the side of a torque limit where it enters as -|d| sqrt(x) the
// constraint is convex and is kept exactly; where it enters as +|d| sqrt(x) it is not convex,
// and sqrt(x) is replaced by its tangent at a reference x* (>= sqrt(x), so conservative and
// exact at x*). The friction term F sat(...) likewise: kept where it enters with a minus sign,
// replaced by its tangent (F where the friction is saturated at x*) where it enters with a plus. The first pass drops that term (a relaxation, time_relaxed <= the grid optimum);
// later passes take x* from the previous pass's profile until the time settles. So x is
// admissible at every grid point and time is within (time - time_relaxed) of the grid optimum.
// Each point's feasible set in x is then an interval, found by bisection to 1e-12 relative.

#include <cstddef>
#include <vector>

#include "path/path.hpp"
#include "scaling/dynamics_model.hpp"
#include "scaling/joint_limits.hpp"

namespace tss::scaling {

enum class ToppraStatus {
  ok,
  infeasible_state,  // some grid point admits no (x, ü) at all (e.g. gravity alone beyond a torque limit)
  uncontrollable,    // every point admits some state, but no motion from rest to rest passes them all
};

struct ToppraResult {
  ToppraStatus status = ToppraStatus::infeasible_state;
  std::size_t failed_index = 0;         // grid point where the backward pass failed (status != ok)
  std::vector<double> u;                // grid, N + 1 points [u]
  std::vector<double> x;                // forward profile u'^2 at the grid [u^2/s^2]
  std::vector<double> ddu;              // ü on each of the N intervals [u/s^2]
  std::vector<double> x_controllable;   // upper end of K_i [u^2/s^2]
  std::vector<double> x_max_velocity;   // maximum-velocity curve: largest admissible x at i [u^2/s^2]
  double time = 0;                      // [s], sum of 2 Δ / (sqrt x_i + sqrt x_{i+1})
  double time_relaxed = 0;              // [s], the first pass (damping dropped where non-convex)
};

// Limits may be +-infinity (unconstrained); jerk and torque rate are not read. The model's
// bias is sampled at three speeds per grid point. Throws std::invalid_argument when sizes
// disagree with the path or intervals == 0.
ToppraResult toppra(const path::Path& path, scaling::DynamicsModel& model, const scaling::JointLimits& limits,
                    std::size_t intervals = 2000);

// Largest excess over a velocity, acceleration or torque limit at one state (u, x = u'^2, ü),
// as a fraction of the limit's magnitude max(|min|, |max|); negative when every limit holds with
// margin. Evaluated directly with the model's inverse dynamics, independently of toppra().
double constraint_excess(const path::Path& path, scaling::DynamicsModel& model, const scaling::JointLimits& limits,
                         double u, double x, double ddu);

enum class Sampling { grid_points, midpoints };
// Largest constraint_excess of a result over its grid points 0..N-1 (with ü of the interval
// that starts there) or over the interval midpoints (x linear in u there).
double profile_excess(const path::Path& path, scaling::DynamicsModel& model, const scaling::JointLimits& limits,
                      const ToppraResult& result, Sampling where);

}  // namespace tss::scaling
