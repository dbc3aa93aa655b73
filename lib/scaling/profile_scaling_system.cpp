#include "scaling/profile_scaling_system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tss::scaling {

namespace {

bool inside(const filter::State& s, const filter::Bounds& b) {
  return s.dx >= b.dx_min && s.dx <= b.dx_max && s.ddx >= b.ddx_min && s.ddx <= b.ddx_max;
}

}  // namespace

ProfileScalingSystem::ProfileScalingSystem(std::shared_ptr<const path::Path> path, DynamicsModel& dynamics,
                                                 LimitSchedule limits, FeedbackReserve reserve, double sample_time,
                                                 const ScalingSettings& settings)
    : path_(std::move(path)),
      limits_(std::move(limits)),
      reserve_(std::move(reserve)),
      settings_(settings),
      table_(*path_, dynamics, settings.profile_intervals),
      filter_(sample_time, filter::State{0, 0, 0}),
      estimator_(path_->dof(), settings.bounds),
      point_(path_->dof()),
      path_torque_(path_->dof()) {
  const Eigen::Index n = path_->dof();
  if (reserve_.torque.size() != n || reserve_.torque_rate.size() != n || (reserve_.torque.array() < 0).any() ||
      (reserve_.torque_rate.array() < 0).any()) {
    throw std::invalid_argument("ProfileScalingSystem: the reserve needs one entry >= 0 per joint");
  }
  if (settings.look_ahead_points < 1) throw std::invalid_argument("ProfileScalingSystem: look_ahead_points < 1");
  torque_.resize(n);
  disturbance_.setZero(n);
  adopt_limits(limits_(0.0));
}

void ProfileScalingSystem::narrow_torque_limits() {
  // The reserve and the measured disturbance narrow the torque range, never past its middle.
  const JointLimits& limits = *limits_in_force_;
  for (Eigen::Index i = 0; i < limits.torque_min.size(); ++i) {
    const double mid = 0.5 * (limits.torque_min[i] + limits.torque_max[i]) - disturbance_[i];
    effective_.torque_min[i] = std::min(mid, limits.torque_min[i] + reserve_.torque[i] - disturbance_[i]);
    effective_.torque_max[i] = std::max(mid, limits.torque_max[i] - reserve_.torque[i] - disturbance_[i]);
  }
}

void ProfileScalingSystem::adopt_limits(const JointLimits& limits) {
  limits_in_force_ = &limits;
  effective_ = limits;
  narrow_torque_limits();
  for (Eigen::Index i = 0; i < limits.torque_min.size(); ++i) {
    const double rate = std::min(-limits.torque_rate_min[i], limits.torque_rate_max[i]);
    const double rate_reserve = std::min(reserve_.torque_rate[i], 0.9 * rate);
    effective_.torque_rate_min[i] = limits.torque_rate_min[i] + rate_reserve;
    effective_.torque_rate_max[i] = limits.torque_rate_max[i] - rate_reserve;
  }
  // The estimator's high-speed cap (bounds_estimator.hpp (a)) at rest on every node: where the
  // jerk and torque-rate limits leave no room at speed, the profile stays below it.
  std::vector<double> ceiling(static_cast<std::size_t>(table_.intervals()) + 1);
  for (int i = 0; i <= table_.intervals(); ++i) {
    ceiling[static_cast<std::size_t>(i)] = intervals_at(table_.node(i), 0.0, 0.0).speed_cap;
  }
  const BoundsOptions& b = settings_.bounds;
  profile_.compute(*path_, table_, effective_, ceiling, {settings_.profile_margin, b.max_speed, b.max_acceleration});
}

BoundsEstimate ProfileScalingSystem::intervals_at(double u, double du, double ddu) {
  path_->evaluate(u, point_);
  table_.evaluate(u, path_torque_);
  // The table's torque in the estimator's form (torque_model.hpp): tau = a u'' + b,
  // tau' = a u''' + b_rate, and the speed model anchored on this state.
  const PathTorque& p = path_torque_;
  TorqueAlongPath& t = torque_;
  t.a = p.a;
  t.b2 = p.b;
  t.b = (p.b * du + p.d) * du + p.c;
  t.b0 = t.b - p.b * (du * du);
  t.b_rate = (p.da + 2 * p.b) * (du * ddu) + ((p.db * du + p.dd) * du + p.dc) * du + p.d * ddu;
  t.r3 = p.db;
  t.r1 = p.dc;
  t.r1_ddu = p.da + 2 * p.b;
  t.r0 = t.b_rate - t.r3 * (du * du * du) - (t.r1 + t.r1_ddu * ddu) * du;
  return estimator_.estimate(point_, du, ddu, torque_, effective_);
}

double ProfileScalingSystem::profile_speed_ahead(double u, double du, double ddu, const filter::Bounds& bounds,
                                                   double share) const {
  // The largest speed now from which the filter's jerk-limited brake stays under the profile:
  // u'' swings from its value down to S- at U- over t1, then holds S-. At a time tau into the
  // brake the speed has fallen by lost(tau) and the path advanced by at most du tau, so
  //   R+ = min over tau of profile(u + du tau) + lost(tau),
  // sampled at look_ahead_points times up to the stop.
  // The brake uses `share` of the current S- and U-.
  const double jerk = -bounds.dddx_min * share, decel = -bounds.ddx_min * share;
  const double t1 = (std::max(ddu, -decel) + decel) / jerk;
  const auto lost = [&](double tau) {
    const double ramp = std::min(tau, t1);
    return -ddu * ramp + jerk * ramp * ramp / 2 + decel * std::max(0.0, tau - t1);
  };
  // The stop: lost(t_stop) = du (past t1 the loss grows linearly).
  double t_stop = t1;
  if (lost(t1) >= du) {
    // within the ramp: jerk tau^2 / 2 - ddu tau = du
    t_stop = (ddu + std::sqrt(ddu * ddu + 2 * jerk * du)) / jerk;
  } else {
    t_stop = t1 + (du - lost(t1)) / decel;
  }
  // Over each piece [tau_{j-1}, tau_j] the loss is at least lost(tau_{j-1}) and the profile at
  // least its minimum over the distance covered: a lower bound that misses no dip of the profile.
  double speed = profile_.max_speed(u);
  const int points = settings_.look_ahead_points;
  double before = 0;
  for (int j = 1; j <= points; ++j) {
    const double tau = t_stop * j / points;
    speed = std::min(speed, profile_.min_speed(u + du * before, u + du * tau) + lost(before));
    before = tau;
  }
  return speed;
}

double ProfileScalingSystem::catch_up_speed(const path::SourceInput& input, double u, const filter::Bounds& bounds,
                                              double share) const {
  // u must never run ahead of u_d (nor past the end of the path): close the gap u_d - u no
  // faster than a relative speed dv that a jerk-limited stop (deceleration a and jerk j:
  // `share` of the current S- and U-) takes away within the gap. Such a stop covers
  // dv sqrt(dv / j) when dv <= a^2 / j (the deceleration never reaches a) and
  // dv^2 / (2 a) + dv a / (2 j) otherwise; the first keeps the approach finite (dv ~ gap^(2/3)).
  const double gap = std::max(0.0, input.desired.u - u);
  const double a = -bounds.ddx_min * share, j = -bounds.dddx_min * share;
  const double closing = gap <= a * a * a / (j * j) ? std::cbrt(j * gap * gap)
                                                    : a * (-a / (2 * j) + std::sqrt(a * a / (4 * j * j) + 2 * gap / a));
  // While u = u_d and u_d accelerates, the cap must stay clear of the speed u_d is heading for
  // (the filter's viability brakes a positive u'' before any speed bound).
  const double ddu_d = std::max(0.0, input.desired.ddu);
  const double heading = ddu_d * ddu_d / (2 * -bounds.dddx_min) + ddu_d * filter_.sample_time();
  return std::max(0.0, input.desired.du) + heading + closing;
}

filter::Bounds ProfileScalingSystem::bounds_now(const path::SourceInput& input, const filter::State& now) {
  const double u = std::clamp(now.x, 0.0, path_->length()), du = std::max(now.dx, 0.0), ddu = now.ddx;
  const BoundsEstimate estimate = intervals_at(u, du, ddu);
  status_ = estimate.status;
  filter::Bounds bounds = estimate.bounds;
  bounds.dx_max = estimate.velocity_bound;  // the high-speed cap is in the profile
  if (ddu > 0) {
    // S+ shrinks as the speed grows, and u'' can only come down at the jerk bound: take S+
    // also at the point and speed where u'' would be back at zero, so it is not overshot.
    const double release = ddu / -bounds.dddx_min;
    const double du_later = du + ddu * release / 2;
    const double u_later = std::min(path_->length(), u + (du + du_later) / 2 * release);
    const BoundsEstimate later = intervals_at(u_later, du_later, 0.0);
    bounds.ddx_max = std::max(0.0, std::min(bounds.ddx_max, later.bounds.ddx_max));
  }
  // R+ is held while it stays within what the full S- and U- can brake from (the filter keeps
  // constant bounds exactly and rides moving ones poorly); it is set anew to what half of them
  // can brake from when it must come down, or when that is more than hold_margin above it.
  const double upper = std::min({estimate.velocity_bound, profile_speed_ahead(u, du, ddu, bounds, 1.0),
                                 catch_up_speed(input, u, bounds, 1.0)});
  const double target = std::min({estimate.velocity_bound, profile_speed_ahead(u, du, ddu, bounds, 0.5),
                                  catch_up_speed(input, u, bounds, 0.5)});
  if (held_speed_ > upper || target > held_speed_ * (1 + kHoldMargin)) held_speed_ = target;
  bounds.dx_max = std::max(0.0, held_speed_);
  return bounds;
}

path::SourceOutput ProfileScalingSystem::next(const path::SourceInput& input) {
  const JointLimits& limits = limits_(input.t);
  if (&limits != limits_in_force_) {
    adopt_limits(limits);
    recovering_ = true;
  }
  const filter::State now = filter_.state();
  if (input.t > 0) {
    // What the loop commanded over the last period beyond the model of the motion asked.
    table_.evaluate(std::clamp(last_state_.x, 0.0, path_->length()), path_torque_);
    const double alpha = std::min(1.0, filter_.sample_time() / reserve_.disturbance_time);
    for (Eigen::Index i = 0; i < disturbance_.size(); ++i) {
      const double model = path_torque_.torque(i, std::max(last_state_.dx, 0.0), last_state_.ddx);
      disturbance_[i] += alpha * (input.previous_torque[i] - model - disturbance_[i]);
    }
    narrow_torque_limits();
  }
  last_state_ = now;
  filter::Bounds bounds = bounds_now(input, now);
  const BoundsStatus status = status_;
  recovering_ = recovering_ && !inside(now, bounds);
  const filter::Reference reference{input.desired.u, input.desired.du, input.desired.ddu};

  // Step 3: anticipation. Narrowing never passes the current state, so it stays inside.
  for (int attempt = 0; attempt < 2 && !recovering_; ++attempt) {
    filter::JerkFilter trial = filter_;
    trial.step(reference, bounds);
    const filter::State& then = trial.state();
    const filter::Bounds there =
        intervals_at(std::clamp(then.x, 0.0, path_->length()), std::max(then.dx, 0.0), then.ddx).bounds;
    if (inside(then, there)) break;
    bounds.dx_max = std::max(now.dx, std::min(bounds.dx_max, there.dx_max));
    bounds.ddx_max = std::max(now.ddx, std::min(bounds.ddx_max, there.ddx_max));
    bounds.ddx_min = std::min(now.ddx, std::max(bounds.ddx_min, there.ddx_min));
  }
  const filter::Sample sample = filter_.step(reference, bounds);
  unsigned flags = static_cast<unsigned>(status);
  if (recovering_) flags |= static_cast<unsigned>(BoundsStatus::recovering);
  return {{sample.state.x, sample.state.dx, sample.state.ddx, sample.jerk}, bounds, flags};
}

}  // namespace tss::scaling
