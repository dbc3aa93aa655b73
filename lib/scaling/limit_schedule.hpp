#pragma once
// The joint limits in force at time t [s], as the scaling systems read them.

#include "scaling/joint_limits.hpp"
#include "schedule/schedule.hpp"

namespace tss::scaling {

// A scaling system keeps its own copy; a change is recognised by the row in force changing
// (its address), which stays put while the copy lives.
using LimitSchedule = schedule::Schedule<JointLimits>;

}  // namespace tss::scaling
