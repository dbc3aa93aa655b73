#include "io/trace_compare.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "io/input_error.hpp"
#include "io/trace_columns.hpp"

namespace tss::io {

namespace {

__attribute__((format(printf, 1, 2))) std::string printf_string(const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  std::va_list again;
  va_copy(again, args);
  const int length = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  std::string out(length > 0 ? static_cast<std::size_t>(length) : 0, '\0');
  if (length > 0) std::vsnprintf(out.data(), out.size() + 1, format, again);
  va_end(again);
  return out;
}

// Folds one pair of values into the column's largest differences (pairs that match exactly
// contribute nothing; a non-finite value facing a different one counts as infinitely far).
void accumulate_difference(double a, double b, ColumnReport& report) {
  if (a == b || (std::isnan(a) && std::isnan(b))) return;
  if (!std::isfinite(a) || !std::isfinite(b)) {
    report.max_abs_diff = report.max_rel_diff = std::numeric_limits<double>::infinity();
    return;
  }
  const double abs_diff = std::fabs(a - b);
  const double scale = std::max(std::fabs(a), std::fabs(b));
  report.max_abs_diff = std::max(report.max_abs_diff, abs_diff);
  report.max_rel_diff = std::max(report.max_rel_diff, abs_diff / scale);  // scale > 0 here
}

double parse_tolerance_number(const std::string& text, const std::string& column,
                              const std::string& what, const std::string& spec) {
  double value = 0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(begin, end, value);
  if (text.empty() || error != std::errc() || stop != end || !std::isfinite(value) || value < 0) {
    throw InputError({"<command line>", 0, 0}, column,
                     "expected " + what + " as a finite number >= 0, found '" + text + "' in '" +
                         spec + "'");
  }
  return value;
}

// "line 5 (data row 3, 0-based)", "line 5 of A, line 6 of B (data row 3, 0-based)", or
// "data row 3 (0-based)" for traces not read from files.
std::string where(std::size_t row, long line_a, long line_b) {
  std::string lines;
  if (line_a > 0 && line_a == line_b) {
    lines = "line " + std::to_string(line_a);
  } else {
    if (line_a > 0) lines = "line " + std::to_string(line_a) + " of A";
    if (line_b > 0) lines += (lines.empty() ? "" : ", ") + ("line " + std::to_string(line_b) + " of B");
  }
  if (lines.empty()) return "data row " + std::to_string(row) + " (0-based)";
  return lines + " (data row " + std::to_string(row) + ", 0-based)";
}

}  // namespace

bool values_match(double a, double b, const Tolerance& tolerance) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::fabs(a - b) <= tolerance.atol + tolerance.rtol * std::max(std::fabs(a), std::fabs(b));
}

CompareResult compare_traces(const Trace& a, const Trace& b, const CompareOptions& options) {
  CompareResult result;
  const auto ignored = [&](const std::string& name) {
    return std::find(options.ignore.begin(), options.ignore.end(), name) != options.ignore.end();
  };
  for (const auto& name : a.columns()) {
    if (!ignored(name) && b.find_column(name) < 0) {
      result.structural.push_back("column '" + name + "' only in A");
    }
  }
  for (const auto& name : b.columns()) {
    if (!ignored(name) && a.find_column(name) < 0) {
      result.structural.push_back("column '" + name + "' only in B");
    }
  }
  result.rows_compared = std::min(a.row_count(), b.row_count());
  if (a.row_count() != b.row_count()) {
    result.structural.push_back("row counts differ: A has " + std::to_string(a.row_count()) +
                                ", B has " + std::to_string(b.row_count()) + " (compared the first " +
                                std::to_string(result.rows_compared) + ")");
  }

  const long a_time = a.find_column(trace_columns::t);
  for (std::size_t ca = 0; ca < a.column_count(); ++ca) {
    const std::string& name = a.columns()[ca];
    const long cb_signed = b.find_column(name);
    if (ignored(name) || cb_signed < 0) continue;
    const auto cb = static_cast<std::size_t>(cb_signed);
    const auto custom = options.per_column.find(name);
    const Tolerance& tolerance = custom == options.per_column.end() ? options.overall : custom->second;

    ColumnReport report;
    report.name = name;
    for (std::size_t row = 0; row < result.rows_compared; ++row) {
      const double va = a.at(row, ca);
      const double vb = b.at(row, cb);
      accumulate_difference(va, vb, report);
      if (!values_match(va, vb, tolerance) && report.mismatches++ == 0) {
        report.first_mismatch_row = row;
        report.first_mismatch_line_a = a.source_line(row);
      }
    }
    // Columns are visited left to right, so a strict comparison keeps the leftmost on ties.
    if (report.mismatches > 0 && (!result.first || report.first_mismatch_row < result.first->row)) {
      const std::size_t row = report.first_mismatch_row;
      result.first = Divergence{name, row, a.source_line(row), b.source_line(row),
                                a_time < 0 ? std::numeric_limits<double>::quiet_NaN()
                                           : a.at(row, static_cast<std::size_t>(a_time)),
                                a.at(row, ca), b.at(row, cb)};
    }
    if (name == trace_columns::t && report.mismatches > 0) {
      // Every other column is then compared at different times; say so up front.
      const std::size_t row = report.first_mismatch_row;
      result.structural.push_back(printf_string(
          "time grids differ from %s (A: t = %.17g, B: t = %.17g)",
          where(row, a.source_line(row), b.source_line(row)).c_str(), a.at(row, ca), b.at(row, cb)));
    }
    result.columns.push_back(std::move(report));
  }
  result.same = result.structural.empty() && !result.first;
  return result;
}

std::string format_report(const CompareResult& result, const ReportOptions& options) {
  std::string out = "A: " + options.label_a + "\nB: " + options.label_b + "\n";
  const auto mismatched = static_cast<std::size_t>(
      std::count_if(result.columns.begin(), result.columns.end(),
                    [](const ColumnReport& c) { return c.mismatches > 0; }));
  if (result.same) {
    out += printf_string("traces match: %zu columns, %zu rows\n", result.columns.size(),
                         result.rows_compared);
  } else {
    out += printf_string(
        "traces differ: %zu structural difference(s), %zu of %zu common columns with mismatches "
        "over %zu rows\n",
        result.structural.size(), mismatched, result.columns.size(), result.rows_compared);
  }
  for (const auto& line : result.structural) out += "  " + line + "\n";
  if (result.first) {
    const Divergence& d = *result.first;
    out += printf_string("first divergence: column '%s', %s, t = %.17g\n", d.column.c_str(),
                         where(d.row, d.line_a, d.line_b).c_str(), d.t);
    out += printf_string("  A: %.17g\n  B: %.17g\n", d.a, d.b);
  }

  const bool table = options.verbose ? !result.columns.empty() : mismatched > 0;
  if (!table) return out;
  std::size_t width = 6;  // "column"
  for (const auto& c : result.columns) width = std::max(width, c.name.size());
  const int w = static_cast<int>(width);
  out += options.verbose ? "columns:\n" : "columns with mismatches:\n";
  // Where each column first differs: its line in A's file, or its 0-based data row.
  out += printf_string("  %-*s %10s %12s %12s %12s\n", w, "column", "mismatches", "first at",
                       "max |A-B|", "max rel");
  for (const auto& c : result.columns) {
    if (!options.verbose && c.mismatches == 0) continue;
    const std::string first_row = c.mismatches == 0 ? "-"
                                  : c.first_mismatch_line_a > 0 ? "line " + std::to_string(c.first_mismatch_line_a)
                                                                : "row " + std::to_string(c.first_mismatch_row);
    out += printf_string("  %-*s %10zu %12s %12.4g %12.4g\n", w, c.name.c_str(), c.mismatches,
                         first_row.c_str(), c.max_abs_diff, c.max_rel_diff);
  }
  return out;
}

std::pair<std::string, Tolerance> parse_column_tolerance(const std::string& spec) {
  const std::size_t equals = spec.rfind('=');
  if (equals == std::string::npos || equals == 0) {
    throw InputError({"<command line>", 0, 0}, "",
                     "expected a tolerance as column=rtol,atol, found '" + spec + "'");
  }
  std::string column = spec.substr(0, equals);
  const std::string numbers = spec.substr(equals + 1);
  const std::size_t comma = numbers.find(',');
  if (comma == std::string::npos) {
    throw InputError({"<command line>", 0, 0}, column,
                     "expected a tolerance as column=rtol,atol, found '" + spec + "'");
  }
  Tolerance tolerance;
  tolerance.rtol = parse_tolerance_number(numbers.substr(0, comma), column, "rtol", spec);
  tolerance.atol = parse_tolerance_number(numbers.substr(comma + 1), column, "atol", spec);
  return {std::move(column), tolerance};
}

std::map<std::string, Tolerance> parse_column_tolerances(const std::vector<std::string>& specs) {
  std::map<std::string, Tolerance> out;
  for (const auto& spec : specs) {
    auto [column, tolerance] = parse_column_tolerance(spec);
    if (!out.emplace(column, tolerance).second) {
      throw InputError({"<command line>", 0, 0}, column, "tolerance given twice");
    }
  }
  return out;
}

Trace decimate_rows(const Trace& trace, std::size_t every) {
  if (every == 0) throw std::invalid_argument("decimate_rows: every must be at least 1");
  Trace out(trace.columns());
  out.reserve_rows(trace.row_count() / every + 1);
  std::vector<double> row(trace.column_count());
  for (std::size_t r = 0; r < trace.row_count(); r += every) {
    for (std::size_t c = 0; c < row.size(); ++c) row[c] = trace.at(r, c);
    if (trace.source_line(r) > 0) {
      out.add_row(row, trace.source_line(r));
    } else {
      out.add_row(row);
    }
  }
  return out;
}

}  // namespace tss::io
