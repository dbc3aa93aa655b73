#include "scenario/filter_scenario.hpp"

#include <algorithm>
#include <cmath>

#include "filter/precision.hpp"
#include "io/number_text.hpp"
#include "io/trace.hpp"

namespace tss::scenario {

namespace {

// The samples of a CSV reference as rows of s.reference.
void read_sampled(const YamlMap& spec, const std::filesystem::path& scenario_file, FilterScenario& s) {
  std::filesystem::path csv = spec.text("file");
  if (csv.is_relative()) csv = scenario_file.parent_path() / csv;
  io::Trace trace;
  try {
    trace = io::read_trace_csv(csv);
  } catch (const io::InputError& error) {
    spec.fail("file", error.what());
  }
  spec.finish();
  if (trace.find_column("t") < 0 || trace.find_column("r") < 0) {
    spec.fail("file", "reference CSV needs columns t and r");
  }
  if (trace.row_count() < 1) spec.fail("file", "reference CSV has no rows");
  const std::vector<double> t = trace.column(trace.column_index("t"));
  const std::vector<double> r = trace.column(trace.column_index("r"));
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(r[i])) {
      spec.fail("file", "row " + std::to_string(i + 1) + " holds a non-finite value");
    }
    if (i > 0 && !(t[i] > t[i - 1])) {
      spec.fail("file", "column t must increase strictly (row " + std::to_string(i + 1) + ")");
    }
  }
  s.sampled_has_derivatives = trace.find_column("dr") >= 0;
  std::vector<double> dr, ddr;
  if (s.sampled_has_derivatives) {
    dr = trace.column(trace.column_index("dr"));
    ddr = trace.find_column("ddr") >= 0 ? trace.column(trace.column_index("ddr"))
                                        : std::vector<double>(t.size(), 0.0);
  } else {
    // Backward differences: the only estimate available online.
    dr.assign(t.size(), 0.0);
    ddr.assign(t.size(), 0.0);
    for (std::size_t i = 1; i < t.size(); ++i) {
      dr[i] = (r[i] - r[i - 1]) / (t[i] - t[i - 1]);
      if (i > 1) ddr[i] = (dr[i] - dr[i - 1]) / (t[i] - t[i - 1]);
    }
  }
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(dr[i]) || !std::isfinite(ddr[i])) {
      spec.fail("file", "row " + std::to_string(i + 1) + " holds a non-finite derivative");
    }
    s.reference.add(t[i], {r[i], dr[i], ddr[i]});
  }
}

}  // namespace

filter::Bounds read_bounds(const YamlMap& row, const std::string& velocity_key,
                           const std::string& acceleration_key, const std::string& jerk_key) {
  filter::Bounds b;
  std::tie(b.dx_min, b.dx_max) = row.interval(velocity_key);
  std::tie(b.ddx_min, b.ddx_max) = row.interval(acceleration_key);
  std::tie(b.dddx_min, b.dddx_max) = row.interval(jerk_key);
  if (b.dx_min > 0 || b.dx_max < 0) row.fail(velocity_key, "expected lower <= 0 <= upper");
  if (b.ddx_min > 0 || b.ddx_max < 0) row.fail(acceleration_key, "expected lower <= 0 <= upper");
  if (!(b.dddx_min < 0 && b.dddx_max > 0)) row.fail(jerk_key, "expected lower < 0 < upper");
  return b;
}

FilterScenario read_filter_scenario(const YamlMap& root, const std::filesystem::path& file) {
  FilterScenario s;
  s.file = file;
  s.header = read_header(root);
  if (root.has("initial")) {
    const YamlMap initial = root.map("initial");
    s.initial = {initial.number_or("x", 0), initial.number_or("dx", 0), initial.number_or("ddx", 0)};
    initial.finish();
  } else {
    root.number_or("initial", 0);  // marks the optional key as read
  }

  const YAML::Node reference = root.node("reference");
  if (reference.IsMap()) {
    read_sampled(YamlMap(reference, root.file(), "reference"), file, s);
    s.uses_sampled_reference = true;
  } else {
    for (const YamlMap& row : root.maps("reference")) {
      const double t = row.number("t");
      const filter::Reference segment{row.number("r"), row.number_or("dr", 0), row.number_or("ddr", 0)};
      row.finish();
      if (!s.reference.empty() && !(t > s.reference.rows().back().t)) {
        row.fail("t", "segment times must increase strictly");
      }
      s.reference.add(t, segment);
    }
    if (s.reference.empty()) root.fail("reference", "expected at least one segment");
    if (s.reference.rows().front().t > 0) root.fail("reference", "the first segment must start at t = 0");
  }

  for (const YamlMap& row : root.maps("bounds")) {
    const double t = row.number("t");
    const filter::Bounds bounds = read_bounds(row, "dx", "ddx", "dddx");
    row.finish();
    if (!s.bounds.empty() && !(t > s.bounds.rows().back().t)) {
      row.fail("t", "bound rows' times must increase strictly");
    }
    for (const double jerk : {bounds.dddx_min, bounds.dddx_max}) {
      if (!filter::precision::jerk_bound_resolved(jerk, bounds.ddx_max - bounds.ddx_min, s.header.sample_time)) {
        row.fail("dddx", "jerk bound " + io::number_text(jerk, 6) + " times sample_time must lie between " +
                             io::number_text(filter::precision::min_jerk_step, 6) + " and " +
                             io::number_text(filter::precision::max_jerk_step_range, 6) +
                             " times the acceleration range (docs/filter.md#precision-constants)");
      }
    }
    s.bounds.add(t, bounds);
  }
  if (s.bounds.empty()) root.fail("bounds", "expected at least one row");
  if (s.bounds.rows().front().t > 0) root.fail("bounds", "the first row must start at t = 0");

  s.filters = root.has("filters") ? root.texts("filters") : std::vector<std::string>{"proposed"};
  if (s.filters.empty()) root.fail("filters", "expected at least one filter");
  for (std::size_t i = 0; i < s.filters.size(); ++i) {
    const auto& known = known_filters();
    if (std::find(known.begin(), known.end(), s.filters[i]) == known.end()) {
      root.fail("filters", "unknown filter '" + s.filters[i] + "' (known: proposed, zm2002)");
    }
    if (std::find(s.filters.begin(), s.filters.begin() + static_cast<long>(i), s.filters[i]) !=
        s.filters.begin() + static_cast<long>(i)) {
      root.fail("filters", "filter '" + s.filters[i] + "' is listed twice");
    }
  }
  root.finish();
  return s;
}

filter::Reference FilterScenario::reference_at(double t) const {
  // A CSV reference may start after t = 0: before its first sample it is at rest there.
  const auto& first = reference.rows().front();
  if (uses_sampled_reference && t < first.t) return {first.value.r, 0, 0};
  // Between rows the reference continues on the parabola of the row in force.
  const auto& [t0, row] = reference.row_at(t);
  const double tau = t - t0;
  return {row.r + row.dr * tau + row.ddr / 2 * tau * tau, row.dr + row.ddr * tau, row.ddr};
}

std::vector<double> FilterScenario::breakpoints() const {
  std::vector<double> out;
  if (uses_sampled_reference) {
    out.push_back(reference.rows().front().t);
  } else {
    for (const auto& row : reference.rows()) out.push_back(row.t);
  }
  return out;
}

}  // namespace tss::scenario
