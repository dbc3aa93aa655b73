#include "sweep/sweep_file.hpp"

#include <charconv>
#include <cmath>
#include <random>

#include "scenario/manipulator_scenario.hpp"
#include "scenario/yaml_map.hpp"

namespace tss::sweep {

namespace fs = std::filesystem;

namespace {

// More runs than this is a typo in an axis, not a study.
constexpr double kMaxRuns = 1e6;

std::string shortest(double value) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  return std::string(buffer, end);
}

std::string whole(double value) { return std::to_string(static_cast<long long>(value)); }

[[noreturn]] void fail_at(const YAML::Node& node, const std::string& file, const std::string& key,
                          const std::string& message) {
  throw io::InputError(scenario::location_of(node, file), key, message);
}

// A uniform double in [0, 1) and a seed in [0, 2^31 - 1] from the top bits of the engine, the
// same on every platform (the std distributions are not specified bit for bit).
double unit(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }
double drawn_seed(std::mt19937_64& engine) { return static_cast<double>(engine() >> 33); }

AxisSpec read_axis(const scenario::YamlMap& axes, Axis axis) {
  const std::string key = axis_name(axis);
  const std::string where = axes.key_path(key);
  const std::string& file = axes.file();
  AxisSpec spec;
  spec.axis = axis;
  spec.where = axes.location(key);
  const YAML::Node node = axes.node(key);
  const bool is_seed = axis == Axis::seed;
  if (axis == Axis::disturbance) {
    if (node.IsMap()) {
      const scenario::YamlMap random(node, file, where);
      spec.random = true;
      spec.random_block = YAML::Clone(random.node("random_seed"));
      if (!spec.random_block.IsMap() || !spec.random_block["noise"] || !spec.random_block["noise"].IsMap()) {
        random.fail("random_seed", "expected a disturbance block with a 'noise' map (its seed is drawn)");
      }
      random.finish();
      return spec;
    }
    if (!node.IsSequence() || node.size() == 0) {
      fail_at(node, file, where, "expected a list of disturbance blocks (or none), or {random_seed: BLOCK}");
    }
    for (std::size_t i = 0; i < node.size(); ++i) {
      const YAML::Node entry = node[i];
      if (entry.IsScalar() && entry.Scalar() == "none") {
        spec.blocks.emplace_back();
      } else if (entry.IsMap()) {
        spec.blocks.push_back(YAML::Clone(entry));
      } else {
        fail_at(entry, file, where + "[" + std::to_string(i) + "]", "expected a disturbance block or none");
      }
      spec.values.push_back(static_cast<double>(i));
    }
    return spec;
  }
  if (is_seed && node.IsScalar() && node.Scalar() == "random") {
    spec.random = true;
    return spec;
  }
  if (!is_seed && node.IsMap()) {
    const scenario::YamlMap random(node, file, where);
    const auto [low, high] = random.interval("uniform");
    if (!(low > 0) && axis != Axis::noise_scale) random.fail("uniform", "expected 0 < low <= high");
    if (low < 0) random.fail("uniform", "expected 0 <= low <= high");
    random.finish();
    spec.random = true;
    spec.low = low;
    spec.high = high;
    return spec;
  }
  if (!node.IsSequence() || node.size() == 0) {
    fail_at(node, file, where,
            is_seed ? "expected a list of whole numbers from 0 to 2^53, or random" : "expected a list of numbers, or {uniform: [low, high]}");
  }
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string item = where + "[" + std::to_string(i) + "]";
    double value = 0;
    if (is_seed) {
      // (Every axis value is held as a double, exact for whole numbers up to 2^53: a larger seed
      // would run as another one.)
      constexpr long kLargestSeed = 1L << 53;
      long seed = 0;
      if (!node[i].IsScalar() || !YAML::convert<long>::decode(node[i], seed) || seed < 0 || seed > kLargestSeed) {
        fail_at(node[i], file, item, "expected a whole number from 0 to 9007199254740992 (2^53)");
      }
      value = static_cast<double>(seed);
    } else {
      if (!node[i].IsScalar() || !YAML::convert<double>::decode(node[i], value) || !std::isfinite(value)) {
        fail_at(node[i], file, item, "expected a finite number");
      }
      if (axis == Axis::noise_scale ? value < 0 : !(value > 0)) {
        fail_at(node[i], file, item, axis == Axis::noise_scale ? "expected a scale >= 0" : "expected a scale > 0");
      }
    }
    spec.values.push_back(value);
  }
  return spec;
}

BaseScenario read_base(const fs::path& sweep_file, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) fail_at(node, sweep_file.string(), key, "expected a scenario file name");
  fs::path file = node.Scalar();
  if (file.is_relative()) file = sweep_file.parent_path() / file;
  file = fs::absolute(file).lexically_normal();
  if (!fs::is_regular_file(file)) fail_at(node, sweep_file.string(), key, "no scenario file " + file.string());
  // Checked as a scenario first, so its own errors name its own lines.
  const scenario::YamlMap root = scenario::load_yaml_file(file);
  if (root.text_or("kind", "") != "manipulator") {
    fail_at(node, sweep_file.string(), key, "a sweep needs a manipulator scenario; " + file.string() + " is not one");
  }
  const scenario::ManipulatorScenario scenario = scenario::read_manipulator_scenario(root, file);
  return {file, scenario.header.name, YAML::LoadFile(file.string())};
}

// Every number of a [lower, upper] list (per joint) multiplied by scale.
void scale_intervals(YAML::Node intervals, double scale) {
  for (std::size_t j = 0; j < intervals.size(); ++j) {
    YAML::Node pair = intervals[j];
    for (std::size_t k = 0; k < pair.size(); ++k) pair[k] = shortest(pair[k].as<double>() * scale);
  }
}

void scale_limits(YAML::Node limits, double scale) {
  for (auto entry : limits) {
    if (entry.first.Scalar() != "t") scale_intervals(entry.second, scale);
  }
}

}  // namespace

const char* axis_name(Axis axis) {
  switch (axis) {
    case Axis::seed: return "seed";
    case Axis::noise_scale: return "noise_scale";
    case Axis::mass_scale: return "mass_scale";
    case Axis::limit_scale: return "limit_scale";
    case Axis::speed: return "speed";
    case Axis::disturbance: return "disturbance";
  }
  return "?";
}

SweepSpec read_sweep_file(const fs::path& file) {
  const scenario::YamlMap root = scenario::load_yaml_file(file);
  SweepSpec spec;
  spec.file = fs::absolute(file).lexically_normal();
  spec.name = root.text("name");
  if (spec.name.empty() || spec.name == "." || spec.name == ".." || spec.name.find('/') != std::string::npos ||
      spec.name.find('\0') != std::string::npos) {
    root.fail("name", "expected a plain file name (not empty, '.' or '..', no '/' or NUL byte)");
  }
  const YAML::Node base = root.node("base");
  if (base.IsSequence()) {
    if (base.size() == 0) root.fail("base", "expected at least one scenario file");
    for (std::size_t i = 0; i < base.size(); ++i) {
      spec.bases.push_back(read_base(file, base[i], root.key_path("base") + "[" + std::to_string(i) + "]"));
    }
  } else {
    spec.bases.push_back(read_base(file, base, root.key_path("base")));
  }
  for (std::size_t i = 0; i < spec.bases.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (spec.bases[i].name == spec.bases[j].name) root.fail("base", "two base scenarios are named '" + spec.bases[i].name + "'");
    }
  }

  spec.axes_where = root.location("axes");
  const scenario::YamlMap axes = root.map("axes");
  for (const Axis axis : kAxes) {
    if (axes.has(axis_name(axis))) spec.axes.push_back(read_axis(axes, axis));
  }
  axes.finish();
  if (spec.axes.empty()) axes.fail_here("expected at least one axis (seed, noise_scale, mass_scale, limit_scale, speed, disturbance)");

  bool any_random = false;
  double runs = static_cast<double>(spec.bases.size());
  for (const AxisSpec& axis : spec.axes) {
    any_random = any_random || axis.random;
    if (!axis.random) runs *= static_cast<double>(axis.values.size());
  }
  if (any_random) {
    spec.draws = root.integer("draws");
    if (spec.draws < 1) root.fail("draws", "expected a whole number >= 1");
    const long seed = root.integer("seed");
    if (seed < 0) root.fail("seed", "expected a whole number >= 0");
    spec.draw_seed = static_cast<std::uint64_t>(seed);
    runs *= static_cast<double>(spec.draws);
  } else if (root.has("draws") || root.has("seed")) {
    root.fail(root.has("draws") ? "draws" : "seed", "only for random axes (random, {uniform: ...}, {random_seed: ...})");
  }
  if (runs > kMaxRuns) root.fail("axes", "the axes make " + shortest(runs) + " runs, more than 1e6");
  root.finish();
  return spec;
}

std::vector<RunSpec> expand(const SweepSpec& spec) {
  const std::size_t n_axes = spec.axes.size();
  // The draws: every random axis one value per draw, axes in order within a draw.
  std::vector<std::vector<double>> draws(static_cast<std::size_t>(std::max(spec.draws, 1L)),
                                         std::vector<double>(n_axes, 0.0));
  std::mt19937_64 engine(spec.draw_seed);
  for (std::size_t d = 0; spec.draws > 0 && d < draws.size(); ++d) {
    for (std::size_t a = 0; a < n_axes; ++a) {
      const AxisSpec& axis = spec.axes[a];
      if (!axis.random) continue;
      const bool seeded = axis.axis == Axis::seed || axis.axis == Axis::disturbance;
      draws[d][a] = seeded ? drawn_seed(engine) : axis.low + (axis.high - axis.low) * unit(engine);
    }
  }
  std::size_t combinations = 1;
  for (const AxisSpec& axis : spec.axes) {
    if (!axis.random) combinations *= axis.values.size();
  }
  const std::size_t total = spec.bases.size() * combinations * draws.size();
  const int width = std::max<int>(4, static_cast<int>(std::to_string(total - 1).size()));
  std::vector<RunSpec> runs;
  runs.reserve(total);
  for (std::size_t b = 0; b < spec.bases.size(); ++b) {
    for (std::size_t c = 0; c < combinations; ++c) {
      for (const auto& draw : draws) {
        RunSpec run;
        run.index = static_cast<long>(runs.size());
        run.base = b;
        run.values.assign(n_axes, 0.0);
        std::size_t rest = c;
        for (std::size_t a = n_axes; a-- > 0;) {  // the last list axis varies fastest
          const AxisSpec& axis = spec.axes[a];
          if (axis.random) {
            run.values[a] = draw[a];
          } else {
            run.values[a] = axis.values[rest % axis.values.size()];
            rest /= axis.values.size();
          }
        }
        std::string index = std::to_string(run.index);
        run.id = std::string(static_cast<std::size_t>(width) - index.size(), '0') + index + "-" + spec.bases[b].name;
        runs.push_back(std::move(run));
      }
    }
  }
  return runs;
}

std::string expanded_scenario(const SweepSpec& spec, const RunSpec& run) {
  const BaseScenario& base = spec.bases[run.base];
  YAML::Node doc = YAML::Clone(base.document);
  doc["name"] = run.id;
  fs::path model = doc["model"].Scalar();
  if (model.is_relative()) model = base.file.parent_path() / model;
  doc["model"] = fs::absolute(model).lexically_normal().string();
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    const AxisSpec& axis = spec.axes[a];
    const double value = run.values[a];
    switch (axis.axis) {
      case Axis::seed:
        doc["sensor"]["seed"] = whole(value);
        break;
      case Axis::noise_scale: {
        YAML::Node noise = doc["sensor"]["noise_std"];
        for (std::size_t j = 0; j < noise.size(); ++j) noise[j] = shortest(noise[j].as<double>() * value);
        break;
      }
      case Axis::mass_scale:
        doc["controller"]["mass_scale"] = shortest(value);
        break;
      case Axis::limit_scale:
        scale_limits(doc["limits"], value);
        if (doc["limit_changes"]) {
          for (std::size_t i = 0; i < doc["limit_changes"].size(); ++i) scale_limits(doc["limit_changes"][i], value);
        }
        break;
      case Axis::speed: {
        YAML::Node law = doc["time_law"];
        if (law["travel_time"]) law["travel_time"] = shortest(law["travel_time"].as<double>() / value);
        if (law["speed"]) law["speed"] = shortest(law["speed"].as<double>() * value);
        if (law["ramp_time"]) law["ramp_time"] = shortest(law["ramp_time"].as<double>() / value);
        break;
      }
      case Axis::disturbance: {
        YAML::Node block = axis.random ? YAML::Clone(axis.random_block)
                                       : axis.blocks[static_cast<std::size_t>(value)];
        if (axis.random) block["noise"]["seed"] = whole(value);
        if (block.IsNull()) {
          doc.remove("disturbance");
        } else {
          doc["disturbance"] = YAML::Clone(block);
        }
        break;
      }
    }
  }
  YAML::Emitter out;
  out << doc;
  return std::string(out.c_str()) + "\n";
}

}  // namespace tss::sweep
