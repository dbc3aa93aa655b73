#include "scaling/feedback_response.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include <Eigen/Dense>

namespace tss::scaling {

namespace {

// exp(E) by scaling and squaring with a Taylor series: E is small after scaling (norm <= 1/2),
// where 20 terms are exact to rounding.
Eigen::Matrix3d exponential(const Eigen::Matrix3d& E) {
  const double norm = E.cwiseAbs().rowwise().sum().maxCoeff();
  const int squarings = norm > 0.5 ? static_cast<int>(std::ceil(std::log2(norm / 0.5))) : 0;
  const Eigen::Matrix3d scaled = E / std::ldexp(1.0, squarings);
  Eigen::Matrix3d sum = Eigen::Matrix3d::Identity(), term = Eigen::Matrix3d::Identity();
  for (int k = 1; k <= 20; ++k) {
    term = term * scaled / k;
    sum += term;
  }
  for (int s = 0; s < squarings; ++s) sum = sum * sum;
  return sum;
}

}  // namespace

FeedbackResponse::FeedbackResponse(const FeedbackGains& gains, double sample_time, int horizon_periods) {
  if (gains.kp.size() != gains.kd.size()) throw std::invalid_argument("FeedbackResponse: kp and kd differ in size");
  if (!(sample_time > 0)) throw std::invalid_argument("FeedbackResponse: sample_time must be positive");
  if (horizon_periods < 0) throw std::invalid_argument("FeedbackResponse: horizon_periods must be >= 0");
  joints_.resize(static_cast<std::size_t>(gains.kp.size()));
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    Joint& j = joints_[i];
    j.kp = gains.kp[static_cast<Eigen::Index>(i)];
    j.kd = gains.kd[static_cast<Eigen::Index>(i)];
    if (!(j.kp >= 0) || !(j.kd >= 0)) throw std::invalid_argument("FeedbackResponse: gains must be >= 0");
    // [[A, B], [0, 0]] T with A = [[0, 1], [-K_P, -K_D]], B = [0, 1]: its exponential holds
    // phi = exp(A T) and gamma = int_0^T exp(A s) ds B.
    Eigen::Matrix3d E = Eigen::Matrix3d::Zero();
    E(0, 1) = 1;
    E(1, 0) = -j.kp;
    E(1, 1) = -j.kd;
    E(1, 2) = 1;
    const Eigen::Matrix3d X = exponential(E * sample_time);
    for (int r = 0; r < 2; ++r) {
      for (int c = 0; c < 2; ++c) j.phi[r][c] = X(r, c);
      j.gamma[r] = X(r, 2);
    }
    // Row k of X^k, output row (K_P, K_D, 0): the output k periods on from (p, p', F), F held.
    Eigen::Matrix3d power = Eigen::Matrix3d::Identity();
    for (int k = 1; k <= horizon_periods; ++k) {
      power = X * power;
      const Eigen::RowVector3d row = Eigen::RowVector3d(j.kp, j.kd, 0) * power;
      j.ahead.push_back({row[0], row[1], row[2]});
    }
  }
}

FeedbackResponse::Share FeedbackResponse::output(const Joint& j, double p, double dp, double force, int periods) {
  // y = K_P p + K_D p', y' = K_P p' + K_D p'' with p'' = F - K_D p' - K_P p.
  Share share{j.kp * p + j.kd * dp, j.kp * dp + j.kd * (force - j.kd * dp - j.kp * p), 0, 0};
  share.low = share.high = share.torque;
  const std::size_t ahead = std::min(static_cast<std::size_t>(std::max(periods, 0)), j.ahead.size());
  for (std::size_t k = 0; k < ahead; ++k) {
    const std::array<double, 3>& c = j.ahead[k];
    const double y = c[0] * p + c[1] * dp + c[2] * force;
    share.low = std::min(share.low, y);
    share.high = std::max(share.high, y);
  }
  return share;
}

FeedbackResponse::Share FeedbackResponse::now(Eigen::Index i, double force, int periods) const {
  const Joint& j = joints_[static_cast<std::size_t>(i)];
  return output(j, j.p, j.dp, force, periods);
}

std::pair<double, double> FeedbackResponse::advanced(const Joint& j, double held) {
  return {j.phi[0][0] * j.p + j.phi[0][1] * j.dp + j.gamma[0] * held,
          j.phi[1][0] * j.p + j.phi[1][1] * j.dp + j.gamma[1] * held};
}

FeedbackResponse::Share FeedbackResponse::next(Eigen::Index i, double held, double force) const {
  const Joint& j = joints_[static_cast<std::size_t>(i)];
  const auto [p, dp] = advanced(j, held);
  return output(j, p, dp, force, 0);
}

void FeedbackResponse::step(const Eigen::VectorXd& held) {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    Joint& j = joints_[i];
    std::tie(j.p, j.dp) = advanced(j, held[static_cast<Eigen::Index>(i)]);
  }
}

}  // namespace tss::scaling
