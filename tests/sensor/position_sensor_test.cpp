// The position sensor: noise statistics as configured, quantisation to the encoder
// resolution, and bit-for-bit reproducibility from the seed.

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "sensor/position_sensor.hpp"

namespace tss {
namespace {

using sensor::PositionSensor;
using sensor::SensorSettings;

TEST(Sensor, NoiseHasTheConfiguredMeanAndStandardDeviation) {
  const SensorSettings settings{{1e-3, 5e-4, 0.0}, {0, 0, 0}, 11};
  PositionSensor sensor(settings);
  const Eigen::VectorXd q = (Eigen::VectorXd(3) << 0.5, -1.0, 2.0).finished();
  Eigen::VectorXd measured(3);
  const int n = 200000;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(3), sum_sq = Eigen::VectorXd::Zero(3);
  double cross = 0;
  for (int k = 0; k < n; ++k) {
    sensor.measure(q, measured);
    const Eigen::VectorXd e = measured - q;
    sum += e;
    sum_sq += e.cwiseProduct(e);
    cross += e[0] * e[1];
  }
  for (int i = 0; i < 2; ++i) {
    const double sigma = settings.noise_std[static_cast<std::size_t>(i)];
    const double mean = sum[i] / n;
    const double std_dev = std::sqrt(sum_sq[i] / n - mean * mean);
    // Mean: 5 standard errors. Std: the standard error of a sample std is sigma / sqrt(2n),
    // 0.16 % here; allow 1 %.
    EXPECT_LT(std::abs(mean), 5 * sigma / std::sqrt(n)) << "joint " << i;
    EXPECT_NEAR(std_dev / sigma, 1.0, 0.01) << "joint " << i;
  }
  // Independent joints: correlation coefficient within 5 standard errors (1 / sqrt(n)) of 0.
  const double correlation = cross / n / (settings.noise_std[0] * settings.noise_std[1]);
  EXPECT_LT(std::abs(correlation), 5 / std::sqrt(n));
  // A noise-free joint reads its true position exactly.
  EXPECT_EQ(sum_sq[2], 0.0);
}

TEST(Sensor, SameSeedSameReadingsBitForBitOtherSeedOtherReadings) {
  const SensorSettings a{{1e-3, 2e-3}, {0, 1e-4}, 5};
  SensorSettings b = a;
  b.seed = 6;
  PositionSensor first(a), second(a), other(b);
  const Eigen::VectorXd q = (Eigen::VectorXd(2) << 0.1, 0.2).finished();
  Eigen::VectorXd m1(2), m2(2), m3(2);
  int equal_to_other = 0;
  for (int k = 0; k < 1000; ++k) {
    first.measure(q, m1);
    second.measure(q, m2);
    other.measure(q, m3);
    ASSERT_EQ(std::memcmp(m1.data(), m2.data(), 2 * sizeof(double)), 0) << "sample " << k;
    if (m1[0] == m3[0]) ++equal_to_other;
  }
  EXPECT_EQ(equal_to_other, 0);
}

TEST(Sensor, QuantisationRoundsToTheEncoderResolution) {
  const double step = 1e-3;
  PositionSensor sensor({{0.0, 2e-3}, {step, step}, 1});
  Eigen::VectorXd q(2), measured(2);
  for (int k = 0; k < 1000; ++k) {
    q << 0.0123456 * k, -0.0004 * k;
    sensor.measure(q, measured);
    for (int i = 0; i < 2; ++i) {
      const double counts = measured[i] / step;
      EXPECT_NEAR(counts, std::round(counts), 1e-6);
    }
    EXPECT_LE(std::abs(measured[0] - q[0]), step / 2 + 1e-12);  // no noise: nearest count
  }
}

TEST(Sensor, RejectsNegativeNoise) {
  EXPECT_THROW(PositionSensor({{-1e-3}, {0}, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace tss
