// Cost of one filter step (docs/filter.md#required-properties, property 8) on the inputs of the ch.1 test case:
// the proposed filter and the ZM2002 baseline in the same run, on the same sample sequence.
//
//  filter_step/NAME        tight loop, timer outside: the mean step over the test case.
//                          proposed_full is the proposed filter deciding in full every sample
//                          (JerkFilter::Decision::full), the cost without the fast path.
//  filter_step_blocks/NAME a timer around each block of 64 steps (the loop of filter_step, with
//                          the timer outside the steps): median, p99, p99.9 and mean of the
//                          block's cost per step over whole passes of the test case; the timer's
//                          own cost per step (timer_per_step_ns, a 64th of timer_ns) is included.
//  filter_step_timed/NAME  a timer around each step: median, p99, p99.9 and mean per step over
//                          whole passes of the test case, and the timer's own cost (timer_ns:
//                          median of back-to-back reads), which every per-step figure includes.
//  filter_resting/NAME     tight loop resting on a reference (a ramp, or a parabola).
//  filter_cruising/NAME    tight loop cruising at the velocity bound behind a faster ramp.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include <benchmark/benchmark.h>

#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

#include "filter/factory.hpp"
#include "filter/jerk_filter.hpp"
#include "filter/zm2002_filter.hpp"
#include "scenario/filter_scenario.hpp"
#include "scenario/yaml_map.hpp"

namespace {

using tss::filter::Bounds;
using tss::filter::JerkFilter;
using tss::filter::Reference;
using tss::filter::State;
using tss::filter::TrajectoryFilter;

struct Inputs {
  std::vector<Reference> references;
  std::vector<Bounds> bounds;
  tss::scenario::FilterScenario scenario;
};

const Inputs& test_case() {
  static const Inputs inputs = [] {
    const std::filesystem::path file = TSS_SOURCE_DIR "/scenarios/filter/test-case.yaml";
    Inputs in{{}, {}, tss::scenario::read_filter_scenario(tss::scenario::load_yaml_file(file), file)};
    const double T = in.scenario.header.sample_time;
    for (long k = 0; k < in.scenario.header.sample_count(); ++k) {
      in.references.push_back(in.scenario.reference_at(static_cast<double>(k) * T));
      in.bounds.push_back(in.scenario.bounds.at(static_cast<double>(k) * T));
    }
    return in;
  }();
  return inputs;
}

std::unique_ptr<TrajectoryFilter> make(const std::string& name, double T, const State& initial) {
  if (name == "proposed_full") return std::make_unique<JerkFilter>(T, initial, JerkFilter::Decision::full);
  return tss::filter::make_filter(name, T, initial);
}

// A timestamp in ticks, and ticks per nanosecond: the TSC where there is one (a few ns to
// read), steady_clock otherwise.
#if defined(__x86_64__) || defined(__i386__)
inline std::uint64_t ticks() {
  _mm_lfence();
  const std::uint64_t t = __rdtsc();
  _mm_lfence();
  return t;
}
double ticks_per_ns() {
  static const double rate = [] {
    const auto c0 = std::chrono::steady_clock::now();
    const std::uint64_t t0 = ticks();
    while (std::chrono::steady_clock::now() - c0 < std::chrono::milliseconds(50)) {
    }
    const auto c1 = std::chrono::steady_clock::now();
    const std::uint64_t t1 = ticks();
    return static_cast<double>(t1 - t0) / std::chrono::duration<double, std::nano>(c1 - c0).count();
  }();
  return rate;
}
#else
inline std::uint64_t ticks() {
  return static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
}
double ticks_per_ns() { return 1e-9 * static_cast<double>(std::chrono::steady_clock::period::den) /
                               static_cast<double>(std::chrono::steady_clock::period::num); }
#endif

// Each iteration is one step; the filter runs the whole test case again and again.
void filter_step(benchmark::State& state, const char* name) {
  const Inputs& in = test_case();
  auto filter = make(name, in.scenario.header.sample_time, in.scenario.initial);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(filter->step(in.references[k], in.bounds[k]));
    if (++k == in.references.size()) {
      k = 0;
      filter->reset(in.scenario.initial);
    }
  }
  state.SetLabel("test case, " + std::to_string(in.references.size()) + " samples cycled");
}

// The timer's own cost in ticks: the median of back-to-back reads.
double timer_ticks() {
  std::vector<std::uint64_t> empty(100000);
  for (auto& c : empty) {
    const std::uint64_t t0 = ticks();
    const std::uint64_t t1 = ticks();
    c = t1 - t0;
  }
  std::nth_element(empty.begin(), empty.begin() + static_cast<long>(empty.size() / 2), empty.end());
  return static_cast<double>(empty[empty.size() / 2]);
}

// Median, p99, p99.9 and mean of costs in ticks, each divided by per (steps per cost), in ns.
void report_quantiles(benchmark::State& state, std::vector<std::uint64_t>& costs, double per) {
  const double scale = 1 / (ticks_per_ns() * per);
  const auto quantile = [&](double q) {
    const auto at = costs.begin() + static_cast<long>(q * static_cast<double>(costs.size() - 1));
    std::nth_element(costs.begin(), at, costs.end());
    return static_cast<double>(*at) * scale;
  };
  double sum = 0;
  for (const auto c : costs) sum += static_cast<double>(c);
  state.counters["mean_ns"] = sum / static_cast<double>(costs.size()) * scale;
  state.counters["p50_ns"] = quantile(0.5);
  state.counters["p99_ns"] = quantile(0.99);
  state.counters["p999_ns"] = quantile(0.999);
}

// Each iteration is one whole pass of the test case, a timer around every block of kBlock steps.
void filter_step_blocks(benchmark::State& state, const char* name) {
  constexpr std::size_t kBlock = 64;
  const Inputs& in = test_case();
  const std::size_t n = in.references.size() / kBlock * kBlock;
  auto filter = make(name, in.scenario.header.sample_time, in.scenario.initial);
  std::vector<std::uint64_t> costs;
  costs.reserve(n / kBlock * 64);  // at most 64 passes (the benchmarks below run 40)
  for (auto _ : state) {
    filter->reset(in.scenario.initial);
    for (std::size_t k = 0; k < n; k += kBlock) {
      const std::uint64_t t0 = ticks();
      for (std::size_t i = k; i < k + kBlock; ++i) {
        benchmark::DoNotOptimize(filter->step(in.references[i], in.bounds[i]));
      }
      const std::uint64_t t1 = ticks();
      if (costs.size() < costs.capacity()) costs.push_back(t1 - t0);
    }
  }
  report_quantiles(state, costs, kBlock);
  state.counters["timer_per_step_ns"] = timer_ticks() / ticks_per_ns() / kBlock;
  state.SetLabel("per step in blocks of 64 incl. timer, " + std::to_string(costs.size()) + " blocks");
}

// Each iteration is one whole pass of the test case with a timer around every step.
void filter_step_timed(benchmark::State& state, const char* name) {
  const Inputs& in = test_case();
  const std::size_t n = in.references.size();
  auto filter = make(name, in.scenario.header.sample_time, in.scenario.initial);
  std::vector<std::uint64_t> costs;
  costs.reserve(n * 64);
  for (auto _ : state) {
    filter->reset(in.scenario.initial);
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint64_t t0 = ticks();
      benchmark::DoNotOptimize(filter->step(in.references[k], in.bounds[k]));
      const std::uint64_t t1 = ticks();
      if (costs.size() < costs.capacity()) costs.push_back(t1 - t0);
    }
  }
  report_quantiles(state, costs, 1);
  state.counters["timer_ns"] = timer_ticks() / ticks_per_ns();
  state.SetLabel("per step incl. timer, " + std::to_string(costs.size()) + " steps");
}

// Tight loop over a fixed sequence of inputs, restoring the filter at the start of each cycle.
template <class Filter>
void cycle(benchmark::State& state, Filter filter, const std::vector<Reference>& refs, const Bounds& b,
           std::size_t warmup) {
  for (std::size_t k = 0; k < warmup; ++k) filter.step(refs[k], b);
  const Filter start = filter;
  long cruise = 0;  // steps the proposed filter took by its cruise path
  const auto cruised = [&] {
    if constexpr (std::is_same_v<Filter, JerkFilter>) return filter.cruise_samples() - start.cruise_samples();
    return 0L;
  };
  std::size_t k = warmup;
  for (auto _ : state) {
    benchmark::DoNotOptimize(filter.step(refs[k], b));
    if (++k == refs.size()) {
      k = warmup;
      cruise += cruised();
      filter = start;
    }
  }
  cruise += cruised();
  if constexpr (std::is_same_v<Filter, JerkFilter>) {
    state.counters["cruise_share"] = static_cast<double>(cruise) / static_cast<double>(state.iterations());
  }
}

constexpr double kT = 0.001;
const Bounds kBounds{-3, 3.1, -5.1, 6.9, -25, 20};  // the test case's first bounds

std::vector<Reference> advanced(Reference r, std::size_t n) {
  std::vector<Reference> out;
  for (std::size_t k = 0; k < n; ++k, r = tss::filter::advance(r, kT)) out.push_back(r);
  return out;
}

template <class Filter>
void filter_resting(benchmark::State& state, double ddr) {
  const auto refs = advanced({1, 0.5, ddr}, 20000);
  cycle(state, Filter(kT, State{refs[0].r, refs[0].dr, refs[0].ddr}), refs, kBounds, 0);
  state.SetLabel(ddr == 0 ? "on a ramp" : "on a parabola");
}

template <class Filter>
void filter_cruising(benchmark::State& state) {
  // A ramp at twice R+, 1 ahead: the output reaches R+ within 3000 samples and cruises there.
  const auto refs = advanced({1, 2 * kBounds.dx_max, 0}, 23000);
  cycle(state, Filter(kT, State{0, 0, 0}), refs, kBounds, 3000);
  state.SetLabel("at the velocity bound");
}

BENCHMARK_CAPTURE(filter_step, proposed, "proposed");
BENCHMARK_CAPTURE(filter_step, zm2002, "zm2002");
BENCHMARK_CAPTURE(filter_step, proposed_full, "proposed_full");
BENCHMARK_CAPTURE(filter_step_blocks, proposed, "proposed")->Iterations(40);
BENCHMARK_CAPTURE(filter_step_blocks, zm2002, "zm2002")->Iterations(40);
BENCHMARK_CAPTURE(filter_step_timed, proposed, "proposed")->Iterations(40);
BENCHMARK_CAPTURE(filter_step_timed, zm2002, "zm2002")->Iterations(40);
void resting_proposed(benchmark::State& state, double ddr) { filter_resting<JerkFilter>(state, ddr); }
void resting_zm2002(benchmark::State& state, double ddr) { filter_resting<tss::filter::Zm2002Filter>(state, ddr); }
void cruising_proposed(benchmark::State& state) { filter_cruising<JerkFilter>(state); }
void cruising_zm2002(benchmark::State& state) { filter_cruising<tss::filter::Zm2002Filter>(state); }

BENCHMARK_CAPTURE(resting_proposed, ramp, 0.0)->Name("filter_resting/proposed_ramp");
BENCHMARK_CAPTURE(resting_proposed, parabola, 0.05)->Name("filter_resting/proposed_parabola");
BENCHMARK_CAPTURE(resting_zm2002, ramp, 0.0)->Name("filter_resting/zm2002_ramp");
BENCHMARK(cruising_proposed)->Name("filter_cruising/proposed");
BENCHMARK(cruising_zm2002)->Name("filter_cruising/zm2002");

}  // namespace

BENCHMARK_MAIN();
