#include "io/trace_compare.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/input_error.hpp"

namespace tss::io {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Row-wise data that can be edited cell by cell, then turned into a Trace.
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  Trace trace() const {
    Trace out(columns);
    for (const auto& row : rows) out.add_row(row);
    return out;
  }
};

Table sample_table() {
  return {{"t", "x", "y"},
          {{0.0, 1.0, -2.0}, {0.1, 1.5, -2.5}, {0.2, 2.0, -3.0}, {0.3, 2.5, -3.5}, {0.4, 3.0, -4.0}}};
}

const ColumnReport& column_report(const CompareResult& result, const std::string& name) {
  for (const auto& c : result.columns) {
    if (c.name == name) return c;
  }
  throw std::out_of_range("no report for column " + name);
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

TEST(TraceCompare, IdenticalTracesAreSame) {
  const Trace a = sample_table().trace();
  const CompareResult result = compare_traces(a, a);
  EXPECT_TRUE(result.same);
  EXPECT_FALSE(result.first.has_value());
  EXPECT_TRUE(result.structural.empty());
  EXPECT_EQ(result.rows_compared, 5u);
  ASSERT_EQ(result.columns.size(), 3u);
  for (const auto& c : result.columns) {
    EXPECT_EQ(c.mismatches, 0u) << c.name;
    EXPECT_EQ(c.max_abs_diff, 0.0) << c.name;
  }
  EXPECT_NE(format_report(result).find("traces match: 3 columns, 5 rows"), std::string::npos);
}

TEST(TraceCompare, PerturbationBeyondToleranceNamesTheCell) {
  const Table base = sample_table();
  Table changed = base;
  changed.rows[3][2] = -3.5 + 1e-6;
  const CompareResult result = compare_traces(base.trace(), changed.trace());
  EXPECT_FALSE(result.same);
  EXPECT_TRUE(result.structural.empty());
  ASSERT_TRUE(result.first.has_value());
  EXPECT_EQ(result.first->column, "y");
  EXPECT_EQ(result.first->row, 3u);
  EXPECT_EQ(result.first->t, 0.3);
  EXPECT_EQ(result.first->a, -3.5);
  EXPECT_EQ(result.first->b, -3.5 + 1e-6);
  const ColumnReport& y = column_report(result, "y");
  EXPECT_EQ(y.mismatches, 1u);
  EXPECT_EQ(y.first_mismatch_row, 3u);
  EXPECT_EQ(y.max_abs_diff, std::fabs(changed.rows[3][2] - base.rows[3][2]));
  EXPECT_EQ(y.max_rel_diff, y.max_abs_diff / 3.5);
  EXPECT_EQ(column_report(result, "t").mismatches, 0u);
  EXPECT_EQ(column_report(result, "x").mismatches, 0u);

  const std::string report = format_report(result, {"golden.csv", "run.csv", false});
  EXPECT_NE(report.find("A: golden.csv\nB: run.csv\n"), std::string::npos) << report;
  EXPECT_NE(report.find("first divergence: column 'y', data row 3 (0-based), t = 0.29999999999999999"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("A: -3.5\n"), std::string::npos) << report;
  EXPECT_NE(report.find("B: -3.4999989999999999\n"), std::string::npos) << report;
  // Only the mismatching column appears in the summary table.
  EXPECT_NE(report.find("\n  y "), std::string::npos) << report;
  EXPECT_EQ(report.find("\n  x "), std::string::npos) << report;
}

TEST(TraceCompare, VerboseReportListsEveryColumn) {
  const Table base = sample_table();
  Table changed = base;
  changed.rows[1][1] = 7;
  const CompareResult result = compare_traces(base.trace(), changed.trace());
  const std::string report = format_report(result, {"A.csv", "B.csv", true});
  EXPECT_NE(report.find("\n  t "), std::string::npos) << report;
  EXPECT_NE(report.find("\n  x "), std::string::npos) << report;
  EXPECT_NE(report.find("\n  y "), std::string::npos) << report;
}

TEST(TraceCompare, PerturbationWithinToleranceIsSame) {
  CompareOptions options;
  options.overall = {1e-9, 1e-12};
  const Table base{{"t", "big", "zero"}, {{0.0, 1000.0, 0.0}, {0.1, 1000.0, 0.0}}};

  Table relative = base;
  relative.rows[1][1] = 1000.0 + 0.9e-6;  // below rtol * 1000 = 1e-6
  EXPECT_TRUE(compare_traces(base.trace(), relative.trace(), options).same);
  relative.rows[1][1] = 1000.0 + 1.1e-6;
  EXPECT_FALSE(compare_traces(base.trace(), relative.trace(), options).same);

  Table absolute = base;
  absolute.rows[0][2] = 0.9e-12;  // below atol; rtol alone would reject any change from 0
  EXPECT_TRUE(compare_traces(base.trace(), absolute.trace(), options).same);
  absolute.rows[0][2] = 1.1e-12;
  EXPECT_FALSE(compare_traces(base.trace(), absolute.trace(), options).same);
}

TEST(TraceCompare, ToleranceFormulaAtTheBoundary) {
  const Tolerance tol{0.5, 1.0};
  // |a - b| <= atol + rtol * max(|a|, |b|): 4 - 2 = 2 <= 1 + 0.5 * 4 = 3.
  EXPECT_TRUE(values_match(2.0, 4.0, tol));
  EXPECT_TRUE(values_match(4.0, 2.0, tol));
  EXPECT_TRUE(values_match(2.0, 6.0, tol));   // 4 <= 1 + 3
  EXPECT_FALSE(values_match(2.0, 6.5, tol));  // 4.5 > 1 + 3.25
  EXPECT_TRUE(values_match(0.0, -0.0, {0, 0}));
  EXPECT_FALSE(values_match(1.0, std::nextafter(1.0, 2.0), {0, 0}));
}

TEST(TraceCompare, PerColumnToleranceOverridesOverall) {
  const Table base = sample_table();
  Table changed = base;
  changed.rows[2][1] += 1e-6;  // x
  changed.rows[2][2] += 1e-6;  // y

  CompareOptions loose_x;
  loose_x.per_column["x"] = {0, 1e-5};
  CompareResult result = compare_traces(base.trace(), changed.trace(), loose_x);
  EXPECT_FALSE(result.same);
  EXPECT_EQ(column_report(result, "x").mismatches, 0u);
  EXPECT_EQ(column_report(result, "y").mismatches, 1u);
  ASSERT_TRUE(result.first.has_value());
  EXPECT_EQ(result.first->column, "y");

  CompareOptions strict_y;
  strict_y.overall = {1e-3, 1e-3};
  strict_y.per_column["y"] = {0, 0};
  result = compare_traces(base.trace(), changed.trace(), strict_y);
  EXPECT_EQ(column_report(result, "x").mismatches, 0u);
  EXPECT_EQ(column_report(result, "y").mismatches, 1u);
}

TEST(TraceCompare, NonFiniteValuesMatchOnlyTheirOwnKind) {
  const Tolerance huge{1e300, 1e300};
  EXPECT_TRUE(values_match(kNaN, kNaN, {0, 0}));
  EXPECT_TRUE(values_match(-kNaN, kNaN, {0, 0}));
  EXPECT_FALSE(values_match(kNaN, 0.0, huge));
  EXPECT_FALSE(values_match(0.0, kNaN, huge));
  EXPECT_FALSE(values_match(kNaN, kInf, huge));
  EXPECT_TRUE(values_match(kInf, kInf, {0, 0}));
  EXPECT_TRUE(values_match(-kInf, -kInf, {0, 0}));
  EXPECT_FALSE(values_match(kInf, -kInf, huge));
  EXPECT_FALSE(values_match(kInf, 1e308, huge));
  EXPECT_FALSE(values_match(-1e308, -kInf, huge));

  const Table base{{"t", "v"}, {{0.0, kNaN}, {0.1, kInf}, {0.2, 1.0}}};
  EXPECT_TRUE(compare_traces(base.trace(), base.trace()).same);
  Table changed = base;
  changed.rows[0][1] = 0.0;
  const CompareResult result = compare_traces(base.trace(), changed.trace());
  ASSERT_TRUE(result.first.has_value());
  EXPECT_EQ(result.first->row, 0u);
  EXPECT_TRUE(std::isnan(result.first->a));
  EXPECT_EQ(column_report(result, "v").max_abs_diff, kInf);
  EXPECT_NE(format_report(result).find("A: nan\n"), std::string::npos) << format_report(result);
}

TEST(TraceCompare, DifferentColumnsAreStructural) {
  const Table base = sample_table();
  Table other{{"t", "y", "z"}, {}};
  for (const auto& row : base.rows) other.rows.push_back({row[0], row[2], 9.0});
  CompareResult result = compare_traces(base.trace(), other.trace());
  EXPECT_FALSE(result.same);
  EXPECT_FALSE(result.first.has_value());  // the common columns t, y agree
  ASSERT_EQ(result.structural.size(), 2u);
  EXPECT_EQ(result.structural[0], "column 'x' only in A");
  EXPECT_EQ(result.structural[1], "column 'z' only in B");
  ASSERT_EQ(result.columns.size(), 2u);
  EXPECT_EQ(result.columns[0].name, "t");
  EXPECT_EQ(result.columns[1].name, "y");
  const std::string report = format_report(result);
  EXPECT_NE(report.find("traces differ: 2 structural"), std::string::npos) << report;
  EXPECT_NE(report.find("column 'x' only in A"), std::string::npos) << report;

  // Divergences in the common columns are still found.
  other.rows[4][1] = 0;
  result = compare_traces(base.trace(), other.trace());
  ASSERT_TRUE(result.first.has_value());
  EXPECT_EQ(result.first->column, "y");
  EXPECT_EQ(result.first->row, 4u);
}

TEST(TraceCompare, DifferentRowCountsAreStructural) {
  const Table base = sample_table();
  Table shorter = base;
  shorter.rows.resize(3);
  CompareResult result = compare_traces(base.trace(), shorter.trace());
  EXPECT_FALSE(result.same);
  EXPECT_FALSE(result.first.has_value());
  EXPECT_EQ(result.rows_compared, 3u);
  ASSERT_EQ(result.structural.size(), 1u);
  EXPECT_EQ(result.structural[0], "row counts differ: A has 5, B has 3 (compared the first 3)");

  shorter.rows[1][1] = 0;
  result = compare_traces(shorter.trace(), base.trace());
  EXPECT_EQ(result.structural[0], "row counts differ: A has 3, B has 5 (compared the first 3)");
  ASSERT_TRUE(result.first.has_value());
  EXPECT_EQ(result.first->column, "x");
  EXPECT_EQ(result.first->row, 1u);

  const Trace empty(base.columns);
  result = compare_traces(empty, base.trace());
  EXPECT_FALSE(result.same);
  EXPECT_EQ(result.rows_compared, 0u);
}

TEST(TraceCompare, TimeGridMismatchIsStructural) {
  const Table base = sample_table();
  Table shifted = base;
  for (auto& row : shifted.rows) row[0] += 0.05;
  const CompareResult result = compare_traces(base.trace(), shifted.trace());
  EXPECT_FALSE(result.same);
  ASSERT_EQ(result.structural.size(), 1u);
  EXPECT_EQ(result.structural[0].rfind("time grids differ from data row 0 (0-based)", 0), 0u) << result.structural[0];
  ASSERT_TRUE(result.first.has_value());
  EXPECT_EQ(result.first->column, "t");
  EXPECT_EQ(result.first->b, 0.05);
}

TEST(TraceCompare, IgnoredColumnsAreLeftOut) {
  const Table base = sample_table();
  Table changed{{"t", "x"}, {}};
  for (const auto& row : base.rows) changed.rows.push_back({row[0], row[1] + 1.0});
  CompareOptions options;
  options.ignore = {"x", "y"};
  const CompareResult result = compare_traces(base.trace(), changed.trace(), options);
  EXPECT_TRUE(result.same);
  ASSERT_EQ(result.columns.size(), 1u);
  EXPECT_EQ(result.columns[0].name, "t");
}

TEST(TraceCompare, FirstDivergenceIsSmallestRowThenLeftmostColumn) {
  const Table base{{"t", "a", "b", "c"},
                   {{0, 0, 0, 0}, {1, 0, 0, 0}, {2, 0, 0, 0}, {3, 0, 0, 0}, {4, 0, 0, 0}}};
  Table changed = base;
  changed.rows[4][1] = 1;  // a at row 4
  changed.rows[2][3] = 1;  // c at row 2
  CompareResult result = compare_traces(base.trace(), changed.trace());
  ASSERT_TRUE(result.first.has_value());
  EXPECT_EQ(result.first->column, "c");
  EXPECT_EQ(result.first->row, 2u);

  changed.rows[2][2] = 1;  // b at row 2: same row, further left
  result = compare_traces(base.trace(), changed.trace());
  EXPECT_EQ(result.first->column, "b");

  // Leftmost means in A's column order, whatever B's order is.
  Table reordered{{"t", "c", "b", "a"}, {}};
  for (const auto& row : changed.rows) reordered.rows.push_back({row[0], row[3], row[2], row[1]});
  result = compare_traces(base.trace(), reordered.trace());
  EXPECT_EQ(result.first->column, "b");
  result = compare_traces(reordered.trace(), base.trace());
  EXPECT_EQ(result.first->column, "c");
}

// Random traces with a mix of magnitudes and non-finite values; t increases.
Table random_table(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> column_count(1, 5);
  std::uniform_int_distribution<int> row_count(1, 30);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-8, 8);
  Table table;
  table.columns.push_back("t");
  const int columns = column_count(rng);
  for (int c = 1; c < columns; ++c) table.columns.push_back(std::to_string(c).insert(0, 1, 'c'));
  const int rows = row_count(rng);
  for (int r = 0; r < rows; ++r) {
    std::vector<double> row{0.001 * r};
    for (int c = 1; c < columns; ++c) {
      const double kind = unit(rng);
      if (kind < 0.03) row.push_back(kNaN);
      else if (kind < 0.05) row.push_back(kind < 0.04 ? kInf : -kInf);
      else if (kind < 0.10) row.push_back(0.0);
      else if (kind < 0.12) row.push_back(std::numeric_limits<double>::denorm_min() * 1e6);
      else row.push_back(mantissa(rng) * std::pow(10.0, exponent(rng)));
    }
    table.rows.push_back(row);
  }
  return table;
}

// A value that is certainly outside the default tolerance around v.
double far_from(double v) {
  if (!std::isfinite(v)) return 0.0;
  return v + std::max(1.0, std::fabs(v)) * 1e-3;
}

// A value that is certainly inside the default tolerance around v (or v itself).
double near_to(double v) { return std::isfinite(v) ? v * (1 + 1e-12) : v; }

TEST(TraceCompareProperty, SelfComparisonSymmetryAndSinglePerturbation) {
  std::mt19937_64 rng(20261213);
  for (int trial = 0; trial < 1000; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Table base = random_table(rng);
    const Trace a = base.trace();

    const CompareResult self = compare_traces(a, a);
    ASSERT_TRUE(self.same);
    ASSERT_FALSE(self.first.has_value());

    // Symmetry: changes of random size in random cells, compared both ways.
    Table other = base;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (auto& row : other.rows) {
      for (std::size_t c = 1; c < row.size(); ++c) {
        const double u = unit(rng);
        if (u < 0.05) row[c] = far_from(row[c]);
        else if (u < 0.2) row[c] = near_to(row[c]);
      }
    }
    const Trace b = other.trace();
    const CompareResult ab = compare_traces(a, b);
    const CompareResult ba = compare_traces(b, a);
    ASSERT_EQ(ab.same, ba.same);
    ASSERT_EQ(ab.first.has_value(), ba.first.has_value());
    if (ab.first) {
      ASSERT_EQ(ab.first->column, ba.first->column);
      ASSERT_EQ(ab.first->row, ba.first->row);
      ASSERT_TRUE(same_bits(ab.first->a, ba.first->b));
      ASSERT_TRUE(same_bits(ab.first->b, ba.first->a));
    }
    ASSERT_EQ(ab.columns.size(), ba.columns.size());
    for (std::size_t c = 0; c < ab.columns.size(); ++c) {
      ASSERT_EQ(ab.columns[c].mismatches, ba.columns[c].mismatches);
      ASSERT_EQ(ab.columns[c].max_abs_diff, ba.columns[c].max_abs_diff);
    }

    // A single cell moved beyond tolerance is found, and nothing else is reported.
    std::uniform_int_distribution<std::size_t> pick_row(0, base.rows.size() - 1);
    std::uniform_int_distribution<std::size_t> pick_column(0, base.columns.size() - 1);
    const std::size_t r = pick_row(rng);
    const std::size_t c = pick_column(rng);
    Table perturbed = base;
    perturbed.rows[r][c] = far_from(base.rows[r][c]);
    const CompareResult one = compare_traces(a, perturbed.trace());
    ASSERT_FALSE(one.same);
    ASSERT_TRUE(one.first.has_value());
    ASSERT_EQ(one.first->column, base.columns[c]);
    ASSERT_EQ(one.first->row, r);
    ASSERT_EQ(one.first->t, base.rows[r][0]);
    ASSERT_TRUE(same_bits(one.first->a, base.rows[r][c]));
    ASSERT_TRUE(same_bits(one.first->b, perturbed.rows[r][c]));
    std::size_t total = 0;
    for (const auto& report : one.columns) total += report.mismatches;
    ASSERT_EQ(total, 1u);
  }
}

TEST(ColumnTolerance, ParsesColumnRtolAtol) {
  const auto [column, tolerance] = parse_column_tolerance("F.dddx=1e-6,2.5e-9");
  EXPECT_EQ(column, "F.dddx");
  EXPECT_EQ(tolerance.rtol, 1e-6);
  EXPECT_EQ(tolerance.atol, 2.5e-9);

  const auto map = parse_column_tolerances({"x=0,0", "q.1=1,2"});
  ASSERT_EQ(map.size(), 2u);
  EXPECT_EQ(map.at("x").rtol, 0.0);
  EXPECT_EQ(map.at("q.1").atol, 2.0);
  EXPECT_TRUE(parse_column_tolerances({}).empty());
}

TEST(ColumnTolerance, MalformedSpecsAreInputErrors) {
  for (const std::string spec :
       {"x", "=1,2", "x=", "x=1", "x=,1", "x=1,", "x=a,1", "x=1,b", "x=1,-1", "x=-0.5,1",
        "x=1,nan", "x=inf,1", "x=1,2,3", "x= 1,2", "x=1e999,1"}) {
    try {
      parse_column_tolerance(spec);
      ADD_FAILURE() << "accepted '" << spec << "'";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(spec), std::string::npos)
          << "message does not quote the option: " << error.what();
      EXPECT_NE(std::string(error.what()).find("<command line>"), std::string::npos) << error.what();
    }
  }
  try {
    parse_column_tolerances({"x=1,1", "y=1,1", "x=2,2"});
    ADD_FAILURE() << "accepted a column named twice";
  } catch (const InputError& error) {
    EXPECT_EQ(error.key(), "x");
  }
}

TEST(DecimateRows, KeepsRowZeroAndEveryKth) {
  Table table{{"t", "v"}, {}};
  for (int r = 0; r < 10; ++r) table.rows.push_back({0.1 * r, 1.0 * r * r});
  const Trace full = table.trace();

  const Trace every3 = decimate_rows(full, 3);
  EXPECT_EQ(every3.columns(), full.columns());
  ASSERT_EQ(every3.row_count(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(every3.at(i, 0), full.at(3 * i, 0));
    EXPECT_EQ(every3.at(i, 1), full.at(3 * i, 1));
  }
  EXPECT_TRUE(compare_traces(decimate_rows(full, 1), full, {{0, 0}, {}, {}}).same);
  const Trace every20 = decimate_rows(full, 20);
  ASSERT_EQ(every20.row_count(), 1u);
  EXPECT_EQ(every20.at(0, 1), 0.0);
  EXPECT_EQ(decimate_rows(Trace({"t"}), 5).row_count(), 0u);
  EXPECT_THROW(decimate_rows(full, 0), std::invalid_argument);
}

}  // namespace
}  // namespace tss::io
