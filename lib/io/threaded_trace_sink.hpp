#pragma once
// A trace sink that hands its rows to another sink on a thread of its own, so that formatting and
// writing trace.csv does not hold up the loop that makes the rows (on a 2-core machine a scaled
// PUMA 560 run went from 38.5x to about 45x real time). The rows go in blocks through a queue of
// at most kBlocks blocks: memory is bounded by that, not by the run's length; the rows reach the
// inner sink in order, so what it writes is the same byte for byte.

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "io/trace_sink.hpp"

namespace tss::io {

class ThreadedTraceSink : public TraceSink {
 public:
  explicit ThreadedTraceSink(TraceSink& inner) : inner_(inner) {}
  // Without end() (the run failed or was stopped): the thread stops without writing what is queued.
  ~ThreadedTraceSink() override;
  ThreadedTraceSink(const ThreadedTraceSink&) = delete;
  ThreadedTraceSink& operator=(const ThreadedTraceSink&) = delete;

  // The inner sink's begin() runs here; then the thread starts, with every signal blocked (they
  // are the loop's to take: a write interrupted on this thread would be an error, not a stop).
  void begin(const std::vector<std::string>& columns, std::size_t expected_rows) override;
  // Waits while the queue is full; throws what the inner sink threw on the thread.
  void add_row(std::span<const double> row) override;
  // Hands on the last rows, waits for the thread and calls the inner sink's end(); throws what
  // either threw.
  void end() override;

  static constexpr std::size_t kBlocks = 8;
  static constexpr std::size_t kRowsPerBlock = 256;

 private:
  void hand_on();  // queues filling_ (under the lock)
  void drain();    // the thread

  TraceSink& inner_;
  std::size_t columns_ = 0;
  std::vector<double> filling_;  // rows not yet queued, row after row
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::vector<double>> queue_;  // blocks in order, oldest first
  std::vector<std::vector<double>> spare_;  // emptied blocks, reused
  bool closing_ = false, abandoned_ = false;
  std::exception_ptr failure_;
  std::thread thread_;
};

}  // namespace tss::io
