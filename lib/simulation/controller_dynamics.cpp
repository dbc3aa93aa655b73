#include "simulation/controller_dynamics.hpp"

namespace tss::simulation {

ControllerDynamics::ControllerDynamics(const mjModel& plant_model, const control::ControllerSettings& settings)
    : controller_(plant_model, settings),
      M_(Eigen::MatrixXd::Zero(controller_.dof(), controller_.dof())),
      h_(Eigen::VectorXd::Zero(controller_.dof())),
      zero_(Eigen::VectorXd::Zero(controller_.dof())),
      friction_{controller_.friction_torque(), controller_.friction_velocity()},
      joint_friction_{controller_.joint_friction(), controller_.friction_velocity()},
      gains_{controller_.kp(), controller_.kd()} {}

void ControllerDynamics::mass_matrix(const Eigen::VectorXd& q, Eigen::MatrixXd& M) {
  controller_.dynamics(q, zero_, M, h_);
}

void ControllerDynamics::bias(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, Eigen::VectorXd& h) {
  controller_.dynamics(q, dq, M_, h);
}

void ControllerDynamics::inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                                          const Eigen::VectorXd& ddq, Eigen::VectorXd& tau) {
  controller_.dynamics(q, dq, M_, h_);
  tau.noalias() = M_ * ddq;
  tau += h_;
}

}  // namespace tss::simulation
