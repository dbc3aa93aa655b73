#pragma once
// The sweep table (docs/contracts.md#sweep-outputs): one row per run, streamed to table.csv
// and table.json in run order, and the statistics of each figure per base scenario. Internal
// to lib/sweep.

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "sweep/sweep_file.hpp"

namespace tss::sweep {

// The figures of one run taken from its summary.json.
enum class Figure {
  velocity_excess, acceleration_excess, jerk_excess, torque_excess, torque_rate_excess,
  motion_time, tracking_error, saturated_samples
};
inline constexpr std::size_t kFigureCount = 8;
const char* figure_name(Figure figure);
const char* figure_unit(Figure figure);

enum class RunStatus { ok, failed, missing };

struct RunResult {
  RunStatus status = RunStatus::missing;
  std::string message;  // why it failed
  std::array<double, kFigureCount> figures{};  // NaN where unknown (motion_time: never ended)
};

// Reads a run's summary.json (throws std::runtime_error naming it when it does not parse).
RunResult read_run_summary(const std::filesystem::path& summary_json);

// min, median, 95th percentile (linear interpolation between order statistics) and max of the
// finite values, with their count.
struct Statistics {
  long count = 0;
  double min = 0, median = 0, p95 = 0, max = 0;
};
Statistics statistics(std::vector<double> values);
// The q-quantile of sorted (not empty) values, by the same interpolation.
double quantile(const std::vector<double>& sorted, double q);

class Table {
 public:
  // Opens dir/table.csv and dir/table.json (atomic files, committed by finish()).
  Table(const SweepSpec& spec, const std::filesystem::path& dir);
  // Rows must come in run order.
  void add(const RunSpec& run, const RunResult& result);
  // Writes the statistics and commits both files; returns their paths.
  std::vector<std::filesystem::path> finish();

  // Per run (run order): base and figures, what the statistics and plots are made of.
  struct Kept {
    std::size_t base;
    std::vector<double> values;
    std::array<double, kFigureCount> figures;
  };
  const std::vector<Kept>& kept() const { return kept_; }
  const std::vector<std::string>& failed() const { return failed_; }    // "id: why", run order
  const std::vector<std::string>& missing() const { return missing_; }  // ids, run order

 private:
  const SweepSpec& spec_;
  io::AtomicFile csv_, json_;
  bool first_row_ = true;
  std::vector<Kept> kept_;
  std::vector<std::string> failed_, missing_;
};

}  // namespace tss::sweep
