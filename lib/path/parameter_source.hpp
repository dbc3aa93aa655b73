#pragma once
// Where the closed loop gets the path parameter's motion (u, u', u'', u''') each control period.
// Without scaling it is the time law itself (FollowTimeLaw); the Trajectory Scaling System
// (thesis Fig. 2.1) is another implementation: it receives the desired law sample and the loop's
// estimated state and returns a feasible motion plus the bounds R, S, U it used. A TSS built from
// the same scenario evaluates the path itself and keeps its own control::InverseDynamicsController
// (same model, settings) for tau = a u'' + b at the estimates it receives here.

#include <Eigen/Core>

#include "path/chain_rule.hpp"

namespace tss::path {

// The bounds on u', u'', u''' a source applied at t: R-, R+ [u/s], S-, S+ [u/s^2], U-, U+ [u/s^3].
struct ParameterBounds {
  double du_min = 0, du_max = 0;
  double ddu_min = 0, ddu_max = 0;
  double dddu_min = 0, dddu_max = 0;
};

// What the loop knows at sample time t, before the controller runs.
struct SourceInput {
  double t = 0;                           // [s]
  ParameterState desired;                 // u_d(t) and its derivatives, from the time law
  const Eigen::VectorXd& q_est;           // Kalman estimates at t [rad, rad/s, rad/s^2]
  const Eigen::VectorXd& dq_est;
  const Eigen::VectorXd& ddq_est;
  const Eigen::VectorXd& previous_torque;  // torque commanded over the previous period [N m]
};

struct SourceOutput {
  ParameterState state;   // applied from t on
  ParameterBounds bounds;  // R-, R+, S-, S+, U- and U+ on u', u'', u''' used at t
  unsigned status = 0;    // source-specific flags (the TSS: scaling::BoundsStatus), 0 = nothing to report
};

class ParameterSource {
 public:
  virtual ~ParameterSource() = default;
  // Called once per control period, in time order. Must not allocate.
  virtual SourceOutput next(const SourceInput& input) = 0;
};

// No scaling: u = u_d. It imposes no bounds, so it reports R, S, U as -inf / +inf.
class FollowTimeLaw final : public ParameterSource {
 public:
  SourceOutput next(const SourceInput& input) override;
};

}  // namespace tss::path
