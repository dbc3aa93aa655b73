#pragma once
// The closed loop of thesis Fig. 2.1, wired in one place and advanced one control period per
// call. At sample k (t = kT), in this order:
//   1. the sensor reads the plant's joint positions            q_meas = sensor(q(t))
//   2. the Kalman filters update                                q^, q^', q^''
//   3. the time law gives u_d(t); the parameter source (the time law itself without scaling,
//      the TSS with it) returns u, u', u'', u''' and the bounds it used
//   4. the path and the chain rule give                         q_d, q_d', q_d'', q_d'''
//   5. the inverse dynamics controller computes the saturated   tau
//   6. the plant holds tau for one period (physics substeps) and reaches t + T; with a
//      scenario `disturbance`, the disturbance torque is applied to the plant as well, unknown
//      to the controller.
// The arm starts at rest at the scenario's initial configuration, held before t = 0 by the
// controller's static torque h^(q0, 0); that torque is the "previous" one for dtau at k = 0.

#include <memory>
#include <optional>

#include <Eigen/Core>

#include "control/inverse_dynamics_controller.hpp"
#include "estimation/joint_state_estimator.hpp"
#include "path/chain_rule.hpp"
#include "path/parameter_source.hpp"
#include "scenario/manipulator_scenario.hpp"
#include "sensor/position_sensor.hpp"
#include "simulation/plant.hpp"
#include "simulation/torque_disturbance.hpp"

namespace tss::simulation {

// Everything known about sample k. Vectors have one entry per joint.
struct LoopSample {
  explicit LoopSample(Eigen::Index dof = 0);

  long index = 0;
  double t = 0;                   // [s]
  path::ParameterState desired;   // u_d and its derivatives (time law)
  path::SourceOutput parameter;   // u and its derivatives as applied, bounds R, S, U
  path::JointReference reference;  // q_d, q_d', q_d'', q_d'''
  Eigen::VectorXd q, dq;          // true plant state at t [rad, rad/s]
  Eigen::VectorXd q_meas;         // sensor reading [rad]
  Eigen::VectorXd q_est, dq_est, ddq_est;  // Kalman estimates
  Eigen::VectorXd tau;            // commanded (saturated) torque held over [t, t + T) [N m]
  Eigen::VectorXd dtau;           // (tau_k - tau_{k-1}) / T [N m/s]
  double control_seconds = 0;     // wall time of steps 1-5
  double step_seconds = 0;        // wall time of steps 1-6
};

class ClosedLoop {
 public:
  // source: where u comes from; nullptr means u = u_d (path::FollowTimeLaw).
  explicit ClosedLoop(const scenario::ManipulatorScenario& scenario,
                      std::unique_ptr<path::ParameterSource> source = nullptr);

  // Runs sample k and advances the plant to t_{k+1}; returns sample k's record (valid until
  // the next call). Allocates nothing.
  const LoopSample& step();

  double sample_time() const { return T_; }
  const Plant& plant() const { return plant_; }
  const control::InverseDynamicsController& controller() const { return controller_; }

 private:
  double T_;
  std::shared_ptr<const path::Path> path_;
  std::shared_ptr<const path::TimeLaw> time_law_;
  std::unique_ptr<path::ParameterSource> source_;
  Plant plant_;
  sensor::PositionSensor sensor_;
  estimation::JointStateEstimator estimator_;
  control::InverseDynamicsController controller_;
  path::PathPoint point_;
  Eigen::VectorXd previous_tau_;
  Eigen::VectorXd initial_;  // the known start configuration, at rest
  std::optional<TorqueDisturbance> disturbance_;  // none: the plant is stepped as before
  Eigen::VectorXd disturbance_torque_;
  LoopSample sample_;
  long next_index_ = 0;
};

}  // namespace tss::simulation
