#include "plots/filter_figures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/figure_renderer.hpp"

namespace tss::plots {
namespace {

// A filter-scenario trace (docs/contracts.md#filter-trace-columns) with two filters and a bound change.
io::Trace filter_trace() {
  std::vector<std::string> columns = {"t", "r", "dr", "ddr", "dx_min", "dx_max", "ddx_min",
                                      "ddx_max", "dddx_min", "dddx_max"};
  for (const char* f : {"proposed", "baseline"}) {
    for (const char* q : {".x", ".dx", ".ddx", ".dddx"}) columns.push_back(std::string(f) + q);
  }
  io::Trace trace(columns);
  for (int i = 0; i <= 3000; ++i) {
    const double t = 1e-3 * i;
    const double s = std::sin(t);
    const double c = std::cos(t);
    const double late = t < 1.2 ? 0.0 : 1.0;
    trace.add_row(std::vector<double>{t, s, c, -s, -1.0, 0.65 - 0.09 * late, -2.0 + 0.2 * late,
                                      1.6 - 0.3 * late, -5.0 - 2 * late, 5.0 + 2 * late,
                                      s, c, -s, -c, 0.9 * s, 0.9 * c, -0.9 * s, -0.9 * c});
  }
  return trace;
}

TEST(TraceFigures, FindsTheFiltersInColumnOrder) {
  EXPECT_EQ(trace_filters(filter_trace()), (std::vector<std::string>{"proposed", "baseline"}));
}

TEST(TraceFigures, FilterRunFigureHasTheFourQuantitiesWithBounds) {
  const io::Trace trace = filter_trace();
  TraceColumns columns(trace);
  const render::Figure figure = filter_run_figure(columns);
  ASSERT_EQ(figure.panels.size(), 4u);
  // reference + 2 filters (+ 2 bounds below the position panel)
  EXPECT_EQ(figure.panels[0].series.size(), 3u);
  EXPECT_EQ(figure.panels[1].series.size(), 5u);
  EXPECT_EQ(figure.panels[2].series.size(), 5u);
  EXPECT_EQ(figure.panels[3].series.size(), 4u);  // no reference jerk
  const render::Series& upper = figure.panels[1].series[3];
  EXPECT_EQ(upper.style, render::LineStyle::bound);
  ASSERT_EQ(upper.y.size(), trace.row_count());
  EXPECT_DOUBLE_EQ(upper.y.front(), 0.65);
  EXPECT_DOUBLE_EQ(upper.y.back(), 0.56);
  EXPECT_EQ(figure.panels[3].series[0].name, "proposed");
  EXPECT_DOUBLE_EQ(figure.panels[3].series[1].y[0], -0.9);  // baseline.dddx at t = 0

  const render::Image image = render::render_figure(figure, 900, 800, render::FigureStyle{.font_scale = 100});
  EXPECT_EQ(image.width(), 900);
}

TEST(TraceFigures, MissingColumnsAreNamed) {
  io::Trace trace({"t", "r"});
  trace.add_row(std::vector<double>{0.0, 1.0});
  TraceColumns columns(trace);
  try {
    filter_run_figure(columns, {"proposed"});
    FAIL() << "expected std::out_of_range";
  } catch (const std::out_of_range& error) {
    EXPECT_NE(std::string(error.what()).find("proposed.x"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace tss::plots
