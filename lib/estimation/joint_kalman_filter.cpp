#include "estimation/joint_kalman_filter.hpp"

#include <cmath>
#include <stdexcept>

namespace tss::estimation {

JointKalmanFilter::JointKalmanFilter(double sample_time, double jerk_psd, double measurement_variance,
                                     double outlier_gate)
    : T_(sample_time), r_(measurement_variance), gate_(outlier_gate) {
  if (!(gate_ >= 0)) throw std::invalid_argument("Kalman filter: outlier gate must be >= 0");
  if (!(T_ > 0)) throw std::invalid_argument("Kalman filter: sample time must be positive");
  if (!(jerk_psd > 0)) throw std::invalid_argument("Kalman filter: jerk_psd must be positive");
  if (!(r_ >= 0)) throw std::invalid_argument("Kalman filter: measurement variance must be >= 0");
  const double T2 = T_ * T_, T3 = T2 * T_, T4 = T3 * T_, T5 = T4 * T_;
  Q_ = {{{T5 / 20, T4 / 8, T3 / 6}, {T4 / 8, T3 / 3, T2 / 2}, {T3 / 6, T2 / 2, T_}}};
  for (auto& row : Q_) {
    for (double& q : row) q *= jerk_psd;
  }
  reset(0);
}

void JointKalmanFilter::reset(double measured_position) {
  x_ = {measured_position, 0, 0};
  P_ = {};
  P_[0][0] = r_;
}

void JointKalmanFilter::update(double z, double acceleration_step) {
  const double T = T_;
  const double h = T * T / 2;
  // Prediction x = F (x + e3 delta_a): a known input leaves P as it is.
  x_[2] += acceleration_step;
  x_[0] += T * x_[1] + h * x_[2];
  x_[1] += T * x_[2];
  // P = F P F^T + Q, with F upper triangular: first A = F P, then A F^T.
  Matrix3 A;
  for (int j = 0; j < 3; ++j) {
    A[0][j] = P_[0][j] + T * P_[1][j] + h * P_[2][j];
    A[1][j] = P_[1][j] + T * P_[2][j];
    A[2][j] = P_[2][j];
  }
  for (int i = 0; i < 3; ++i) {
    P_[i][0] = A[i][0] + T * A[i][1] + h * A[i][2] + Q_[i][0];
    P_[i][1] = A[i][1] + T * A[i][2] + Q_[i][1];
    P_[i][2] = A[i][2] + Q_[i][2];
  }
  // Correction with H = [1 0 0]: K = P H^T / (H P H^T + r), P = (I - K H) P. A missing
  // reading, or one the gate rejects as an outlier, leaves the prediction as the estimate.
  const double s = P_[0][0] + r_;
  if (!std::isfinite(z) || (gate_ > 0 && std::abs(z - x_[0]) > gate_ * std::sqrt(s))) return;
  const Vector3 k{P_[0][0] / s, P_[1][0] / s, P_[2][0] / s};
  const double innovation = z - x_[0];
  for (int i = 0; i < 3; ++i) x_[i] += k[i] * innovation;
  const Vector3 first_row{P_[0][0], P_[0][1], P_[0][2]};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) P_[i][j] -= k[i] * first_row[j];
  }
  // Keep P exactly symmetric against rounding drift over long runs.
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) P_[i][j] = P_[j][i] = (P_[i][j] + P_[j][i]) / 2;
  }
}

}  // namespace tss::estimation
