#include "plots/phase_plane_figure.hpp"

#include <algorithm>
#include <cstdio>

#include "plots/style.hpp"
#include "render/figure_renderer.hpp"
#include "render/png.hpp"

namespace tss::plots {

namespace {

std::string with_time(const simulation::PhaseCurve& curve, bool motion) {
  if (!motion) return curve.name;
  if (!curve.time) return curve.name + ": never at u_f";
  char time[32];
  std::snprintf(time, sizeof time, ": %.3f s", *curve.time);
  return curve.name + time;
}

}  // namespace

render::Figure phase_plane_figure(const simulation::PhasePlane& plane, const std::string& title) {
  render::Panel panel;
  panel.title = title;
  panel.y_label = "u' [u/s]";
  // References beneath the runs, which are drawn last so that they stay visible where they meet.
  double top = 0;
  const auto add = [&](const simulation::PhaseCurve& curve, std::size_t colour, render::LineStyle style) {
    if (curve.u.empty()) return;
    const bool motion = &curve != &plane.profile;
    panel.series.push_back({with_time(curve, motion), curve.u, curve.du, render::palette(colour), style});
    for (const double du : curve.du) top = std::max(top, du);
  };
  add(plane.time_law, 7, render::LineStyle::bound);
  add(plane.profile, 3, render::LineStyle::bound);
  add(plane.oracle, 2, render::LineStyle::solid);
  add(plane.uniform, 4, render::LineStyle::solid);
  for (std::size_t r = 0; r < plane.runs.size(); ++r) add(plane.runs[r], r, render::LineStyle::solid);
  // Room above the curves for the two rows of the legend.
  panel.y_range = render::AxisRange{0, 1.15 * top};
  render::Figure figure;
  figure.x_label = "u [u]";
  figure.panels.push_back(std::move(panel));
  return figure;
}

void write_phase_plane_figure(const simulation::PhasePlane& plane, const std::string& title,
                              const std::filesystem::path& out) {
  render::write_png(render::render_figure(phase_plane_figure(plane, title), kPageWidth + 200, kPageHeight, kPageStyle),
                    out);
}

}  // namespace tss::plots
