#pragma once
// The bounds estimator of the Trajectory Scaling System (thesis Fig. 2.1, docs/manipulator.md#trajectory-scaling-reactive-method):
// turns the joint limits into bounds R-, R+ on u', S-, S+ on u'' and U-, U+ on u''' at the
// current state (u, u', u''), for the scaling filter.
//
// Per joint i, at the current u' = du and u'' = ddu (chain rule, thesis 2.8-2.10):
//   velocity      f'_i u'                              in [q'-_i, q'+_i]   -> u'
//   acceleration  f''_i du^2 + f'_i u''                in [q''-_i, q''+_i] -> u''
//   torque        a_i u'' + b_i                        in [tau-_i, tau+_i] -> u''
//   jerk          f'''_i du^3 + 3 f''_i du ddu + f'_i u''' in [q'''-, q'''+] -> u'''
//   torque rate   a_i u''' + b_rate_i                  in [tau'-_i, tau'+_i] -> u'''
// The sign of the coefficient decides which limit bounds which side; a zero coefficient gives
// no bound (its constraint does not depend on that derivative), a tiny one a huge bound that
// the ceilings clip. Each interval is the
// intersection over joints and constraints, starting from the ceilings of BoundsOptions (so
// every bound is finite). S is valid at the current du, U at the current (du, ddu).
//
// R- = 0: u only moves forward along the path (the time law is monotonic, thesis 2.7), so the
// filter may stop the motion but never reverse it.
//
// High-speed feasibility (thesis §2.4). Both u'' and u''' intervals depend on the speed; at
// high u' the torque's centripetal/Coriolis part b2 u'^2 and the acceleration's f'' u'^2 can
// push 0 out of the u'' interval (the path cannot be followed without accelerating or
// decelerating), and f''' u'^3 or the torque rate can do the same to u'''. Two measures:
// (a) Speed cap. R+ is lowered to the largest v such that, for every speed in [0, v] along the
//     path, each constraint admits the braking box u'' in [-s, 0], u''' in [-w, w]
//     (s = braking_deceleration, w = jerk_reserve): then the filter can always hold or brake.
//     With the speed model of torque_model.hpp each condition is a polynomial in v whose
//     worst case over the box is at a corner (they are affine in u'', u'''):
//       acceleration  f'' v^2 + max(0, -f' s) <= q''+,   -f'' v^2 + max(0, f' s) <= -q''-
//       torque        b2 v^2 + b1 v <= tau+ - b0 - max(0, -a s),
//                     -b2 v^2 - b1 v <= b0 - tau- - max(0, a s)
//       jerk          f''' v^3 + max(0, -3 f'' s) v <= q'''+ - |f'| w,
//                     -f''' v^3 + max(0, 3 f'' s) v <= -q'''- - |f'| w
//       torque rate   r3 v^3 + r2 v^2 + (r1 + max(0, -r1_ddu s)) v <= tau'+ - r0 - |a| w,
//                     -r3 v^3 - r2 v^2 - (r1 - max(0, r1_ddu s)) v <= r0 - |a| w - tau'-
//     The quadratic ones are solved in closed form, the cubic ones by speed_cap.hpp. Where the
//     box takes more than kReserveShare of a condition's budget at rest (its right side with
//     s = w = 0), s and w are scaled down for that condition until it takes that share. A
//     condition that fails at rest even without the box is not a speed problem and gives no
//     cap; (b) handles it.
// (b) Least violation. If, at the current state, the u'' interval is empty, does not contain
//     0, or has S- = 0 (no braking), or a constraint with zero coefficient is violated
//     already, status gets acceleration_infeasible and the filter gets, from [l, h] = the
//     interval, S- = min(l, -s), S+ = max(h, 0): every feasible value is kept and braking is
//     always allowed, since slowing down is what restores feasibility. When the interval is
//     empty (its constraints contradict each other; the span between their ends can be huge),
//     only [-s, 0] is handed on. Likewise for u''' with jerk_infeasible: U- = min(l, -w),
//     U+ = max(h, w), and [-w, w] when empty.
// So the filter always gets R- = 0 <= R+, S- < 0 <= S+, U- < 0 < U+, all finite.
//
// The bounds hold at the current state only. Along a curved path the velocity bound
// q'+/f'(u) falls as u advances, faster than a jerk-limited u' can follow; a caller that has
// the whole path should lower R+ to the velocity bound over the distance the filter needs to
// brake (tests/scaling/closed_loop_test.cpp shows how, and what happens without it).

#include <Eigen/Core>

#include "filter/types.hpp"
#include "scaling/joint_limits.hpp"
#include "path/parameter_source.hpp"
#include "path/path.hpp"
#include "scaling/scaling_settings.hpp"
#include "scaling/torque_model.hpp"

namespace tss::scaling {

using path::PathPoint;  // f, f', f'', f''' at the current u

// A set of flags; ok when none is set.
enum class BoundsStatus : unsigned {
  ok = 0,
  velocity_capped = 1u << 0,          // the high-speed cap (a) lowered R+
  acceleration_infeasible = 1u << 1,  // (b) was applied to S
  jerk_infeasible = 1u << 2,          // (b) was applied to U
  recovering = 1u << 3,               // set by the TSS: a limit change left the motion outside its bounds
  // Set by the TSS: the state is outside its intervals, but inside them with the torque
  // disturbance the step to it assumed, measured a period before or planned with: the
  // disturbance moved them past the state.
  // Kept until the state is inside again.
  disturbed = 1u << 4,
};

constexpr BoundsStatus operator|(BoundsStatus x, BoundsStatus y) {
  return static_cast<BoundsStatus>(static_cast<unsigned>(x) | static_cast<unsigned>(y));
}
constexpr bool has(BoundsStatus status, BoundsStatus flag) {
  return (static_cast<unsigned>(status) & static_cast<unsigned>(flag)) != 0;
}

struct BoundsEstimate {
  filter::Bounds bounds;
  BoundsStatus status = BoundsStatus::ok;
  double velocity_bound = 0;  // R+ from the velocity limits and max_speed alone [u/s]
  double speed_cap = 0;       // the cap (a), <= velocity_bound; R+ = speed_cap
};

// estimate() works on scalars joint by joint: it allocates nothing and has no unbounded loop.
class BoundsEstimator {
 public:
  // Throws std::invalid_argument unless dof > 0 and every option is positive and finite,
  // braking_deceleration <= max_acceleration and jerk_reserve <= max_jerk.
  BoundsEstimator(Eigen::Index dof, const BoundsOptions& options);

  // The most of a cap condition's budget at rest that the braking box may take (a). The rest is
  // left to the speed's own terms. (A box that took all of it was dropped before, and one that
  // took nearly all of it kept: where a joint's torque headroom fell through the reserve along
  // the path, the cap jumped between a crawl and none. On a random planar2 spline the cap was
  // 0.039 u/s where the box left 0.010 N m of 1.916 against the damping's 0.256 v; TOPP-RA passed
  // at 2.7 u/s and the run crawled, at u = 0.63 of 5.54 after 6 s.) 0.5 and 0.6 added jerk sign
  // changes on iiwa7-cyclic (19.9 -> 25.2 and 22.4 per second), 0.8 a torque excess of 1.2 % on a
  // random planar2 spline (docs/tss.md#speed-profile).
  static constexpr double kReserveShare = 0.7;

  // Whether estimate() computes the high-speed cap (a); skipped, speed_cap = velocity_bound and
  // R+ is the velocity bound (for callers that read only S and U).
  enum class SpeedCap { compute, skip };

  // path at the current u; du >= 0 and ddu the current u', u''. limits must be valid
  // (validate()); it is not re-checked here. Throws std::invalid_argument on a size mismatch.
  BoundsEstimate estimate(const PathPoint& path, double du, double ddu, const TorqueAlongPath& torque,
                          const JointLimits& limits, SpeedCap cap = SpeedCap::compute) const;
  // The high-speed cap (a) alone, as estimate() gives it in speed_cap; sizes are not checked.
  double speed_cap_at(const PathPoint& path, const TorqueAlongPath& torque, const JointLimits& limits) const;

  const BoundsOptions& options() const { return options_; }

 private:
  // R+ from the velocity limits and max_speed alone.
  double velocity_bound(const PathPoint& path, const JointLimits& limits) const;
  double speed_cap(const PathPoint& path, const TorqueAlongPath& torque, const JointLimits& limits,
                   double ceiling) const;

  Eigen::Index dof_;
  BoundsOptions options_;
};

// The bounds as the closed loop reports them (path::SourceOutput): the same numbers, named for
// the path parameter u.
inline path::ParameterBounds parameter_bounds(const filter::Bounds& b) {
  return {b.dx_min, b.dx_max, b.ddx_min, b.ddx_max, b.dddx_min, b.dddx_max};
}

}  // namespace tss::scaling
