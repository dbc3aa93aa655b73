#pragma once
// The figure of a filter scenario's trace (columns of docs/contracts.md#filter-trace-columns),
// the thesis' Fig. 1.17 layout.

#include <string>
#include <vector>

#include "io/trace.hpp"
#include "plots/columns.hpp"
#include "render/figure.hpp"

namespace tss::plots {

// Filters present in a filter-scenario trace: every F with columns F.x, F.dx, F.ddx, F.dddx,
// in column order.
std::vector<std::string> trace_filters(const io::Trace& trace);

// Four panels against t [s]: position (r and each F.x), velocity (dr, F.dx, dx bounds),
// acceleration (ddr, F.ddx, ddx bounds) and jerk (F.dddx, dddx bounds). filters empty: all
// of trace_filters(). The reference is the widest line, each filter narrower than the one
// before it, so that where they coincide every one shows (the last filter on top). Units are
// written as m, m/s, m/s^2, m/s^3. The figure refers to data held by columns. Throws std::out_of_range if a needed column is missing.
render::Figure filter_run_figure(TraceColumns& columns, std::vector<std::string> filters = {});

}  // namespace tss::plots
