#pragma once
// Which jerks keep the next sample's velocity and acceleration viable (docs/filter.md#viability-in-discrete-time,
// docs/filter.md#required-properties property 2).
//
// A state (v, a) is viable for the upper velocity bound R+ when braking at the full jerk U-
// (and one final partial jerk) brings the acceleration to zero with v <= R+ at every sample;
// symmetrically for R- with U+. The boundary is computed exactly in discrete time, so riding
// it is bang (full jerk) then one partial jerk landing on v = R+, a = 0: no chattering.

#include "filter/types.hpp"

namespace tss::filter {

struct JerkInterval {
  double lower = 0;
  double upper = 0;
};

// The jerks allowed at this sample for a state (dx, ddx) under bounds b and period T.
// Priorities when the state is not viable (bounds dropped): the jerk bound always holds;
// then the acceleration bound is restored at full jerk; then the velocity bound, approached
// without undershoot. Never returns an empty interval.
JerkInterval viable_jerk_interval(double dx, double ddx, const Bounds& b, double T);

}  // namespace tss::filter
