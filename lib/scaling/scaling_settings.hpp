#pragma once
// Settings of the Trajectory Scaling System, as a scenario gives them. Units are those of the
// path parameter u (for a line or spline path, u is joint-space arc length in rad).

namespace tss::scaling {

struct BoundsOptions {
  double max_speed = 0;             // R+ when no joint limits u' [u/s]
  double max_acceleration = 0;      // |u''| ceiling [u/s^2]
  double max_jerk = 0;              // |u'''| ceiling [u/s^3]
  double braking_deceleration = 0;  // s: u'' in [-s, 0] kept admissible by the cap [u/s^2]
  double jerk_reserve = 0;          // w: u''' in [-w, w] kept admissible by the cap [u/s^3]
};

// reactive: bounds at the estimated state, look-ahead on the path (trajectory_scaling_system.hpp);
// profile: bounds at the commanded state from tables made once per path, the path's speed limits
// (a backward reachability profile) through a speed reference (profile_scaling_system.hpp).
enum class ScalingMethod { reactive, profile };

// The method's name, as scaling_options.method spells it.
constexpr const char* method_name(ScalingMethod method) {
  return method == ScalingMethod::profile ? "profile" : "reactive";
}

struct ScalingSettings {
  ScalingMethod method = ScalingMethod::profile;
  BoundsOptions bounds;
  int look_ahead_points = 8;      // points checked ahead within the braking distance (path samples for
                                  // the reactive method, pieces of the brake for the profile method)
  int profile_intervals = 1000;   // grid of the path tables and the speed profile (speed_profile.hpp)
  double profile_margin = 0.05;   // fraction of acceleration and torque limits the profile holds back
};

}  // namespace tss::scaling
