// Schedule<T>: which row is in force at t (lib/schedule/schedule.hpp).
#include "schedule/schedule.hpp"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace tss::schedule {
namespace {

Schedule<std::string> three_rows() {
  Schedule<std::string> s;
  s.add(0.0, "a");
  s.add(0.5, "b");
  s.add(2.0, "c");
  return s;
}

TEST(Schedule, ARowIsInForceFromExactlyItsTimeToTheNextRow) {
  const Schedule<std::string> s = three_rows();
  EXPECT_EQ(s.at(0.0), "a");
  EXPECT_EQ(s.at(0.25), "a");
  EXPECT_EQ(s.at(0.5), "b");
  EXPECT_EQ(s.at(1.999), "b");
  EXPECT_EQ(s.at(2.0), "c");
  EXPECT_EQ(s.row_at(0.7).t, 0.5);
}

TEST(Schedule, BeforeTheFirstRowTheFirstAfterTheLastTheLast) {
  Schedule<std::string> s;
  s.add(1.0, "first");
  s.add(3.0, "last");
  EXPECT_EQ(s.at(-5.0), "first");
  EXPECT_EQ(s.at(0.999), "first");
  EXPECT_EQ(s.at(3.0), "last");
  EXPECT_EQ(s.at(1e9), "last");
}

TEST(Schedule, ATimeARoundingBelowARowFindsThatRow) {
  Schedule<std::string> s;
  s.add(0.0, "a");
  s.add(0.1, "b");
  const double t = 1.0 - 0.9;  // 0.09999999999999998
  ASSERT_LT(t, 0.1);
  EXPECT_EQ(s.at(t), "b");
  EXPECT_EQ(s.at(0.1 - 1e-9), "a");  // not a rounding: still the row before
}

TEST(Schedule, RowTimesMustIncreaseStrictly) {
  Schedule<int> s;
  EXPECT_TRUE(s.empty());
  s.add(1.0, 1);
  EXPECT_THROW(s.add(1.0, 2), std::invalid_argument);
  EXPECT_THROW(s.add(0.5, 2), std::invalid_argument);
  s.add(1.5, 3);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.rows().back().value, 3);
}

}  // namespace
}  // namespace tss::schedule
