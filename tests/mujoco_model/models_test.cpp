// The MJCF models against an independent computation of their joint-space dynamics from the
// published (DH) parameters, in Eigen: M(q) = sum_i m_i Jv_i^T Jv_i + Jw_i^T R_i I_i R_i^T Jw_i
// + diag(armature), gravity g(q) = -sum_i m_i Jv_i^T g0, and the Coriolis/centrifugal torque from
// the Christoffel symbols of M (numerical derivatives of this same M).

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "control/inverse_dynamics_controller.hpp"
#include "mujoco_model/model_layout.hpp"
#include "mujoco_model/mujoco_ptr.hpp"
#include "support/scenario_files.hpp"

namespace tss {
namespace {

constexpr double pi = std::numbers::pi;

// Link i in standard DH: A_i = Rz(q_i) Tz(d) Tx(a) Rx(alpha); centre of mass and principal
// inertia (about the centre of mass) in DH frame i.
struct DhLink {
  double d, a, alpha;
  double mass;
  Eigen::Vector3d com;
  Eigen::Vector3d inertia;
  double armature;
};

struct DhRobot {
  std::vector<DhLink> links;
  Eigen::Vector3d gravity;  // in DH frame 0 [m/s^2]
};

Eigen::Matrix4d dh_transform(const DhLink& l, double q) {
  const double ct = std::cos(q), st = std::sin(q), ca = std::cos(l.alpha), sa = std::sin(l.alpha);
  Eigen::Matrix4d A;
  A << ct, -st * ca, st * sa, l.a * ct,
       st, ct * ca, -ct * sa, l.a * st,
       0, sa, ca, l.d,
       0, 0, 0, 1;
  return A;
}

// Mass matrix and gravity torque by the Jacobian (Lagrangian) formulation.
void dh_dynamics(const DhRobot& robot, const Eigen::VectorXd& q, Eigen::MatrixXd& M, Eigen::VectorXd& g) {
  const auto n = static_cast<Eigen::Index>(robot.links.size());
  std::vector<Eigen::Matrix4d> frames(robot.links.size() + 1);
  frames[0].setIdentity();
  for (Eigen::Index i = 0; i < n; ++i) {
    frames[static_cast<std::size_t>(i + 1)] = frames[static_cast<std::size_t>(i)] * dh_transform(robot.links[static_cast<std::size_t>(i)], q[i]);
  }
  M = Eigen::MatrixXd::Zero(n, n);
  g = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const DhLink& link = robot.links[static_cast<std::size_t>(i)];
    const Eigen::Matrix4d& T = frames[static_cast<std::size_t>(i + 1)];
    const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
    const Eigen::Vector3d p = (T * link.com.homogeneous()).head<3>();
    Eigen::MatrixXd Jv = Eigen::MatrixXd::Zero(3, n), Jw = Eigen::MatrixXd::Zero(3, n);
    for (Eigen::Index j = 0; j <= i; ++j) {
      const Eigen::Matrix4d& F = frames[static_cast<std::size_t>(j)];  // joint j+1 turns about z of frame j
      const Eigen::Vector3d z = F.block<3, 1>(0, 2), o = F.block<3, 1>(0, 3);
      Jv.col(j) = z.cross(p - o);
      Jw.col(j) = z;
    }
    const Eigen::Matrix3d I = R * link.inertia.asDiagonal() * R.transpose();
    M += link.mass * Jv.transpose() * Jv + Jw.transpose() * I * Jw;
    g -= link.mass * Jv.transpose() * robot.gravity;
  }
  for (Eigen::Index i = 0; i < n; ++i) M(i, i) += robot.links[static_cast<std::size_t>(i)].armature;
}

// c(q, dq) = C(q, dq) dq from the Christoffel symbols of M, by central differences.
Eigen::VectorXd dh_coriolis(const DhRobot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& dq) {
  const Eigen::Index n = q.size();
  const double h = 1e-6;
  std::vector<Eigen::MatrixXd> dM(static_cast<std::size_t>(n));
  Eigen::VectorXd g;
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::MatrixXd Mp, Mm;
    Eigen::VectorXd qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    dh_dynamics(robot, qp, Mp, g);
    dh_dynamics(robot, qm, Mm, g);
    dM[static_cast<std::size_t>(k)] = (Mp - Mm) / (2 * h);
  }
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) {
        c[k] += (dM[static_cast<std::size_t>(i)](k, j) - 0.5 * dM[static_cast<std::size_t>(k)](i, j)) * dq[i] * dq[j];
      }
    }
  }
  return c;
}

// MuJoCo's M(q) and bias torque h(q, dq) (Coriolis, centrifugal, gravity).
void mujoco_dynamics(const mjModel& m, const Eigen::VectorXd& q, const Eigen::VectorXd& dq, Eigen::MatrixXd& M,
                     Eigen::VectorXd& h) {
  mujoco_model::DataPtr d = mujoco_model::make_data(m);
  for (int i = 0; i < m.nv; ++i) {
    d->qpos[i] = q[i];
    d->qvel[i] = dq[i];
  }
  mj_forward(&m, d.get());
  M.resize(m.nv, m.nv);
  mj_fullM(&m, M.data(), d->qM);
  h.resize(m.nv);
  mj_rne(&m, d.get(), 0, h.data());
}

// /work/shared/data/puma560-parameters.md, as published, with one documented exception:
// link 3's I_yy is 0.0785 (not 0.086), see models/puma560.xml. Link 1 keeps its published zero
// mass and zero I_xx, I_zz: the model's placeholders there must not show in M or g.
DhRobot puma560() {
  DhRobot r;
  r.gravity = {0, 0, -9.81};
  r.links = {
      {0, 0, pi / 2, 0.0, {0, 0, 0}, {0, 0.35, 0}, 200e-6 * 62.6111 * 62.6111},
      {0, 0.4318, 0, 17.4, {-0.3638, 0.006, 0.2275}, {0.13, 0.524, 0.539}, 200e-6 * 107.815 * 107.815},
      {0.15005, 0.0203, -pi / 2, 4.8, {-0.0203, -0.0141, 0.070}, {0.066, 0.0785, 0.0125}, 200e-6 * 53.7063 * 53.7063},
      {0.4318, 0, pi / 2, 0.82, {0, 0.019, 0}, {1.8e-3, 1.3e-3, 1.8e-3}, 33e-6 * 76.0364 * 76.0364},
      {0, 0, -pi / 2, 0.34, {0, 0, 0}, {0.3e-3, 0.4e-3, 0.3e-3}, 33e-6 * 71.923 * 71.923},
      {0, 0, 0, 0.09, {0, 0, 0.032}, {0.15e-3, 0.15e-3, 0.04e-3}, 33e-6 * 76.686 * 76.686},
  };
  return r;
}

// models/planar2.xml as a DH chain: z0 along the hinge axis -y_world, x0 = x_world, so
// y0 = z_world (up) and gravity is -9.81 along y0. DH frame i sits at the distal end of link i.
DhRobot planar2() {
  DhRobot r;
  r.gravity = {0, -9.81, 0};
  r.links = {
      {0, 0.5, 0, 3.0, {-0.25, 0, 0}, {0.00135, 0.0625, 0.0625}, 0.02},
      {0, 0.4, 0, 2.0, {-0.2, 0, 0}, {0.0009, 0.4 * 0.4 * 2.0 / 12, 0.4 * 0.4 * 2.0 / 12}, 0.02},
  };
  return r;
}

std::vector<Eigen::VectorXd> poses(Eigen::Index n, const std::vector<std::vector<double>>& named) {
  std::vector<Eigen::VectorXd> out;
  for (const auto& p : named) out.push_back(Eigen::Map<const Eigen::VectorXd>(p.data(), n));
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  for (int k = 0; k < 4; ++k) {
    Eigen::VectorXd q(n);
    for (Eigen::Index i = 0; i < n; ++i) q[i] = angle(rng);
    out.push_back(q);
  }
  return out;
}

void expect_model_matches(const std::string& name, const DhRobot& robot,
                          const std::vector<std::vector<double>>& named_poses) {
  const mujoco_model::ModelPtr model = mujoco_model::load_model(testing::model_path(name));
  const auto n = static_cast<Eigen::Index>(robot.links.size());
  ASSERT_EQ(model->nv, n);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> speed(-2, 2);
  for (const Eigen::VectorXd& q : poses(n, named_poses)) {
    Eigen::MatrixXd M_ref, M;
    Eigen::VectorXd g_ref, h;
    dh_dynamics(robot, q, M_ref, g_ref);
    mujoco_dynamics(*model, q, Eigen::VectorXd::Zero(n), M, h);
    EXPECT_LT((M - M_ref).cwiseAbs().maxCoeff(), 1e-9 * (1 + M_ref.cwiseAbs().maxCoeff()))
        << name << " M at q = " << q.transpose() << "\nMuJoCo\n" << M << "\nDH\n" << M_ref;
    EXPECT_LT((h - g_ref).cwiseAbs().maxCoeff(), 1e-9 * (1 + g_ref.cwiseAbs().maxCoeff()))
        << name << " gravity at q = " << q.transpose() << "\nMuJoCo " << h.transpose() << "\nDH     "
        << g_ref.transpose();

    Eigen::VectorXd dq(n);
    for (Eigen::Index i = 0; i < n; ++i) dq[i] = speed(rng);
    mujoco_dynamics(*model, q, dq, M, h);
    const Eigen::VectorXd c_ref = dh_coriolis(robot, q, dq);
    EXPECT_LT((h - g_ref - c_ref).cwiseAbs().maxCoeff(), 1e-6 * (1 + c_ref.cwiseAbs().maxCoeff()))
        << name << " Coriolis at q = " << q.transpose() << "\nMuJoCo " << (h - g_ref).transpose()
        << "\nDH     " << c_ref.transpose();
  }
}

TEST(Models, Puma560MatchesThePublishedParameters) {
  expect_model_matches("puma560", puma560(),
                       {{0, 0, 0, 0, 0, 0}, {0, pi / 2, -pi / 2, 0, 0, 0}, {0, 0, -pi / 2, 0, 0, 0}});
}

TEST(Models, Planar2MatchesItsStatedParameters) {
  expect_model_matches("planar2", planar2(), {{0, 0}, {pi / 2, 0}, {-pi / 4, pi / 3}});
}

// The zero pose of the PUMA needs a well-known static torque on joint 2: every link from 2 on
// hangs off its axis; joint 1 (vertical axis) and the wrist at zero carry none.
TEST(Models, Puma560GravityAtZeroPoseIsOnTheShoulderAndElbow) {
  const mujoco_model::ModelPtr model = mujoco_model::load_model(testing::model_path("puma560"));
  Eigen::MatrixXd M;
  Eigen::VectorXd h;
  mujoco_dynamics(*model, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), M, h);
  EXPECT_NEAR(h[0], 0, 1e-12);
  EXPECT_GT(std::abs(h[1]), 30);
  EXPECT_GT(std::abs(h[2]), 0.1);
}

// The LBR iiwa 7 as models/iiwa7.xml cites it, rebuilt here from the zero-pose table, not from
// the MJCF: link i's frame at height h_i on the base z axis with Drake's rpy, joint i turning
// about that frame's z axis; centre of mass and principal inertia in the link frame; the
// datasheet heights 0.340 and 1.140 m for links 2 and 6.
struct ZeroPoseLink {
  double height;
  Eigen::Vector3d rpy;  // extrinsic x-y-z (SDF): R = Rz(yaw) Ry(pitch) Rx(roll)
  double mass;
  Eigen::Vector3d com, inertia;
  double armature;
};

std::vector<ZeroPoseLink> iiwa7() {
  return {
      {0.1575, {0, 0, 0}, 2.7025, {0, -0.0347, 0.113}, {0.0171, 0.0163, 0.006}, 0.1},
      {0.340, {pi / 2, 0, pi}, 2.7258, {0, 0.0668, 0.0344}, {0.017, 0.0162, 0.0061}, 0.1},
      {0.5245, {0, 0, 0}, 3.175, {0, 0.0296, 0.1265}, {0.025, 0.0238, 0.0076}, 0.1},
      {0.74, {pi / 2, 0, 0}, 2.73, {0, 0.067, 0.034}, {0.017, 0.0162, 0.0061}, 0.1},
      {0.924, {0, 0, pi}, 1.69, {0.0001, 0.021, 0.076}, {0.01, 0.0087, 0.00449}, 0.03},
      {1.140, {pi / 2, 0, pi}, 1.8, {0, 0.0026, 0.0005}, {0.0051, 0.0049, 0.0035}, 0.03},
      {1.22, {0, 0, 0}, 0.4, {0, 0, 0.0294}, {0.0004, 0.0004, 0.0005}, 0.03},
  };
}

Eigen::Matrix3d rpy_rotation(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// M(q) and gravity torque of a zero-pose chain, by the same Jacobian formulation as dh_dynamics.
void zero_pose_dynamics(const std::vector<ZeroPoseLink>& links, const Eigen::VectorXd& q, Eigen::MatrixXd& M,
                        Eigen::VectorXd& g) {
  const auto n = static_cast<Eigen::Index>(links.size());
  std::vector<Eigen::Isometry3d> frames(links.size());  // link frames at q
  Eigen::Isometry3d parent_zero = Eigen::Isometry3d::Identity(), parent = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < links.size(); ++i) {
    Eigen::Isometry3d zero = Eigen::Isometry3d::Identity();
    zero.linear() = rpy_rotation(links[i].rpy);
    zero.translation() = Eigen::Vector3d(0, 0, links[i].height);
    frames[i] = parent * (parent_zero.inverse() * zero) * Eigen::AngleAxisd(q[static_cast<Eigen::Index>(i)], Eigen::Vector3d::UnitZ());
    parent_zero = zero;
    parent = frames[i];
  }
  M = Eigen::MatrixXd::Zero(n, n);
  g = Eigen::VectorXd::Zero(n);
  const Eigen::Vector3d g0(0, 0, -9.81);
  for (Eigen::Index i = 0; i < n; ++i) {
    const ZeroPoseLink& link = links[static_cast<std::size_t>(i)];
    const Eigen::Isometry3d& T = frames[static_cast<std::size_t>(i)];
    const Eigen::Vector3d p = T * link.com;
    Eigen::MatrixXd Jv = Eigen::MatrixXd::Zero(3, n), Jw = Eigen::MatrixXd::Zero(3, n);
    for (Eigen::Index j = 0; j <= i; ++j) {
      const Eigen::Isometry3d& F = frames[static_cast<std::size_t>(j)];
      const Eigen::Vector3d z = F.linear().col(2), o = F.translation();
      Jv.col(j) = z.cross(p - o);
      Jw.col(j) = z;
    }
    const Eigen::Matrix3d I = T.linear() * link.inertia.asDiagonal() * T.linear().transpose();
    M += link.mass * Jv.transpose() * Jv + Jw.transpose() * I * Jw;
    g -= link.mass * Jv.transpose() * g0;
  }
  for (Eigen::Index i = 0; i < n; ++i) M(i, i) += links[static_cast<std::size_t>(i)].armature;
}

TEST(Models, Iiwa7LoadsAndHasTheControllerLayout) {
  const mujoco_model::ModelPtr model = mujoco_model::load_model(testing::model_path("iiwa7"));
  ASSERT_EQ(model->nv, 7);
  EXPECT_NO_THROW(mujoco_model::check_model_layout(*model));
  for (int i = 0; i < 7; ++i) EXPECT_EQ(model->jnt_type[i], mjJNT_HINGE);
}

// 2.7025 + 2.7258 + 3.175 + 2.73 + 1.69 + 1.8 + 0.4 kg, Drake's iiwa7 links 1 to 7.
TEST(Models, Iiwa7TotalMassIsTheCitedSum) {
  const mujoco_model::ModelPtr model = mujoco_model::load_model(testing::model_path("iiwa7"));
  EXPECT_NEAR(mj_getTotalmass(model.get()), 15.2233, 1e-12);
}

// Arm horizontal, q = (0, pi/2, 0, ...): joint 2 holds every link from 2 on, each at the lever
// its centre of mass had above joint 2 (0.340 m) with the arm straight up, read off the cited
// table: 0.0668; 0.1845 + 0.1265; 0.400 + 0.067; 0.584 + 0.076; 0.800 + 0.0026; 0.880 + 0.0294.
// Joint 4 (axis -y, 0.400 m further) likewise holds links 4 to 7. Joint 1 is vertical: none.
TEST(Models, Iiwa7GravityWithTheArmHorizontalMatchesAHandComputation) {
  const mujoco_model::ModelPtr model = mujoco_model::load_model(testing::model_path("iiwa7"));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[1] = pi / 2;
  Eigen::MatrixXd M;
  Eigen::VectorXd h;
  mujoco_dynamics(*model, q, Eigen::VectorXd::Zero(7), M, h);
  const double g = 9.81;
  const double joint2 = -g * (2.7258 * 0.0668 + 3.175 * 0.311 + 2.73 * 0.467 + 1.69 * 0.66 + 1.8 * 0.8026 + 0.4 * 0.9094);
  const double joint4 = g * (2.73 * 0.067 + 1.69 * 0.26 + 1.8 * 0.4026 + 0.4 * 0.5094);
  EXPECT_NEAR(h[0], 0, 1e-12);
  EXPECT_NEAR(h[1], joint2, 1e-9 * std::abs(joint2));  // -52.66 N m, 30 % of the 176 N m limit
  EXPECT_NEAR(h[3], joint4, 1e-9 * std::abs(joint4));  // 15.21 N m
  EXPECT_LT(std::abs(h[1]), 176);
}

TEST(Models, Iiwa7MatchesItsCitedTable) {
  const mujoco_model::ModelPtr model = mujoco_model::load_model(testing::model_path("iiwa7"));
  for (const Eigen::VectorXd& q : poses(7, {{0, 0, 0, 0, 0, 0, 0}, {0, pi / 2, 0, 0, 0, 0, 0},
                                            {0.3, -0.8, 1.2, 1.4, -0.6, 1.0, 0.5}})) {
    Eigen::MatrixXd M_ref, M;
    Eigen::VectorXd g_ref, h;
    zero_pose_dynamics(iiwa7(), q, M_ref, g_ref);
    mujoco_dynamics(*model, q, Eigen::VectorXd::Zero(7), M, h);
    EXPECT_LT((M - M_ref).cwiseAbs().maxCoeff(), 1e-9 * (1 + M_ref.cwiseAbs().maxCoeff()))
        << "M at q = " << q.transpose() << "\nMuJoCo\n" << M << "\ntable\n" << M_ref;
    EXPECT_LT((h - g_ref).cwiseAbs().maxCoeff(), 1e-9 * (1 + g_ref.cwiseAbs().maxCoeff()))
        << "gravity at q = " << q.transpose() << "\nMuJoCo " << h.transpose() << "\ntable  " << g_ref.transpose();
  }
}

TEST(Models, Iiwa7MassMatrixIsSymmetricPositiveDefinite) {
  const mujoco_model::ModelPtr model = mujoco_model::load_model(testing::model_path("iiwa7"));
  std::mt19937_64 rng(2017);
  std::vector<std::uniform_real_distribution<double>> joint;
  for (int i = 0; i < 7; ++i) joint.emplace_back(model->jnt_range[2 * i], model->jnt_range[2 * i + 1]);
  for (int k = 0; k < 200; ++k) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = joint[static_cast<std::size_t>(i)](rng);
    Eigen::MatrixXd M;
    Eigen::VectorXd h;
    mujoco_dynamics(*model, q, Eigen::VectorXd::Zero(7), M, h);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12 * M.cwiseAbs().maxCoeff()) << q.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M);
    EXPECT_GE(eig.eigenvalues().minCoeff(), 0.03 - 1e-9) << q.transpose();  // >= the smallest armature
  }
}

TEST(Models, ActuatorsAreTorqueMotorsWithTheStatedLimits) {
  for (const auto& [name, limits] : std::vector<std::pair<std::string, std::vector<double>>>{
           {"planar2", {60, 25}}, {"puma560", {100, 180, 90, 25, 20, 20}},
           {"iiwa7", {176, 176, 110, 110, 110, 40, 40}}}) {
    const mujoco_model::ModelPtr m = mujoco_model::load_model(testing::model_path(name));
    ASSERT_EQ(m->nu, static_cast<int>(limits.size()));
    for (int i = 0; i < m->nu; ++i) {
      EXPECT_TRUE(m->actuator_ctrllimited[i]);
      EXPECT_EQ(m->actuator_ctrlrange[2 * i], -limits[static_cast<std::size_t>(i)]);
      EXPECT_EQ(m->actuator_ctrlrange[2 * i + 1], limits[static_cast<std::size_t>(i)]);
      EXPECT_EQ(m->actuator_gear[6 * i], 1);
      EXPECT_EQ(m->actuator_trnid[2 * i], i);
    }
    EXPECT_EQ(m->vis.global.offwidth, 640);
    EXPECT_EQ(m->vis.global.offheight, 480);
  }
}

}  // namespace
}  // namespace tss
