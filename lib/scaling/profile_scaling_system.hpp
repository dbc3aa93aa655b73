#pragma once
// The profile method of the Trajectory Scaling System (thesis Fig. 2.1; docs/tss.md): between
// the time law u_d(t) and the path f(u). Its bounds follow the commanded motion u, u', u''
// (noise-free), never the estimates, so they do not pick up sensor noise; the path's speed limits
// reach the filter through its reference, not through moving bounds (the ch.1 filter keeps
// constant bounds exactly and follows a bound that moves every sample poorly).
//
// Once per path (and again when the limits change): the controller's model along the path
// (path_dynamics.hpp), the speed profile (speed_profile.hpp: the largest u' from which the rest of
// the path can be braked to rest at the acceleration level) and, on its nodes, a target speed: the
// largest speed from which a jerk-limited brake stays under the profile.
// Every control period, at the filter's current (u, u', u''):
//   1. the joint limits in force, less the feedback reserve and the measured disturbance on the
//      torque (the IDC's feedback on the noise is not modelled: it takes its share of the limit;
//      its answers to the joints' friction and to the plant's lag are, feedback_response.hpp; the
//      disturbance moves them only beyond a play of +- the reserve, so the noise does not), become the
//      intervals R, S, U of u', u'', u''' at that state (bounds_estimator.hpp, torque from the
//      table); R+ is the joint velocity limit, S+ is also taken where a positive u'' would be back
//      at zero (the speed still rises meanwhile);
//   2. three references are tried on copies of the filter: u_d, a speed reference (a ramp at the
//      target speed placed so that the filter's fastest change of speed lands on it) and rest at
//      u_f; the one asking for the smallest jerk is taken;
//   3. anticipation: if the state that step leads to lies outside the intervals of that state
//      (with the disturbance as it will be then, and the feedback on that step's lag), R+ and S
//      are narrowed to them and step 2 is made again (docs/tss.md#anticipation).
// u = u_d whenever u_d is feasible; otherwise u follows the target speed, and delays are
// recovered as fast as the bounds allow (thesis §2.1). R- = 0: u never goes back. The bounds
// reported with a sample are the intervals at its own state, which (2.11) is about.
// After the limits change so that the current motion breaks them, the samples until the state
// is inside its intervals again are a declared recovery (BoundsStatus::recovering); so are those
// where the measured disturbance moved the intervals past the state (BoundsStatus::disturbed).
//
// Pure computation: the dynamics come through DynamicsModel, so no MuJoCo here.

#include <cstdint>
#include <functional>
#include <limits>
#include <utility>
#include <vector>
#include <memory>

#include "filter/jerk_filter.hpp"
#include "path/parameter_source.hpp"
#include "path/path.hpp"
#include "scaling/bounds_estimator.hpp"
#include "scaling/dynamics_model.hpp"
#include "scaling/feedback_reserve.hpp"
#include "scaling/feedback_response.hpp"
#include "scaling/joint_limits.hpp"
#include "scaling/limit_schedule.hpp"
#include "scaling/path_dynamics.hpp"
#include "scaling/scaling_settings.hpp"
#include "scaling/sliding_extremes.hpp"
#include "scaling/speed_profile.hpp"
#include "scaling/torque_model.hpp"

namespace tss::scaling {

class ProfileScalingSystem final : public path::ParameterSource {
 public:
  // dynamics: the controller's own model; sample_time T [s]. Tabulates the model along the
  // path and computes the speed profile for the limits at t = 0.
  ProfileScalingSystem(std::shared_ptr<const path::Path> path, DynamicsModel& dynamics, LimitSchedule limits,
                       FeedbackReserve reserve, double sample_time, const ScalingSettings& settings);
  // The same with the table made already (on path, from dynamics' model, with
  // settings.profile_intervals), e.g. on more threads than this one.
  ProfileScalingSystem(std::shared_ptr<const path::Path> path, PathDynamicsTable table, const DynamicsModel& dynamics,
                       LimitSchedule limits, FeedbackReserve reserve, double sample_time,
                       const ScalingSettings& settings);
  // limits_in_force_ points into limits_: a copy or a move would leave it behind.
  ProfileScalingSystem(const ProfileScalingSystem&) = delete;
  ProfileScalingSystem& operator=(const ProfileScalingSystem&) = delete;

  path::SourceOutput next(const path::SourceInput& input) override;

  // The speed profile made last (docs/tss.md#speed-profile).
  const SpeedProfile& speed_profile() const { return profile_; }

 private:
  // Before the loop (the constructor) the profile may be made on two threads; in a period, on
  // this one alone.
  enum class Planning { in_period, before_loop };
  // The limits less the reserve, and the profile for them.
  void adopt_limits(const JointLimits& limits, Planning planning = Planning::in_period);
  // The speed profile and the target speeds for effective_ (and the disturbance in it now).
  void plan(Planning planning = Planning::in_period);
  // narrowed's torque range: the limits in force less held_back on each side, shifted by the
  // given disturbance.
  // Whether the state would lie inside its intervals with a disturbance measured within the time
  // the jerk bound needs to bring it there (BoundsStatus::disturbed).
  bool inside_before_disturbance(const filter::State& now);
  // (low toward torque_min, high toward torque_max.)
  void narrow_torque_limits(const Eigen::VectorXd& low, const Eigen::VectorXd& high, const Eigen::VectorXd& held_back,
                            JointLimits& narrowed) const;
  // The path and the table at one u, kept with that u: an evaluation at the same u, bit for
  // bit, is read back instead of made again (docs/tss.md#online).
  struct PathSample {
    explicit PathSample(Eigen::Index dof) : point(dof), torque(dof) {}
    double u = std::numeric_limits<double>::quiet_NaN();  // NaN: holds none
    path::PathPoint point;
    PathTorque torque;
  };
  // Makes `into` hold the evaluations at u: swapped in from the sample that holds them, or made.
  void sample_at(double u, PathSample& into);
  // The same at node i, the path read from the table.
  void sample_node(int i, PathSample& into);
  // What the feedback adds to a torque: along the path ahead (steady), the joint friction as it
  // is at the joint velocity and no lag; or the friction as the feedback supplies it
  // (loop_friction_) at the current state, the next one (with the plant's lag, lag_feedback_), or
  // anywhere within the next release_periods_ (where u'' > 0 would be back at zero).
  enum class FeedbackAt { steady, now, next, release };
  // The table's torque at a state in the estimator's form, into torque_, with `into` made to
  // hold u (sample_at).
  void torque_at(double u, double du, double ddu, PathSample& into, FeedbackAt feedback);
  // Step 1 at a state: the estimator's intervals with the torque of the table, for the given
  // limits; with kBoundsOnly, R+ is the velocity bound (the high-speed cap is not computed).
  BoundsEstimate intervals_at(double u, double du, double ddu, const JointLimits& limits,
                              BoundsEstimator::SpeedCap cap, PathSample& into,
                              FeedbackAt feedback = FeedbackAt::steady);
  static constexpr BoundsEstimator::SpeedCap kBoundsOnly = BoundsEstimator::SpeedCap::skip;
  // The profile's ceiling at u [u/s]: the speed that the estimator's high-speed cap anchored at
  // that speed admits. The cap models the damping and the joint friction as they are at the speed
  // it is anchored at; anchored at rest, it left them out (iiwa7-torque4x: 5.64 u/s where the cap
  // at the speed reached is 4.64). The largest v with cap(v) >= v, within kCeilingPrecision, by
  // secants from `guess` (the ceiling made there before, or the neighbouring node's).
  double ceiling_at(double u, double guess);
  static constexpr int kCeilingSteps = 12;
  static constexpr double kCeilingPrecision = 1e-4;
  // The estimator's high-speed cap alone at (u, u') [u/s].
  double speed_cap_at(double u, double du, const JointLimits& limits);
  // The intervals of u', u'', u''' at a state, which (2.11) asks it to lie in: intervals_at with
  // R+ the velocity bound (the high-speed cap is in the profile).
  BoundsEstimate bounds_at(const filter::State& state, const JointLimits& limits, BoundsEstimator::SpeedCap cap,
                           PathSample& into, FeedbackAt feedback);
  // The measured torque disturbance of the last period (the commanded torque less the model's),
  // the torque limits it narrows (effective_, anticipated_), and the profile made again where it
  // has moved (docs/tss.md#feedback-reserve).
  void follow_disturbance(const path::SourceInput& input);
  // Arrival on u_f and no step back: replaces the chosen step (chosen_filter, sample) where it
  // lands all but at rest on u_f, or would take u back (docs/tss.md#online).
  void arrive_or_hold(const path::ParameterState& desired, const filter::State& now, const filter::Bounds& bounds,
                      filter::JerkFilter& chosen_filter, filter::Sample& sample) const;
  // Step 1 at the filter's current state: bounds_at (kept in at_state_), with S+ also where u''
  // would be back at zero; and the target speed there.
  filter::Bounds bounds_now(const filter::State& now);
  // The target of the speed reference on node i, made on first use for planned_: u'^2 [u^2/s^2],
  // and u'' along it [u/s^2].
  double target_x_at(std::size_t i);
  // The largest speed at node i from which a brake with the deceleration D [u/s^2] reached at
  // the jerk J [u/s^3] stays under the profile; at most v [u/s].
  double braked_speed(std::size_t i, double v, double D, double J) const;
  static constexpr int kNewtonSteps = 20;           // on the brake's ramp, at most
  static constexpr double kNewtonPrecision = 1e-9;  // of the time on the ramp
  double target_ddu_at(std::size_t i);
  // The target interpolated at u: (speed, acceleration).
  std::pair<double, double> target_at(double u);
  // The reference that makes the filter change its speed to target_speed_.
  filter::Reference speed_reference(const filter::State& now, const filter::Bounds& bounds);

  std::shared_ptr<const path::Path> path_;
  LimitSchedule limits_;
  FeedbackReserve reserve_;  // its play never empty
  ScalingSettings settings_;
  PathDynamicsTable table_;
  SpeedProfile profile_;
  filter::JerkFilter filter_;
  BoundsEstimator estimator_;
  const JointLimits* limits_in_force_ = nullptr;
  JointLimits effective_;  // limits in force less the reserve
  std::uint64_t effective_version_ = 0;  // counts the changes of effective_, bit for bit
  JointLimits planned_;    // effective_ when the profile was made
  JointLimits anticipated_;  // effective_ as it will be a period on, with next_disturbance_
  JointLimits last_anticipated_;  // anticipated_ of the period before
  JointLimits last_effective_;     // effective_ of the period before
  // At the current state (read again by the next period's disturbance update), at the state the
  // anticipation checked last (the next period's state when that step is taken), and elsewhere.
  PathSample state_sample_, next_state_sample_, elsewhere_sample_;
  TorqueAlongPath torque_;
  // The joint friction as the commanded torque carries it where the feedback supplies it
  // (inactive where the controller compensates it or the joints have none), and the friction at
  // the current state's joint velocities, held over the coming period [N m].
  FeedbackResponse loop_friction_;
  Eigen::VectorXd held_friction_;
  // The feedback on the plant's lag (docs/tss.md#the-plants-lag): the plant holds a sample's
  // torque over the period while u'' moves on, so the feedback answers a force a Delta u'' / 2
  // over it (a at the period's start, lag_a_) [N m]: held_lag_ over the coming period, next_lag_
  // over the step the anticipation checks.
  FeedbackResponse lag_feedback_;
  Eigen::VectorXd held_lag_, next_lag_, lag_a_;
  static constexpr double kFrictionHorizon = 0.05;  // the longest release looked through [s]
  int release_periods_ = 0;
  BoundsStatus status_ = BoundsStatus::ok;  // of the last period, reported in next()
  bool recovering_ = false;
  bool disturbed_ = false;  // BoundsStatus::disturbed, until the state is inside again
  // held_disturbance_ of the last periods, newest at history_next_ - 1, over kFollowTimeMax [N m];
  // lookback_: effective_ narrowed by one of them instead.
  std::vector<Eigen::VectorXd> disturbance_history_;
  std::size_t history_next_ = 0, history_count_ = 0;
  JointLimits lookback_;
  static constexpr double kFollowTimeMax = 0.03;  // [s]
  std::size_t follow_periods_max_ = 1;
  // The disturbance each torque limit is narrowed with: toward it the held one, away from it the
  // least over the last kTrustTime [N m] (the low() and high() of held_disturbance_ over the last
  // trust_periods_ periods); for the anticipation, with next_disturbance_ too.
  static constexpr double kTrustTime = 0.06;  // [s]
  std::size_t trust_periods_ = 1;
  SlidingExtremes trusted_window_;
  Eigen::VectorXd anticipated_low_, anticipated_high_;
  double target_speed_ = 0;    // of the speed reference [u/s]
  double target_ddu_now_ = 0;  // its acceleration along the path at the current u [u/s^2]
  double target_dddu_now_ = 0;  // and its jerk there [u/s^3]
  // The u'' whose rise the target allows for: an envelope of the state's [u/s^2].
  double rise_acceleration_ = 0;
  static constexpr double kRiseFall = 0.5;
  // The speed reference's target on the nodes, u'^2 [u^2/s^2]; kNotMade until made.
  std::vector<double> target_x_;
  static constexpr double kNotMade = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> ceiling_;  // the profile's speed ceiling on the nodes [u/s]
  // Share of the current S-, U- that the brake in the target speed assumes.
  static constexpr double kBrakeShare = 0.8;
  // Share of the node's S-, U- that the node targets' brake assumes (target_x_at).
  static constexpr double kTargetShare = 0.64;
  // Share of S- (at rest at u_f, or where a brake onto u_d ends) that those brakes are planned with.
  static constexpr double kBrakeEndShare = 0.9;
  // S- at rest at u_f, a function of effective_ alone: made for effective_version_ rest_version_
  // (0: not made).
  double rest_ddu_min_ = 0;
  std::uint64_t rest_version_ = 0;
  // Estimates of where a brake onto u_d ends, each with the S- the one before found there.
  static constexpr int kBrakeEndPasses = 3;
  // Times step 2 is made again with narrowed bounds (step 3).
  static constexpr int kAnticipationSteps = 4;
  // Times a step on u_d that would pass it is aimed behind and made again (step 2).
  static constexpr int kAimSteps = 4;
  // When [s, from now] and where [u] u_d stops if it keeps decelerating (its cubic now, a
  // positive jerk left out: short of it); infinity and u_f where it does not decelerate.
  struct DesiredStop {
    double time, u;
  };
  DesiredStop desired_stop(const path::ParameterState& desired) const;
  // How far the filter `stepped` (one period on, following u_d `aim` behind within `bounds`)
  // runs past u_d (> 0) until it has landed (kAimHorizon to kAimHorizonMax periods), at most.
  double pass_of_desired(const filter::JerkFilter& stepped, const path::ParameterState& desired, double aim,
                         const filter::Bounds& bounds) const;
  static constexpr int kAimHorizon = 8;
  static constexpr int kAimHorizonMax = 50;
  // Share of S-, U- the look-ahead brakes with: the periods it stands for narrow them further
  // (the anticipation, the brake's end). With all of them, u ran 2.7e-4 ahead of u_d on
  // puma560-recovery.
  static constexpr double kAimBrakeShare = 0.8;
  static constexpr double kAimTolerance = 1e-11;  // of u_f: a pass below it is rounding
  static constexpr double kAimGap = 1e-9;  // of u_f: u behind u_d by more is catching up
  static constexpr double kArrivalGap = 1e-8;  // of u_f: a step landing closer to it lands on it
  // The speed the arrival takes for rest, kAimGap of u_f a period [u/s].
  double rest_speed() const { return kAimGap * path_->length() / filter_.sample_time(); }
  // Narrowed this share of a bound (at least 1) inside it, for what the anticipation does not
  // predict exactly: the next state's own move with the narrowed jerk, the disturbance's curvature.
  static constexpr double kAnticipationMargin = 1e-9;
  filter::Bounds at_state_;  // bounds_at the current state, reported with the sample
  // The speed reference's band: this share of the target speed, ten times it of S's half-width,
  // and in u'' at least kBandJerkTimes kBandSteerTime times the target's jerk.
  static constexpr double kBand = 0.002;
  static constexpr double kBandJerkTimes = 4;
  static constexpr double kBandFloorSpeed = 1.0;  // [u/s]: below it, the band is kBand of it
  // Within it, the time constant of the jerk that steers the state [s], and the share of U+ below
  // which that jerk is 0.
  static constexpr double kBandSteerTime = 0.01;
  static constexpr double kBandDeadJerk = 0.001;
  // Points ahead at which the high-speed cap with the measured disturbance is checked.
  static constexpr int kAheadPoints = 4;
  // The torque the loop commanded beyond the model of the commanded motion (friction, model
  // error, the slow part of the feedback), low-passed so that the noise is not followed [N m].
  Eigen::VectorXd disturbance_;
  // What narrows the torque limits: disturbance_ seen through a play of +- the reserve's play
  // (moved only by what the low-passed noise does not explain) [N m].
  Eigen::VectorXd held_disturbance_;
  Eigen::VectorXd planned_disturbance_;  // held_disturbance_ when the profile was made
  // held_disturbance_ a period on, if it moves as over the last period [N m].
  Eigen::VectorXd one_step_disturbance_;
  // The disturbance the next sample's torque carries: one_step_disturbance_ and the low-pass's
  // lag (disturbance_time, lag_periods_ periods) along the trend of held_disturbance_ per period,
  // smoothed over kTrendTime [N m].
  Eigen::VectorXd next_disturbance_, disturbance_trend_;
  static constexpr double kTrendTime = 0.04;  // [s]
  double trend_gain_ = 0, lag_periods_ = 0;
  // The largest recent miss of one_step_disturbance_, decaying with time constant kSurpriseTime [N m],
  // and what anticipated_ holds back: the reserve and it.
  Eigen::VectorXd surprise_, anticipated_held_back_;
  static constexpr double kSurpriseTime = 0.05;  // [s]
  double surprise_decay_ = 0;
  static constexpr double kReplanShare = 0.02;
  static constexpr double kReplanInterval = 0.05;  // [s]
  double last_plan_time_ = 0;  // [s]
  filter::State last_state_;  // the state the last period sent
  double aimed_behind_ = 0;  // the aim of the period before, from which the next one starts [u]
};

}  // namespace tss::scaling
