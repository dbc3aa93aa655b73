// The inverse dynamics controller: the law of docs/manipulator.md#inverse-dynamics-controller on its own model, saturation, the
// mass-scale model error, and the torque written along the path (tau = a u'' + b).

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "control/inverse_dynamics_controller.hpp"
#include "path/spline_path.hpp"
#include "support/scenario_files.hpp"

namespace tss {
namespace {

using control::InverseDynamicsController;

struct Puma {
  mujoco_model::ModelPtr model = mujoco_model::load_model(testing::model_path("puma560"));
  control::ControllerSettings settings = [] {
    control::ControllerSettings s;
    s.kp.assign(6, 900.0);
    s.kd.assign(6, 60.0);
    return s;
  }();
};

Eigen::VectorXd pose(std::initializer_list<double> v) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (const double x : v) q[i++] = x;
  return q;
}

TEST(Controller, ComputesTheInverseDynamicsLaw) {
  Puma puma;
  InverseDynamicsController controller(*puma.model, puma.settings);
  const Eigen::VectorXd q = pose({0.1, 1.2, -1.0, 0.3, 0.5, -0.2});
  const Eigen::VectorXd dq = pose({0.2, -0.1, 0.3, 0.5, -0.4, 0.1});
  path::JointReference desired(6);
  desired.q = q + pose({1e-3, -2e-3, 1e-3, 0, 1e-3, -1e-3});
  desired.dq = dq + pose({0.01, 0, -0.02, 0.01, 0, 0.01});
  desired.ddq = pose({0.5, -0.3, 0.2, 1.0, -1.0, 0.5});
  Eigen::VectorXd tau(6), h(6);
  Eigen::MatrixXd M(6, 6);
  controller.compute(desired, q, dq, tau);
  controller.dynamics(q, dq, M, h);
  const Eigen::VectorXd expected =
      M * (desired.ddq + 60.0 * (desired.dq - dq) + 900.0 * (desired.q - q)) + h;
  EXPECT_LT((tau - expected).cwiseAbs().maxCoeff(), 1e-10);
  // h includes the model's viscous damping on top of MuJoCo's bias torque.
  Eigen::VectorXd h0(6);
  controller.dynamics(q, Eigen::VectorXd::Zero(6), M, h0);
  EXPECT_GT((h - h0).norm(), 0.1);
  // M is symmetric positive definite.
  EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 0);
}

TEST(Controller, SaturatesAtTheActuatorLimits) {
  Puma puma;
  InverseDynamicsController controller(*puma.model, puma.settings);
  path::JointReference desired(6);
  desired.q = pose({2, 1.5, 2, 3, 1.5, 3});  // far away: the feedback asks for huge torques
  Eigen::VectorXd tau(6);
  controller.compute(desired, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), tau);
  EXPECT_EQ(tau, controller.torque_max());
  desired.q = -desired.q;
  controller.compute(desired, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), tau);
  EXPECT_EQ(tau, controller.torque_min());
}

// mass_scale multiplies link masses and inertias of the controller's copy only: gravity scales
// with it, the motor armature does not, and the plant's model is untouched.
TEST(Controller, MassScaleIsAModelErrorOfTheControllerCopyOnly) {
  Puma puma;
  InverseDynamicsController exact(*puma.model, puma.settings);
  auto scaled_settings = puma.settings;
  scaled_settings.mass_scale = 1.2;
  InverseDynamicsController scaled(*puma.model, scaled_settings);
  const Eigen::VectorXd q = pose({0.3, 0.8, -0.5, 0.2, 0.4, 0.1}), zero = Eigen::VectorXd::Zero(6);
  Eigen::MatrixXd M1(6, 6), M2(6, 6);
  Eigen::VectorXd g1(6), g2(6);
  exact.dynamics(q, zero, M1, g1);
  scaled.dynamics(q, zero, M2, g2);
  EXPECT_LT((g2 - 1.2 * g1).cwiseAbs().maxCoeff(), 1e-10);
  Eigen::VectorXd armature(6);
  for (int i = 0; i < 6; ++i) armature[i] = puma.model->dof_armature[i];
  const Eigen::MatrixXd links1 = M1 - Eigen::MatrixXd(armature.asDiagonal());
  const Eigen::MatrixXd links2 = M2 - Eigen::MatrixXd(armature.asDiagonal());
  EXPECT_LT((links2 - 1.2 * links1).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_EQ(puma.model->body_mass[2], 17.4);
}

// tau = a u'' + b reproduces the controller's (unsaturated) torque for q_d from the path and the
// chain rule, for any u''.
TEST(Controller, TorqueAlongThePathIsAffineInTheParameterAcceleration) {
  Puma puma;
  InverseDynamicsController controller(*puma.model, puma.settings);
  const path::SplinePath spline({pose({0, 1.5, -1.5, 0, 0, 0}), pose({0.5, 1.0, -1.2, 0.5, 0.6, -0.5}),
                                 pose({1.0, 0.6, -0.6, 1.0, 0.9, 0.5})});
  const path::ParameterState s{0.7, 0.4, 0.0, 0.0};
  path::PathPoint point(6);
  spline.evaluate(s.u, point);
  const Eigen::VectorXd q_est = point.f + pose({1e-3, -1e-3, 2e-3, 0, 0, 1e-3});
  const Eigen::VectorXd dq_est = point.df * s.du + pose({0.01, 0, 0, -0.01, 0, 0});
  Eigen::VectorXd a(6), b(6), tau(6);
  controller.torque_along_path(point, s.du, q_est, dq_est, a, b);
  for (const double ddu : {-0.5, 0.0, 0.8}) {
    path::JointReference desired(6);
    path::apply_chain_rule(point, {s.u, s.du, ddu, 0}, desired);
    controller.compute(desired, q_est, dq_est, tau);
    EXPECT_LT((tau - (a * ddu + b).eval()).cwiseAbs().maxCoeff(), 1e-10) << "u'' = " << ddu;
  }
}

TEST(Controller, RejectsGainsOfTheWrongSize) {
  Puma puma;
  puma.settings.kp.pop_back();
  EXPECT_THROW(InverseDynamicsController(*puma.model, puma.settings), std::invalid_argument);
}

}  // namespace
}  // namespace tss
