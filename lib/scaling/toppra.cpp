#include "scaling/toppra.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

namespace tss::scaling {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Largest x [u^2/s^2] searched when no velocity limit caps it; beyond it x counts as unbounded.
constexpr double kUnbounded = 1e200;
constexpr double kRelativeTolerance = 1e-12;

// One constraint at a grid point: a ü + b x + s sqrt(x) + f min(1, k sqrt(x)) <= r (f, k: a
// joint's Coulomb friction F sat(f' u' / v) on this side, k = |f'| / v).
struct Row {
  double a, b, s, r, f = 0, k = 0;
};

struct GridPoint {
  std::vector<Row> rows;  // s = the damping coefficient, either sign
  double x_cap = kInf;    // velocity limits: x <= x_cap
};

// The ü interval [low, high] the rows with a != 0 allow at x, and the largest violation
// (b x + s sqrt(x) - r) of the rows without ü.
struct Admissible {
  double low, high, other;
};

Admissible admissible(const std::vector<Row>& rows, double x) {
  Admissible out{-kInf, kInf, -kInf};
  const double sx = std::sqrt(x);
  for (const Row& row : rows) {
    const double rest = row.r - row.b * x - row.s * sx - row.f * std::min(1.0, row.k * sx);
    if (row.a > 0) {
      out.high = std::min(out.high, rest / row.a);
    } else if (row.a < 0) {
      out.low = std::max(out.low, rest / row.a);
    } else {
      out.other = std::max(out.other, -rest);
    }
  }
  return out;
}

// The set {x in [0, cap] : violation(x) <= 0} of a convex violation, as [lo, hi] (hi = kInf when
// unbounded), or nothing when empty. Bisection keeps the feasible end, so both ends are feasible.
template <class Violation>
std::optional<std::pair<double, double>> feasible_interval(const Violation& violation, double cap) {
  double top = cap;
  if (!(top < kUnbounded)) {
    // Double until past both the feasible set and the minimiser (violation positive and rising).
    double previous = violation(0.0);
    for (top = 1; top < kUnbounded; top *= 2) {
      const double v = violation(top);
      if (v > 0 && v >= previous) break;
      previous = v;
    }
    top = std::min(top, kUnbounded);
  }
  double inside = 0;
  if (violation(0.0) > 0) {
    // Golden section towards the minimiser; any point with violation <= 0 will do.
    const double ratio = 0.5 * (std::sqrt(5.0) - 1);
    double a = 0, b = top;
    bool found = false;
    for (int k = 0; k < 400 && !found; ++k) {
      const double c = b - ratio * (b - a), d = a + ratio * (b - a);
      const double vc = violation(c), vd = violation(d);
      if (vc <= 0 || vd <= 0) {
        inside = vc <= 0 ? c : d;
        found = true;
      } else if (vc < vd) {
        b = d;
      } else {
        a = c;
      }
      if (b - a <= kRelativeTolerance * b) break;
    }
    if (!found) return std::nullopt;
  }
  // Largest feasible x in [inside, top] and smallest in [0, inside], each to kRelativeTolerance.
  const auto bisect = [&](double feasible, double infeasible) {
    for (int k = 0; k < 1100 && std::abs(infeasible - feasible) > kRelativeTolerance * std::max(feasible, infeasible);
         ++k) {
      const double m = 0.5 * (feasible + infeasible);
      if (m == feasible || m == infeasible) break;
      (violation(m) <= 0 ? feasible : infeasible) = m;
    }
    return feasible;
  };
  const double lo = inside > 0 ? bisect(inside, 0.0) : 0.0;
  double hi = violation(top) <= 0 ? top : bisect(inside, top);
  if (hi >= kUnbounded) hi = kInf;
  return std::make_pair(lo, hi);
}

// The rows of one pass: convex rows (s <= 0, f <= 0) as they are; in a non-convex one the term
// s sqrt(x) (s > 0) or f min(1, k sqrt(x)) (f > 0) dropped (relaxed) or replaced by a tangent
// (conservative): of sqrt at x_ref, and of min(1, k sqrt(x)), which is 1 where k sqrt(x_ref) >= 1.
std::vector<Row> pass_rows(const std::vector<Row>& raw, std::optional<double> x_ref) {
  std::vector<Row> out;
  out.reserve(raw.size());
  const double t = x_ref ? std::sqrt(*x_ref) : 0.0;  // sqrt(x) <= t / 2 + x / (2 t)
  for (Row row : raw) {
    if (row.s > 0) {
      if (x_ref) {
        row.b += row.s / (2 * t);
        row.r -= row.s * t / 2;
      }
      row.s = 0;
    }
    if (row.f > 0) {
      if (x_ref && row.k * t >= 1) {
        row.r -= row.f;
      } else if (x_ref) {
        row.b += row.f * row.k / (2 * t);
        row.r -= row.f * row.k * t / 2;
      }
      row.f = 0;
    }
    out.push_back(row);
  }
  return out;
}

struct Pass {
  ToppraStatus status = ToppraStatus::ok;
  std::size_t failed_index = 0;
  std::vector<double> lo, hi, x, ddu, mvc;
  double time = kInf;
};

Pass solve(const std::vector<std::vector<Row>>& rows, const std::vector<GridPoint>& points, double delta) {
  const std::size_t n = rows.size() - 1;  // intervals
  const double two_delta = 2 * delta;
  Pass p;
  p.lo.assign(n + 1, 0);
  p.hi.assign(n + 1, 0);
  p.mvc.assign(n + 1, 0);
  const auto fail = [&](ToppraStatus status, std::size_t i) {
    p.status = status;
    p.failed_index = i;
    return p;
  };
  for (std::size_t i = 0; i <= n; ++i) {
    const auto alone = [&](double x) {
      const Admissible e = admissible(rows[i], x);
      return std::max(e.low - e.high, e.other);
    };
    const auto set = feasible_interval(alone, points[i].x_cap);
    if (!set) return fail(ToppraStatus::infeasible_state, i);
    p.mvc[i] = set->second;
  }
  // K_N = {0}: at rest at the end.
  if (feasible_interval([&](double x) {
        const Admissible e = admissible(rows[n], x);
        return std::max(e.low - e.high, e.other);
      }, 0.0) == std::nullopt) {
    return fail(ToppraStatus::uncontrollable, n);
  }
  for (std::size_t i = n; i-- > 0;) {
    const double next_lo = p.lo[i + 1], next_hi = p.hi[i + 1];
    const auto violation = [&](double x) {
      const Admissible e = admissible(rows[i], x);
      const double low = std::max(e.low, (next_lo - x) / two_delta);
      const double high = std::min(e.high, (next_hi - x) / two_delta);
      return std::max(low - high, e.other);
    };
    const auto set = feasible_interval(violation, points[i].x_cap);
    if (!set) return fail(ToppraStatus::uncontrollable, i);
    p.lo[i] = set->first;
    p.hi[i] = set->second;
  }
  if (p.lo[0] > 0) return fail(ToppraStatus::uncontrollable, 0);

  // Forward: the largest ü that stays controllable; the clamp only absorbs rounding.
  p.x.assign(n + 1, 0);
  p.ddu.assign(n, 0);
  double time = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double high = std::min(admissible(rows[i], p.x[i]).high, (p.hi[i + 1] - p.x[i]) / two_delta);
    p.x[i + 1] = std::clamp(p.x[i] + two_delta * high, p.lo[i + 1], p.hi[i + 1]);
    p.ddu[i] = (p.x[i + 1] - p.x[i]) / two_delta;
    time += two_delta / (std::sqrt(p.x[i]) + std::sqrt(p.x[i + 1]));
  }
  p.time = time;
  return p;
}

Eigen::Index checked_dof(const path::Path& path, const scaling::DynamicsModel& model,
                         const scaling::JointLimits& limits) {
  const Eigen::Index n = path.dof();
  if (model.dof() != n) throw std::invalid_argument("toppra: the model and the path differ in size");
  for (const Eigen::VectorXd* v : {&limits.velocity_min, &limits.velocity_max, &limits.acceleration_min,
                                   &limits.acceleration_max, &limits.torque_min, &limits.torque_max}) {
    if (v->size() != n) throw std::invalid_argument("toppra: a limit vector differs in size from the path");
  }
  return n;
}

}  // namespace

ToppraResult toppra(const path::Path& path, scaling::DynamicsModel& model, const scaling::JointLimits& limits,
                    std::size_t intervals) {
  const Eigen::Index n = checked_dof(path, model, limits);
  if (intervals == 0) throw std::invalid_argument("toppra: at least one interval");
  const double delta = path.length() / static_cast<double>(intervals);

  ToppraResult result;
  result.u.resize(intervals + 1);
  std::vector<GridPoint> points(intervals + 1);
  path::PathPoint p(n);
  Eigen::MatrixXd M(n, n);
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(n), h0(n), h_plus(n), h_minus(n), minus_df(n);
  bool non_convex = false;
  const CoulombFriction* friction_model = model.joint_friction();
  for (std::size_t i = 0; i <= intervals; ++i) {
    result.u[i] = i == intervals ? path.length() : static_cast<double>(i) * delta;
    path.evaluate(result.u[i], p);
    model.mass_matrix(p.f, M);
    // h(f, f' v) = h2 v^2 + h1 v + h0 (Coriolis, damping, gravity), split by v = 0, +1, -1.
    minus_df = -p.df;
    model.bias(p.f, zero, h0);
    model.bias(p.f, p.df, h_plus);
    model.bias(p.f, minus_df, h_minus);
    const Eigen::VectorXd a = M * p.df;
    const Eigen::VectorXd b = M * p.ddf + 0.5 * (h_plus + h_minus) - h0;
    const Eigen::VectorXd d = 0.5 * (h_plus - h_minus);
    GridPoint& g = points[i];
    const auto add = [&g](double ra, double rb, double rs, double rr, double rf = 0, double rk = 0) {
      if (std::isfinite(rr)) g.rows.push_back({ra, rb, rs, rr, rf, rk});
    };
    for (Eigen::Index j = 0; j < n; ++j) {
      // The joint's Coulomb friction F sat(f' u' / v), which the commanded torque carries.
      const double friction = friction_model != nullptr && p.df[j] != 0
                                  ? std::copysign(friction_model->torque[j], p.df[j]) : 0.0;
      const double k = friction != 0 ? std::abs(p.df[j]) / friction_model->velocity : 0.0;
      add(p.df[j], p.ddf[j], 0, limits.acceleration_max[j]);
      add(-p.df[j], -p.ddf[j], 0, -limits.acceleration_min[j]);
      add(a[j], b[j], d[j], limits.torque_max[j] - h0[j], friction, k);
      add(-a[j], -b[j], -d[j], h0[j] - limits.torque_min[j], -friction, k);
      non_convex |= d[j] != 0 || friction != 0;
      const double v = p.df[j] > 0 ? limits.velocity_max[j] : limits.velocity_min[j];
      if (p.df[j] != 0 && std::isfinite(v)) g.x_cap = std::min(g.x_cap, (v / p.df[j]) * (v / p.df[j]));
    }
  }

  std::vector<std::vector<Row>> rows(intervals + 1);
  for (std::size_t i = 0; i <= intervals; ++i) rows[i] = pass_rows(points[i].rows, std::nullopt);
  Pass best = solve(rows, points, delta);
  result.time_relaxed = best.time;
  if (best.status == ToppraStatus::ok && non_convex) {
    // Tangents at the previous profile (floored: the tangent at 0 is vertical) until the time settles.
    Pass previous = best;
    for (int pass = 0; pass < 8; ++pass) {
      const double floor = 1e-12 * std::max(1.0, *std::max_element(previous.x.begin(), previous.x.end()));
      for (std::size_t i = 0; i <= intervals; ++i) {
        rows[i] = pass_rows(points[i].rows, std::max(previous.x[i], floor));
      }
      Pass current = solve(rows, points, delta);
      if (current.status != ToppraStatus::ok) {
        if (pass == 0) best = std::move(current);  // no conservative profile at all
        break;
      }
      const bool settled = std::abs(current.time - previous.time) <= 1e-9 * current.time;
      if (pass == 0 || current.time < best.time) best = current;
      if (settled) break;
      previous = std::move(current);
    }
  }
  result.status = best.status;
  result.failed_index = best.failed_index;
  if (best.status != ToppraStatus::ok) return result;
  result.x = std::move(best.x);
  result.ddu = std::move(best.ddu);
  result.x_controllable = std::move(best.hi);
  result.x_max_velocity = std::move(best.mvc);
  result.time = best.time;
  return result;
}

double constraint_excess(const path::Path& path, scaling::DynamicsModel& model, const scaling::JointLimits& limits,
                         double u, double x, double ddu) {
  const Eigen::Index n = checked_dof(path, model, limits);
  path::PathPoint p(n);
  path.evaluate(u, p);
  const Eigen::VectorXd dq = p.df * std::sqrt(x);
  const Eigen::VectorXd ddq = p.df * ddu + p.ddf * x;
  Eigen::VectorXd tau(n);
  model.inverse_dynamics(p.f, dq, ddq, tau);
  if (const CoulombFriction* friction = model.joint_friction()) {
    for (Eigen::Index j = 0; j < n; ++j) tau[j] += friction->at(j, dq[j]);
  }
  double worst = -kInf;
  const auto check = [&worst](double value, double lo, double hi) {
    double scale = 0;
    for (const double limit : {lo, hi}) {
      if (std::isfinite(limit)) scale = std::max(scale, std::abs(limit));
    }
    if (scale > 0) worst = std::max(worst, std::max(value - hi, lo - value) / scale);
  };
  for (Eigen::Index j = 0; j < n; ++j) {
    check(dq[j], limits.velocity_min[j], limits.velocity_max[j]);
    check(ddq[j], limits.acceleration_min[j], limits.acceleration_max[j]);
    check(tau[j], limits.torque_min[j], limits.torque_max[j]);
  }
  return worst;
}

double profile_excess(const path::Path& path, scaling::DynamicsModel& model, const scaling::JointLimits& limits,
                      const ToppraResult& result, Sampling where) {
  if (result.status != ToppraStatus::ok) throw std::invalid_argument("profile_excess: no profile");
  double worst = -kInf;
  for (std::size_t i = 0; i + 1 < result.u.size(); ++i) {
    const bool mid = where == Sampling::midpoints;
    const double u = mid ? 0.5 * (result.u[i] + result.u[i + 1]) : result.u[i];
    const double x = mid ? 0.5 * (result.x[i] + result.x[i + 1]) : result.x[i];
    worst = std::max(worst, constraint_excess(path, model, limits, u, x, result.ddu[i]));
  }
  return worst;
}

}  // namespace tss::scaling
