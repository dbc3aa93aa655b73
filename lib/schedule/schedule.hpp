#pragma once
// Values in force from a time on: each row holds from its time to the next row's (the bounds
// and the reference of a filter scenario, the joint limits of a manipulator scenario and of the
// TSS; docs/contracts.md#scenario-files). Sample k is at t = k T computed as k * T, which can
// fall a rounding below a row given at that time: a row is matched 1e-12 s early so that it is
// in force from its own sample on.

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

namespace tss::schedule {

template <typename T>
class Schedule {
 public:
  struct Row {
    double t = 0;  // [s]: in force from t on
    T value;
  };

  // Appends a row. Throws std::invalid_argument unless t is above the last row's time.
  void add(double t, T value) {
    if (!rows_.empty() && !(t > rows_.back().t)) {
      throw std::invalid_argument("schedule: row times must increase strictly");
    }
    rows_.push_back({t, std::move(value)});
  }

  // The row in force at t: the last whose time is at or before t, the first for a t before it.
  // The schedule must not be empty. Does not allocate.
  const Row& row_at(double t) const {
    const auto after = std::upper_bound(rows_.begin(), rows_.end(), t + kEarly,
                                        [](double time, const Row& row) { return time < row.t; });
    return after == rows_.begin() ? rows_.front() : *(after - 1);
  }
  const T& at(double t) const { return row_at(t).value; }

  const std::vector<Row>& rows() const { return rows_; }
  bool empty() const { return rows_.empty(); }
  std::size_t size() const { return rows_.size(); }

 private:
  static constexpr double kEarly = 1e-12;  // [s]
  std::vector<Row> rows_;
};

}  // namespace tss::schedule
