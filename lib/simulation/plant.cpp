#include "simulation/plant.hpp"

#include <stdexcept>

namespace tss::simulation {

Plant::Plant(const mjModel& model, double control_period, int substeps)
    : model_(mujoco_model::copy_model(model)), substeps_(substeps) {
  if (!(control_period > 0) || substeps < 1) {
    throw std::invalid_argument("plant: needs a positive control period and at least one substep");
  }
  mujoco_model::check_model_layout(*model_);
  actuation_ = mujoco_model::model_actuation(*model_);
  mujoco_model::disable_ignored(*model_, actuation_);
  model_->opt.timestep = control_period / substeps;
  data_ = mujoco_model::make_data(*model_);
  position_ = Eigen::VectorXd::Zero(model_->nq);
  velocity_ = Eigen::VectorXd::Zero(model_->nv);
  mj_forward(model_.get(), data_.get());
  read_state();
}

void Plant::reset(const Eigen::VectorXd& q, const Eigen::VectorXd& dq) {
  mj_resetData(model_.get(), data_.get());
  for (int i = 0; i < model_->nq; ++i) data_->qpos[i] = q[i];
  for (int i = 0; i < model_->nv; ++i) data_->qvel[i] = dq[i];
  mj_forward(model_.get(), data_.get());
  read_state();
}

void Plant::advance(const Eigen::VectorXd& tau) {
  command(tau);
  for (int k = 0; k < substeps_; ++k) mj_step(model_.get(), data_.get());
  read_state();
}

void Plant::advance(const Eigen::VectorXd& tau, const Eigen::VectorXd& external) {
  command(tau);
  // On a joint without a motor qfrc_applied already holds the commanded torque: add to it.
  for (int i = 0; i < model_->nv; ++i) {
    const bool motor = actuation_.joints[static_cast<std::size_t>(i)].motor >= 0;
    data_->qfrc_applied[i] = motor ? external[i] : data_->qfrc_applied[i] + external[i];
  }
  for (int k = 0; k < substeps_; ++k) mj_step(model_.get(), data_.get());
  read_state();
}

void Plant::command(const Eigen::VectorXd& tau) {
  for (int i = 0; i < model_->nv; ++i) {
    const mujoco_model::JointActuation& a = actuation_.joints[static_cast<std::size_t>(i)];
    if (a.motor >= 0) {
      data_->ctrl[a.motor] = tau[i] / a.gain;
    } else {
      data_->qfrc_applied[i] = tau[i];
    }
  }
}

void Plant::read_state() {
  for (int i = 0; i < model_->nq; ++i) position_[i] = data_->qpos[i];
  for (int i = 0; i < model_->nv; ++i) velocity_[i] = data_->qvel[i];
}

}  // namespace tss::simulation
