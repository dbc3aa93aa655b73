#include "mujoco_model/model_layout.hpp"

#include <stdexcept>
#include <string>

namespace tss::mujoco_model {

void check_model_layout(const mjModel& m) {
  if (m.nv < 1 || m.njnt != m.nv || m.nq != m.nv || m.nu != m.nv) {
    throw std::invalid_argument("controller: the model needs one actuated hinge or slide joint per "
                                "degree of freedom (njnt = nq = nv = nu)");
  }
  for (int i = 0; i < m.nu; ++i) {
    const std::string which = "actuator " + std::to_string(i + 1);
    if (m.jnt_type[i] != mjJNT_HINGE && m.jnt_type[i] != mjJNT_SLIDE) {
      throw std::invalid_argument("controller: joint " + std::to_string(i + 1) +
                                  " is neither a hinge nor a slide");
    }
    if (m.actuator_trntype[i] != mjTRN_JOINT || m.actuator_trnid[2 * i] != i) {
      throw std::invalid_argument("controller: " + which + " must drive joint " + std::to_string(i + 1));
    }
    if (m.actuator_gear[6 * i] != 1 || m.actuator_gainprm[mjNGAIN * i] != 1 ||
        m.actuator_biastype[i] != mjBIAS_NONE) {
      throw std::invalid_argument("controller: " + which + " must be a motor with gear 1");
    }
    if (!m.actuator_ctrllimited[i]) {
      throw std::invalid_argument("controller: " + which + " needs ctrlrange (the torque limit)");
    }
  }
}

}  // namespace tss::mujoco_model
