// The profile TSS on paths it was not tuned for (docs/tss.md#random-paths): on each of the three
// arms with the limits of its torque pair, and on two with those of a harder pair, seeded splines
// through four random waypoints in the middle half of every joint's range, with a quintic time law
// of random travel time (0.4-2 s, mostly too fast for the arm's torque limits). Every sample of every run is checked: every interval reported valid, u never going
// back, landing exactly on u_f when the run reaches it with 0.5 s to spare, every run at rest
// short of u_f explained by a holding-torque note on its path, every run still moving at its end
// on a path held everywhere no slower than the fastest uniform slow-down of its time law
// (simulation/uniform_slowdown.hpp; it must not have finished within the run either), kinematic limits
// within 1e-6 of the limit (the TSS issue's target; 3.8e-16 measured), no sample outside the
// reported bounds (2.11) that the TSS did not declare (the TSS issue's target), u never more than
// 1e-9 of u_f ahead of u_d (the TSS issue's target; 5.5e-10 measured, 1.9e-9, 1.7e-9 and 4.3e-9
// on planar2, PUMA 560 and iiwa 7 in u), torque and torque rate within 1 % of the limit on the
// paths that can be held at rest everywhere (the TSS issue's target; 0.0012 measured; on the others
// the arm may be beyond a limit already at rest where the run stops, as its notes say: iiwa 7
// joint 3 needs 9.2 N m against 6 at the start of a case). The jerk's sign changes are printed.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "containment.hpp"
#include "path/spline_path.hpp"
#include "path/time_law.hpp"
#include "scenario/manipulator_scenario.hpp"
#include "scenario/yaml_map.hpp"
#include "simulation/manipulator_run.hpp"
#include "simulation/trajectory_scaling.hpp"
#include "simulation/uniform_slowdown.hpp"

namespace tss::scaling {
namespace {

constexpr int kCasesPerArm = 70;
constexpr double kSettle = 0.1;  // [s] after u_d stops, for a run to finish on u_f

struct Worst {
  double kinematic = 0, torque = 0, lead = 0;
  double lead_share = 0;  // the largest lead as a share of the case's u_f
  long backward = 0, invalid = 0, creep = 0, finished = 0;
  long unheld = 0;       // runs whose path cannot be held at rest within the TSS's torque range somewhere
  long moving = 0;       // runs still moving at the end, short of u_f (the run too short)
  long unexplained = 0;  // runs at rest short of u_f although their path can be held everywhere
  long outside = 0, undeclared = 0;  // samples outside the reported bounds (2.11); not declared
  // Runs still moving at the end whose time law, slowed down uniformly until it keeps every limit,
  // would have finished within the run (the TSS slower than that slow-down), and those compared;
  // on paths that can be held at rest within the TSS's torque range everywhere, and on the others
  // (where the slow-down may use the torque that the TSS holds back, printed only).
  long slower = 0, compared = 0, slower_unheld = 0, compared_unheld = 0;
  std::string slower_where;
  std::vector<double> torques, flips;
  std::string creeping;  // which cases crept: index, when near u_f, u_f - u at the end
  std::string kinematic_where;   // the case, column and time of the largest kinematic excess
  // The largest torque or torque-rate excess on paths held at rest everywhere, and on the others;
  // the case, column and time of each.
  double torque_unheld = 0;
  std::string torque_where, torque_unheld_where;
  std::string lead_where;        // the case and time where u is furthest ahead of u_d
  std::string lead_share_where;  // and where it is, as a share of u_f
  std::string undeclared_where;  // the cases with undeclared samples outside: how many, from when
  std::string unexplained_where;  // the runs that stop short although their path can be held
};

// How a run ended: still moving, short of u_f; on a path that can be held at rest within the TSS's
// torque range everywhere (no holding-torque note).
struct RunEnd {
  bool moving, held;
};

RunEnd check_run(const scenario::ManipulatorScenario& s, const simulation::ManipulatorRunResult& run, Worst& w) {
  const io::Trace& t = run.trace;
  const Eigen::Index n = s.dof();
  const scaling::JointLimits& limits = s.limits.at(0);
  const auto col = [&](const std::string& name) { return t.column_index(name); };
  const std::size_t u = col("u"), u_d = col("u_d"), du = col("du");
  const bool held = std::none_of(run.summary.notes.begin(), run.summary.notes.end(), [](const std::string& note) {
    return note.find("holding the arm at rest") != std::string::npos;
  });
  // (On a path that cannot be held, the arm may be beyond a torque limit at rest where it stops.)
  double& worst_torque = held ? w.torque : w.torque_unheld;
  std::string& worst_torque_where = held ? w.torque_where : w.torque_unheld_where;
  double torque = 0;
  for (std::size_t k = 0; k < t.row_count(); ++k) {
    for (Eigen::Index i = 0; i < n; ++i) {
      std::string joint = ".";  // appended, not concatenated: GCC 12 warns falsely (-Wrestrict) on "." + s
      joint += std::to_string(i + 1);
      const auto excess = [&](const std::string& column, double lower, double upper) {
        const double v = t.at(k, col(column + joint));
        return std::max(v - upper, lower - v) / std::max(std::abs(lower), std::abs(upper));
      };
      const std::pair<const char*, double> kinematic[] = {
          {"dq_des", excess("dq_des", limits.velocity_min[i], limits.velocity_max[i])},
          {"ddq_des", excess("ddq_des", limits.acceleration_min[i], limits.acceleration_max[i])},
          {"dddq_des", excess("dddq_des", limits.jerk_min[i], limits.jerk_max[i])}};
      for (const auto& [column, value] : kinematic) {
        if (value > w.kinematic) {
          w.kinematic = value;
          w.kinematic_where = "case " + std::to_string(w.torques.size()) + ", " + column + joint + " at t = " +
                              std::to_string(t.at(k, 0));
        }
      }
      for (const auto& [column, value] :
           {std::pair<const char*, double>{"tau", excess("tau", limits.torque_min[i], limits.torque_max[i])},
            {"dtau", excess("dtau", limits.torque_rate_min[i], limits.torque_rate_max[i])}}) {
        torque = std::max(torque, value);
        if (value > worst_torque) {
          worst_torque = value;
          worst_torque_where = "case " + std::to_string(w.torques.size()) + ", " + column + joint + " at t = " +
                           std::to_string(t.at(k, 0));
        }
      }
    }
    const auto b = [&](const char* name) { return t.at(k, col(name)); };
    if (!(b("du_min") <= 0 && b("du_max") >= 0 && b("ddu_min") < 0 && b("ddu_max") >= 0 && b("dddu_min") < 0 &&
          b("dddu_max") > 0 && std::isfinite(b("du_max")) && std::isfinite(b("ddu_min")))) {
      ++w.invalid;
    }
    if (k > 0 && t.at(k, u) < t.at(k - 1, u) - 1e-12 * s.path->length()) ++w.backward;
    if ((t.at(k, u) - t.at(k, u_d)) / s.path->length() > w.lead_share) {
      w.lead_share = (t.at(k, u) - t.at(k, u_d)) / s.path->length();
      w.lead_share_where = "case " + std::to_string(w.torques.size()) + " at t = " + std::to_string(t.at(k, 0));
    }
    if (t.at(k, u) - t.at(k, u_d) > w.lead) {
      w.lead = t.at(k, u) - t.at(k, u_d);
      w.lead_where = "case " + std::to_string(w.torques.size()) + " at t = " + std::to_string(t.at(k, 0));
    }
  }
  const double end_gap = std::abs(s.path->length() - t.at(t.row_count() - 1, u));
  for (std::size_t k = 0; k < t.row_count(); ++k) {
    if (t.at(k, u) >= (1 - 1e-3) * s.path->length()) {
      if (t.at(k, 0) + 0.5 <= s.header.duration && end_gap > 1e-9 * s.path->length()) {
        ++w.creep;
        w.creeping += " case " + std::to_string(w.torques.size()) + " (near u_f at t = " + std::to_string(t.at(k, 0)) +
                      ", u_f - u at the end " + std::to_string(end_gap) + ")";
      }
      break;
    }
  }
  const bool finished = end_gap <= 1e-9 * s.path->length();
  if (finished) ++w.finished;
  if (!held) ++w.unheld;
  const bool at_rest = t.at(t.row_count() - 1, du) <= 1e-9;
  const bool moving_at_end = !finished && !at_rest;
  if (moving_at_end) ++w.moving;
  if (!finished && at_rest && held) {
    ++w.unexplained;
    w.unexplained_where += " case " + std::to_string(w.torques.size()) + " (u_f - u at the end " + std::to_string(end_gap) + ")";
  }
  const test::Containment inside = test::containment(t);
  w.outside += inside.outside;
  w.undeclared += inside.undeclared;
  if (inside.undeclared > 0) {
    w.undeclared_where += " case " + std::to_string(w.torques.size()) + " (" + std::to_string(inside.undeclared) +
                          " from t = " + std::to_string(inside.first_undeclared_t) + ")";
  }
  w.torques.push_back(torque);
  w.flips.push_back(run.summary.jerk_sign_changes_per_second);
  return {moving_at_end, held};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// The scenario whose arm and limits a parameter stands for: an arm's name alone, its torque pair;
// otherwise the pair named (planar2-torque2x, iiwa7-torque4x: a jerk bound that is the TSS's own
// max_jerk near u_f, where the final stop of docs/tss.md#online applies).
std::string limits_stem(const std::string& param) {
  return param.find('-') == std::string::npos ? param + "-torque" : param;
}

class RandomPaths : public ::testing::TestWithParam<std::string> {};

TEST_P(RandomPaths, ProfileMethodKeepsItsPropertiesOnRandomSplines) {
  const std::filesystem::path file =
      std::filesystem::path(TSS_SOURCE_DIR "/scenarios/manipulator") / (limits_stem(GetParam()) + "-scaled.yaml");
  const scenario::ManipulatorScenario base = scenario::read_manipulator_scenario(scenario::load_yaml_file(file), file);
  const mjModel& model = *base.model;
  const Eigen::Index n = base.dof();
  std::mt19937_64 random(std::hash<std::string>{}(GetParam()) ^ 0x5eedULL);
  Worst w;
  for (int c = 0; c < kCasesPerArm; ++c) {
    std::vector<Eigen::VectorXd> waypoints(4, Eigen::VectorXd(n));
    for (auto& q : waypoints) {
      for (Eigen::Index i = 0; i < n; ++i) {
        const bool limited = model.jnt_limited[i] != 0;
        const double lo = limited ? model.jnt_range[2 * i] : -1.5, hi = limited ? model.jnt_range[2 * i + 1] : 1.5;
        const double mid = (lo + hi) / 2, half = (hi - lo) / 4;
        q[i] = std::uniform_real_distribution<double>(mid - half, mid + half)(random);
      }
    }
    scenario::ManipulatorScenario s = base;
    s.path = std::make_shared<path::SplinePath>(waypoints);
    const double travel = std::uniform_real_distribution<double>(0.4, 2.0)(random);
    s.time_law = std::make_shared<path::QuinticRestToRest>(s.path->length(), travel, 0.1);
    s.header.duration = 0.1 + 3 * travel + 1.5;
    s.initial = waypoints.front();
    s.limits = {};  // the limits at t = 0 throughout: no limit changes
    s.limits.add(0.0, base.limits.at(0));
    s.scaling_settings.method = ScalingMethod::profile;
    s.sensor.seed = random();
    const auto run = simulation::run_manipulator(s, simulation::make_trajectory_scaling(s));
    if (const RunEnd end = check_run(s, run, w); end.moving) {
      // Not finished: would the fastest uniform slow-down have (with kSettle to spare)?
      ++(end.held ? w.compared : w.compared_unheld);
      const auto uniform = simulation::fastest_uniform_slowdown(s);
      const bool uniform_finished = uniform && uniform->end_time + kSettle <= s.header.duration;
      if (uniform_finished && !end.held) ++w.slower_unheld;
      if (uniform_finished && end.held) {
        ++w.slower;
        char where[160];
        std::snprintf(where, sizeof where, " case %d (the uniform slow-down k = %.3f ends at %.3f s of %.3f s)", c,
                      uniform->slowdown, uniform->end_time, s.header.duration);
        w.slower_where += where;
      }
    }
  }
  std::printf("%s, %d random splines, profile method: kinematic excess at most %.3g (%s); u ahead of u_d at most "
              "%.3g (%s), %.3g of u_f at most (%s); backward steps %ld; invalid intervals %ld; outside the reported bounds %ld samples, %ld of them undeclared; finished %ld, still moving at the end %ld (the paths of %ld cannot be held at rest within the TSS's torque range somewhere), creeping %ld; slower than the uniform slow-down %ld of the %ld compared (on paths not held: %ld of %ld); torque or torque-rate "
              "excess median %.3g, max %.3g (%s; on paths not held %.3g, %s); jerk sign changes per second median %.1f, max %.1f\n",
              GetParam().c_str(), kCasesPerArm, w.kinematic, w.kinematic_where.c_str(), w.lead, w.lead_where.c_str(), w.lead_share, w.lead_share_where.c_str(), w.backward, w.invalid, w.outside, w.undeclared, w.finished, w.moving, w.unheld, w.creep, w.slower, w.compared, w.slower_unheld, w.compared_unheld,
              median(w.torques), w.torque, w.torque_where.c_str(), w.torque_unheld, w.torque_unheld_where.c_str(), median(w.flips), *std::max_element(w.flips.begin(), w.flips.end()));
  EXPECT_LE(w.kinematic, 1e-6) << w.kinematic_where;
  EXPECT_LE(w.lead_share, 1e-9) << w.lead_share_where;
  EXPECT_LE(w.torque, 0.01) << w.torque_where;
  EXPECT_EQ(w.backward, 0);
  EXPECT_EQ(w.invalid, 0);
  EXPECT_EQ(w.creep, 0) << w.creeping;
  EXPECT_EQ(w.slower, 0) << w.slower_where;
  EXPECT_EQ(w.unexplained, 0) << w.unexplained_where;
  EXPECT_EQ(w.undeclared, 0) << w.undeclared_where;
}

INSTANTIATE_TEST_SUITE_P(ThreeArms, RandomPaths,
                         ::testing::Values("planar2", "puma560", "iiwa7", "planar2-torque2x", "iiwa7-torque4x"));

}  // namespace
}  // namespace tss::scaling
