#pragma once
// A whole manipulator scenario run: the closed loop stepped over [0, duration], recorded as a
// trace with the manipulator columns of docs/contracts.md#manipulator-trace-columns, and a summary.
//
// Trace columns: t, u_d, u, du, ddu, dddu, du_min, du_max, ddu_min, ddu_max, dddu_min,
// dddu_max, then for each joint i = 1..N: q_des.i, q.i, q_est.i, dq_des.i, dq.i, dq_est.i,
// ddq_des.i, ddq_est.i, tau.i, dtau.i; after all joints, dddq_des.i (the desired jerk) and
// bounds_status (the TSS's scaling::BoundsStatus flags, 0 without scaling). The bound columns hold what the parameter source used;
// without scaling no bound is applied and they read -inf / +inf. tau is the commanded
// (saturated) torque held from t on; dtau its backward difference over one period.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "io/trace.hpp"
#include "io/trace_sink.hpp"
#include "path/parameter_source.hpp"
#include "scenario/manipulator_scenario.hpp"
#include "simulation/feedback_share.hpp"

namespace tss::simulation {

// Largest amount by which a joint exceeded each of its limits over the run (0 when never).
// Velocity, acceleration and jerk are measured on the desired motion q_d', q_d'', q_d''' (what
// the path and the time law ask of the joint); torque and torque rate on the commanded torque
// tau and its backward difference dtau.
struct JointViolation {
  double velocity = 0, acceleration = 0, jerk = 0, torque = 0, torque_rate = 0;
};

struct ManipulatorSummary {
  std::string name;
  long samples = 0;
  double sample_time = 0;                   // [s]
  std::vector<JointViolation> violations;   // per joint
  std::vector<double> max_tracking_error;   // per joint, max |q_d - q| [rad]
  std::vector<long> saturated_samples;      // per joint, samples with tau at an actuator limit
  // Samples in which the TSS reported each flag, in bit order of scaling::BoundsStatus:
  // velocity_capped, acceleration_infeasible, jerk_infeasible, recovering (all 0 without scaling).
  std::array<long, 5> status_samples{};
  // First sample time at which u is at the end of the path, within 1e-4 (1 + u_f) of u_f (the
  // reactive TSS creeps over the last 1e-4, docs/contracts.md#manipulator-summary); NaN when the
  // run ends before (written as null).
  double motion_time = 0;                   // [s]
  // Sign changes of u''' (beyond +-1e-9 u/s^3; a zero keeps the last sign) per second of motion,
  // the samples with u' > 1e-9 u/s; 0 where u never moves [1/s].
  double jerk_sign_changes_per_second = 0;
  double real_time_factor = 0;              // simulated time / wall-clock time of the run
  double mean_step_seconds = 0, max_step_seconds = 0;        // one control period, with physics
  double mean_control_seconds = 0, max_control_seconds = 0;  // sensor, Kalman, source, IDC only
  std::vector<std::string> notes;  // what of the scenario the run ignored (the model's servos)
};

struct ManipulatorRunResult {
  io::Trace trace;  // empty when the rows went to a sink
  ManipulatorSummary summary;
};

std::vector<std::string> manipulator_trace_columns(long joints);

// Whether u has reached the end of the path, u_f, as motion_time counts it (to 1e-4 of 1 + u_f).
inline bool at_path_end(double u, double u_final) { return u >= u_final - 1e-4 * (1 + u_final); }

// Runs the scenario with u = u_d (scaling: false).
ManipulatorRunResult run_manipulator(const scenario::ManipulatorScenario& scenario);
// Runs it with u from the given source (for example the TSS).
ManipulatorRunResult run_manipulator(const scenario::ManipulatorScenario& scenario,
                                     std::unique_ptr<path::ParameterSource> source);
// The rows handed to sink as they are made (begin, add_row per sample, end) instead of kept;
// source null: u = u_d. Checks for SIGINT and SIGTERM every sample (io::throw_if_interrupted).
ManipulatorRunResult run_manipulator(const scenario::ManipulatorScenario& scenario,
                                     std::unique_ptr<path::ParameterSource> source, io::TraceSink& sink);
// With the feedback share measured already (feedback_share.hpp), for the run's notes: the one a
// TSS handed in was made with (make_trajectory_scaling(scenario, share)). The overloads above
// measure it themselves.
ManipulatorRunResult run_manipulator(const scenario::ManipulatorScenario& scenario, const FeedbackShare& share,
                                     std::unique_ptr<path::ParameterSource> source, io::TraceSink& sink);

// The summary as JSON text (the caller writes it atomically, e.g. io::write_file_atomically).
std::string manipulator_summary_json(const ManipulatorSummary& summary);

}  // namespace tss::simulation
