// scaling::FeedbackResponse against the closed loop's response it models
// (docs/tss.md#friction-through-the-feedback).
#include "scaling/feedback_response.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

namespace {

using tss::scaling::FeedbackGains;
using tss::scaling::FeedbackResponse;

FeedbackGains gains(double kp, double kd) {
  FeedbackGains g;
  g.kp = Eigen::VectorXd::Constant(1, kp);
  g.kd = Eigen::VectorXd::Constant(1, kd);
  return g;
}

// Critically damped (K_P = w^2, K_D = 2 w): a friction step F reaches the torque as
// F (1 - e^{-w t} + w t e^{-w t}), at the rate F e^{-w t} (2 w - w^2 t); 13.5 % overshoot at t = 2 / w.
TEST(FeedbackResponse, StepResponseIsTheClosedLoopsCriticallyDamped) {
  const double w = 30, T = 0.001, F = -52;
  FeedbackResponse loop(gains(w * w, 2 * w), T, 0);
  const Eigen::VectorXd held = Eigen::VectorXd::Constant(1, F);
  double peak = 0;
  for (int k = 1; k <= 300; ++k) {
    const FeedbackResponse::Share ahead = loop.next(0, F, F);
    loop.step(held);
    const FeedbackResponse::Share now = loop.now(0, F);
    EXPECT_EQ(ahead.torque, now.torque);
    EXPECT_EQ(ahead.rate, now.rate);
    const double t = k * T, e = std::exp(-w * t);
    EXPECT_NEAR(now.torque, F * (1 - e + w * t * e), 1e-12 * std::abs(F)) << "t = " << t;
    EXPECT_NEAR(now.rate, F * e * (2 * w - w * w * t), 1e-10 * std::abs(F) * w) << "t = " << t;
    peak = std::min(peak, now.torque);
  }
  EXPECT_NEAR(peak / F, 1 + std::exp(-2.0), 1e-4);
}

// Underdamped, with a friction that flips every 40 ms: against the same ODE integrated by RK4 at
// a step of 1 µs, friction held over each period.
TEST(FeedbackResponse, MatchesTheIntegratedLoopUnderdamped) {
  const double kp = 400, kd = 10, T = 0.002, f = 26;
  FeedbackResponse loop(gains(kp, kd), T, 0);
  double p = 0, dp = 0;
  for (int k = 0; k < 200; ++k) {
    const double F = (k / 20) % 2 == 0 ? f : -f;
    const int substeps = 2000;
    const double h = T / substeps;
    const auto acc = [&](double x, double v) { return F - kd * v - kp * x; };
    for (int s = 0; s < substeps; ++s) {
      const double k1x = dp, k1v = acc(p, dp);
      const double k2x = dp + h / 2 * k1v, k2v = acc(p + h / 2 * k1x, dp + h / 2 * k1v);
      const double k3x = dp + h / 2 * k2v, k3v = acc(p + h / 2 * k2x, dp + h / 2 * k2v);
      const double k4x = dp + h * k3v, k4v = acc(p + h * k3x, dp + h * k3v);
      p += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
      dp += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
    loop.step(Eigen::VectorXd::Constant(1, F));
    ASSERT_NEAR(loop.now(0, F).torque, kp * p + kd * dp, 1e-9 * f) << "period " << k;
  }
}

// The lowest and highest share over the horizon are those of the periods it spans, friction held:
// against a second copy stepped on, at every period of a flip and its overshoot.
TEST(FeedbackResponse, HorizonHoldsTheLowestAndHighestAhead) {
  const int horizon = 20;
  FeedbackResponse loop(gains(900, 60), 0.001, horizon);
  const Eigen::VectorXd plus = Eigen::VectorXd::Constant(1, 26.0), minus = -plus;
  for (int k = 0; k < 500; ++k) loop.step(plus);
  for (int k = 0; k < 100; ++k) {
    const FeedbackResponse::Share share = loop.now(0, minus[0], horizon);
    FeedbackResponse ahead = loop;
    double low = share.torque, high = share.torque;
    for (int j = 0; j < horizon; ++j) {
      ahead.step(minus);
      low = std::min(low, ahead.now(0, minus[0]).torque);
      high = std::max(high, ahead.now(0, minus[0]).torque);
    }
    ASSERT_NEAR(share.low, low, 1e-12 * 26) << "period " << k;
    ASSERT_NEAR(share.high, high, 1e-12 * 26) << "period " << k;
    const FeedbackResponse::Share next = loop.next(0, minus[0], minus[0]);
    loop.step(minus);
    ASSERT_EQ(next.torque, loop.now(0, minus[0]).torque);
    ASSERT_EQ(loop.now(0, minus[0], 0).low, loop.now(0, minus[0]).torque);
  }
  EXPECT_LT(loop.now(0, minus[0], horizon).low, -26 * 1.13);  // the overshoot was looked ahead to
}

// The plant's lag (docs/tss.md#the-plants-lag): a unit mass driven by the IDC, its command held
// over each period (exact, constant acceleration), behind a desired motion whose jerk switches
// between -U, 0 and +U at random (seeded) as the filter's does. Its feedback K_P e + K_D e' at
// every sample against the response to a force of half the change of the desired acceleration
// over each period; left out, the whole feedback would be missed.
TEST(FeedbackResponse, PredictsTheFeedbackOnThePlantsLag) {
  const double kp = 900, kd = 60, T = 0.001, U = 5000;
  FeedbackResponse loop(gains(kp, kd), T, 0);
  std::mt19937 random(7);
  std::uniform_int_distribution<int> level(-1, 1), hold(1, 8);
  double qd = 0, dqd = 0, ddqd = 0, q = 0, dq = 0, jerk = 0, largest = 0, worst = 0;
  for (int k = 0, left = 0; k < 5000; ++k) {
    if (left-- == 0) {
      jerk = U * level(random);
      left = hold(random);
    }
    const double feedback = kp * (qd - q) + kd * (dqd - dq);
    largest = std::max(largest, std::abs(feedback));
    worst = std::max(worst, std::abs(feedback - loop.now(0, 0.0).torque));
    const double command = ddqd + feedback;
    q += T * (dq + T * command / 2);
    dq += T * command;
    qd += T * (dqd + T * (ddqd / 2 + T * jerk / 6));
    dqd += T * (ddqd + T * jerk / 2);
    ddqd += T * jerk;
    loop.step(Eigen::VectorXd::Constant(1, jerk * T / 2));
  }
  std::printf("lag feedback: largest %.4g, largest miss of its model %.4g (%.2f %%)\n", largest, worst,
              100 * worst / largest);
  EXPECT_GT(largest, 0.5 * U * T / 2);
  EXPECT_LT(worst, 0.05 * largest);
}

TEST(FeedbackResponse, SettlesOnTheFrictionAndStartsAtRest) {
  FeedbackResponse loop(gains(900, 60), 0.001, 0);
  EXPECT_EQ(loop.now(0, 10.0).torque, 0.0);
  EXPECT_EQ(loop.now(0, 10.0).rate, 60 * 10.0);  // K_D F: the feedback's first response
  for (int k = 0; k < 2000; ++k) loop.step(Eigen::VectorXd::Constant(1, 10.0));
  EXPECT_NEAR(loop.now(0, 10.0).torque, 10.0, 1e-12);
  EXPECT_NEAR(loop.now(0, 10.0).rate, 0.0, 1e-9);
}

TEST(FeedbackResponse, RejectsBadGainsAndSampleTime) {
  EXPECT_FALSE(FeedbackResponse().active());
  EXPECT_THROW(FeedbackResponse(gains(-1, 60), 0.001, 0), std::invalid_argument);
  EXPECT_THROW(FeedbackResponse(gains(900, std::nan("")), 0.001, 0), std::invalid_argument);
  EXPECT_THROW(FeedbackResponse(gains(900, 60), 0.0, 0), std::invalid_argument);
  FeedbackGains uneven = gains(900, 60);
  uneven.kd.resize(2);
  EXPECT_THROW(FeedbackResponse(uneven, 0.001, 0), std::invalid_argument);
}

}  // namespace
