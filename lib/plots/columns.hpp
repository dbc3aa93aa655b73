#pragma once
// Column-major copies of a trace's columns (names of docs/contracts.md#filter-trace-columns and
// #manipulator-trace-columns), for the Series of figures, which point into them.

#include <map>
#include <span>
#include <string>
#include <vector>

#include "io/trace.hpp"

namespace tss::plots {

// Columns are copied on first use and kept alive for the Series spans of figures built from
// them (io::Trace stores rows).
class TraceColumns {
 public:
  explicit TraceColumns(const io::Trace& trace) : trace_(trace) {}

  // Throws std::out_of_range naming the column when absent.
  std::span<const double> operator[](const std::string& name);
  bool has(const std::string& name) const { return trace_.find_column(name) >= 0; }
  const io::Trace& trace() const { return trace_; }

 private:
  const io::Trace& trace_;  // must outlive this object
  std::map<std::string, std::vector<double>> cache_;
};

}  // namespace tss::plots
