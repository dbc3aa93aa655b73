#pragma once
// Tuning of the per-joint Kalman filters (plain data, read from the scenario).

#include <vector>

namespace tss::estimation {

struct KalmanSettings {
  double sample_time = 0.001;                // T [s]
  std::vector<double> jerk_psd;              // per joint: spectral density of the white jerk
                                             // driving the model [rad^2/s^5], > 0
  std::vector<double> measurement_variance;  // per joint: variance of a position sample [rad^2], >= 0
  // A reading whose innovation exceeds this many of its standard deviations is treated as an
  // outlier and not used (0: every reading is used). A missing reading (NaN) is never used.
  double outlier_gate = 0;
  // Whether the prediction uses the controller's commanded acceleration as a known input
  // (joint_kalman_filter.hpp); without it the model is driven by white jerk alone.
  bool commanded_acceleration = true;
};

}  // namespace tss::estimation
