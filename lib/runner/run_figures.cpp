#include "runner/run_figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "io/interrupt.hpp"
#include "io/trace_columns.hpp"
#include "mujoco_model/mujoco_ptr.hpp"
#include "render/offscreen_context.hpp"
#include "render/png.hpp"
#include "render/run_video.hpp"
#include "scenario/yaml_map.hpp"

namespace tss::runner {

namespace col = io::trace_columns;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr JointQuantity kQuantities[] = {JointQuantity::velocity, JointQuantity::acceleration,
                                         JointQuantity::jerk, JointQuantity::torque,
                                         JointQuantity::torque_rate};

// PNGs are sized like a journal page figure: readable when shown at half size.
constexpr int kPlotWidth = 1200;
constexpr int kPlotHeight = 900;
constexpr render::FigureStyle kPlotStyle{.font_scale = 150};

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


const render::Colour kUpper = render::lighten(render::palette(3), 0.3f);
const render::Colour kLower = render::lighten(render::palette(4), 0.3f);

// Panel of quantity for one joint: the value against the limits in force.
render::Panel joint_panel(ManipulatorColumns& columns, JointQuantity quantity, long joint) {
  const JointQuantityInfo info = joint_quantity_info(quantity);
  const std::string number = std::to_string(joint + 1);
  render::Panel panel;
  panel.title = "joint " + number + " " + info.name;
  panel.y_label = info.unit;
  const std::string name = quantity == JointQuantity::jerk ? "(" + col::of_joint(col::ddq_des, joint + 1) + ")'"
                                                           : col::of_joint(info.column, joint + 1);
  panel.series.push_back({name, columns.t(), columns.value(quantity, joint), render::palette(0)});
  panel.series.push_back({"upper", columns.t(), columns.upper(quantity, joint), kUpper,
                          render::LineStyle::bound});
  panel.series.push_back({"lower", columns.t(), columns.lower(quantity, joint), kLower,
                          render::LineStyle::bound});
  return panel;
}

// The video's plots: du/dt against R-, R+ and the joint torques mapped into their limits
// (one panel for any number of joints, so the plots keep the scene's height).
render::Figure manipulator_video_figure(ManipulatorColumns& columns, std::span<const double> plus_one,
                                        std::span<const double> minus_one) {
  render::Figure figure;
  figure.x_label = "t [s]";
  figure.panels.push_back(parameter_figure(columns.trace()).panels[1]);
  render::Panel torques;
  torques.title = "joint torques in their limits";
  torques.y_label = "[-1, +1: limits]";
  for (long j = 0; j < columns.joints(); ++j) {
    torques.series.push_back({short_joint_name(j), columns.t(),
                              columns.in_limits(JointQuantity::torque, j),
                              render::palette(static_cast<std::size_t>(j))});
  }
  torques.series.push_back({"", columns.t(), plus_one, kUpper, render::LineStyle::bound});
  torques.series.push_back({"", columns.t(), minus_one, kUpper, render::LineStyle::bound});
  figure.panels.push_back(std::move(torques));
  return figure;
}

// A camera that keeps the whole motion in view: aimed at the centre of the box holding every
// geom (planes excepted) at every tenth of the samples, far enough for the box's enclosing
// sphere to fit the vertical field of view, from the model's default azimuth and elevation.
render::CameraView motion_camera(const mjModel& model, const std::vector<std::span<const double>>& q) {
  const mujoco_model::DataPtr data = mujoco_model::make_data(model);
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL};
  double hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  const std::size_t samples = q.empty() ? 0 : q.front().size();
  const std::size_t every = std::max<std::size_t>(1, samples / 10);
  for (std::size_t k = 0; k < samples; k += every) {
    for (std::size_t j = 0; j < q.size(); ++j) data->qpos[model.jnt_qposadr[j]] = q[j][k];
    mj_kinematics(&model, data.get());
    for (int g = 0; g < model.ngeom; ++g) {
      if (model.geom_type[g] == mjGEOM_PLANE) continue;
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], data->geom_xpos[3 * g + a] - model.geom_rbound[g]);
        hi[a] = std::max(hi[a], data->geom_xpos[3 * g + a] + model.geom_rbound[g]);
      }
    }
  }
  render::CameraView camera;
  camera.azimuth = model.vis.global.azimuth;
  camera.elevation = model.vis.global.elevation;
  if (!(lo[0] <= hi[0])) return camera;
  double radius = 0;
  for (int a = 0; a < 3; ++a) {
    camera.lookat[static_cast<std::size_t>(a)] = 0.5 * (lo[a] + hi[a]);
    radius += 0.25 * (hi[a] - lo[a]) * (hi[a] - lo[a]);
  }
  const double half_fov = 0.5 * model.vis.global.fovy * mjPI / 180.0;
  camera.distance = 1.05 * std::sqrt(radius) / std::sin(half_fov);
  return camera;
}

void write_png(const render::Image& image, const std::filesystem::path& path,
               std::vector<std::filesystem::path>& written) {
  render::write_png(image, path);
  written.push_back(path);
}

// Fits the y axis to the data (the first series), widened toward the bounds by at most half
// the data's magnitude: a bound far from the data (e.g. a speed cap the run never nears) is
// drawn clipped at the axis instead of flattening the data.
void focus_on_data(render::Panel& panel) {
  render::Panel data;
  data.series.assign(panel.series.begin(), panel.series.begin() + 1);
  const std::optional<render::AxisRange> own = render::y_extent(data);
  const std::optional<render::AxisRange> all = render::y_extent(panel);
  if (!own || !all) return;
  const double margin = 0.5 * std::max({std::abs(own->min), std::abs(own->max), 1e-9});
  panel.y_range = render::AxisRange{std::max(all->min, own->min - margin),
                                    std::min(all->max, own->max + margin)};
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

void add_if_finite(render::Panel& panel, render::Series series) {
  if (std::any_of(series.y.begin(), series.y.end(), [](double y) { return std::isfinite(y); })) {
    panel.series.push_back(std::move(series));
  }
}

render::Figure parameter_figure(render::TraceColumns& columns) {
  const std::span<const double> t = columns[col::t];
  render::Figure figure;
  figure.x_label = "t [s]";
  render::Panel u;
  u.title = "time law u_d and parameter u";
  u.y_label = "[u]";
  u.series.push_back({col::u_d, t, columns[col::u_d], render::palette(7)});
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
    add_if_finite(panel, {d.upper, t, columns[col::bound_max(column)], kUpper, render::LineStyle::bound});
    add_if_finite(panel, {d.lower, t, columns[col::bound_min(column)], kLower, render::LineStyle::bound});
    focus_on_data(panel);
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

std::vector<std::filesystem::path> write_run_plots(const ScenarioRun& run, const scenario::Scenario& scenario,
                                                   const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> written;
  const auto filter_plots = [&](const scenario::FilterScenario&) {
    render::TraceColumns columns(run.trace);
    write_png(render::render_figure(render::filter_run_figure(columns), kPlotWidth, kPlotHeight,
                                    kPlotStyle),
              dir / "filter.png", written);
  };
  const auto manipulator_plots = [&](const scenario::ManipulatorScenario& s) {
    ManipulatorColumns columns(run.trace, s, run.decimated);
    write_png(render::render_figure(parameter_figure(columns.trace()), kPlotWidth, kPlotHeight,
                                    kPlotStyle),
              dir / "parameter.png", written);
    io::throw_if_interrupted();
    // One column per quantity, one row per joint; tall enough for every joint's panel.
    const int height = std::max(kPlotHeight, 250 * static_cast<int>(columns.joints()));
    const render::FigureStyle style{.font_scale = 100};
    write_png(render_columns({joint_figure(columns, JointQuantity::velocity),
                              joint_figure(columns, JointQuantity::acceleration),
                              joint_figure(columns, JointQuantity::jerk)},
                             600, height, style),
              dir / "joints.png", written);
    io::throw_if_interrupted();
    write_png(render_columns({joint_figure(columns, JointQuantity::torque),
                              joint_figure(columns, JointQuantity::torque_rate)},
                             700, height, style),
              dir / "torques.png", written);
  };
  std::visit(scenario::Overloaded{filter_plots, manipulator_plots}, scenario);
  return written;
}

std::filesystem::path write_run_video(const ScenarioRun& run, const scenario::Scenario& scenario,
                                      const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / "video.mp4";
  const double duration =
      run.trace.row_count() == 0 ? 0.0 : run.trace.at(run.trace.row_count() - 1, 0);
  const auto filter_video = [&](const scenario::FilterScenario&) {
    render::TraceColumns columns(run.trace);
    const render::FigureVideoSettings settings;
    render::write_figure_video(path, render::filter_run_figure(columns), duration, settings);
  };
  const auto manipulator_video = [&](const scenario::ManipulatorScenario& s) {
    ManipulatorColumns columns(run.trace, s, run.decimated);
    const std::vector<double> plus_one(run.trace.row_count(), 1.0);
    const std::vector<double> minus_one(run.trace.row_count(), -1.0);
    const render::Figure figure = manipulator_video_figure(columns, plus_one, minus_one);
    // qpos of each joint at t: the sample at or just before t (samples are T apart).
    const std::span<const double> t = columns.t();
    std::vector<std::span<const double>> q;
    for (long j = 0; j < columns.joints(); ++j) q.push_back(columns.trace()[col::of_joint(col::q, j + 1)]);
    const mjModel& model = *s.model;
    render::RunVideoSettings settings;
    settings.camera = motion_camera(model, q);
    render::write_run_video(path, model, figure, duration,
                            [&](double time, mjData& data) {
                              const auto after = std::upper_bound(t.begin(), t.end(), time + 1e-9);
                              const auto k = static_cast<std::size_t>(
                                  std::max<std::ptrdiff_t>(0, after - t.begin() - 1));
                              for (std::size_t j = 0; j < q.size(); ++j) {
                                data.qpos[model.jnt_qposadr[j]] = q[j][k];
                              }
                            },
                            settings);
  };
  std::visit(scenario::Overloaded{filter_video, manipulator_video}, scenario);
  return path;
}

}  // namespace tss::runner
