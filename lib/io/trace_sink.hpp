#pragma once
// Where a run puts its trace rows as it produces them, so that memory depends on the rows in
// flight, not on the duration: a file (CsvTraceWriter, lib/io/csv_writer.hpp), memory
// (MemoryTraceSink, for tests and `tss check`), a min/max envelope of bounded size for figures
// (EnvelopeTraceSink), or several at once (TeeTraceSink).

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "io/trace.hpp"

namespace tss::io {

class TraceSink {
 public:
  virtual ~TraceSink() = default;
  // Called once, before the first row; expected_rows is how many rows the run will add.
  virtual void begin(const std::vector<std::string>& columns, std::size_t expected_rows) = 0;
  virtual void add_row(std::span<const double> row) = 0;
  // Called once after the last row.
  virtual void end() {}
};

// Keeps every row (the whole trace in memory).
class MemoryTraceSink : public TraceSink {
 public:
  void begin(const std::vector<std::string>& columns, std::size_t expected_rows) override;
  void add_row(std::span<const double> row) override { trace_.add_row(row); }
  Trace& trace() { return trace_; }

 private:
  Trace trace_;
};

// A trace of at most max_rows rows for figures. Up to max_rows expected rows it is the trace
// itself; beyond, rows are cut into buckets of consecutive rows and each bucket becomes two
// rows, the per-column minimum and then the per-column maximum (NaN ignored, NaN when the
// whole bucket is NaN), so every peak survives at a time within the bucket (t, increasing,
// gives the bucket's first and last time). decimated() says which.
class EnvelopeTraceSink : public TraceSink {
 public:
  explicit EnvelopeTraceSink(std::size_t max_rows = kDefaultMaxRows) : max_rows_(max_rows < 2 ? 2 : max_rows) {}
  static constexpr std::size_t kDefaultMaxRows = 50'000;

  void begin(const std::vector<std::string>& columns, std::size_t expected_rows) override;
  void add_row(std::span<const double> row) override;
  void end() override;
  bool decimated() const { return bucket_ > 1; }
  std::size_t bucket_rows() const { return bucket_; }
  Trace& trace() { return trace_; }

 private:
  void flush();
  std::size_t max_rows_;
  std::size_t bucket_ = 1;
  std::size_t in_bucket_ = 0;
  std::vector<double> min_, max_;
  Trace trace_;
};

// Hands every row to each of several sinks, in order.
class TeeTraceSink : public TraceSink {
 public:
  explicit TeeTraceSink(std::vector<TraceSink*> sinks) : sinks_(std::move(sinks)) {}
  void begin(const std::vector<std::string>& columns, std::size_t expected_rows) override {
    for (TraceSink* sink : sinks_) sink->begin(columns, expected_rows);
  }
  void add_row(std::span<const double> row) override {
    for (TraceSink* sink : sinks_) sink->add_row(row);
  }
  void end() override {
    for (TraceSink* sink : sinks_) sink->end();
  }

 private:
  std::vector<TraceSink*> sinks_;
};

}  // namespace tss::io
