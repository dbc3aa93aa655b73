#pragma once
// Figures of trace files (column names of docs/contracts.md#filter-trace-columns and #manipulator-trace-columns), e.g. the thesis' Fig. 1.17 layout for
// filter scenarios.

#include <map>
#include <span>
#include <string>
#include <vector>

#include "io/trace.hpp"
#include "render/figure.hpp"

namespace tss::render {

// Column-major copies of a trace's columns, made on first use and kept alive for the
// Series spans of figures built from them (io::Trace stores rows).
class TraceColumns {
 public:
  explicit TraceColumns(const io::Trace& trace) : trace_(trace) {}

  // Throws std::out_of_range naming the column when absent.
  std::span<const double> operator[](const std::string& name);
  bool has(const std::string& name) const { return trace_.find_column(name) >= 0; }
  const io::Trace& trace() const { return trace_; }

 private:
  const io::Trace& trace_;  // must outlive this object
  std::map<std::string, std::vector<double>> cache_;
};

// Filters present in a filter-scenario trace: every F with columns F.x, F.dx, F.ddx, F.dddx,
// in column order.
std::vector<std::string> trace_filters(const io::Trace& trace);

// Four panels against t [s]: position (r and each F.x), velocity (dr, F.dx, dx bounds),
// acceleration (ddr, F.ddx, ddx bounds) and jerk (F.dddx, dddx bounds). filters empty: all
// of trace_filters(). Units are written as m, m/s, m/s^2, m/s^3. The figure refers to data
// held by columns. Throws std::out_of_range if a needed column is missing.
Figure filter_run_figure(TraceColumns& columns, std::vector<std::string> filters = {});

}  // namespace tss::render
