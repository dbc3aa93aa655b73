#include "scaling/bounds_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "scaling/interval.hpp"
#include "scaling/speed_cap.hpp"

namespace tss::scaling {

namespace {

// Treatment (b): keep every feasible value and always allow the reserve on the negative side,
// and a non-negative (acceleration) or the reserve (jerk) on the positive side.
void least_violation(const Interval& in, double reserve_low, double floor_high, double& low, double& high) {
  if (in.lo > in.hi) {
    // Empty: the constraints contradict each other; the span between their ends can be huge
    // and says nothing useful, so only the reserve is handed on (small effort either way).
    low = -reserve_low;
    high = floor_high;
    return;
  }
  low = std::min(in.lo, -reserve_low);
  high = std::max(in.hi, floor_high);
}

bool positive_finite(double x) { return x > 0 && std::isfinite(x); }

// One cap condition, c v^k + gamma v^2 + beta v <= budget (k = 2 or 3; gamma = 0 for k = 2), with
// the braking box [-s, 0] x [-w, w] scaled by a factor in [0, 1]: beta = beta_hold + factor
// beta_box, budget = budget_hold - factor budget_box (each of the box's terms is |coefficient| s or
// |coefficient| w, so both are affine in the factor).
struct Condition {
  double c, gamma, beta_hold, beta_box, budget_hold, budget_box;
  // 1, or less where the box would take more than BoundsEstimator::kReserveShare of the budget at
  // rest (then it takes that share).
  double box_factor() const {
    constexpr double share = BoundsEstimator::kReserveShare;
    return budget_box <= share * budget_hold ? 1.0 : share * budget_hold / budget_box;
  }
};

}  // namespace

BoundsEstimator::BoundsEstimator(Eigen::Index dof, const BoundsOptions& options) : dof_(dof), options_(options) {
  if (dof <= 0) throw std::invalid_argument("BoundsEstimator: dof must be positive");
  const BoundsOptions& o = options;
  if (!positive_finite(o.max_speed) || !positive_finite(o.max_acceleration) || !positive_finite(o.max_jerk) ||
      !positive_finite(o.braking_deceleration) || !positive_finite(o.jerk_reserve)) {
    throw std::invalid_argument("BoundsEstimator: every option must be positive and finite");
  }
  if (o.braking_deceleration > o.max_acceleration || o.jerk_reserve > o.max_jerk) {
    throw std::invalid_argument(
        "BoundsEstimator: braking_deceleration and jerk_reserve must not exceed max_acceleration and max_jerk");
  }
}

double BoundsEstimator::speed_cap(const PathPoint& p, const TorqueAlongPath& t, const JointLimits& lim,
                                  double ceiling) const {
  const double s = options_.braking_deceleration, w = options_.jerk_reserve;
  double cap = ceiling;
  // Each condition with its braking box shrunk to its share of the budget at rest; ignored if it
  // fails at rest even without the box.
  const auto quadratic = [&](const Condition& k) {
    if (k.budget_hold < 0) return;
    const double f = k.box_factor();
    cap = std::min(cap, speed_limit_quadratic(k.c, k.beta_hold + f * k.beta_box, k.budget_hold - f * k.budget_box, cap));
  };
  const auto cubic = [&](const Condition& k) {
    if (k.budget_hold < 0) return;
    const double f = k.box_factor();
    cap = std::min(cap, speed_limit_cubic(k.c, k.gamma, k.beta_hold + f * k.beta_box, k.budget_hold - f * k.budget_box, cap));
  };
  for (Eigen::Index i = 0; i < dof_; ++i) {
    const double df = p.df[i], ddf = p.ddf[i], dddf = p.dddf[i];
    const double a = t.a[i], b0 = t.b0[i], b1 = t.b1[i], b2 = t.b2[i], spread = t.spread[i];
    const double r0 = t.r0[i], r1 = t.r1[i], r1_ddu = t.r1_ddu[i], r2 = t.r2[i], r3 = t.r3[i];
    using std::abs;
    using std::max;
    quadratic({ddf, 0, 0, 0, lim.acceleration_max[i], max(0.0, -df) * s});
    quadratic({-ddf, 0, 0, 0, -lim.acceleration_min[i], max(0.0, df) * s});
    quadratic({b2, 0, b1, 0, lim.torque_max[i] - spread - b0, max(0.0, -a) * s});
    quadratic({-b2, 0, -b1, 0, b0 - lim.torque_min[i] - spread, max(0.0, a) * s});
    cubic({dddf, 0, 0, max(0.0, -3 * ddf) * s, lim.jerk_max[i], abs(df) * w});
    cubic({-dddf, 0, 0, max(0.0, 3 * ddf) * s, -lim.jerk_min[i], abs(df) * w});
    cubic({r3, r2, r1, max(0.0, -r1_ddu) * s, lim.torque_rate_max[i] - r0, abs(a) * w});
    cubic({-r3, -r2, -r1, max(0.0, r1_ddu) * s, r0 - lim.torque_rate_min[i], abs(a) * w});
  }
  return cap;
}

double BoundsEstimator::velocity_bound(const PathPoint& p, const JointLimits& lim) const {
  // With u' >= 0 only the side that f'_i's sign points to can bind.
  double r_max = options_.max_speed;
  for (Eigen::Index i = 0; i < dof_; ++i) {
    if (p.df[i] > 0) r_max = std::min(r_max, lim.velocity_max[i] / p.df[i]);
    if (p.df[i] < 0) r_max = std::min(r_max, lim.velocity_min[i] / p.df[i]);
  }
  return r_max;
}

double BoundsEstimator::speed_cap_at(const PathPoint& p, const TorqueAlongPath& t, const JointLimits& lim) const {
  return speed_cap(p, t, lim, velocity_bound(p, lim));
}

BoundsEstimate BoundsEstimator::estimate(const PathPoint& p, double du, double ddu, const TorqueAlongPath& t,
                                         const JointLimits& lim, SpeedCap cap) const {
  const Eigen::Index n = dof_;
  if (p.df.size() != n || p.ddf.size() != n || p.dddf.size() != n || t.a.size() != n || t.b.size() != n ||
      t.b_rate.size() != n || t.spread.size() != n || t.b0.size() != n || t.b1.size() != n || t.b2.size() != n ||
      t.r0.size() != n || t.r1.size() != n || t.r1_ddu.size() != n || t.r2.size() != n || t.r3.size() != n ||
      lim.velocity_max.size() != n ||
      lim.acceleration_min.size() != n || lim.acceleration_max.size() != n || lim.jerk_min.size() != n ||
      lim.jerk_max.size() != n || lim.torque_min.size() != n || lim.torque_max.size() != n ||
      lim.torque_rate_min.size() != n || lim.torque_rate_max.size() != n || lim.velocity_min.size() != n) {
    throw std::invalid_argument("BoundsEstimator::estimate: a vector does not have dof entries");
  }
  BoundsEstimate out;
  const double r_max = velocity_bound(p, lim);
  out.velocity_bound = r_max;
  out.speed_cap = cap == SpeedCap::compute ? speed_cap(p, t, lim, r_max) : r_max;
  if (out.speed_cap < r_max) out.status = out.status | BoundsStatus::velocity_capped;
  out.bounds.dx_min = 0;
  out.bounds.dx_max = out.speed_cap;

  // Acceleration and torque at the current u'.
  Interval acc{-options_.max_acceleration, options_.max_acceleration};
  for (Eigen::Index i = 0; i < n; ++i) {
    acc.intersect(p.df[i], p.ddf[i] * du * du, lim.acceleration_min[i], lim.acceleration_max[i]);
    acc.intersect(t.a[i], t.b[i], lim.torque_min[i] + t.spread[i], lim.torque_max[i] - t.spread[i]);
  }
  if (acc.lo <= acc.hi && acc.lo < 0 && acc.hi >= 0 && !acc.violated) {
    out.bounds.ddx_min = acc.lo;
    out.bounds.ddx_max = acc.hi;
  } else {
    out.status = out.status | BoundsStatus::acceleration_infeasible;
    least_violation(acc, options_.braking_deceleration, 0, out.bounds.ddx_min, out.bounds.ddx_max);
  }

  // Jerk and torque rate at the current (u', u'').
  Interval jerk{-options_.max_jerk, options_.max_jerk};
  for (Eigen::Index i = 0; i < n; ++i) {
    jerk.intersect(p.df[i], p.dddf[i] * du * du * du + 3 * p.ddf[i] * du * ddu, lim.jerk_min[i], lim.jerk_max[i]);
    jerk.intersect(t.a[i], t.b_rate[i], lim.torque_rate_min[i], lim.torque_rate_max[i]);
  }
  if (jerk.lo <= jerk.hi && jerk.lo < 0 && jerk.hi > 0 && !jerk.violated) {
    out.bounds.dddx_min = jerk.lo;
    out.bounds.dddx_max = jerk.hi;
  } else {
    out.status = out.status | BoundsStatus::jerk_infeasible;
    least_violation(jerk, options_.jerk_reserve, options_.jerk_reserve, out.bounds.dddx_min, out.bounds.dddx_max);
  }
  return out;
}

}  // namespace tss::scaling
