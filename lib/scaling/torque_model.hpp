#pragma once
// The inverse-dynamics controller's torque written along the path (docs/manipulator.md#trajectory-scaling-reactive-method).
//
// The controller (docs/manipulator.md#inverse-dynamics-controller) applies
//   tau = M(q^) (q''_d + v) + h(q^, q'^),   v = K_D (q'_d - q'^) + K_P (q_d - q^),
// on the estimated state (q^, q'^, q''^), with q''_d = f'' u'^2 + f' u'' (thesis 2.9). So
//   tau     = a u''  + b,        a = M(q^) f',   b = M(q^) (f'' u'^2 + v) + h(q^, q'^).
// Differentiating in time, with q'''_d from thesis 2.10,
//   tau'    = a u''' + b_rate,
//   b_rate  = M(q^) (f''' u'^3 + 3 f'' u' u'' + v') + [M'(q^) w + h'(q^, q'^)],
//   w       = f'' u'^2 + f' u'' + v   (the acceleration the controller commands).
// The coefficient of u''' is exactly a: no separate "a_rate" exists. The bracket, the time
// derivative of the model along the estimated motion with w held, is a central difference
// over a virtual time step dt = 10 us, not over one control period:
//   [ID(q^ + dt q'^, q'^ + dt q''^, w) - ID(q^ - dt q'^, q'^ - dt q''^, w)] / (2 dt),
// ID = DynamicsModel::inverse_dynamics. It needs no history (valid on the first sample),
// is centred on the current instant (a one-period difference lags by T/2 and adds the
// estimate's sample-to-sample noise), and its error, O(dt^2) + O(eps/dt), is negligible for
// motions whose time scale is well above 10 us.
//
// For the high-speed cap (bounds_estimator.hpp) the torque is also modelled as a function of
// a hypothetical path speed v = u' under steady tracking (q' = f' v, q'' = f'' v^2 + f' u'')
// near the current u, holding the feedback:
//   tau (v, u'')       = a u''  + b0 + b1 v + b2 v^2,
//   tau'(v, u'', u''') = a u''' + r0 + (r1 + r1_ddu u'') v + r2 v^2 + r3 v^3,
// with, writing a(s), b2(s), g(s) for the quantities below at the configuration reached
// after moving s along the path from q^ (q^ + s f' + s^2/2 f'' + s^3/6 f''') and primes in s
// for their derivatives:
//   b2 = M f'' + C(q, f') f'  (Coriolis is quadratic in q'),  g = g(q),
//   r3 = b2',  r1 = g',  r1_ddu = a' + 2 b2     (from d/dt = v d/ds + u'' d/dv + u''' d/du''),
// the s-derivatives by a central difference over a step s whose Taylor terms each move a
// joint by at most 1e-5 rad.
// b1 and r2 are the viscous damping's share (D f' and its derivative along the path) where the
// model separates it (the profile method's table; 0 here, where it stays in b0 and r0).
// b0 and r0 anchor the model on the current state: at v = u', u'' = ddu it returns b and
// b_rate exactly, so the feedback and any model/estimate mismatch enter as a constant.
// Every vector has dof entries. Units: a [N m s^2 per u], b, b0 [N m], b1 [N m s per u],
// b2 [N m s^2 per u^2], b_rate, r0 [N m/s], r1 [N m per u], r1_ddu, r2 [N m s^2 per u^2],
// r3 [N m s^2 per u^3].

#include <Eigen/Core>

#include "scaling/dynamics_model.hpp"
#include "path/path.hpp"

namespace tss::scaling {

using path::PathPoint;  // f, f', f'', f''' at the current u

// The controller's estimate and its feedback terms at the current sample.
struct ControllerState {
  Eigen::VectorXd q, dq, ddq;     // q^, q'^, q''^ from the state estimator
  Eigen::VectorXd feedback;       // v  = K_D (q'_d - q'^) + K_P (q_d - q^)    [/s^2]
  Eigen::VectorXd feedback_rate;  // v' = K_D (q''_d - q''^) + K_P (q'_d - q'^) [/s^3]

  void resize(Eigen::Index dof);
};

struct TorqueAlongPath {
  Eigen::VectorXd a, b, b_rate;              // at the current state
  // >= 0: the torque may lie anywhere within b +- spread, at the state and along the speed model
  // (a friction the feedback supplies over the coming periods; 0 for the reactive method) [N m].
  Eigen::VectorXd spread;
  Eigen::VectorXd b0, b1, b2, r0, r1, r1_ddu, r2, r3;  // speed model for the high-speed cap

  void resize(Eigen::Index dof);
};

// Builds TorqueAlongPath every control period. Holds the work storage, so build() allocates
// nothing once constructed (the model must not allocate either). Costs one mass_matrix, one
// bias and nine inverse_dynamics/bias evaluations of the model.
class TorqueAlongPathBuilder {
 public:
  explicit TorqueAlongPathBuilder(Eigen::Index dof);

  // path at the current u; du, ddu the current u', u''; out must be sized to dof.
  // Throws std::invalid_argument on a size mismatch.
  void build(const PathPoint& path, double du, double ddu, const ControllerState& state,
             DynamicsModel& model, TorqueAlongPath& out);

  // The virtual time step of the torque-rate difference [s] and the joint displacement of
  // the path-direction difference [rad] (see the header comment).
  static constexpr double time_step = 1e-5;
  static constexpr double path_displacement = 1e-5;

 private:
  // a(s), b2(s), g(s) at a distance s along the path from q^.
  void along_path(const PathPoint& path, const Eigen::VectorXd& q, double s, DynamicsModel& model,
                  Eigen::VectorXd& a, Eigen::VectorXd& b2, Eigen::VectorXd& g);

  Eigen::Index dof_;
  Eigen::MatrixXd M_;
  Eigen::VectorXd h_, w_, jerk_, q_, dq_, ddq_, zero_, tau_, tau_minus_;
  Eigen::VectorXd a_plus_, a_minus_, b2_plus_, b2_minus_, g_plus_, g_minus_, b2_, g_;
};

}  // namespace tss::scaling
