// The per-joint Kalman filter: exact on its own model's trajectories, and far better than
// finite differences of the measured positions on a noisy smooth motion.

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "estimation/joint_state_estimator.hpp"
#include "sensor/position_sensor.hpp"

namespace tss {
namespace {

using estimation::JointKalmanFilter;

// A constant-acceleration motion is what the model describes: without noise the estimates
// converge to the exact velocity and acceleration.
TEST(Kalman, ConvergesOnAParabolaWithoutNoise) {
  const double T = 1e-3;
  JointKalmanFilter filter(T, 1e3, 0);
  const auto q = [](double t) { return 0.2 + 0.5 * t + 0.75 * t * t; };  // dq = 0.5 + 1.5 t, ddq = 1.5
  filter.reset(q(0));
  for (int k = 1; k <= 2000; ++k) filter.update(q(k * T));
  const double t = 2.0;
  EXPECT_NEAR(filter.position(), q(t), 1e-12);
  EXPECT_NEAR(filter.velocity(), 0.5 + 1.5 * t, 1e-9);
  EXPECT_NEAR(filter.acceleration(), 1.5, 1e-6);
}

// Noisy positions (sigma = 1e-4 rad, 1 ms) of q = A sin(w t) for 5 s: RMS errors of the Kalman
// estimates against those of backward differences of the measurements, after a 0.5 s start.
TEST(Kalman, EstimatesFarBetterThanFiniteDifferences) {
  const double T = 1e-3, sigma = 1e-4, A = 0.8, w = 2 * std::numbers::pi * 0.5;
  estimation::KalmanSettings settings{T, {100.0}, {sigma * sigma}};
  estimation::JointStateEstimator estimator(settings);
  sensor::PositionSensor sensor({{sigma}, {0}, 99});
  Eigen::VectorXd q(1), z(1);
  double previous_z = 0, previous_difference = 0;
  double kalman_v = 0, kalman_a = 0, difference_v = 0, difference_a = 0;
  long counted = 0;
  for (int k = 0; k <= 5000; ++k) {
    const double t = k * T;
    q[0] = A * std::sin(w * t);
    sensor.measure(q, z);
    if (k == 0) {
      estimator.reset(z);
    } else {
      estimator.update(z, Eigen::VectorXd::Zero(z.size()));
    }
    const double v = A * w * std::cos(w * t), a = -A * w * w * std::sin(w * t);
    const double difference = (z[0] - previous_z) / T;
    if (t >= 0.5) {
      kalman_v += std::pow(estimator.velocity()[0] - v, 2);
      kalman_a += std::pow(estimator.acceleration()[0] - a, 2);
      difference_v += std::pow(difference - v, 2);
      difference_a += std::pow((difference - previous_difference) / T - a, 2);
      ++counted;
    }
    previous_difference = difference;
    previous_z = z[0];
  }
  const double ratio_v = std::sqrt(kalman_v / difference_v), ratio_a = std::sqrt(kalman_a / difference_a);
  std::printf("RMS error ratio Kalman / finite differences: velocity %.3g, acceleration %.3g\n", ratio_v,
              ratio_a);
  std::printf("Kalman RMS errors: velocity %.3g rad/s, acceleration %.3g rad/s^2\n",
              std::sqrt(kalman_v / static_cast<double>(counted)),
              std::sqrt(kalman_a / static_cast<double>(counted)));
  EXPECT_LT(ratio_v, 0.1);
  EXPECT_LT(ratio_a, 0.005);
}

// The commanded acceleration as a known input: a joint that follows, held over each period, a
// seeded random sequence of commanded accelerations (steps every 20 ms, up to 20 rad/s^2), seen
// by a noisy sensor. With the input the velocity estimate does not lag behind the steps; without
// it (white jerk alone, tuned for the noise) it does. And with neither noise nor model error the
// estimates with the input are the motion itself.
TEST(Kalman, CommandedAccelerationRemovesTheLag) {
  const double T = 1e-3, sigma = 5e-5;
  const auto run = [&](bool with_input, double noise) {
    estimation::KalmanSettings settings{T, {50.0}, {noise * noise + 1e-14}};
    settings.commanded_acceleration = with_input;
    estimation::JointStateEstimator estimator(settings);
    sensor::PositionSensor sensor({{noise}, {0}, 7});
    std::mt19937_64 random(11);
    std::uniform_real_distribution<double> draw(-20, 20);
    Eigen::VectorXd q(1), z(1), command = Eigen::VectorXd::Zero(1);
    double v = 0, worst = 0;
    q[0] = 0.3;
    estimator.reset(q);
    for (int k = 1; k <= 4000; ++k) {
      // Over the period before sample k the arm follows the command of sample k - 1.
      q[0] += v * T + command[0] * T * T / 2;
      v += command[0] * T;
      sensor.measure(q, z);
      estimator.update(z, command);
      worst = std::max(worst, std::abs(estimator.velocity()[0] - v));
      if (k % 20 == 0) command[0] = draw(random);
    }
    return worst;
  };
  const double with = run(true, sigma), without = run(false, sigma), exact = run(true, 0);
  std::printf("largest velocity error: %.3g rad/s with the commanded acceleration, %.3g without; "
              "%.3g without noise\n", with, without, exact);
  EXPECT_LT(with, 0.2 * without);
  EXPECT_LT(exact, 1e-9);
}

TEST(Kalman, EstimatorKeepsOneFilterPerJoint) {
  estimation::KalmanSettings settings{1e-3, {10.0, 1e4}, {0, 0}};
  estimation::JointStateEstimator estimator(settings);
  Eigen::VectorXd z(2);
  z << 1.0, -2.0;
  estimator.reset(z);
  for (int k = 1; k <= 10; ++k) {
    z << 1.0 + 0.001 * k, -2.0;
    estimator.update(z, Eigen::VectorXd::Zero(z.size()));
  }
  EXPECT_GT(estimator.velocity()[0], 0);
  EXPECT_EQ(estimator.velocity()[1], 0);
  EXPECT_THROW(estimation::JointStateEstimator({1e-3, {1.0}, {0, 0}}), std::invalid_argument);
  EXPECT_THROW(JointKalmanFilter(1e-3, 0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace tss
