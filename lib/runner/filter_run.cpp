#include "runner/filter_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "filter/factory.hpp"
#include "io/interrupt.hpp"
#include "io/json.hpp"
#include "io/trace_columns.hpp"

namespace tss::runner {

namespace {

namespace col = io::trace_columns;

// The bound columns in trace order: dx_min, dx_max, ddx_min, ddx_max, dddx_min, dddx_max.
std::vector<std::string> bound_columns() {
  std::vector<std::string> out;
  for (const char* quantity : {col::dx, col::ddx, col::dddx}) {
    out.push_back(col::bound_min(quantity));
    out.push_back(col::bound_max(quantity));
  }
  return out;
}

bool within_relative(double value, double target, double tolerance) {
  return std::abs(value - target) <= tolerance * std::max(1.0, std::abs(target));
}

}  // namespace

FilterSummaryAccumulator::FilterSummaryAccumulator(const std::vector<std::string>& columns,
                                                   const std::string& filter, std::vector<double> breakpoints)
    : breakpoints_(std::move(breakpoints)) {
  summary_.name = filter;
  const io::Trace names(columns);
  x_ = names.column_index(col::of_filter(filter, col::x));
  dx_ = names.column_index(col::of_filter(filter, col::dx));
  ddx_ = names.column_index(col::of_filter(filter, col::ddx));
  jerk_ = names.column_index(col::of_filter(filter, col::dddx));
  r_ = names.column_index(col::r);
  dr_ = names.column_index(col::dr);
  ddr_ = names.column_index(col::ddr);
  const std::vector<std::string> bounds = bound_columns();
  for (int i = 0; i < 6; ++i) bound_[i] = names.column_index(bounds[static_cast<std::size_t>(i)]);
}

void FilterSummaryAccumulator::add(std::span<const double> row) {
  // A state is judged against the bounds in force when the jerk that produced it was chosen:
  // the previous row's (the first row's own).
  if (first_row_) {
    for (int i = 0; i < 6; ++i) made_[i] = row[bound_[i]];
    first_row_ = false;
  }
  BoundViolations& v = summary_.violations;
  v.dx_min = std::max(v.dx_min, made_[0] - row[dx_]);
  v.dx_max = std::max(v.dx_max, row[dx_] - made_[1]);
  v.ddx_min = std::max(v.ddx_min, made_[2] - row[ddx_]);
  v.ddx_max = std::max(v.ddx_max, row[ddx_] - made_[3]);
  v.dddx_min = std::max(v.dddx_min, row[bound_[4]] - row[jerk_]);
  v.dddx_max = std::max(v.dddx_max, row[jerk_] - row[bound_[5]]);
  for (int i = 0; i < 6; ++i) made_[i] = row[bound_[i]];
  const double u = row[jerk_];
  if (u != 0) {
    const double sign = u > 0 ? 1 : -1;
    if (last_jerk_sign_ != 0 && sign != last_jerk_sign_) ++summary_.jerk_sign_changes;
    last_jerk_sign_ = sign;
  }

  // The segment of breakpoint i holds the rows with t >= breakpoints[i] - 1e-9 up to the next.
  const double t = row[0];
  while (window_ + 1 < static_cast<long>(breakpoints_.size()) &&
         t >= breakpoints_[static_cast<std::size_t>(window_ + 1)] - 1e-9) {
    close_window();
    ++window_;
  }
  if (window_ < 0) return;
  if (!window_has_rows_) {
    window_has_rows_ = true;
    window_first_t_ = t;
    settle_ = {};
    exact_ = {};
  }
  settle_.add(within_relative(row[x_], row[r_], 1e-6), t);
  exact_.add(within_relative(row[x_], row[r_], 1e-9) && within_relative(row[dx_], row[dr_], 1e-9) &&
                 within_relative(row[ddx_], row[ddr_], 1e-9),
             t);
}

void FilterSummaryAccumulator::close_window() {
  if (window_ < 0 || !window_has_rows_) return;
  BreakpointReach reach{breakpoints_[static_cast<std::size_t>(window_)], -1, -1};
  if (settle_.holding) reach.settle_time = settle_.since - window_first_t_;
  if (exact_.holding) reach.exact_time = exact_.since - window_first_t_;
  summary_.reach.push_back(reach);
  window_has_rows_ = false;
}

FilterSummary FilterSummaryAccumulator::finish() {
  close_window();
  return summary_;
}

FilterSummary summarize_filter_trace(const io::Trace& trace, const std::string& filter,
                                     const std::vector<double>& breakpoints) {
  FilterSummaryAccumulator accumulator(trace.columns(), filter, breakpoints);
  std::vector<double> row(trace.column_count());
  for (std::size_t k = 0; k < trace.row_count(); ++k) {
    for (std::size_t c = 0; c < row.size(); ++c) row[c] = trace.at(k, c);
    accumulator.add(row);
  }
  return accumulator.finish();
}

std::vector<std::string> filter_trace_columns(const scenario::FilterScenario& s) {
  std::vector<std::string> columns{col::t, col::r, col::dr, col::ddr};
  const std::vector<std::string> bounds = bound_columns();
  columns.insert(columns.end(), bounds.begin(), bounds.end());
  for (const auto& name : s.filters) {
    for (const char* quantity : {col::x, col::dx, col::ddx, col::dddx}) columns.push_back(col::of_filter(name, quantity));
  }
  return columns;
}

FilterRun run_filter_scenario(const scenario::FilterScenario& s) {
  io::MemoryTraceSink sink;
  FilterRun run = run_filter_scenario(s, sink);
  run.trace = std::move(sink.trace());
  return run;
}

FilterRun run_filter_scenario(const scenario::FilterScenario& s, io::TraceSink& sink) {
  const double T = s.header.sample_time;
  const long samples = s.header.sample_count();
  std::vector<std::unique_ptr<filter::TrajectoryFilter>> filters;
  for (const auto& name : s.filters) filters.push_back(filter::make_filter(name, T, s.initial));
  const std::vector<std::string> columns = filter_trace_columns(s);
  const std::vector<double> breakpoints = s.breakpoints();
  std::vector<FilterSummaryAccumulator> summaries;
  for (const auto& name : s.filters) summaries.emplace_back(columns, name, breakpoints);

  FilterRun run;
  run.samples = samples;
  sink.begin(columns, static_cast<std::size_t>(samples));
  std::vector<double> row(columns.size());
  std::vector<double> total_ns(filters.size(), 0), max_ns(filters.size(), 0);
  for (long k = 0; k < samples; ++k) {
    io::throw_if_interrupted();
    const double t = static_cast<double>(k) * T;
    const filter::Reference ref = s.reference_at(t);
    const filter::Bounds& b = s.bounds.at(t);
    std::size_t c = 0;
    for (const double value : {t, ref.r, ref.dr, ref.ddr, b.dx_min, b.dx_max, b.ddx_min, b.ddx_max,
                               b.dddx_min, b.dddx_max}) {
      row[c++] = value;
    }
    for (std::size_t f = 0; f < filters.size(); ++f) {
      const auto start = std::chrono::steady_clock::now();
      const filter::Sample out = filters[f]->step(ref, b);
      const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
      total_ns[f] += ns;
      max_ns[f] = std::max(max_ns[f], ns);
      row[c++] = out.state.x;
      row[c++] = out.state.dx;
      row[c++] = out.state.ddx;
      row[c++] = out.jerk;
    }
    sink.add_row(row);
    for (auto& summary : summaries) summary.add(row);
  }
  sink.end();
  for (std::size_t f = 0; f < filters.size(); ++f) {
    FilterSummary summary = summaries[f].finish();
    summary.mean_step_ns = total_ns[f] / static_cast<double>(samples);
    summary.max_step_ns = max_ns[f];
    run.filters.push_back(std::move(summary));
  }
  return run;
}

std::string filter_summary_json(const scenario::FilterScenario& s, const FilterRun& run) {
  io::JsonWriter json;
  json.begin_object()
      .value("name", s.header.name)
      .value("kind", std::string("filter"))
      .value("sample_time", s.header.sample_time)
      .value("samples", run.samples)
      .value("note", std::string("violations: largest excess over each bound (0: none); a state is judged "
                                 "against the bounds in force when the jerk producing it was chosen. "
                                 "settle_time: |x-r| within 1e-6 (relative) to the next breakpoint; "
                                 "exact_time: x, dx, ddx equal to the reference within 1e-9; null: never."));
  json.begin_array("filters");
  for (const FilterSummary& f : run.filters) {
    json.begin_object().value("name", f.name);
    json.begin_object("max_violation")
        .value("dx_min", f.violations.dx_min)
        .value("dx_max", f.violations.dx_max)
        .value("ddx_min", f.violations.ddx_min)
        .value("ddx_max", f.violations.ddx_max)
        .value("dddx_min", f.violations.dddx_min)
        .value("dddx_max", f.violations.dddx_max)
        .end_object();
    json.begin_array("reach");
    for (const BreakpointReach& r : f.reach) {
      json.begin_object().value("t", r.t);
      json.value("settle_time", r.settle_time < 0 ? NAN : r.settle_time);
      json.value("exact_time", r.exact_time < 0 ? NAN : r.exact_time);
      json.end_object();
    }
    json.end_array();
    json.value("jerk_sign_changes", f.jerk_sign_changes)
        .value("mean_step_ns", f.mean_step_ns)
        .value("max_step_ns", f.max_step_ns)
        .end_object();
  }
  json.end_array().end_object();
  return json.str();
}

}  // namespace tss::runner
