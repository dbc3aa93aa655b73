// Cost of the TSS bounds estimator per control period (docs/manipulator.md#trajectory-scaling-reactive-method): estimate() alone, and
// TorqueAlongPathBuilder::build() + estimate() with a hand-written model (the 2-link arm
// for 2 joints, a synthetic SPD model for 6; a MuJoCo model costs more per evaluation).
// The states cycle through 256 precomputed samples of a curved path at varying speeds, so
// some are capped or infeasible, as in a run.

#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <vector>

#include "checks.hpp"
#include "models.hpp"
#include "paths.hpp"
#include "scaling/bounds_estimator.hpp"

namespace {

using namespace tss::scaling;

struct Sample {
  PathPoint path;
  ControllerState state;
  TorqueAlongPath torque;
  double du, ddu;
};

struct Setup {
  std::unique_ptr<DynamicsModel> model;
  JointLimits limits;
  std::vector<Sample> samples;

  explicit Setup(Eigen::Index n) {
    if (n == 2) {
      model = std::make_unique<test::TwoLinkArm>();
    } else {
      model = std::make_unique<test::SyntheticModel>(n, 7);
    }
    std::mt19937 rng(11);
    limits = test::random_limits(n, rng, 40);
    test::SinePath path{Eigen::VectorXd::Constant(n, 0.3), Eigen::VectorXd::Constant(n, 0.7),
                        Eigen::VectorXd::LinSpaced(n, 1, 2), Eigen::VectorXd::LinSpaced(n, 0, 2)};
    TorqueAlongPathBuilder builder(n);
    std::uniform_real_distribution<double> uni(0, 1);
    for (int k = 0; k < 256; ++k) {
      Sample s;
      s.path.resize(n);
      s.state.resize(n);
      s.torque.resize(n);
      s.du = 2 * uni(rng);
      s.ddu = 4 * uni(rng) - 2;
      path.at(0.05 * k, s.path);
      s.state.q = s.path.f;
      s.state.dq = s.path.df * s.du;
      s.state.ddq = s.path.ddf * (s.du * s.du) + s.path.df * s.ddu;
      builder.build(s.path, s.du, s.ddu, s.state, *model, s.torque);
      samples.push_back(std::move(s));
    }
  }
};

const BoundsOptions options{10, 100, 1000, 1, 1};

void BM_Estimate(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  Setup setup(n);
  const BoundsEstimator estimator(n, options);
  std::size_t k = 0;
  for (auto _ : state) {
    const Sample& s = setup.samples[k++ & 255];
    benchmark::DoNotOptimize(estimator.estimate(s.path, s.du, s.ddu, s.torque, setup.limits));
  }
}

void BM_BuildAndEstimate(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  Setup setup(n);
  const BoundsEstimator estimator(n, options);
  TorqueAlongPathBuilder builder(n);
  TorqueAlongPath torque;
  torque.resize(n);
  std::size_t k = 0;
  for (auto _ : state) {
    const Sample& s = setup.samples[k++ & 255];
    builder.build(s.path, s.du, s.ddu, s.state, *setup.model, torque);
    benchmark::DoNotOptimize(estimator.estimate(s.path, s.du, s.ddu, torque, setup.limits));
  }
}

BENCHMARK(BM_Estimate)->Arg(2)->Arg(6)->Repetitions(10)->ReportAggregatesOnly(true);
BENCHMARK(BM_BuildAndEstimate)->Arg(2)->Arg(6)->Repetitions(10)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
