#include "plots/run_plots.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "io/interrupt.hpp"
#include "io/trace_columns.hpp"
#include "mujoco_model/mujoco_ptr.hpp"
#include "plots/filter_figures.hpp"
#include "plots/manipulator_figures.hpp"
#include "plots/style.hpp"
#include "render/png.hpp"
#include "render/run_video.hpp"

namespace tss::plots {

namespace col = io::trace_columns;

namespace {

// The video's plots: du/dt against R-, R+ and the joint torques mapped into their limits
// (one panel for any number of joints, so the plots keep the scene's height).
render::Figure manipulator_video_figure(ManipulatorColumns& columns) {
  render::Figure figure;
  figure.x_label = "t [s]";
  figure.panels.push_back(parameter_figure(columns.trace()).panels[1]);
  figure.panels.push_back(in_limits_panel(columns, JointQuantity::torque, "joint torques in their limits"));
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

}  // namespace

std::vector<std::filesystem::path> write_run_plots(RunTrace run, const scenario::Scenario& scenario,
                                                   const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> written;
  const auto filter_plots = [&](const scenario::FilterScenario&) {
    TraceColumns columns(run.trace);
    write_png(render::render_figure(filter_run_figure(columns), kPageWidth, kPageHeight, kPageStyle),
              dir / "filter.png", written);
  };
  const auto manipulator_plots = [&](const scenario::ManipulatorScenario& s) {
    ManipulatorColumns columns(run.trace, s, run.decimated);
    write_png(render::render_figure(parameter_figure(columns.trace()), kPageWidth, kPageHeight, kPageStyle),
              dir / "parameter.png", written);
    io::throw_if_interrupted();
    // One column per quantity, one row per joint; tall enough for every joint's panel.
    const int height = std::max(kPageHeight, 250 * static_cast<int>(columns.joints()));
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

std::filesystem::path write_run_video(RunTrace run, const scenario::Scenario& scenario,
                                      const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / "video.mp4";
  const double duration =
      run.trace.row_count() == 0 ? 0.0 : run.trace.at(run.trace.row_count() - 1, 0);
  const auto filter_video = [&](const scenario::FilterScenario&) {
    TraceColumns columns(run.trace);
    const render::FigureVideoSettings settings;
    render::write_figure_video(path, filter_run_figure(columns), duration, settings);
  };
  const auto manipulator_video = [&](const scenario::ManipulatorScenario& s) {
    ManipulatorColumns columns(run.trace, s, run.decimated);
    const render::Figure figure = manipulator_video_figure(columns);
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

}  // namespace tss::plots
