#include "scaling/path_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tss::scaling {

PathTorque::PathTorque(Eigen::Index dof) {
  for (Eigen::VectorXd* v : {&a, &b, &d, &c, &da, &db, &dd, &dc}) v->setZero(dof);
}

namespace {

// Slopes at the nodes: central differences inside, one-sided second-order ones at the ends.
Eigen::MatrixXd node_slopes(const Eigen::MatrixXd& values, double spacing) {
  const Eigen::Index n = values.cols();
  Eigen::MatrixXd slopes(values.rows(), n);
  for (Eigen::Index i = 1; i + 1 < n; ++i) slopes.col(i) = (values.col(i + 1) - values.col(i - 1)) / (2 * spacing);
  slopes.col(0) = (-3 * values.col(0) + 4 * values.col(1) - values.col(2)) / (2 * spacing);
  slopes.col(n - 1) = (3 * values.col(n - 1) - 4 * values.col(n - 2) + values.col(n - 3)) / (2 * spacing);
  return slopes;
}

}  // namespace

PathDynamicsTable::PathDynamicsTable(const path::Path& path, DynamicsModel& model, int intervals) {
  const Eigen::Index n = path.dof();
  if (intervals < 2) throw std::invalid_argument("PathDynamicsTable: intervals must be at least 2");
  if (model.dof() != n) throw std::invalid_argument("PathDynamicsTable: path and model disagree on the joint count");
  spacing_ = path.length() / intervals;
  if (const CoulombFriction* friction = model.joint_friction()) friction_ = *friction;
  const Eigen::Index nodes = intervals + 1;
  for (Eigen::MatrixXd* m : {&a_, &b_, &d_, &c_, &df_, &ddf_}) m->setZero(n, nodes);
  path::PathPoint p(n);
  Eigen::MatrixXd M(n, n);
  Eigen::VectorXd g(n), h_forward(n), h_backward(n);
  for (Eigen::Index i = 0; i < nodes; ++i) {
    path.evaluate(spacing_ * static_cast<double>(i), p);
    // h_forward = C(f, f') f' + D f' + g, h_backward = C(f, f') f' - D f' + g.
    model.mass_and_bias_both_ways(p.f, p.df, M, g, h_forward, h_backward);
    a_.col(i).noalias() = M * p.df;
    b_.col(i).noalias() = M * p.ddf;
    b_.col(i) = b_.col(i) + (h_forward + h_backward) / 2 - g;
    d_.col(i) = (h_forward - h_backward) / 2;
    c_.col(i) = g;
    df_.col(i) = p.df;
    ddf_.col(i) = p.ddf;
  }
  sa_ = node_slopes(a_, spacing_);
  sb_ = node_slopes(b_, spacing_);
  sd_ = node_slopes(d_, spacing_);
  sc_ = node_slopes(c_, spacing_);
}

void PathDynamicsTable::at_node(int i, PathTorque& out) const {
  out.a = a_.col(i);
  out.b = b_.col(i);
  out.d = d_.col(i);
  out.c = c_.col(i);
  out.da = sa_.col(i);
  out.db = sb_.col(i);
  out.dd = sd_.col(i);
  out.dc = sc_.col(i);
}

void PathDynamicsTable::evaluate(double u, PathTorque& out) const {
  const int last = intervals();
  const double x = std::clamp(u / spacing_, 0.0, static_cast<double>(last));
  const int i = std::min(static_cast<int>(x), last - 1);
  const double s = x - i, h = spacing_;
  // Cubic Hermite basis on [node i, node i + 1] and its derivative in u.
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const double g00 = (6 * s2 - 6 * s) / h, g10 = 3 * s2 - 4 * s + 1, g01 = (-6 * s2 + 6 * s) / h, g11 = 3 * s2 - 2 * s;
  const auto blend = [&](const Eigen::MatrixXd& v, const Eigen::MatrixXd& m, Eigen::VectorXd& value,
                         Eigen::VectorXd& slope) {
    value = h00 * v.col(i) + (h10 * h) * m.col(i) + h01 * v.col(i + 1) + (h11 * h) * m.col(i + 1);
    slope = g00 * v.col(i) + g10 * m.col(i) + g01 * v.col(i + 1) + g11 * m.col(i + 1);
  };
  blend(a_, sa_, out.a, out.da);
  blend(b_, sb_, out.b, out.db);
  blend(d_, sd_, out.d, out.dd);
  blend(c_, sc_, out.c, out.dc);
}

}  // namespace tss::scaling
