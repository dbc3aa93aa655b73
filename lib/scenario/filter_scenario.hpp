#pragma once
// Scenarios of kind "filter" (docs/contracts.md#kind-filter): a reference of piecewise parabolas or a sampled
// signal, a schedule of bounds, and the filters to run on that same input.

#include <filesystem>
#include <string>
#include <vector>

#include "filter/types.hpp"
#include "scenario/common.hpp"

namespace tss::scenario {

// A parabola r + dr (t - t0) + ddr/2 (t - t0)^2 that holds from t0 to the next segment.
struct ReferenceSegment {
  double t = 0;
  double r = 0, dr = 0, ddr = 0;
};

// A sampled reference read from CSV; derivatives estimated by backward differences when absent.
struct SampledReference {
  std::vector<double> t, r, dr, ddr;
  bool has_derivatives = false;
};

struct BoundsRow {
  double t = 0;
  filter::Bounds bounds;
};

struct FilterScenario {
  Header header;
  std::filesystem::path file;
  filter::State initial;
  std::vector<ReferenceSegment> segments;  // used when sampled is empty
  SampledReference sampled;
  bool uses_sampled_reference = false;
  std::vector<BoundsRow> bounds;           // sorted by t, first row at t = 0
  std::vector<std::string> filters;        // "proposed", "zm2002"

  // The reference sample at time t: on the parabola of the segment (or CSV sample) in force.
  filter::Reference reference_at(double t) const;
  const filter::Bounds& bounds_at(double t) const;
  // Times at which the reference jumps to a new segment (for time-to-reach statistics).
  std::vector<double> breakpoints() const;
};

inline const std::vector<std::string>& known_filters() {
  static const std::vector<std::string> names{"proposed", "zm2002"};
  return names;
}

// Checks bounds: finite, min <= 0 <= max, dddx_min < 0 < dddx_max. Throws via map.fail.
filter::Bounds read_bounds(const YamlMap& row, const std::string& velocity_key,
                           const std::string& acceleration_key, const std::string& jerk_key);

FilterScenario read_filter_scenario(const YamlMap& root, const std::filesystem::path& file);

}  // namespace tss::scenario
