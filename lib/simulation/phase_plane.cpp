#include "simulation/phase_plane.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

#include "scaling/toppra.hpp"
#include "simulation/controller_dynamics.hpp"
#include "simulation/manipulator_run.hpp"
#include "simulation/trajectory_scaling.hpp"
#include "simulation/uniform_slowdown.hpp"

namespace tss::simulation {

namespace {

constexpr std::size_t kOracleIntervals = 2000;

// The motion starts at the last sample before u_d first moves.
double motion_start(const path::TimeLaw& law, double sample_time) {
  const auto at = [&](long k) { return static_cast<double>(k) * sample_time; };
  long k = 0;
  while (at(k + 1) <= law.end_time() && !(law.sample(at(k + 1)).du > 0)) ++k;
  return at(k);
}

// A time law sampled every period until it ends; its time from motion_start to u_f as
// motion_time counts it.
PhaseCurve law_curve(std::string name, const path::TimeLaw& law, double sample_time, double u_final) {
  PhaseCurve c{std::move(name), {}, {}, {}};
  const double start = motion_start(law, sample_time);
  for (long k = 0; static_cast<double>(k) * sample_time <= law.end_time() + sample_time; ++k) {
    const double t = static_cast<double>(k) * sample_time;
    const path::ParameterState p = law.sample(t);
    c.u.push_back(p.u);
    c.du.push_back(p.du);
    if (!c.time && at_path_end(p.u, u_final)) c.time = t - start;
  }
  return c;
}

PhaseCurve run_curve(std::string name, scenario::ManipulatorScenario s, scaling::ScalingMethod method,
                     double start) {
  s.scaling_settings.method = method;
  const ManipulatorRunResult run = run_manipulator(s, make_trajectory_scaling(s));
  const io::Trace& trace = run.trace;
  PhaseCurve c{std::move(name), trace.column(trace.column_index("u")), trace.column(trace.column_index("du")), {}};
  if (!std::isnan(run.summary.motion_time)) c.time = run.summary.motion_time - start;
  return c;
}

}  // namespace

PhasePlane phase_plane(const scenario::ManipulatorScenario& scenario) {
  PhasePlane out;
  const double u_final = scenario.path->length();
  const double T = scenario.header.sample_time;

  ControllerDynamics dynamics(*scenario.model, scenario.controller);
  const scaling::ToppraResult oracle = scaling::toppra(*scenario.path, dynamics, scenario.limits.at(0), kOracleIntervals);
  out.oracle.name = "time-optimal, no jerk (TOPP-RA)";
  if (oracle.status == scaling::ToppraStatus::ok) {
    out.oracle.u = oracle.u;
    for (const double x : oracle.x) out.oracle.du.push_back(std::sqrt(x));
    out.oracle.time = oracle.time;
  }

  const auto tss = make_profile_scaling(scenario, measure_feedback_share(scenario));
  const scaling::SpeedProfile& profile = tss->speed_profile();
  out.profile.name = "speed profile (profile method)";
  for (std::size_t i = 0; i < profile.squared_speed().size(); ++i) {
    out.profile.u.push_back(static_cast<double>(i) * profile.spacing());
    out.profile.du.push_back(std::sqrt(profile.squared_speed()[i]));
  }

  out.time_law = law_curve("time law u_d", *scenario.time_law, T, u_final);
  scenario::ManipulatorScenario unscaled = scenario;
  unscaled.scaling = false;
  if (const auto uniform = fastest_uniform_slowdown(unscaled)) {
    out.slowdown = uniform->slowdown;
    const scenario::ManipulatorScenario slow = slowed_down(unscaled, uniform->slowdown);
    char name[64];
    std::snprintf(name, sizeof name, "uniformly slowed law (k = %.3f)", uniform->slowdown);
    out.uniform = law_curve(name, *slow.time_law, T, u_final);
  }
  const double start = motion_start(*scenario.time_law, T);
  out.runs.push_back(run_curve("run, profile method", scenario, scaling::ScalingMethod::profile, start));
  out.runs.push_back(run_curve("run, reactive method", scenario, scaling::ScalingMethod::reactive, start));
  return out;
}

}  // namespace tss::simulation
