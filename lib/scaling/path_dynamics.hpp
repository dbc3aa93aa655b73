#pragma once
// The controller's model written along the path, tabulated once per path (docs/tss.md#torque-along-the-path).
//
// Along q = f(u) with ' = d/du and q' = f' u', q'' = f' u'' + f'' u'^2 (thesis 2.8-2.9), the
// rigid-body torque of the model, M(q) q'' + h(q, q'), with h = C(q, q') q' + D q' + g(q)
// (Coriolis quadratic in q', viscous damping D linear), is
//   tau(u, u', u'') = a(u) u'' + b(u) u'^2 + d(u) u' + c(u),
//   a = M f',  b = M f'' + C(f, f') f',  d = D f',  c = g(f).
// These are functions of u alone, so they are evaluated on a uniform grid of u once (M and h at
// three velocities per node, DynamicsModel::mass_and_bias_both_ways) and interpolated by cubic
// Hermite pieces whose node slopes are central differences of the node values. Differentiating
// in time:
//   tau' = a u''' + (a' + 2 b) u' u'' + b' u'^3 + d' u'^2 + d u'' + c' u'.
// So torque and torque rate at the commanded (noise-free) state cost a table look-up, and tau'
// is affine in u''' with coefficient a: exact bounds on u''' without finite differences of
// estimates. Units: a [N m s^2 per u], b [N m s^2 per u^2], d [N m s per u], c [N m].

#include <span>

#include <Eigen/Core>

#include "path/path.hpp"
#include "scaling/dynamics_model.hpp"

namespace tss::scaling {

// a, b, d, c and their derivatives in u at one u; one entry per joint.
struct PathTorque {
  Eigen::VectorXd a, b, d, c;
  Eigen::VectorXd da, db, dd, dc;  // d/du

  explicit PathTorque(Eigen::Index dof = 0);

  // tau at (u', u'') and tau' at (u', u'', u''') of joint i.
  double torque(Eigen::Index i, double du, double ddu) const {
    return a[i] * ddu + (b[i] * du + d[i]) * du + c[i];
  }
  double torque_rate(Eigen::Index i, double du, double ddu, double dddu) const {
    return a[i] * dddu + (da[i] + 2 * b[i]) * du * ddu + ((db[i] * du + dd[i]) * du + dc[i]) * du + d[i] * ddu;
  }
};

class PathDynamicsTable {
 public:
  // Tabulates the model along the path on intervals + 1 equally spaced nodes of [0, u_f].
  // Throws std::invalid_argument unless intervals >= 2 and the model and path agree on the
  // joint count.
  PathDynamicsTable(const path::Path& path, DynamicsModel& model, int intervals);
  // The same on one thread per model (the first on the calling one; each model a copy of its own
  // of the same one), each taking the next block of nodes when it is free: the nodes are
  // independent, so the table is the one model's, bit for bit (docs/tss.md#start-up-cost).
  PathDynamicsTable(const path::Path& path, std::span<DynamicsModel* const> models, int intervals);

  Eigen::Index dof() const { return df_.rows(); }
  int intervals() const { return static_cast<int>(df_.cols()) - 1; }
  double spacing() const { return spacing_; }  // [u]
  double node(int i) const { return spacing_ * i; }

  // The values at u (clamped to [0, u_f]) into out (sized dof()); allocates nothing.
  void evaluate(double u, PathTorque& out) const;
  // The values at node i exactly (no interpolation).
  void at_node(int i, PathTorque& out) const;
  // The path's f' and f'' at node i, as tabulated (the speed profile reads them there instead of
  // evaluating the path again).
  Eigen::MatrixXd::ConstColXpr df_at_node(int i) const { return df_.col(i); }
  Eigen::MatrixXd::ConstColXpr ddf_at_node(int i) const { return ddf_.col(i); }
  // The path at node i, as evaluated there (the ceiling of the profile reads it).
  void point_at_node(int i, path::PathPoint& out) const;
  // The joints' Coulomb friction (DynamicsModel::joint_friction; a function of the joint
  // velocity, not tabulated), or null.
  const CoulombFriction* friction() const { return friction_.torque.size() > 0 ? &friction_ : nullptr; }

 private:
  double spacing_;
  CoulombFriction friction_;  // empty when the model has none
  // (8 dof) x (intervals + 1): at each node, the values and slopes of a, b, d, c, one block of dof
  // rows each, in the order value a, slope a, value b, ...: an evaluation reads two contiguous
  // columns.
  Eigen::MatrixXd nodes_;
  Eigen::MatrixXd f_, df_, ddf_, dddf_;  // dof x (intervals + 1): the path at the nodes
};

}  // namespace tss::scaling
