#pragma once
// One JointKalmanFilter per joint, with the estimates gathered in preallocated vectors.

#include <vector>

#include <Eigen/Core>

#include "estimation/joint_kalman_filter.hpp"
#include "estimation/kalman_settings.hpp"

namespace tss::estimation {

class JointStateEstimator {
 public:
  // jerk_psd and measurement_variance must have one entry per joint (throws std::invalid_argument).
  explicit JointStateEstimator(const KalmanSettings& settings);

  Eigen::Index dof() const { return q_.size(); }
  // First sample: the arm is at rest at the measured positions.
  void reset(const Eigen::VectorXd& measured);
  // Every later sample, with the acceleration the controller commanded over the last period
  // (used when the settings ask for it). Allocates nothing.
  void update(const Eigen::VectorXd& measured, const Eigen::VectorXd& commanded_acceleration);

  const Eigen::VectorXd& position() const { return q_; }      // q^ [rad]
  const Eigen::VectorXd& velocity() const { return dq_; }     // q^' [rad/s]
  const Eigen::VectorXd& acceleration() const { return ddq_; }  // q^'' [rad/s^2]

 private:
  void gather();

  std::vector<JointKalmanFilter> filters_;
  bool use_command_;
  Eigen::VectorXd last_command_;  // the commanded acceleration the previous update saw
  Eigen::VectorXd q_, dq_, ddq_;
};

}  // namespace tss::estimation
