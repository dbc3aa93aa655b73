#include "estimation/joint_state_estimator.hpp"

#include <stdexcept>

namespace tss::estimation {

JointStateEstimator::JointStateEstimator(const KalmanSettings& settings)
    : use_command_(settings.commanded_acceleration) {
  if (settings.jerk_psd.size() != settings.measurement_variance.size()) {
    throw std::invalid_argument("estimator: jerk_psd and measurement_variance sizes differ");
  }
  filters_.reserve(settings.jerk_psd.size());
  for (std::size_t i = 0; i < settings.jerk_psd.size(); ++i) {
    filters_.emplace_back(settings.sample_time, settings.jerk_psd[i], settings.measurement_variance[i],
                          settings.outlier_gate);
  }
  const auto n = static_cast<Eigen::Index>(filters_.size());
  q_ = Eigen::VectorXd::Zero(n);
  dq_ = Eigen::VectorXd::Zero(n);
  ddq_ = Eigen::VectorXd::Zero(n);
  last_command_ = Eigen::VectorXd::Zero(n);
}

void JointStateEstimator::reset(const Eigen::VectorXd& measured) {
  for (Eigen::Index i = 0; i < dof(); ++i) filters_[static_cast<std::size_t>(i)].reset(measured[i]);
  last_command_.setZero();  // at rest
  gather();
}

void JointStateEstimator::update(const Eigen::VectorXd& measured, const Eigen::VectorXd& commanded_acceleration) {
  for (Eigen::Index i = 0; i < dof(); ++i) {
    const double step = use_command_ ? commanded_acceleration[i] - last_command_[i] : 0.0;
    filters_[static_cast<std::size_t>(i)].update(measured[i], step);
  }
  last_command_ = commanded_acceleration;
  gather();
}

void JointStateEstimator::gather() {
  for (Eigen::Index i = 0; i < dof(); ++i) {
    const JointKalmanFilter& f = filters_[static_cast<std::size_t>(i)];
    q_[i] = f.position();
    dq_[i] = f.velocity();
    ddq_[i] = f.acceleration();
  }
}

}  // namespace tss::estimation
