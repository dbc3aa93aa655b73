#pragma once
// The rigid-body model the inverse-dynamics controller uses, M(q) q'' + h(q, q') = tau, with
// h = C(q, q') q' + g(q) (Coriolis/centrifugal plus gravity). SI units: q [rad or m],
// tau [N m or N], M [kg m^2 ...]. A MuJoCo implementation maps these to mj_fullM, mj_rne
// (acceleration off: h; acceleration on: inverse dynamics) on an mjData of its own.
//
// Every output argument is already sized (dof x dof, or dof); implementations must not resize
// it, so that callers on the control path allocate nothing. Methods are not const because an
// implementation may keep scratch state (an mjData).

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "path/path.hpp"
#include "scaling/feedback_response.hpp"

namespace tss::scaling {

// The controller's Coulomb friction compensation on the desired joint velocity,
// F_i(q') = torque_i sat(q' / velocity) (docs/manipulator.md#inverse-dynamics-controller): a
// term of the commanded torque that is not rigid-body dynamics, so not in M and h.
struct CoulombFriction {
  Eigen::VectorXd torque;  // per joint [N m]
  double velocity = 1;     // [rad/s]

  double at(Eigen::Index i, double dq) const { return torque[i] * std::clamp(dq / velocity, -1.0, 1.0); }
  // d/dt F_i along a motion with joint velocity dq and acceleration ddq.
  double rate(Eigen::Index i, double dq, double ddq) const {
    return std::abs(dq) < velocity ? torque[i] / velocity * ddq : 0.0;
  }
  // Adds F and dF/dt along the path at (u', u'') to a torque and its rate: the joint velocity is
  // f' u', its acceleration f'' u'^2 + f' u''.
  void add_along_path(const path::PathPoint& p, double du, double ddu, Eigen::VectorXd& tau,
                      Eigen::VectorXd& tau_rate) const {
    for (Eigen::Index i = 0; i < tau.size(); ++i) {
      const double dq = p.df[i] * du;
      tau[i] += at(i, dq);
      tau_rate[i] += rate(i, dq, p.ddf[i] * du * du + p.df[i] * ddu);
    }
  }
};

class DynamicsModel {
 public:
  virtual ~DynamicsModel() = default;

  virtual Eigen::Index dof() const = 0;

  // M(q), symmetric positive definite.
  virtual void mass_matrix(const Eigen::VectorXd& q, Eigen::MatrixXd& M) = 0;

  // h(q, dq) = C(q, dq) dq + g(q).
  virtual void bias(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, Eigen::VectorXd& h) = 0;

  // tau = M(q) ddq + h(q, dq); one recursive Newton-Euler pass in most engines, cheaper
  // than forming M.
  virtual void inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                                const Eigen::VectorXd& ddq, Eigen::VectorXd& tau) = 0;

  // The friction compensation the controller adds to M ddq + h, or null when it adds none.
  virtual const CoulombFriction* coulomb_friction() const { return nullptr; }
  // The joints' Coulomb friction, compensated or not (without compensation the feedback supplies
  // it, so the commanded torque carries it all the same; docs/tss.md#torque-along-the-path), or
  // null when they have none. By default the compensation.
  virtual const CoulombFriction* joint_friction() const { return coulomb_friction(); }
  // The gains of the feedback that supplies the joint friction where it is not compensated
  // (feedback_response.hpp), or null: then the commanded torque carries it as it is.
  virtual const FeedbackGains* friction_feedback() const { return nullptr; }
  // The gains of the controller's feedback (feedback_response.hpp), or null. The plant holds the
  // torque commanded at a sample over the period while the commanded acceleration changes within
  // it; the feedback on that lag is a share of the commanded torque (docs/tss.md#the-plants-lag).
  virtual const FeedbackGains* feedback_gains() const { return nullptr; }

  // M(q) and h at q' = 0, v and -v, what the table along the path needs at each node
  // (docs/tss.md#torque-along-the-path): the values mass_matrix and bias give, bit for bit. By
  // default those four calls; an engine may share their work.
  virtual void mass_and_bias_both_ways(const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::MatrixXd& M,
                                       Eigen::VectorXd& h_rest, Eigen::VectorXd& h_forward,
                                       Eigen::VectorXd& h_backward) {
    mass_matrix(q, M);
    h_forward.setZero();  // the velocities handed in, so that nothing allocates
    bias(q, h_forward, h_rest);
    h_forward = -v;
    bias(q, h_forward, h_backward);
    bias(q, v, h_forward);
  }
};

}  // namespace tss::scaling
