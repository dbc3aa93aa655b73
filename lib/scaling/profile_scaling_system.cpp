#include "scaling/profile_scaling_system.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <thread>

#include "filter/stopping.hpp"

namespace tss::scaling {

namespace {

// The same u bit for bit (so the same evaluations), and not NaN.
bool same_u(double a, double b) {
  return !std::isnan(a) && std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

// The narrower side of the jerk bound [u/s^3].
double jerk_bound(const filter::Bounds& b) { return std::min(-b.dddx_min, b.dddx_max); }

bool inside(const filter::State& s, const filter::Bounds& b) {
  return s.dx >= b.dx_min && s.dx <= b.dx_max && s.ddx >= b.ddx_min && s.ddx <= b.ddx_max;
}

// What a speed relative to a reference still gains while the relative acceleration a is brought to
// zero at the jerk j: a |a| / (2 j) [u/s].
double gain_while_levelling(double relative_ddu, double jerk) { return relative_ddu * std::abs(relative_ddu) / (2 * jerk); }

// Whether even the fastest stop within b from s ends more than `tolerance` past `end` [u].
bool stops_past(const filter::State& s, const filter::Bounds& b, double end, double tolerance, double T) {
  if (!(s.dx > 0 && b.ddx_min < 0 && b.ddx_max > 0 && b.dddx_min < 0 && b.dddx_max > 0)) return false;
  const filter::StopLimits limits{b.dddx_max, -b.dddx_min, b.ddx_max, -b.ddx_min};
  return s.x + filter::fastest_stop(s.dx, s.ddx, limits, T).offset > end + tolerance;
}

// Where a bound of the anticipation should be for the state to land on its own bound there:
// the bound there is a function g of the landing value; aim() returns the secant's root of
// g(b) = b through the last two (landing, bound there) pairs, or the bound there when there is
// one pair only or the slope is too steep for a secant (|g'| >= 1/2).
struct Landing {
  double landed = std::numeric_limits<double>::quiet_NaN(), there = std::numeric_limits<double>::quiet_NaN();
  double aim(double now_landed, double now_there) {
    double target = now_there;
    const double step = now_landed - landed;
    if (step != 0 && std::isfinite(step)) {
      const double slope = (now_there - there) / step;
      if (std::abs(slope) < 0.5) target = now_landed + (now_there - now_landed) / (1 - slope);
    }
    landed = now_landed;
    there = now_there;
    return target;
  }
};

// When a catch-up onto u_d ends, from `gap` behind it [u] at `closing` [u/s] faster, u_d's
// acceleration `ddu_d` and the brake's deceleration `decel` held (jerk-free): u holds its speed
// until the gap is what the brake closes, gap = w^2 / (2 (decel + ddu_d)) with w the closing speed
// then, and brakes. (Counting the brake from now instead put its end 12 ms into a 45 ms
// catch-up on puma560-torque, where S- was 13 % wider than at its true end, and u passed u_d.)
double catch_up_time(double gap, double closing, double ddu_d, double decel) {
  const double relative = decel + ddu_d;  // the closing speed's fall while braking
  if (!(relative > 0)) return closing / decel;
  double coast = 0;
  const double spare = 2 * relative * std::max(gap, 0.0) - closing * closing;
  if (spare > 0) {
    // ddu_d decel t^2 - 2 closing decel t + spare = 0 at the brake's start t, its smaller root
    // written without cancellation; no root when u_d pulls away faster than u closes.
    const double discriminant = closing * closing * decel * decel - ddu_d * decel * spare;
    if (discriminant >= 0) coast = spare / (closing * decel + std::sqrt(discriminant));
  }
  return coast + (closing - ddu_d * coast) / relative;
}

}  // namespace

ProfileScalingSystem::ProfileScalingSystem(std::shared_ptr<const path::Path> path, DynamicsModel& dynamics,
                                           LimitSchedule limits, FeedbackReserve reserve, double sample_time,
                                           const ScalingSettings& settings)
    : ProfileScalingSystem(path, PathDynamicsTable(*path, dynamics, settings.profile_intervals), dynamics,
                           std::move(limits), std::move(reserve), sample_time, settings) {}

ProfileScalingSystem::ProfileScalingSystem(std::shared_ptr<const path::Path> path, PathDynamicsTable table,
                                           const DynamicsModel& dynamics, LimitSchedule limits,
                                           FeedbackReserve reserve, double sample_time,
                                           const ScalingSettings& settings)
    : path_(std::move(path)),
      limits_(std::move(limits)),
      reserve_(std::move(reserve)),
      settings_(settings),
      table_(std::move(table)),
      filter_(sample_time, filter::State{0, 0, 0}),
      estimator_(path_->dof(), settings.bounds),
      state_sample_(path_->dof()),
      next_state_sample_(path_->dof()),
      elsewhere_sample_(path_->dof()) {
  const Eigen::Index n = path_->dof();
  if (reserve_.torque.size() != n || reserve_.torque_rate.size() != n || (reserve_.torque.array() < 0).any() ||
      (reserve_.torque_rate.array() < 0).any()) {
    throw std::invalid_argument("ProfileScalingSystem: the reserve needs one entry >= 0 per joint");
  }
  if (reserve_.play.size() == 0) reserve_.play = reserve_.torque;
  if (reserve_.play.size() != n || (reserve_.play.array() < 0).any()) {
    throw std::invalid_argument("ProfileScalingSystem: the reserve's play needs none or one entry >= 0 per joint");
  }
  if (settings.look_ahead_points < 1) throw std::invalid_argument("ProfileScalingSystem: look_ahead_points < 1");
  torque_.resize(n);
  disturbance_.setZero(n);
  held_friction_.setZero(n);
  if (const FeedbackGains* gains = dynamics.friction_feedback(); gains != nullptr && table_.friction() != nullptr) {
    loop_friction_ = FeedbackResponse(*gains, sample_time, static_cast<int>(std::ceil(kFrictionHorizon / sample_time)));
  }
  held_lag_.setZero(n);
  next_lag_.setZero(n);
  lag_a_.setZero(n);
  if (const FeedbackGains* gains = dynamics.feedback_gains()) lag_feedback_ = FeedbackResponse(*gains, sample_time, 0);
  held_disturbance_.setZero(n);
  next_disturbance_.setZero(n);
  one_step_disturbance_.setZero(n);
  disturbance_trend_.setZero(n);
  trend_gain_ = std::min(1.0, sample_time / kTrendTime);
  lag_periods_ = reserve_.disturbance_time / sample_time;
  surprise_.setZero(n);
  anticipated_held_back_ = reserve_.torque;
  surprise_decay_ = std::exp(-sample_time / kSurpriseTime);
  // At least this period's and the one before; the first holds the disturbance at the start, 0.
  follow_periods_max_ = static_cast<std::size_t>(std::max(1.0, std::ceil(kFollowTimeMax / sample_time)));
  trust_periods_ = static_cast<std::size_t>(std::max(1.0, std::ceil(kTrustTime / sample_time)));
  disturbance_history_.assign(follow_periods_max_ + 1, Eigen::VectorXd::Zero(n));
  history_next_ = history_count_ = 1;
  trusted_window_ = SlidingExtremes(n, trust_periods_);
  trusted_window_.push(Eigen::VectorXd::Zero(n));  // the disturbance at the start
  anticipated_low_.setZero(n);
  anticipated_high_.setZero(n);
  adopt_limits(limits_.at(0.0), Planning::before_loop);
}

void ProfileScalingSystem::narrow_torque_limits(const Eigen::VectorXd& low, const Eigen::VectorXd& high,
                                                const Eigen::VectorXd& held_back, JointLimits& narrowed) const {
  // The reserve and the measured disturbance narrow the torque range, never past its middle.
  const JointLimits& limits = *limits_in_force_;
  for (Eigen::Index i = 0; i < limits.torque_min.size(); ++i) {
    const double mid = 0.5 * (limits.torque_min[i] + limits.torque_max[i]) - 0.5 * (low[i] + high[i]);
    narrowed.torque_min[i] = std::min(mid, limits.torque_min[i] + held_back[i] - low[i]);
    narrowed.torque_max[i] = std::max(mid, limits.torque_max[i] - held_back[i] - high[i]);
  }
}

bool ProfileScalingSystem::inside_before_disturbance(const filter::State& now) {
  // How long u'' and u' need at the jerk and acceleration bounds to follow the intervals to where
  // they are now (a period at least).
  const filter::Bounds& b = at_state_;
  const double jerk = jerk_bound(b);
  const double acceleration_gap = std::max({now.ddx - b.ddx_max, b.ddx_min - now.ddx, 0.0});
  const double speed_gap = std::max(now.dx - b.dx_max, 0.0);
  const double follow = filter_.sample_time() + acceleration_gap / jerk + speed_gap / std::max(-b.ddx_min, 1e-9);
  const auto periods = static_cast<std::size_t>(std::ceil(follow / filter_.sample_time()));
  // The newest entry is this period's (the state is outside with it): from the one before on.
  const std::size_t back = std::min({periods, follow_periods_max_, history_count_ - 1});
  const std::size_t size = disturbance_history_.size();
  for (std::size_t k = 2; k <= back + 1; ++k) {
    const Eigen::VectorXd& then = disturbance_history_[(history_next_ + size - k) % size];
    narrow_torque_limits(then, then, reserve_.torque, lookback_);
    if (inside(now, bounds_at(now, lookback_, kBoundsOnly, state_sample_, FeedbackAt::now).bounds)) return true;
  }
  return false;
}

void ProfileScalingSystem::adopt_limits(const JointLimits& limits, Planning planning) {
  limits_in_force_ = &limits;
  effective_ = limits;
  ++effective_version_;
  narrow_torque_limits(trusted_window_.low(), trusted_window_.high(), reserve_.torque, effective_);
  for (Eigen::Index i = 0; i < limits.torque_min.size(); ++i) {
    const double rate = std::min(-limits.torque_rate_min[i], limits.torque_rate_max[i]);
    const double rate_reserve = std::min(reserve_.torque_rate[i], 0.9 * rate);
    effective_.torque_rate_min[i] = limits.torque_rate_min[i] + rate_reserve;
    effective_.torque_rate_max[i] = limits.torque_rate_max[i] - rate_reserve;
  }
  plan(planning);
}

void ProfileScalingSystem::plan(Planning planning) {
  planned_disturbance_ = held_disturbance_;
  planned_ = effective_;
  anticipated_ = effective_;
  last_anticipated_ = effective_;
  last_effective_ = effective_;
  lookback_ = effective_;
  // u never goes back, so the nodes behind the current one are not read again: the pass stops
  // there (a re-made profile costs the rest of the path, not all of it).
  const int first = std::max(0, static_cast<int>(std::floor(filter_.state().x / table_.spacing())) - 1);
  // The estimator's high-speed cap (bounds_estimator.hpp (a)) on every node, at the speed it
  // admits (ceiling_at): where the jerk and torque-rate limits leave no room at speed, the profile
  // stays below it.
  ceiling_.resize(static_cast<std::size_t>(table_.intervals()) + 1);
  // Before the loop, the profile's velocity tops (a path evaluation or two a node) on a second
  // thread meanwhile (docs/tss.md#start-up-cost).
  std::vector<double> velocity_tops;
  std::jthread tops_maker;
  if (planning == Planning::before_loop) {
    tops_maker = std::jthread([&] { velocity_tops = SpeedProfile::velocity_tops(*path_, table_, planned_, first); });
  }
  // Each node's ceiling starts from the one made there before (a re-made profile: the disturbance
  // moved a little), else from the neighbour's.
  double neighbour = 0;
  for (int i = first; i <= table_.intervals(); ++i) {
    double& ceiling = ceiling_[static_cast<std::size_t>(i)];
    sample_node(i, elsewhere_sample_);
    neighbour = ceiling = ceiling_at(table_.node(i), ceiling > 0 ? ceiling : neighbour);
  }
  const BoundsOptions& b = settings_.bounds;
  const ProfileOptions options{settings_.profile_margin, b.max_speed, b.max_acceleration};
  if (planning == Planning::before_loop) {
    tops_maker.join();
    profile_.compute(table_, planned_, ceiling_, velocity_tops, options, first);
  } else {
    profile_.compute(*path_, table_, planned_, ceiling_, options, first);
  }
  // The targets of the speed reference are made when first needed (target_x_at): the loop
  // reaches a node or two per period, so their cost is spread over the motion.
  target_x_.assign(static_cast<std::size_t>(table_.intervals()) + 1, kNotMade);
}

double ProfileScalingSystem::target_x_at(std::size_t i) {
  double& x = target_x_[i];
  if (!std::isnan(x)) return x;
  if (i + 1 == target_x_.size()) return x = 0.0;
  // The largest speed from which the jerk-limited brake at the node's own S-, U- (at that
  // speed) stays under the profile. A function of u alone, so that the reference does not move
  // with the filter's own state; with the limits of when the profile was made.
  const double u = table_.node(static_cast<int>(i)), v = profile_.max_speed(u);
  // S- at that speed and rest in u''; U- the narrowest of rest, braking and accelerating (the
  // jerk and torque-rate terms 3 f'' u' u'' and (a' + 2 b) u' u'' move it with u'').
  filter::Bounds there = intervals_at(u, v, 0.0, planned_, kBoundsOnly, elsewhere_sample_).bounds;
  for (const double ddu : {kBrakeShare * there.ddx_min, kBrakeShare * there.ddx_max}) {
    there.dddx_min = std::max(there.dddx_min,
                              intervals_at(u, v, ddu, planned_, kBoundsOnly, elsewhere_sample_).bounds.dddx_min);
  }
  const double hi = braked_speed(i, v, -kTargetShare * there.ddx_min, -kTargetShare * there.dddx_min);
  return x = hi * hi;
}

double ProfileScalingSystem::braked_speed(std::size_t i, double v, double D, double J) const {
  // The brake: u'' from 0 down to -D at the jerk J over t1 = D / J, then held. Checked at every
  // node ahead (the profile is linear in u'^2 between nodes) until the brake from the fastest
  // speed still admitted stops; at a node d ahead with profile speed p, the start speed s_w that
  // reaches it at p exactly:
  //   after the ramp (reached at s t1 - D t1^2 / 6, at the speed s - D t1 / 2), u'^2 falls
  //   linearly in u: (s - D t1 / 2)^2 - 2 D (d - s t1 + D t1^2 / 6) = p^2, a quadratic in s;
  //   on the ramp, at the time tau: d = s tau - J tau^3 / 6 and p = s - J tau^2 / 2, so
  //   J tau^3 / 3 + p tau = d (increasing in tau: Newton from above converges from above) and
  //   s = p + J tau^2 / 2.
  // The speed at a node grows with s, so the largest s is the least s_w. (Before, a bisection on s
  // against the profile's minimum over 8 pieces of the brake counted each piece's loss of speed
  // from its start only: the target fell in steps of up to 0.3 u/s, and its acceleration jumped
  // between 0 and the brake's at every step: puma560-torque2x.)
  const double t1 = D / J, onset = D * t1, ramp_loss = onset / 2, ramp_back = onset * t1 / 6;
  // (To rest with u'' back at 0: beyond it no node constrains s.)
  const auto stop_distance = [&](double s) { return s >= onset ? s * (t1 + s / D) / 2 : s * std::sqrt(s / J); };
  const std::vector<double>& xbar = profile_.squared_speed();
  const double h = table_.spacing();
  // (The stop's distance and the square of the best speed change only with it.)
  double best = v, best_stop = stop_distance(best), best_squared = best * best;
  for (std::size_t k = i + 1; k < xbar.size(); ++k) {
    const double d = h * static_cast<double>(k - i);
    if (d >= best_stop) break;
    // (A brake that reaches p at the node started at p or faster: nodes at or above the best
    // speed so far cannot lower it.)
    if (xbar[k] >= best_squared) continue;
    const double p = std::sqrt(xbar[k]);
    double s = 0;
    if (p == 0) {
      // Rest (u_f): u'' must be back at 0 there too, so the brake ends with its ramp up, and
      // covers s (t1 + s / D) / 2, or s sqrt(s / J) where it never reaches D. (Without the
      // ramp up, u ran 2e-6 past u_f and back on puma560-limit-change.)
      s = 0.5 * (std::sqrt(onset * onset + 8 * D * d) - onset);
      if (s < onset) s = std::cbrt(d * d * J);
    } else {
      s = 0.5 * (std::sqrt(onset * onset * (4.0 / 3.0) + 4 * (p * p + 2 * D * d)) - onset);
      if (s < ramp_loss || s * t1 - ramp_back > d) {  // reached on the ramp
        double tau = std::min(std::cbrt(3 * d / J), d / p);  // both at or above the root
        for (int n = 0; n < kNewtonSteps; ++n) {
          const double step = (J * tau * tau * tau / 3 + p * tau - d) / (J * tau * tau + p);
          tau -= step;
          if (step <= kNewtonPrecision * tau) break;
        }
        s = p + J * tau * tau / 2;
      }
    }
    if (s < best) {
      best = s;
      best_stop = stop_distance(best);
      best_squared = best * best;
    }
  }
  return best;
}

double ProfileScalingSystem::target_ddu_at(std::size_t i) {
  // u'' = (d(u'^2)/du) / 2 along the target, by central differences (one-sided at the ends).
  const std::size_t last = target_x_.size() - 1;
  const std::size_t lo = i == 0 ? 0 : i - 1, hi = i == last ? last : i + 1;
  return (target_x_at(hi) - target_x_at(lo)) / (2 * static_cast<double>(hi - lo) * table_.spacing());
}

std::pair<double, double> ProfileScalingSystem::target_at(double u) {
  const double s = std::clamp(u / table_.spacing(), 0.0, static_cast<double>(table_.intervals()));
  const auto i = std::min(static_cast<std::size_t>(s), target_x_.size() - 2);
  const double w = s - static_cast<double>(i);
  // Linear between nodes, in u'^2 and in u'' (so that the acceleration has no jumps).
  const double x = (1 - w) * target_x_at(i) + w * target_x_at(i + 1);
  return {std::sqrt(std::max(0.0, x)), (1 - w) * target_ddu_at(i) + w * target_ddu_at(i + 1)};
}

void ProfileScalingSystem::sample_at(double u, PathSample& into) {
  if (same_u(into.u, u)) return;
  for (PathSample* kept : {&state_sample_, &next_state_sample_, &elsewhere_sample_}) {
    if (kept != &into && same_u(kept->u, u)) {
      std::swap(*kept, into);
      return;
    }
  }
  path_->evaluate(u, into.point);
  table_.evaluate(u, into.torque);
  into.u = u;
}

void ProfileScalingSystem::sample_node(int i, PathSample& into) {
  const double u = table_.node(i);
  if (same_u(into.u, u)) return;
  // The path as the table evaluated it at the same u: the same bit for bit.
  table_.point_at_node(i, into.point);
  table_.evaluate(u, into.torque);
  into.u = u;
}

void ProfileScalingSystem::torque_at(double u, double du, double ddu, PathSample& into, FeedbackAt at) {
  sample_at(u, into);
  // The table's torque in the estimator's form (torque_model.hpp): tau = a u'' + b,
  // tau' = a u''' + b_rate, and the speed model anchored on this state.
  const PathTorque& p = into.torque;
  TorqueAlongPath& t = torque_;
  // (One pass over the joints for the terms before the friction and one for those after it: a
  // vector expression per term cost more than its arithmetic on 6 or 7 joints.)
  const Eigen::Index n = p.a.size();
  const double du_ddu = du * ddu;
  for (Eigen::Index i = 0; i < n; ++i) {
    t.a[i] = p.a[i];
    t.b2[i] = p.b[i];
    t.b[i] = (p.b[i] * du + p.d[i]) * du + p.c[i];
    t.b_rate[i] = (p.da[i] + 2 * p.b[i]) * du_ddu + ((p.db[i] * du + p.dd[i]) * du + p.dc[i]) * du + p.d[i] * ddu;
    t.spread[i] = 0;
  }
  // The joints' Coulomb friction at the desired joint velocity and acceleration; at the current
  // and the next state as the feedback supplies it then, and where a positive u'' would be back
  // at zero (bounds_now) anywhere between what it supplies now and then.
  if (const CoulombFriction* friction = table_.friction()) {
    if (at == FeedbackAt::steady || !loop_friction_.active()) {
      friction->add_along_path(into.point, du, ddu, t.b, t.b_rate);
    } else {
      for (Eigen::Index i = 0; i < t.b.size(); ++i) {
        const double f = friction->at(i, into.point.df[i] * du);
        const FeedbackResponse::Share share = at == FeedbackAt::next ? loop_friction_.next(i, held_friction_[i], f)
                                              : at == FeedbackAt::now ? loop_friction_.now(i, f)
                                                                      : loop_friction_.now(i, f, release_periods_);
        t.b[i] += 0.5 * (share.low + share.high);
        t.spread[i] = 0.5 * (share.high - share.low);
        t.b_rate[i] += share.rate;
      }
    }
  }
  // (The damping's share exactly in the speed: held at the anchor instead, the cap at a point
  // moved by up to ten times a change of the anchor's speed, and where it was anchored at the
  // current u', the target moved with the state in a cycle of about 11 periods, iiwa7-torque4x.)
  for (Eigen::Index i = 0; i < n; ++i) {
    t.b1[i] = p.d[i];
    t.b0[i] = t.b[i] - (p.b[i] * du + p.d[i]) * du;
    t.r3[i] = p.db[i];
    t.r2[i] = p.dd[i];
    t.r1[i] = p.dc[i];
    t.r1_ddu[i] = p.da[i] + 2 * p.b[i];
    t.r0[i] = t.b_rate[i] - ((t.r3[i] * du + t.r2[i]) * du + t.r1[i] + t.r1_ddu[i] * ddu) * du;
  }
  // The feedback on the plant's lag at the next state, after the step the anticipation checks,
  // taken as anywhere between none and all of it (docs/tss.md#the-plants-lag): so the next state
  // lies inside its intervals with and without it. The intervals at a state, which the loop
  // reports and the filter starts from, leave it out, a transient of the jerk: with the current
  // state's share, a period old for the sample the step lands on, the bounds moved with the
  // filter's own jerk (jerk sign changes per second on the random iiwa 7 splines, median 33.4
  // without the lag, 39.7 with it there).
  if (lag_feedback_.active() && at == FeedbackAt::next) {
    for (Eigen::Index i = 0; i < t.b.size(); ++i) {
      const double share = lag_feedback_.next(i, next_lag_[i], next_lag_[i]).torque;
      t.b[i] += 0.5 * share;
      t.spread[i] += 0.5 * std::abs(share);
    }
  }
}

BoundsEstimate ProfileScalingSystem::intervals_at(double u, double du, double ddu, const JointLimits& limits,
                                                  BoundsEstimator::SpeedCap cap, PathSample& into, FeedbackAt feedback) {
  torque_at(u, du, ddu, into, feedback);
  return estimator_.estimate(into.point, du, ddu, torque_, limits, cap);
}

double ProfileScalingSystem::speed_cap_at(double u, double du, const JointLimits& limits) {
  torque_at(u, du, 0.0, elsewhere_sample_, FeedbackAt::steady);
  return estimator_.speed_cap_at(elsewhere_sample_.point, torque_, limits);
}

double ProfileScalingSystem::ceiling_at(double u, double guess) {
  // g(v) = cap(v) - v, the cap anchored at v. Within kCeilingPrecision of 0 at v, the ceiling is
  // v, or cap(v) where that is below it.
  const auto settled = [](double v, double g) { return std::abs(g) <= kCeilingPrecision * v; };
  double lo = 0, g_lo = std::numeric_limits<double>::quiet_NaN();  // g(0) >= 0: not yet made
  double hi = std::numeric_limits<double>::infinity(), g_hi = 0;
  if (guess > 0) {
    const double g = speed_cap_at(u, guess, planned_) - guess;
    if (settled(guess, g)) return guess + std::min(0.0, g);
    (g >= 0 ? lo : hi) = guess;
    (g >= 0 ? g_lo : g_hi) = g;
  }
  if (std::isnan(g_lo)) g_lo = speed_cap_at(u, 0.0, planned_);
  // A secant through the bracket; until there is one, a step to the cap anchored at lo.
  const auto next = [&] { return std::isinf(hi) ? lo + g_lo : lo + g_lo * (hi - lo) / (g_lo - g_hi); };
  double v = next();
  int side = 0;  // the end moved last: +1 lo, -1 hi
  for (int k = 0; k < kCeilingSteps && v > lo && v < hi; ++k) {
    const double g = speed_cap_at(u, v, planned_) - v;
    if (settled(v, g)) return v + std::min(0.0, g);
    if (g >= 0) {
      lo = v;
      g_lo = g;
      if (side == 1) g_hi /= 2;  // Illinois: the end kept twice counts half
      side = 1;
    } else {
      hi = v;
      g_hi = g;
      if (side == -1) g_lo /= 2;
      side = -1;
    }
    if (!std::isinf(hi) && hi - lo <= kCeilingPrecision * hi) break;
    v = next();
  }
  return lo;
}

filter::Reference ProfileScalingSystem::speed_reference(const filter::State& now, const filter::Bounds& bounds) {
  // A ramp at the target speed, placed so that the filter's fastest change of speed onto it
  // ends exactly on it (the state is on its braking surface): tracking it is a pure change of
  // speed, made with the filter's own bang-zero-bang jerk and within the bounds it keeps. Its
  // acceleration is the target's along the path (target_at), within half the acceleration
  // bounds; it holds only near the target (a parabola is a local model of the target curve), so
  // far from it the ramp is level, blended so that the reference has no jump.
  const double T = filter_.sample_time();
  const double near = std::clamp(1 - std::abs(now.dx - target_speed_) / (0.1 * target_speed_ + 1e-9), 0.0, 1.0);
  const double ddr = near * std::clamp(target_ddu_now_, 0.5 * bounds.ddx_min, 0.5 * bounds.ddx_max);
  // (The target's jerk only where its acceleration is not clamped.)
  const bool unclamped = target_ddu_now_ >= 0.5 * bounds.ddx_min && target_ddu_now_ <= 0.5 * bounds.ddx_max;
  const double dddr = unclamped ? near * target_dddu_now_ : 0.0;
  const filter::StopLimits limits{bounds.dddx_max, -bounds.dddx_min, bounds.ddx_max - ddr, ddr - bounds.ddx_min};
  // Within a band about the target the reference commands a jerk (filter::landing_reference)
  // that steers u' to the middle of the band and u'' to the ramp's, with time constant
  // kBandSteerTime, and none below kBandDeadJerk of U+: re-landing on a reference that curves, or
  // holding u'' until the state left the band and then landing, flipped the jerk's sign twice per
  // landing (puma560-torque2x 80.9 sign changes per second, 53.9 with the steering). Outside the
  // band the filter lands back on the target. The band is at least kBand of kBandFloorSpeed
  // wide: narrower at low speed, the target's curving left it every few samples (planar2-torque's
  // stop onto u_f; planar2-recovery 19.5 -> 11.6 sign changes per second).
  const double speed_band = kBand * std::max(target_speed_, kBandFloorSpeed);
  // (At least kBandJerkTimes tau |u_target'''|: the steering follows the target's acceleration with
  // a lag of about that where the target's jerk changes, at the nodes; where the band was narrower,
  // near the end of the stop onto u_f, the state left it and landed back twice a node:
  // planar2-torque2x 25.6 -> 20.2 sign changes per second, docs/tss.md#online.)
  const double acceleration_band =
      std::max(kBand * 10 * (bounds.ddx_max - bounds.ddx_min) / 2, kBandJerkTimes * kBandSteerTime * std::abs(dddr));
  // (Below the target only: the target is the most the path allows.)
  // (Only where the band lies above rest: below, its middle is a speed that R- = 0 forbids.) The
  // steering carries the target's own jerk: without it, it lagged the target's curving by
  // 2 tau u''' and left the band every few samples (iiwa7-torque4x 87.8 sign changes per second,
  // 56.6 with it).
  if (now.dx <= target_speed_ && now.dx >= target_speed_ - speed_band && std::abs(now.ddx - ddr) <= acceleration_band &&
      target_speed_ > speed_band) {
    constexpr double tau = kBandSteerTime;
    const double speed_error = now.dx - (target_speed_ - speed_band / 2);
    double jerk = std::clamp(dddr - 2 / tau * (now.ddx - ddr) - speed_error / (tau * tau), 0.5 * bounds.dddx_min,
                             0.5 * bounds.dddx_max);
    if (std::abs(jerk) < kBandDeadJerk * bounds.dddx_max) jerk = 0;
    return filter::landing_reference(now, jerk, T);
  }
  const filter::Stop stop = filter::fastest_stop(now.dx - target_speed_, now.ddx - ddr, limits, T);
  return {now.x + stop.offset, target_speed_, ddr};
}

double ProfileScalingSystem::pass_of_desired(const filter::JerkFilter& stepped, const path::ParameterState& desired,
                                             double aim, const filter::Bounds& bounds) const {
  // u_d as the cubic of its derivatives now (a negative jerk of u_d puts it behind its parabola:
  // measured against the parabola, a landing that passed u_d was not seen). The filter follows
  // it, `aim` behind, on a copy, long enough for the landing: the jerk bound's change of u'' and
  // of u' onto u_d's, the latter at the braking share of S- where that bounds it.
  const double T = filter_.sample_time();
  const auto at = [&](double t) {
    return filter::Reference{desired.u + t * (desired.du + t * (desired.ddu / 2 + t * desired.dddu / 6)),
                             desired.du + t * (desired.ddu + t * desired.dddu / 2), desired.ddu + t * desired.dddu};
  };
  const filter::State& s = stepped.state();
  const double jerk = jerk_bound(bounds);
  filter::Bounds braking = bounds;
  braking.ddx_min *= kAimBrakeShare;
  braking.dddx_min *= kAimBrakeShare;
  // (The change of speed at the braking share of S- relative to u_d's acceleration, where that
  // bounds it: without it, the landing of a fast catch-up was counted short and the pass after
  // the horizon was not seen. The speed relative to u_d's still moves by a |a| / (2 jerk) while
  // the relative acceleration a is brought to zero: from a slower u' accelerating hard, counted
  // from the speed alone, the landing ended before the pass.)
  const double relative_ddu = s.ddx - desired.ddu;
  const double relative_du = s.dx - desired.du;
  const double speed_change =
      std::max(std::abs(relative_du), std::abs(relative_du + gain_while_levelling(relative_ddu, jerk)));
  const double room = desired.ddu - braking.ddx_min;
  const double change_time = room <= 0 ? std::numeric_limits<double>::infinity()
                             : speed_change >= room * room / jerk ? room / jerk + speed_change / room
                                                                  : 2 * std::sqrt(speed_change / jerk);
  const double landing = std::abs(s.ddx - desired.ddu) / jerk + change_time;
  const int horizon = landing >= kAimHorizonMax * T ? kAimHorizonMax
                                                    : std::max(kAimHorizon, static_cast<int>(std::ceil(landing / T)));
  filter::JerkFilter ahead = stepped;
  double passed = ahead.state().x - at(T).r;
  for (int k = 2; k <= horizon; ++k) {
    // (Handed to the filter as next() hands u_d: where u_d''' < 0, the parabola osculating it where
    // the three-sample landing ends. Handed the cubic's own parabolas, the copy rode |u_d'''| T^3
    // ahead of it and took that for a pass, and the aim moved the step back and forth about u_d:
    // jerk sign changes per second on the random planar2 splines median 38.7, max 241.5; 36.5 and
    // 70.0 with it.)
    filter::Reference reference = at((k - 1) * T);
    if (desired.dddu < 0) {
      reference = filter::landing_reference({reference.r, reference.dr, reference.ddr}, desired.dddu, 3 * T);
    }
    reference.r -= aim;
    ahead.step(reference, braking);
    passed = std::max(passed, ahead.state().x - at(k * T).r);
  }
  // A landing longer than the horizon: from there on, so that the cost stays that of the horizon,
  // the fastest stop of the motion relative to u_d's cubic (its jerk taken from the jerk bounds)
  // where u_d still moves until that stop ends; where it does not, u's own fastest stop against
  // where u_d stops (desired_stop). (Relative to the cubic alone, a braking room all but closed
  // made the stop's distance, and the aim, thousands of u.)
  if (landing > horizon * T) {
    const filter::State& last = ahead.state();
    const filter::Reference end = at(horizon * T);
    const DesiredStop desired_end = desired_stop(desired);
    const double moving = desired_end.time - horizon * T;  // u_d's time left before it stops
    const filter::StopLimits relative{braking.dddx_max - desired.dddu, desired.dddu - braking.dddx_min,
                                      braking.ddx_max - end.ddr, end.ddr - braking.ddx_min};
    const bool stops_relative = last.dx > end.dr && relative.jerk_up > 0 && relative.jerk_down > 0 &&
                                relative.room_up > 0 && relative.room_down > 0;
    const filter::Stop stop =
        stops_relative ? filter::fastest_stop(last.dx - end.dr, last.ddx - end.ddr, relative, T) : filter::Stop{};
    if (stops_relative && stop.samples * T <= moving) {
      passed = std::max(passed, last.x - end.r + stop.offset);
    } else if (std::isfinite(moving) && last.dx > 0) {
      const filter::StopLimits own{braking.dddx_max, -braking.dddx_min, braking.ddx_max, -braking.ddx_min};
      passed = std::max(passed, last.x + filter::fastest_stop(last.dx, last.ddx, own, T).offset - desired_end.u);
    }
  }
  return passed;
}

ProfileScalingSystem::DesiredStop ProfileScalingSystem::desired_stop(const path::ParameterState& desired) const {
  // The first t > 0 at which du + ddu t + dddu t^2 / 2 = 0, the root written without
  // cancellation; with dddu >= 0 that of the parabola, which comes first; none when ddu >= 0.
  const double du = std::max(desired.du, 0.0), ddu = desired.ddu, dddu = std::min(desired.dddu, 0.0);
  if (ddu >= 0 && dddu == 0) return {std::numeric_limits<double>::infinity(), path_->length()};
  const double t = 2 * du / (-ddu + std::sqrt(ddu * ddu - 2 * dddu * du));
  return {t, std::clamp(desired.u + t * (du + t * (ddu / 2 + t * dddu / 6)), desired.u, path_->length())};
}

BoundsEstimate ProfileScalingSystem::bounds_at(const filter::State& state, const JointLimits& limits,
                                               BoundsEstimator::SpeedCap cap, PathSample& into, FeedbackAt feedback) {
  BoundsEstimate estimate = intervals_at(std::clamp(state.x, 0.0, path_->length()), std::max(state.dx, 0.0),
                                         state.ddx, limits, cap, into, feedback);
  estimate.bounds.dx_max = estimate.velocity_bound;  // the high-speed cap is in the profile
  return estimate;
}

filter::Bounds ProfileScalingSystem::bounds_now(const filter::State& now) {
  const double u = std::clamp(now.x, 0.0, path_->length()), du = std::max(now.dx, 0.0), ddu = now.ddx;
  const BoundsEstimate estimate =
      bounds_at(now, effective_, BoundsEstimator::SpeedCap::compute, state_sample_, FeedbackAt::now);
  at_state_ = estimate.bounds;
  status_ = estimate.status;
  filter::Bounds bounds = estimate.bounds;
  if (ddu > 0) {
    // S+ shrinks as the speed grows, and u'' can only come down at the jerk bound: take S+
    // also at the point and speed where u'' would be back at zero, so it is not overshot;
    // from the u'' this step can reach (from the current one, S+ fell from 78 to 0 in 5 periods
    // near the high-speed cap of a random iiwa 7 spline while u'' still rose).
    const double peak = std::max(ddu, std::min(ddu + bounds.dddx_max * filter_.sample_time(), bounds.ddx_max));
    const double release = peak / -bounds.dddx_min;
    const double du_later = du + peak * release / 2;
    const double u_later = std::min(path_->length(), u + (du + du_later) / 2 * release);
    // (With the friction the feedback supplies over that time: it moved S+ faster than u'' came down.)
    release_periods_ = static_cast<int>(std::ceil(release / filter_.sample_time()));
    const BoundsEstimate later =
        intervals_at(u_later, du_later, 0.0, effective_, kBoundsOnly, elsewhere_sample_, FeedbackAt::release);
    bounds.ddx_max = std::max(0.0, std::min(bounds.ddx_max, later.bounds.ddx_max));
  }
  // The target of the speed reference (next()): the speed the path allows from here. The node
  // targets assume a brake that starts at u'' = 0; from a positive u'' the speed still rises by
  // ddu^2 / (2 j) over the distance du ddu / j while u'' is brought to zero at j.
  //
  // That u'' is an envelope of the state's, falling at most at kRiseFall of the release jerk: the
  // filter riding its braking surface onto the target brings u'' down faster, and a target that
  // rose with it at once moved the surface by more than the step's jerk, which flipped its sign
  // every few samples (puma560-cyclic 99.8 sign changes per second, 38.9 with the envelope).
  const double release_jerk = -kBrakeShare * bounds.dddx_min;
  rise_acceleration_ = std::max(std::max(ddu, 0.0), rise_acceleration_ - kRiseFall * release_jerk * filter_.sample_time());
  const double rise = rise_acceleration_ * rise_acceleration_ / (2 * release_jerk);
  const double release_distance = du * rise_acceleration_ / release_jerk;
  const auto [speed, acceleration] = target_at(u);
  const double after_release = target_at(std::min(path_->length(), u + release_distance)).first - rise;
  target_speed_ = std::min({estimate.velocity_bound, estimate.speed_cap, speed, std::max(0.0, after_release)});
  target_ddu_now_ = acceleration;
  // (Its jerk: the change of that acceleration over the distance a period covers.)
  const double T = filter_.sample_time();
  target_dddu_now_ = (target_at(std::min(path_->length(), u + du * T)).second - acceleration) / T;
  // The profile was made for the limits less the reserve; the measured disturbance has moved the
  // torque limits since. The estimator's high-speed cap at points ahead, within the distance a
  // jerk-limited brake at half the current S-, U- needs, caps the target through that brake.
  const double a = -bounds.ddx_min / 2, j = -bounds.dddx_min / 2;
  const double reach = du * du / (2 * a) + du * a / (2 * j);
  for (int k = 1; k <= kAheadPoints; ++k) {
    const double d = reach * k / kAheadPoints;
    // Anchored at the speed the state will have there at most, the target there (the speed model
    // holds the joints' friction at its anchor): anchored at the current u', the caps moved with
    // it, and the target by 0.03-0.04 u/s a period (iiwa7-torque4x: 81.7 jerk sign changes per
    // second against 58.6).
    // (No cap brings the brake's speed below sqrt(2 a d): where the target is there already, the
    // cap cannot lower it and is not made, the costliest part of a period.)
    if (target_speed_ <= std::sqrt(2 * a * d)) continue;
    const double ahead = std::min(path_->length(), u + d);
    const double cap = speed_cap_at(ahead, std::min(du, target_at(ahead).first), effective_);
    target_speed_ = std::min(target_speed_, std::sqrt(cap * cap + 2 * a * d));
  }
  // A target below the speed the arrival takes for rest is rest: landing on such a speed, the
  // filter cycled over three periods about it (u'' +- 8.7e-5 u/s^2 at 8.7e-8 u/s, 395 jerk sign
  // changes per second, before a point a random iiwa 7 spline cannot be held at).
  if (target_speed_ <= rest_speed()) target_speed_ = 0;
  return bounds;
}

void ProfileScalingSystem::arrive_or_hold(const path::ParameterState& desired, const filter::State& now,
                                          const filter::Bounds& bounds, filter::JerkFilter& chosen_filter,
                                          filter::Sample& sample) const {
  // Arrival: within kAimGap of u_f, all but at rest, with u_d at rest there, the state steps onto
  // rest on u_f exactly (with the jerk that takes u'' to 0, within U). The filter's landing leaves
  // a residual (u'' of 4.4e-3 u/s^2 on a random PUMA 560 spline) about which it then dithers, u
  // going back and forth by 7e-10. So does a step that lands within kArrivalGap of u_f, all but at
  // rest: a period earlier than settling there (docs/tss.md#online).
  const double length = path_->length(), T = filter_.sample_time();
  // All but at rest within gap of u_f at x.
  const auto at_rest_on = [&](const filter::State& s, double x, double gap) {
    return std::abs(x - s.x) <= gap * length && std::abs(s.dx) <= rest_speed() &&
           std::abs(s.ddx) <= 0.5 * jerk_bound(bounds) * T;
  };
  const auto arrived = [&](const filter::State& s, double gap) { return at_rest_on(s, length, gap); };
  if (desired.du == 0 && desired.u >= (1 - kAimGap) * length &&
      (arrived(now, kAimGap) ||
       (arrived(chosen_filter.state(), kArrivalGap) && std::abs(now.ddx) <= jerk_bound(bounds) * T))) {
    chosen_filter.reset({length, 0.0, 0.0});
    sample = {chosen_filter.state(), -now.ddx / T};
  } else if (chosen_filter.state().x < now.x && std::abs(now.ddx) <= jerk_bound(bounds) * T) {
    // A step that would take u back holds it where it is, at rest: the filter keeps u' >= 0 at
    // the samples only, and landing on rest with u'' at -1.5 u/s^2, u' turned negative within
    // the period (u back by 7e-8 on a random PUMA 560 spline).
    chosen_filter.reset({now.x, 0.0, 0.0});
    sample = {now, -now.ddx / T};
  } else if (target_speed_ == 0 && at_rest_on(now, now.x, kArrivalGap) &&
             at_rest_on(chosen_filter.state(), now.x, kArrivalGap)) {
    // Held where the target is rest (short of a point the path cannot be held past, say): the
    // filter's landing on rest there cycled over two periods, u'' +- 5.5e-10 u/s^2 (a random iiwa 7
    // spline, 1036 jerk sign changes per second of motion).
    chosen_filter.reset({now.x, 0.0, 0.0});
    sample = {chosen_filter.state(), -now.ddx / T};
  }
}

void ProfileScalingSystem::follow_disturbance(const path::SourceInput& input) {
  // What the loop commanded over the last period beyond the model of the motion asked.
  const double last_u = std::clamp(last_state_.x, 0.0, path_->length()), last_du = std::max(last_state_.dx, 0.0);
  // (bounds_now evaluated there last period.)
  sample_at(last_u, state_sample_);
  const PathTorque& last_torque = state_sample_.torque;
  const CoulombFriction* friction = table_.friction();
  const double alpha = std::min(1.0, filter_.sample_time() / reserve_.disturbance_time);
  for (Eigen::Index i = 0; i < disturbance_.size(); ++i) {
    double model = last_torque.torque(i, last_du, last_state_.ddx);
    if (friction != nullptr) {
      model += loop_friction_.active() ? loop_friction_.now(i, held_friction_[i]).torque
                                       : friction->at(i, state_sample_.point.df[i] * last_du);
    }
    // (And the feedback on the plant's lag, which the intervals count by its model.)
    if (lag_feedback_.active()) model += lag_feedback_.now(i, held_lag_[i]).torque;
    disturbance_[i] += alpha * (input.previous_torque[i] - model - disturbance_[i]);
    // The limits move with it only where it leaves the play of +- the noise's low-passed share:
    // the noise's feedback, which the reserve covers, then does not move the bounds the filter
    // rides.
    const double held_before = held_disturbance_[i];
    held_disturbance_[i] = std::clamp(held_disturbance_[i], disturbance_[i] - reserve_.play[i],
                                      disturbance_[i] + reserve_.play[i]);
    // Where it will be held a period on if it keeps moving as over the last one, give or take
    // the largest recent miss of that prediction (decaying over kSurpriseTime).
    const double miss = std::abs(held_disturbance_[i] - one_step_disturbance_[i]);
    surprise_[i] = std::max(miss, surprise_[i] * surprise_decay_);
    const double step = held_disturbance_[i] - held_before;
    one_step_disturbance_[i] = held_disturbance_[i] + step;
    // The low-pass lags a ramp by its time constant: the next sample's torque carries the
    // disturbance that far on as well, along its trend smoothed over kTrendTime (the step alone
    // follows the noise's moves beyond the play; docs/tss.md#feedback-reserve).
    disturbance_trend_[i] += trend_gain_ * (step - disturbance_trend_[i]);
    next_disturbance_[i] = one_step_disturbance_[i] + lag_periods_ * disturbance_trend_[i];
  }
  disturbance_history_[history_next_] = held_disturbance_;
  history_next_ = (history_next_ + 1) % disturbance_history_.size();
  history_count_ = std::min(history_count_ + 1, disturbance_history_.size());
  // A disturbance that takes the torque away from a limit is trusted only once it has held for
  // kTrustTime: a friction flip that the feedback supplies later than its model says showed as
  // such a disturbance, which vanished while the TSS used it (puma560-torque2x, joint 1). Toward
  // a limit at once, away from it only once it has held: the lowest and highest held
  // disturbance over that time, this period's included.
  trusted_window_.push(held_disturbance_);
  // effective_, anticipated_ and the last period's differ in their torque limits only (plan()
  // made them equal; the narrowing moves nothing else, and writes them whole): the last
  // period's torque limits are swapped out, not the whole limits copied.
  effective_.torque_min.swap(last_effective_.torque_min);
  effective_.torque_max.swap(last_effective_.torque_max);
  narrow_torque_limits(trusted_window_.low(), trusted_window_.high(), reserve_.torque, effective_);
  if (!same_bits(effective_.torque_min, last_effective_.torque_min) ||
      !same_bits(effective_.torque_max, last_effective_.torque_max)) {
    ++effective_version_;
  }
  // The friction the feedback supplies, a period on: the friction at the last state's joint
  // velocities acted over it; and its answer to the lag of the step taken.
  if (loop_friction_.active()) loop_friction_.step(held_friction_);
  if (lag_feedback_.active()) lag_feedback_.step(held_lag_);
  // The profile assumed the disturbance of when it was made, for the rest of the path: made
  // again once it has stayed kReplanShare of a torque limit away from that for kTrustTime
  // (the intervals at the state follow it meanwhile; re-made on every move, a friction flip's
  // lag on each joint reversal re-made it 49 times on puma560-cyclic).
  // At most once per kReplanInterval, which bounds its cost on average.
  const JointLimits& in_force = *limits_in_force_;
  for (Eigen::Index i = 0; i < disturbance_.size() && input.t >= last_plan_time_ + kReplanInterval; ++i) {
    // (And by more than the play: the low-passed noise alone does not re-make it.)
    const double scale = std::max(std::abs(in_force.torque_min[i]), std::abs(in_force.torque_max[i]));
    const double moved = std::max(trusted_window_.low()[i] - planned_disturbance_[i],
                                  planned_disturbance_[i] - trusted_window_.high()[i]);
    if (moved > std::max(kReplanShare * scale, reserve_.play[i])) {
      plan();
      last_plan_time_ = input.t;
      break;
    }
  }
  // (After a re-made profile, which starts anticipated_ from effective_: before it, the period
  // of a re-made profile anticipated nothing, and puma560-torque2x without noise ran 0.010 over.)
  anticipated_.torque_min.swap(last_anticipated_.torque_min);
  anticipated_.torque_max.swap(last_anticipated_.torque_max);
  anticipated_held_back_ = reserve_.torque + surprise_;
  anticipated_low_ = trusted_window_.low().cwiseMin(next_disturbance_);
  anticipated_high_ = trusted_window_.high().cwiseMax(next_disturbance_);
  narrow_torque_limits(anticipated_low_, anticipated_high_, anticipated_held_back_, anticipated_);
}

path::SourceOutput ProfileScalingSystem::next(const path::SourceInput& input) {
  const JointLimits& limits = limits_.at(input.t);
  if (&limits != limits_in_force_) {
    adopt_limits(limits);
    recovering_ = true;
  }
  const filter::State now = filter_.state();
  if (input.t > 0) follow_disturbance(input);
  // (The intervals at the last state were the estimator's fallback where none was feasible.)
  constexpr BoundsStatus kInfeasible = BoundsStatus::acceleration_infeasible | BoundsStatus::jerk_infeasible;
  const bool was_infeasible = has(status_, kInfeasible);
  filter::Bounds bounds = bounds_now(now);
  // (bounds_now's other evaluations may have taken the state's sample for one at the same u, a
  // node at rest: at rest on u = 0 and on u_f the state's a and f' below were another u's.)
  sample_at(std::clamp(now.x, 0.0, path_->length()), state_sample_);
  lag_a_ = state_sample_.torque.a;  // (a copy: the samples swap their contents)
  if (loop_friction_.active()) {
    const CoulombFriction& friction = *table_.friction();
    for (Eigen::Index i = 0; i < held_friction_.size(); ++i) {
      held_friction_[i] = friction.at(i, state_sample_.point.df[i] * std::max(now.dx, 0.0));
    }
  }
  const BoundsStatus status = status_;
  // A recovery also where an interval the estimator could not make feasible at the last state is
  // feasible again: the state followed the fallback (S- = -braking_deceleration, say), and the
  // interval it left may lie beyond what the jerk bound reaches in a period (a random iiwa 7
  // spline with the iiwa7-torque4x limits: S- from -6 to -0.01 u/s^2 at u'' = -6).
  const bool feasible_again = was_infeasible && !has(status, kInfeasible);
  recovering_ = (recovering_ || feasible_again) && !inside(now, at_state_);
  // Outside its intervals, but inside them with the disturbance the last period's anticipation
  // assumed, the one the profile was made with, or one measured within the time u'' and u' need
  // to follow the intervals to where they are now (a period at least): what was
  // measured since moved them past the state faster than the jerk bound lets the state follow
  // (a joint held by stiction, say). A declared recovery too, until the state is inside again.
  disturbed_ = !recovering_ && !inside(now, at_state_) &&
               (disturbed_ || inside(now, bounds_at(now, last_anticipated_, kBoundsOnly, state_sample_, FeedbackAt::now).bounds) ||
                inside(now, bounds_at(now, planned_, kBoundsOnly, state_sample_, FeedbackAt::now).bounds) ||
                inside_before_disturbance(now));

  // Toward u_d, kBrakeEndShare of S- as it will be where a brake onto u_d ends: S- tightens as the
  // speed falls (the joints' f'' u'^2 share of their acceleration), and a brake planned with the
  // S- of now runs past u_d. Toward rest at u_f, kBrakeEndShare of S- at rest there: the landing then
  // keeps room for the anticipation's narrowing on its last samples. Never past the current u'',
  // so a brake under way goes on. Where the brake ends depends on the S- it brakes with: estimated
  // again with the S- found there.
  //
  // The closing speed counts what u' still gains while its acceleration relative to u_d's is
  // brought to zero at the jerk bound: from a slower u' accelerating hard, the bound fell to
  // kBrakeEndShare of S- at the brake's end only once u' had passed u_d's, too late for the
  // landing (u 0.0025 past u_d on a random planar2 spline).
  double desired_ddu_min = bounds.ddx_min;
  const double du = std::max(now.dx, 0.0);
  const double relative_ddu = std::max(0.0, now.ddx - input.desired.ddu);
  const double closing = du + gain_while_levelling(relative_ddu, jerk_bound(bounds)) - input.desired.du;
  double decel = -bounds.ddx_min, brake_end_time = 0;
  for (int pass = 0; pass < kBrakeEndPasses && closing > 0; ++pass) {
    brake_end_time = catch_up_time(input.desired.u - now.x, closing, input.desired.ddu, decel);
    const double t = brake_end_time;
    const double end_speed = std::clamp(input.desired.du + input.desired.ddu * t, 0.0, du);
    const double end_u = std::max(now.x, input.desired.u + (input.desired.du + input.desired.ddu * t / 2) * t);
    const BoundsEstimate end = intervals_at(std::clamp(end_u, 0.0, path_->length()), end_speed, 0.0, effective_,
                                            kBoundsOnly, elsewhere_sample_);
    desired_ddu_min = std::max(desired_ddu_min, std::min(now.ddx, kBrakeEndShare * end.bounds.ddx_min));
    decel = -end.bounds.ddx_min;
  }
  // The filter lands on a reference it takes for a parabola; u_d's acceleration falling meanwhile
  // (u_d''' < 0) would put u_d behind the landing. So the reference is the parabola that
  // osculates u_d where the filter's three-sample landing ends, taken back to now: on u_d, the
  // landing is then u_d's own jerk (before, u rode |u_d'''| T^3 ahead of it). While u catches up
  // from behind, the reference also takes the acceleration u_d will have when the catch-up ends
  // (catch_up_time; osculating u_d there in position and speed as well left u 2.8e-5 past u_d on
  // puma560-torque: the reference moved ahead every period as the catch-up's end came nearer).
  const bool catching_up = now.x < input.desired.u && du > input.desired.du;
  filter::Reference desired{input.desired.u, input.desired.du, input.desired.ddu};
  if (input.desired.dddu < 0) {
    desired = filter::landing_reference({input.desired.u, input.desired.du, input.desired.ddu}, input.desired.dddu,
                                        3 * filter_.sample_time());
    if (catching_up) desired.ddr += input.desired.dddu * brake_end_time;
  }
  if (rest_version_ != effective_version_) {
    rest_ddu_min_ = intervals_at(path_->length(), 0.0, 0.0, effective_, kBoundsOnly, elsewhere_sample_).bounds.ddx_min;
    rest_version_ = effective_version_;
  }
  double rest_ddu_min = std::min(now.ddx, kBrakeEndShare * rest_ddu_min_);
  // Step 2: the filter follows whichever of u_d, the speed reference and rest at u_f asks for the
  // smallest jerk (the last keeps it from running past the end of the path), tried on copies;
  // during a catch-up, a step on u_d whose landing would pass it within kAimHorizon periods aims
  // that much behind it and is made again.
  // Step 3: anticipation. If the state that step leads to lies outside the intervals of that
  // state (bounds_at, with the disturbance as it will be then), R+ and S are narrowed to them and
  // step 2 is made again, at most kAnticipationSteps times. The filter keeps its bounds at the
  // sample it steps to, so a narrowing past the current state is a landing on it there (with the
  // jerk that needs, within U); narrowing never widens a bound.
  filter::JerkFilter chosen_filter = filter_;
  filter::Bounds chosen_bounds = bounds;
  filter::Sample sample;
  Landing speed_landing, upper_landing, lower_landing;
  // The aim from where the closing speed (u' with what it still gains, as for the brake's end
  // above) passes u_d's: from u' > u_d' only, a slower u' accelerating hard was aimed once it had
  // passed u_d' with u'' far above u_d'', too late to brake in time (u 8.8e-4 past u_d on a random
  // planar2 spline). (Not the reference's acceleration at the brake's end: taken from the closing
  // speed, it moved u_d's acceleration 0.49 s on while u was 2 u behind on iiwa7-jerk, 2.51 ->
  // 2.55 s.)
  const bool aim = closing > 0 && input.desired.u - now.x > kAimGap * path_->length() && input.desired.du > 0;
  double aimed_behind = aim ? aimed_behind_ : 0.0;  // [u]
  if (aimed_behind > 0) desired.r -= aimed_behind;
  bool braked_whole = false;
  // Where u_d stops if it keeps decelerating: of u_d alone, the same for every attempt below.
  const DesiredStop stop = desired.ddr < 0 ? desired_stop(input.desired) : DesiredStop{0, 0};
  for (int attempt = 0, aimed = 0;;) {
    filter::Bounds toward_desired = bounds, toward_rest = bounds;
    toward_desired.ddx_min = std::max(bounds.ddx_min, desired_ddu_min);
    toward_rest.ddx_min = std::max(bounds.ddx_min, rest_ddu_min);
    // Where u_d decelerates at least as hard as u may brake toward it, the filter cannot land on
    // its parabola by braking; taken as a parabola, u_d would also turn back after its apex, so
    // the filter brakes at its bound at once (puma560-torque2x: u' from 3.8 down to 1.0 while
    // 1.6 u behind u_d). u_d is monotone: it stops where its cubic does (the apex of its parabola
    // when its jerk is >= 0, which is short of where it stops). While u may brake no harder than
    // u_d, u_d - u is concave in time, so u stays behind u_d if it stays behind that stop: the
    // candidate is rest there.
    //
    // The candidate is rest there also where u_d stops before u, at its speed and S+, could reach
    // that stop: a landing on u_d's parabola would come after its apex, where the parabola turns
    // back and u_d does not. (Aimed at the parabola while u_d braked a little less hard than u
    // may, u 1 u behind u_d 0.05 s before u_d stopped braked at U- down to u'' = -47 u/s^2 and
    // lost 0.55 u/s on planar2-torque2x.)
    bool desired_stops = false;
    if (desired.ddr < 0) {
      const double reach = now.x + stop.time * (du + stop.time * std::max(bounds.ddx_max, 0.0) / 2);
      desired_stops = desired.ddr <= toward_desired.ddx_min || reach < stop.u;
    }
    const filter::Reference toward_u_d = desired_stops ? filter::Reference{stop.u, 0.0, 0.0} : desired;
    const filter::Reference candidates[] = {toward_u_d, speed_reference(now, bounds), {path_->length(), 0.0, 0.0}};
    const filter::Bounds* candidate_bounds[] = {&toward_desired, &bounds, &toward_rest};
    double smallest = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < 3; ++c) {
      filter::JerkFilter trial = filter_;
      filter::Sample s = trial.step(candidates[c], *candidate_bounds[c]);
      // (The filter's minimum-time landing can pass its reference: puma560-torque 4e-6 after a
      // catch-up. Aimed before the choice, whichever candidate is taken: following the target
      // speed also led into states from which u_d's landing passed it (planar2-jerk 4e-4). Only
      // while u_d moves (at rest on u_f, rest and u_d are one) and u is more than kAimGap behind
      // it (on u_d itself, rounding and the osculating reference re-aimed it every period).)
      while (c == 0 && aim && !desired_stops && aimed < kAimSteps) {
        double passed = pass_of_desired(trial, input.desired, aimed_behind, toward_desired);
        // (Short of u_d: the aim of the period before given back as far as it is short.)
        if (passed < -kAimTolerance * path_->length() && aimed_behind > 0) passed = std::max(passed, -aimed_behind);
        else if (!(passed > kAimTolerance * path_->length())) break;
        aimed_behind += passed;
        desired.r -= passed;
        ++aimed;
        trial = filter_;
        s = trial.step(desired, toward_desired);
      }
      if (s.jerk < smallest) {
        smallest = s.jerk;
        sample = s;
        chosen_filter = trial;
        chosen_bounds = *candidate_bounds[c];
      }
    }
    // A step from which even the fastest stop within the bounds passes u_f is made again with
    // the whole of S- toward u_d and rest, once: braking at their share, the landing onto rest
    // at u_f ran past it for good (puma560-torque2x without sensor noise: 3.8e-7 past u_f, the
    // share of S- at the brake's end falling from -16.8 to -15.7 u/s^2 over the last 8 periods).
    if (!braked_whole &&
        stops_past(chosen_filter.state(), bounds, path_->length(), kAimTolerance * path_->length(), filter_.sample_time())) {
      braked_whole = true;
      desired_ddu_min = rest_ddu_min = bounds.ddx_min;
      continue;
    }
    if (recovering_ || attempt == kAnticipationSteps) break;
    const filter::State& then = chosen_filter.state();
    next_lag_ = lag_a_ * (0.5 * (then.ddx - now.ddx));
    BoundsEstimate ahead = bounds_at(then, anticipated_, kBoundsOnly, next_state_sample_, FeedbackAt::next);
    // Where the anticipation (its disturbance, the feedback a period on) leaves no admissible
    // u'' there, the step still lands inside the intervals as the next sample will report them:
    // inside the estimator's fallback instead, u'' ran below the S- reported a period later on a
    // random iiwa 7 spline whose path cannot be held at rest (by 0.012 u/s^2 as S- rose to 0).
    if (has(ahead.status, kInfeasible)) {
      const BoundsEstimate reported = bounds_at(then, effective_, kBoundsOnly, next_state_sample_, FeedbackAt::now);
      if (!has(reported.status, kInfeasible)) ahead = reported;
    }
    const filter::Bounds& there = ahead.bounds;
    if (inside(then, there)) break;
    // Each narrowing aims at the landing whose own intervals hold it (a fixed point: the bound
    // there moves with where the state lands), solved by secants through the attempts so far.
    const auto margin = [](double bound) { return kAnticipationMargin * std::max(1.0, std::abs(bound)); };
    if (then.dx > there.dx_max) {
      bounds.dx_max = std::min(bounds.dx_max, speed_landing.aim(then.dx, there.dx_max) - margin(there.dx_max));
    }
    if (then.ddx > there.ddx_max) {
      bounds.ddx_max = std::min(bounds.ddx_max, upper_landing.aim(then.ddx, there.ddx_max) - margin(there.ddx_max));
    }
    if (then.ddx < there.ddx_min) {
      bounds.ddx_min = std::max(bounds.ddx_min, lower_landing.aim(then.ddx, there.ddx_min) + margin(there.ddx_min));
    }
    ++attempt;
  }
  arrive_or_hold(input.desired, now, bounds, chosen_filter, sample);
  // The state sent: the arrival sends rest on u_f instead of the current state, and the torque
  // the loop then commands is that of rest (taken as the current state's, a u'' off, it showed as
  // a disturbance of 1.5 N m at the arrival in profile_disturbance_test.cpp).
  last_state_ = sample.state;
  aimed_behind_ = aimed_behind;
  held_lag_ = lag_a_ * (0.5 * (chosen_filter.state().ddx - sample.state.ddx));  // the step taken
  filter_ = chosen_filter;
  bounds = chosen_bounds;
  unsigned flags = static_cast<unsigned>(status);
  if (recovering_) flags |= static_cast<unsigned>(BoundsStatus::recovering);
  if (disturbed_) flags |= static_cast<unsigned>(BoundsStatus::disturbed);
  // Reported: the intervals at the state of this sample, which (2.11) is about; the filter was
  // handed narrower ones, for the sample it steps to.
  return {{sample.state.x, sample.state.dx, sample.state.ddx, sample.jerk}, parameter_bounds(at_state_), flags};
}

}  // namespace tss::scaling
