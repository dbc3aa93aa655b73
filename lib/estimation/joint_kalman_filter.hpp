#pragma once
// Kalman filter of one joint: estimates q [rad], q' [rad/s], q'' [rad/s^2] from noisy position
// samples only. Model: constant acceleration driven by white jerk of spectral density s_j,
// discretised exactly over the period T:
//   x+ = F x + w,  F = [1 T T^2/2; 0 1 T; 0 0 1],
//   Q = s_j [T^5/20 T^4/8 T^3/6; T^4/8 T^3/3 T^2/2; T^3/6 T^2/2 T],
//   z = q + v, var(v) = r.
// Where the commanded acceleration is known (the inverse dynamics controller makes the arm
// follow it), its change over the last period is a known input: x+ = F (x + e3 delta_a) + w.
// The filter then does not lag behind a commanded change of acceleration by its own time
// constant, a lag the controller's feedback would turn into torque (docs/manipulator.md#kalman-filter).
// Fixed-size arithmetic: nothing is allocated after construction.

#include <array>

namespace tss::estimation {

class JointKalmanFilter {
 public:
  // sample_time > 0, jerk_psd > 0, measurement_variance >= 0, outlier_gate >= 0 (innovation
  // standard deviations beyond which a reading is ignored; 0: none); throws std::invalid_argument.
  JointKalmanFilter(double sample_time, double jerk_psd, double measurement_variance, double outlier_gate = 0);

  // Starts from a first measurement with the joint known to be at rest: x = (z, 0, 0),
  // covariance diag(r, 0, 0).
  void reset(double measured_position);
  // One period: predicts from the previous sample, with the acceleration changed by the known
  // acceleration_step at its start [rad/s^2], then corrects with this sample's measurement
  // (skipped when it is NaN, a dropout, or beyond the outlier gate).
  void update(double measured_position, double acceleration_step = 0);

  double position() const { return x_[0]; }
  double velocity() const { return x_[1]; }
  double acceleration() const { return x_[2]; }

 private:
  using Vector3 = std::array<double, 3>;
  using Matrix3 = std::array<std::array<double, 3>, 3>;

  double T_;
  double r_;
  double gate_;
  Matrix3 Q_{};
  Vector3 x_{};
  Matrix3 P_{};
};

}  // namespace tss::estimation
