#include "plots/thesis_figures.hpp"

#include <memory>
#include <utility>

#include "plots/filter_figures.hpp"
#include "plots/manipulator_figures.hpp"
#include "plots/style.hpp"
#include "render/png.hpp"

namespace tss::plots {

namespace {

constexpr int kScalingColumnWidth = 950;
constexpr int kScalingHeight = 1200;
constexpr render::FigureStyle kScalingStyle{.font_scale = 100};

// The panels of one column of a ch.2 figure, pointing into columns.
render::Figure scaling_figure(ManipulatorColumns& columns, const std::string& label) {
  render::Figure figure;
  figure.x_label = "t [s]";
  const render::Figure parameter = parameter_figure(columns.trace());
  render::Panel u = parameter.panels[0];
  u.title = label + ": u_d and u";
  figure.panels.push_back(std::move(u));
  figure.panels.push_back(parameter.panels[1]);
  const std::pair<JointQuantity, const char*> quantities[] = {
      {JointQuantity::velocity, "joint velocities in their limits"},
      {JointQuantity::acceleration, "joint accelerations in their limits"},
      {JointQuantity::jerk, "joint jerks in their limits"},
      {JointQuantity::torque, "joint torques in their limits"}};
  for (const auto& [quantity, title] : quantities) {
    figure.panels.push_back(in_limits_panel(columns, quantity, title));
  }
  return figure;
}

}  // namespace

void write_filter_figure(const io::Trace& trace, const std::vector<std::string>& filters,
                         const std::string& jerk_title, const std::filesystem::path& out) {
  TraceColumns columns(trace);
  render::Figure figure = filter_run_figure(columns, filters);
  figure.panels.back().title = jerk_title;
  render::write_png(render::render_figure(figure, kPageWidth, kPageHeight, kPageStyle), out);
}

void write_scaling_figure(const std::vector<ScalingColumn>& columns, const std::filesystem::path& out) {
  std::vector<std::unique_ptr<ManipulatorColumns>> data;  // what the figures point into
  std::vector<render::Figure> figures;
  for (const ScalingColumn& column : columns) {
    data.push_back(std::make_unique<ManipulatorColumns>(column.trace, column.scenario));
    figures.push_back(scaling_figure(*data.back(), column.label));
  }
  if (figures.size() == 2) share_axes(figures[0], figures[1]);
  render::write_png(render_columns(figures, kScalingColumnWidth, kScalingHeight, kScalingStyle), out);
}

}  // namespace tss::plots
