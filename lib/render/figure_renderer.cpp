#include "render/figure_renderer.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/axis_ticks.hpp"

namespace tss::render {
namespace {

constexpr const char* kModelName = "tss_figure.xml";

// mjr_makeContext needs a model: its offscreen buffer size and multisampling come from
// <visual>. An empty world loaded from memory is enough.
mjModel* make_canvas_model(int width, int height, int samples) {
  const std::string xml = "<mujoco><visual><global offwidth=\"" + std::to_string(width) +
                          "\" offheight=\"" + std::to_string(height) +
                          "\"/><quality offsamples=\"" + std::to_string(samples) +
                          "\"/></visual><worldbody/></mujoco>";
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kModelName, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("FigureRenderer: cannot create the in-memory canvas model");
  }
  const int index = mj_findFileVFS(vfs.get(), kModelName);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[500] = "";
  mjModel* model = mj_loadXML(kModelName, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (model == nullptr) {
    throw std::runtime_error(std::string("FigureRenderer: canvas model: ") + error);
  }
  return model;
}

// MuJoCo's font covers ASCII 32..126 only (and indexes a 127-entry width table), and
// mjr_figure splits titles at runs of 2+ spaces, so text is made safe before it is drawn.
template <std::size_t N>
void copy_text(char (&dst)[N], const std::string& src) {
  std::size_t n = 0;
  for (char c : src) {
    if (n + 1 >= N) break;
    const auto code = static_cast<unsigned char>(c);
    const char safe = (code >= 32 && code <= 126) ? c : '?';
    if (safe == ' ' && n > 0 && dst[n - 1] == ' ') continue;
    dst[n++] = safe;
  }
  dst[n] = '\0';
}

int label_width(const mjrContext& gl, const char* text) {
  int width = 0;
  for (const char* c = text; *c != '\0'; ++c) {
    width += gl.charWidth[static_cast<unsigned char>(*c) & 0x7F];
  }
  return width;
}

void set_rgb(float (&dst)[3], Colour c) {
  dst[0] = c.r;
  dst[1] = c.g;
  dst[2] = c.b;
}

void set_rgba(float (&dst)[4], Colour c, float alpha) {
  dst[0] = c.r;
  dst[1] = c.g;
  dst[2] = c.b;
  dst[3] = alpha;
}

void format_label(char* dst, std::size_t size, int decimals, double value) {
  std::snprintf(dst, size, "%.*f", decimals, value);
}

AxisTicks x_ticks(const Figure& figure, int width) {
  const std::optional<AxisRange> range = figure.x_range ? figure.x_range : x_extent(figure);
  const AxisRange r = range.value_or(AxisRange{});
  return nice_ticks(r.min, r.max, std::clamp(width / 70, 2, 19));
}

AxisTicks y_ticks(const Panel& panel, int panel_height, int char_height) {
  const std::optional<AxisRange> range = panel.y_range ? panel.y_range : y_extent(panel);
  // No headroom needed: data are drawn over the frame, so a trace on its extreme shows.
  const AxisRange r = range.value_or(AxisRange{});
  return nice_ticks(r.min, r.max, std::clamp(2 * panel_height / (3 * char_height), 2, 8));
}

}  // namespace

FigureRenderer::FigureRenderer(const OffscreenContext& context, int width, int height,
                               FigureStyle style)
    : context_(context), width_(width), height_(height), style_(style) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("FigureRenderer: size must be positive, got " +
                                std::to_string(width) + "x" + std::to_string(height));
  }
  if (style.font_scale % 50 != 0 || style.font_scale < 50 || style.font_scale > 300) {
    throw std::invalid_argument("FigureRenderer: font_scale must be one of 50, 100, ..., 300");
  }
  context_.make_current();
  mjModel* model = make_canvas_model(width, height, std::max(0, style.samples));
  gl_ = std::make_unique<mjrContext>();
  mjr_defaultContext(gl_.get());
  mjr_makeContext(model, gl_.get(), style.font_scale);
  mj_deleteModel(model);
  figure_ = std::make_unique<mjvFigure>();
  points_.resize(mjMAXLINEPNT);
  bottom_up_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
}

FigureRenderer::~FigureRenderer() {
  context_.make_current();
  mjr_freeContext(gl_.get());
}

void FigureRenderer::render(const Figure& figure, Image& out) {
  const int panels = static_cast<int>(figure.panels.size());
  const mjrContext& gl = *gl_;
  if (panels == 0) throw std::invalid_argument("FigureRenderer: figure has no panels");
  if (height_ / panels < 5 * gl.charHeight) {
    throw std::invalid_argument("FigureRenderer: " + std::to_string(panels) +
                                " panels do not fit in " + std::to_string(height_) +
                                " pixels at this font scale");
  }
  for (const Panel& panel : figure.panels) {
    if (panel.series.size() > mjMAXLINE) {
      throw std::invalid_argument("FigureRenderer: panel '" + panel.title + "' has more than " +
                                  std::to_string(mjMAXLINE) + " series");
    }
    for (const Series& series : panel.series) {
      if (series.x.size() != series.y.size()) {
        throw std::invalid_argument("FigureRenderer: series '" + series.name +
                                    "' has x and y of different lengths");
      }
    }
  }

  context_.make_current();
  mjr_setBuffer(mjFB_OFFSCREEN, gl_.get());
  const mjrRect whole{0, 0, width_, height_};

  // Shared x ticks; one y tick width for all panels (mjr_figure's minwidth) so that the
  // plot areas line up vertically.
  const AxisTicks xt = x_ticks(figure, width_);
  y_ticks_.clear();
  char widest[20] = "0";
  // The bottom panel is taller by its x tick labels and x label, so that all plot areas get
  // the same height.
  const int pad = gl.charHeight / 2;
  const int extra = gl.charHeight + pad + (figure.x_label.empty() ? 0 : gl.charHeight + pad / 2);
  auto panel_top = [&](int p) { return height_ - p * (height_ - extra) / panels; };
  auto panel_bottom = [&](int p) { return p == panels - 1 ? 0 : panel_top(p + 1); };
  for (int p = 0; p < panels; ++p) {
    const int panel_height = panel_top(p) - panel_bottom(p) - (p == panels - 1 ? extra : 0);
    y_ticks_.push_back(
        y_ticks(figure.panels[static_cast<std::size_t>(p)], panel_height, gl.charHeight));
    const AxisTicks& yt = y_ticks_.back();
    for (int i = 0; i <= yt.intervals; ++i) {
      char label[20];
      format_label(label, sizeof label, yt.decimals, yt.min + yt.step * i);
      if (label_width(gl, label) > label_width(gl, widest)) std::strcpy(widest, label);
    }
  }

  mjvFigure& fig = *figure_;
  auto set_ranges = [&](const AxisTicks& yt) {
    fig.range[0][0] = static_cast<float>(xt.min);
    fig.range[0][1] = static_cast<float>(xt.max);
    fig.range[1][0] = static_cast<float>(yt.min);
    fig.range[1][1] = static_cast<float>(yt.max);
  };

  // The background of panel p (frame, grid, ticks, labels, no lines) by mjr_figure into rect.
  auto draw_axes = [&](int p, const mjrRect& rect) {
    const bool bottom_panel = p == panels - 1;
    mjv_defaultFigure(&fig);
    fig.flg_legend = 0;
    fig.flg_ticklabel[0] = bottom_panel ? 1 : 0;
    fig.flg_ticklabel[1] = 1;
    fig.flg_extend = 0;
    fig.gridsize[0] = xt.intervals + 1;
    fig.gridsize[1] = y_ticks_[static_cast<std::size_t>(p)].intervals + 1;
    fig.gridwidth = 1.0f;
    set_rgb(fig.gridrgb, style_.grid);
    set_rgba(fig.figurergba, style_.background, 1.0f);
    set_rgba(fig.panergba, style_.background, 1.0f);
    set_rgb(fig.textrgb, style_.text);
    set_ranges(y_ticks_[static_cast<std::size_t>(p)]);
    std::snprintf(fig.xformat, sizeof fig.xformat, "%%.%df", xt.decimals);
    std::snprintf(fig.yformat, sizeof fig.yformat, "%%.%df",
                  y_ticks_[static_cast<std::size_t>(p)].decimals);
    std::strcpy(fig.minwidth, widest);
    if (bottom_panel) copy_text(fig.xlabel, figure.x_label);
    mjr_figure(rect, &fig, &gl);
  };

  // Everything but the lines depends only on the text, ticks and legend entries; in a video
  // with fixed axes it is the same every frame, so it is drawn once, read back, and later
  // frames start from a copy of it.
  static_key(figure, xt);
  const bool cached = key_ == background_key_ && !background_.empty();
  if (cached) {
    mjr_drawPixels(background_.data(), nullptr, whole, &gl);
  } else {
    // Where mjr_figure puts the plot areas' left and right edges: the same in every panel
    // (one y tick width, the full image width), found by drawing the first panel once.
    const int title_row = gl.charHeight + pad;
    draw_axes(0, {0, panel_bottom(0), width_, panel_top(0) - panel_bottom(0) - title_row});
    const int left = fig.xaxispixel[0];
    const int right = fig.xaxispixel[1];
    mjr_rectangle(whole, style_.background.r, style_.background.g, style_.background.b, 1.0f);
    plot_areas_.clear();
    legend_areas_.clear();
    for (int p = 0; p < panels; ++p) {
      const Panel& panel = figure.panels[static_cast<std::size_t>(p)];
      const int top = panel_top(p);
      const int bottom = panel_bottom(p);

      // The title row: y label, then the title, then the legend right-aligned with the plot
      // area when it fits there in one row; otherwise the legend takes rows of its own
      // between the title row and the plot area, as many as leave the plot area three text
      // lines high. Legends are never drawn over data.
      const int text_bottom = top - pad - gl.charHeight;  // the baseline mjr_figure gives a title
      int title_left = left;
      if (!panel.y_label.empty()) {
        title_left = std::max(left, pad + text_width(panel.y_label) + 2 + 2 * gl.charHeight);
      }
      const int title_right = panel.title.empty() ? title_left : title_left + text_width(panel.title) + 2;
      int widest_row = 0;
      const bool legend_in_title_row =
          panel.legend && legend_rows(panel, right - title_right - 2 * pad, widest_row) == 1;
      int legend_rows_below = 0;
      if (panel.legend && !legend_in_title_row) {
        const int room = (top - bottom - title_row - (p == panels - 1 ? extra : 0)) / gl.charHeight - 3;
        legend_rows_below = std::clamp(legend_rows(panel, right - left, widest_row), 0, std::max(0, room));
      }

      // Background, grid, ticks and x label, and no lines yet, so that the frame drawn next
      // stays beneath every line (a bound on the axis limit remains visible). The title row
      // is left to us (mjr_figure would centre the title).
      draw_axes(p, {0, bottom, width_, top - bottom - title_row - legend_rows_below * gl.charHeight});
      const PixelRect plot{fig.xaxispixel[0], fig.yaxispixel[0], fig.xaxispixel[1] - fig.xaxispixel[0] + 1,
                           fig.yaxispixel[1] - fig.yaxispixel[0] + 1};
      plot_areas_.push_back(plot);
      const Colour f = style_.frame;
      const int plot_right = plot.left + plot.width - 1;
      const int plot_top = plot.bottom + plot.height - 1;
      mjr_rectangle({plot.left, plot.bottom, plot.width, 1}, f.r, f.g, f.b, 1.0f);
      mjr_rectangle({plot.left, plot_top, plot.width, 1}, f.r, f.g, f.b, 1.0f);
      mjr_rectangle({plot.left, plot.bottom, 1, plot.height}, f.r, f.g, f.b, 1.0f);
      mjr_rectangle({plot_right, plot.bottom, 1, plot.height}, f.r, f.g, f.b, 1.0f);

      auto draw_text = [&](const std::string& text, int x) {
        char safe[1000];
        copy_text(safe, text);
        mjr_label({x, text_bottom, text_width(text) + 2, gl.charHeight}, mjFONT_NORMAL, safe, 0.0f,
                  0.0f, 0.0f, 0.0f, style_.text.r, style_.text.g, style_.text.b, &gl);
      };
      if (!panel.y_label.empty()) draw_text(panel.y_label, pad);
      if (!panel.title.empty()) draw_text(panel.title, title_left);
      PixelRect legend;
      if (legend_in_title_row) {
        legend = draw_legend(panel, plot_right + 1 - (widest_row - 2 * pad), top - pad, widest_row, 1);
      } else if (legend_rows_below > 0) {
        legend = draw_legend(panel, plot.left, text_bottom, right - left, legend_rows_below);
      }
      legend_areas_.push_back(legend);
    }
    background_.resize(bottom_up_.size());
    mjr_readPixels(background_.data(), nullptr, whole, &gl);
    background_key_ = key_;
  }

  // The lines, in transparent figures over exactly each plot area (mjr_figure only insets a
  // figure without title, labels or grid by pad), one per line width (mjr_figure has one line
  // width per call): first the bounds, then the data, each the widest first. Within a pass
  // later series are drawn on top (mjr_figure draws slot 0 last).
  mjv_defaultFigure(&fig);
  fig.flg_legend = 0;
  fig.flg_extend = 0;
  fig.gridsize[0] = 0;
  fig.gridsize[1] = 0;
  fig.flg_ticklabel[0] = 0;
  fig.flg_ticklabel[1] = 0;
  set_rgba(fig.figurergba, style_.background, 0.0f);
  set_rgba(fig.panergba, style_.background, 0.0f);
  for (int p = 0; p < panels; ++p) {
    const Panel& panel = figure.panels[static_cast<std::size_t>(p)];
    const PixelRect& plot = plot_areas_[static_cast<std::size_t>(p)];
    set_ranges(y_ticks_[static_cast<std::size_t>(p)]);
    const mjrRect lines{plot.left - pad, plot.bottom - pad, plot.width + 2 * pad,
                        plot.height + 2 * pad};
    for (const LineStyle style : {LineStyle::bound, LineStyle::solid}) {
      std::vector<float> widths;
      for (const Series& series : panel.series) {
        if (series.style == style) widths.push_back(line_width(series));
      }
      std::sort(widths.begin(), widths.end(), std::greater<>());
      widths.erase(std::unique(widths.begin(), widths.end()), widths.end());
      for (const float width : widths) {
        std::memset(fig.linepnt, 0, sizeof fig.linepnt);
        fig.linewidth = width;
        int slot = 0;
        for (const Series& series : panel.series) {
          slot += series.style == style && line_width(series) == width ? 1 : 0;
        }
        for (const Series& series : panel.series) {
          if (series.style != style || line_width(series) != width) continue;
          // Decimation bounds each line to mjMAXLINEPNT points.
          const std::size_t n = decimate_min_max(series.x, series.y, points_);
          --slot;
          for (std::size_t i = 0; i < n; ++i) {
            fig.linedata[slot][2 * i] = static_cast<float>(points_[i].x);
            fig.linedata[slot][2 * i + 1] = static_cast<float>(points_[i].y);
          }
          fig.linepnt[slot] = static_cast<int>(n);
          set_rgb(fig.linergb[slot], series.colour);
        }
        mjr_figure(lines, &fig, &gl);
      }
    }
  }

  mjr_readPixels(bottom_up_.data(), nullptr, whole, &gl);
  assign_bottom_up(out, width_, height_, bottom_up_.data());
}

// Everything the cached background depends on, as bytes: any change redraws it.
void FigureRenderer::static_key(const Figure& figure, const AxisTicks& x_ticks) {
  key_.clear();
  auto add = [this](const void* data, std::size_t size) {
    key_.append(static_cast<const char*>(data), size);
  };
  auto add_text = [&](const std::string& text) {
    const std::size_t size = text.size();
    add(&size, sizeof size);
    key_ += text;
  };
  add(&x_ticks, sizeof x_ticks);
  add_text(figure.x_label);
  const std::size_t panels = figure.panels.size();
  add(&panels, sizeof panels);
  for (std::size_t p = 0; p < panels; ++p) {
    const Panel& panel = figure.panels[p];
    const std::size_t series_count = panel.series.size();
    add(&series_count, sizeof series_count);
    add(&y_ticks_[p], sizeof y_ticks_[p]);
    add_text(panel.title);
    add_text(panel.y_label);
    key_ += panel.legend ? 'L' : '-';
    for (const Series& series : panel.series) {
      add_text(series.name);
      add(&series.colour, sizeof series.colour);
      add(&series.style, sizeof series.style);
      add(&series.width, sizeof series.width);
    }
  }
}

int FigureRenderer::text_width(const std::string& text) const {
  char safe[1000];
  copy_text(safe, text);
  return label_width(*gl_, safe);
}

float FigureRenderer::line_width(const Series& series) const {
  return series.width * (series.style == LineStyle::solid ? style_.line_width : style_.bound_line_width);
}

int FigureRenderer::legend_entry_width(const Series& series) const {
  const int pad = gl_->charHeight / 2;
  const int swatch = 3 * gl_->charHeight / 2;
  return swatch + pad + text_width(series.name) + 2 + 2 * pad;
}

int FigureRenderer::legend_rows(const Panel& panel, int max_width, int& widest) const {
  int rows = 0;
  widest = 0;
  int current = 0;
  for (const Series& series : panel.series) {
    if (series.name.empty()) continue;
    const int w = legend_entry_width(series);
    if (current > 0 && current + w > max_width) {
      widest = std::max(widest, current);
      current = 0;
    }
    if (current == 0) ++rows;
    current += w;
  }
  widest = std::max(widest, current);
  return rows;
}

// mjr_figure's own legend uses a shadowed font meant for dark backgrounds; this one is dark
// text beside a swatch of each line's colour and width, entries side by side.
PixelRect FigureRenderer::draw_legend(const Panel& panel, int left, int top, int max_width, int max_rows) {
  const mjrContext& gl = *gl_;
  const int pad = gl.charHeight / 2;
  const int swatch = 3 * gl.charHeight / 2;
  int row = 1;
  int x = 0;
  int widest = 0;
  for (const Series& series : panel.series) {
    if (series.name.empty()) continue;
    const int w = legend_entry_width(series);
    if (x > 0 && x + w > max_width) {
      x = 0;
      if (++row > max_rows) break;
    }
    const int y = top - row * gl.charHeight;
    const Colour c = series.colour;
    const int thickness = std::max(1, static_cast<int>(std::lround(line_width(series))));
    mjr_rectangle({left + x, y + (gl.charHeight - thickness) / 2, swatch, thickness}, c.r, c.g, c.b, 1.0f);
    char name[1000];
    copy_text(name, series.name);
    mjr_label({left + x + swatch + pad, y, text_width(series.name) + 2, gl.charHeight}, mjFONT_NORMAL,
              name, 0.0f, 0.0f, 0.0f, 0.0f, style_.text.r, style_.text.g, style_.text.b, &gl);
    x += w;
    widest = std::max(widest, x - 2 * pad);  // without the space after the last entry
  }
  const int rows = std::min(row, max_rows);
  return {left, top - rows * gl.charHeight, widest, rows * gl.charHeight};
}

bool overlaps(const PixelRect& a, const PixelRect& b) {
  return a.width > 0 && a.height > 0 && b.width > 0 && b.height > 0 && a.left < b.left + b.width &&
         b.left < a.left + a.width && a.bottom < b.bottom + b.height && b.bottom < a.bottom + a.height;
}

Image FigureRenderer::render(const Figure& figure) {
  Image out;
  render(figure, out);
  return out;
}

Image render_figure(const Figure& figure, int width, int height, const FigureStyle& style) {
  OffscreenContext context;
  FigureRenderer renderer(context, width, height, style);
  return renderer.render(figure);
}

}  // namespace tss::render
