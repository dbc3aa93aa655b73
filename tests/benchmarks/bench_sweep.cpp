// Throughput of tss sweep on the PUMA 560 torque pair (scenarios/sweeps/puma560-torque.sweep.yaml:
// 200 runs, random sensor seeds, mass_scale in [0.9, 1.1]) with one and with two workers, in the
// same benchmark run. One iteration is the whole sweep into a fresh folder (no traces, as
// `tss sweep` by default); its table must be the same byte for byte for every worker count.
// Counter: runs_per_s, runs per wall-clock second.

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <benchmark/benchmark.h>

#include "sweep/sweep.hpp"

namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void BM_SweepPuma560Torque(benchmark::State& state) {
  const fs::path sweep = fs::path(TSS_SOURCE_DIR) / "scenarios" / "sweeps" / "puma560-torque.sweep.yaml";
  const fs::path out = fs::temp_directory_path() / ("tss_bench_sweep_" + std::to_string(::getpid()));
  static std::string first_table;  // of the first sweep of the run, whatever its worker count
  tss::sweep::SweepOptions options;
  options.output_dir = out;
  options.jobs = static_cast<unsigned>(state.range(0));
  long runs = 0;
  double seconds = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const tss::sweep::SweepReport report = tss::sweep::run_sweep(sweep, options);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    runs += report.runs;
    state.PauseTiming();
    const std::string table = read_file(out / "results" / "table.csv");
    if (first_table.empty()) first_table = table;
    if (table != first_table) state.SkipWithError("the table differs from the first sweep's");
    if (!report.failed.empty()) state.SkipWithError("a run failed");
    fs::remove_all(out);
    state.ResumeTiming();
  }
  state.counters["runs_per_s"] = static_cast<double>(runs) / seconds;
}

BENCHMARK(BM_SweepPuma560Torque)->Arg(1)->Arg(2)->Iterations(1)->Repetitions(3)->UseRealTime()->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
