#pragma once
// Regression comparison of two traces (docs/contracts.md#outputs, docs/contracts.md#command-line `tss compare`): which columns and rows
// differ beyond a tolerance, and where the first divergence is. Columns are matched by name,
// rows by index; a different column set or row count is a structural difference, not an error.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/trace.hpp"

namespace tss::io {

// Two values a, b match when |a - b| <= atol + rtol * max(|a|, |b|) (both in the column's unit).
// Non-finite values match only their own kind: NaN matches NaN, +inf +inf, -inf -inf.
struct Tolerance {
  double rtol = 1e-9;
  double atol = 1e-12;
};

bool values_match(double a, double b, const Tolerance& tolerance);

struct CompareOptions {
  Tolerance overall{1e-9, 1e-12};
  std::map<std::string, Tolerance> per_column;  // overrides `overall` for the named columns
  std::vector<std::string> ignore;              // columns left out entirely (also from structural)
};

// Statistics of one column present in both traces, over the common rows.
struct ColumnReport {
  std::string name;
  double max_abs_diff = 0;  // max |a - b|; +inf when a non-finite value meets a different one
  double max_rel_diff = 0;  // max |a - b| / max(|a|, |b|), 0 where both are 0
  std::size_t mismatches = 0;
  std::size_t first_mismatch_row = 0;  // 0-based data row; meaningful only when mismatches > 0
  long first_mismatch_line_a = 0;      // that row's line in A's file (header = 1), 0: not from a file
};

// The first cell that does not match: smallest row, then leftmost column (in A's order).
struct Divergence {
  std::string column;
  std::size_t row = 0;  // 0-based data row
  long line_a = 0;      // the row's line in A's file and in B's (header = line 1); 0: not from a file
  long line_b = 0;
  double t = 0;         // A's time at that row (NaN when A has no column "t")
  double a = 0;
  double b = 0;
};

struct CompareResult {
  bool same = true;
  std::optional<Divergence> first;
  std::vector<ColumnReport> columns;    // common columns, in A's order
  std::vector<std::string> structural;  // columns only in one trace, row counts, time grids
  std::size_t rows_compared = 0;        // min of the two row counts
};

CompareResult compare_traces(const Trace& a, const Trace& b, const CompareOptions& options = {});

struct ReportOptions {
  std::string label_a = "A";  // how the two traces are named in the report (e.g. file names)
  std::string label_b = "B";
  bool verbose = false;  // list every column in the summary, not only those with mismatches
};

// Human-readable report: verdict, structural differences, the first divergence (at its file line
// when the traces were read from files, with the 0-based data row beside it) with both values
// printed with %.17g, then a per-column table.
std::string format_report(const CompareResult& result, const ReportOptions& options = {});

// Parses a per-column tolerance given on the command line as "column=rtol,atol"
// (e.g. "F.dddx=1e-6,1e-9"). Both numbers must be finite and >= 0. Throws InputError.
std::pair<std::string, Tolerance> parse_column_tolerance(const std::string& spec);
// Several of them; a column named twice is an InputError.
std::map<std::string, Tolerance> parse_column_tolerances(const std::vector<std::string>& specs);

// Keeps rows 0, every, 2*every, ... (to keep golden traces small). every must be >= 1.
Trace decimate_rows(const Trace& trace, std::size_t every);

}  // namespace tss::io
