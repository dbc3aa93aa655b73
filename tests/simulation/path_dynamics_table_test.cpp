// The table along the path (scaling/path_dynamics.hpp) on the controller's model takes M and h at
// three velocities per node in one call (ControllerDynamics::mass_and_bias_both_ways, one velocity
// pass; docs/tss.md#start-up-cost). Against the plain evaluation, M from mass_matrix and h from
// bias at 0, +f' and -f' on a model of its own, at every node of every scaled manipulator
// scenario of the repository (planar2, PUMA 560, iiwa 7): every entry the same value (a signed
// zero aside; the largest relative difference is printed).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "scaling/path_dynamics.hpp"
#include "scenario/yaml_map.hpp"
#include "simulation/controller_dynamics.hpp"
#include "support/scenario_files.hpp"

namespace tss::test {
namespace {

TEST(PathDynamicsTable, OneVelocityPassGivesThePlainEvaluationsValues) {
  double worst = 0;
  long differing = 0, entries = 0;
  std::set<std::string> arms;
  for (const auto& entry : std::filesystem::directory_iterator(testing::source_dir() / "scenarios/manipulator")) {
    const std::string name = entry.path().filename().string();
    if (name.size() < 12 || name.substr(name.size() - 12) != "-scaled.yaml") continue;
    const auto s = scenario::read_manipulator_scenario(scenario::load_yaml_file(entry.path()), entry.path());
    arms.insert(name.substr(0, name.find('-')));
    const Eigen::Index n = s.dof();
    const int intervals = s.scaling_settings.profile_intervals;
    simulation::ControllerDynamics fast(*s.model, s.controller), plain(*s.model, s.controller);
    const scaling::PathDynamicsTable table(*s.path, fast, intervals);
    scaling::PathTorque t(n);
    path::PathPoint p(n);
    Eigen::MatrixXd M(n, n);
    Eigen::VectorXd g(n), h_forward(n), h_backward(n);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    for (int i = 0; i <= intervals; ++i) {
      s.path->evaluate(table.node(i), p);
      plain.mass_matrix(p.f, M);
      plain.bias(p.f, zero, g);
      plain.bias(p.f, p.df, h_forward);
      plain.bias(p.f, -p.df, h_backward);
      const Eigen::VectorXd a = M * p.df, b = M * p.ddf + (h_forward + h_backward) / 2 - g,
                            d = (h_forward - h_backward) / 2;
      table.at_node(i, t);
      using Entry = std::pair<const Eigen::VectorXd*, const Eigen::VectorXd*>;
      for (const auto& [value, expected] : {Entry{&t.a, &a}, Entry{&t.b, &b}, Entry{&t.d, &d}, Entry{&t.c, &g}}) {
        for (Eigen::Index j = 0; j < n; ++j) {
          ++entries;
          const double x = (*value)[j], y = (*expected)[j];
          if (x == y) continue;
          ++differing;
          worst = std::max(worst, std::abs(x - y) / std::max(std::abs(y), 1e-300));
        }
      }
    }
  }
  std::printf("[ table    ] %ld entries, %ld differ, largest relative difference %.3g\n", entries, differing, worst);
  EXPECT_EQ(arms, (std::set<std::string>{"iiwa7", "planar2", "puma560"}));
  EXPECT_EQ(differing, 0);
}

}  // namespace
}  // namespace tss::test
