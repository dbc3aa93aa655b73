#include "scaling/trajectory_scaling_system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tss::scaling {

TrajectoryScalingSystem::TrajectoryScalingSystem(std::shared_ptr<const path::Path> path,
                                                 std::unique_ptr<DynamicsModel> dynamics, Eigen::VectorXd kp,
                                                 Eigen::VectorXd kd, LimitSchedule limits, double sample_time,
                                                 const ScalingSettings& settings)
    : path_(std::move(path)),
      dynamics_(std::move(dynamics)),
      kp_(std::move(kp)),
      kd_(std::move(kd)),
      limits_(std::move(limits)),
      settings_(settings),
      filter_(sample_time, filter::State{0, 0, 0}),
      estimator_(path_->dof(), settings.bounds),
      torque_builder_(path_->dof()),
      point_(path_->dof()),
      ahead_(path_->dof()) {
  const Eigen::Index n = path_->dof();
  if (dynamics_->dof() != n || kp_.size() != n || kd_.size() != n) {
    throw std::invalid_argument("TrajectoryScalingSystem: path, dynamics and gains disagree on the joint count");
  }
  if (settings.look_ahead_points < 1) throw std::invalid_argument("TrajectoryScalingSystem: look_ahead_points < 1");
  controller_state_.resize(n);
  torque_.resize(n);
  torque_later_.resize(n);
  torque_ahead_.resize(n);
  mass_ = Eigen::MatrixXd::Zero(n, n);
  gravity_ = Eigen::VectorXd::Zero(n);
  bias_ = Eigen::VectorXd::Zero(n);
  zero_ = Eigen::VectorXd::Zero(n);
}

void TrajectoryScalingSystem::torque_ahead(const PathPoint& point, double du) {
  // On the path at rest in u'' and without feedback: tau = M f' u'' + M f'' v^2 + C(q, f') f' v^2
  // + g, so a = M f', b0 = g, b2 = M f'' + (h(q, f') - g). The rate terms stay those of now.
  dynamics_->mass_matrix(point.f, mass_);
  dynamics_->bias(point.f, zero_, gravity_);
  dynamics_->bias(point.f, point.df, bias_);
  torque_ahead_ = torque_;
  torque_ahead_.a.noalias() = mass_ * point.df;
  torque_ahead_.b0 = gravity_;
  torque_ahead_.b2.noalias() = mass_ * point.ddf;
  torque_ahead_.b2 += bias_ - gravity_;
  torque_ahead_.b = torque_ahead_.b0 + torque_ahead_.b2 * (du * du);
}

double TrajectoryScalingSystem::look_ahead_speed(double u, double du, const JointLimits& limits) {
  // Braking at the deceleration the speed cap keeps admissible, s, with margin for the
  // jerk-limited onset: from a point at distance d whose speed bound is v, the speed now may
  // be sqrt(v^2 + s d / 2) (a quarter of the deceleration: the cap keeps s admissible only at
  // or below the capped speed). Look as far as braking from du takes.
  const double s = settings_.bounds.braking_deceleration;
  const double reach = du * du / s + du * s / settings_.bounds.jerk_reserve;
  double speed = std::numeric_limits<double>::infinity();
  for (int j = 1; j <= settings_.look_ahead_points; ++j) {
    const double distance = std::min(path_->length() - u, reach * j / settings_.look_ahead_points);
    path_->evaluate(u + distance, ahead_);
    // R+ there at the current speed: velocity limits and the high-speed cap with the torque
    // model of that point.
    torque_ahead(ahead_, du);
    const double bound = estimator_.estimate(ahead_, du, 0.0, torque_ahead_, limits).bounds.dx_max;
    speed = std::min(speed, std::sqrt(bound * bound + s * distance / 2));
    if (u + distance >= path_->length()) break;
  }
  return speed;
}

double TrajectoryScalingSystem::catch_up_speed(const path::SourceInput& input, double u,
                                              const filter::Bounds& bounds) const {
  // u must never run ahead of u_d (nor past the end of the path): close the gap u_d - u no
  // faster than a relative speed dv that a jerk-limited stop (deceleration and jerk: half of
  // s and w, or of the current S- and U- if smaller; halved as margin since the bounds tighten
  // with speed) takes away within the gap: dv^2 / (2 a) + dv a / (2 j) = gap.
  const double gap = std::max(0.0, input.desired.u - u);
  const double a = std::min(settings_.bounds.braking_deceleration, -bounds.ddx_min) / 2;
  const double j = std::min(settings_.bounds.jerk_reserve, -bounds.dddx_min) / 2;
  const double closing = a * (-a / (2 * j) + std::sqrt(a * a / (4 * j * j) + 2 * gap / a));
  // While u = u_d and u_d accelerates, the cap must stay clear of the speed u_d is heading for
  // (the filter's viability brakes a positive u'' before any speed bound).
  const double ddu_d = std::max(0.0, input.desired.ddu);
  const double heading = ddu_d * ddu_d / (2 * -bounds.dddx_min) + ddu_d * filter_.sample_time();
  return std::max(0.0, input.desired.du) + heading + closing;
}

filter::Bounds TrajectoryScalingSystem::bounds_now(const path::SourceInput& input, double u, double du,
                                                   double ddu) {
  path_->evaluate(u, point_);
  // The IDC's feedback at this sample and its rate, with the desired motion of the current u.
  ControllerState& c = controller_state_;
  c.q = input.q_est;
  c.dq = input.dq_est;
  c.ddq = input.ddq_est;
  c.feedback = kd_.cwiseProduct(point_.df * du - input.dq_est) + kp_.cwiseProduct(point_.f - input.q_est);
  c.feedback_rate = kd_.cwiseProduct(point_.ddf * (du * du) + point_.df * ddu - input.ddq_est) +
                    kp_.cwiseProduct(point_.df * du - input.dq_est);
  torque_builder_.build(point_, du, ddu, c, *dynamics_, torque_);

  const JointLimits& limits = limits_.at(input.t);
  const BoundsEstimate estimate = estimator_.estimate(point_, du, ddu, torque_, limits);
  last_status_ = estimate.status;
  filter::Bounds bounds = estimate.bounds;
  if (ddu > 0) {
    // S+ shrinks as the speed grows, and u'' can only come down at the jerk bound: take S+
    // also at the point and speed where u'' would be back at zero, so it is not overshot.
    const double release = ddu / -bounds.dddx_min;
    const double du_later = du + ddu * release / 2;
    path_->evaluate(std::min(path_->length(), u + (du + du_later) / 2 * release), ahead_);
    torque_later_ = torque_;
    torque_later_.b = torque_.b0 + torque_.b2 * (du_later * du_later);
    const BoundsEstimate later = estimator_.estimate(ahead_, du_later, 0.0, torque_later_, limits);
    bounds.ddx_max = std::max(0.0, std::min(bounds.ddx_max, later.bounds.ddx_max));
  }
  // The speed still rises while a positive u'' is brought back to zero at the jerk bound.
  const double rise = ddu > 0 ? ddu * ddu / (2 * -bounds.dddx_min) : 0.0;
  const double ahead = look_ahead_speed(u, du + rise, limits) - rise;
  bounds.dx_max = std::max(0.0, std::min({bounds.dx_max, ahead, catch_up_speed(input, u, bounds)}));
  return bounds;
}

path::SourceOutput TrajectoryScalingSystem::next(const path::SourceInput& input) {
  const filter::State& now = filter_.state();
  const filter::Bounds bounds =
      bounds_now(input, std::clamp(now.x, 0.0, path_->length()), std::max(now.dx, 0.0), now.ddx);
  const filter::Reference reference{input.desired.u, input.desired.du, input.desired.ddu};
  const filter::Sample sample = filter_.step(reference, bounds);
  return {{sample.state.x, sample.state.dx, sample.state.ddx, sample.jerk}, parameter_bounds(bounds),
          static_cast<unsigned>(last_status_)};
}

}  // namespace tss::scaling
