// Faults of the testbench (sensor outliers and dropouts, actuator saturation): documented
// behaviour, never a crash or a non-finite estimate.

#include <cmath>

#include <gtest/gtest.h>

#include "support/scenario_files.hpp"
#include "sensor/position_sensor.hpp"
#include "simulation/manipulator_run.hpp"

namespace tss::simulation {
namespace {

using testing::load_scenario;
using testing::replace;

// A noisy planar2 run with the given sensor faults and outlier gate.
scenario::ManipulatorScenario faulty(const std::string& name, const std::string& faults, double gate) {
  testing::Planar2Options options;
  options.noise_std = 5e-5;
  options.jerk_psd = "[100, 100]";
  std::string text = replace(testing::planar2_yaml(options), "  seed: 7\n", "  seed: 7\n" + faults);
  text = replace(text, "estimator:\n", "estimator:\n  outlier_gate: " + std::to_string(gate) + "\n");
  return load_scenario(name, text);
}

double worst_estimate_error(const io::Trace& trace, long joints) {
  double worst = 0;
  for (std::size_t k = 0; k < trace.row_count(); ++k) {
    for (long i = 1; i <= joints; ++i) {
      const double q = trace.at(k, trace.column_index("q." + std::to_string(i)));
      const double q_est = trace.at(k, trace.column_index("q_est." + std::to_string(i)));
      EXPECT_TRUE(std::isfinite(q_est)) << "row " << k;
      worst = std::max(worst, std::abs(q - q_est));
    }
  }
  return worst;
}

TEST(SensorFaults, FrequenciesMatchTheConfiguration) {
  sensor::SensorSettings settings{{1e-4, 1e-4}, {0, 0}, 3, 0.02, 0.5, 0.1};
  sensor::PositionSensor sensor(settings);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(2);
  Eigen::VectorXd measured(2);
  long outliers = 0, dropouts = 0;
  const long samples = 100000;
  for (long k = 0; k < samples; ++k) {
    sensor.measure(q, measured);
    for (int i = 0; i < 2; ++i) {
      if (std::isnan(measured[i])) {
        ++dropouts;
      } else if (std::abs(measured[i]) > 0.25) {
        ++outliers;
      }
    }
  }
  // Outliers are counted among the readings that did not drop out.
  EXPECT_NEAR(static_cast<double>(dropouts) / (2.0 * samples), 0.1, 0.005);
  EXPECT_NEAR(static_cast<double>(outliers) / (2.0 * samples - static_cast<double>(dropouts)), 0.02, 0.002);
}

TEST(SensorFaults, GatedKalmanRidesOutOutliersAndDropouts) {
  const std::string faults = "  outlier_probability: 0.01\n  outlier_size: 0.05\n  dropout_probability: 0.05\n";
  const auto clean = run_manipulator(faulty("clean", "", 0));
  const auto gated = run_manipulator(faulty("gated", faults, 6));
  const auto ungated = run_manipulator(faulty("ungated", faults, 0));
  const double e_clean = worst_estimate_error(clean.trace, 2);
  const double e_gated = worst_estimate_error(gated.trace, 2);
  const double e_ungated = worst_estimate_error(ungated.trace, 2);
  std::printf("largest |q - q_est|: clean %.3g, faults with gate %.3g, faults without gate %.3g rad\n", e_clean,
              e_gated, e_ungated);
  EXPECT_LT(e_gated, 3 * e_clean + 1e-4);  // outliers of 0.05 rad leave no visible trace
  EXPECT_GT(e_ungated, 5 * e_gated);      // and without the gate they do
}

TEST(ActuatorSaturation, CommandedTorqueStaysInTheActuatorRange) {
  // A time law far too fast for the arm: the IDC saturates; the run goes on.
  testing::Planar2Options options;
  options.travel_time = 0.2;
  const auto s = load_scenario("saturating", testing::planar2_yaml(options));
  const auto run = run_manipulator(s);
  long saturated = 0;
  for (std::size_t k = 0; k < run.trace.row_count(); ++k) {
    for (int i = 0; i < 2; ++i) {
      const double tau = run.trace.at(k, run.trace.column_index("tau." + std::to_string(i + 1)));
      EXPECT_GE(tau, s.model->actuator_ctrlrange[2 * i]);
      EXPECT_LE(tau, s.model->actuator_ctrlrange[2 * i + 1]);
    }
  }
  for (const long n : run.summary.saturated_samples) saturated += n;
  EXPECT_GT(saturated, 0);
  EXPECT_GT(run.summary.violations[0].velocity + run.summary.violations[1].velocity, 0);
}

TEST(SensorFaults, BadFaultKeysAreRejected) {
  const std::string base = testing::planar2_yaml();
  for (const std::string bad : {"  outlier_probability: 1.5\n", "  dropout_probability: -0.1\n", "  outlier_size: -1\n"}) {
    EXPECT_THROW(load_scenario("bad-fault", replace(base, "  seed: 7\n", "  seed: 7\n" + bad)), io::InputError) << bad;
  }
}

}  // namespace
}  // namespace tss::simulation
