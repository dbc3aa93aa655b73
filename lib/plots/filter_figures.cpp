#include "plots/filter_figures.hpp"

#include "io/trace_columns.hpp"
#include "plots/style.hpp"

namespace tss::plots {

namespace col = io::trace_columns;

std::vector<std::string> trace_filters(const io::Trace& trace) {
  std::vector<std::string> filters;
  const std::string suffix = col::of_filter("", col::x);  // ".x"
  for (const std::string& column : trace.columns()) {
    if (column.size() <= suffix.size() ||
        column.compare(column.size() - suffix.size(), suffix.size(), suffix) != 0) {
      continue;
    }
    const std::string name = column.substr(0, column.size() - suffix.size());
    if (trace.find_column(col::of_filter(name, col::dx)) >= 0 && trace.find_column(col::of_filter(name, col::ddx)) >= 0 &&
        trace.find_column(col::of_filter(name, col::dddx)) >= 0) {
      filters.push_back(name);
    }
  }
  return filters;
}

render::Figure filter_run_figure(TraceColumns& columns, std::vector<std::string> filters) {
  if (filters.empty()) filters = trace_filters(columns.trace());
  const std::span<const double> t = columns[col::t];
  const render::Colour reference = render::lighten(render::palette(7), 0.3f);

  struct Quantity {
    const char* title;
    const char* unit;
    const char* reference;  // nullptr: none
    const char* quantity;   // of the filter columns
    bool bounded;           // with _min/_max columns
  };
  const Quantity quantities[] = {
      {"position x", "[m]", col::r, col::x, false},
      {"velocity dx/dt", "[m/s]", col::dr, col::dx, true},
      {"acceleration d2x/dt2", "[m/s^2]", col::ddr, col::ddx, true},
      {"jerk d3x/dt3", "[m/s^3]", nullptr, col::dddx, true},
  };

  render::Figure figure;
  figure.x_label = "t [s]";
  for (const Quantity& q : quantities) {
    render::Panel panel;
    panel.title = q.title;
    panel.y_label = q.unit;
    // Each line wider than the ones drawn after it, beneath them: after landing a filter
    // coincides with the reference, and two filters often coincide with each other.
    const auto count = static_cast<float>(filters.size());
    if (q.reference != nullptr) {
      panel.series.push_back({"reference", t, columns[q.reference], reference, render::LineStyle::solid,
                              count + 1.0f});
    }
    for (std::size_t f = 0; f < filters.size(); ++f) {
      panel.series.push_back({filters[f], t, columns[col::of_filter(filters[f], q.quantity)],
                              render::palette(f), render::LineStyle::solid,
                              count - static_cast<float>(f)});
    }
    if (q.bounded) {
      panel.series.push_back(bound_series(Bound::upper, "max", t, columns[col::bound_max(q.quantity)]));
      panel.series.push_back(bound_series(Bound::lower, "min", t, columns[col::bound_min(q.quantity)]));
    }
    figure.panels.push_back(std::move(panel));
  }
  return figure;
}

}  // namespace tss::plots
