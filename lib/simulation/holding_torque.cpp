#include "simulation/holding_torque.hpp"

#include <algorithm>
#include <cmath>

#include "control/inverse_dynamics_controller.hpp"
#include "io/number_text.hpp"

namespace tss::simulation {

std::vector<std::string> holding_torque_notes(const scenario::ManipulatorScenario& s, const Eigen::VectorXd& reserve,
                                              int samples) {
  const Eigen::Index n = s.dof();
  const scaling::JointLimits& limits = s.limits.at(0);
  Eigen::VectorXd lower = limits.torque_min + reserve, upper = limits.torque_max - reserve;
  const bool with_margin = s.scaling && s.scaling_settings.method == scaling::ScalingMethod::profile;
  if (with_margin) {
    // The speed profile narrows the torque range by profile_margin of its magnitude
    // (docs/tss.md#speed-profile).
    for (Eigen::Index i = 0; i < n; ++i) {
      const double margin = s.scaling_settings.profile_margin * std::max(std::abs(lower[i]), std::abs(upper[i]));
      lower[i] += margin;
      upper[i] -= margin;
    }
  }
  control::InverseDynamicsController controller(*s.model, s.controller);
  path::PathPoint point(n);
  path::JointReference rest(n);
  const Eigen::VectorXd still = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd tau(n);
  std::vector<bool> noted(static_cast<std::size_t>(n), false);
  std::vector<std::string> notes;
  for (int k = 0; k <= samples; ++k) {
    const double u = s.path->length() * k / samples;
    s.path->evaluate(u, point);
    rest.q = point.f;
    controller.compute(rest, point.f, still, tau);
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto joint = static_cast<std::size_t>(i);
      if (noted[joint] || (tau[i] >= lower[i] && tau[i] <= upper[i])) continue;
      noted[joint] = true;
      notes.push_back("joint " + std::to_string(i + 1) + ": holding the arm at rest at u = " + io::number_text(u, 4) +
                      " needs " + io::number_text(tau[i], 4) + " N m, outside the torque range the TSS keeps [" +
                      io::number_text(lower[i], 4) + ", " + io::number_text(upper[i], 4) +
                      "] (limits at t = 0 less the feedback reserve" +
                      (with_margin ? " and the profile margin" : "") +
                      "): a scaled run stops before it");
    }
  }
  return notes;
}

}  // namespace tss::simulation
