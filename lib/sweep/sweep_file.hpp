#pragma once
// Reading a sweep file and expanding it into runs (docs/contracts.md#sweep-files). Internal to
// lib/sweep.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "io/input_error.hpp"

namespace tss::sweep {

// The axes a sweep varies, in the order of the table columns.
enum class Axis { seed, noise_scale, mass_scale, limit_scale, speed, disturbance };
inline constexpr Axis kAxes[] = {Axis::seed, Axis::noise_scale, Axis::mass_scale,
                                 Axis::limit_scale, Axis::speed, Axis::disturbance};
const char* axis_name(Axis axis);

struct AxisSpec {
  Axis axis = Axis::seed;
  io::SourceLocation where;  // of the axis key, for errors of the runs it makes
  // A list: one value per entry (seed: whole numbers; disturbance: an index into blocks).
  std::vector<double> values;
  std::vector<YAML::Node> blocks;  // disturbance: the blocks (a null node: none)
  // Random: drawn once per draw. Numbers uniform in [low, high]; a seed or a disturbance
  // noise seed uniform in [0, 2^31 - 1].
  bool random = false;
  double low = 0, high = 0;
  YAML::Node random_block;  // disturbance: the block whose noise.seed is drawn
};

struct BaseScenario {
  std::filesystem::path file;  // absolute
  std::string name;
  YAML::Node document;         // as read, checked as a scenario
};

struct SweepSpec {
  std::filesystem::path file;
  std::string name;
  std::vector<BaseScenario> bases;
  std::vector<AxisSpec> axes;  // only the axes given, in kAxes order
  io::SourceLocation axes_where;  // of the axes key: where an expanded scenario's error is reported
  long draws = 0;              // random draws (0: no random axis)
  std::uint64_t draw_seed = 0;
};

// Throws io::InputError naming the file, line and key.
SweepSpec read_sweep_file(const std::filesystem::path& file);

// One run: its base, and a value for every axis of the spec (spec.axes order).
struct RunSpec {
  long index = 0;
  std::string id;  // zero-padded index and base name: the run's scenario name and folder
  std::size_t base = 0;
  std::vector<double> values;  // disturbance: list index, or the drawn noise seed
};

// Every run in order: base outermost, then the list axes (last fastest), then the draws.
// Each draw gives every random axis one value, the same for every base and list combination.
std::vector<RunSpec> expand(const SweepSpec& spec);

// The expanded scenario file of one run: the base with its name, model path (absolute) and
// the axis values applied.
std::string expanded_scenario(const SweepSpec& spec, const RunSpec& run);

}  // namespace tss::sweep
