#include "plots/manipulator_figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "io/trace_columns.hpp"
#include "plots/style.hpp"
#include "render/offscreen_context.hpp"

namespace tss::plots {

namespace col = io::trace_columns;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr JointQuantity kQuantities[] = {JointQuantity::velocity, JointQuantity::acceleration,
                                         JointQuantity::jerk, JointQuantity::torque,
                                         JointQuantity::torque_rate};

// The lower and upper limits on quantity, per joint.
std::pair<const Eigen::VectorXd&, const Eigen::VectorXd&> intervals(const scaling::JointLimits& limits,
                                                                    JointQuantity quantity) {
  switch (quantity) {
    case JointQuantity::velocity: return {limits.velocity_min, limits.velocity_max};
    case JointQuantity::acceleration: return {limits.acceleration_min, limits.acceleration_max};
    case JointQuantity::jerk: return {limits.jerk_min, limits.jerk_max};
    case JointQuantity::torque: return {limits.torque_min, limits.torque_max};
    case JointQuantity::torque_rate: break;
  }
  return {limits.torque_rate_min, limits.torque_rate_max};
}

std::size_t index(JointQuantity quantity) { return static_cast<std::size_t>(quantity); }

// Panel of quantity for one joint: the value against the limits in force.
render::Panel joint_panel(ManipulatorColumns& columns, JointQuantity quantity, long joint) {
  const JointQuantityInfo info = joint_quantity_info(quantity);
  const std::string number = std::to_string(joint + 1);
  render::Panel panel;
  panel.title = "joint " + number + " " + info.name;
  panel.y_label = info.unit;
  // Appended, not concatenated to a literal: GCC 12 warns falsely (-Wrestrict) on the latter.
  std::string name;
  if (quantity == JointQuantity::jerk) {
    name = "(";
    name += col::of_joint(col::ddq_des, joint + 1);
    name += ")'";
  } else {
    name = col::of_joint(info.column, joint + 1);
  }
  panel.series.push_back({name, columns.t(), columns.value(quantity, joint), render::palette(0)});
  panel.series.push_back(bound_series(Bound::upper, "upper", columns.t(), columns.upper(quantity, joint)));
  panel.series.push_back(bound_series(Bound::lower, "lower", columns.t(), columns.lower(quantity, joint)));
  return panel;
}

// A series unless every sample is non-finite (e.g. the bounds of a run without scaling).
void add_if_finite(render::Panel& panel, render::Series series) {
  if (std::any_of(series.y.begin(), series.y.end(), [](double y) { return std::isfinite(y); })) {
    panel.series.push_back(std::move(series));
  }
}

}  // namespace

std::string short_joint_name(long joint) {
  std::string name = std::to_string(joint + 1);
  name.insert(name.begin(), 'j');
  return name;
}

JointQuantityInfo joint_quantity_info(JointQuantity quantity) {
  switch (quantity) {
    case JointQuantity::velocity: return {"velocity", "[rad/s]", col::dq_des};
    case JointQuantity::acceleration: return {"acceleration", "[rad/s^2]", col::ddq_des};
    case JointQuantity::jerk: return {"jerk", "[rad/s^3]", ""};
    case JointQuantity::torque: return {"torque", "[N m]", col::tau};
    case JointQuantity::torque_rate: break;
  }
  return {"torque rate", "[N m/s]", col::dtau};
}

ManipulatorColumns::ManipulatorColumns(const io::Trace& trace,
                                       const scenario::ManipulatorScenario& scenario, bool jerk_from_column)
    : columns_(trace), joints_(static_cast<long>(scenario.dof())) {
  const std::span<const double> t = columns_[col::t];
  const std::size_t n = t.size();
  const double period = scenario.header.sample_time;
  for (long j = 0; j < joints_ && jerk_from_column; ++j) {
    const std::span<const double> dddq = columns_[col::of_joint(col::dddq_des, j + 1)];
    jerk_.emplace_back(dddq.begin(), dddq.end());
  }
  for (long j = 0; j < joints_ && !jerk_from_column; ++j) {
    const std::span<const double> ddq = columns_[col::of_joint(col::ddq_des, j + 1)];
    std::vector<double> jerk(n, kNaN);
    for (std::size_t k = 1; k < n; ++k) jerk[k] = (ddq[k] - ddq[k - 1]) / period;
    jerk_.push_back(std::move(jerk));
  }
  const std::size_t quantities = std::size(kQuantities);
  const auto joints = static_cast<std::size_t>(joints_);
  lower_.assign(quantities, std::vector<std::vector<double>>(joints, std::vector<double>(n)));
  upper_ = lower_;
  for (std::size_t k = 0; k < n; ++k) {
    const scaling::JointLimits& limits = scenario.limits.at(t[k]);
    for (const JointQuantity q : kQuantities) {
      const auto [lower, upper] = intervals(limits, q);
      for (std::size_t j = 0; j < joints; ++j) {
        lower_[index(q)][j][k] = lower[static_cast<Eigen::Index>(j)];
        upper_[index(q)][j][k] = upper[static_cast<Eigen::Index>(j)];
      }
    }
  }
  plus_one_.assign(n, 1.0);
  minus_one_.assign(n, -1.0);
}

std::span<const double> ManipulatorColumns::value(JointQuantity quantity, long joint) {
  if (quantity == JointQuantity::jerk) return jerk_[static_cast<std::size_t>(joint)];
  return columns_[col::of_joint(joint_quantity_info(quantity).column, joint + 1)];
}

std::span<const double> ManipulatorColumns::lower(JointQuantity quantity, long joint) const {
  return lower_[index(quantity)][static_cast<std::size_t>(joint)];
}

std::span<const double> ManipulatorColumns::upper(JointQuantity quantity, long joint) const {
  return upper_[index(quantity)][static_cast<std::size_t>(joint)];
}

std::span<const double> ManipulatorColumns::in_limits(JointQuantity quantity, long joint) {
  auto found = in_limits_.find({static_cast<int>(quantity), joint});
  if (found != in_limits_.end()) return found->second;
  const std::span<const double> v = value(quantity, joint);
  const std::span<const double> lo = lower(quantity, joint);
  const std::span<const double> hi = upper(quantity, joint);
  std::vector<double> mapped(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    mapped[k] = hi[k] > lo[k] ? (2 * v[k] - (hi[k] + lo[k])) / (hi[k] - lo[k]) : kNaN;
  }
  return in_limits_.emplace(std::pair{static_cast<int>(quantity), joint}, std::move(mapped))
      .first->second;
}

render::Figure parameter_figure(TraceColumns& columns) {
  const std::span<const double> t = columns[col::t];
  render::Figure figure;
  figure.x_label = "t [s]";
  render::Panel u;
  u.title = "time law u_d and parameter u";
  u.y_label = "[u]";
  // u_d wider, beneath u: without scaling the two coincide.
  u.series.push_back({col::u_d, t, columns[col::u_d], render::palette(7), render::LineStyle::solid, 2.0f});
  u.series.push_back({col::u, t, columns[col::u], render::palette(0)});
  figure.panels.push_back(std::move(u));

  struct Derivative {
    const char* title;
    const char* unit;
    const char* column;
    const char* lower;
    const char* upper;
  };
  const Derivative derivatives[] = {
      {"du/dt against R-, R+", "[u/s]", col::du, "R-", "R+"},
      {"d2u/dt2 against S-, S+", "[u/s^2]", col::ddu, "S-", "S+"},
      {"d3u/dt3 against U-, U+", "[u/s^3]", col::dddu, "U-", "U+"},
  };
  for (const Derivative& d : derivatives) {
    render::Panel panel;
    panel.title = d.title;
    panel.y_label = d.unit;
    const std::string column = d.column;
    panel.series.push_back({column, t, columns[column], render::palette(0)});
    add_if_finite(panel, bound_series(Bound::upper, d.upper, t, columns[col::bound_max(column)]));
    add_if_finite(panel, bound_series(Bound::lower, d.lower, t, columns[col::bound_min(column)]));
    figure.panels.push_back(std::move(panel));
  }
  return figure;
}

render::Figure joint_figure(ManipulatorColumns& columns, JointQuantity quantity) {
  render::Figure figure;
  figure.x_label = "t [s]";
  for (long j = 0; j < columns.joints(); ++j) figure.panels.push_back(joint_panel(columns, quantity, j));
  return figure;
}

render::Panel in_limits_panel(ManipulatorColumns& columns, JointQuantity quantity, std::string title) {
  render::Panel panel;
  panel.title = std::move(title);
  panel.y_label = "[-1, +1: limits]";
  const std::span<const double> t = columns.t();
  for (long j = 0; j < columns.joints(); ++j) {
    panel.series.push_back({short_joint_name(j), t, columns.in_limits(quantity, j),
                            render::palette(static_cast<std::size_t>(j))});
  }
  panel.series.push_back(bound_series(Bound::upper, "", t, columns.plus_one()));
  panel.series.push_back(bound_series(Bound::lower, "", t, columns.minus_one()));
  return panel;
}

void share_axes(render::Figure& a, render::Figure& b) {
  auto merge = [](std::optional<render::AxisRange> x, std::optional<render::AxisRange> y) {
    if (!x) return y;
    if (!y) return x;
    return std::optional<render::AxisRange>({std::min(x->min, y->min), std::max(x->max, y->max)});
  };
  a.x_range = b.x_range = merge(render::x_extent(a), render::x_extent(b));
  auto y_range = [](const render::Panel& panel) {
    return panel.y_range ? panel.y_range : render::y_extent(panel);
  };
  for (std::size_t p = 0; p < a.panels.size() && p < b.panels.size(); ++p) {
    a.panels[p].y_range = b.panels[p].y_range = merge(y_range(a.panels[p]), y_range(b.panels[p]));
  }
}

render::Image render_columns(const std::vector<render::Figure>& figures, int column_width,
                             int height, const render::FigureStyle& style) {
  render::OffscreenContext context;
  render::FigureRenderer renderer(context, column_width, height, style);
  render::Image out(column_width * static_cast<int>(figures.size()), height, {255, 255, 255});
  render::Image column;
  for (std::size_t i = 0; i < figures.size(); ++i) {
    renderer.render(figures[i], column);
    render::paste(out, column, column_width * static_cast<int>(i), 0);
  }
  return out;
}

}  // namespace tss::plots
