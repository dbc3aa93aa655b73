#include "simulation/uniform_slowdown.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "path/scaled_time_law.hpp"
#include "simulation/manipulator_run.hpp"

namespace tss::simulation {

namespace {

constexpr double kLargestSlowdown = 64;
constexpr double kRelativePrecision = 0.005;
constexpr double kRunOut = 0.3;  // [s] simulated after u_d stops

bool holds(const scenario::ManipulatorScenario& s, double k, Tolerances tolerances) {
  const scenario::ManipulatorScenario slow = slowed_down(s, k);
  return limit_excess(slow, simulation::run_manipulator(slow).trace, tolerances) <= 0;
}

}  // namespace

scenario::ManipulatorScenario slowed_down(const scenario::ManipulatorScenario& s, double k) {
  scenario::ManipulatorScenario out = s;
  out.time_law = std::make_shared<path::ScaledTimeLaw>(s.time_law, k);
  out.scaling = false;
  out.header.duration = std::max(s.header.duration, out.time_law->end_time() + kRunOut);
  return out;
}

double limit_excess(const scenario::ManipulatorScenario& s, const io::Trace& trace, Tolerances tolerances) {
  struct Column {
    std::size_t index;
    Eigen::VectorXd scaling::JointLimits::*lower;
    Eigen::VectorXd scaling::JointLimits::*upper;
    double tolerance;
  };
  std::vector<std::vector<Column>> joints(static_cast<std::size_t>(s.dof()));
  for (std::size_t j = 0; j < joints.size(); ++j) {
    std::string suffix = ".";  // appended, not concatenated: GCC 12 warns falsely (-Wrestrict) on "." + s
    suffix += std::to_string(j + 1);
    const auto column = [&](const char* name) { return trace.column_index(name + suffix); };
    using L = scaling::JointLimits;
    joints[j] = {{column("dq_des"), &L::velocity_min, &L::velocity_max, tolerances.kinematic},
                 {column("ddq_des"), &L::acceleration_min, &L::acceleration_max, tolerances.kinematic},
                 {column("dddq_des"), &L::jerk_min, &L::jerk_max, tolerances.kinematic},
                 {column("tau"), &L::torque_min, &L::torque_max, tolerances.dynamic},
                 {column("dtau"), &L::torque_rate_min, &L::torque_rate_max, tolerances.dynamic}};
  }
  double worst = -1;
  for (std::size_t k = 0; k < trace.row_count(); ++k) {
    const scaling::JointLimits& limits = s.limits.at(trace.at(k, 0));
    for (std::size_t j = 0; j < joints.size(); ++j) {
      for (const Column& c : joints[j]) {
        const double lo = (limits.*c.lower)[static_cast<Eigen::Index>(j)];
        const double hi = (limits.*c.upper)[static_cast<Eigen::Index>(j)];
        const double value = trace.at(k, c.index);
        const double scale = std::max(std::abs(lo), std::abs(hi));
        worst = std::max(worst, std::max(value - hi, lo - value) / scale - c.tolerance);
      }
    }
  }
  return worst;
}

std::optional<UniformSlowdown> fastest_uniform_slowdown(const scenario::ManipulatorScenario& unscaled,
                                                        Tolerances tolerances) {
  double fast = 1, slow = 1;  // fast fails (unless k = 1 holds), slow holds
  if (!holds(unscaled, 1, tolerances)) {
    do {
      fast = slow;
      slow *= 2;
      if (slow > kLargestSlowdown) return std::nullopt;
    } while (!holds(unscaled, slow, tolerances));
    while (slow > fast * (1 + kRelativePrecision)) {
      const double k = std::sqrt(fast * slow);
      (holds(unscaled, k, tolerances) ? slow : fast) = k;
    }
  }
  return UniformSlowdown{slow, slow * unscaled.time_law->end_time()};
}

}  // namespace tss::simulation
