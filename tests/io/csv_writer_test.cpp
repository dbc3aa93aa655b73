// trace.csv's number text (shortest round trip, std::to_chars) and the streaming writer: every
// double reads back (strtod) with the same bits; the writer's file reads back as the rows given;
// the envelope sink keeps the peaks within its row budget.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/csv_writer.hpp"
#include "support/temp_dir.hpp"
#include "io/trace.hpp"
#include "io/trace_sink.hpp"

namespace tss::io {
namespace {

std::uint64_t bits(double value) {
  std::uint64_t out;
  std::memcpy(&out, &value, sizeof out);
  return out;
}

double from_bits(std::uint64_t value) {
  double out;
  std::memcpy(&out, &value, sizeof out);
  return out;
}

std::string text(double value, int digits = 0) {
  char buffer[kMaxNumberChars];
  return {buffer, format_csv_number(buffer, value, digits)};
}

// Formats, parses back with strtod (as read_trace_csv does) and compares the bits.
void expect_round_trip(double value) {
  const std::string written = text(value);
  ASSERT_LT(written.size(), kMaxNumberChars);
  char* end = nullptr;
  const double back = std::strtod(written.c_str(), &end);
  EXPECT_EQ(*end, '\0') << written;
  EXPECT_EQ(bits(back), bits(value)) << written;
}

TEST(CsvNumber, RandomBitPatternsRoundTripBitForBit) {
  std::mt19937_64 random(20240601);
  int tested = 0;
  while (tested < 200000) {
    const double value = from_bits(random());
    if (std::isnan(value)) continue;  // NaN payloads are not text; see NanStaysNan
    expect_round_trip(value);
    ++tested;
  }
}

TEST(CsvNumber, RandomValuesOfEveryMagnitudeRoundTrip) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-1074, 1023);
  for (int i = 0; i < 100000; ++i) expect_round_trip(std::ldexp(mantissa(random), exponent(random)));
}

TEST(CsvNumber, SpecialValuesRoundTrip) {
  using limits = std::numeric_limits<double>;
  for (const double value :
       {0.0, -0.0, limits::infinity(), -limits::infinity(), limits::denorm_min(), -limits::denorm_min(),
        limits::min(), -limits::min(), limits::min() / 3, limits::max(), -limits::max(), limits::epsilon(),
        1e308, -1e308, 1e-308, 1e-320, 4.9406564584124654e-324, 2.2250738585072009e-308, 0.1, 0.2, 0.3, 1.0 / 3,
        2.0 / 3, 1e23, 9007199254740993.0, 9007199254740992.0, 123456789012345678.0, 1e-5, 5e-324, 1e21, 1e22,
        0.001, 18.0, -3.0, 1.7976931348623157e308, std::nextafter(1.0, 2.0), std::nextafter(1.0, 0.0)}) {
    expect_round_trip(value);
  }
  EXPECT_EQ(text(0.0), "0");
  EXPECT_EQ(text(-0.0), "-0");
  EXPECT_EQ(text(limits::infinity()), "inf");
  EXPECT_EQ(text(-limits::infinity()), "-inf");
  EXPECT_EQ(text(0.1), "0.1");
  EXPECT_EQ(text(0.1, 17), "0.10000000000000001");  // the old %.17g, still available
}

TEST(CsvNumber, NanStaysNan) {
  const std::string written = text(std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(std::isnan(std::strtod(written.c_str(), nullptr))) << written;
}

// Shortest text never has more digits than %.17g and reads back to the same double %.17g does.
TEST(CsvNumber, ShortestIsNoLongerThanSeventeenDigits) {
  std::mt19937_64 random(3);
  std::normal_distribution<double> normal(0.0, 100.0);
  for (int i = 0; i < 100000; ++i) {
    const double value = normal(random);
    const std::string shortest = text(value), printf17 = text(value, 17);
    EXPECT_LE(shortest.size(), printf17.size()) << value;
    EXPECT_EQ(std::strtod(shortest.c_str(), nullptr), std::strtod(printf17.c_str(), nullptr));
  }
}

TEST(CsvTraceWriter, StreamedFileReadsBackBitForBit) {
  const test::TempDir dir;
  const std::vector<std::string> columns{"t", "a", "b"};
  std::mt19937_64 random(11);
  std::vector<std::vector<double>> rows;
  {
    CsvTraceWriter writer(dir.path() / "trace.csv");
    writer.begin(columns, 50000);
    for (int k = 0; k < 50000; ++k) {
      double b = from_bits(random());
      if (std::isnan(b)) b = -0.0;
      rows.push_back({k * 0.001, std::ldexp(1.0, -1074 + k % 2100), b});
      writer.add_row(rows.back());
    }
    writer.end();
  }
  const Trace back = read_trace_csv(dir.path() / "trace.csv");
  ASSERT_EQ(back.columns(), columns);
  ASSERT_EQ(back.row_count(), rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    for (std::size_t c = 0; c < columns.size(); ++c) ASSERT_EQ(bits(back.at(k, c)), bits(rows[k][c])) << k << "," << c;
  }
}

TEST(CsvTraceWriter, InjectedWriteFailureIsAFullDisk) {
  const test::TempDir dir;
  ::setenv("TSS_TEST_FAIL_WRITE_AFTER", "100", 1);
  CsvTraceWriter writer(dir.path() / "trace.csv");
  ::unsetenv("TSS_TEST_FAIL_WRITE_AFTER");
  writer.begin({"t"}, 1000);
  const std::vector<double> row{0.123456789};
  for (int k = 0; k < 1000; ++k) writer.add_row(row);
  try {
    writer.end();
    FAIL() << "the write did not fail";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("No space left on device"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("trace.csv"), std::string::npos) << error.what();
  }
}

TEST(EnvelopeTraceSink, ShortTraceIsKeptWhole) {
  EnvelopeTraceSink sink(100);
  sink.begin({"t", "x"}, 100);
  for (int k = 0; k < 100; ++k) sink.add_row(std::vector<double>{double(k), double(k * k)});
  sink.end();
  EXPECT_FALSE(sink.decimated());
  EXPECT_EQ(sink.trace().row_count(), 100u);
}

TEST(EnvelopeTraceSink, LongTraceKeepsEveryPeakWithinItsRowBudget) {
  EnvelopeTraceSink sink(1000);
  const std::size_t rows = 1'000'001;
  sink.begin({"t", "x", "n"}, rows);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < rows; ++k) {
    const double x = k == 123457 ? 50.0 : k == 765431 ? -40.0 : std::sin(double(k) * 1e-3);
    sink.add_row(std::vector<double>{double(k), x, k % 2 ? nan : 1.0});
  }
  sink.end();
  EXPECT_TRUE(sink.decimated());
  const Trace& t = sink.trace();
  EXPECT_LE(t.row_count(), 1000u);
  EXPECT_EQ(t.at(0, 0), 0.0);
  EXPECT_EQ(t.at(t.row_count() - 1, 0), double(rows - 1));
  double top = -1e9, bottom = 1e9;
  for (std::size_t k = 0; k < t.row_count(); ++k) {
    if (k > 0) {
      EXPECT_LE(t.at(k - 1, 0), t.at(k, 0));
    }
    top = std::max(top, t.at(k, 1));
    bottom = std::min(bottom, t.at(k, 1));
    EXPECT_EQ(t.at(k, 2), 1.0);  // NaN ignored within a bucket
  }
  EXPECT_EQ(top, 50.0);
  EXPECT_EQ(bottom, -40.0);
}

}  // namespace
}  // namespace tss::io
