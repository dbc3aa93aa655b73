#pragma once
// The simulated manipulator: a MuJoCo model and its state, stepped with the physics timestep
// T / substeps so that a torque held over one control period T (zero-order hold) spans
// `substeps` physics steps.

#include <Eigen/Core>

#include "mujoco_model/model_layout.hpp"
#include "mujoco_model/mujoco_ptr.hpp"

namespace tss::simulation {

class Plant {
 public:
  // Copies the model and sets its timestep to control_period / substeps.
  Plant(const mjModel& model, double control_period, int substeps);

  Eigen::Index dof() const { return position_.size(); }
  // Places the arm at q with velocity dq (time 0) and recomputes the derived quantities.
  void reset(const Eigen::VectorXd& q, const Eigen::VectorXd& dq);
  // Holds the joint torques tau [N m] for one control period, through each joint's motor or as a
  // generalised force (mujoco_model/model_layout.hpp). Allocates nothing.
  void advance(const Eigen::VectorXd& tau);
  // The same with an external joint torque [N m] (qfrc_applied) held over the period too: a
  // disturbance the controller does not know. Allocates nothing.
  void advance(const Eigen::VectorXd& tau, const Eigen::VectorXd& external);

  double time() const { return data_->time; }                  // [s]
  const Eigen::VectorXd& position() const { return position_; }  // q [rad]
  const Eigen::VectorXd& velocity() const { return velocity_; }  // q' [rad/s]
  const mjModel& model() const { return *model_; }
  const mjData& data() const { return *data_; }

 private:
  // The commanded torques: a joint's motor control, or qfrc_applied on a joint without one.
  void command(const Eigen::VectorXd& tau);
  void read_state();

  mujoco_model::ModelPtr model_;
  mujoco_model::DataPtr data_;
  int substeps_;
  mujoco_model::ModelActuation actuation_;
  Eigen::VectorXd position_, velocity_;
};

}  // namespace tss::simulation
