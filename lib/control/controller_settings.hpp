#pragma once
// Gains and model error of the inverse dynamics controller (plain data, read from the scenario).

#include <vector>

namespace tss::control {

struct ControllerSettings {
  std::vector<double> kp;  // per joint, K_P [1/s^2], >= 0
  std::vector<double> kd;  // per joint, K_D [1/s], >= 0
  // Model error: every link mass and inertia of the controller's model copy is multiplied by
  // this factor (motor armature and friction are left as they are). 1 = exact model.
  double mass_scale = 1;
  // Coulomb friction compensation on the desired velocity (noise-free): the model's
  // frictionloss f_i times sat(q_d,i' / friction_velocity), docs/manipulator.md#inverse-dynamics-controller.
  bool friction_compensation = false;
  double friction_velocity = 0.02;  // [rad/s], > 0
  // Per joint: where the model's motor gives no torque range (or there is no motor), the
  // commanded torque saturates here instead: the scenario's torque limits [N m]. Empty: no
  // saturation beyond the motors' ranges.
  std::vector<double> torque_min, torque_max;
};

}  // namespace tss::control
