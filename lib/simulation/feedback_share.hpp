#pragma once
// The share of the torque limits that the controller's feedback takes on its own
// (docs/tss.md#feedback-reserve): the arm held at rest at the scenario's initial configuration,
// the scenario's sensor noise through its Kalman filters and the IDC's K_P, K_D. The TSS holds it
// back from the torque and torque-rate limits, so its bounds need not follow the noise.
//
// Measured, not modelled: the sensor (with a seed of its own, so the run's noise sequence is
// untouched) and the estimator run for `samples` periods; per joint, the largest |tau - tau_0|
// and |(tau_k - tau_{k-1}) / T|, tau_0 the holding torque without noise. The IDC's torque at
// each estimate comes from its model expanded once about rest (to first order in the position
// noise, exactly in the velocity): within a relative 1.3e-7 of the IDC's own on every scenario
// (docs/tss.md#start-up-cost).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "scaling/feedback_reserve.hpp"
#include "scenario/manipulator_scenario.hpp"
#include "sensor/sensor_settings.hpp"

namespace tss::simulation {

struct FeedbackShare {
  Eigen::VectorXd torque;       // [N m]
  Eigen::VectorXd torque_rate;  // [N m/s]
  // The torque's share split as the profile TSS sees it: low-passed as its measured disturbance
  // is (scaling::FeedbackReserve::disturbance_time), and what that leaves [N m].
  Eigen::VectorXd low_passed, high_passed;
  // The feedback's acceleration command K_P e + K_D e' per joint [rad/s^2 or m/s^2], which
  // M(q) turns into the torque share: the share elsewhere on the path scales with M there.
  Eigen::VectorXd acceleration;
  Eigen::VectorXd configuration;  // q where it was measured (the scenario's initial)
};

FeedbackShare measure_feedback_share(const scenario::ManipulatorScenario& scenario, int samples = 2000);

// The scenario's sensor with the seed of its own that the measurement uses.
sensor::SensorSettings feedback_share_sensor(const scenario::ManipulatorScenario& scenario);

// What the profile TSS holds back for the feedback on `path`: the share with a fifth more, for
// the longer run (its largest value over 2000 samples is about 3.5 standard deviations); as
// torque, the low-passed and the high-passed share together, as play the low-passed share, both
// scaled to where on the path M(q) makes the share largest (scaling::noise_scale_along_path on
// `model`, the controller's; docs/tss.md#feedback-reserve).
scaling::FeedbackReserve feedback_reserve(const path::Path& path, scaling::DynamicsModel& model,
                                          const FeedbackShare& share);
// The same on the scenario's path with a copy of its controller's model of its own (so on any
// thread beside the others' copies).
scaling::FeedbackReserve feedback_reserve(const scenario::ManipulatorScenario& s, const FeedbackShare& share);

// One line per joint where that share alone already exceeds a limit in force at t = 0 (half the
// torque range, or the smaller torque-rate bound): no TSS can hold that limit with this noise and
// these gains, and the run says so instead of failing silently.
std::vector<std::string> feedback_share_notes(const scenario::ManipulatorScenario& scenario,
                                              const FeedbackShare& share);

}  // namespace tss::simulation
