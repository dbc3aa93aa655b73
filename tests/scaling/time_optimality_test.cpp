// How close the two TSS methods come to time-optimal, on every scenario pair
// scenarios/manipulator/<case>-noscale.yaml / <case>-scaled.yaml whose time law ends within the
// scenario. Two references: the TOPP-RA oracle (scaling/toppra.hpp; a lower bound, as it ignores
// jerk and torque rate) on the controller's model with the limits in force at t = 0, and the
// fastest uniform slow-down of the time law (simulation/uniform_slowdown.hpp). Printed per case:
// T*, k and T_u, and per method the motion time T_m, T_m / T*, T_m / T_u and the run's largest
// excess over each kind of limit; at the end the geometric mean of T_m / T_u per method.
//
// Motion times: from the time law's start (first sample with u_d > 0, minus one period) to the
// first sample from which u stays within 1e-9 u_f of u_f; for the uniform slow-down, from k times
// the law's start to the slowed law's end. A method's run that has not finished 0.5 s before the
// scenario's end is made again with the duration extended to max(duration, 3 T_u + 1 s).
//
// Asserted are only sanity checks: the oracle succeeds (cyclic paths are skipped, saying so, if
// it does not), T* > 0, T* <= T_u and T* <= T_m, the last two up to 1 % (the oracle's grid, and
// the torque tolerance of the uniform slow-down). They hold only where no later limit is wider
// than those at t = 0: when limits widen later (the recovery cases) the oracle at t = 0 is no
// lower bound, and only T* > 0 is asserted. On limit-change cases the uniform slow-down keeps the
// new limits from the change on, whereas the methods are given kRecoveryWindow to get there.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "scaling/joint_limits.hpp"
#include "scaling/toppra.hpp"
#include "scenario/manipulator_scenario.hpp"
#include "scenario/yaml_map.hpp"
#include "simulation/controller_dynamics.hpp"
#include "simulation/manipulator_run.hpp"
#include "simulation/trajectory_scaling.hpp"
#include "simulation/uniform_slowdown.hpp"

namespace tss::test {
namespace {

using namespace scaling;
using simulation::fastest_uniform_slowdown;
using simulation::Tolerances;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kOracleIntervals = 2000;
constexpr double kFinishedWithin = 1e-9;    // of u_f
constexpr double kLowerBoundSlack = 0.01;   // relative, for T* <= T_u and T* <= T_m
constexpr double kRecoveryWindow = 0.6;     // [s] not judged after a limit change (as tss_runs_test.cpp)
constexpr double kStayed = 0.5;             // [s] at u_f before the scenario's own end, or the run is extended

const std::filesystem::path kDir = TSS_SOURCE_DIR "/scenarios/manipulator";

scenario::ManipulatorScenario load(const std::filesystem::path& file) {
  return scenario::read_manipulator_scenario(scenario::load_yaml_file(file), file);
}

// Every later limit interval within the one in force at t = 0: the oracle's limits are then the
// widest ever in force, and its time a lower bound for the whole run.
bool initial_limits_are_widest(const scenario::ManipulatorScenario& s) {
  using L = scaling::JointLimits;
  const L& initial = s.limits.at(0);
  for (const auto& change : s.limits.rows()) {
    for (const auto& [lower, upper] : {std::pair{&L::velocity_min, &L::velocity_max},
                                       std::pair{&L::acceleration_min, &L::acceleration_max},
                                       std::pair{&L::jerk_min, &L::jerk_max}, std::pair{&L::torque_min, &L::torque_max},
                                       std::pair{&L::torque_rate_min, &L::torque_rate_max}}) {
      for (Eigen::Index j = 0; j < (initial.*lower).size(); ++j) {
        if ((change.value.*lower)[j] < (initial.*lower)[j] || (change.value.*upper)[j] > (initial.*upper)[j]) {
          return false;
        }
      }
    }
  }
  return true;
}

// First sample with u_d > 0, minus one period: when the time law starts [s].
double law_start(const path::TimeLaw& law, double period, double duration) {
  for (long k = 0; static_cast<double>(k) * period <= duration; ++k) {
    if (law.sample(static_cast<double>(k) * period).u > 0) return static_cast<double>(k - 1) * period;
  }
  return kInf;
}

struct MethodResult {
  std::optional<double> motion_time;  // [s], empty: did not finish
  double end_gap = 0;                 // u_f - u at the last sample [u]
  double excess[5] = {-kInf, -kInf, -kInf, -kInf, -kInf};  // tau, dtau, dq, ddq, dddq: fraction of the limit
};

MethodResult measure(const scenario::ManipulatorScenario& s, const io::Trace& t) {
  MethodResult out;
  const std::size_t ci_t = 0, ci_u = t.column_index("u"), ci_ud = t.column_index("u_d");
  const double u_f = s.path->length(), period = s.header.sample_time;
  double start = kInf;
  std::optional<double> finish;
  for (std::size_t k = 0; k < t.row_count(); ++k) {
    if (start == kInf && t.at(k, ci_ud) > 0) start = t.at(k, ci_t) - period;
    const bool there = std::abs(t.at(k, ci_u) - u_f) <= kFinishedWithin * u_f;
    if (!there) {
      finish.reset();
    } else if (!finish) {
      finish = t.at(k, ci_t);
    }
  }
  if (finish && start < kInf) out.motion_time = *finish - start;
  if (t.row_count() > 0) out.end_gap = u_f - t.at(t.row_count() - 1, ci_u);

  static const char* const kColumns[5] = {"tau", "dtau", "dq_des", "ddq_des", "dddq_des"};
  using L = scaling::JointLimits;
  static constexpr Eigen::VectorXd L::*kLower[5] = {&L::torque_min, &L::torque_rate_min, &L::velocity_min,
                                                    &L::acceleration_min, &L::jerk_min};
  static constexpr Eigen::VectorXd L::*kUpper[5] = {&L::torque_max, &L::torque_rate_max, &L::velocity_max,
                                                    &L::acceleration_max, &L::jerk_max};
  std::vector<std::size_t> columns;
  for (Eigen::Index i = 0; i < s.dof(); ++i) {
    for (const char* name : kColumns) {
      std::string column = name;
      column += ".";
      column += std::to_string(i + 1);
      columns.push_back(t.column_index(column));
    }
  }
  for (std::size_t k = 0; k < t.row_count(); ++k) {
    const double time = t.at(k, ci_t);
    bool recovering = false;
    for (const auto& change : s.limits.rows()) {
      recovering |= change.t > 0 && time >= change.t && time < change.t + kRecoveryWindow;
    }
    if (recovering) continue;
    const scaling::JointLimits& limits = s.limits.at(time);
    for (std::size_t j = 0; j < static_cast<std::size_t>(s.dof()); ++j) {
      for (std::size_t c = 0; c < 5; ++c) {
        const double lo = (limits.*kLower[c])[static_cast<Eigen::Index>(j)];
        const double hi = (limits.*kUpper[c])[static_cast<Eigen::Index>(j)];
        const double value = t.at(k, columns[j * 5 + c]);
        const double scale = std::max(std::abs(lo), std::abs(hi));
        out.excess[c] = std::max(out.excess[c], std::max(value - hi, lo - value) / scale);
      }
    }
  }
  return out;
}

std::string format_time(const std::optional<double>& t) {
  if (!t) return "did not finish";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4f s", *t);
  return buffer;
}

TEST(TimeOptimality, BothMethodsAgainstTheOracleAndTheUniformSlowdown) {
  const auto began = std::chrono::steady_clock::now();
  std::vector<std::string> cases;
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    const std::string name = entry.path().filename().string();
    const std::string suffix = "-scaled.yaml";
    if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string base = name.substr(0, name.size() - suffix.size());
    if (std::filesystem::exists(kDir / (base + "-noscale.yaml"))) cases.push_back(base);
  }
  std::sort(cases.begin(), cases.end());
  ASSERT_FALSE(cases.empty());

  const scaling::ScalingMethod kMethods[2] = {scaling::ScalingMethod::reactive, scaling::ScalingMethod::profile};
  double log_sum[2] = {0, 0};
  int finished[2] = {0, 0}, not_slower[2] = {0, 0}, compared = 0;
  std::vector<std::string> extended, skipped;

  std::printf("Times: T* TOPP-RA oracle (limits at t = 0, N = %zu); T_u fastest uniform slow-down (k); T_m each "
              "method, to |u - u_f| <= 1e-9 u_f for good, then T_m / T* and T_m / T_u; method+: run extended to "
              "3 T_u + 1 s. Excess: largest over the run as a fraction of the limit, tau/dtau/dq/ddq/dddq "
              "(negative: margin; 0.6 s after a limit change not judged).\n",
              kOracleIntervals);
  for (const std::string& name : cases) {
    const auto scaled = load(kDir / (name + "-scaled.yaml"));
    const auto unscaled = load(kDir / (name + "-noscale.yaml"));
    ASSERT_TRUE(scaled.scaling) << name;
    ASSERT_FALSE(unscaled.scaling) << name;
    if (scaled.time_law->end_time() > scaled.header.duration) {
      skipped.push_back(name + " (its time law ends after the scenario)");
      continue;
    }
    const bool cyclic = scaled.path_type == "cyclic";
    const bool bound_holds = initial_limits_are_widest(scaled);

    simulation::ControllerDynamics model(*scaled.model, scaled.controller);
    const ToppraResult oracle = toppra(*scaled.path, model, scaled.limits.at(0), kOracleIntervals);
    if (oracle.status != ToppraStatus::ok) {
      if (cyclic) {
        skipped.push_back(name + " (cyclic path; the oracle failed: " +
                          (oracle.status == ToppraStatus::infeasible_state ? "infeasible state" : "uncontrollable") +
                          " at grid point " + std::to_string(oracle.failed_index) + ")");
        continue;
      }
      ADD_FAILURE() << name << ": the oracle failed at grid point " << oracle.failed_index;
      continue;
    }
    const double t_star = oracle.time;
    EXPECT_GT(t_star, 0) << name;

    const auto uniform = fastest_uniform_slowdown(unscaled, Tolerances{});
    const double start = law_start(*unscaled.time_law, unscaled.header.sample_time, unscaled.header.duration);
    std::optional<double> t_u;
    if (uniform) t_u = uniform->end_time - uniform->slowdown * start;
    if (t_u && bound_holds) {
      EXPECT_LE(t_star, *t_u * (1 + kLowerBoundSlack)) << name;
    }

    std::string line;
    char buffer[512];
    std::snprintf(buffer, sizeof buffer, "%-22s T* %.4f s | k %s T_u %s", name.c_str(), t_star,
                  uniform ? std::to_string(uniform->slowdown).substr(0, 5).c_str() : "none",
                  t_u ? format_time(*t_u).c_str() : "-");
    line = buffer;
    double ratio_u[2] = {0, 0};
    for (int m = 0; m < 2; ++m) {
      auto s = scaled;
      s.scaling_settings.method = kMethods[m];
      MethodResult r = measure(s, simulation::run_manipulator(s, simulation::make_trajectory_scaling(s)).trace);
      // Finished, and stayed there for kStayed at least: the scenario's own duration will do.
      // Otherwise the run is made again, longer (the profile method costs up to 3 s of CPU per
      // simulated second on the 7-joint arm, so the longer run only where needed).
      const double finished_at = r.motion_time ? start + *r.motion_time : kInf;
      bool was_extended = false;
      if (t_u && finished_at + kStayed > s.header.duration && 3 * *t_u + 1 > s.header.duration) {
        s.header.duration = 3 * *t_u + 1;
        r = measure(s, simulation::run_manipulator(s, simulation::make_trajectory_scaling(s)).trace);
        was_extended = true;
        std::snprintf(buffer, sizeof buffer, "%s, %s (%.1f s to %.2f s)", name.c_str(), scaling::method_name(kMethods[m]),
                      scaled.header.duration, s.header.duration);
        extended.push_back(buffer);
      }
      if (r.motion_time) {
        std::snprintf(buffer, sizeof buffer, " | %s%s %s", scaling::method_name(kMethods[m]), was_extended ? "+" : "",
                      format_time(r.motion_time).c_str());
      } else {
        std::snprintf(buffer, sizeof buffer, " | %s%s did not finish (u_f - u %.2g at the end)", scaling::method_name(kMethods[m]),
                      was_extended ? "+" : "", r.end_gap);
      }
      line += buffer;
      if (r.motion_time) {
        const double tm = *r.motion_time;
        if (bound_holds) {
          EXPECT_GE(tm, t_star * (1 - kLowerBoundSlack)) << name << " " << scaling::method_name(kMethods[m]);
        }
        std::snprintf(buffer, sizeof buffer, " /T* %.3f", tm / t_star);
        line += buffer;
        if (t_u) {
          ratio_u[m] = tm / *t_u;
          std::snprintf(buffer, sizeof buffer, " /T_u %.3f", ratio_u[m]);
          line += buffer;
        }
      }
      std::snprintf(buffer, sizeof buffer, " exc %.3g/%.3g/%.3g/%.3g/%.3g", r.excess[0], r.excess[1], r.excess[2],
                    r.excess[3], r.excess[4]);
      line += buffer;
      if (r.motion_time && t_u) {
        ++finished[m];
        log_sum[m] += std::log(ratio_u[m]);
        if (*r.motion_time <= *t_u) ++not_slower[m];
      }
    }
    if (t_u) ++compared;
    if (!bound_holds) line += " [limits widen later: T* no lower bound]";
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  }
  for (int m = 0; m < 2; ++m) {
    std::printf("%s: geometric mean of T_m / T_u over the %d cases that finished %.3f; never slower than the uniform "
                "slow-down in %d of %d cases\n",
                scaling::method_name(kMethods[m]), finished[m], finished[m] > 0 ? std::exp(log_sum[m] / finished[m]) : 0.0,
                not_slower[m], compared);
  }
  for (const auto& e : extended) std::printf("extended: %s\n", e.c_str());
  for (const auto& e : skipped) std::printf("skipped: %s\n", e.c_str());
  std::printf("wall time %.1f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count());
}

}  // namespace
}  // namespace tss::test
