#include "simulation/feedback_share.hpp"

#include <algorithm>

#include "control/inverse_dynamics_controller.hpp"
#include "estimation/joint_state_estimator.hpp"
#include "sensor/position_sensor.hpp"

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

}  // namespace tss::simulation
