#include "io/threaded_trace_sink.hpp"

#include <csignal>

#include <pthread.h>

namespace tss::io {

ThreadedTraceSink::~ThreadedTraceSink() {
  if (thread_.joinable()) {
    {
      std::lock_guard lock(mutex_);
      abandoned_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }
}

void ThreadedTraceSink::begin(const std::vector<std::string>& columns, std::size_t expected_rows) {
  inner_.begin(columns, expected_rows);
  columns_ = columns.size();
  filling_.reserve(columns_ * kRowsPerBlock);
  sigset_t all, before;
  sigfillset(&all);
  pthread_sigmask(SIG_SETMASK, &all, &before);
  thread_ = std::thread([this] { drain(); });
  pthread_sigmask(SIG_SETMASK, &before, nullptr);
}

void ThreadedTraceSink::add_row(std::span<const double> row) {
  filling_.insert(filling_.end(), row.begin(), row.end());
  if (filling_.size() < columns_ * kRowsPerBlock) return;
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < kBlocks || failure_; });
  if (failure_) std::rethrow_exception(failure_);
  hand_on();
}

void ThreadedTraceSink::hand_on() {
  queue_.push_back(std::move(filling_));
  if (spare_.empty()) {
    filling_ = {};
    filling_.reserve(columns_ * kRowsPerBlock);
  } else {
    filling_ = std::move(spare_.back());
    spare_.pop_back();
  }
  changed_.notify_all();
}

void ThreadedTraceSink::end() {
  {
    std::unique_lock lock(mutex_);
    if (!filling_.empty() && !failure_) hand_on();
    closing_ = true;
  }
  changed_.notify_all();
  thread_.join();
  if (failure_) std::rethrow_exception(failure_);
  inner_.end();
}

void ThreadedTraceSink::drain() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !queue_.empty() || closing_ || abandoned_; });
    if (abandoned_ || queue_.empty()) return;  // (closing with nothing queued: done)
    std::vector<double> block = std::move(queue_.front());
    queue_.erase(queue_.begin());
    lock.unlock();
    try {
      for (std::size_t at = 0; at < block.size(); at += columns_) {
        inner_.add_row(std::span<const double>(block.data() + at, columns_));
      }
    } catch (...) {
      lock.lock();
      failure_ = std::current_exception();
      changed_.notify_all();
      return;
    }
    block.clear();
    lock.lock();
    spare_.push_back(std::move(block));
    changed_.notify_all();
  }
}

}  // namespace tss::io
