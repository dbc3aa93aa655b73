#pragma once
// Draws a Figure (figure.hpp) off-screen with mjr_figure: one viewport per panel, stacked
// top to bottom over the full image width, with a shared x axis, round tick labels, and a
// light paper-like look (white background, dark text, light grid, framed plot areas).

#include <memory>
#include <string>
#include <vector>

#include "render/axis_ticks.hpp"
#include "render/decimate.hpp"
#include "render/figure.hpp"
#include "render/image.hpp"
#include "render/offscreen_context.hpp"

struct mjrContext_;
struct mjvFigure_;

namespace tss::render {

struct FigureStyle {
  int font_scale = 150;           // mjtFontScale percent: 50, 100, 150, 200, 250 or 300
  float line_width = 2.0f;        // px, LineStyle::solid
  float bound_line_width = 4.5f;  // px, LineStyle::bound: wider than the data, drawn beneath it
  Colour background{1.0f, 1.0f, 1.0f};
  Colour text{0.1f, 0.1f, 0.1f};
  Colour grid{0.86f, 0.86f, 0.86f};
  Colour frame{0.35f, 0.35f, 0.35f};
  int samples = 4;  // multisampling (anti-aliased lines), 0 to disable
};

// A rectangle of an image in pixels, from its bottom left corner (OpenGL's rows, bottom up).
struct PixelRect {
  int left = 0;
  int bottom = 0;
  int width = 0;
  int height = 0;
};

// Whether a and b share a pixel.
bool overlaps(const PixelRect& a, const PixelRect& b);

class FigureRenderer {
 public:
  // Images are width x height pixels. context must outlive the renderer.
  // Throws std::invalid_argument on a bad size or font scale, std::runtime_error if MuJoCo
  // cannot build its rendering context.
  FigureRenderer(const OffscreenContext& context, int width, int height, FigureStyle style = {});
  ~FigureRenderer();
  FigureRenderer(const FigureRenderer&) = delete;
  FigureRenderer& operator=(const FigureRenderer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  // Draws figure into out (resized to width x height). Long series are decimated with
  // decimate_min_max to mjMAXLINEPNT points. Axes, text and legends are drawn once and reused
  // while they stay the same (as in a video with fixed ranges); with multisampling, line edges
  // over the reused copy may differ by a few levels of 255. A legend with more rows than fit
  // above a panel's plot area shows the entries that fit. Throws std::invalid_argument if a
  // panel has more than mjMAXLINE series or a series' x and y differ in length, or if the
  // figure has no panels or more panels than fit (each needs several text lines of height).
  void render(const Figure& figure, Image& out);
  Image render(const Figure& figure);

  // Of the last render, per panel: the plot area (every line is drawn in it) and the box the
  // legend takes (empty: no legend). Legends never cover a plot area.
  const std::vector<PixelRect>& plot_areas() const { return plot_areas_; }
  const std::vector<PixelRect>& legend_areas() const { return legend_areas_; }

 private:
  int text_width(const std::string& text) const;
  float line_width(const Series& series) const;  // px
  int legend_entry_width(const Series& series) const;
  // Rows the named series of panel take when wrapped at max_width; widest: the widest row.
  int legend_rows(const Panel& panel, int max_width, int& widest) const;
  // Draws panel's legend in rows of at most max_width, the first with its top at top, from
  // left; at most max_rows rows. Returns the box it took.
  PixelRect draw_legend(const Panel& panel, int left, int top, int max_width, int max_rows);
  void static_key(const Figure& figure, const AxisTicks& x_ticks);

  const OffscreenContext& context_;
  int width_;
  int height_;
  FigureStyle style_;
  std::unique_ptr<mjrContext_> gl_;
  std::unique_ptr<mjvFigure_> figure_;   // ~0.8 MB of line storage, reused per panel
  std::vector<PlotPoint> points_;        // decimation scratch
  std::vector<unsigned char> bottom_up_;

  // Per render: each panel's y ticks, and of the drawn background, each plot area and
  // legend box.
  std::vector<AxisTicks> y_ticks_;
  std::vector<PixelRect> plot_areas_;
  std::vector<PixelRect> legend_areas_;
  // The background without lines, bottom-up as mjr_drawPixels takes it, and what it shows.
  std::vector<unsigned char> background_;
  std::string background_key_;
  std::string key_;
};

// One-off convenience: creates its own OffscreenContext and FigureRenderer.
Image render_figure(const Figure& figure, int width, int height, const FigureStyle& style = {});

}  // namespace tss::render
