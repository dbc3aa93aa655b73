#pragma once
// The largest path speed from which the rest of the path can still be followed to rest at u_f
// within the acceleration-level limits (docs/tss.md#speed-profile): a backward reachability pass
// over the grid of a PathDynamicsTable, after the TOPP-RA idea (Pham and Pham, IEEE T-RO 2018).
//
// With x = u'^2 and the step x_{i+1} = x_i + 2 h u''_i over the grid spacing h, each limit at
// node i is a constraint on (x_i, u''_i):
//   joint acceleration  f' u'' + f'' x                 in the acceleration limits,
//   torque              a u'' + b x + d sqrt(x) + c    in the torque limits,
//   joint velocity      f'^2 x <= (velocity limit)^2, and |u'| <= max_speed, |u''| <= max_acceleration.
// Backward from x_N = 0: xbar_i is the largest x for which some admissible u'' at node i
// leads into [0, xbar_{i+1}] (the set of admissible x at a node is an interval from 0; its top
// is found by bisection to 1e-9 relative, started from the value an earlier call left there). Any u' <= sqrt(xbar(u)) can be braked to rest at
// u_f at the acceleration level. The acceleration and torque limits are narrowed by `margin`
// (a fraction of each limit's magnitude): the jerk-limited filter needs room to swing u''
// onto a braking value, and the constraints are met at the nodes only.

#include <vector>

#include <Eigen/Core>

#include "path/path.hpp"
#include "scaling/joint_limits.hpp"
#include "scaling/path_dynamics.hpp"

namespace tss::scaling {

struct ProfileOptions {
  double margin = 0.05;           // fraction of each acceleration and torque limit held back
  double max_speed = 0;           // ceiling on u' [u/s]
  double max_acceleration = 0;    // ceiling on |u''| [u/s^2]
};

class SpeedProfile {
 public:
  SpeedProfile() = default;

  // Computes xbar on the table's nodes first_node .. N (the table made on path) for the given
  // limits (the nodes before keep what an earlier call made: a caller past them does not read
  // them again); speed_ceiling (one entry per node, [u/s]) caps u' further, e.g. where the jerk or
  // torque-rate limits leave no room at speed. Allocates (once per call).
  void compute(const path::Path& path, const PathDynamicsTable& table, const JointLimits& limits,
               const std::vector<double>& speed_ceiling, const ProfileOptions& options, int first_node = 0);
  // The same with the joint velocity limits' top of x at the nodes made already (velocity_tops,
  // for the same limits and nodes), e.g. on another thread meanwhile the ceiling is made.
  void compute(const PathDynamicsTable& table, const JointLimits& limits, const std::vector<double>& speed_ceiling,
               const std::vector<double>& velocity_tops, const ProfileOptions& options, int first_node = 0);
  // The top of x that the joint velocity limits leave at nodes first_node .. N - 1, at each node and
  // half-way to its neighbours (the path evaluated there). Allocates.
  static std::vector<double> velocity_tops(const path::Path& path, const PathDynamicsTable& table,
                                           const JointLimits& limits, int first_node = 0);

  // sqrt(xbar) at u, linear in x between nodes [u/s]; 0 past the end.
  double max_speed(double u) const;
  // Nodes where even rest admits no u'' within the limits (e.g. gravity exceeds a torque limit).
  int infeasible_nodes() const { return infeasible_nodes_; }
  const std::vector<double>& squared_speed() const { return xbar_; }
  double spacing() const { return spacing_; }

 private:
  // The backward pass, with velocity_top_at(i) the velocity limits' top of x at node i.
  template <class VelocityTopAt>
  void pass(const PathDynamicsTable& table, const JointLimits& limits, const std::vector<double>& speed_ceiling,
            const ProfileOptions& options, int first_node, VelocityTopAt&& velocity_top_at);

  std::vector<double> xbar_;
  double spacing_ = 1;
  int infeasible_nodes_ = 0;
};

}  // namespace tss::scaling
