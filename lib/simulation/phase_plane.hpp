#pragma once
// The phase plane u' against u of a scaled manipulator scenario (docs/tss.md#phase-plane): what
// the TSS is measured against, on one page. The time-optimal parameterisation without jerk
// (TOPP-RA, a lower bound on any motion), the profile method's speed profile, the scenario's
// time law as given, the fastest uniformly slowed time law that keeps every limit, and the runs
// of both TSS methods.

#include <optional>
#include <string>
#include <vector>

#include "scenario/manipulator_scenario.hpp"

namespace tss::simulation {

struct PhaseCurve {
  std::string name;
  std::vector<double> u, du;  // u [u] non-decreasing, u' [u/s]
  std::optional<double> time;  // [s] from the start of the motion to u_f; empty: never there or no motion
};

struct PhasePlane {
  PhaseCurve oracle;    // TOPP-RA on the controller's model, velocity/acceleration/torque limits
  PhaseCurve profile;   // the profile method's speed profile at t = 0 (limits less its reserve)
  PhaseCurve time_law;  // u_d' against u_d
  PhaseCurve uniform;   // the fastest uniform slow-down of the time law; empty when none holds
  std::vector<PhaseCurve> runs;  // the scenario run with the profile and the reactive method
  double slowdown = 0;  // k of `uniform`, 0 when none holds
};

// scenario: a manipulator scenario with scaling (the limits at t = 0 are used for the oracle and
// the profile). Runs the closed loop a dozen times (the slow-down's bisection and the two runs).
PhasePlane phase_plane(const scenario::ManipulatorScenario& scenario);

}  // namespace tss::simulation
