#include "sweep/plots.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

#include "render/figure_renderer.hpp"
#include "render/offscreen_context.hpp"
#include "render/png.hpp"

namespace tss::sweep {

namespace {

constexpr int kWidth = 1000;
constexpr int kPanelHeight = 190;
constexpr int kBins = 8;  // boxes along a random axis
constexpr Figure kPlotted[] = {Figure::velocity_excess, Figure::acceleration_excess, Figure::jerk_excess,
                               Figure::torque_excess,   Figure::torque_rate_excess,  Figure::motion_time,
                               Figure::tracking_error};

// Groups of runs, each drawn as one box per base at a position on the x axis.
struct Group {
  double x;
  std::vector<std::size_t> runs;
};

class BoxFigure {
 public:
  BoxFigure(const SweepSpec& spec, const std::vector<Table::Kept>& runs, std::vector<Group> groups, double spacing,
            std::string x_label)
      : spec_(spec), runs_(runs), groups_(std::move(groups)), spacing_(spacing) {
    figure_.x_label = std::move(x_label);
  }

  render::Figure build() {
    const double bases = static_cast<double>(spec_.bases.size());
    const double slot = 0.8 * spacing_ / bases;
    for (const Figure f : kPlotted) {
      render::Panel panel;
      panel.title = figure_name(f);
      panel.y_label = figure_unit(f);
      for (std::size_t b = 0; b < spec_.bases.size(); ++b) {
        bool named = false;
        for (const Group& group : groups_) {
          std::vector<double> values;
          for (const std::size_t r : group.runs) {
            const double v = runs_[r].figures[static_cast<std::size_t>(f)];
            if (runs_[r].base == b && std::isfinite(v)) values.push_back(v);
          }
          if (values.empty()) continue;
          const double centre = group.x - 0.4 * spacing_ + slot * (static_cast<double>(b) + 0.5);
          add_box(panel, centre, 0.35 * slot, values, b, named ? "" : spec_.bases[b].name);
          named = true;
        }
      }
      panel.legend = spec_.bases.size() > 1;
      if (panel.series.empty()) panel.y_range = render::AxisRange{0, 1};  // no finite value (e.g. never ended)
      figure_.panels.push_back(std::move(panel));
    }
    double low = groups_.front().x, high = groups_.front().x;
    for (const Group& g : groups_) low = std::min(low, g.x), high = std::max(high, g.x);
    figure_.x_range = render::AxisRange{low - 0.5 * spacing_, high + 0.5 * spacing_};
    return figure_;
  }

 private:
  // One box: whiskers min to max, box between the quartiles, the median across it. Drawn as an
  // outline polyline (retracing its whiskers, so no line crosses the box) and a median segment.
  void add_box(render::Panel& panel, double c, double w, const std::vector<double>& values, std::size_t base,
               const std::string& name) {
    const Statistics s = statistics(values);
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    const double q1 = quantile(sorted, 0.25), q3 = quantile(sorted, 0.75);
    std::vector<double>& ox = store_.emplace_back(std::vector<double>{c, c, c - w, c - w, c, c, c, c + w, c + w, c});
    std::vector<double>& oy = store_.emplace_back(std::vector<double>{s.min, q1, q1, q3, q3, s.max, q3, q3, q1, q1});
    std::vector<double>& mx = store_.emplace_back(std::vector<double>{c - w, c + w});
    std::vector<double>& my = store_.emplace_back(std::vector<double>{s.median, s.median});
    const render::Colour colour = render::palette(base);
    panel.series.push_back({name, ox, oy, colour, render::LineStyle::solid});
    panel.series.push_back({"", mx, my, colour, render::LineStyle::solid});
  }

  const SweepSpec& spec_;
  const std::vector<Table::Kept>& runs_;
  std::vector<Group> groups_;
  double spacing_;
  render::Figure figure_;
  std::deque<std::vector<double>> store_;  // the series' data, kept alive until rendered
};

}  // namespace

std::vector<std::filesystem::path> write_box_plots(const SweepSpec& spec, const std::vector<Table::Kept>& runs,
                                                   const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> written;
  if (runs.empty()) return written;
  render::OffscreenContext context;
  const int height = kPanelHeight * static_cast<int>(std::size(kPlotted)) + 80;
  render::FigureRenderer renderer(context, kWidth, height);
  const auto write = [&](BoxFigure figure, const std::string& file) {
    render::Image image = renderer.render(figure.build());
    render::write_png(image, dir / file);
    written.push_back(dir / file);
  };

  // All runs of each base.
  {
    Group all{1, {}};
    for (std::size_t r = 0; r < runs.size(); ++r) all.runs.push_back(r);
    write(BoxFigure(spec, runs, {all}, 1.0, "all runs, per base scenario"), "runs.png");
  }
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    const AxisSpec& axis = spec.axes[a];
    // A seed says nothing as a position; a drawn disturbance seed neither.
    if (axis.axis == Axis::seed || (axis.axis == Axis::disturbance && axis.random)) continue;
    std::vector<Group> groups;
    double spacing = 1;
    if (axis.random) {
      const double width = axis.high > axis.low ? (axis.high - axis.low) / kBins : 1.0;
      spacing = width;
      for (int i = 0; i < kBins; ++i) groups.push_back({axis.low + width * (i + 0.5), {}});
      for (std::size_t r = 0; r < runs.size(); ++r) {
        const int bin = axis.high > axis.low
                            ? std::clamp(static_cast<int>((runs[r].values[a] - axis.low) / width), 0, kBins - 1)
                            : 0;
        groups[static_cast<std::size_t>(bin)].runs.push_back(r);
      }
      if (!(axis.high > axis.low)) groups.resize(1);
    } else {
      std::map<double, std::vector<std::size_t>> by_value;
      for (std::size_t r = 0; r < runs.size(); ++r) by_value[runs[r].values[a]].push_back(r);
      double previous = 0;
      bool first = true;
      spacing = 0;
      for (auto& [x, members] : by_value) {
        if (!first && (spacing == 0 || x - previous < spacing)) spacing = x - previous;
        previous = x;
        first = false;
        groups.push_back({x, std::move(members)});
      }
      if (spacing == 0) spacing = groups.front().x != 0 ? 0.2 * std::abs(groups.front().x) : 1.0;
    }
    std::string label = axis_name(axis.axis);
    if (axis.axis == Axis::disturbance) label += " (index in the list)";
    if (axis.random) label += " (8 bins of the drawn values)";
    write(BoxFigure(spec, runs, std::move(groups), spacing, label), std::string(axis_name(axis.axis)) + ".png");
  }
  return written;
}

}  // namespace tss::sweep
