#include "io/trace_sink.hpp"

#include <cmath>
#include <limits>

namespace tss::io {

void MemoryTraceSink::begin(const std::vector<std::string>& columns, std::size_t expected_rows) {
  trace_ = Trace(columns);
  trace_.reserve_rows(expected_rows);
}

void EnvelopeTraceSink::begin(const std::vector<std::string>& columns, std::size_t expected_rows) {
  trace_ = Trace(columns);
  const std::size_t pairs = max_rows_ / 2;
  bucket_ = expected_rows <= max_rows_ ? 1 : (expected_rows + pairs - 1) / pairs;
  trace_.reserve_rows(bucket_ == 1 ? expected_rows : 2 * ((expected_rows + bucket_ - 1) / bucket_));
  min_.assign(columns.size(), 0.0);
  max_.assign(columns.size(), 0.0);
  in_bucket_ = 0;
}

void EnvelopeTraceSink::add_row(std::span<const double> row) {
  if (bucket_ == 1) {
    trace_.add_row(row);
    return;
  }
  if (in_bucket_ == 0) {
    min_.assign(row.begin(), row.end());
    max_.assign(row.begin(), row.end());
  } else {
    for (std::size_t c = 0; c < row.size(); ++c) {
      const double v = row[c];
      if (std::isnan(v)) continue;
      if (std::isnan(min_[c]) || v < min_[c]) min_[c] = v;
      if (std::isnan(max_[c]) || v > max_[c]) max_[c] = v;
    }
  }
  if (++in_bucket_ == bucket_) flush();
}

void EnvelopeTraceSink::end() { flush(); }

void EnvelopeTraceSink::flush() {
  if (in_bucket_ == 0) return;
  trace_.add_row(min_);
  trace_.add_row(max_);
  in_bucket_ = 0;
}

}  // namespace tss::io
