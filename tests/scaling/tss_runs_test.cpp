// The Trajectory Scaling System on the simulated arms (docs/manipulator.md#trajectory-scaling-reactive-method): every pair of scenarios
// scenarios/manipulator/<case>-noscale.yaml / <case>-scaled.yaml is run, and every sample of the
// scaled run is checked: each joint limit (velocity, acceleration and jerk of the desired motion,
// commanded torque and its rate) holds within the tolerances below, u follows the path and only
// delays (never ahead of u_d), and the unscaled run of the same case does violate a limit.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "containment.hpp"
#include "path/path.hpp"
#include "runner/check.hpp"
#include "scenario/manipulator_scenario.hpp"
#include "scenario/yaml_map.hpp"
#include "simulation/manipulator_run.hpp"
#include "simulation/trajectory_scaling.hpp"
#include "support/scenario_files.hpp"

namespace tss::scaling {
namespace {

// Tolerances, as a fraction of each limit's magnitude. The bounds are exact at the current
// state only, so the state-dependent ones (torque above all, through the controller's
// feedback and the arm's configuration-dependent inertia) can be overshot a little.
constexpr double kKinematicTolerance = 0.005;
constexpr double kTorqueTolerance = 0.03;  // measured: 0.027 on puma560-torque
constexpr double kTorqueRateTolerance = 0.005;
// After limits drop below the current motion, the excess is unavoidable until the filter has
// slowed u down; samples within this window after a change are not judged.
constexpr double kRecoveryWindow = 0.6;  // [s]
// u - u_d [u]: catching up near the end of a path, as the bounds tighten with the speed, u can
// pass u_d by a little (measured: 0.03 on puma560-jerk, below 1e-4 elsewhere).
constexpr double kLeadTolerance = 0.05;
// Backward motion along the path [u/s]: R- = 0, but the bounds change every sample and the
// filter's invariance holds for constant bounds only; after the end-of-path overshoot above,
// u' dips below zero (measured: -0.047 u/s on puma560-jerk, 0 elsewhere).
constexpr double kBackwardSpeedTolerance = 0.05;
// |u - u_d| for a feasible time law: the look-ahead caps are slightly conservative (reactive:
// measured 1.3e-5 and 1.6e-6); the profile method's speed targets more so, as measured: 7.8e-4 on
// planar2-line, 0.0084 on puma560-spline (docs/tss.md#what-holds-and-what-does-not).
constexpr double kFeasibleGap[2] = {5e-5, 0.01};

// The scenario with its TSS's method set: the tests name the method whose figures they assert.
scenario::ManipulatorScenario load(const std::filesystem::path& file, ScalingMethod method) {
  auto s = scenario::read_manipulator_scenario(scenario::load_yaml_file(file), file);
  s.scaling_settings.method = method;
  return s;
}

struct Excess {
  double worst = 0;  // largest excess over tolerance, as a fraction of the limit
  std::string where;
};

// Largest relative excess of a run over its limits, sample by sample.
Excess judge(const scenario::ManipulatorScenario& s, const io::Trace& trace, double kinematic, double torque,
             double torque_rate) {
  Excess out;
  const auto n = s.dof();
  for (std::size_t k = 0; k < trace.row_count(); ++k) {
    const double t = trace.at(k, 0);
    bool recovering = false;
    for (const auto& change : s.limits.rows()) {
      recovering |= change.t > 0 && t >= change.t && t < change.t + kRecoveryWindow;
    }
    if (recovering) continue;
    const scaling::JointLimits& limits = s.limits.at(t);
    for (Eigen::Index i = 0; i < n; ++i) {
      std::string joint = ".";  // appended, not concatenated: GCC 12 warns falsely (-Wrestrict) on "." + s
      joint += std::to_string(i + 1);
      const auto check = [&](const char* column, double lower, double upper, double tolerance) {
        const double value = trace.at(k, trace.column_index(column + joint));
        const double scale = std::max(std::abs(lower), std::abs(upper));
        const double excess = (std::max(value - upper, lower - value)) / scale - tolerance;
        if (excess > out.worst) {
          out.worst = excess;
          out.where = std::string(column) + joint + " at t = " + std::to_string(t) + " s: " + std::to_string(value);
        }
      };
      check("dq_des", limits.velocity_min[i], limits.velocity_max[i], kinematic);
      check("ddq_des", limits.acceleration_min[i], limits.acceleration_max[i], kinematic);
      check("dddq_des", limits.jerk_min[i], limits.jerk_max[i], kinematic);
      check("tau", limits.torque_min[i], limits.torque_max[i], torque);
      check("dtau", limits.torque_rate_min[i], limits.torque_rate_max[i], torque_rate);
    }
  }
  return out;
}

class ScalingPair : public ::testing::TestWithParam<std::string> {};

TEST_P(ScalingPair, LimitsHoldWithScalingAndNotWithout) {
  const std::filesystem::path dir = TSS_SOURCE_DIR "/scenarios/manipulator";
  const auto scaled = load(dir / (GetParam() + "-scaled.yaml"), ScalingMethod::reactive);
  const auto unscaled = load(dir / (GetParam() + "-noscale.yaml"), ScalingMethod::reactive);
  ASSERT_TRUE(scaled.scaling);
  ASSERT_FALSE(unscaled.scaling);

  const auto with = simulation::run_manipulator(scaled, simulation::make_trajectory_scaling(scaled));
  const auto without = simulation::run_manipulator(unscaled);

  const Excess e = judge(scaled, with.trace, kKinematicTolerance, kTorqueTolerance, kTorqueRateTolerance);
  EXPECT_LE(e.worst, 0) << "with scaling, beyond tolerance: " << e.where;
  const Excess e0 = judge(unscaled, without.trace, kKinematicTolerance, kTorqueTolerance, kTorqueRateTolerance);
  EXPECT_GT(e0.worst, 0) << "the unscaled run must violate a limit, or the case proves nothing";

  // u follows the path and only delays: 0 <= u <= u_f, u' >= 0, u <= u_d, q_d = f(u).
  const io::Trace& t = with.trace;
  const std::size_t u = t.column_index("u"), u_d = t.column_index("u_d"), du = t.column_index("du");
  path::PathPoint point(scaled.dof());
  double lead = 0, path_error = 0, backward = 0;
  for (std::size_t k = 0; k < t.row_count(); ++k) {
    EXPECT_GE(t.at(k, u), 0);
    EXPECT_LE(t.at(k, u), scaled.path->length() + kLeadTolerance);
    EXPECT_GE(t.at(k, du), -kBackwardSpeedTolerance);
    lead = std::max(lead, t.at(k, u) - t.at(k, u_d));
    backward = std::max(backward, -t.at(k, du));
    scaled.path->evaluate(t.at(k, u), point);
    for (Eigen::Index i = 0; i < scaled.dof(); ++i) {
      path_error = std::max(path_error, std::abs(point.f[i] - t.at(k, t.column_index("q_des." + std::to_string(i + 1)))));
    }
  }
  EXPECT_LE(lead, kLeadTolerance);
  // The filter is never handed an invalid interval: R- <= 0 <= R+, S- < 0 <= S+, U- < 0 < U+.
  for (std::size_t k = 0; k < t.row_count(); ++k) {
    const auto b = [&](const char* name) { return t.at(k, t.column_index(name)); };
    ASSERT_TRUE(b("du_min") <= 0 && b("du_max") >= 0 && b("ddu_min") < 0 && b("ddu_max") >= 0 &&
                b("dddu_min") < 0 && b("dddu_max") > 0 && std::isfinite(b("du_max")) && std::isfinite(b("ddu_min")) &&
                std::isfinite(b("dddu_max")))
        << "invalid bounds at t = " << t.at(k, 0);
  }
  EXPECT_LE(path_error, 1e-12);
  // Measured excesses, tolerance-free, for the record.
  const Excess raw = judge(scaled, with.trace, 0, 0, 0);
  const Excess raw0 = judge(unscaled, without.trace, 0, 0, 0);
  std::printf("%s: largest excess over a limit, as a fraction of it: scaled %.4g (%s), unscaled %.4g (%s); "
              "u ahead of u_d at most %.3g; backward speed at most %.3g; final delay u_d - u %.4g\n",
              GetParam().c_str(), raw.worst, raw.where.c_str(), raw0.worst, raw0.where.c_str(), lead, backward,
              t.at(t.row_count() - 1, u_d) - t.at(t.row_count() - 1, u));
}

INSTANTIATE_TEST_SUITE_P(BothArms, ScalingPair,
                         ::testing::Values("planar2-torque", "planar2-jerk", "planar2-limit-change", "planar2-cyclic",
                                           "planar2-recovery", "puma560-torque", "puma560-jerk",
                                           "puma560-limit-change", "puma560-cyclic", "puma560-recovery"));

// The profile method (scaling_options.method: profile) on the same pairs. Asserted: kinematic
// limits on every sample within 2e-6 of the limit (4e-16 measured), u never goes back (beyond
// rounding), is never more than 1e-9 of u_f ahead of u_d (the TSS issue's target; 1.4e-10 measured
// on puma560-torque, 6.9e-8 before the reference osculated u_d, docs/tss.md#online), does not
// creep: once within 1e-3 of u_f with 0.5 s of the run left, it ends exactly on u_f; and (2.11):
// every sample whose u', u'', u''' lie outside the intervals reported with it (by 1e-9) is a
// declared one, a recovery after a limit change or a disturbance faster than the motion.
// Torque and the jerk's sign changes are printed as measured
// (docs/tss.md#what-holds-and-what-does-not).
TEST_P(ScalingPair, ProfileMethodKeepsKinematicLimitsAndEndsExactly) {
  const std::filesystem::path dir = TSS_SOURCE_DIR "/scenarios/manipulator";
  auto s = load(dir / (GetParam() + "-scaled.yaml"), ScalingMethod::profile);
  const auto run = simulation::run_manipulator(s, simulation::make_trajectory_scaling(s));
  const io::Trace& t = run.trace;
  const Excess kinematic = judge(s, t, 2e-6, 1e9, 1e9);
  EXPECT_LE(kinematic.worst, 0) << kinematic.where;
  const Excess raw = judge(s, t, 0, 0, 0);
  const std::size_t u = t.column_index("u"), u_d = t.column_index("u_d");
  double lead = 0;
  long backward = 0;
  for (std::size_t k = 0; k < t.row_count(); ++k) {
    lead = std::max(lead, t.at(k, u) - t.at(k, u_d));
    if (k > 0 && t.at(k, u) < t.at(k - 1, u) - 1e-12 * s.path->length()) ++backward;
  }
  EXPECT_EQ(backward, 0);
  EXPECT_LE(lead, 1e-9 * s.path->length());
  const test::Containment inside = test::containment(t);
  EXPECT_EQ(inside.undeclared, 0) << inside.outside << " samples outside, by up to " << inside.worst;
  const std::size_t last = t.row_count() - 1;
  const double end_gap = s.path->length() - t.at(last, u);
  for (std::size_t k = 0; k < t.row_count(); ++k) {
    if (t.at(k, u) >= (1 - 1e-3) * s.path->length()) {
      if (t.at(k, 0) + 0.5 <= s.header.duration) {
        EXPECT_LE(std::abs(end_gap), 1e-9 * s.path->length()) << "u came near u_f at t = " << t.at(k, 0);
      }
      break;
    }
  }
  std::printf("%s, profile method: limit excess %.3g (%s); u ahead of u_d %.3g; state outside the reported "
              "bounds in %ld samples (by up to %.3g; recovering %ld, disturbed %ld); jerk sign changes %.1f per "
              "second of motion; u_f - u at the end %.3g\n",
              GetParam().c_str(), raw.worst, raw.where.c_str(), lead, inside.outside, inside.worst,
              run.summary.status_samples[3], run.summary.status_samples[4],
              run.summary.jerk_sign_changes_per_second, end_gap);
}

// The largest excess over several runs, and where.
struct WorstRun {
  double excess = 0;
  std::string where;
  void take(const Excess& e, const std::string& run) {
    if (e.worst <= excess) return;
    excess = e.worst;
    where = run + ", " + e.where;
  }
};

// Every scaled scenario of the directory (harder pairs and the third arm included) with the
// profile method, changed by `adjust` first: each run's torque or torque-rate excess printed
// (kinematic limits are not judged: a tolerance of 1, their excess is never positive), the largest
// returned.
WorstRun worst_torque_excess(const char* label, const std::function<void(scenario::ManipulatorScenario&)>& adjust) {
  const std::vector<std::filesystem::path> files = testing::scaled_scenario_files();
  EXPECT_GE(files.size(), 20u);
  WorstRun worst;
  for (const auto& file : files) {
    auto s = load(file, ScalingMethod::profile);
    adjust(s);
    const auto run = simulation::run_manipulator(s, simulation::make_trajectory_scaling(s));
    const Excess e = judge(s, run.trace, 1.0, 0, 0);
    std::printf("%s, %s: torque or torque-rate excess %.3g of the limit (%s)\n", s.header.name.c_str(), label, e.worst,
                e.where.c_str());
    worst.take(e, s.header.name);
  }
  std::printf("largest torque or torque-rate excess %s: %.3g (%s)\n", label, worst.excess, worst.where.c_str());
  return worst;
}

// The TSS issue asks the commanded torque and torque rate to hold within 1 % of their limits with
// the scenario's noise and model error: every scaled scenario as it is. 0 measured on all 20
// (0.024 before the reserve covered the disturbance's play and the noise beyond it,
// docs/tss.md#feedback-reserve).
TEST(Scaling, ProfileMethodHoldsTheTorqueWithNoise) {
  const WorstRun worst = worst_torque_excess("with noise", [](scenario::ManipulatorScenario&) {});
  EXPECT_LE(worst.excess, 0.01) << worst.where;
}

// And within 1e-3 with the exact model and no sensor noise: the sensor's noise and quantisation
// set to 0 (the Kalman filter kept as the scenario tunes it), the controller's model the plant's
// (mass_scale 1). The IDC's feedback on the plant's lag behind each fast change of u'' is modelled
// (docs/tss.md#the-plants-lag; 7.7e-3 on iiwa7-torque4x before), and the measured disturbance is
// carried over its low-pass's lag (docs/tss.md#feedback-reserve; 1.22e-3 on puma560-torque2x
// before, joint 1 after its reversal). 9.1e-5 measured.
constexpr double kNoiseFreeTorqueTolerance = 1e-3;

TEST(Scaling, ProfileMethodWithoutNoiseHoldsTheTorque) {
  const WorstRun worst = worst_torque_excess("without noise", [](scenario::ManipulatorScenario& s) {
    ASSERT_EQ(s.controller.mass_scale, 1.0) << s.header.name;
    std::fill(s.sensor.noise_std.begin(), s.sensor.noise_std.end(), 0.0);
    std::fill(s.sensor.quantisation.begin(), s.sensor.quantisation.end(), 0.0);
  });
  EXPECT_LE(worst.excess, kNoiseFreeTorqueTolerance) << worst.where;
}

// The same without noise as a scenario file states it (noise_std and quantisation 0 in the file,
// so the Kalman filter is tuned for no noise: its measurement variance is 0 and it follows the
// measured positions). u never passes u_d or u_f by more than 1e-9 of u_f and lands on u_f
// (before, on puma560-torque2x and -torque4x the landing onto rest ran 3.8e-7 past u_f for good).
// The torque excess is within the TSS issue's 1e-3 as well: 2.7e-5 measured (1.00e-2 on
// puma560-torque2x, joint 1, before the disturbance was carried over its low-pass's lag and
// anticipated also in the period of a re-made profile, docs/tss.md#feedback-reserve).
constexpr double kNoiseFreeFileTorqueTolerance = 1e-3;

TEST(Scaling, ProfileMethodWithoutNoiseInTheFileStopsOnTheEnd) {
  const std::vector<std::filesystem::path> files = testing::scaled_scenario_files();
  ASSERT_GE(files.size(), 20u);
  WorstRun worst;
  for (const auto& file : files) {
    YAML::Node root = YAML::LoadFile(file.string());
    for (const char* key : {"noise_std", "quantisation"}) {
      for (std::size_t i = 0; i < root["sensor"][key].size(); ++i) root["sensor"][key][i] = 0.0;
    }
    auto s = scenario::read_manipulator_scenario(scenario::YamlMap(root, file.string(), ""), file);
    s.scaling_settings.method = ScalingMethod::profile;
    for (const double variance : s.estimator.measurement_variance) ASSERT_EQ(variance, 0.0) << file;
    const auto run = simulation::run_manipulator(s, simulation::make_trajectory_scaling(s));
    const io::Trace& t = run.trace;
    const std::size_t u = t.column_index("u"), u_d = t.column_index("u_d");
    const double length = s.path->length();
    double lead = 0;
    for (std::size_t k = 0; k < t.row_count(); ++k) lead = std::max(lead, t.at(k, u) - t.at(k, u_d));
    const double end_gap = std::abs(t.at(t.row_count() - 1, u) - length);
    const Excess e = judge(s, t, 1.0, 0, 0);
    std::printf("%s, no noise in the file: u ahead of u_d at most %.3g, |u - u_f| at the end %.3g, torque or "
                "torque-rate excess %.3g of the limit (%s)\n",
                s.header.name.c_str(), lead, end_gap, e.worst, e.where.c_str());
    EXPECT_LE(lead, 1e-9 * length) << file;
    EXPECT_LE(end_gap, 1e-9 * length) << file;
    worst.take(e, s.header.name);
  }
  std::printf("largest torque or torque-rate excess without noise in the file: %.3g (%s); the issue's target 1e-3\n",
              worst.excess, worst.where.c_str());
  EXPECT_LE(worst.excess, kNoiseFreeFileTorqueTolerance) << worst.where;
}

// The high-speed feasibility problem (thesis §2.4) happens on the PUMA's torque case: at speed
// the u'' interval stops containing 0, the estimator flags it and hands on a valid interval.
TEST(Scaling, HighSpeedInfeasibilityShowsAndIsHandled) {
  const auto s = load(std::filesystem::path(TSS_SOURCE_DIR "/scenarios/manipulator") / "puma560-torque-scaled.yaml",
                      ScalingMethod::reactive);
  const auto run = simulation::run_manipulator(s, simulation::make_trajectory_scaling(s));
  std::printf("puma560-torque-scaled: samples with the speed cap %ld, u'' interval infeasible %ld, u''' %ld (of %ld)\n",
              run.summary.status_samples[0], run.summary.status_samples[1], run.summary.status_samples[2],
              run.summary.samples);
  EXPECT_GT(run.summary.status_samples[1], 0);
}

// A feasible time law is left untouched: u = u_d at every sample (the reactive method to within
// its look-ahead's caution; the profile method's lag asserted as measured, kFeasibleGap).
TEST(Scaling, FeasibleTimeLawIsNotScaled) {
  for (const ScalingMethod method : {ScalingMethod::reactive, ScalingMethod::profile}) {
  for (const char* name : {"planar2-line", "puma560-spline"}) {
    auto s = load(std::filesystem::path(TSS_SOURCE_DIR "/scenarios/manipulator") / (std::string(name) + ".yaml"),
                  method);
    s.scaling = true;
    const auto run = simulation::run_manipulator(s, simulation::make_trajectory_scaling(s));
    const io::Trace& t = run.trace;
    double gap = 0;
    for (std::size_t k = 0; k < t.row_count(); ++k) {
      gap = std::max(gap, std::abs(t.at(k, t.column_index("u")) - t.at(k, t.column_index("u_d"))));
    }
    EXPECT_LE(gap, kFeasibleGap[method == ScalingMethod::profile ? 1 : 0]) << name << ", " << method_name(method);
    std::printf("%s with scaling, %s method: |u - u_d| at most %.3g\n", name, method_name(method), gap);
  }
  }
}

// Delay recovery: u falls behind while the limits are tight and is back on u_d by the end, by
// either method.
TEST(Scaling, DelayIsRecovered) {
  for (const ScalingMethod method : {ScalingMethod::reactive, ScalingMethod::profile}) {
  for (const char* name : {"planar2-recovery", "puma560-recovery"}) {
    const auto s = load(std::filesystem::path(TSS_SOURCE_DIR "/scenarios/manipulator") / (std::string(name) + "-scaled.yaml"),
                        method);
    const auto run = simulation::run_manipulator(s, simulation::make_trajectory_scaling(s));
    const io::Trace& t = run.trace;
    double worst_delay = 0;
    for (std::size_t k = 0; k < t.row_count(); ++k) {
      worst_delay = std::max(worst_delay, t.at(k, t.column_index("u_d")) - t.at(k, t.column_index("u")));
    }
    const std::size_t last = t.row_count() - 1;
    EXPECT_GT(worst_delay, 0.05) << name << ": u never fell behind, the case proves nothing";
    EXPECT_LE(std::abs(t.at(last, t.column_index("u_d")) - t.at(last, t.column_index("u"))), 1e-6)
        << name << ", " << method_name(method);
  }
  }
}

}  // namespace
}  // namespace tss::scaling
