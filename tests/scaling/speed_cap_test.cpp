#include "scaling/speed_cap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace tss::scaling {
namespace {

TEST(SpeedCap, QuadraticClosedForm) {
  EXPECT_DOUBLE_EQ(speed_limit_quadratic(2, 0, 8, 10), 2);
  EXPECT_DOUBLE_EQ(speed_limit_quadratic(2, 0, 8, 1.5), 1.5);
  EXPECT_DOUBLE_EQ(speed_limit_quadratic(0, 0, 8, 10), 10);
  EXPECT_DOUBLE_EQ(speed_limit_quadratic(-1, 0, 8, 10), 10);
  EXPECT_DOUBLE_EQ(speed_limit_quadratic(3, 0, 0, 10), 0);
}

TEST(SpeedCap, QuadraticWithALinearTerm) {
  // v^2 + 2 v <= 8: root 2.
  EXPECT_DOUBLE_EQ(speed_limit_quadratic(1, 2, 8, 10), 2);
  // 2 v <= 8 alone: 4.
  EXPECT_DOUBLE_EQ(speed_limit_quadratic(0, 2, 8, 10), 4);
  // -v^2 + 4 v <= 3: p rises through 1 first.
  EXPECT_DOUBLE_EQ(speed_limit_quadratic(-1, 4, 3, 10), 1);
  // -v^2 + 4 v <= 5: the maximum 4 is below the budget.
  EXPECT_DOUBLE_EQ(speed_limit_quadratic(-1, 4, 5, 10), 10);
  // v^2 - 4 v <= 5: p first falls, then rises through 5.
  EXPECT_DOUBLE_EQ(speed_limit_quadratic(1, -4, 5, 10), 5);
  EXPECT_DOUBLE_EQ(speed_limit_quadratic(-1, -1, 5, 10), 10);
  EXPECT_DOUBLE_EQ(speed_limit_quadratic(1, 2, 0, 10), 0);
}

TEST(SpeedCap, CubicKnownRoots) {
  EXPECT_NEAR(speed_limit_cubic(1, 0, 0, 8, 10), 2, 1e-11);
  EXPECT_NEAR(speed_limit_cubic(0, 0, 4, 8, 10), 2, 1e-11);  // linear
  EXPECT_DOUBLE_EQ(speed_limit_cubic(1, 0, 0, 8, 1.5), 1.5);
  // -v^3 + 3v <= 1: p rises to a maximum at v = 1, so the first crossing is the smallest
  // positive root of v^3 - 3v + 1 = 0, 2 cos(4 pi / 9).
  EXPECT_NEAR(speed_limit_cubic(-1, 0, 3, 1, 10), 2 * std::cos(4 * std::numbers::pi / 9), 1e-11);
  // v^3 - 3v <= 1: p first falls, then rises through 2 cos(pi / 9).
  EXPECT_NEAR(speed_limit_cubic(1, 0, -3, 1, 10), 2 * std::cos(std::numbers::pi / 9), 1e-11);
  // -v^3 - v <= 1 holds for every v >= 0.
  EXPECT_DOUBLE_EQ(speed_limit_cubic(-1, 0, -1, 1, 10), 10);
  // -v^3 + 3v <= 2.5: the maximum 2 is below the budget.
  EXPECT_DOUBLE_EQ(speed_limit_cubic(-1, 0, 3, 2.5, 10), 10);
  // v^3 - 6 v^2 + 11 v <= 6: roots 1, 2, 3; p crosses at 1 first.
  EXPECT_NEAR(speed_limit_cubic(1, -6, 11, 6, 10), 1, 1e-11);
  // v^2 + v <= 6 as a cubic without the cubic term: root 2.
  EXPECT_NEAR(speed_limit_cubic(0, 1, 1, 6, 10), 2, 1e-11);
}

// Random coefficients: the condition holds on all of [0, v], and v is a root unless it is
// the ceiling (the polynomials with each coefficient 0 as well: the branches without a term).
TEST(SpeedCap, CubicIsTheFirstCrossing) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> coef(-5, 5), positive(0, 5);
  int interior = 0;
  for (int k = 0; k < 4000; ++k) {
    const double alpha = k % 4 == 1 ? 0 : coef(rng), gamma = k % 4 == 2 || k < 2000 ? 0 : coef(rng);
    const double beta = k % 4 == 3 ? 0 : coef(rng), budget = positive(rng), ceiling = positive(rng);
    const double v = speed_limit_cubic(alpha, gamma, beta, budget, ceiling);
    ASSERT_GE(v, 0);
    ASSERT_LE(v, ceiling);
    const auto p = [&](double x) { return ((alpha * x + gamma) * x + beta) * x - budget; };
    const double scale = std::abs(alpha) * ceiling * ceiling * ceiling + std::abs(gamma) * ceiling * ceiling +
                         std::abs(beta) * ceiling + budget;
    for (int j = 0; j <= 200; ++j) ASSERT_LE(p(v * j / 200), 1e-12 * scale) << alpha << " " << gamma << " " << beta;
    if (v < ceiling) {
      ++interior;
      EXPECT_NEAR(p(v), 0, 1e-10 * scale);
      EXPECT_GT(p(std::min(ceiling, v * (1 + 1e-6) + 1e-9)), 0);
    }
  }
  EXPECT_GT(interior, 400);
}

// The same for the quadratic, in closed form.
TEST(SpeedCap, QuadraticIsTheFirstCrossing) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> coef(-5, 5), positive(0, 5);
  int interior = 0;
  for (int k = 0; k < 4000; ++k) {
    const double c2 = k % 3 == 1 ? 0 : coef(rng), c1 = k % 3 == 2 ? 0 : coef(rng);
    const double budget = positive(rng), ceiling = positive(rng);
    const double v = speed_limit_quadratic(c2, c1, budget, ceiling);
    ASSERT_GE(v, 0);
    ASSERT_LE(v, ceiling);
    const auto p = [&](double x) { return (c2 * x + c1) * x - budget; };
    const double scale = std::abs(c2) * ceiling * ceiling + std::abs(c1) * ceiling + budget;
    for (int j = 0; j <= 200; ++j) ASSERT_LE(p(v * j / 200), 1e-12 * scale) << c2 << " " << c1;
    if (v < ceiling) {
      ++interior;
      EXPECT_NEAR(p(v), 0, 1e-12 * scale);
      EXPECT_GT(p(std::min(ceiling, v * (1 + 1e-6) + 1e-9)), 0);
    }
  }
  EXPECT_GT(interior, 400);
}

}  // namespace
}  // namespace tss::scaling
