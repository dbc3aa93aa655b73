// The scenario key `disturbance` (docs/contracts.md#kind-manipulator): torque steps and
// band-limited noise applied to the plant, unknown to the controller; and its reading errors.

#include <cmath>
#include <numbers>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "mujoco_model/mujoco_ptr.hpp"
#include "io/input_error.hpp"
#include "support/scenario_files.hpp"
#include "simulation/manipulator_run.hpp"
#include "simulation/torque_disturbance.hpp"

namespace tss {
namespace {

using testing::error_of;
using testing::load_scenario;
using testing::planar2_yaml;
using testing::replace;

TEST(TorqueDisturbance, StepsAddUpFromTheirTime) {
  scenario::DisturbanceSettings settings;
  settings.steps = {{0.5, 1, 2.0}, {0.7, 1, -0.5}, {0.6, 0, 1.0}};
  simulation::TorqueDisturbance d(settings, 2, 0.1);
  Eigen::VectorXd out(2);
  const double expected[][2] = {{0, 0}, {0, 2.0}, {1.0, 2.0}, {1.0, 1.5}, {1.0, 1.5}};
  for (long k = 0; k < 5; ++k) {
    d.sample(k, 0.4 + 0.1 * static_cast<double>(k), out);
    EXPECT_EQ(out[0], expected[k][0]) << k;
    EXPECT_EQ(out[1], expected[k][1]) << k;
  }
}

// The noise has the stated std at every sample and the lag-one correlation of a first-order
// low-pass of the stated bandwidth sampled at T: exp(-2 pi B T).
TEST(TorqueDisturbance, NoiseHasItsStdAndBandwidth) {
  scenario::DisturbanceSettings settings;
  settings.noise = scenario::TorqueNoise{11, {2.0, 0.0}, 20.0};
  const double T = 0.001;
  simulation::TorqueDisturbance d(settings, 2, T);
  Eigen::VectorXd out(2);
  const long n = 400'000;
  double sum = 0, sum_sq = 0, lag = 0, previous = 0;
  for (long k = 0; k < n; ++k) {
    d.sample(k, static_cast<double>(k) * T, out);
    EXPECT_EQ(out[1], 0.0);
    sum += out[0];
    sum_sq += out[0] * out[0];
    if (k > 0) lag += out[0] * previous;
    previous = out[0];
  }
  const double variance = sum_sq / n - (sum / n) * (sum / n);
  EXPECT_NEAR(std::sqrt(variance), 2.0, 0.05);
  EXPECT_NEAR(lag / (n - 1) / variance, std::exp(-2 * std::numbers::pi * 20.0 * T), 0.005);
  // The same seed gives the same noise bit for bit.
  simulation::TorqueDisturbance again(settings, 2, T), first(settings, 2, T);
  Eigen::VectorXd a(2), b(2);
  for (long k = 0; k < 100; ++k) {
    again.sample(k, static_cast<double>(k) * T, a);
    first.sample(k, static_cast<double>(k) * T, b);
    ASSERT_EQ(a[0], b[0]);
  }
}

// A step on the plant changes the true motion from the step on, not before, and not what the
// controller asks (no scaling: q_d is the time law's); the controller does not know it.
TEST(TorqueDisturbance, ActsOnThePlantOnlyFromItsTime) {
  const std::string plain = planar2_yaml();
  const std::string disturbed =
      replace(plain, "scaling: false", "disturbance:\n  steps:\n    - {t: 1.0, joint: 2, torque: 3}\nscaling: false");
  const auto a = simulation::run_manipulator(load_scenario("undisturbed", plain));
  const auto b = simulation::run_manipulator(load_scenario("disturbed", disturbed));
  const std::size_t q2 = a.trace.column_index("q.2"), q_des2 = a.trace.column_index("q_des.2");
  double largest = 0;
  for (std::size_t r = 0; r < a.trace.row_count(); ++r) {
    const double t = a.trace.at(r, 0);
    EXPECT_EQ(a.trace.at(r, q_des2), b.trace.at(r, q_des2)) << t;
    const double difference = std::abs(a.trace.at(r, q2) - b.trace.at(r, q2));
    if (t <= 1.0) {
      ASSERT_EQ(difference, 0.0) << t;
    } else {
      largest = std::max(largest, difference);
    }
  }
  EXPECT_GT(largest, 1e-3);
  // At rest after the motion, the IDC with an exact model leaves q - q_d = M(q)^-1 tau_d / K_P
  // (docs/manipulator.md#inverse-dynamics-controller), K_P = 400 on both joints.
  const auto scenario = load_scenario("disturbed", disturbed);
  const std::size_t last = a.trace.row_count() - 1;
  const std::size_t q1 = a.trace.column_index("q.1");
  mujoco_model::DataPtr data = mujoco_model::make_data(*scenario.model);
  data->qpos[0] = b.trace.at(last, q1);
  data->qpos[1] = b.trace.at(last, q2);
  mj_forward(scenario.model.get(), data.get());
  double m[4];
  mj_fullM(scenario.model.get(), m, data->qM);
  const Eigen::Matrix2d mass = Eigen::Map<const Eigen::Matrix<double, 2, 2, Eigen::RowMajor>>(m);
  const Eigen::Vector2d expected = mass.inverse() * Eigen::Vector2d(0, 3) / 400;
  const Eigen::Vector2d found(b.trace.at(last, q1) - a.trace.at(last, q1), b.trace.at(last, q2) - a.trace.at(last, q2));
  EXPECT_NEAR(found[0], expected[0], 0.02 * expected.norm()) << found.transpose() << " vs " << expected.transpose();
  EXPECT_NEAR(found[1], expected[1], 0.02 * expected.norm()) << found.transpose() << " vs " << expected.transpose();
}


void expect_error(const std::string& block, const std::string& key, int line, const std::string& words) {
  const std::string text = replace(planar2_yaml(), "scaling: false", block + "\nscaling: false");
  testing::expect_error(key, text, key, line, words);
}

TEST(TorqueDisturbance, ReadingErrorsNameLineAndKey) {
  expect_error("disturbance:\n  steps:\n    - {t: 0.5, joint: 3, torque: 1}", "disturbance.steps[0].joint", 33,
               "expected a joint number in [1, 2], found 3");
  expect_error("disturbance:\n  steps:\n    - {t: -1, joint: 1, torque: 1}", "disturbance.steps[0].t", 33, ">= 0");
  expect_error("disturbance:\n  steps:\n    - {t: 1, joint: 1, torque: .inf}", "disturbance.steps[0].torque", 33,
               "finite");
  expect_error("disturbance:\n  steps:\n    - {t: 1, joint: 1, torque: 1, colour: 2}", "disturbance.steps[0].colour",
               33, "unknown key");
  expect_error("disturbance:\n  noise: {seed: 1, std: [1, -1], bandwidth: 10}", "disturbance.noise.std", 32, "negative");
  expect_error("disturbance:\n  noise: {seed: 1, std: [1], bandwidth: 10}", "disturbance.noise.std", 32,
               "the model has 2 actuated joints, found 1");
  expect_error("disturbance:\n  noise: {seed: 1, std: [1, 1], bandwidth: 0}", "disturbance.noise.bandwidth", 32,
               "positive");
  expect_error("disturbance:\n  noise: {seed: 1, std: [1, 1]}", "disturbance.noise", 32,
               "missing required key 'disturbance.noise.bandwidth'");
  expect_error("disturbance: {}", "disturbance", 31, "expected 'steps' and/or 'noise'");
  expect_error("disturbance: 3", "disturbance", 31, "mapping");
}

TEST(TorqueDisturbance, ReadsBothParts) {
  const std::string text = replace(planar2_yaml(), "scaling: false",
                                   "disturbance:\n  steps: [{t: 0.2, joint: 2, torque: -1.5}]\n"
                                   "  noise: {seed: 9, std: [0.1, 0.2], bandwidth: 15}\nscaling: false");
  const auto s = load_scenario("both", text);
  ASSERT_EQ(s.disturbance.steps.size(), 1u);
  EXPECT_EQ(s.disturbance.steps[0].joint, 1);
  EXPECT_EQ(s.disturbance.steps[0].torque, -1.5);
  ASSERT_TRUE(s.disturbance.noise.has_value());
  EXPECT_EQ(s.disturbance.noise->seed, 9u);
  EXPECT_EQ(s.disturbance.noise->std[1], 0.2);
  EXPECT_EQ(s.disturbance.noise->bandwidth, 15.0);
  EXPECT_TRUE(load_scenario("none", planar2_yaml()).disturbance.empty());
}

}  // namespace
}  // namespace tss
