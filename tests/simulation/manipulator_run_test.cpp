// Whole closed-loop runs: tracking with an exact and a perturbed model, the trace contract,
// bit-for-bit determinism, the shipped scenarios, and no allocation per control period.

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>

#include <gtest/gtest.h>

#include "scenario/yaml_map.hpp"
#include "support/scenario_files.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/manipulator_run.hpp"
#include "simulation/trajectory_scaling.hpp"

namespace {

// Counts every heap allocation made by the program (see StepAllocatesNothing).
std::atomic<long> allocations{0};

}  // namespace

// Replacement global allocation functions over malloc/free; GCC cannot see that the replaced
// operator new returns malloc's memory and would warn about free() in operator delete.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace tss {
namespace {

using simulation::run_manipulator;

double max_abs_column_difference(const io::Trace& trace, const std::string& a, const std::string& b,
                                 double from_time = 0) {
  const std::size_t ia = trace.column_index(a), ib = trace.column_index(b), it = trace.column_index("t");
  double worst = 0;
  for (std::size_t r = 0; r < trace.row_count(); ++r) {
    if (trace.at(r, it) < from_time) continue;
    worst = std::max(worst, std::abs(trace.at(r, ia) - trace.at(r, ib)));
  }
  return worst;
}

scenario::ManipulatorScenario load_file(const std::filesystem::path& file) {
  return scenario::read_manipulator_scenario(scenario::load_yaml_file(file), file);
}

double max_tracking_error(const io::Trace& trace, long joints) {
  double worst = 0;
  for (long i = 1; i <= joints; ++i) {
    const std::string j = std::to_string(i);
    worst = std::max(worst, max_abs_column_difference(trace, "q_des." + j, "q." + j));
  }
  return worst;
}

// Exact controller model, no sensor noise: what remains is the discretisation (torque held
// over T = 1 ms while q_d'' moves, one-sample-old velocity information), so the error is tiny
// and shrinks with T.
TEST(ManipulatorRun, ExactModelWithoutNoiseTracksTightly) {
  const auto s = testing::load_scenario("exact", testing::planar2_yaml());
  const double error = max_tracking_error(run_manipulator(s).trace, 2);
  std::printf("exact model, T = 1 ms: max |q_des - q| = %.3g rad\n", error);
  EXPECT_LT(error, 1e-4);

  const std::string half = testing::replace(testing::planar2_yaml(), "sample_time: 0.001", "sample_time: 0.0005");
  const double error_half = max_tracking_error(run_manipulator(testing::load_scenario("exact-half", half)).trace, 2);
  std::printf("exact model, T = 0.5 ms: max |q_des - q| = %.3g rad\n", error_half);
  EXPECT_LT(error_half, error / 1.5);
}

// Controller masses and inertias 20 % too large: gravity and inertia are over-compensated,
// feedback keeps the error bounded but clearly larger than with the exact model.
TEST(ManipulatorRun, MassErrorOfTwentyPercentStillTracks) {
  testing::Planar2Options options;
  options.mass_scale = 1.2;
  const double error = max_tracking_error(run_manipulator(testing::load_scenario("mass12", testing::planar2_yaml(options))).trace, 2);
  const double exact = max_tracking_error(run_manipulator(testing::load_scenario("mass10", testing::planar2_yaml())).trace, 2);
  std::printf("mass scale 1.2: max |q_des - q| = %.3g rad (exact model %.3g rad)\n", error, exact);
  EXPECT_LT(error, 1.5e-2);
  EXPECT_GT(error, 10 * exact);
}

TEST(ManipulatorRun, TraceHasTheDesignColumnsAndOneRowPerSample) {
  const auto s = testing::load_scenario("columns", testing::planar2_yaml());
  const auto result = run_manipulator(s);
  const std::vector<std::string> expected{
      "t", "u_d", "u", "du", "ddu", "dddu", "du_min", "du_max", "ddu_min", "ddu_max", "dddu_min", "dddu_max",
      "q_des.1", "q.1", "q_est.1", "dq_des.1", "dq.1", "dq_est.1", "ddq_des.1", "ddq_est.1", "tau.1", "dtau.1",
      "q_des.2", "q.2", "q_est.2", "dq_des.2", "dq.2", "dq_est.2", "ddq_des.2", "ddq_est.2", "tau.2", "dtau.2",
      "dddq_des.1", "dddq_des.2", "bounds_status"};
  EXPECT_EQ(result.trace.columns(), expected);
  ASSERT_EQ(static_cast<long>(result.trace.row_count()), s.header.sample_count());
  EXPECT_EQ(result.summary.samples, s.header.sample_count());
  const auto& t = result.trace;
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    EXPECT_DOUBLE_EQ(t.at(r, 0), 0.001 * static_cast<double>(r));
    // Without scaling u follows u_d and no bound is imposed.
    EXPECT_EQ(t.at(r, t.column_index("u")), t.at(r, t.column_index("u_d")));
    EXPECT_EQ(t.at(r, t.column_index("du_min")), -INFINITY);
    EXPECT_EQ(t.at(r, t.column_index("dddu_max")), INFINITY);
  }
  // The CSV round-trips, infinite bounds included ("inf", "-inf" are read back by strtod).
  const auto csv = testing::write_scenario("columns-trace", "").parent_path() / "trace.csv";
  io::write_trace_csv(t, csv);
  const io::Trace back = io::read_trace_csv(csv);
  ASSERT_EQ(back.row_count(), t.row_count());
  for (std::size_t r = 0; r < t.row_count(); r += 97) {
    for (std::size_t c = 0; c < t.column_count(); ++c) EXPECT_EQ(back.at(r, c), t.at(r, c));
  }
  // The path ends where the line ends, at rest.
  const std::size_t last = t.row_count() - 1;
  EXPECT_NEAR(t.at(last, t.column_index("q_des.1")), 0.6, 1e-12);
  EXPECT_NEAR(t.at(last, t.column_index("q_des.2")), -0.4, 1e-12);
  EXPECT_EQ(t.at(last, t.column_index("dq_des.1")), 0.0);
}

TEST(ManipulatorRun, SameScenarioGivesTheSameTraceBitForBit) {
  testing::Planar2Options options;
  options.noise_std = 1e-4;
  options.quantisation = 2e-5;
  options.jerk_psd = "[2.0e3, 2.0e3]";
  const auto s = testing::load_scenario("repeat", testing::planar2_yaml(options));
  const auto a = run_manipulator(s).trace;
  const auto b = run_manipulator(testing::load_scenario("repeat", testing::planar2_yaml(options))).trace;
  ASSERT_EQ(a.row_count(), b.row_count());
  long differing = 0;
  for (std::size_t r = 0; r < a.row_count(); ++r) {
    for (std::size_t c = 0; c < a.column_count(); ++c) {
      const double x = a.at(r, c), y = b.at(r, c);
      if (std::memcmp(&x, &y, sizeof x) != 0) ++differing;
    }
  }
  EXPECT_EQ(differing, 0);
}

// motion_time is the first sample with u within 1e-4 (1 + u_f) of the path's end, read off the
// trace; a run that ends before (duration shorter than the time law) has none (NaN, JSON null).
TEST(ManipulatorRun, MotionTimeIsWhenTheParameterReachesTheEnd) {
  const auto s = testing::load_scenario("motion-time", testing::planar2_yaml());
  const auto run = run_manipulator(s);
  const double u_f = s.path->length();
  const std::size_t u = run.trace.column_index("u");
  double expected = std::nan("");
  for (std::size_t r = 0; r < run.trace.row_count() && std::isnan(expected); ++r) {
    if (run.trace.at(r, u) >= u_f - 1e-4 * (1 + u_f)) expected = run.trace.at(r, 0);
  }
  EXPECT_EQ(run.summary.motion_time, expected);
  EXPECT_GT(expected, 1.55);  // the quintic law ends at 0.1 + 1.5 s
  EXPECT_LE(expected, 1.6);
  testing::Planar2Options short_run;
  short_run.duration = 1.0;
  const auto cut = run_manipulator(testing::load_scenario("motion-cut", testing::planar2_yaml(short_run)));
  EXPECT_TRUE(std::isnan(cut.summary.motion_time));
  EXPECT_NE(manipulator_summary_json(cut.summary).find("\"motion_time\": null"), std::string::npos);
}

// jerk_sign_changes_per_second, read off the trace as docs/contracts.md#manipulator-summary defines
// it: on a scaled run, and on an unscaled one, where u = u_d follows a quintic law (two changes).
TEST(ManipulatorRun, JerkSignChangesAreCountedPerSecondOfMotion) {
  const auto dir = testing::source_dir() / "scenarios" / "manipulator";
  for (const char* name : {"planar2-torque-scaled", "planar2-torque-noscale"}) {
    const auto s = load_file(dir / (std::string(name) + ".yaml"));
    const auto run = s.scaling ? run_manipulator(s, simulation::make_trajectory_scaling(s)) : run_manipulator(s);
    const std::size_t du = run.trace.column_index("du"), dddu = run.trace.column_index("dddu");
    long changes = 0, moving = 0;
    int last = 0;
    for (std::size_t r = 0; r < run.trace.row_count(); ++r) {
      const double jerk = run.trace.at(r, dddu);
      const int sign = jerk > 1e-9 ? 1 : jerk < -1e-9 ? -1 : 0;
      if (sign != 0 && last != 0 && sign != last) ++changes;
      if (sign != 0) last = sign;
      if (run.trace.at(r, du) > 1e-9) ++moving;
    }
    ASSERT_GT(moving, 0) << name;
    EXPECT_DOUBLE_EQ(run.summary.jerk_sign_changes_per_second,
                     static_cast<double>(changes) / (static_cast<double>(moving) * s.header.sample_time))
        << name;
    if (s.scaling) {
      EXPECT_GT(changes, 2) << name;
    } else {
      EXPECT_EQ(changes, 2) << name;
    }
    EXPECT_NE(manipulator_summary_json(run.summary).find("\"jerk_sign_changes_per_second\": "), std::string::npos);
  }
}

TEST(ManipulatorRun, ShippedScenariosRunAndShowFeasibleAndTooFastLaws) {
  const auto dir = testing::source_dir() / "scenarios" / "manipulator";
  for (const char* name : {"planar2-line", "planar2-cyclic", "puma560-spline"}) {
    const auto s = load_file(dir / (std::string(name) + ".yaml"));
    const auto result = run_manipulator(s);
    std::printf("%s", simulation::manipulator_summary_json(result.summary).c_str());
    double kinematic = 0, dynamic = 0;
    for (const auto& v : result.summary.violations) {
      kinematic = std::max({kinematic, v.velocity, v.acceleration, v.jerk});
      dynamic = std::max({dynamic, v.torque, v.torque_rate});
    }
    if (std::string(name) == "planar2-cyclic") {
      EXPECT_GT(result.summary.violations[0].velocity, 0.5) << name << " should be too fast";
    } else {
      EXPECT_EQ(kinematic, 0.0) << name << " should be feasible";
      EXPECT_EQ(dynamic, 0.0) << name << " should be feasible";
    }
  }
}

// One control period (sensor, Kalman, time law, IDC, physics) allocates nothing.
TEST(ManipulatorRun, ControlPeriodAllocatesNothing) {
  const auto s = load_file(testing::source_dir() / "scenarios" / "manipulator" / "puma560-spline.yaml");
  const long at_start = allocations.load();
  simulation::ClosedLoop loop(s);
  EXPECT_GT(allocations.load(), at_start) << "the counter must see the loop's construction";
  loop.step();
  const long before = allocations.load();
  for (int k = 0; k < 500; ++k) loop.step();
  EXPECT_EQ(allocations.load() - before, 0);
}

// Where the feedback of the sensor noise alone takes more than a limit, the run says so (a
// note in the summary naming the joint and the limit); with the shipped noise it does not.
TEST(ManipulatorRun, FeedbackShareBeyondALimitIsReported) {
  testing::Planar2Options quiet, noisy;
  quiet.noise_std = 5e-5;
  quiet.jerk_psd = "[100, 100]";
  noisy.noise_std = 2e-3;
  noisy.jerk_psd = "[1.0e6, 1.0e6]";
  const auto fine = run_manipulator(testing::load_scenario("share-quiet", testing::planar2_yaml(quiet)));
  EXPECT_TRUE(fine.summary.notes.empty()) << fine.summary.notes.front();
  const auto loud = run_manipulator(testing::load_scenario("share-noisy", testing::planar2_yaml(noisy)));
  ASSERT_FALSE(loud.summary.notes.empty());
  bool rate_note = false;
  for (const std::string& note : loud.summary.notes) {
    rate_note |= note.rfind("joint 1: ", 0) == 0 && note.find("torque-rate limit (1500 N m/s)") != std::string::npos;
  }
  EXPECT_TRUE(rate_note) << loud.summary.notes.front();
  EXPECT_NE(simulation::manipulator_summary_json(loud.summary).find(loud.summary.notes.front()), std::string::npos);
}

TEST(ManipulatorRun, SummaryJsonNamesEveryLimit) {
  const auto result = run_manipulator(testing::load_scenario("json", testing::planar2_yaml()));
  const std::string json = simulation::manipulator_summary_json(result.summary);
  for (const char* key : {"\"name\": \"planar2-test\"", "\"samples\": 2001", "\"velocity\"", "\"acceleration\"",
                          "\"jerk\"", "\"torque\"", "\"torque_rate\"", "\"real_time_factor\"", "\"step_time\"",
                          "\"control_time\"", "\"max_tracking_error\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
}

}  // namespace
}  // namespace tss
