#pragma once
// The model layout the simulation relies on (checked when a scenario is read, and again by the
// controller on its own copy): njnt = nq = nv = nu, joint i a hinge or slide driven by actuator i,
// a torque motor with gear 1 and a ctrlrange.

#include <mujoco/mujoco.h>

namespace tss::mujoco_model {

// Throws std::invalid_argument with a message naming the offending joint or actuator.
void check_model_layout(const mjModel& model);

}  // namespace tss::mujoco_model
