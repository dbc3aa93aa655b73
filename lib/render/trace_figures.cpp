#include "render/trace_figures.hpp"

#include <stdexcept>

#include "io/trace_columns.hpp"

namespace tss::render {

namespace col = io::trace_columns;

std::span<const double> TraceColumns::operator[](const std::string& name) {
  auto found = cache_.find(name);
  if (found == cache_.end()) {
    found = cache_.emplace(name, trace_.column(trace_.column_index(name))).first;
  }
  return found->second;
}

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

Figure filter_run_figure(TraceColumns& columns, std::vector<std::string> filters) {
  if (filters.empty()) filters = trace_filters(columns.trace());
  const std::span<const double> t = columns[col::t];
  const Colour reference = palette(7);
  const Colour upper = lighten(palette(3), 0.3f);
  const Colour lower = lighten(palette(4), 0.3f);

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

  Figure figure;
  figure.x_label = "t [s]";
  for (const Quantity& q : quantities) {
    Panel panel;
    panel.title = q.title;
    panel.y_label = q.unit;
    if (q.reference != nullptr) {
      panel.series.push_back({"reference", t, columns[q.reference], reference});
    }
    for (std::size_t f = 0; f < filters.size(); ++f) {
      panel.series.push_back({filters[f], t, columns[col::of_filter(filters[f], q.quantity)], palette(f)});
    }
    if (q.bounded) {
      panel.series.push_back({"max", t, columns[col::bound_max(q.quantity)], upper, LineStyle::bound});
      panel.series.push_back({"min", t, columns[col::bound_min(q.quantity)], lower, LineStyle::bound});
    }
    figure.panels.push_back(std::move(panel));
  }
  return figure;
}

}  // namespace tss::render
