#pragma once
// Baseline for the comparisons (docs/filter.md#baseline-zm2002, thesis Table 1.1 / Fig. 1.16): the continuous-time
// third-order variable-structure law of Zanasi and Morselli (IEEE CCA 2002), sampled at T.
// It is known to chatter and to overshoot the bounds slightly; it is kept here only so the
// proposed filter can be compared against it on the same input.
//
// Law (evaluated once per sample, in error coordinates divided by the jerk bound U):
//   y = (x - r)/U, y' = (dx - dr)/U, y'' = (ddx - ddr)/U,
//   velocity bounds  y'_m = (dx_min - dr)/U,   y'_M = (dx_max - dr)/U,
//   acceleration     y''_m = (ddx_min - ddr)/U, y''_M = (ddx_max - ddr)/U,
// and the jerk u in {-U, 0, +U} given by the formulas of docs/filter.md#baseline-zm2002 with sgn(0) = 0.
// U = min(-dddx_min, dddx_max), so an asymmetric jerk bound is never exceeded.
// The nu+ (nu-) surface is used only when y''_M (y''_m) is non-zero: at zero it is undefined
// (division by the bound), and the law falls back to sigma.
//
// State update over one period T with the jerk u held (Euler on acceleration, trapezoid on
// velocity and position):
//   ddx' = ddx + T u
//   dx'  = dx + T/2 (ddx + ddx')          (= dx + T ddx + T^2/2 u, exact)
//   x'   = x + T/2 (dx + dx')             (= x + T dx + T^2/2 ddx + T^3/4 u; exact has T^3/6)

#include "filter/trajectory_filter.hpp"
#include "filter/types.hpp"

namespace tss::filter {

class Zm2002Filter final : public TrajectoryFilter {
 public:
  // sample_time: T [s], > 0. initial: the state at the first sample.
  Zm2002Filter(double sample_time, State initial);

  Sample step(const Reference& reference, const Bounds& bounds) override;
  void reset(const State& state) override { state_ = state; }
  const State& state() const override { return state_; }
  double sample_time() const override { return sample_time_; }

 private:
  double sample_time_;
  State state_;
};

}  // namespace tss::filter
