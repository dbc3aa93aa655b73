#include "scaling/path_dynamics.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <thread>
#include <vector>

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

PathDynamicsTable::PathDynamicsTable(const path::Path& path, DynamicsModel& model, int intervals)
    : PathDynamicsTable(path, std::array<DynamicsModel*, 1>{&model}, intervals) {}

PathDynamicsTable::PathDynamicsTable(const path::Path& path, std::span<DynamicsModel* const> models, int intervals) {
  const Eigen::Index n = path.dof();
  if (intervals < 2) throw std::invalid_argument("PathDynamicsTable: intervals must be at least 2");
  if (models.empty()) throw std::invalid_argument("PathDynamicsTable: no model");
  for (const DynamicsModel* model : models) {
    if (model->dof() != n) throw std::invalid_argument("PathDynamicsTable: path and model disagree on the joint count");
  }
  spacing_ = path.length() / intervals;
  if (const CoulombFriction* friction = models.front()->joint_friction()) friction_ = *friction;
  const Eigen::Index nodes = intervals + 1;
  Eigen::MatrixXd a, b, d, c;
  // (Every column is written below.)
  for (Eigen::MatrixXd* m : {&a, &b, &d, &c, &f_, &df_, &ddf_, &dddf_}) m->resize(n, nodes);
  // Blocks small enough that a thread the machine holds back leaves little for the others to wait
  // on at the end, large enough that taking one costs nothing next to its nodes (~2 us each).
  constexpr Eigen::Index kBlock = 64;
  std::atomic<Eigen::Index> next_block{0};
  const auto tabulate = [&](DynamicsModel& model) {
    path::PathPoint p(n);
    Eigen::MatrixXd M(n, n);
    Eigen::VectorXd g(n), h_forward(n), h_backward(n);
    for (Eigen::Index first = next_block.fetch_add(kBlock); first < nodes; first = next_block.fetch_add(kBlock)) {
      for (Eigen::Index i = first; i < std::min(first + kBlock, nodes); ++i) {
        path.evaluate(spacing_ * static_cast<double>(i), p);
        // h_forward = C(f, f') f' + D f' + g, h_backward = C(f, f') f' - D f' + g.
        model.mass_and_bias_both_ways(p.f, p.df, M, g, h_forward, h_backward);
        a.col(i).noalias() = M * p.df;
        b.col(i).noalias() = M * p.ddf;
        b.col(i) = b.col(i) + (h_forward + h_backward) / 2 - g;
        d.col(i) = (h_forward - h_backward) / 2;
        c.col(i) = g;
        f_.col(i) = p.f;
        df_.col(i) = p.df;
        ddf_.col(i) = p.ddf;
        dddf_.col(i) = p.dddf;
      }
    }
  };
  {
    std::vector<std::jthread> helpers;
    for (DynamicsModel* model : models.subspan(1)) helpers.emplace_back(tabulate, std::ref(*model));
    tabulate(*models.front());
  }  // (the helpers joined)
  nodes_.resize(8 * n, nodes);
  Eigen::Index block = 0;
  for (const Eigen::MatrixXd* values : {&a, &b, &d, &c}) {
    nodes_.middleRows(block, n) = *values;
    nodes_.middleRows(block + n, n) = node_slopes(*values, spacing_);
    block += 2 * n;
  }
}

void PathDynamicsTable::point_at_node(int i, path::PathPoint& out) const {
  out.f = f_.col(i);
  out.df = df_.col(i);
  out.ddf = ddf_.col(i);
  out.dddf = dddf_.col(i);
}

void PathDynamicsTable::at_node(int i, PathTorque& out) const {
  const Eigen::Index n = dof();
  const auto node = nodes_.col(i);
  out.a = node.segment(0, n);
  out.da = node.segment(n, n);
  out.b = node.segment(2 * n, n);
  out.db = node.segment(3 * n, n);
  out.d = node.segment(4 * n, n);
  out.dd = node.segment(5 * n, n);
  out.c = node.segment(6 * n, n);
  out.dc = node.segment(7 * n, n);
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
  const double m0 = h10 * h, m1 = h11 * h;
  const Eigen::Index n = dof();
  const double* left = nodes_.col(i).data();
  const double* right = nodes_.col(i + 1).data();
  // Each coefficient's block of values, then of slopes, in both columns (nodes_).
  const auto blend = [&](Eigen::VectorXd& value, Eigen::VectorXd& slope) {
    for (Eigen::Index r = 0; r < n; ++r) {
      const double v0 = left[r], d0 = left[n + r], v1 = right[r], d1 = right[n + r];
      value[r] = h00 * v0 + m0 * d0 + h01 * v1 + m1 * d1;
      slope[r] = g00 * v0 + g10 * d0 + g01 * v1 + g11 * d1;
    }
    left += 2 * n;
    right += 2 * n;
  };
  blend(out.a, out.da);
  blend(out.b, out.db);
  blend(out.d, out.dd);
  blend(out.c, out.dc);
}

}  // namespace tss::scaling
