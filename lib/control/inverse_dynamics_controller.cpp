#include "control/inverse_dynamics_controller.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "mujoco_model/model_layout.hpp"

namespace tss::control {

InverseDynamicsController::InverseDynamicsController(const mjModel& plant_model,
                                                     const ControllerSettings& settings)
    : model_(mujoco_model::copy_model(plant_model)) {
  mujoco_model::check_model_layout(*model_);
  const int n = model_->nv;
  if (settings.kp.size() != static_cast<std::size_t>(n) || settings.kd.size() != static_cast<std::size_t>(n)) {
    throw std::invalid_argument("controller: kp and kd need one gain per joint");
  }
  if (!(settings.mass_scale > 0)) throw std::invalid_argument("controller: mass_scale must be positive");

  // Model error: scale link masses and inertias, then let MuJoCo recompute the derived
  // constants (subtree masses) of the copy.
  for (int b = 1; b < model_->nbody; ++b) {
    model_->body_mass[b] *= settings.mass_scale;
    for (int k = 0; k < 3; ++k) model_->body_inertia[3 * b + k] *= settings.mass_scale;
  }
  // Its data serves M and the bias only: no contacts or constraints, and a stack for mj_rne's
  // per-body temporaries. MuJoCo's defaults (njmax 500, nconmax 100, a 10 MB stack) made each
  // controller allocate and clear about 13 MB (docs/tss.md#start-up-cost); a stack too small
  // would stop the program with MuJoCo's error, not compute anything else.
  model_->njmax = 0;
  model_->nconmax = 0;
  model_->nstack = 1000 + 100 * (model_->nv + model_->nbody);
  data_ = mujoco_model::make_data(*model_);
  mj_setConst(model_.get(), data_.get());
  // Nor are geoms and sites placed: M and the bias do not read them, and mj_kinematics placed
  // them on every evaluation, about a sixth of its time on the iiwa 7 (docs/tss.md#start-up-cost).
  model_->ngeom = 0;
  model_->nsite = 0;

  kp_ = Eigen::Map<const Eigen::VectorXd>(settings.kp.data(), n);
  kd_ = Eigen::Map<const Eigen::VectorXd>(settings.kd.data(), n);
  const bool fallback = !settings.torque_min.empty();
  if (fallback && (settings.torque_min.size() != static_cast<std::size_t>(n) ||
                   settings.torque_max.size() != static_cast<std::size_t>(n))) {
    throw std::invalid_argument("controller: torque_min and torque_max need one entry per joint");
  }
  // Saturation: the motor's range where it has one, else the settings' (the scenario's limits).
  const mujoco_model::ModelActuation actuation = mujoco_model::model_actuation(*model_);
  torque_min_.resize(n);
  torque_max_.resize(n);
  for (int i = 0; i < n; ++i) {
    const mujoco_model::JointActuation& a = actuation.joints[static_cast<std::size_t>(i)];
    const auto j = static_cast<std::size_t>(i);
    torque_min_[i] = std::isfinite(a.torque_min) || !fallback ? a.torque_min : settings.torque_min[j];
    torque_max_[i] = std::isfinite(a.torque_max) || !fallback ? a.torque_max : settings.torque_max[j];
  }
  if (!(settings.friction_velocity > 0)) throw std::invalid_argument("controller: friction_velocity must be positive");
  friction_velocity_ = settings.friction_velocity;
  joint_friction_ = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) joint_friction_[i] = model_->dof_frictionloss[i];
  friction_ = settings.friction_compensation ? joint_friction_ : Eigen::VectorXd::Zero(n);
  bias_ = Eigen::VectorXd::Zero(n);
  command_ = Eigen::VectorXd::Zero(n);
  work_ = Eigen::VectorXd::Zero(n);
}

void InverseDynamicsController::evaluate_position(const Eigen::VectorXd& q) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  // MuJoCo's stages are functions of qpos (and qvel) alone: at the same values, bit for bit, they
  // are not run again. The feedback share asks for the bias at many velocities at one q
  // (docs/tss.md#start-up-cost); the loop's estimate moves every period and runs them all.
  const std::size_t bytes = sizeof(double) * static_cast<std::size_t>(m->nv);
  if (position_valid_ && std::memcmp(d->qpos, q.data(), bytes) == 0) return;
  std::memcpy(d->qpos, q.data(), bytes);
  // Only the stages M and the bias need: no collisions, constraints or actuation.
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_crb(m, d);  // d->qM, armature included
  position_valid_ = true;
  velocity_valid_ = false;
}

void InverseDynamicsController::evaluate_state(const Eigen::VectorXd& q, const Eigen::VectorXd& dq) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  evaluate_position(q);
  const std::size_t bytes = sizeof(double) * static_cast<std::size_t>(m->nv);
  if (velocity_valid_ && std::memcmp(d->qvel, dq.data(), bytes) == 0) return;
  std::memcpy(d->qvel, dq.data(), bytes);
  mj_comVel(m, d);  // velocity-dependent quantities used by mj_rne
  mj_rne(m, d, 0, bias_.data());
  for (int i = 0; i < m->nv; ++i) bias_[i] += m->dof_damping[i] * dq[i];
  velocity_valid_ = true;
}

void InverseDynamicsController::dynamics_both_ways(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                                   Eigen::MatrixXd& M, Eigen::VectorXd& h_rest,
                                                   Eigen::VectorXd& h_forward, Eigen::VectorXd& h_backward) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  evaluate_position(q);
  mj_fullM(m, M.data(), d->qM);  // row-major; M is symmetric
  // At rest mj_comVel would leave the body velocities and cdof_dot zero: set so.
  mju_zero(d->qvel, m->nv);
  mju_zero(d->cvel, 6 * m->nbody);
  mju_zero(d->cdof_dot, 6 * m->nv);
  mj_rne(m, d, 0, h_rest.data());
  std::memcpy(d->qvel, v.data(), sizeof(double) * static_cast<std::size_t>(m->nv));
  mj_comVel(m, d);
  mj_rne(m, d, 0, bias_.data());
  for (int i = 0; i < m->nv; ++i) {
    h_backward[i] = bias_[i] + m->dof_damping[i] * -v[i];
    bias_[i] += m->dof_damping[i] * v[i];
  }
  h_forward = bias_;
  velocity_valid_ = true;
}

void InverseDynamicsController::multiply_inertia(const Eigen::VectorXd& v, Eigen::VectorXd& result) const {
  mj_mulM(model_.get(), data_.get(), result.data(), v.data());
}

void InverseDynamicsController::compute(const path::JointReference& desired, const Eigen::VectorXd& q_est,
                                        const Eigen::VectorXd& dq_est, Eigen::VectorXd& tau) {
  evaluate_state(q_est, dq_est);
  command_ = desired.ddq + kd_.cwiseProduct(desired.dq - dq_est) + kp_.cwiseProduct(desired.q - q_est);
  multiply_inertia(command_, work_);
  work_ += bias_;
  for (Eigen::Index i = 0; i < work_.size(); ++i) work_[i] += friction(i, desired.dq[i]);
  tau = work_.cwiseMax(torque_min_).cwiseMin(torque_max_);
}

void InverseDynamicsController::dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                                         Eigen::MatrixXd& M, Eigen::VectorXd& h) {
  evaluate_state(q, dq);
  // mj_fullM writes row-major; M is symmetric, so the column-major buffer reads the same.
  mj_fullM(model_.get(), M.data(), data_->qM);
  h = bias_;
}

void InverseDynamicsController::torque_along_path(const path::PathPoint& point, double du,
                                                  const Eigen::VectorXd& q_est,
                                                  const Eigen::VectorXd& dq_est, Eigen::VectorXd& a,
                                                  Eigen::VectorXd& b) {
  evaluate_state(q_est, dq_est);
  multiply_inertia(point.df, a);
  command_ = point.ddf * (du * du) + kd_.cwiseProduct(point.df * du - dq_est) +
             kp_.cwiseProduct(point.f - q_est);
  multiply_inertia(command_, work_);
  b = work_ + bias_;
  for (Eigen::Index i = 0; i < b.size(); ++i) b[i] += friction(i, point.df[i] * du);
}

}  // namespace tss::control
