// The uniform slow-down of a time law: values are the base law's at t / k, and each derivative
// agrees with a central difference of the one below it.

#include <cmath>
#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>

#include "path/scaled_time_law.hpp"

namespace tss::path {
namespace {

TEST(ScaledTimeLaw, ValuesAreTheBaseLawStretchedAboutZero) {
  const auto base = std::make_shared<QuinticRestToRest>(2.0, 0.8, 0.1);
  const ScaledTimeLaw slow(base, 2.5);
  EXPECT_DOUBLE_EQ(slow.end_time(), 2.5 * base->end_time());
  for (double t = 0; t < 3; t += 0.0137) {
    EXPECT_DOUBLE_EQ(slow.sample(t).u, base->sample(t / 2.5).u) << t;
  }
  EXPECT_EQ(slow.sample(0.25).u, 0.0);  // the start at 0.1 s is delayed to 0.25 s
  EXPECT_DOUBLE_EQ(slow.sample(slow.end_time()).u, 2.0);
  EXPECT_EQ(slow.sample(slow.end_time()).du, 0.0);
}

TEST(ScaledTimeLaw, DerivativesMatchFiniteDifferences) {
  for (const double k : {0.5, 1.0, 1.7, 4.0}) {
    const ScaledTimeLaw law(std::make_shared<SmoothConstantSpeed>(3.0, 2.0, 0.4, 0.2), k);
    const double h = 1e-6 * k;
    // Interior points off the ramp junctions, where the third derivative jumps.
    for (const double x : {0.05, 0.13, 0.31, 0.47, 0.66, 0.83, 0.97}) {
      const double t = x * law.end_time();
      const ParameterState at = law.sample(t), plus = law.sample(t + h), minus = law.sample(t - h);
      EXPECT_NEAR((plus.u - minus.u) / (2 * h), at.du, 1e-6 * (1 + std::abs(at.du))) << k << " " << t;
      EXPECT_NEAR((plus.du - minus.du) / (2 * h), at.ddu, 1e-5 * (1 + std::abs(at.ddu))) << k << " " << t;
      EXPECT_NEAR((plus.ddu - minus.ddu) / (2 * h), at.dddu, 1e-4 * (1 + std::abs(at.dddu))) << k << " " << t;
    }
  }
}

TEST(ScaledTimeLaw, RejectsBadArguments) {
  const auto base = std::make_shared<QuinticRestToRest>(1.0, 1.0);
  EXPECT_THROW(ScaledTimeLaw(nullptr, 2), std::invalid_argument);
  EXPECT_THROW(ScaledTimeLaw(base, 0), std::invalid_argument);
  EXPECT_THROW(ScaledTimeLaw(base, -1), std::invalid_argument);
  EXPECT_THROW(ScaledTimeLaw(base, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace tss::path
