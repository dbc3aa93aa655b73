// Cost of the Trajectory Scaling System per control period (docs/manipulator.md#trajectory-scaling-reactive-method): bounds estimator,
// torque along the path through the controller's MuJoCo model, look-ahead, and the ch.1 filter,
// for the 2-joint planar arm, the 6-joint PUMA 560 and the 7-joint iiwa 7, on their cyclic
// scenarios, over the periods until u_d ends. The estimated state handed in each period is the
// desired motion at u_d.

#include <algorithm>
#include <array>
#include <memory>

#include <benchmark/benchmark.h>

#include "path/chain_rule.hpp"
#include "scenario/manipulator_scenario.hpp"
#include "scenario/yaml_map.hpp"
#include "simulation/controller_dynamics.hpp"
#include "simulation/feedback_share.hpp"
#include "simulation/trajectory_scaling.hpp"

namespace {

void tss_period(benchmark::State& state, const char* scenario_name, tss::scaling::ScalingMethod method) {
  const std::filesystem::path file =
      std::filesystem::path(TSS_SOURCE_DIR "/scenarios/manipulator") / (std::string(scenario_name) + ".yaml");
  auto s = tss::scenario::read_manipulator_scenario(tss::scenario::load_yaml_file(file), file);
  s.scaling_settings.method = method;
  const double T = s.header.sample_time;
  // The periods until u_d ends (the scenario's run goes on at rest, where the TSS is cheap).
  const long samples = std::min(s.header.sample_count(), static_cast<long>(s.time_law->end_time() / T) + 1);
  // Inputs precomputed for the whole motion, so the loop times the TSS alone.
  std::vector<tss::path::ParameterState> desired(static_cast<std::size_t>(samples));
  std::vector<tss::path::JointReference> motion(static_cast<std::size_t>(samples), tss::path::JointReference(s.dof()));
  tss::path::PathPoint point(s.dof());
  for (long k = 0; k < samples; ++k) {
    const auto j = static_cast<std::size_t>(k);
    desired[j] = s.time_law->sample(static_cast<double>(k) * T);
    s.path->evaluate(desired[j].u, point);
    tss::path::apply_chain_rule(point, desired[j], motion[j]);
  }
  // The torque of the last period: the controller model's torque of the motion the TSS
  // commanded then, with the joints' Coulomb friction fed forward, or as the feedback supplies it
  // (docs/tss.md#friction-through-the-feedback), computed outside the timing.
  tss::simulation::ControllerDynamics model(*s.model, s.controller);
  const tss::scaling::CoulombFriction* friction = model.joint_friction();
  const tss::scaling::FeedbackGains* gains = model.friction_feedback();
  const auto supplied_from_rest = [&] {
    return gains != nullptr ? tss::scaling::FeedbackResponse(*gains, T, 0) : tss::scaling::FeedbackResponse();
  };
  tss::scaling::FeedbackResponse supplied = supplied_from_rest();
  Eigen::VectorXd torque(s.dof()), held(s.dof());
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(s.dof());
  tss::path::JointReference commanded(s.dof());
  const auto start = [&] {
    model.inverse_dynamics(s.initial, rest, rest, torque);
    supplied = supplied_from_rest();
    return tss::simulation::make_trajectory_scaling(s);
  };
  auto tss = start();
  long k = 0;
  for (auto _ : state) {
    const auto j = static_cast<std::size_t>(k);
    const tss::path::SourceOutput out =
        tss->next({static_cast<double>(k) * T, desired[j], motion[j].q, motion[j].dq, motion[j].ddq, torque});
    benchmark::DoNotOptimize(out);
    state.PauseTiming();
    s.path->evaluate(out.state.u, point);
    tss::path::apply_chain_rule(point, out.state, commanded);
    model.inverse_dynamics(commanded.q, commanded.dq, commanded.ddq, torque);
    if (friction != nullptr) {
      for (Eigen::Index i = 0; i < torque.size(); ++i) {
        held[i] = friction->at(i, commanded.dq[i]);
        torque[i] += supplied.active() ? supplied.now(i, held[i]).torque : held[i];
      }
      if (supplied.active()) supplied.step(held);
    }
    if (++k == samples) {
      k = 0;
      tss = start();  // construction (tables, profile, feedback share) is start-up work
    }
    state.ResumeTiming();
  }
  state.SetLabel(std::to_string(s.dof()) + " joints");
}

// What tss_period's pause and resume of the timer cost on their own, measured in the same run:
// the TSS's cost per period is tss_period's time less this.
void timer_pause_resume(benchmark::State& state) {
  for (auto _ : state) {
    state.PauseTiming();
    state.ResumeTiming();
  }
}

// Start-up work of a TSS (for the profile method: the feedback share measured over 2000
// periods, the model tabulated along the path, the speed profile; docs/tss.md#start-up-cost), with
// the scenario's profile_intervals or the given number. Real time: the profile method's start-up
// runs on more threads than this one.
void tss_start(benchmark::State& state, const char* scenario_name, tss::scaling::ScalingMethod method,
               int intervals = 0) {
  const std::filesystem::path file =
      std::filesystem::path(TSS_SOURCE_DIR "/scenarios/manipulator") / (std::string(scenario_name) + ".yaml");
  auto s = tss::scenario::read_manipulator_scenario(tss::scenario::load_yaml_file(file), file);
  s.scaling_settings.method = method;
  if (intervals > 0) s.scaling_settings.profile_intervals = intervals;
  for (auto _ : state) benchmark::DoNotOptimize(tss::simulation::make_trajectory_scaling(s));
  state.SetLabel(std::to_string(s.dof()) + " joints, " + std::to_string(s.scaling_settings.profile_intervals) +
                 " intervals");
}

// The parts of tss_start (docs/tss.md#start-up-cost), each timed alone on the scenario with
// profile_intervals set to `intervals` (its own 1000, or the TSS issue's 4000-point path):
// the feedback share, the controller's model copy the TSS owns, the table along the path (on two
// threads, each with a model copy of its own, as the start-up makes it), and the whole
// ProfileScalingSystem (that table, ceiling, speed profile), whose excess over the table is the
// profile's cost.
enum class StartPart { feedback_share, controller_model, path_dynamics, profile_system };

void tss_start_part(benchmark::State& state, const char* scenario_name, int intervals, StartPart part) {
  const std::filesystem::path file =
      std::filesystem::path(TSS_SOURCE_DIR "/scenarios/manipulator") / (std::string(scenario_name) + ".yaml");
  auto s = tss::scenario::read_manipulator_scenario(tss::scenario::load_yaml_file(file), file);
  s.scaling_settings.method = tss::scaling::ScalingMethod::profile;
  s.scaling_settings.profile_intervals = intervals;
  tss::simulation::ControllerDynamics dynamics(*s.model, s.controller), second(*s.model, s.controller);
  const std::array<tss::scaling::DynamicsModel*, 2> models{&dynamics, &second};
  const tss::scaling::FeedbackReserve reserve =
      tss::simulation::feedback_reserve(*s.path, dynamics, tss::simulation::measure_feedback_share(s));
  for (auto _ : state) {
    switch (part) {
      case StartPart::feedback_share:
        benchmark::DoNotOptimize(tss::simulation::measure_feedback_share(s));
        break;
      case StartPart::controller_model:
        benchmark::DoNotOptimize(tss::simulation::ControllerDynamics(*s.model, s.controller));
        break;
      case StartPart::path_dynamics:
        benchmark::DoNotOptimize(tss::scaling::PathDynamicsTable(*s.path, models, intervals));
        break;
      case StartPart::profile_system:
        benchmark::DoNotOptimize(tss::scaling::ProfileScalingSystem(
            s.path, tss::scaling::PathDynamicsTable(*s.path, models, intervals), dynamics, s.limits, reserve,
            s.header.sample_time, s.scaling_settings));
        break;
    }
  }
  state.SetLabel(std::to_string(s.dof()) + " joints, " + std::to_string(intervals) + " intervals");
}

using tss::scaling::ScalingMethod;
BENCHMARK_CAPTURE(tss_start, puma560_profile, "puma560-cyclic-scaled", ScalingMethod::profile)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(tss_start, iiwa7_profile, "iiwa7-cyclic-scaled", ScalingMethod::profile)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(tss_start, iiwa7_profile_4000, "iiwa7-cyclic-scaled", ScalingMethod::profile, 4000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
#define TSS_START_PARTS(arm, scenario, intervals)                                                                  \
  BENCHMARK_CAPTURE(tss_start_part, arm##_##intervals##_feedback_share, scenario, intervals,                     \
                    StartPart::feedback_share)                                                                     \
      ->Unit(benchmark::kMillisecond)                                                                              \
      ->UseRealTime();                                                                                             \
  BENCHMARK_CAPTURE(tss_start_part, arm##_##intervals##_controller_model, scenario, intervals,                   \
                    StartPart::controller_model)                                                                   \
      ->Unit(benchmark::kMillisecond)                                                                              \
      ->UseRealTime();                                                                                             \
  BENCHMARK_CAPTURE(tss_start_part, arm##_##intervals##_path_dynamics, scenario, intervals,                      \
                    StartPart::path_dynamics)                                                                      \
      ->Unit(benchmark::kMillisecond)                                                                              \
      ->UseRealTime();                                                                                             \
  BENCHMARK_CAPTURE(tss_start_part, arm##_##intervals##_profile_system, scenario, intervals,                     \
                    StartPart::profile_system)                                                                     \
      ->Unit(benchmark::kMillisecond)                                                                              \
      ->UseRealTime()
TSS_START_PARTS(puma560, "puma560-cyclic-scaled", 1000);
TSS_START_PARTS(iiwa7, "iiwa7-cyclic-scaled", 1000);
TSS_START_PARTS(iiwa7, "iiwa7-cyclic-scaled", 4000);
BENCHMARK(timer_pause_resume)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(tss_period, planar2, "planar2-cyclic-scaled", ScalingMethod::reactive)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(tss_period, puma560, "puma560-cyclic-scaled", ScalingMethod::reactive)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(tss_period, iiwa7, "iiwa7-cyclic-scaled", ScalingMethod::reactive)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(tss_period, planar2_profile, "planar2-cyclic-scaled", ScalingMethod::profile)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(tss_period, puma560_profile, "puma560-cyclic-scaled", ScalingMethod::profile)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(tss_period, iiwa7_profile, "iiwa7-cyclic-scaled", ScalingMethod::profile)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
