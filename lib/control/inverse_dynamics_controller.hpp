#pragma once
// Inverse dynamics (computed torque) controller, docs/manipulator.md#inverse-dynamics-controller:
//   tau = sat( M^(q^) (q''_d + K_D (q'_d - q^') + K_P (q_d - q^)) + h^(q^, q^') )
// M^ is the joint-space inertia (with motor armature), h^ the bias torque: Coriolis,
// centrifugal and gravity terms (mj_rne without acceleration) plus the model's viscous joint
// damping times q^'. Coulomb friction (frictionloss) is not compensated: its sign would follow
// a noisy velocity estimate. Both come from the controller's OWN copy of the model (optionally
// with scaled masses) and its own mjData; saturation is at the motors' range, or where a joint's
// motor has none (or it has no motor), at the settings' torque_min / torque_max.
// Units: rad, rad/s, rad/s^2, N m. No method allocates after construction.

#include <algorithm>

#include <Eigen/Core>

#include "control/controller_settings.hpp"
#include "mujoco_model/mujoco_ptr.hpp"
#include "path/chain_rule.hpp"
#include "path/path.hpp"

namespace tss::control {

class InverseDynamicsController {
 public:
  // The model must pass mujoco_model::check_model_layout; kp and kd need one entry per joint.
  // Throws std::invalid_argument otherwise.
  InverseDynamicsController(const mjModel& plant_model, const ControllerSettings& settings);

  Eigen::Index dof() const { return torque_min_.size(); }

  // The saturated torque for the desired motion and the estimated state.
  void compute(const path::JointReference& desired, const Eigen::VectorXd& q_est,
               const Eigen::VectorXd& dq_est, Eigen::VectorXd& tau);

  // M^(q) and h^(q, dq) of the controller's model at any state (M is dof x dof).
  void dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, Eigen::MatrixXd& M,
                Eigen::VectorXd& h);

  // M^(q) and h^ at dq = 0, v and -v (scaling::DynamicsModel::mass_and_bias_both_ways), bit for
  // bit those of dynamics(), with the position stages and one velocity pass: h^ less its damping
  // is even in dq (each of its terms has two velocity factors or none), and at rest there is no
  // velocity stage to run.
  void dynamics_both_ways(const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::MatrixXd& M,
                          Eigen::VectorXd& h_rest, Eigen::VectorXd& h_forward, Eigen::VectorXd& h_backward);

  // The unsaturated torque written along the path at (u, u'), as an affine function of u'':
  //   tau = a u'' + b,  a = M^ f',
  //   b = M^ (f'' u'^2 + K_D (f' u' - q^') + K_P (f - q^)) + h^(q^, q^'),
  // with M^ and h^ at the estimated state. point = the path at u. a and b: dof() rows.
  void torque_along_path(const path::PathPoint& point, double du, const Eigen::VectorXd& q_est,
                         const Eigen::VectorXd& dq_est, Eigen::VectorXd& a, Eigen::VectorXd& b);

  // The Coulomb friction compensation of joint i at desired velocity dq [N m] (0 without it).
  double friction(Eigen::Index i, double dq) const {
    return friction_[i] * std::clamp(dq / friction_velocity_, -1.0, 1.0);
  }
  const Eigen::VectorXd& friction_torque() const { return friction_; }  // f_i [N m], 0 when off
  // The joints' Coulomb friction in the controller's model (frictionloss) [N m], compensated or
  // not: without compensation the feedback supplies it.
  const Eigen::VectorXd& joint_friction() const { return joint_friction_; }
  double friction_velocity() const { return friction_velocity_; }      // [rad/s]
  // The joint acceleration the last compute() asked for, q''_d + K_D (..) + K_P (..) [rad/s^2].
  const Eigen::VectorXd& acceleration_command() const { return command_; }
  const Eigen::VectorXd& torque_min() const { return torque_min_; }  // actuator limits [N m]
  const Eigen::VectorXd& torque_max() const { return torque_max_; }
  const Eigen::VectorXd& kp() const { return kp_; }
  const Eigen::VectorXd& kd() const { return kd_; }
  const mjModel& model() const { return *model_; }  // with ngeom and nsite 0: M^, h^ do not read them

 private:
  // Runs MuJoCo's position and velocity stages needed for M^ and h^ at (q, dq), fills bias_;
  // those already run at the same q (and dq), bit for bit, are not run again.
  void evaluate_state(const Eigen::VectorXd& q, const Eigen::VectorXd& dq);
  void evaluate_position(const Eigen::VectorXd& q);  // the position stages of evaluate_state
  void multiply_inertia(const Eigen::VectorXd& v, Eigen::VectorXd& result) const;

  mujoco_model::ModelPtr model_;
  mujoco_model::DataPtr data_;
  Eigen::VectorXd kp_, kd_;
  Eigen::VectorXd torque_min_, torque_max_;
  Eigen::VectorXd bias_, command_, work_;
  Eigen::VectorXd friction_;  // f_i [N m]: the model's frictionloss, or 0 without compensation
  Eigen::VectorXd joint_friction_;  // the model's frictionloss [N m]
  double friction_velocity_ = 0.02;
  bool position_valid_ = false;  // data_ holds the position stages at its qpos
  bool velocity_valid_ = false;  // and the velocity stages at its qvel, bias_ = h^ there
};

}  // namespace tss::control
