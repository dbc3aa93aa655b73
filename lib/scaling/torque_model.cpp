#include "scaling/torque_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tss::scaling {

void ControllerState::resize(Eigen::Index dof) {
  q.setZero(dof);
  dq.setZero(dof);
  ddq.setZero(dof);
  feedback.setZero(dof);
  feedback_rate.setZero(dof);
}

void TorqueAlongPath::resize(Eigen::Index dof) {
  for (Eigen::VectorXd* v : {&a, &b, &b_rate, &spread, &b0, &b1, &b2, &r0, &r1, &r1_ddu, &r2, &r3}) v->setZero(dof);
}

TorqueAlongPathBuilder::TorqueAlongPathBuilder(Eigen::Index dof) : dof_(dof) {
  if (dof <= 0) throw std::invalid_argument("TorqueAlongPathBuilder: dof must be positive");
  M_.setZero(dof, dof);
  for (Eigen::VectorXd* v : {&h_, &w_, &jerk_, &q_, &dq_, &ddq_, &zero_, &tau_, &tau_minus_, &a_plus_,
                             &a_minus_, &b2_plus_, &b2_minus_, &g_plus_, &g_minus_, &b2_, &g_}) {
    v->setZero(dof);
  }
}

void TorqueAlongPathBuilder::along_path(const PathPoint& p, const Eigen::VectorXd& q, double s,
                                        DynamicsModel& model, Eigen::VectorXd& a, Eigen::VectorXd& b2,
                                        Eigen::VectorXd& g) {
  // Third-order Taylor expansion of the path around the current u, anchored at q^.
  q_ = q + s * p.df + (s * s / 2) * p.ddf + (s * s * s / 6) * p.dddf;
  dq_ = p.df + s * p.ddf + (s * s / 2) * p.dddf;  // f'(u + s)
  ddq_ = p.ddf + s * p.dddf;                       // f''(u + s)
  model.bias(q_, zero_, g);
  model.inverse_dynamics(q_, zero_, dq_, a);  // M f' + g
  a -= g;
  model.inverse_dynamics(q_, dq_, ddq_, b2);  // M f'' + C(q, f') f' + g
  b2 -= g;
}

void TorqueAlongPathBuilder::build(const PathPoint& p, double du, double ddu, const ControllerState& st,
                                   DynamicsModel& model, TorqueAlongPath& out) {
  const Eigen::Index n = dof_;
  if (model.dof() != n || p.f.size() != n || p.df.size() != n || p.ddf.size() != n || p.dddf.size() != n ||
      st.q.size() != n || st.dq.size() != n || st.ddq.size() != n || st.feedback.size() != n ||
      st.feedback_rate.size() != n || out.a.size() != n || out.b.size() != n || out.b_rate.size() != n ||
      out.b0.size() != n || out.b1.size() != n || out.b2.size() != n || out.r0.size() != n || out.r1.size() != n ||
      out.r1_ddu.size() != n || out.r2.size() != n || out.r3.size() != n) {
    throw std::invalid_argument("TorqueAlongPathBuilder::build: a vector does not have dof entries");
  }

  // Current state: tau = a u'' + b.
  model.mass_matrix(st.q, M_);
  model.bias(st.q, st.dq, h_);
  out.a.noalias() = M_ * p.df;
  w_ = p.ddf * (du * du) + st.feedback;
  out.b.noalias() = M_ * w_;
  out.b += h_;

  // tau' = a u''' + b_rate: the explicit part, then the model's own rate along the motion.
  jerk_ = p.dddf * (du * du * du) + p.ddf * (3 * du * ddu) + st.feedback_rate;
  out.b_rate.noalias() = M_ * jerk_;
  w_ += p.df * ddu;
  const double dt = time_step;
  q_ = st.q + dt * st.dq;
  dq_ = st.dq + dt * st.ddq;
  model.inverse_dynamics(q_, dq_, w_, tau_);
  q_ = st.q - dt * st.dq;
  dq_ = st.dq - dt * st.ddq;
  model.inverse_dynamics(q_, dq_, w_, tau_minus_);
  out.b_rate += (tau_ - tau_minus_) / (2 * dt);
  // The controller's friction compensation at the desired joint velocity and acceleration.
  if (const CoulombFriction* friction = model.coulomb_friction()) friction->add_along_path(p, du, ddu, out.b, out.b_rate);

  // Speed model along the path.
  // The step in u whose Taylor terms each move a joint by at most path_displacement.
  const double d = path_displacement;
  double ds = d;
  if (const double n1 = p.df.lpNorm<Eigen::Infinity>(); n1 > 0) ds = d / n1;
  if (const double n2 = p.ddf.lpNorm<Eigen::Infinity>(); n2 > 0) ds = std::min(ds, std::sqrt(2 * d / n2));
  if (const double n3 = p.dddf.lpNorm<Eigen::Infinity>(); n3 > 0) ds = std::min(ds, std::cbrt(6 * d / n3));
  model.bias(st.q, zero_, g_);
  model.inverse_dynamics(st.q, p.df, p.ddf, b2_);
  b2_ -= g_;
  along_path(p, st.q, ds, model, a_plus_, b2_plus_, g_plus_);
  along_path(p, st.q, -ds, model, a_minus_, b2_minus_, g_minus_);
  out.b2 = b2_;
  out.r3 = (b2_plus_ - b2_minus_) / (2 * ds);
  out.r1 = (g_plus_ - g_minus_) / (2 * ds);
  out.r1_ddu = (a_plus_ - a_minus_) / (2 * ds) + 2 * b2_;
  out.b0 = out.b - out.b2 * (du * du);
  out.r0 = out.b_rate - out.r3 * (du * du * du) - (out.r1 + out.r1_ddu * ddu) * du;
}

}  // namespace tss::scaling
