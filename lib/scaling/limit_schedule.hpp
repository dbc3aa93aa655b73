#pragma once
// The joint limits in force at time t [s], as the scaling systems read them.

#include <functional>

#include "scaling/joint_limits.hpp"

namespace tss::scaling {

// Must stay valid while the scaling system lives. A change is recognised by the returned
// object changing (its address).
using LimitSchedule = std::function<const JointLimits&(double t)>;

}  // namespace tss::scaling
