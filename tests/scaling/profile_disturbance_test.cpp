// The profile method's measured disturbance moves its torque limits only beyond a play of +- the
// feedback reserve (docs/tss.md#feedback-reserve): the feedback of sensor noise, which the
// reserve covers, must leave every output of the TSS as it is, bit for bit; a disturbance beyond
// the play must not.

#include <cstring>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "checks.hpp"
#include "models.hpp"
#include "path/chain_rule.hpp"
#include "path/line_path.hpp"
#include "path/time_law.hpp"
#include "scaling/profile_scaling_system.hpp"

namespace tss::scaling {
namespace {

constexpr double kT = 0.001;
constexpr double kReserve = 1.0;  // [N m]

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_output(const path::SourceOutput& a, const path::SourceOutput& b) {
  const path::ParameterState& x = a.state;
  const path::ParameterState& y = b.state;
  const path::ParameterBounds& p = a.bounds;
  const path::ParameterBounds& q = b.bounds;
  return same_bits(x.u, y.u) && same_bits(x.du, y.du) && same_bits(x.ddu, y.ddu) && same_bits(x.dddu, y.dddu) &&
         same_bits(p.ddu_min, q.ddu_min) && same_bits(p.ddu_max, q.ddu_max) && same_bits(p.dddu_min, q.dddu_min) &&
         same_bits(p.dddu_max, q.dddu_max) && same_bits(p.du_max, q.du_max) && a.status == b.status;
}

// One TSS in a loop that commands the model's torque of the motion it asks for, plus `extra`
// (a function of the sample), as an arm tracking it perfectly would.
class Loop {
 public:
  Loop(std::shared_ptr<const path::Path> path, test::TwoLinkArm& arm, const JointLimits& limits)
      : path_(path), arm_(arm), point_(2), motion_(2), torque_(Eigen::VectorXd::Zero(2)), zero_(Eigen::VectorXd::Zero(2)) {
    LimitSchedule schedule;
    schedule.add(0, limits);
    ScalingSettings settings;  // the scenario defaults (README, scaling_options)
    settings.method = ScalingMethod::profile;
    settings.bounds = {100, 1000, 1e5, 1, 10};
    FeedbackReserve reserve;  // its play the reserve itself
    reserve.torque = Eigen::VectorXd::Constant(2, kReserve);
    reserve.torque_rate = Eigen::VectorXd::Constant(2, 50.0);
    tss_ = std::make_unique<ProfileScalingSystem>(path, arm, schedule, reserve, kT, settings);
    path_->evaluate(0, point_);
    arm_.inverse_dynamics(point_.f, zero_, zero_, torque_);
  }

  path::SourceOutput step(double t, const path::ParameterState& desired, const Eigen::Vector2d& extra) {
    const path::SourceOutput out = tss_->next({t, desired, zero_, zero_, zero_, torque_});
    path_->evaluate(out.state.u, point_);
    path::apply_chain_rule(point_, out.state, motion_);
    arm_.inverse_dynamics(motion_.q, motion_.dq, motion_.ddq, torque_);
    torque_ += extra;
    return out;
  }

 private:
  std::shared_ptr<const path::Path> path_;
  test::TwoLinkArm& arm_;
  path::PathPoint point_;
  path::JointReference motion_;
  Eigen::VectorXd torque_, zero_;
  std::unique_ptr<ProfileScalingSystem> tss_;
};

TEST(ProfileDisturbance, NoiseWithinTheReserveLeavesTheTssAsItIsAndALoadBeyondItDoesNot) {
  test::TwoLinkArm arm;
  const auto path = std::make_shared<path::LinePath>(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.2, -0.8));
  // Torque limits that bind: gravity alone takes about 23 N m of joint 1's 40.
  const JointLimits limits = test::uniform_limits(2, 20, 200, 5000, 40, 20000);
  const path::QuinticRestToRest law(path->length(), 0.3, 0.05);
  Loop quiet(path, arm, limits), noisy(path, arm, limits), loaded(path, arm, limits);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> noise(-0.9 * kReserve, 0.9 * kReserve);
  long differing_noisy = 0, differing_loaded = 0, samples = 0;
  for (long k = 0; k < 1000; ++k) {
    const double t = static_cast<double>(k) * kT;
    const path::ParameterState desired = law.sample(t);
    const path::SourceOutput a = quiet.step(t, desired, Eigen::Vector2d::Zero());
    const path::SourceOutput b = noisy.step(t, desired, Eigen::Vector2d(noise(random), noise(random)));
    // A load of three reserves on joint 1 from 0.1 s on, as a payload or friction would add.
    const path::SourceOutput c = loaded.step(t, desired, Eigen::Vector2d(t >= 0.1 ? 3 * kReserve : 0.0, 0.0));
    differing_noisy += !same_output(a, b);
    differing_loaded += !same_output(a, c);
    ++samples;
  }
  EXPECT_EQ(differing_noisy, 0) << "of " << samples;
  EXPECT_GT(differing_loaded, 100) << "of " << samples;
}

}  // namespace
}  // namespace tss::scaling
