// The TOPP-RA oracle (scaling/toppra.hpp): closed-form times on a line, feasibility and
// optimality checks on the two-link arm, random splines on the arm and on the synthetic model,
// and the oracle's times on the MuJoCo arms' scenarios.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <random>
#include <tuple>

#include <gtest/gtest.h>

#include "path/line_path.hpp"
#include "path/spline_path.hpp"
#include "scaling/models.hpp"
#include "scaling/toppra.hpp"
#include "scenario/manipulator_scenario.hpp"
#include "scenario/yaml_map.hpp"
#include "simulation/controller_dynamics.hpp"
#include "simulation/manipulator_run.hpp"
#include "simulation/trajectory_scaling.hpp"

namespace tss::test {
namespace {

using namespace scaling;

constexpr double kInf = std::numeric_limits<double>::infinity();

// m q'' + D q' = tau: a point mass with viscous damping, no gravity.
class DampedMass final : public scaling::DynamicsModel {
 public:
  DampedMass(double mass, double damping) : m_(mass), d_(damping) {}
  Eigen::Index dof() const override { return 1; }
  void mass_matrix(const Eigen::VectorXd&, Eigen::MatrixXd& M) override { M(0, 0) = m_; }
  void bias(const Eigen::VectorXd&, const Eigen::VectorXd& dq, Eigen::VectorXd& h) override { h[0] = d_ * dq[0]; }
  void inverse_dynamics(const Eigen::VectorXd&, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
                        Eigen::VectorXd& tau) override {
    tau[0] = m_ * ddq[0] + d_ * dq[0];
  }

 private:
  double m_, d_;
};

scaling::JointLimits unlimited(Eigen::Index n) {
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(n, -kInf), hi = Eigen::VectorXd::Constant(n, kInf);
  return {lo, hi, lo, hi, lo, hi, lo, hi, lo, hi};
}

Eigen::VectorXd scalar(double v) { return Eigen::VectorXd::Constant(1, v); }

path::LinePath line_1d(double length) { return path::LinePath(scalar(0), scalar(length)); }

double relative_error(double value, double exact) { return std::abs(value - exact) / exact; }

TEST(Toppra, DoubleIntegratorBangBangConverges) {
  const double L = 1.5, A = 2;
  DampedMass mass(1, 0);
  auto limits = unlimited(1);
  limits.acceleration_min = scalar(-A);
  limits.acceleration_max = scalar(A);
  const path::LinePath p = line_1d(L);
  const double exact = 2 * std::sqrt(L / A);
  // Measured: exact to 1e-11 at every N (x = 2 A u and 2 A (L - u) are linear in u, the grid's
  // own form, and the switch at L / 2 is a grid point for even N); N = 101 puts it between two.
  for (const std::size_t n : {101u, 500u, 2000u}) {
    const ToppraResult r = toppra(p, mass, limits, n);
    ASSERT_EQ(r.status, ToppraStatus::ok);
    const double error = relative_error(r.time, exact);
    std::printf("double integrator, N = %zu: time %.8f s, exact %.8f s, relative error %.2e\n", n, r.time, exact,
                error);
    EXPECT_LE(error, 1e-3) << n;
  }

  // Asymmetric: accelerate at A1, brake at A2; v*^2 = 2 A1 d1 = 2 A2 d2, d1 + d2 = L, so
  // t = v* (1/A1 + 1/A2) = sqrt(2 L (1/A1 + 1/A2)).
  const double A1 = 3, A2 = 1;
  limits.acceleration_min = scalar(-A2);
  limits.acceleration_max = scalar(A1);
  const ToppraResult r = toppra(p, mass, limits);
  ASSERT_EQ(r.status, ToppraStatus::ok);
  EXPECT_LE(relative_error(r.time, std::sqrt(2 * L * (1 / A1 + 1 / A2))), 1e-3) << r.time;
  EXPECT_EQ(r.time, r.time_relaxed);  // no damping: one exact pass
}

// A point mass with Coulomb friction F sat(q' / v), which the commanded torque carries: it
// accelerates at (tau - F) / m and brakes at (tau + F) / m (the friction helps the brake).
class FrictionMass final : public scaling::DynamicsModel {
 public:
  FrictionMass(double mass, double friction, double velocity) : m_(mass) {
    friction_.torque = scalar(friction);
    friction_.velocity = velocity;
  }
  Eigen::Index dof() const override { return 1; }
  void mass_matrix(const Eigen::VectorXd&, Eigen::MatrixXd& M) override { M(0, 0) = m_; }
  void bias(const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& h) override { h[0] = 0; }
  void inverse_dynamics(const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd& ddq,
                        Eigen::VectorXd& tau) override {
    tau[0] = m_ * ddq[0];
  }
  const CoulombFriction* joint_friction() const override { return &friction_; }

 private:
  double m_;
  CoulombFriction friction_;
};

TEST(Toppra, CoulombFrictionSlowsTheStartAndHelpsTheBrake) {
  const double L = 1.5, m = 2, tau = 10, F = 4;
  auto limits = unlimited(1);
  limits.torque_min = scalar(-tau);
  limits.torque_max = scalar(tau);
  const path::LinePath p = line_1d(L);
  const double a1 = (tau - F) / m, a2 = (tau + F) / m;
  const double exact = std::sqrt(2 * L * (1 / a1 + 1 / a2));
  // (The friction ramps up over q' < v: 1e-4 rad/s costs the start a few microseconds.)
  FrictionMass model(m, F, 1e-4);
  for (const std::size_t n : {2000u, 20000u}) {
    const ToppraResult r = toppra(p, model, limits, n);
    ASSERT_EQ(r.status, ToppraStatus::ok);
    const double error = relative_error(r.time, exact);
    std::printf("mass with Coulomb friction, N = %zu: time %.8f s (relaxed %.8f s), exact %.8f s, relative "
                "error %.2e\n", n, r.time, r.time_relaxed, exact, error);
    // The grid's own error, below the exact time: the first interval takes u'' at rest, where the
    // friction is 0 (constraints hold at the grid points only), tau / m instead of a1: it reaches
    // x1 = 2 delta tau / m in 2 delta / sqrt(x1) instead of sqrt(x1) / a1 (measured 0.94 % of
    // the time at N = 2000, 0.30 % at 20000; that estimate 0.97 % and 0.31 %).
    const double delta = L / static_cast<double>(n), x1 = 2 * delta * tau / m;
    const double head_start = std::sqrt(x1) / a1 - 2 * delta / std::sqrt(x1);
    EXPECT_LE(r.time, exact * (1 + 1e-6));
    EXPECT_LE(exact - r.time, 1.05 * head_start) << n;
    EXPECT_LE(r.time_relaxed, r.time);
    // Without the friction the same mass and limit: sqrt(4 L m / tau), faster.
    EXPECT_GT(r.time, 1.05 * std::sqrt(4 * L * m / tau));
    // The profile holds the torque with the friction on every grid point.
    EXPECT_LE(profile_excess(p, model, limits, r, Sampling::grid_points), 1e-9);
  }
}

TEST(Toppra, VelocityLimitGivesTheTrapezoid) {
  const double L = 1.5, A = 2, V = 1;  // V^2 / A < L: the speed limit is reached
  DampedMass mass(1, 0);
  auto limits = unlimited(1);
  limits.acceleration_min = scalar(-A);
  limits.acceleration_max = scalar(A);
  // Moving towards negative q: the lower velocity limit is the one in force.
  limits.velocity_min = scalar(-V);
  limits.velocity_max = scalar(0.5 * V);
  const path::LinePath p(scalar(0), scalar(-L));
  const ToppraResult r = toppra(p, mass, limits);
  ASSERT_EQ(r.status, ToppraStatus::ok);
  EXPECT_LE(relative_error(r.time, L / V + V / A), 1e-3) << r.time;
}

// m v' = T - D v accelerating, m v' = -T - D v braking: the distances to and from the switch
// speed v* are (m/D)(-v - (T/D) ln(1 - D v/T)) and (m/D)(v - (T/D) ln(1 + D v/T)).
double damped_bang_bang_time(double m, double D, double T, double L) {
  const auto distance = [&](double v) {
    return m / D * (-v - T / D * std::log1p(-D * v / T)) + m / D * (v - T / D * std::log1p(D * v / T));
  };
  double lo = 0, hi = T / D;
  for (int k = 0; k < 200; ++k) ((distance(0.5 * (lo + hi)) < L) ? lo : hi) = 0.5 * (lo + hi);
  const double v = lo;
  return -m / D * std::log1p(-D * v / T) + m / D * std::log1p(D * v / T);
}

TEST(Toppra, DampingIsHandledConservativelyAndTightly) {
  const double m = 2, D = 3, T = 10, L = 1.5;
  DampedMass mass(m, D);
  auto limits = unlimited(1);
  limits.torque_min = scalar(-T);
  limits.torque_max = scalar(T);
  const path::LinePath p = line_1d(L);
  const ToppraResult r = toppra(p, mass, limits);
  ASSERT_EQ(r.status, ToppraStatus::ok);
  const double exact = damped_bang_bang_time(m, D, T, L);
  std::printf("damped mass: time %.8f s, relaxed %.8f s, exact %.8f s\n", r.time, r.time_relaxed, exact);
  // Measured: 1.15699 s against the exact 1.15798 s (-8.5e-4; -2.0e-3 at N = 500, -2.5e-4 at
  // N = 8000: the grid checks the torque at the start of each interval, where the damping torque
  // of an accelerating mass is least, so the grid is optimistic by O(1/N)). Relaxed: 1.03617 s.
  EXPECT_LE(relative_error(r.time, exact), 1e-3);
  EXPECT_LE(r.time_relaxed, r.time);
  EXPECT_LE(profile_excess(p, mass, limits, r, Sampling::grid_points), 1e-12);
}

scaling::JointLimits arm_limits() {
  scaling::JointLimits l;
  l.velocity_max = Eigen::Vector2d(6, 8);
  l.acceleration_max = Eigen::Vector2d(60, 80);
  l.torque_max = Eigen::Vector2d(30, 10);
  l.jerk_max = l.torque_rate_max = Eigen::Vector2d(kInf, kInf);
  l.velocity_min = -l.velocity_max;
  l.acceleration_min = -l.acceleration_max;
  l.torque_min = -l.torque_max;
  l.jerk_min = l.torque_rate_min = -l.jerk_max;
  return l;
}

// Integrates u'' = ü_i (constant on each u interval) from rest in time, explicitly with step dt,
// until u reaches the last grid point before u_f (at the stop itself a position error e moves the
// time by sqrt(2 e / |ü|), too ill-conditioned to compare). Returns it and the oracle's sum to there.
std::pair<double, double> integrated_time(const ToppraResult& r, double dt) {
  const std::size_t n = r.ddu.size();
  const double delta = r.u.back() / static_cast<double>(n);
  double u = 0, v = 0, t = 0;
  while (u < r.u[n - 1]) {
    const double a = r.ddu[std::min(n - 1, static_cast<std::size_t>(u / delta))];
    u += v * dt + 0.5 * a * dt * dt;
    v += a * dt;
    t += dt;
  }
  double sum = 0;
  for (std::size_t i = 0; i + 1 < n; ++i) sum += 2 * delta / (std::sqrt(r.x[i]) + std::sqrt(r.x[i + 1]));
  return {t, sum};
}

TEST(Toppra, TwoLinkArmProfileIsFeasibleAndTimeOptimal) {
  scaling::test::TwoLinkArm arm;
  const path::SplinePath p({Eigen::Vector2d(-1.0, 0.8), Eigen::Vector2d(0.2, -0.3), Eigen::Vector2d(0.9, 0.6)});
  const auto limits = arm_limits();
  const ToppraResult r = toppra(p, arm, limits);
  ASSERT_EQ(r.status, ToppraStatus::ok);
  const double grid = profile_excess(p, arm, limits, r, Sampling::grid_points);
  const double mid = profile_excess(p, arm, limits, r, Sampling::midpoints);
  const auto [t_int, t_sum] = integrated_time(r, 1e-6);
  std::printf("two-link arm: time %.6f s; to the last grid point integrated %.7f s, summed %.7f s; "
              "excess at grid points %.2e, at midpoints %.2e\n",
              r.time, t_int, t_sum, grid, mid);
  EXPECT_LE(grid, 1e-6);
  EXPECT_LE(mid, 0.01);  // measured: 1.4e-3 of a limit between grid points at N = 2000
  EXPECT_LE(relative_error(t_int, t_sum), 1e-4);  // measured: 1.2e-5
  for (std::size_t i = 0; i < r.x.size(); ++i) {
    EXPECT_LE(r.x[i], r.x_controllable[i] * (1 + 1e-12)) << i;
    EXPECT_LE(r.x_controllable[i], r.x_max_velocity[i] * (1 + 1e-12)) << i;
  }

  // 1 % faster uniformly (x and ü times 1.01^2) breaks some limit: the profile is tight.
  ToppraResult faster = r;
  for (double& x : faster.x) x *= 1.01 * 1.01;
  for (double& a : faster.ddu) a *= 1.01 * 1.01;
  EXPECT_GT(profile_excess(p, arm, limits, faster, Sampling::grid_points), 0.005);

  // The grid converges: half the points change the time little.
  const ToppraResult coarse = toppra(p, arm, limits, 1000);
  ASSERT_EQ(coarse.status, ToppraStatus::ok);
  EXPECT_LE(relative_error(coarse.time, r.time), 1e-3);
}

TEST(Toppra, GravityBeyondATorqueLimitIsInfeasible) {
  scaling::test::TwoLinkArm arm;
  auto limits = arm_limits();
  limits.torque_max[0] = 5;  // holding link 1 horizontal takes 23 N m
  limits.torque_min[0] = -5;
  const path::LinePath p(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.3, 0.2));
  const ToppraResult r = toppra(p, arm, limits);
  EXPECT_NE(r.status, ToppraStatus::ok);
  EXPECT_TRUE(r.x.empty());
}

std::vector<Eigen::VectorXd> random_waypoints(std::mt19937& rng, Eigen::Index n) {
  std::uniform_real_distribution<double> q(-1.5, 1.5);
  std::vector<Eigen::VectorXd> w(4, Eigen::VectorXd(n));
  for (auto& v : w) {
    for (Eigen::Index j = 0; j < n; ++j) v[j] = q(rng);
  }
  return w;
}

scaling::JointLimits random_limits(std::mt19937& rng, Eigen::Index n, double torque_floor) {
  std::uniform_real_distribution<double> r(1, 3);
  scaling::JointLimits l = unlimited(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    l.velocity_max[j] = 2 * r(rng);
    l.velocity_min[j] = -2 * r(rng);
    l.acceleration_max[j] = 20 * r(rng);
    l.acceleration_min[j] = -20 * r(rng);
    l.torque_max[j] = torque_floor * r(rng);
    l.torque_min[j] = -torque_floor * r(rng);
  }
  return l;
}

void expect_valid(const path::Path& p, scaling::DynamicsModel& model, const scaling::JointLimits& limits,
                  const ToppraResult& r, double& worst_midpoint, const char* what, int seed) {
  ASSERT_EQ(r.status, ToppraStatus::ok) << what << " " << seed;
  EXPECT_TRUE(std::isfinite(r.time) && r.time > 0) << what << " " << seed;
  EXPECT_LE(profile_excess(p, model, limits, r, Sampling::grid_points), 1e-6) << what << " " << seed;
  for (std::size_t i = 0; i < r.x.size(); ++i) {
    ASSERT_LE(r.x[i], r.x_controllable[i] * (1 + 1e-12)) << what << " " << seed << " at " << i;
  }
  worst_midpoint = std::max(worst_midpoint, profile_excess(p, model, limits, r, Sampling::midpoints));
}

TEST(Toppra, RandomSplinesOnBothModels) {
  double worst_midpoint = -kInf;
  for (int seed = 0; seed < 30; ++seed) {
    std::mt19937 rng(static_cast<unsigned>(seed));
    scaling::test::TwoLinkArm arm;
    const path::SplinePath p(random_waypoints(rng, 2));
    const auto limits = random_limits(rng, 2, 24);  // gravity: up to 23.1 and 5.9 N m
    expect_valid(p, arm, limits, toppra(p, arm, limits), worst_midpoint, "arm", seed);
  }
  for (int seed = 0; seed < 25; ++seed) {
    std::mt19937 rng(static_cast<unsigned>(100 + seed));
    const Eigen::Index n = 2 + seed % 5;
    scaling::test::SyntheticModel model(n, static_cast<unsigned>(seed));
    const path::SplinePath p(random_waypoints(rng, n));
    const auto limits = random_limits(rng, n, 6);  // gravity: |g_i| < 5
    expect_valid(p, model, limits, toppra(p, model, limits), worst_midpoint, "synthetic", seed);
  }
  // Measured at N = 2000: up to 7.3e-2 of a limit at interval midpoints (typically 2e-3 to 2e-2),
  // always next to a point where the profile touches the maximum-velocity curve and ü chatters
  // (e.g. +66, -183, +72 u/s^2 on three consecutive intervals): the constraints hold at grid points only.
  std::printf("random splines: largest excess at interval midpoints %.2e of a limit\n", worst_midpoint);
}

// The scenario's velocity, acceleration and torque limits; no jerk or torque rate limit.
scaling::JointLimits to_vectors(const scaling::JointLimits& in) {
  scaling::JointLimits out = unlimited(in.velocity_min.size());
  out.velocity_min = in.velocity_min;
  out.velocity_max = in.velocity_max;
  out.acceleration_min = in.acceleration_min;
  out.acceleration_max = in.acceleration_max;
  out.torque_min = in.torque_min;
  out.torque_max = in.torque_max;
  return out;
}

scenario::ManipulatorScenario load(const char* name) {
  const auto file = std::filesystem::path(TSS_SOURCE_DIR "/scenarios/manipulator") / name;
  return scenario::read_manipulator_scenario(scenario::load_yaml_file(file), file);
}

// Time from the start of motion until u is within a fraction `within` of u_f (the trace's u
// column): the TSS's u creeps up to u_f at the end, so the fraction matters.
double motion_time(const io::Trace& t, double u_f, double within) {
  const std::size_t u = t.column_index("u");
  double start = -1;
  for (std::size_t k = 0; k < t.row_count(); ++k) {
    if (start < 0 && t.at(k, u) > 0) start = t.at(k, 0);
    if (t.at(k, u) >= u_f * (1 - within)) return t.at(k, 0) - start;
  }
  return kInf;
}

TEST(Toppra, MujocoArms) {
  struct Case {
    const char* file;
    double travel_time;  // [s] of the scenario's quintic law
  };
  for (const Case c : {Case{"planar2-line.yaml", 2.0}, Case{"planar2-torque-scaled.yaml", 0.4},
                       Case{"puma560-torque-scaled.yaml", 1.2}}) {
    const auto s = load(c.file);
    simulation::ControllerDynamics model(*s.model, s.controller);
    const auto limits = to_vectors(s.limits.at(0));
    const ToppraResult r = toppra(*s.path, model, limits);
    ASSERT_EQ(r.status, ToppraStatus::ok) << c.file;
    const double grid = profile_excess(*s.path, model, limits, r, Sampling::grid_points);
    const double mid = profile_excess(*s.path, model, limits, r, Sampling::midpoints);
    EXPECT_LE(grid, 1e-6) << c.file;
    std::printf("%s: oracle time %.4f s (relaxed %.4f s), law %.2f s; excess at grid points %.2e, midpoints %.2e\n",
                c.file, r.time, r.time_relaxed, c.travel_time, grid, mid);
    if (s.scaling) {
      // The TSS also keeps jerk and torque rate, so it can only be slower (its torque tolerance aside).
      const auto run = simulation::run_manipulator(s, simulation::make_trajectory_scaling(s));
      // Measured: planar2-torque 0.448 s to 1 %, 0.496 s to 1e-5 (oracle 0.398 s); puma560-torque
      // 1.072 s and 1.186 s (oracle 0.697 s with the joints' friction, 0.668 s without; relaxed
      // 0.625 s; the law asks 1.2 s).
      const double tss = motion_time(run.trace, s.path->length(), 1e-5);
      std::printf("%s: TSS motion time to within 1 %% of u_f %.4f s, to within 1e-5 %.4f s\n", c.file,
                  motion_time(run.trace, s.path->length(), 0.01), tss);
      EXPECT_GE(tss, r.time_relaxed) << c.file;
    } else {
      // The law keeps these limits (planar2-line is feasible), so no motion is faster than the oracle's.
      EXPECT_LE(r.time_relaxed, c.travel_time) << c.file;
    }
  }
}

}  // namespace
}  // namespace tss::test
