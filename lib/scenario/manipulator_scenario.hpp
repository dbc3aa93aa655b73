#pragma once
// Scenarios of kind "manipulator" (docs/contracts.md#kind-manipulator, thesis ch.2): a MuJoCo model, the control
// period and physics substeps, the position sensor, the Kalman estimator, the inverse dynamics
// controller, a joint-space path with its time law, the per-joint limits, and whether the TSS
// scales the time law. Keys are documented in docs/contracts.md#kind-manipulator. Reading loads and checks
// the model; every error is an io::InputError naming file, line and key.

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "control/controller_settings.hpp"
#include "estimation/kalman_settings.hpp"
#include "path/path.hpp"
#include "path/time_law.hpp"
#include "scaling/joint_limits.hpp"
#include "scaling/scaling_settings.hpp"
#include "schedule/schedule.hpp"
#include "scenario/common.hpp"
#include "scenario/disturbance_settings.hpp"
#include "sensor/sensor_settings.hpp"

namespace tss::scenario {

struct ManipulatorScenario {
  Header header;
  std::filesystem::path file;
  std::filesystem::path model_file;     // resolved against the scenario's folder
  std::shared_ptr<const mjModel> model;  // as loaded and checked (timestep not yet set)
  std::string model_note;                // what of the model is ignored (its actuators that are
                                         // not motors), or empty; the run reports it
  int physics_substeps = 1;              // physics steps per control period
  sensor::SensorSettings sensor;
  estimation::KalmanSettings estimator;  // sample_time = header.sample_time
  control::ControllerSettings controller;
  std::string path_type;                 // line | spline | cyclic
  std::shared_ptr<const path::Path> path;
  std::string time_law_type;             // quintic | constant_speed
  std::shared_ptr<const path::TimeLaw> time_law;
  // limits: in force from t = 0; then a row per limit_changes entry, in force from its t on.
  schedule::Schedule<scaling::JointLimits> limits;
  Eigen::VectorXd initial;               // initial joint positions [rad], at rest
  DisturbanceSettings disturbance;  // external torque on the plant; empty: none
  bool scaling = false;                  // true: the TSS scales the time law
  scaling::ScalingSettings scaling_settings{scaling::ScalingMethod::profile, {100, 1000, 1e5, 1, 10}, 8};

  Eigen::Index dof() const { return initial.size(); }
};

ManipulatorScenario read_manipulator_scenario(const YamlMap& root, const std::filesystem::path& file);

}  // namespace tss::scenario
