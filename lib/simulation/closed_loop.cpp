#include "simulation/closed_loop.hpp"

#include <chrono>

namespace tss::simulation {

namespace {

double seconds_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

LoopSample::LoopSample(Eigen::Index dof)
    : reference(dof),
      q(Eigen::VectorXd::Zero(dof)),
      dq(Eigen::VectorXd::Zero(dof)),
      q_meas(Eigen::VectorXd::Zero(dof)),
      q_est(Eigen::VectorXd::Zero(dof)),
      dq_est(Eigen::VectorXd::Zero(dof)),
      ddq_est(Eigen::VectorXd::Zero(dof)),
      tau(Eigen::VectorXd::Zero(dof)),
      dtau(Eigen::VectorXd::Zero(dof)) {}

ClosedLoop::ClosedLoop(const scenario::ManipulatorScenario& scenario,
                       std::unique_ptr<path::ParameterSource> source)
    : T_(scenario.header.sample_time),
      path_(scenario.path),
      time_law_(scenario.time_law),
      source_(source ? std::move(source) : std::make_unique<path::FollowTimeLaw>()),
      plant_(*scenario.model, scenario.header.sample_time, scenario.physics_substeps),
      sensor_(scenario.sensor),
      estimator_(scenario.estimator),
      controller_(*scenario.model, scenario.controller),
      point_(scenario.dof()),
      previous_tau_(Eigen::VectorXd::Zero(scenario.dof())),
      sample_(scenario.dof()) {
  if (!scenario.disturbance.empty()) {
    disturbance_.emplace(scenario.disturbance, scenario.dof(), scenario.header.sample_time);
    disturbance_torque_ = Eigen::VectorXd::Zero(scenario.dof());
  }
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(scenario.dof());
  plant_.reset(scenario.initial, rest);
  initial_ = scenario.initial;
  // The holding torque before t = 0: the controller at rest on the initial configuration.
  path::JointReference at_rest(scenario.dof());
  at_rest.q = scenario.initial;
  controller_.compute(at_rest, scenario.initial, rest, previous_tau_);
}

const LoopSample& ClosedLoop::step() {
  const auto start = std::chrono::steady_clock::now();
  LoopSample& s = sample_;
  s.index = next_index_;
  s.t = static_cast<double>(next_index_) * T_;
  s.q = plant_.position();
  s.dq = plant_.velocity();

  sensor_.measure(s.q, s.q_meas);
  if (s.index == 0) {
    // The arm starts at rest at the scenario's initial configuration, which the controller
    // knows; a first reading could be missing or an outlier.
    estimator_.reset(initial_);
  } else {
    estimator_.update(s.q_meas, controller_.acceleration_command());
  }
  s.q_est = estimator_.position();
  s.dq_est = estimator_.velocity();
  s.ddq_est = estimator_.acceleration();

  s.desired = time_law_->sample(s.t);
  s.parameter = source_->next({s.t, s.desired, s.q_est, s.dq_est, s.ddq_est, previous_tau_});
  path_->evaluate(s.parameter.state.u, point_);
  path::apply_chain_rule(point_, s.parameter.state, s.reference);

  controller_.compute(s.reference, s.q_est, s.dq_est, s.tau);
  s.dtau = (s.tau - previous_tau_) / T_;
  const auto controlled = std::chrono::steady_clock::now();

  if (disturbance_) {
    disturbance_->sample(s.index, s.t, disturbance_torque_);
    plant_.advance(s.tau, disturbance_torque_);
  } else {
    plant_.advance(s.tau);
  }
  previous_tau_ = s.tau;
  ++next_index_;
  const auto done = std::chrono::steady_clock::now();
  s.control_seconds = seconds_between(start, controlled);
  s.step_seconds = seconds_between(start, done);
  return s;
}

}  // namespace tss::simulation
