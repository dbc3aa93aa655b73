#pragma once
// What the simulation needs of a MuJoCo model, and how the controller's joint torques reach it
// (docs/manipulator.md#bring-your-own-model). Every joint is a hinge or a slide (njnt = nq = nv),
// one degree of freedom of the path each. A joint driven by a motor (an actuator on that joint
// alone with a fixed gain and no bias or activation dynamics) gets its torque through the motor's
// ctrl; any other joint gets it as a generalised force. Every other actuator (position or velocity
// servos, tendon or site actuators, muscles, a second motor on a joint) is ignored: the plant
// disables it and the run says so.

#include <limits>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace tss::mujoco_model {

struct JointActuation {
  int motor = -1;   // the motor's actuator index, or -1: the torque is a generalised force
  double gain = 1;  // joint torque per unit of the motor's ctrl: gear * gain [N m]
  // The motor's torque range (ctrlrange and forcerange through the gear) [N m]; infinite without one.
  double torque_min = -std::numeric_limits<double>::infinity();
  double torque_max = std::numeric_limits<double>::infinity();
};

struct ModelActuation {
  std::vector<JointActuation> joints;  // one per joint
  std::vector<int> ignored;            // actuator indices the plant disables
  std::string note;                    // empty, or which actuators are ignored and why
};

// Throws std::invalid_argument with a message naming the offending joint.
void check_model_layout(const mjModel& model);

// The layout must pass check_model_layout.
ModelActuation model_actuation(const mjModel& model);

// Zeroes the gain and bias of the ignored actuators of a model copy, so they apply no force.
void disable_ignored(mjModel& model, const ModelActuation& actuation);

}  // namespace tss::mujoco_model
