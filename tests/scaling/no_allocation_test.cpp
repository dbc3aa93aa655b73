// (v) TorqueAlongPathBuilder::build and BoundsEstimator::estimate allocate nothing once
// constructed. Eigen allocates with std::malloc, not operator new, so this program counts
// every malloc (support/malloc_counter.hpp).

#include <gtest/gtest.h>

#include <cstddef>
#include <random>

#include "checks.hpp"
#include "models.hpp"
#include "paths.hpp"
#include "scaling/bounds_estimator.hpp"
#include "support/malloc_counter.hpp"


namespace tss::scaling {
namespace {

template <class Model>
long allocations_per_run(Eigen::Index n, Model& model) {
  std::mt19937 rng(4);
  const JointLimits lim = test::random_limits(n, rng, 40);
  test::SinePath path{Eigen::VectorXd::Constant(n, 0.3), Eigen::VectorXd::Constant(n, 0.7),
                      Eigen::VectorXd::Constant(n, 1.4), Eigen::VectorXd::LinSpaced(n, 0, 2)};
  BoundsOptions options{10, 100, 1000, 1, 1};
  const BoundsEstimator estimator(n, options);
  TorqueAlongPathBuilder builder(n);
  test::Storage storage(n);
  auto& [t, p, st] = storage;
  double sink = 0;
  const long before = tss::test::malloc_calls.load();
  for (int k = 0; k < 200; ++k) {
    const double u = 0.01 * k, du = 0.02 * k, ddu = 1.0;
    path.at(u, p);
    st.q = p.f;
    st.dq = p.df * du;
    st.ddq = p.ddf * (du * du) + p.df * ddu;
    builder.build(p, du, ddu, st, model, t);
    const BoundsEstimate e = estimator.estimate(p, du, ddu, t, lim);
    sink += e.bounds.dx_max + e.bounds.ddx_min + e.bounds.dddx_max;
  }
  const long count = tss::test::malloc_calls.load() - before;
  EXPECT_TRUE(std::isfinite(sink));
  return count;
}

TEST(NoAllocation, TwoLinkArm) {
  test::TwoLinkArm arm;
  EXPECT_EQ(allocations_per_run(2, arm), 0);
}

TEST(NoAllocation, SixJoints) {
  test::SyntheticModel model(6, 1);
  EXPECT_EQ(allocations_per_run(6, model), 0);
}

// The counter does count: constructing the work storage allocates, and so would a
// temporary Eigen vector.
TEST(NoAllocation, CounterSeesConstruction) {
  long before = tss::test::malloc_calls.load();
  TorqueAlongPathBuilder builder(6);
  EXPECT_GT(tss::test::malloc_calls.load() - before, 0);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(6), y(6);
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(6, 6);
  before = tss::test::malloc_calls.load();
  y = M * x;  // aliasing-safe product: evaluates into a heap temporary
  EXPECT_GT(tss::test::malloc_calls.load() - before, 0);
  EXPECT_EQ(y.sum(), 6);
}

}  // namespace
}  // namespace tss::scaling
