#include "simulation/feedback_share.hpp"

#include <algorithm>
#include <vector>

#include "control/inverse_dynamics_controller.hpp"
#include "estimation/joint_state_estimator.hpp"
#include "io/number_text.hpp"
#include "sensor/position_sensor.hpp"
#include "simulation/controller_dynamics.hpp"

namespace tss::simulation {

namespace {

// The controller's model about rest at q_0: M(q_0 + e) and h(q_0 + e, q') to first order in e,
// and h exactly in q' (at a fixed q it is g + D q' + a quadratic form in q':
// h(q_0, q') = g + velocity_slope q' + velocity_square vec(q' q'^T)).
struct RestDynamics {
  Eigen::MatrixXd mass, position_slope, velocity_slope, velocity_square;
  Eigen::MatrixXd mass_slope;  // [dM/dq_1 ... dM/dq_n], n x n^2
};

RestDynamics rest_dynamics(control::InverseDynamicsController& controller, const Eigen::VectorXd& q0) {
  const Eigen::Index n = q0.size();
  // Central differences in q: a step this small leaves their truncation (~step^2) and rounding
  // (~1e-16 / step) far below the terms left out.
  constexpr double kStep = 1e-6;
  RestDynamics rest{Eigen::MatrixXd(n, n), Eigen::MatrixXd(n, n), Eigen::MatrixXd(n, n), Eigen::MatrixXd(n, n * n),
                    Eigen::MatrixXd(n, n * n)};
  Eigen::MatrixXd unused(n, n), mass_plus(n, n), mass_minus(n, n);
  Eigen::VectorXd g(n), h_plus(n), h_minus(n), q(n), dq = Eigen::VectorXd::Zero(n);
  controller.dynamics(q0, dq, rest.mass, g);
  for (Eigen::Index j = 0; j < n; ++j) {
    q = q0;
    q[j] += kStep;
    controller.dynamics(q, dq, mass_plus, h_plus);
    q[j] = q0[j] - kStep;
    controller.dynamics(q, dq, mass_minus, h_minus);
    rest.position_slope.col(j) = (h_plus - h_minus) / (2 * kStep);
    rest.mass_slope.middleCols(j * n, n) = (mass_plus - mass_minus) / (2 * kStep);
  }
  // In q' the bias is a polynomial of degree 2, so unit velocities give its terms exactly:
  // h(+-e_i) = g +- D e_i + Q(e_i), and the cross terms from Q(e_i + e_j) = Q(e_i) + Q(e_j) + 2 B(e_i, e_j).
  const auto bias_at = [&](const Eigen::VectorXd& velocity, Eigen::VectorXd& h) {
    controller.dynamics(q0, velocity, unused, h);
  };
  std::vector<Eigen::VectorXd> square(static_cast<std::size_t>(n));  // Q(e_i)
  for (Eigen::Index i = 0; i < n; ++i) {
    dq.setZero();
    dq[i] = 1;
    bias_at(dq, h_plus);
    dq[i] = -1;
    bias_at(dq, h_minus);
    rest.velocity_slope.col(i) = (h_plus - h_minus) / 2;
    square[static_cast<std::size_t>(i)] = (h_plus + h_minus) / 2 - g;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    rest.velocity_square.col(i * n + i) = square[static_cast<std::size_t>(i)];
    for (Eigen::Index j = i + 1; j < n; ++j) {
      dq.setZero();
      dq[i] = 1;
      dq[j] = 1;
      bias_at(dq, h_plus);
      const Eigen::VectorXd cross = (h_plus - g - rest.velocity_slope.col(i) - rest.velocity_slope.col(j) -
                                     square[static_cast<std::size_t>(i)] - square[static_cast<std::size_t>(j)]) /
                                    2;
      rest.velocity_square.col(i * n + j) = cross;
      rest.velocity_square.col(j * n + i) = cross;
    }
  }
  return rest;
}

}  // namespace

sensor::SensorSettings feedback_share_sensor(const scenario::ManipulatorScenario& s) {
  sensor::SensorSettings settings = s.sensor;
  settings.seed ^= 0x9e3779b97f4a7c15ull;  // independent of the run's own noise
  return settings;
}

FeedbackShare measure_feedback_share(const scenario::ManipulatorScenario& s, int samples) {
  const Eigen::Index n = s.dof();
  sensor::PositionSensor sensor(feedback_share_sensor(s));
  estimation::JointStateEstimator estimator(s.estimator);
  control::InverseDynamicsController controller(*s.model, s.controller);

  path::JointReference rest(n);
  rest.q = s.initial;
  const Eigen::VectorXd still = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd holding(n), tau(n), previous(n), measured(n), command(n);
  Eigen::MatrixXd velocity_product(n, n), mass(n, n);
  controller.compute(rest, s.initial, still, holding);
  previous = holding;
  command = controller.acceleration_command();
  estimator.reset(s.initial);
  // The IDC's torque at the estimate (q^, q^') about rest, M(q^) command + h(q^, q^'), with the
  // model evaluated once instead of every sample: to first order in the position noise q^ - q_0
  // and exactly in q^' (docs/tss.md#start-up-cost, measured there).
  const RestDynamics model = rest_dynamics(controller, s.initial);
  const Eigen::VectorXd& kp = controller.kp();
  const Eigen::VectorXd& kd = controller.kd();

  FeedbackShare share{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n),
                      Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), s.initial};
  const double T = s.header.sample_time;
  // The share low-passed as the profile TSS low-passes its measured disturbance.
  const double alpha = std::min(1.0, T / scaling::FeedbackReserve{}.disturbance_time);
  Eigen::VectorXd low_passed = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < samples; ++k) {
    sensor.measure(s.initial, measured);
    estimator.update(measured, command);
    const Eigen::VectorXd& q_est = estimator.position();
    const Eigen::VectorXd& dq_est = estimator.velocity();
    command = kp.cwiseProduct(s.initial - q_est) - kd.cwiseProduct(dq_est);
    velocity_product.noalias() = dq_est * dq_est.transpose();
    mass = model.mass;
    for (Eigen::Index j = 0; j < n; ++j) mass += model.mass_slope.middleCols(j * n, n) * (q_est[j] - s.initial[j]);
    tau = holding + mass * command + model.position_slope * (q_est - s.initial) + model.velocity_slope * dq_est +
          model.velocity_square * velocity_product.reshaped();
    tau = tau.cwiseMax(controller.torque_min()).cwiseMin(controller.torque_max());
    share.torque = share.torque.cwiseMax((tau - holding).cwiseAbs());
    low_passed += alpha * (tau - holding - low_passed);
    share.low_passed = share.low_passed.cwiseMax(low_passed.cwiseAbs());
    share.high_passed = share.high_passed.cwiseMax((tau - holding - low_passed).cwiseAbs());
    share.acceleration = share.acceleration.cwiseMax(command.cwiseAbs());
    share.torque_rate = share.torque_rate.cwiseMax(((tau - previous) / T).cwiseAbs());
    previous = tau;
  }
  return share;
}

scaling::FeedbackReserve feedback_reserve(const path::Path& path, scaling::DynamicsModel& model,
                                          const FeedbackShare& share) {
  const Eigen::VectorXd scale = scaling::noise_scale_along_path(path, model, share.acceleration, share.configuration);
  // The torque held back covers the play by which the measured disturbance may trail the
  // low-passed noise and the noise beyond it: with the play as wide as the reserve, a disturbance
  // rising toward a limit left no margin for the noise (puma560-torque2x,
  // docs/tss.md#feedback-reserve).
  scaling::FeedbackReserve reserve;
  reserve.torque = 1.2 * (share.low_passed + share.high_passed).cwiseProduct(scale);
  reserve.torque_rate = 1.2 * share.torque_rate;
  reserve.play = 1.2 * share.low_passed.cwiseProduct(scale);
  return reserve;
}

std::vector<std::string> feedback_share_notes(const scenario::ManipulatorScenario& s, const FeedbackShare& share) {
  const scaling::JointLimits& limits = s.limits.at(0);
  std::vector<std::string> notes;
  for (Eigen::Index i = 0; i < s.dof(); ++i) {
    const std::string joint = "joint " + std::to_string(i + 1);
    const double half_range = (limits.torque_max[i] - limits.torque_min[i]) / 2;
    const double rate = std::min(-limits.torque_rate_min[i], limits.torque_rate_max[i]);
    if (share.torque[i] > half_range) {
      notes.push_back(joint + ": the feedback of the sensor noise alone (at rest) reaches " +
                      io::number_text(share.torque[i], 4) + " N m, more than half its torque range (" +
                      io::number_text(half_range, 4) + " N m); the torque limit cannot be held: lower the gains or the noise");
    }
    if (share.torque_rate[i] > rate) {
      notes.push_back(joint + ": the feedback of the sensor noise alone (at rest) reaches " +
                      io::number_text(share.torque_rate[i], 4) + " N m/s, more than its torque-rate limit (" +
                      io::number_text(rate, 4) + " N m/s); that limit cannot be held: lower the gains or the noise");
    }
  }
  return notes;
}

scaling::FeedbackReserve feedback_reserve(const scenario::ManipulatorScenario& s, const FeedbackShare& share) {
  ControllerDynamics own(*s.model, s.controller);
  return feedback_reserve(*s.path, own, share);
}

}  // namespace tss::simulation
