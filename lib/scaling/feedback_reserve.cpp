#include "scaling/feedback_reserve.hpp"

#include <algorithm>
#include <stdexcept>

namespace tss::scaling {

Eigen::VectorXd noise_scale_along_path(const path::Path& path, DynamicsModel& model, const Eigen::VectorXd& acceleration,
                                       const Eigen::VectorXd& measured_at) {
  const Eigen::Index n = path.dof();
  if (model.dof() != n || acceleration.size() != n || measured_at.size() != n) {
    throw std::invalid_argument("noise_scale_along_path: the path, model, acceleration and measured_at disagree on the "
                                "joint count");
  }
  Eigen::MatrixXd M(n, n);
  const auto size_at = [&](const Eigen::VectorXd& q, Eigen::VectorXd& size) {
    model.mass_matrix(q, M);
    size = (M * acceleration.asDiagonal()).rowwise().norm();
  };
  Eigen::VectorXd measured(n), there(n), scale = Eigen::VectorXd::Ones(n);
  size_at(measured_at, measured);
  path::PathPoint point(n);
  for (int k = 0; k <= kNoiseScalePoints; ++k) {
    path.evaluate(path.length() * k / kNoiseScalePoints, point);
    size_at(point.f, there);
    for (Eigen::Index i = 0; i < n; ++i) {
      if (measured[i] > 0) scale[i] = std::max(scale[i], there[i] / measured[i]);
    }
  }
  return scale;
}

}  // namespace tss::scaling
