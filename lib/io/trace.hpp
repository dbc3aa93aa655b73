#pragma once
// A trace: named columns of doubles, one row per control sample, first column "t".
// Written as CSV in the shortest text that reads back as the same double (every number
// round-trips exactly; std::to_chars).

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace tss::io {

class Trace {
 public:
  Trace() = default;
  explicit Trace(std::vector<std::string> columns);

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t column_count() const { return columns_.size(); }
  std::size_t row_count() const { return columns_.empty() ? 0 : values_.size() / columns_.size(); }

  // Index of a column by name, or -1.
  long find_column(const std::string& name) const;
  // Index of a column by name; throws std::out_of_range naming it when absent.
  std::size_t column_index(const std::string& name) const;

  // Reserves room for rows, but never more than kMaxReservedRows up front: a run's length
  // comes from its scenario, and a long one should grow as it goes, not fail at the start.
  static constexpr std::size_t kMaxReservedRows = 1'000'000;
  void reserve_rows(std::size_t rows);
  void add_row(std::span<const double> row);  // row.size() must equal column_count()
  // The same, remembering the 1-based line of the file the row was read from.
  void add_row(std::span<const double> row, long source_line);
  double at(std::size_t row, std::size_t column) const {
    return values_[row * columns_.size() + column];
  }
  std::vector<double> column(std::size_t index) const;
  // Line of the file a row came from (header = line 1), 0 when not read from a file.
  long source_line(std::size_t row) const { return row < lines_.size() ? lines_[row] : 0; }

 private:
  std::vector<std::string> columns_;
  std::vector<double> values_;  // row-major
  std::vector<long> lines_;     // per row when read from a file, else empty
};

// What read_trace_csv accepts, so a device or a huge file fails with a message instead of
// exhausting memory.
struct CsvLimits {
  std::size_t max_line_bytes = 64 * 1024;
  std::size_t max_rows = 100'000'000;
};

// Writes atomically (temporary name, then rename). significant_digits 0: the shortest text
// that round-trips every double exactly (the trace.csv contract); N > 0: printf %.Ng (17
// round-trips too; fewer make smaller files: golden traces).
void write_trace_csv(const Trace& trace, const std::filesystem::path& path, int significant_digits = 0);
// Throws InputError naming the file and line on malformed content: a directory, a line longer
// than limits.max_line_bytes, a NUL byte, more than limits.max_rows rows, an empty or repeated
// column name, a field that is not a number. A UTF-8 byte order mark and fields in double
// quotes (e.g. a header "t","r") are accepted.
Trace read_trace_csv(const std::filesystem::path& path, const CsvLimits& limits = {});

}  // namespace tss::io
