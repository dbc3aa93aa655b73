// trace.csv writers on a 1e6-row trace of the filter test case's shape (18 columns, values of a
// run: times, bounds, states, jerks): the writer before streaming (fprintf "%.17g" per number
// into a FILE*, then fsync), the streaming CsvTraceWriter with the same %.17g text, and the
// streaming writer with the shortest round-trip text (std::to_chars), trace.csv's format.
// Files go to /dev/shm when it exists, so the disk does not dominate. Reports rows/s and the
// file size.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/csv_writer.hpp"
#include "io/trace.hpp"

namespace {

constexpr std::size_t kRows = 1'000'000;
constexpr std::size_t kColumns = 18;

const tss::io::Trace& trace() {
  static const tss::io::Trace made = [] {
    std::vector<std::string> columns{"t"};
    for (std::size_t c = 1; c < kColumns; ++c) {
      std::string name = std::to_string(c);
      name.insert(name.begin(), 'c');  // not "c" + ...: GCC 12 warns (-Wrestrict) falsely there
      columns.push_back(std::move(name));
    }
    tss::io::Trace out(columns);
    out.reserve_rows(kRows);
    std::mt19937_64 random(1);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::vector<double> row(kColumns);
    double x = 0, dx = 0;
    for (std::size_t k = 0; k < kRows; ++k) {
      row[0] = static_cast<double>(k) * 0.001;
      for (std::size_t c = 1; c < 4; ++c) row[c] = std::round(std::sin(row[0] * static_cast<double>(c)) * 4);
      for (std::size_t c = 4; c < 10; ++c) row[c] = (c % 2 ? 1.0 : -1.0) * (3.1 + static_cast<double>(c));
      dx += 0.001 * normal(random);
      x += 0.001 * dx;
      for (std::size_t c = 10; c < kColumns; ++c) row[c] = c % 4 == 1 ? (k % 7 ? 0.0 : 25.0) : x * static_cast<double>(c) + dx;
      out.add_row(row);
    }
    return out;
  }();
  return made;
}

std::filesystem::path target() {
  const std::filesystem::path dir = std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
  std::string name = "tss_bench_csv_";
  name += std::to_string(::getpid());
  name += ".csv";
  return dir / name;
}

// The trace writer as it was before streaming (write_trace_csv of commit b29d67b's parent).
void write_with_fprintf(const tss::io::Trace& t, const std::filesystem::path& path) {
  std::FILE* out = std::fopen(path.c_str(), "wb");
  if (out == nullptr) throw std::runtime_error("cannot open " + path.string());
  for (std::size_t c = 0; c < t.column_count(); ++c) {
    std::fputs(t.columns()[c].c_str(), out);
    std::fputc(c + 1 < t.column_count() ? ',' : '\n', out);
  }
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    for (std::size_t c = 0; c < t.column_count(); ++c) {
      std::fprintf(out, "%.*g", 17, t.at(r, c));
      std::fputc(c + 1 < t.column_count() ? ',' : '\n', out);
    }
  }
  std::fflush(out);
  ::fsync(::fileno(out));
  std::fclose(out);
}

void write_streaming(const tss::io::Trace& t, const std::filesystem::path& path, int digits) {
  tss::io::CsvTraceWriter writer(path, digits);
  writer.begin(t.columns(), t.row_count());
  std::vector<double> row(t.column_count());
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    for (std::size_t c = 0; c < row.size(); ++c) row[c] = t.at(r, c);
    writer.add_row(row);
  }
  writer.end();
}

template <typename Write>
void run(benchmark::State& state, const Write& write) {
  const tss::io::Trace& t = trace();
  const std::filesystem::path path = target();
  for (auto _ : state) write(t, path);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kRows));
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  std::filesystem::remove(path);
}

void BM_CsvWrite_Fprintf17g_Before(benchmark::State& state) { run(state, write_with_fprintf); }
void BM_CsvWrite_Streaming17g(benchmark::State& state) {
  run(state, [](const auto& t, const auto& p) { write_streaming(t, p, 17); });
}
void BM_CsvWrite_StreamingShortest(benchmark::State& state) {
  run(state, [](const auto& t, const auto& p) { write_streaming(t, p, 0); });
}

BENCHMARK(BM_CsvWrite_Fprintf17g_Before)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_CsvWrite_Streaming17g)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_CsvWrite_StreamingShortest)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
