#include "render/figure_renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "render_test_support.hpp"

namespace tss::render {
namespace {

bool near(Rgb8 pixel, Colour colour, int tolerance) {
  auto channel = [](float c) { return static_cast<int>(std::lround(c * 255.0f)); };
  return std::abs(pixel.r - channel(colour.r)) <= tolerance &&
         std::abs(pixel.g - channel(colour.g)) <= tolerance &&
         std::abs(pixel.b - channel(colour.b)) <= tolerance;
}

// Rows of the image crossed by a frame line over more than half the width: the top and
// bottom edges of each plot area.
std::vector<int> frame_rows(const Image& image, Colour frame) {
  std::vector<int> rows;
  for (int y = 0; y < image.height(); ++y) {
    int count = 0;
    for (int x = 0; x < image.width(); ++x) count += near(image.at(x, y), frame, 3) ? 1 : 0;
    if (count > image.width() / 2) rows.push_back(y);
  }
  return rows;
}

// Anti-aliased thin lines cover pixels partly: counts pixels that are colour blended with
// the white background at a coverage of at least one half.
int count_blended(const Image& image, int y0, int y1, Colour colour) {
  const float c[3] = {colour.r * 255.0f, colour.g * 255.0f, colour.b * 255.0f};
  int count = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const Rgb8 p = image.at(x, y);
      const float v[3] = {static_cast<float>(p.r), static_cast<float>(p.g), static_cast<float>(p.b)};
      float num = 0.0f;
      float den = 0.0f;
      for (int i = 0; i < 3; ++i) {
        num += (255.0f - v[i]) * (255.0f - c[i]);
        den += (255.0f - c[i]) * (255.0f - c[i]);
      }
      const float alpha = num / den;
      bool fits = alpha >= 0.5f;
      for (int i = 0; i < 3; ++i) fits = fits && std::abs(v[i] - (255.0f - alpha * (255.0f - c[i]))) < 12.0f;
      count += fits ? 1 : 0;
    }
  }
  return count;
}

int count_colour(const Image& image, int y0, int y1, Colour colour) {
  int count = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = 0; x < image.width(); ++x) count += near(image.at(x, y), colour, 40) ? 1 : 0;
  }
  return count;
}

struct Data {
  std::vector<double> t, wave, bound;
  explicit Data(std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const double ti = 18.0 * static_cast<double>(i) / static_cast<double>(n - 1);
      t.push_back(ti);
      wave.push_back(std::sin(ti) + 0.2 * std::sin(40.0 * ti));
      bound.push_back(ti < 6.4 ? 1.5 : 1.1);
    }
  }
};

const Colour kPanelColours[4] = {{1, 0, 0}, {0, 0.75f, 0}, {0, 0, 1}, {1, 0, 1}};
const Colour kBoundColour{1.0f, 0.6f, 0.0f};

Figure four_panels(const Data& data) {
  Figure figure;
  figure.x_label = "t [s]";
  const char* titles[4] = {"x", "dx", "ddx", "jerk"};
  for (int p = 0; p < 4; ++p) {
    Panel panel;
    panel.title = titles[p];
    panel.y_label = "[m]";
    panel.series.push_back({"filter", data.t, data.wave, kPanelColours[p]});
    panel.series.push_back({"max", data.t, data.bound, kBoundColour, LineStyle::bound});
    figure.panels.push_back(panel);
  }
  return figure;
}

TEST(FigureRenderer, DrawsOnePlotAreaPerPanelWithItsOwnLines) {
  OffscreenContext context;
  FigureStyle style;
  style.font_scale = 100;
  FigureRenderer renderer(context, 800, 800, style);
  const Data data(20000);  // more than mjMAXLINEPNT: goes through decimation
  const Image image = renderer.render(four_panels(data));
  ASSERT_EQ(image.width(), 800);
  ASSERT_EQ(image.height(), 800);
  EXPECT_EQ(image.at(2, 2), (Rgb8{255, 255, 255}));  // white paper background

  const std::vector<int> rows = frame_rows(image, style.frame);
  ASSERT_EQ(rows.size(), 8u);  // top and bottom edge of four plot areas
  std::vector<int> lefts;
  std::vector<int> rights;
  for (int p = 0; p < 4; ++p) {
    const int top = rows[static_cast<std::size_t>(2 * p)];
    const int bottom = rows[static_cast<std::size_t>(2 * p + 1)];
    EXPECT_GT(bottom - top, 100);
    for (int q = 0; q < 4; ++q) {
      const int count = count_colour(image, top + 1, bottom, kPanelColours[q]);
      if (q == p) {
        EXPECT_GT(count, 200) << "panel " << p;
      } else {
        EXPECT_EQ(count, 0) << "panel " << p << " shows colour " << q;
      }
    }
    EXPECT_GT(count_blended(image, top + 1, bottom, kBoundColour), 300);
    // Side edges, at mid height.
    const int mid = (top + bottom) / 2;
    int left = -1;
    int right = -1;
    for (int x = 0; x < image.width(); ++x) {
      if (near(image.at(x, mid), style.frame, 3)) {
        if (left < 0) left = x;
        right = x;
      }
    }
    lefts.push_back(left);
    rights.push_back(right);
  }
  // A shared x axis: the plot areas are aligned.
  for (int p = 1; p < 4; ++p) {
    EXPECT_EQ(lefts[static_cast<std::size_t>(p)], lefts[0]);
    EXPECT_EQ(rights[static_cast<std::size_t>(p)], rights[0]);
  }
}

// Largest difference of any channel of any pixel.
int max_difference(const Image& a, const Image& b) {
  int largest = 0;
  for (std::size_t i = 0; i < a.size_bytes(); ++i) {
    largest = std::max(largest, std::abs(a.data()[i] - b.data()[i]));
  }
  return largest;
}

// Later frames start from a cached copy of the axes and text; with multisampling the
// anti-aliased line edges over it may differ by a few levels from a fresh drawing.
TEST(FigureRenderer, CachedBackgroundMatchesAFreshDrawingAndFollowsChanges) {
  OffscreenContext context;
  const FigureStyle style{.font_scale = 100};
  FigureRenderer renderer(context, 400, 300, style);
  const Data data(500);
  Figure figure = four_panels(data);
  figure.panels.resize(2);
  figure.panels[1].series.push_back({"empty", {}, {}, {0, 0, 0}});
  const Image first = renderer.render(figure);
  const Image again = renderer.render(figure);
  ASSERT_EQ(first.size_bytes(), again.size_bytes());
  EXPECT_LE(max_difference(first, again), 12);
  EXPECT_GT(testing::grey_variance(first), 10.0);

  figure.panels[0].title = "a different title";
  figure.panels[1].y_range = AxisRange{-10.0, 10.0};
  const Image changed = renderer.render(figure);
  FigureRenderer fresh_renderer(context, 400, 300, style);
  const Image fresh = fresh_renderer.render(figure);
  EXPECT_LE(max_difference(changed, fresh), 12);
  EXPECT_GT(max_difference(changed, first), 100);
}

// A legend too long for the title row takes rows of its own above the plot area: no legend
// covers any plot area, where the lines are.
TEST(FigureRenderer, LegendsAreNeverDrawnOverAPlotArea) {
  OffscreenContext context;
  FigureRenderer renderer(context, 640, 480, FigureStyle{.font_scale = 100, .samples = 0});
  const Data data(500);
  Figure figure = four_panels(data);
  figure.panels.resize(2);
  figure.panels[1].title = "joint torques in their limits";
  for (int j = 1; j <= 6; ++j) {
    figure.panels[1].series.push_back({"j" + std::to_string(j), data.t, data.wave, kPanelColours[j % 4]});
  }
  renderer.render(figure);
  const std::vector<PixelRect>& plots = renderer.plot_areas();
  const std::vector<PixelRect>& legends = renderer.legend_areas();
  ASSERT_EQ(plots.size(), 2u);
  ASSERT_EQ(legends.size(), 2u);
  const PixelRect image{0, 0, 640, 480};
  for (std::size_t p = 0; p < 2; ++p) {
    EXPECT_GT(legends[p].width, 0) << p;
    EXPECT_GT(plots[p].height, 50) << p;
    EXPECT_GE(legends[p].left, 0);
    EXPECT_LE(legends[p].left + legends[p].width, image.width);
    EXPECT_GE(legends[p].bottom, plots[p].bottom + plots[p].height) << "legend " << p << " below its plot's top";
    for (std::size_t q = 0; q < 2; ++q) EXPECT_FALSE(overlaps(legends[p], plots[q])) << p << " over " << q;
  }
  // The short legend ends at the right of the title row, with the plot area; the long one
  // starts a row of its own at the plot area's left.
  EXPECT_EQ(legends[0].left + legends[0].width, plots[0].left + plots[0].width);
  EXPECT_EQ(legends[1].left, plots[1].left);
}

// Where two series coincide, the wider one is drawn first, beneath: both show whatever their
// order in the panel.
TEST(FigureRenderer, WiderLinesAreDrawnBeneathNarrowerOnes) {
  OffscreenContext context;
  FigureRenderer renderer(context, 400, 300, FigureStyle{.font_scale = 100, .samples = 0});
  const Data data(500);
  const Colour wide{1, 0, 0};
  const Colour narrow{0, 0, 1};
  for (const bool wide_first : {true, false}) {
    Figure figure;
    Panel panel;
    const Series a{"wide", data.t, data.wave, wide, LineStyle::solid, 3.0f};
    const Series b{"narrow", data.t, data.wave, narrow};
    panel.series = wide_first ? std::vector<Series>{a, b} : std::vector<Series>{b, a};
    panel.legend = false;
    figure.panels.push_back(panel);
    const Image image = renderer.render(figure);
    EXPECT_GT(count_colour(image, 0, image.height(), wide), 300) << wide_first;
    EXPECT_GT(count_colour(image, 0, image.height(), narrow), 300) << wide_first;
  }
}

TEST(FigureRenderer, RejectsBadFigures) {
  OffscreenContext context;
  FigureRenderer renderer(context, 400, 300, FigureStyle{.font_scale = 100});
  EXPECT_THROW(renderer.render(Figure{}), std::invalid_argument);

  const std::vector<double> x(10, 0.0);
  const std::vector<double> y(9, 0.0);
  Figure mismatched;
  mismatched.panels.push_back({"p", "", {{"s", x, y, {}}}, {}});
  EXPECT_THROW(renderer.render(mismatched), std::invalid_argument);

  Figure crowded;
  crowded.panels.push_back({"p", "", std::vector<Series>(101, Series{"", x, x, {}}), {}});
  EXPECT_THROW(renderer.render(crowded), std::invalid_argument);

  Figure tall;
  tall.panels.resize(20, Panel{"p", "", {{"s", x, x, {}}}, {}});
  EXPECT_THROW(renderer.render(tall), std::invalid_argument);

  EXPECT_THROW(FigureRenderer(context, 0, 10), std::invalid_argument);
  EXPECT_THROW(FigureRenderer(context, 10, 10, FigureStyle{.font_scale = 120}),
               std::invalid_argument);
}

TEST(Figure, FreezeRangesFixesTheCurrentExtents) {
  const Data data(100);
  Figure figure = four_panels(data);
  freeze_ranges(figure);
  ASSERT_TRUE(figure.x_range.has_value());
  EXPECT_DOUBLE_EQ(figure.x_range->min, 0.0);
  EXPECT_DOUBLE_EQ(figure.x_range->max, 18.0);
  ASSERT_TRUE(figure.panels[0].y_range.has_value());
  EXPECT_DOUBLE_EQ(figure.panels[0].y_range->max, 1.5);  // the bound is the highest
}

TEST(RenderFigure, OneOffConvenienceMatchesTheRenderer) {
  const Data data(300);
  const Figure figure = four_panels(data);
  const Image direct = render_figure(figure, 500, 600, FigureStyle{.font_scale = 100});
  OffscreenContext context;
  FigureRenderer renderer(context, 500, 600, FigureStyle{.font_scale = 100});
  const Image again = renderer.render(figure);
  ASSERT_EQ(direct.size_bytes(), again.size_bytes());
  EXPECT_TRUE(std::equal(direct.data(), direct.data() + direct.size_bytes(), again.data()));
}

}  // namespace
}  // namespace tss::render
