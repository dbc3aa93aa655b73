#include "scaling/speed_profile.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "scaling/interval.hpp"

namespace tss::scaling {

namespace {

constexpr double kPrecision = 1e-9;     // of the top of a node's admissible x
constexpr double kWarmBracket = 0.01;   // share of an earlier value that brackets the new one

// One joint's constraints at a node: lo <= k_acc u'' + m_acc x <= hi for the acceleration, and
// lo <= a u'' + b x + d sqrt(x) + c <= hi for the torque.
struct JointRow {
  double df, ddf, acc_lo, acc_hi;
  double a, b, d, c, tau_lo, tau_hi;
};

// Narrows [lo, hi] by a fraction of its larger magnitude on each side.
void narrow(double lo, double hi, double margin, double& out_lo, double& out_hi) {
  const double m = margin * std::max(std::abs(lo), std::abs(hi));
  out_lo = lo + m;
  out_hi = hi - m;
}

// The joint velocity limits' top of x at a node: at the node and half-way to each neighbour (x
// is interpolated linearly between nodes, and a joint's f' peaking between two of them would
// leave the interpolation above its limit there). Made for nodes in falling order, the point
// half-way above node i is the one half-way below node i + 1, made the node before, where the two
// u are the same bit for bit (below_u_ starts as NaN, whose bits no u has).
class VelocityTop {
 public:
  VelocityTop(const path::Path& path, const PathDynamicsTable& table, const JointLimits& limits)
      : path_(path), table_(table), limits_(limits), below_(path.dof()), above_(path.dof()) {}

  double at(int i) {
    const double h = table_.spacing();
    const auto df_node = table_.df_at_node(i);
    double top = std::numeric_limits<double>::infinity();
    std::swap(above_, below_);
    const double above_u = below_u_;
    for (int side = -1; side <= 1; ++side) {
      if (side != 0) {
        const double u = std::clamp(table_.node(i) + side * h / 2, 0.0, path_.length());
        if (side < 0) {
          path_.evaluate(u, below_);
          below_u_ = u;
        } else if (std::bit_cast<std::uint64_t>(u) != std::bit_cast<std::uint64_t>(above_u)) {
          path_.evaluate(u, above_);
        }
      }
      const path::PathPoint& between = side < 0 ? below_ : above_;
      for (Eigen::Index j = 0; j < df_node.size(); ++j) {
        const double df = side == 0 ? df_node[j] : between.df[j];
        const double v = df > 0 ? limits_.velocity_max[j] : limits_.velocity_min[j];
        if (df != 0) top = std::min(top, (v / df) * (v / df));
      }
    }
    return top;
  }

 private:
  const path::Path& path_;
  const PathDynamicsTable& table_;
  const JointLimits& limits_;
  path::PathPoint below_, above_;
  double below_u_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace

std::vector<double> SpeedProfile::velocity_tops(const path::Path& path, const PathDynamicsTable& table,
                                                const JointLimits& limits, int first_node) {
  std::vector<double> tops(static_cast<std::size_t>(table.intervals()), 0.0);
  VelocityTop top(path, table, limits);
  for (int i = table.intervals() - 1; i >= first_node; --i) tops[static_cast<std::size_t>(i)] = top.at(i);
  return tops;
}

void SpeedProfile::compute(const path::Path& path, const PathDynamicsTable& table, const JointLimits& limits,
                           const std::vector<double>& speed_ceiling, const ProfileOptions& options,
                           int first_node) {
  VelocityTop top(path, table, limits);
  pass(table, limits, speed_ceiling, options, first_node, [&](int i) { return top.at(i); });
}

void SpeedProfile::compute(const PathDynamicsTable& table, const JointLimits& limits,
                           const std::vector<double>& speed_ceiling, const std::vector<double>& velocity_tops,
                           const ProfileOptions& options, int first_node) {
  pass(table, limits, speed_ceiling, options, first_node,
       [&](int i) { return velocity_tops[static_cast<std::size_t>(i)]; });
}

template <class VelocityTopAt>
void SpeedProfile::pass(const PathDynamicsTable& table, const JointLimits& limits,
                        const std::vector<double>& speed_ceiling, const ProfileOptions& options, int first_node,
                        VelocityTopAt&& velocity_top_at) {
  const Eigen::Index n = table.dof();
  const int last = table.intervals();
  const double h = table.spacing();
  spacing_ = h;
  xbar_.resize(static_cast<std::size_t>(last) + 1, 0.0);
  xbar_.back() = 0;
  infeasible_nodes_ = 0;
  std::vector<JointRow> rows(static_cast<std::size_t>(n));
  PathTorque t(n);
  const CoulombFriction* friction_model = table.friction();

  for (int i = last - 1; i >= first_node; --i) {
    const auto df_node = table.df_at_node(i);
    const auto ddf_node = table.ddf_at_node(i);
    table.at_node(i, t);
    const double ceiling = std::min(options.max_speed, speed_ceiling[static_cast<std::size_t>(i)]);
    // (The least of squares >= 0, the same whichever comes first.)
    const double x_top = std::min(ceiling * ceiling, velocity_top_at(i));
    for (Eigen::Index j = 0; j < n; ++j) {
      JointRow& r = rows[static_cast<std::size_t>(j)];
      r = {df_node[j], ddf_node[j], 0, 0, t.a[j], t.b[j], t.d[j], t.c[j], 0, 0};
      narrow(limits.acceleration_min[j], limits.acceleration_max[j], options.margin, r.acc_lo, r.acc_hi);
      narrow(limits.torque_min[j], limits.torque_max[j], options.margin, r.tau_lo, r.tau_hi);
    }
    const double next = xbar_[static_cast<std::size_t>(i) + 1];
    const auto feasible = [&](double x) {
      Interval ddu{std::max(-options.max_acceleration, -x / (2 * h)), std::min(options.max_acceleration, (next - x) / (2 * h))};
      const double speed = std::sqrt(x);
      for (std::size_t j = 0; j < rows.size(); ++j) {
        const JointRow& r = rows[j];
        // The joints' Coulomb friction at the joint's velocity f' u'.
        const double friction = friction_model ? friction_model->at(static_cast<Eigen::Index>(j), r.df * speed) : 0.0;
        ddu.intersect(r.df, r.ddf * x, r.acc_lo, r.acc_hi);
        ddu.intersect(r.a, r.b * x + r.d * speed + r.c + friction, r.tau_lo, r.tau_hi);
      }
      return ddu.feasible();
    };
    double x = 0;
    if (feasible(x_top)) {
      x = x_top;
    } else if (!feasible(0)) {
      ++infeasible_nodes_;
    } else {
      // Bisection between a feasible lo and an infeasible hi. The value an earlier call left at
      // this node (a profile made again after the disturbance moved a little) brackets the top
      // within kWarmBracket of it; where it does not, the whole range is searched.
      double lo = 0, hi = x_top;
      const double before = xbar_[static_cast<std::size_t>(i)];
      if (before > 0 && before < x_top) {
        const double near = kWarmBracket * before;
        if (feasible(before)) {
          lo = before;
          if (before + near < x_top && !feasible(before + near)) hi = before + near;
        } else {
          hi = before;
          if (feasible(before - near)) lo = before - near;
        }
      }
      while (hi - lo > kPrecision * hi) {
        const double mid = 0.5 * (lo + hi);
        (feasible(mid) ? lo : hi) = mid;
      }
      x = lo;
    }
    xbar_[static_cast<std::size_t>(i)] = x;
  }
}

double SpeedProfile::max_speed(double u) const {
  if (xbar_.size() < 2) return 0;
  const double s = u / spacing_;
  const auto last = static_cast<double>(xbar_.size() - 1);
  if (!(s < last)) return 0;
  const double clamped = std::max(s, 0.0);
  const auto i = static_cast<std::size_t>(clamped);
  const double w = clamped - static_cast<double>(i);
  return std::sqrt((1 - w) * xbar_[i] + w * xbar_[i + 1]);
}

}  // namespace tss::scaling
