#include "simulation/feedback_share.hpp"

#include <algorithm>

#include "control/inverse_dynamics_controller.hpp"
#include "estimation/joint_state_estimator.hpp"
#include "sensor/position_sensor.hpp"
#include "simulation/note_text.hpp"

namespace tss::simulation {

FeedbackShare measure_feedback_share(const scenario::ManipulatorScenario& s, int samples) {
  const Eigen::Index n = s.dof();
  sensor::SensorSettings sensor_settings = s.sensor;
  sensor_settings.seed ^= 0x9e3779b97f4a7c15ull;  // independent of the run's own noise
  sensor::PositionSensor sensor(sensor_settings);
  estimation::JointStateEstimator estimator(s.estimator);
  control::InverseDynamicsController controller(*s.model, s.controller);

  path::JointReference rest(n);
  rest.q = s.initial;
  const Eigen::VectorXd still = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd holding(n), tau(n), previous(n), measured(n);
  controller.compute(rest, s.initial, still, holding);
  previous = holding;
  estimator.reset(s.initial);

  FeedbackShare share{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  const double T = s.header.sample_time;
  for (int k = 0; k < samples; ++k) {
    sensor.measure(s.initial, measured);
    estimator.update(measured, controller.acceleration_command());
    controller.compute(rest, estimator.position(), estimator.velocity(), tau);
    share.torque = share.torque.cwiseMax((tau - holding).cwiseAbs());
    share.torque_rate = share.torque_rate.cwiseMax(((tau - previous) / T).cwiseAbs());
    previous = tau;
  }
  return share;
}

FeedbackShare feedback_reserve(const FeedbackShare& share) { return {1.2 * share.torque, 1.2 * share.torque_rate}; }

std::vector<std::string> feedback_share_notes(const scenario::ManipulatorScenario& s, const FeedbackShare& share) {
  const scaling::JointLimits& limits = s.limits.at(0);
  std::vector<std::string> notes;
  for (Eigen::Index i = 0; i < s.dof(); ++i) {
    const std::string joint = "joint " + std::to_string(i + 1);
    const double half_range = (limits.torque_max[i] - limits.torque_min[i]) / 2;
    const double rate = std::min(-limits.torque_rate_min[i], limits.torque_rate_max[i]);
    if (share.torque[i] > half_range) {
      notes.push_back(joint + ": the feedback of the sensor noise alone (at rest) reaches " +
                      note_number(share.torque[i]) + " N m, more than half its torque range (" +
                      note_number(half_range) + " N m); the torque limit cannot be held: lower the gains or the noise");
    }
    if (share.torque_rate[i] > rate) {
      notes.push_back(joint + ": the feedback of the sensor noise alone (at rest) reaches " +
                      note_number(share.torque_rate[i]) + " N m/s, more than its torque-rate limit (" +
                      note_number(rate) + " N m/s); that limit cannot be held: lower the gains or the noise");
    }
  }
  return notes;
}

}  // namespace tss::simulation
