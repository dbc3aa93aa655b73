#include "mujoco_model/model_layout.hpp"

#include <algorithm>
#include <stdexcept>

namespace tss::mujoco_model {

namespace {

// "joint 2 ('elbow')": the 1-based index, and the model's name where it has one.
std::string label(const mjModel& m, mjtObj type, const char* what, int index) {
  const char* name = mj_id2name(&m, type, index);
  std::string text = what;
  text += ' ';
  text += std::to_string(index + 1);
  if (name != nullptr && *name != '\0') text += " ('" + std::string(name) + "')";
  return text;
}

// Narrows [lo, hi] to the range spanned by a and b (a scaled range whose sign may flip).
void narrow(double& lo, double& hi, double a, double b) {
  lo = std::max(lo, std::min(a, b));
  hi = std::min(hi, std::max(a, b));
}

// A motor: on one joint, force = gain * ctrl with no bias, no activation dynamics.
bool is_motor(const mjModel& m, int k) {
  return m.actuator_trntype[k] == mjTRN_JOINT && m.actuator_dyntype[k] == mjDYN_NONE &&
         m.actuator_gaintype[k] == mjGAIN_FIXED && m.actuator_biastype[k] == mjBIAS_NONE &&
         m.actuator_gainprm[mjNGAIN * k] != 0 && m.actuator_gear[6 * k] != 0;
}

}  // namespace

void check_model_layout(const mjModel& m) {
  if (m.njnt < 1 || m.njnt != m.nv || m.nq != m.nv) {
    throw std::invalid_argument("the model needs hinge or slide joints only, at least one (njnt = nq = nv; found njnt " +
                                std::to_string(m.njnt) + ", nq " + std::to_string(m.nq) + ", nv " +
                                std::to_string(m.nv) + ")");
  }
  for (int i = 0; i < m.njnt; ++i) {
    if (m.jnt_type[i] != mjJNT_HINGE && m.jnt_type[i] != mjJNT_SLIDE) {
      throw std::invalid_argument(label(m, mjOBJ_JOINT, "joint", i) + " is neither a hinge nor a slide");
    }
  }
}

ModelActuation model_actuation(const mjModel& m) {
  ModelActuation out;
  out.joints.resize(static_cast<std::size_t>(m.njnt));
  for (int k = 0; k < m.nu; ++k) {
    const int joint = m.actuator_trntype[k] == mjTRN_JOINT ? m.actuator_trnid[2 * k] : -1;
    if (!is_motor(m, k) || out.joints[static_cast<std::size_t>(joint)].motor >= 0) {
      out.ignored.push_back(k);
      continue;
    }
    JointActuation& a = out.joints[static_cast<std::size_t>(joint)];
    const double gear = m.actuator_gear[6 * k];
    a.motor = k;
    a.gain = gear * m.actuator_gainprm[mjNGAIN * k];
    if (m.actuator_ctrllimited[k]) {
      narrow(a.torque_min, a.torque_max, a.gain * m.actuator_ctrlrange[2 * k], a.gain * m.actuator_ctrlrange[2 * k + 1]);
    }
    if (m.actuator_forcelimited[k]) {
      narrow(a.torque_min, a.torque_max, gear * m.actuator_forcerange[2 * k], gear * m.actuator_forcerange[2 * k + 1]);
    }
  }
  if (!out.ignored.empty()) {
    out.note = "ignored (not a motor on one joint; the controller's torques go through motors or as "
               "generalised forces):";
    for (const int k : out.ignored) {
      out.note += ' ';  // appended, not concatenated: GCC 12 warns falsely (-Wrestrict) on " " + s
      out.note += label(m, mjOBJ_ACTUATOR, "actuator", k);
    }
  }
  return out;
}

void disable_ignored(mjModel& m, const ModelActuation& actuation) {
  for (const int k : actuation.ignored) {
    m.actuator_gaintype[k] = mjGAIN_FIXED;
    m.actuator_biastype[k] = mjBIAS_NONE;
    std::fill_n(m.actuator_gainprm + mjNGAIN * k, mjNGAIN, 0.0);
    std::fill_n(m.actuator_biasprm + mjNBIAS * k, mjNBIAS, 0.0);
  }
}

}  // namespace tss::mujoco_model
