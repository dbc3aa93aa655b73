// Cost of one filter step (docs/filter.md#required-properties, property 8) on the inputs of the ch.1 test case:
// the proposed filter and the ZM2002 baseline in the same run, on the same sample sequence.

#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "filter/factory.hpp"
#include "scenario/filter_scenario.hpp"
#include "scenario/yaml_map.hpp"

namespace {

struct Inputs {
  std::vector<tss::filter::Reference> references;
  std::vector<tss::filter::Bounds> bounds;
  tss::scenario::FilterScenario scenario;
};

const Inputs& test_case() {
  static const Inputs inputs = [] {
    const std::filesystem::path file = TSS_SOURCE_DIR "/scenarios/filter/test-case.yaml";
    Inputs in{{}, {}, tss::scenario::read_filter_scenario(tss::scenario::load_yaml_file(file), file)};
    const double T = in.scenario.header.sample_time;
    for (long k = 0; k < in.scenario.header.sample_count(); ++k) {
      in.references.push_back(in.scenario.reference_at(static_cast<double>(k) * T));
      in.bounds.push_back(in.scenario.bounds_at(static_cast<double>(k) * T));
    }
    return in;
  }();
  return inputs;
}

// Each iteration is one step; the filter runs the whole test case again and again.
void filter_step(benchmark::State& state, const char* name) {
  const Inputs& in = test_case();
  auto filter = tss::filter::make_filter(name, in.scenario.header.sample_time, in.scenario.initial);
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

BENCHMARK_CAPTURE(filter_step, proposed, "proposed");
BENCHMARK_CAPTURE(filter_step, zm2002, "zm2002");

}  // namespace

BENCHMARK_MAIN();
