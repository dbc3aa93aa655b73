#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "support/temp_dir.hpp"
#include "io/trace.hpp"

namespace tss::io {
namespace {

using Limits = std::numeric_limits<double>;

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

// Writes values into a trace of `columns` columns (row-major), reads it back and expects every
// value bit-identical.
void expect_round_trip(const std::vector<double>& values, std::size_t columns) {
  std::vector<std::string> names{"t"};
  for (std::size_t c = 1; c < columns; ++c) names.push_back(std::to_string(c).insert(0, 1, 'v'));
  Trace trace(names);
  for (std::size_t start = 0; start + columns <= values.size(); start += columns) {
    trace.add_row(std::span<const double>(values.data() + start, columns));
  }
  test::TempDir dir;
  const auto file = dir.path() / "trace.csv";
  write_trace_csv(trace, file);
  const Trace back = read_trace_csv(file);
  ASSERT_EQ(back.columns(), trace.columns());
  ASSERT_EQ(back.row_count(), trace.row_count());
  for (std::size_t r = 0; r < trace.row_count(); ++r) {
    for (std::size_t c = 0; c < columns; ++c) {
      ASSERT_EQ(bits(back.at(r, c)), bits(trace.at(r, c)))
          << "row " << r << " column " << c << ": wrote " << trace.at(r, c) << ", read "
          << back.at(r, c);
    }
  }
}

TEST(TraceCsv, RandomNormalDoublesRoundTripBitIdentical) {
  std::mt19937_64 rng(42);
  std::vector<double> values;
  while (values.size() < 8 * 1000) {
    const double v = std::bit_cast<double>(rng());
    // Subnormals are covered (and currently skipped) below; NaN payloads are not kept by text.
    if (std::isnan(v) || std::fpclassify(v) == FP_SUBNORMAL) continue;
    values.push_back(v);
  }
  for (const double v : {0.0, -0.0, 1e300, -1e300, Limits::max(), Limits::lowest(), Limits::min(),
                         -Limits::min(), Limits::epsilon(), 0.1, 1.0 / 3.0, Limits::infinity(),
                         -Limits::infinity(), 1e-300, 123456789012345678.0}) {
    values.push_back(v);
  }
  while (values.size() % 8 != 0) values.push_back(1.0);
  expect_round_trip(values, 8);
}

TEST(TraceCsv, NegativeZeroKeepsItsSign) {
  test::TempDir dir;
  Trace trace({"t", "x"});
  trace.add_row(std::vector<double>{0.0, -0.0});
  write_trace_csv(trace, dir.path() / "z.csv");
  EXPECT_TRUE(std::signbit(read_trace_csv(dir.path() / "z.csv").at(0, 1)));
}

TEST(TraceCsv, SubnormalsRoundTripBitIdentical) {
  std::mt19937_64 rng(7);
  std::vector<double> values{Limits::denorm_min(), -Limits::denorm_min(), 1e-310, -2.5e-320,
                             std::nextafter(Limits::min(), 0.0)};
  while (values.size() < 2 * 500) {
    values.push_back(std::bit_cast<double>(rng() & 0x800fffffffffffffULL));  // exponent bits 0
  }
  expect_round_trip(values, 2);
}

TEST(TraceCsv, NanReadsBackAsNan) {
  test::TempDir dir;
  Trace trace({"t", "x"});
  trace.add_row(std::vector<double>{0.0, Limits::quiet_NaN()});
  write_trace_csv(trace, dir.path() / "nan.csv");
  EXPECT_TRUE(std::isnan(read_trace_csv(dir.path() / "nan.csv").at(0, 1)));
}

TEST(TraceCsv, ReadsHeaderOnlyBlankLinesAndCrlf) {
  test::TempDir dir;
  EXPECT_EQ(read_trace_csv(dir.write("h.csv", "t,x\n")).row_count(), 0u);
  const Trace trace = read_trace_csv(dir.write("crlf.csv", "\n t , x \r\n0,1.5\r\n\r\n1, 2\r\n"));
  ASSERT_EQ(trace.columns(), (std::vector<std::string>{"t", "x"}));
  ASSERT_EQ(trace.row_count(), 2u);
  EXPECT_EQ(trace.at(0, 1), 1.5);
  EXPECT_EQ(trace.at(1, 1), 2.0);
}

// Expects read_trace_csv(file) to throw an InputError naming the file, the line and (when
// not empty) the column.
void expect_csv_error(const std::filesystem::path& file, int line, const std::string& column,
                      const std::string& words) {
  try {
    read_trace_csv(file);
    ADD_FAILURE() << "no error for " << file;
  } catch (const InputError& error) {
    const std::string what = error.what();
    EXPECT_EQ(error.where().file, file.string());
    EXPECT_EQ(error.where().line, line) << what;
    EXPECT_EQ(error.key(), column) << what;
    // A file without lines (empty, unreadable) is named alone.
    const std::string place = line > 0 ? file.string() + ":" + std::to_string(line) + ":"
                                       : file.string() + ": ";
    EXPECT_EQ(what.rfind(place, 0), 0u) << what;
    EXPECT_NE(what.find(words), std::string::npos) << what;
  }
}

TEST(TraceCsv, ErrorsNameFileAndLine) {
  test::TempDir dir;
  expect_csv_error(dir.write("field.csv", "t,x,y\n0,1,2\n0.1,abc,2\n"), 3, "x", "'abc'");
  expect_csv_error(dir.write("partial.csv", "t,x\n0,1.5z\n"), 2, "x", "'1.5z'");
  expect_csv_error(dir.write("blank.csv", "t,x\n0,\n"), 2, "x", "expected a number");
  expect_csv_error(dir.write("overflow.csv", "t,x\n0,1e999\n"), 2, "x", "'1e999'");
  expect_csv_error(dir.write("few.csv", "t,x,y\n0,1,2\n\n0.1,1\n"), 4, "", "expected 3 fields, found 2");
  expect_csv_error(dir.write("many.csv", "t,x\n0,1,2\n"), 2, "", "expected 2 fields, found 3");
  expect_csv_error(dir.write("header.csv", "t,,x\n"), 1, "", "empty column name");
  expect_csv_error(dir.write("empty.csv", ""), 0, "", "no header row");
  expect_csv_error(dir.write("blanks.csv", "\n  \n"), 2, "", "no header row");
  expect_csv_error(dir.path() / "missing.csv", 0, "", "cannot open");
}

}  // namespace
}  // namespace tss::io
