#pragma once
// The fastest uniform slow-down of a scenario's time law that keeps every limit (a
// reference for the TSS in its tests and the phase-plane figure): a
// reference for the Trajectory Scaling System, which slows down only where it must. The run is
// the closed loop without scaling, its time law replaced by path::ScaledTimeLaw(law, k).

#include <optional>

#include "io/trace.hpp"
#include "scenario/manipulator_scenario.hpp"

namespace tss::simulation {

// Allowed excess over a limit, as a fraction of the limit's magnitude max(|min|, |max|).
struct Tolerances {
  double kinematic = 1e-6;  // velocity, acceleration, jerk of the desired motion (exact by construction)
  double dynamic = 0.01;    // commanded torque and its rate (feedback on noisy estimates adds to them)
};

struct UniformSlowdown {
  double slowdown = 1;  // k >= 1
  double end_time = 0;  // [s] at which u_d reaches u_f: k times the base law's end time
};

// The scenario with its time law slowed down by k (time stretched about t = 0, so the start is
// delayed too), without scaling, and its duration extended to cover the slowed law plus 0.3 s.
scenario::ManipulatorScenario slowed_down(const scenario::ManipulatorScenario& s, double k);

// Largest excess of a run over the limits in force at each sample (limit_changes included) minus
// the tolerance, as a fraction of the limit; <= 0 when every sample holds. Every sample counts:
// a predetermined motion has no reaction delay to excuse after a limit change.
double limit_excess(const scenario::ManipulatorScenario& s, const io::Trace& trace, Tolerances tolerances);

// The smallest k >= 1, to 0.5 % (bisection; excess taken as decreasing in k), whose run keeps
// every limit; nothing when even k = 64 does not (e.g. gravity beyond a torque limit).
std::optional<UniformSlowdown> fastest_uniform_slowdown(const scenario::ManipulatorScenario& unscaled,
                                                        Tolerances tolerances = {});

}  // namespace tss::simulation
