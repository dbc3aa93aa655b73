// io::ThreadedTraceSink: the rows reach the inner sink whole and in order, failures come back to
// the loop's thread, and a sink left without end() stops its thread.
#include "io/threaded_trace_sink.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "io/trace_sink.hpp"

namespace {

using tss::io::MemoryTraceSink;
using tss::io::ThreadedTraceSink;

const std::vector<std::string> kColumns{"t", "a", "b"};

std::vector<double> row_of(std::size_t k) {
  return {static_cast<double>(k), std::sin(static_cast<double>(k)), -static_cast<double>(k) / 7};
}

// More rows than the queue holds, and a last block that is not full.
TEST(ThreadedTraceSink, RowsArriveWholeAndInOrder) {
  const std::size_t rows = ThreadedTraceSink::kBlocks * ThreadedTraceSink::kRowsPerBlock * 5 + 17;
  MemoryTraceSink inner;
  {
    ThreadedTraceSink sink(inner);
    sink.begin(kColumns, rows);
    for (std::size_t k = 0; k < rows; ++k) sink.add_row(row_of(k));
    sink.end();
  }
  ASSERT_EQ(inner.trace().row_count(), rows);
  for (std::size_t k = 0; k < rows; ++k) {
    const std::vector<double> expected = row_of(k);
    for (std::size_t c = 0; c < expected.size(); ++c) ASSERT_EQ(inner.trace().at(k, c), expected[c]) << k;
  }
}

// Throws on the row numbered `at` (as a full disk would), or in end().
class FailingSink : public tss::io::TraceSink {
 public:
  explicit FailingSink(long at) : at_(at) {}
  void begin(const std::vector<std::string>&, std::size_t) override {}
  void add_row(std::span<const double>) override {
    if (rows_++ == at_) throw std::runtime_error("disk full");
  }
  void end() override {
    if (at_ < 0) throw std::runtime_error("sync failed");
  }

 private:
  long at_, rows_ = 0;
};

TEST(ThreadedTraceSink, TheInnerSinksFailureReachesTheLoop) {
  for (const long at : {0L, 300L, 5000L}) {
    FailingSink inner(at);
    ThreadedTraceSink sink(inner);
    sink.begin(kColumns, 100000);
    const auto run = [&] {
      for (std::size_t k = 0; k < 100000; ++k) sink.add_row(row_of(k));
      sink.end();
    };
    EXPECT_THROW(run(), std::runtime_error) << "failing at row " << at;
  }
  FailingSink at_end(-1);
  ThreadedTraceSink sink(at_end);
  sink.begin(kColumns, 10);
  for (std::size_t k = 0; k < 10; ++k) sink.add_row(row_of(k));
  EXPECT_THROW(sink.end(), std::runtime_error);
}

TEST(ThreadedTraceSink, WithoutEndItsThreadStops) {
  MemoryTraceSink inner;
  {
    ThreadedTraceSink sink(inner);
    sink.begin(kColumns, 100000);
    for (std::size_t k = 0; k < 10000; ++k) sink.add_row(row_of(k));
  }  // (a run that threw: the destructor must not hang)
  EXPECT_LE(inner.trace().row_count(), 10000u);
}

}  // namespace
