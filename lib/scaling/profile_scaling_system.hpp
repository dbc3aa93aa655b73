#pragma once
// The profile method of the Trajectory Scaling System (thesis Fig. 2.1; docs/tss.md): between
// the time law u_d(t) and the path f(u). Its bounds follow the commanded motion u, u', u'' (noise-free), never the
// estimates, so they do not pick up sensor noise.
//
// Once per path (and again when the limits change): the controller's model along the path
// (path_dynamics.hpp) and the speed profile (speed_profile.hpp): the largest u' from which the
// rest of the path can be braked to rest at the acceleration level.
// Every control period, at the filter's current (u, u', u''):
//   1. the joint limits in force, less the feedback reserve on torque and torque rate (the IDC's
//      feedback K_P e + K_D e' is not modelled: it takes its share of the limit), become the
//      intervals R, S, U of u', u'', u''' at that state (bounds_estimator.hpp, with the torque
//      from the table);
//   2. R+: the largest speed from which a jerk-limited brake stays under the speed profile and
//      the closing speed that keeps u behind u_d, held while the full S-, U- can still brake from
//      it (the filter keeps constant bounds exactly, moving ones poorly); S+ also at the speed
//      where a positive u'' would be back at zero (the speed still rises meanwhile);
//   3. one-step anticipation: the filter's step is tried on a copy; if the state it leads to lies
//      outside the intervals of that state, R+ and S are narrowed to them (never past the
//      current state) and the step is tried again, at most twice;
//   4. the ch.1 jerk filter steps u toward (u_d, u_d', u_d'') under those bounds.
// u = u_d whenever u_d is feasible; otherwise the best feasible approximation, and delays are
// recovered as fast as the bounds allow (thesis §2.1). R- = 0: u never goes back.
// After the limits change so that the current motion breaks them, the samples until the state
// is inside its intervals again are a declared recovery (BoundsStatus::recovering).
//
// Pure computation: the dynamics come through DynamicsModel, so no MuJoCo here.

#include <functional>
#include <memory>

#include "filter/jerk_filter.hpp"
#include "path/parameter_source.hpp"
#include "path/path.hpp"
#include "scaling/bounds_estimator.hpp"
#include "scaling/dynamics_model.hpp"
#include "scaling/joint_limits.hpp"
#include "scaling/limit_schedule.hpp"
#include "scaling/path_dynamics.hpp"
#include "scaling/scaling_settings.hpp"
#include "scaling/speed_profile.hpp"
#include "scaling/torque_model.hpp"

namespace tss::scaling {

// What the controller's feedback may add to the modelled torque, per joint: held back from the
// torque [N m] and torque-rate [N m/s] limits. The slow part of what the loop adds to the model
// (friction, model error) is measured online instead: the commanded torque less the model's
// torque of the commanded motion, low-passed with the time constant `disturbance_time` [s].
struct FeedbackReserve {
  Eigen::VectorXd torque, torque_rate;
  double disturbance_time = 0.01;
};

class ProfileScalingSystem final : public path::ParameterSource {
 public:
  // dynamics: the controller's own model; sample_time T [s]. Tabulates the model along the
  // path and computes the speed profile for the limits at t = 0.
  ProfileScalingSystem(std::shared_ptr<const path::Path> path, DynamicsModel& dynamics, LimitSchedule limits,
                          FeedbackReserve reserve, double sample_time, const ScalingSettings& settings);

  path::SourceOutput next(const path::SourceInput& input) override;

  const SpeedProfile& profile() const { return profile_; }

 private:
  // The limits less the reserve, and the profile for them.
  void adopt_limits(const JointLimits& limits);
  // effective_'s torque range: the limits in force less the reserve and the disturbance.
  void narrow_torque_limits();
  // Step 1 at a state: the estimator's intervals with the torque of the table.
  BoundsEstimate intervals_at(double u, double du, double ddu);
  // Steps 1-2 at the filter's current state.
  filter::Bounds bounds_now(const path::SourceInput& input, const filter::State& now);
  // The largest speed from which a jerk-limited brake with `share` of the current S-, U-
  // stays under the profile.
  double profile_speed_ahead(double u, double du, double ddu, const filter::Bounds& bounds, double share) const;
  // The closing-speed cap on R+ that keeps u behind u_d.
  double catch_up_speed(const path::SourceInput& input, double u, const filter::Bounds& bounds, double share) const;

  std::shared_ptr<const path::Path> path_;
  LimitSchedule limits_;
  FeedbackReserve reserve_;
  ScalingSettings settings_;
  PathDynamicsTable table_;
  SpeedProfile profile_;
  filter::JerkFilter filter_;
  BoundsEstimator estimator_;
  const JointLimits* limits_in_force_ = nullptr;
  JointLimits effective_;  // limits in force less the reserve
  path::PathPoint point_;
  PathTorque path_torque_;
  TorqueAlongPath torque_;
  BoundsStatus status_ = BoundsStatus::ok;  // of the last period, reported in next()
  bool recovering_ = false;
  double held_speed_ = 0;  // R+ handed to the filter, held between updates [u/s]
  static constexpr double kHoldMargin = 0.1;
  // The torque the loop commanded beyond the model of the commanded motion (friction, model
  // error, the slow part of the feedback), low-passed so that the noise is not followed [N m].
  Eigen::VectorXd disturbance_;
  filter::State last_state_;
};

}  // namespace tss::scaling
