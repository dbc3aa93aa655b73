#pragma once
// The controller's own model as the dynamics of the bounds estimator (scaling/dynamics_model.hpp):
// M^(q) and h^(q, dq) exactly as the inverse dynamics controller computes them (same model copy,
// same model error, viscous damping included), so that the torque the TSS predicts along the
// path is the torque the IDC will command.

#include "control/inverse_dynamics_controller.hpp"
#include "scaling/dynamics_model.hpp"

namespace tss::simulation {

class ControllerDynamics final : public scaling::DynamicsModel {
 public:
  ControllerDynamics(const mjModel& plant_model, const control::ControllerSettings& settings);

  Eigen::Index dof() const override { return controller_.dof(); }
  void mass_matrix(const Eigen::VectorXd& q, Eigen::MatrixXd& M) override;
  void bias(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, Eigen::VectorXd& h) override;
  void inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
                        Eigen::VectorXd& tau) override;
  void mass_and_bias_both_ways(const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::MatrixXd& M,
                               Eigen::VectorXd& h_rest, Eigen::VectorXd& h_forward,
                               Eigen::VectorXd& h_backward) override {
    controller_.dynamics_both_ways(q, v, M, h_rest, h_forward, h_backward);
  }
  const scaling::CoulombFriction* coulomb_friction() const override {
    return friction_.torque.isZero() ? nullptr : &friction_;
  }
  const scaling::CoulombFriction* joint_friction() const override {
    return joint_friction_.torque.isZero() ? nullptr : &joint_friction_;
  }
  const scaling::FeedbackGains* feedback_gains() const override { return &gains_; }
  const scaling::FeedbackGains* friction_feedback() const override {
    return joint_friction_.torque.isZero() || !friction_.torque.isZero() ? nullptr : &gains_;
  }

 private:
  control::InverseDynamicsController controller_;  // its own mjData: the plant's controller is untouched
  Eigen::MatrixXd M_;
  Eigen::VectorXd h_, zero_;
  scaling::CoulombFriction friction_;        // the controller's compensation
  scaling::CoulombFriction joint_friction_;  // the model's joint friction, compensated or not
  scaling::FeedbackGains gains_;             // K_P, K_D
};

}  // namespace tss::simulation
