// The table along the path (scaling/path_dynamics.hpp) on the controller's model takes M and h at
// three velocities per node in one call (ControllerDynamics::mass_and_bias_both_ways: one velocity
// pass, and a model copy whose geoms and sites are not placed; docs/tss.md#start-up-cost). Against
// the plain evaluation, MuJoCo's position stages, mj_comVel and mj_rne run for M and for h at 0,
// +f' and -f' each on a copy of the model of its own, at every node of every scaled manipulator
// scenario of the repository (planar2, PUMA 560, iiwa 7): every entry the same value (a signed
// zero aside; the largest relative difference is printed), and the path's f', f'' kept there.
// Made on two threads, each with a model copy of its own, the table is the one-thread table bit
// for bit, and the path it keeps at the nodes is the path's there; the speed profile on it with
// the velocity tops made apart (as the start-up makes them, on a thread of their own) is the
// profile made in one pass, bit for bit.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "mujoco_model/mujoco_ptr.hpp"
#include "scaling/path_dynamics.hpp"
#include "scaling/speed_profile.hpp"
#include "scenario/yaml_map.hpp"
#include "simulation/controller_dynamics.hpp"
#include "support/scenario_files.hpp"

namespace tss::test {
namespace {

// The controller's M^ and h^ (control/inverse_dynamics_controller.hpp) with every stage run on
// every call: the plant's model with the masses scaled as the controller scales them.
class PlainModel {
 public:
  PlainModel(const mjModel& plant, double mass_scale) : m_(mujoco_model::copy_model(plant)) {
    for (int b = 1; b < m_->nbody; ++b) {
      m_->body_mass[b] *= mass_scale;
      for (int k = 0; k < 3; ++k) m_->body_inertia[3 * b + k] *= mass_scale;
    }
    d_ = mujoco_model::make_data(*m_);
    mj_setConst(m_.get(), d_.get());
  }

  void evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, Eigen::MatrixXd& M, Eigen::VectorXd& h) {
    const std::size_t bytes = sizeof(double) * static_cast<std::size_t>(m_->nv);
    std::memcpy(d_->qpos, q.data(), bytes);
    std::memcpy(d_->qvel, dq.data(), bytes);
    mj_kinematics(m_.get(), d_.get());
    mj_comPos(m_.get(), d_.get());
    mj_crb(m_.get(), d_.get());
    mj_comVel(m_.get(), d_.get());
    mj_rne(m_.get(), d_.get(), 0, h.data());
    for (int i = 0; i < m_->nv; ++i) h[i] += m_->dof_damping[i] * dq[i];
    mj_fullM(m_.get(), M.data(), d_->qM);
  }

 private:
  mujoco_model::ModelPtr m_;
  mujoco_model::DataPtr d_;
};

TEST(PathDynamicsTable, LeanEvaluationGivesThePlainEvaluationsValues) {
  double worst = 0;
  long differing = 0, entries = 0;
  std::set<std::string> arms;
  for (const std::filesystem::path& file : testing::scaled_scenario_files()) {
    const auto s = scenario::read_manipulator_scenario(scenario::load_yaml_file(file), file);
    const std::string name = file.filename().string();
    arms.insert(name.substr(0, name.find('-')));
    const Eigen::Index n = s.dof();
    const int intervals = s.scaling_settings.profile_intervals;
    simulation::ControllerDynamics fast(*s.model, s.controller);
    PlainModel plain(*s.model, s.controller.mass_scale);
    const scaling::PathDynamicsTable table(*s.path, fast, intervals);
    scaling::PathTorque t(n);
    path::PathPoint p(n);
    Eigen::MatrixXd M(n, n);
    Eigen::VectorXd g(n), h_forward(n), h_backward(n);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    for (int i = 0; i <= intervals; ++i) {
      s.path->evaluate(table.node(i), p);
      plain.evaluate(p.f, zero, M, g);
      plain.evaluate(p.f, p.df, M, h_forward);
      plain.evaluate(p.f, -p.df, M, h_backward);
      const Eigen::VectorXd a = M * p.df, b = M * p.ddf + (h_forward + h_backward) / 2 - g,
                            d = (h_forward - h_backward) / 2;
      table.at_node(i, t);
      // The path at the node as the speed profile reads it from the table.
      differing += (table.df_at_node(i).array() != p.df.array()).count() +
                   (table.ddf_at_node(i).array() != p.ddf.array()).count();
      using Entry = std::pair<const Eigen::VectorXd*, const Eigen::VectorXd*>;
      for (const auto& [value, expected] : {Entry{&t.a, &a}, Entry{&t.b, &b}, Entry{&t.d, &d}, Entry{&t.c, &g}}) {
        for (Eigen::Index j = 0; j < n; ++j) {
          ++entries;
          const double x = (*value)[j], y = (*expected)[j];
          if (x == y) continue;
          ++differing;
          worst = std::max(worst, std::abs(x - y) / std::max(std::abs(x), std::abs(y)));
        }
      }
    }
  }
  std::printf("[ table    ] %ld entries, %ld differ, largest relative difference %.3g\n", entries, differing, worst);
  EXPECT_EQ(arms, (std::set<std::string>{"iiwa7", "planar2", "puma560"}));
  EXPECT_EQ(differing, 0);
}

bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

TEST(PathDynamicsTable, TwoThreadsGiveTheOneThreadTable) {
  long differing = 0, tables = 0;
  for (const std::filesystem::path& file : testing::scaled_scenario_files()) {
    const auto s = scenario::read_manipulator_scenario(scenario::load_yaml_file(file), file);
    const Eigen::Index n = s.dof();
    // The scenario's intervals and the TSS issue's 4000 (blocks of nodes left over at the end).
    for (const int intervals : {s.scaling_settings.profile_intervals, 4000}) {
      ++tables;
      simulation::ControllerDynamics one(*s.model, s.controller), first(*s.model, s.controller),
          second(*s.model, s.controller);
      const std::array<scaling::DynamicsModel*, 2> models{&first, &second};
      const scaling::PathDynamicsTable alone(*s.path, one, intervals), split(*s.path, models, intervals);
      scaling::PathTorque t_alone(n), t_split(n);
      path::PathPoint kept(n), p(n);
      for (int i = 0; i <= intervals; ++i) {
        s.path->evaluate(split.node(i), p);
        split.point_at_node(i, kept);
        differing += !same_bits(kept.f, p.f) + !same_bits(kept.df, p.df) + !same_bits(kept.ddf, p.ddf) +
                     !same_bits(kept.dddf, p.dddf);
        // At the node and a third of the way to the next one (the slopes too).
        for (const double u : {split.node(i), split.node(i) + split.spacing() / 3}) {
          alone.evaluate(u, t_alone);
          split.evaluate(u, t_split);
          for (const auto& [x, y] : {std::pair{&t_alone.a, &t_split.a}, std::pair{&t_alone.b, &t_split.b},
                                     std::pair{&t_alone.d, &t_split.d}, std::pair{&t_alone.c, &t_split.c},
                                     std::pair{&t_alone.da, &t_split.da}, std::pair{&t_alone.db, &t_split.db},
                                     std::pair{&t_alone.dd, &t_split.dd}, std::pair{&t_alone.dc, &t_split.dc}}) {
            differing += !same_bits(*x, *y);
          }
        }
      }
    }
  }
  EXPECT_EQ(tables, 40);
  EXPECT_EQ(differing, 0);
}

TEST(SpeedProfile, VelocityTopsMadeApartGiveTheSameProfile) {
  long differing = 0, profiles = 0;
  for (const std::filesystem::path& file : testing::scaled_scenario_files()) {
    const auto s = scenario::read_manipulator_scenario(scenario::load_yaml_file(file), file);
    simulation::ControllerDynamics model(*s.model, s.controller);
    const scaling::PathDynamicsTable table(*s.path, model, s.scaling_settings.profile_intervals);
    const scaling::JointLimits& limits = s.limits.at(0.0);
    const scaling::BoundsOptions& b = s.scaling_settings.bounds;
    const scaling::ProfileOptions options{s.scaling_settings.profile_margin, b.max_speed, b.max_acceleration};
    // No ceiling, and one that binds on part of the path.
    const auto nodes = static_cast<std::size_t>(table.intervals()) + 1;
    for (const double ceiling : {std::numeric_limits<double>::infinity(), 1.0}) {
      ++profiles;
      const std::vector<double> ceilings(nodes, ceiling);
      scaling::SpeedProfile in_one, apart;
      in_one.compute(*s.path, table, limits, ceilings, options);
      apart.compute(table, limits, ceilings, scaling::SpeedProfile::velocity_tops(*s.path, table, limits), options);
      const std::vector<double>&x = in_one.squared_speed(), &y = apart.squared_speed();
      differing += x.size() != y.size() || std::memcmp(x.data(), y.data(), sizeof(double) * x.size()) != 0;
    }
  }
  EXPECT_EQ(profiles, 40);
  EXPECT_EQ(differing, 0);
}

}  // namespace
}  // namespace tss::test
