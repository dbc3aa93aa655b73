#include "scenario/manipulator_scenario.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "filter/precision.hpp"
#include "io/number_text.hpp"
#include "mujoco_model/model_layout.hpp"
#include "mujoco_model/mujoco_ptr.hpp"
#include "path/cyclic_path.hpp"
#include "path/line_path.hpp"
#include "path/spline_path.hpp"

namespace tss::scenario {

namespace {

std::string element_key(const YamlMap& map, const std::string& key, std::size_t i) {
  return map.key_path(key) + "[" + std::to_string(i) + "]";
}

[[noreturn]] void fail_at(const YamlMap& map, const YAML::Node& node, const std::string& key_path,
                          const std::string& message) {
  throw io::InputError(location_of(node, map.file()), key_path, message);
}

double finite_number(const YamlMap& map, const YAML::Node& node, const std::string& key_path) {
  double value = 0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) {
    fail_at(map, node, key_path, "expected a number");
  }
  if (!std::isfinite(value)) fail_at(map, node, key_path, "expected a finite number");
  return value;
}

std::string per_joint_message(long joints, std::size_t found) {
  return "expected one entry per joint: the model has " + std::to_string(joints) +
         " actuated joints, found " + std::to_string(found);
}

// A list of numbers with one entry per joint.
std::vector<double> joint_values(const YamlMap& map, const std::string& key, long joints) {
  const std::vector<double> values = map.numbers(key);
  if (static_cast<long>(values.size()) != joints) map.fail(key, per_joint_message(joints, values.size()));
  return values;
}

Eigen::VectorXd joint_vector(const YamlMap& map, const std::string& key, long joints) {
  const std::vector<double> values = joint_values(map, key, joints);
  return Eigen::Map<const Eigen::VectorXd>(values.data(), joints);
}

// A list of configurations (each one entry per joint), e.g. spline waypoints.
std::vector<Eigen::VectorXd> configurations(const YamlMap& map, const std::string& key, long joints) {
  const YAML::Node list = map.node(key);
  if (!list.IsSequence()) map.fail(key, "expected a list of configurations");
  std::vector<Eigen::VectorXd> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node row = list[i];
    const std::string where = element_key(map, key, i);
    if (!row.IsSequence()) fail_at(map, row, where, "expected a list of joint positions");
    if (static_cast<long>(row.size()) != joints) fail_at(map, row, where, per_joint_message(joints, row.size()));
    Eigen::VectorXd q(joints);
    for (long j = 0; j < joints; ++j) {
      q[j] = finite_number(map, row[static_cast<std::size_t>(j)], where + "[" + std::to_string(j) + "]");
    }
    out.push_back(q);
  }
  return out;
}

enum class Sign { any, zero_inside };

// One [lower, upper] interval per joint, into lower and upper.
void joint_intervals(const YamlMap& map, const std::string& key, long joints, Sign sign, Eigen::VectorXd& lower_out,
                     Eigen::VectorXd& upper_out) {
  const YAML::Node list = map.node(key);
  if (!list.IsSequence()) map.fail(key, "expected a list of [lower, upper] pairs, one per joint");
  if (static_cast<long>(list.size()) != joints) map.fail(key, per_joint_message(joints, list.size()));
  lower_out.resize(joints);
  upper_out.resize(joints);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node pair = list[i];
    const std::string where = element_key(map, key, i);
    if (!pair.IsSequence() || pair.size() != 2) fail_at(map, pair, where, "expected [lower, upper]");
    const double lower = finite_number(map, pair[0], where + "[0]");
    const double upper = finite_number(map, pair[1], where + "[1]");
    if (lower > upper) {
      fail_at(map, pair, where, "lower bound " + io::number_text(lower, 6) + " exceeds upper bound " +
                                    io::number_text(upper, 6));
    }
    if (sign == Sign::zero_inside && (lower > 0 || upper < 0)) {
      fail_at(map, pair, where, "expected lower <= 0 <= upper (rest must be allowed)");
    }
    lower_out[static_cast<Eigen::Index>(i)] = lower;
    upper_out[static_cast<Eigen::Index>(i)] = upper;
  }
}

void require_positive(const YamlMap& map, const std::string& key, double value) {
  if (!(value > 0)) map.fail(key, "expected a positive number, found " + io::number_text(value, 6));
}

void require_non_negative(const YamlMap& map, const std::string& key, const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i] < 0) {
      map.fail(key, "entry " + std::to_string(i) + " is negative (" + io::number_text(values[i], 6) +
                        "); expected >= 0");
    }
  }
}

std::shared_ptr<const mjModel> read_model(const YamlMap& root, const std::filesystem::path& model_file) {
  mujoco_model::ModelPtr model;
  try {
    model = mujoco_model::load_model(model_file);
  } catch (const std::runtime_error& error) {
    root.fail("model", "cannot load MuJoCo model '" + model_file.string() + "': " + error.what());
  }
  try {
    mujoco_model::check_model_layout(*model);
  } catch (const std::invalid_argument& error) {
    root.fail("model", "unsupported model '" + model_file.string() + "': " + error.what());
  }
  return std::shared_ptr<const mjModel>(model.release(), mujoco_model::ModelDeleter{});
}

std::shared_ptr<const path::Path> read_path(const YamlMap& spec, std::string& type, long joints) {
  type = spec.text("type");
  try {
    if (type == "line") {
      return std::make_shared<path::LinePath>(joint_vector(spec, "start", joints),
                                              joint_vector(spec, "end", joints));
    }
    if (type == "spline") {
      const auto waypoints = configurations(spec, "waypoints", joints);
      if (waypoints.size() < 2) spec.fail("waypoints", "expected at least two waypoints");
      return std::make_shared<path::SplinePath>(waypoints);
    }
    if (type == "cyclic") {
      const Eigen::VectorXd centre = joint_vector(spec, "centre", joints);
      const Eigen::VectorXd amplitude = joint_vector(spec, "amplitude", joints);
      const Eigen::VectorXd phase =
          spec.has("phase") ? joint_vector(spec, "phase", joints) : Eigen::VectorXd::Zero(joints);
      const double omega = spec.number("omega");
      require_positive(spec, "omega", omega);
      const double cycles = spec.number("cycles");
      require_positive(spec, "cycles", cycles);
      return std::make_shared<path::CyclicPath>(centre, amplitude, phase, omega,
                                                cycles * 2 * std::numbers::pi / omega);
    }
  } catch (const std::invalid_argument& error) {
    spec.fail_here(error.what());
  }
  spec.fail("type", "unknown path type '" + type + "' (known: line, spline, cyclic)");
}

std::shared_ptr<const path::TimeLaw> read_time_law(const YamlMap& spec, std::string& type, double u_final) {
  type = spec.text("type");
  const double start = spec.number_or("start", 0);
  if (start < 0) spec.fail("start", "expected a start time >= 0");
  if (type == "quintic") {
    const double travel = spec.number("travel_time");
    require_positive(spec, "travel_time", travel);
    return std::make_shared<path::QuinticRestToRest>(u_final, travel, start);
  }
  if (type == "constant_speed") {
    const double speed = spec.number("speed");
    require_positive(spec, "speed", speed);
    const double ramp = spec.number("ramp_time");
    require_positive(spec, "ramp_time", ramp);
    if (speed * ramp > u_final) {
      spec.fail("ramp_time", "the two ramps cover speed * ramp_time = " + io::number_text(speed * ramp, 6) +
                                 ", more than the path length u_f = " + io::number_text(u_final, 6));
    }
    return std::make_shared<path::SmoothConstantSpeed>(u_final, speed, ramp, start);
  }
  spec.fail("type", "unknown time law '" + type + "' (known: quintic, constant_speed)");
}

// The path must stay inside the model's joint ranges and keep f' != 0 (thesis 2.6). Checked on
// a fine grid plus the spline knots, which is where a spline's extreme values cluster.
void check_path(const YamlMap& spec, const path::Path& p, const mjModel& model) {
  constexpr int samples = 4000;
  path::PathPoint point(p.dof());
  const double scale = 1e-9 * (1 + p.length());
  for (int k = 0; k <= samples; ++k) {
    const double u = p.length() * k / samples;
    p.evaluate(u, point);
    for (Eigen::Index j = 0; j < p.dof(); ++j) {
      if (!model.jnt_limited[j]) continue;
      const double lo = model.jnt_range[2 * j], hi = model.jnt_range[2 * j + 1];
      if (point.f[j] < lo || point.f[j] > hi) {
        spec.fail_here("the path leaves the range of joint " + std::to_string(j + 1) + " [" +
                       io::number_text(lo, 6) + ", " + io::number_text(hi, 6) + "] rad at u = " +
                       io::number_text(u, 6) + " (q = " + io::number_text(point.f[j], 6) + " rad)");
      }
    }
    if (!(point.df.norm() > scale)) {
      spec.fail_here("f'(u) vanishes at u = " + io::number_text(u, 6) +
                     " (a path must keep f' != 0; for a cyclic path, use different phases)");
    }
  }
}

void check_initial(const YamlMap& root, const Eigen::VectorXd& q, const mjModel& model) {
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    if (!model.jnt_limited[j]) continue;
    const double lo = model.jnt_range[2 * j], hi = model.jnt_range[2 * j + 1];
    if (q[j] < lo || q[j] > hi) {
      root.fail("initial", "joint " + std::to_string(j + 1) + " starts at " + io::number_text(q[j], 6) +
                               " rad, outside its range [" + io::number_text(lo, 6) + ", " +
                               io::number_text(hi, 6) + "]");
    }
  }
}

// Reads per-joint limits; with `previous`, a limit change: keys left out keep their values.
// Torque limits must lie within the motors' ranges.
scaling::JointLimits read_limits(const YamlMap& limits, long n, const mujoco_model::ModelActuation& actuation,
                                 const scaling::JointLimits* previous) {
  scaling::JointLimits out = previous != nullptr ? *previous : scaling::JointLimits{};
  const auto read = [&](const char* key, Eigen::VectorXd& lower, Eigen::VectorXd& upper, Sign sign) {
    if (previous == nullptr || limits.has(key)) joint_intervals(limits, key, n, sign, lower, upper);
  };
  read("velocity", out.velocity_min, out.velocity_max, Sign::zero_inside);
  read("acceleration", out.acceleration_min, out.acceleration_max, Sign::zero_inside);
  read("jerk", out.jerk_min, out.jerk_max, Sign::zero_inside);
  read("torque", out.torque_min, out.torque_max, Sign::any);
  read("torque_rate", out.torque_rate_min, out.torque_rate_max, Sign::zero_inside);
  for (long i = 0; i < n; ++i) {
    const double lo = out.torque_min[i], hi = out.torque_max[i];
    const mujoco_model::JointActuation& motor = actuation.joints[static_cast<std::size_t>(i)];
    const double act_lo = motor.torque_min, act_hi = motor.torque_max;
    if (lo < act_lo || hi > act_hi) {
      limits.fail("torque", "joint " + std::to_string(i + 1) + ": [" + io::number_text(lo, 6) + ", " +
                                io::number_text(hi, 6) + "] N m exceeds the actuator range [" +
                                io::number_text(act_lo, 6) + ", " + io::number_text(act_hi, 6) + "]");
    }
  }
  limits.finish();
  return out;
}

// The optional `disturbance` block: torque steps and band-limited noise on the plant.
DisturbanceSettings read_disturbance(const YamlMap& spec, long n) {
  DisturbanceSettings out;
  if (spec.has("steps")) {
    for (const YamlMap& row : spec.maps("steps")) {
      TorqueStep step;
      step.t = row.number("t");
      if (step.t < 0) row.fail("t", "expected a time >= 0 [s]");
      const long joint = row.integer("joint");
      if (joint < 1 || joint > n) {
        row.fail("joint", "expected a joint number in [1, " + std::to_string(n) + "], found " + std::to_string(joint));
      }
      step.joint = joint - 1;
      step.torque = row.number("torque");
      row.finish();
      out.steps.push_back(step);
    }
  } else {
    spec.number_or("steps", 0);  // marks the optional key as read
  }
  if (spec.has("noise")) {
    const YamlMap noise = spec.map("noise");
    TorqueNoise settings;
    settings.seed = noise.seed("seed");
    settings.std = joint_values(noise, "std", n);
    require_non_negative(noise, "std", settings.std);
    settings.bandwidth = noise.number("bandwidth");
    require_positive(noise, "bandwidth", settings.bandwidth);
    noise.finish();
    out.noise = settings;
  } else {
    spec.number_or("noise", 0);  // marks the optional key as read
  }
  spec.finish();
  if (out.empty()) spec.fail_here("expected 'steps' and/or 'noise'");
  return out;
}

}  // namespace

ManipulatorScenario read_manipulator_scenario(const YamlMap& root, const std::filesystem::path& file) {
  ManipulatorScenario s;
  s.file = file;
  s.header = read_header(root);
  if (s.header.kind != "manipulator") root.fail("kind", "expected kind 'manipulator'");

  s.model_file = root.text("model");
  if (s.model_file.is_relative()) s.model_file = file.parent_path() / s.model_file;
  s.model = read_model(root, s.model_file);
  const long n = s.model->njnt;

  const long substeps = root.integer("physics_substeps");
  if (substeps < 1 || substeps > 1000) root.fail("physics_substeps", "expected a whole number in [1, 1000]");
  s.physics_substeps = static_cast<int>(substeps);

  const YamlMap sensor = root.map("sensor");
  s.sensor.noise_std = joint_values(sensor, "noise_std", n);
  require_non_negative(sensor, "noise_std", s.sensor.noise_std);
  s.sensor.quantisation =
      sensor.has("quantisation") ? joint_values(sensor, "quantisation", n) : std::vector<double>(n, 0.0);
  require_non_negative(sensor, "quantisation", s.sensor.quantisation);
  s.sensor.seed = sensor.seed("seed");
  const auto probability = [&](const char* key) {
    const double p = sensor.number_or(key, 0);
    if (p < 0 || p > 1) sensor.fail(key, "expected a probability in [0, 1]");
    return p;
  };
  s.sensor.outlier_probability = probability("outlier_probability");
  s.sensor.dropout_probability = probability("dropout_probability");
  s.sensor.outlier_size = sensor.number_or("outlier_size", 0);
  if (s.sensor.outlier_size < 0) sensor.fail("outlier_size", "expected a size >= 0 [rad]");
  sensor.finish();

  const YamlMap estimator = root.map("estimator");
  s.estimator.sample_time = s.header.sample_time;
  s.estimator.jerk_psd = joint_values(estimator, "jerk_psd", n);
  for (std::size_t i = 0; i < s.estimator.jerk_psd.size(); ++i) {
    if (!(s.estimator.jerk_psd[i] > 0)) estimator.fail("jerk_psd", "every entry must be positive");
  }
  // The filter's measurement variance defaults to what the sensor produces: its noise variance
  // plus the variance q^2/12 of rounding to the encoder resolution q.
  std::vector<double> measurement_std = s.sensor.noise_std;
  if (estimator.has("measurement_std")) {
    measurement_std = joint_values(estimator, "measurement_std", n);
    require_non_negative(estimator, "measurement_std", measurement_std);
  } else {
    estimator.number_or("measurement_std", 0);  // marks the optional key as read
  }
  for (long i = 0; i < n; ++i) {
    const double q = s.sensor.quantisation[static_cast<std::size_t>(i)];
    const double sigma = measurement_std[static_cast<std::size_t>(i)];
    s.estimator.measurement_variance.push_back(sigma * sigma + q * q / 12);
  }
  s.estimator.outlier_gate = estimator.number_or("outlier_gate", 0);
  if (s.estimator.outlier_gate < 0) estimator.fail("outlier_gate", "expected a number of standard deviations >= 0");
  s.estimator.commanded_acceleration = estimator.boolean_or("commanded_acceleration", true);
  estimator.finish();

  const YamlMap controller = root.map("controller");
  s.controller.kp = joint_values(controller, "kp", n);
  require_non_negative(controller, "kp", s.controller.kp);
  s.controller.kd = joint_values(controller, "kd", n);
  require_non_negative(controller, "kd", s.controller.kd);
  s.controller.mass_scale = controller.number_or("mass_scale", 1);
  require_positive(controller, "mass_scale", s.controller.mass_scale);
  s.controller.friction_compensation = controller.boolean_or("friction_compensation", false);
  s.controller.friction_velocity = controller.number_or("friction_velocity", 0.02);
  require_positive(controller, "friction_velocity", s.controller.friction_velocity);
  controller.finish();

  const YamlMap path_spec = root.map("path");
  s.path = read_path(path_spec, s.path_type, n);
  path_spec.finish();
  check_path(path_spec, *s.path, *s.model);

  const YamlMap law = root.map("time_law");
  s.time_law = read_time_law(law, s.time_law_type, s.path->length());
  law.finish();

  const mujoco_model::ModelActuation actuation = mujoco_model::model_actuation(*s.model);
  s.model_note = actuation.note;
  s.limits.add(0.0, read_limits(root.map("limits"), n, actuation, nullptr));
  // Where the model gives a joint no motor range, the commanded torque saturates at its limit.
  for (Eigen::Index i = 0; i < n; ++i) {
    s.controller.torque_min.push_back(s.limits.at(0).torque_min[i]);
    s.controller.torque_max.push_back(s.limits.at(0).torque_max[i]);
  }
  if (root.has("limit_changes")) {
    double last_t = 0;
    for (const YamlMap& row : root.maps("limit_changes")) {
      const double t = row.number("t");
      if (!(t > last_t)) row.fail("t", "limit changes must come after t = 0 and in increasing time");
      last_t = t;
      s.limits.add(t, read_limits(row, n, actuation, &s.limits.at(t)));
    }
  } else {
    root.number_or("limit_changes", 0);  // marks the optional key as read
  }

  if (root.has("initial")) {
    s.initial = joint_vector(root, "initial", n);
    check_initial(root, s.initial, *s.model);
  } else {
    root.number_or("initial", 0);  // marks the optional key as read
    path::PathPoint start(n);
    s.path->evaluate(0, start);
    s.initial = start.f;
  }

  if (root.has("disturbance")) {
    s.disturbance = read_disturbance(root.map("disturbance"), n);
  } else {
    root.number_or("disturbance", 0);  // marks the optional key as read
  }

  s.scaling = root.boolean_or("scaling", false);
  if (root.has("scaling_options")) {
    const YamlMap options = root.map("scaling_options");
    scaling::BoundsOptions& b = s.scaling_settings.bounds;
    const auto positive = [&](const char* key, double fallback) {
      const double value = options.number_or(key, fallback);
      if (!(value > 0)) options.fail(key, "expected a positive number");
      return value;
    };
    b.max_speed = positive("max_speed", b.max_speed);
    b.max_acceleration = positive("max_acceleration", b.max_acceleration);
    b.max_jerk = positive("max_jerk", b.max_jerk);
    b.braking_deceleration = positive("braking_deceleration", b.braking_deceleration);
    b.jerk_reserve = positive("jerk_reserve", b.jerk_reserve);
    if (b.braking_deceleration > b.max_acceleration) {
      options.fail("braking_deceleration", "must not exceed max_acceleration");
    }
    if (b.jerk_reserve > b.max_jerk) options.fail("jerk_reserve", "must not exceed max_jerk");
    // The scaling filter's jerk bounds lie between them, its acceleration range within max_acceleration.
    for (const auto& [key, jerk] : {std::pair<const char*, double>{"max_jerk", b.max_jerk}, {"jerk_reserve", b.jerk_reserve}}) {
      if (!filter::precision::jerk_bound_resolved(jerk, 2 * b.max_acceleration, s.header.sample_time)) {
        options.fail(key, "times sample_time must lie between " + io::number_text(filter::precision::min_jerk_step, 6) +
                              " and " + io::number_text(filter::precision::max_jerk_step_range, 6) +
                              " times 2 max_acceleration (docs/filter.md#precision-constants)");
      }
    }
    const long points = options.integer_or("look_ahead_points", s.scaling_settings.look_ahead_points);
    if (points < 1 || points > 1000) options.fail("look_ahead_points", "expected a whole number in [1, 1000]");
    s.scaling_settings.look_ahead_points = static_cast<int>(points);
    const std::string method = options.text_or("method", scaling::method_name(s.scaling_settings.method));
    if (method == scaling::method_name(scaling::ScalingMethod::reactive)) {
      s.scaling_settings.method = scaling::ScalingMethod::reactive;
    } else if (method != scaling::method_name(scaling::ScalingMethod::profile)) {
      options.fail("method", "unknown scaling method '" + method + "' (known: reactive, profile)");
    }
    options.finish();
  } else {
    root.number_or("scaling_options", 0);  // marks the optional key as read
  }
  if (s.scaling) {
    // The bounds estimator needs strict lower < 0 < upper on the kinematic limits.
    const auto strict = [&](const scaling::JointLimits& l, const YamlMap& where) {
      for (const auto& [lower, upper] : {std::pair{&l.velocity_min, &l.velocity_max},
                                         std::pair{&l.acceleration_min, &l.acceleration_max},
                                         std::pair{&l.jerk_min, &l.jerk_max},
                                         std::pair{&l.torque_rate_min, &l.torque_rate_max}}) {
        for (Eigen::Index i = 0; i < lower->size(); ++i) {
          if (!((*lower)[i] < 0 && (*upper)[i] > 0)) {
            where.fail("limits", "with scaling: true every velocity, acceleration, "
                                 "jerk and torque_rate limit needs lower < 0 < upper");
          }
        }
      }
      // What else the TSS needs of its limits (a torque range that is not a single value).
      try {
        scaling::validate(l, n);
      } catch (const std::invalid_argument& error) {
        where.fail("limits", error.what());
      }
    };
    for (const auto& row : s.limits.rows()) strict(row.value, root);
  }
  root.finish();
  return s;
}

}  // namespace tss::scenario
