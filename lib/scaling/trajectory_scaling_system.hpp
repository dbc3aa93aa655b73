#pragma once
// The Trajectory Scaling System (thesis Fig. 2.1, docs/architecture.md#one-control-period,
// docs/manipulator.md#trajectory-scaling-reactive-method): between the time law
// u_d(t) and the path f(u). Every control period it
//   1. evaluates the path at the filter's current u,
//   2. writes the controller's torque along the path (torque_model.hpp) at the estimated state,
//   3. turns the joint limits in force into bounds R±, S±, U± on u', u'', u''' (bounds_estimator),
//      lowering R+ further so that the velocity limits ahead, within the braking distance, hold,
//      and S+ to its value where u'' would be back at zero (look-ahead: the bounds are valid at
//      the current state only; along a curved path the velocity bound can fall, and S+ shrink
//      with the speed, faster than a jerk-limited u can follow), and R+ to a closing speed
//      u_d' + sqrt(s (u_d - u)) so that catching up never runs u ahead of u_d,
//   4. steps the ch.1 jerk filter on u toward (u_d, u_d', u_d'') under those bounds.
// u = u_d whenever u_d is feasible; otherwise the best feasible approximation, and delays are
// recovered as fast as the bounds allow (thesis §2.1), within the closing-speed cap that keeps
// u <= u_d (the ch.1 filter alone may overshoot a decelerating reference in minimum time).
// R- = 0: u never goes back.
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
#include "scaling/scaling_settings.hpp"
#include "scaling/torque_model.hpp"

namespace tss::scaling {

class TrajectoryScalingSystem final : public path::ParameterSource {
 public:
  // kp, kd: the IDC's gains (its feedback takes its share of the torque); sample_time T [s].
  TrajectoryScalingSystem(std::shared_ptr<const path::Path> path, std::unique_ptr<DynamicsModel> dynamics,
                          Eigen::VectorXd kp, Eigen::VectorXd kd, LimitSchedule limits, double sample_time,
                          const ScalingSettings& settings);

  path::SourceOutput next(const path::SourceInput& input) override;

 private:
  // Steps 1-3 of the header comment at the filter's current (u, du, ddu).
  filter::Bounds bounds_now(const path::SourceInput& input, double u, double du, double ddu);
  // The closing-speed cap on R+ that keeps u behind u_d.
  double catch_up_speed(const path::SourceInput& input, double u, const filter::Bounds& bounds) const;
  // R+ such that the bounds at the points ahead that braking from du would cross can be met.
  double look_ahead_speed(double u, double du, const JointLimits& limits);
  // torque_ahead_: the torque model at a point ahead on the path (into torque_ahead_).
  void torque_ahead(const PathPoint& point, double du);

  std::shared_ptr<const path::Path> path_;
  std::unique_ptr<DynamicsModel> dynamics_;
  Eigen::VectorXd kp_, kd_;
  LimitSchedule limits_;
  ScalingSettings settings_;
  filter::JerkFilter filter_;
  BoundsEstimator estimator_;
  TorqueAlongPathBuilder torque_builder_;
  PathPoint point_, ahead_;
  ControllerState controller_state_;
  TorqueAlongPath torque_, torque_later_, torque_ahead_;
  Eigen::MatrixXd mass_;
  Eigen::VectorXd gravity_, bias_, zero_;
  BoundsStatus last_status_ = BoundsStatus::ok;  // of the last estimate, reported in next()
};

}  // namespace tss::scaling
