#include "simulation/manipulator_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "io/interrupt.hpp"
#include "io/json.hpp"
#include "io/trace_columns.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/holding_torque.hpp"

namespace tss::simulation {

namespace {

// ManipulatorSummary::jerk_sign_changes_per_second (docs/contracts.md#manipulator-summary): a jerk
// below the floor has no sign, and u moves above the speed (the count the scaling tests print).
constexpr double kJerkSignFloor = 1e-9;  // [u/s^3]
constexpr double kMovingSpeed = 1e-9;    // [u/s]

// How far x lies outside [lower, upper] (0 inside).
double excess(double x, double lower, double upper) {
  return std::max({lower - x, x - upper, 0.0});
}

void write_vector(io::JsonWriter& json, const std::string& key, const std::vector<double>& values) {
  json.begin_array(key);
  for (const double v : values) json.value(v);
  json.end_array();
}

}  // namespace

std::vector<std::string> manipulator_trace_columns(long joints) {
  namespace col = io::trace_columns;
  std::vector<std::string> columns{col::t, col::u_d, col::u, col::du, col::ddu, col::dddu};
  for (const char* quantity : {col::du, col::ddu, col::dddu}) {
    columns.push_back(col::bound_min(quantity));
    columns.push_back(col::bound_max(quantity));
  }
  for (long i = 1; i <= joints; ++i) {
    for (const char* name : {col::q_des, col::q, col::q_est, col::dq_des, col::dq, col::dq_est, col::ddq_des,
                             col::ddq_est, col::tau, col::dtau}) {
      columns.push_back(col::of_joint(name, i));
    }
  }
  // Beyond the contract, after every joint's group: the desired jerk q_d'''.
  for (long i = 1; i <= joints; ++i) columns.push_back(col::of_joint(col::dddq_des, i));
  columns.push_back(col::bounds_status);  // the TSS's flags (scaling::BoundsStatus); 0 without scaling
  return columns;
}

ManipulatorRunResult run_manipulator(const scenario::ManipulatorScenario& scenario) {
  return run_manipulator(scenario, nullptr);
}

ManipulatorRunResult run_manipulator(const scenario::ManipulatorScenario& scenario,
                                     std::unique_ptr<path::ParameterSource> source) {
  io::MemoryTraceSink sink;
  ManipulatorRunResult result = run_manipulator(scenario, std::move(source), sink);
  result.trace = std::move(sink.trace());
  return result;
}

ManipulatorRunResult run_manipulator(const scenario::ManipulatorScenario& scenario,
                                     std::unique_ptr<path::ParameterSource> source, io::TraceSink& sink) {
  return run_manipulator(scenario, measure_feedback_share(scenario), std::move(source), sink);
}

ManipulatorRunResult run_manipulator(const scenario::ManipulatorScenario& scenario, const FeedbackShare& share,
                                     std::unique_ptr<path::ParameterSource> source, io::TraceSink& sink) {
  const long n = scenario.dof();
  const long samples = scenario.header.sample_count();
  const std::vector<std::string> columns = manipulator_trace_columns(n);
  ManipulatorRunResult result;
  ManipulatorSummary& summary = result.summary;
  summary.name = scenario.header.name;
  summary.samples = samples;
  summary.sample_time = scenario.header.sample_time;
  summary.violations.assign(static_cast<std::size_t>(n), {});
  summary.max_tracking_error.assign(static_cast<std::size_t>(n), 0.0);
  summary.saturated_samples.assign(static_cast<std::size_t>(n), 0);
  if (!scenario.model_note.empty()) summary.notes.push_back(scenario.model_note);
  for (std::string& note : feedback_share_notes(scenario, share)) summary.notes.push_back(std::move(note));
  // The reserve is held back only by a scaled run; the time law alone holds nothing back.
  const Eigen::VectorXd reserve =
      scenario.scaling ? feedback_reserve(scenario, share).torque : Eigen::VectorXd::Zero(n);
  for (std::string& note : holding_torque_notes(scenario, reserve)) summary.notes.push_back(std::move(note));

  ClosedLoop loop(scenario, std::move(source));
  const auto& torque_min = loop.controller().torque_min();
  const auto& torque_max = loop.controller().torque_max();
  std::vector<double> row(columns.size());
  const double u_final = scenario.path->length();
  summary.motion_time = std::numeric_limits<double>::quiet_NaN();
  sink.begin(columns, static_cast<std::size_t>(samples));
  double step_total = 0, control_total = 0;
  long jerk_sign_changes = 0, moving_samples = 0;
  int last_jerk_sign = 0;

  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < samples; ++k) {
    io::throw_if_interrupted();
    const LoopSample& s = loop.step();
    const path::ParameterState& p = s.parameter.state;
    const path::ParameterBounds& b = s.parameter.bounds;
    const scaling::JointLimits& limits = scenario.limits.at(s.t);
    std::size_t c = 0;
    for (const double v : {s.t, s.desired.u, p.u, p.du, p.ddu, p.dddu, b.du_min, b.du_max, b.ddu_min,
                           b.ddu_max, b.dddu_min, b.dddu_max}) {
      row[c++] = v;
    }
    for (long i = 0; i < n; ++i) {
      const auto j = static_cast<std::size_t>(i);
      for (const double v : {s.reference.q[i], s.q[i], s.q_est[i], s.reference.dq[i], s.dq[i], s.dq_est[i],
                             s.reference.ddq[i], s.ddq_est[i], s.tau[i], s.dtau[i]}) {
        row[c++] = v;
      }
      JointViolation& v = summary.violations[j];
      v.velocity = std::max(v.velocity, excess(s.reference.dq[i], limits.velocity_min[i], limits.velocity_max[i]));
      v.acceleration = std::max(v.acceleration,
                                excess(s.reference.ddq[i], limits.acceleration_min[i], limits.acceleration_max[i]));
      v.jerk = std::max(v.jerk, excess(s.reference.dddq[i], limits.jerk_min[i], limits.jerk_max[i]));
      v.torque = std::max(v.torque, excess(s.tau[i], limits.torque_min[i], limits.torque_max[i]));
      v.torque_rate = std::max(v.torque_rate, excess(s.dtau[i], limits.torque_rate_min[i], limits.torque_rate_max[i]));
      summary.max_tracking_error[j] =
          std::max(summary.max_tracking_error[j], std::abs(s.reference.q[i] - s.q[i]));
      if (s.tau[i] <= torque_min[i] || s.tau[i] >= torque_max[i]) ++summary.saturated_samples[j];
    }
    for (long i = 0; i < n; ++i) row[c++] = s.reference.dddq[i];
    row[c++] = static_cast<double>(s.parameter.status);
    if (std::isnan(summary.motion_time) && at_path_end(p.u, u_final)) summary.motion_time = s.t;
    const int jerk_sign = (p.dddu > kJerkSignFloor) - (p.dddu < -kJerkSignFloor);
    if (jerk_sign != 0 && last_jerk_sign != 0 && jerk_sign != last_jerk_sign) ++jerk_sign_changes;
    if (jerk_sign != 0) last_jerk_sign = jerk_sign;
    if (p.du > kMovingSpeed) ++moving_samples;
    for (std::size_t flag = 0; flag < summary.status_samples.size(); ++flag) {
      if ((s.parameter.status >> flag) & 1u) ++summary.status_samples[flag];
    }
    sink.add_row(row);
    step_total += s.step_seconds;
    control_total += s.control_seconds;
    summary.max_step_seconds = std::max(summary.max_step_seconds, s.step_seconds);
    summary.max_control_seconds = std::max(summary.max_control_seconds, s.control_seconds);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sink.end();
  summary.real_time_factor = static_cast<double>(samples) * scenario.header.sample_time / wall;
  if (moving_samples > 0) {
    summary.jerk_sign_changes_per_second =
        static_cast<double>(jerk_sign_changes) / (static_cast<double>(moving_samples) * scenario.header.sample_time);
  }
  summary.mean_step_seconds = step_total / static_cast<double>(samples);
  summary.mean_control_seconds = control_total / static_cast<double>(samples);
  return result;
}

std::string manipulator_summary_json(const ManipulatorSummary& summary) {
  io::JsonWriter json;
  json.begin_object();
  json.value("name", summary.name);
  json.value("kind", std::string("manipulator"));
  json.value("samples", summary.samples);
  json.value("sample_time", summary.sample_time);
  json.begin_object("violations");
  json.value("kinematic_limits_measured_on", std::string("desired motion q_d', q_d'', q_d'''"));
  json.value("torque_limits_measured_on", std::string("commanded torque tau and its backward difference"));
  const auto write_violation = [&json](const JointViolation& v) {
    json.value("velocity", v.velocity);
    json.value("acceleration", v.acceleration);
    json.value("jerk", v.jerk);
    json.value("torque", v.torque);
    json.value("torque_rate", v.torque_rate);
  };
  JointViolation worst;
  json.begin_array("joints");
  for (std::size_t i = 0; i < summary.violations.size(); ++i) {
    const JointViolation& v = summary.violations[i];
    json.begin_object();
    json.value("joint", static_cast<long>(i + 1));
    write_violation(v);
    json.end_object();
    worst.velocity = std::max(worst.velocity, v.velocity);
    worst.acceleration = std::max(worst.acceleration, v.acceleration);
    worst.jerk = std::max(worst.jerk, v.jerk);
    worst.torque = std::max(worst.torque, v.torque);
    worst.torque_rate = std::max(worst.torque_rate, v.torque_rate);
  }
  json.end_array();
  json.begin_object("max");
  write_violation(worst);
  json.end_object();
  json.end_object();
  // High-speed feasibility (thesis §2.4) as it happened: samples per estimator flag.
  json.begin_object("bounds_status_samples");
  json.value("velocity_capped", summary.status_samples[0]);
  json.value("acceleration_infeasible", summary.status_samples[1]);
  json.value("jerk_infeasible", summary.status_samples[2]);
  json.value("recovering", summary.status_samples[3]);
  json.value("disturbed", summary.status_samples[4]);
  json.end_object();
  write_vector(json, "max_tracking_error", summary.max_tracking_error);
  json.begin_array("saturated_samples");
  for (const long count : summary.saturated_samples) json.value("", count);
  json.end_array();
  json.begin_array("notes");
  for (const std::string& note : summary.notes) json.value("", note);
  json.end_array();
  json.value("motion_time", summary.motion_time);
  json.value("jerk_sign_changes_per_second", summary.jerk_sign_changes_per_second);
  json.value("real_time_factor", summary.real_time_factor);
  json.begin_object("step_time");
  json.value("mean", summary.mean_step_seconds);
  json.value("max", summary.max_step_seconds);
  json.end_object();
  json.begin_object("control_time");
  json.value("mean", summary.mean_control_seconds);
  json.value("max", summary.max_control_seconds);
  json.end_object();
  json.end_object();
  return json.str();
}

}  // namespace tss::simulation
