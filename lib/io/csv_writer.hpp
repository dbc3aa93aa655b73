#pragma once
// trace.csv written as the run goes: a buffered writer that formats numbers straight into its
// buffer and writes it out in large blocks, so a trace never has to be held in memory.

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "io/trace_sink.hpp"

namespace tss::io {

// Longest text format_csv_number writes.
constexpr std::size_t kMaxNumberChars = 32;

// Writes value at out (room for kMaxNumberChars) and returns the end. significant_digits 0:
// the shortest text that reads back (strtod) as the same double; otherwise printf "%.*g".
char* format_csv_number(char* out, double value, int significant_digits);

// Streams rows into path (created or truncated). Not atomic by itself: callers write into a
// temporary folder (tss run) or through write_trace_csv. Write failures (a full disk) throw
// std::runtime_error naming the file and the system's reason. For tests, the environment
// variable TSS_TEST_FAIL_WRITE_AFTER=N makes every write after the first N bytes fail as a
// full disk would (ENOSPC).
class CsvTraceWriter : public TraceSink {
 public:
  explicit CsvTraceWriter(std::filesystem::path path, int significant_digits = 0);
  ~CsvTraceWriter() override;
  CsvTraceWriter(const CsvTraceWriter&) = delete;
  CsvTraceWriter& operator=(const CsvTraceWriter&) = delete;

  void begin(const std::vector<std::string>& columns, std::size_t expected_rows) override;
  void add_row(std::span<const double> row) override;
  // Writes what is buffered, syncs and closes; throws on any failure.
  void end() override;
  std::size_t bytes_written() const { return written_; }

 private:
  void flush();
  std::filesystem::path path_;
  int digits_;
  int fd_ = -1;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
  std::size_t written_ = 0;
  long long fail_after_ = -1;  // TSS_TEST_FAIL_WRITE_AFTER
};

}  // namespace tss::io
