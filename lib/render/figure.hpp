#pragma once
// Description of a figure: panels stacked top to bottom sharing one x axis, each with named
// line series. Plain data; render it with FigureRenderer (figure_renderer.hpp).
// Text is drawn with MuJoCo's ASCII bitmap font: other characters are shown as '?'.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace tss::render {

struct Colour {
  float r = 0.0f;  // 0..1
  float g = 0.0f;
  float b = 0.0f;
};

// solid: the data. bound: a limit, drawn beneath the data and wider than it, in a lighter
// colour of the caller's choice (see lighten()), so that data riding on a bound leave it
// visible on both sides (mjr_figure has no dashes).
enum class LineStyle { solid, bound };

struct Series {
  std::string name;            // legend entry; empty: not in the legend
  std::span<const double> x;   // time-ordered abscissae (e.g. s); the caller keeps them alive
  std::span<const double> y;   // same length as x
  Colour colour;
  LineStyle style = LineStyle::solid;
  // The line width as a multiple of its style's. Within a style wider lines are drawn first,
  // beneath narrower ones, so that series which coincide all stay visible; series of one width
  // are drawn in order, later ones on top.
  float width = 1.0f;
};

struct AxisRange {
  double min = 0.0;
  double max = 1.0;
};

struct Panel {
  std::string title;     // centred above the panel
  std::string y_label;   // e.g. units, written at the top left above the y tick labels
  std::vector<Series> series;  // at most 100 (mjMAXLINE)
  // The axis covers at least this range, widened to round ticks. Unset: fit all series.
  std::optional<AxisRange> y_range;
  // Names every series that has a name, outside the plot area: at the right of the title
  // row when it fits there, else in rows of its own between the title and the plot area.
  bool legend = true;
};

struct Figure {
  std::vector<Panel> panels;         // top to bottom
  std::string x_label;               // under the bottom panel, which alone shows x tick labels
  std::optional<AxisRange> x_range;  // shared by all panels. Unset: fit all series.
};

// A qualitative palette that reads well on white; index wraps around.
Colour palette(std::size_t index);

// Mixes colour toward white by amount in [0, 1].
Colour lighten(Colour colour, float amount);

// The smallest ranges holding every finite sample; nullopt when there is none.
std::optional<AxisRange> x_extent(const Figure& figure);
std::optional<AxisRange> y_extent(const Panel& panel);

// Fixes x_range and every panel's y_range to what the current data would give, so that
// rendering later with shorter spans (e.g. a growing trace in a video) keeps the axes still.
void freeze_ranges(Figure& figure);

}  // namespace tss::render
