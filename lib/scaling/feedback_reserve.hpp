#pragma once
// What the controller's feedback may add to the modelled torque, per joint, which the profile
// method's TSS holds back from the limits (docs/tss.md#feedback-reserve).

#include <Eigen/Core>

#include "path/path.hpp"
#include "scaling/dynamics_model.hpp"

namespace tss::scaling {

// Held back from the torque [N m] and torque-rate [N m/s] limits. The slow part of what the
// loop adds to the model (friction, model error) is measured online instead: the commanded
// torque less the model's torque of the commanded motion, low-passed with the time constant
// `disturbance_time` [s], and seen through a play of +- `play` [N m] (the noise's share of that
// low-passed value; empty: `torque`), so that the noise does not move the bounds.
struct FeedbackReserve {
  Eigen::VectorXd torque, torque_rate;
  double disturbance_time = 0.003;
  Eigen::VectorXd play;
};

// The feedback's noise is an acceleration command per joint, of size `acceleration` [rad/s^2],
// which M(q) turns into torque: its torque share at q has the size
// sqrt(sum_j (M_ij(q) acceleration_j)^2) per joint i. The largest ratio of that size along the
// path (at kNoiseScalePoints + 1 points, M being smooth along it) to its size at `measured_at`,
// per joint, at least 1: a share measured at `measured_at` times it bounds the share anywhere on
// the path. One mass matrix a point.
constexpr int kNoiseScalePoints = 100;
Eigen::VectorXd noise_scale_along_path(const path::Path& path, DynamicsModel& model, const Eigen::VectorXd& acceleration,
                                       const Eigen::VectorXd& measured_at);

}  // namespace tss::scaling
