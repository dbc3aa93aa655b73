#pragma once
// Scenarios of kind "filter" (docs/contracts.md#kind-filter): a reference of piecewise parabolas or a sampled
// signal, a schedule of bounds, and the filters to run on that same input.

#include <filesystem>
#include <string>
#include <vector>

#include "filter/types.hpp"
#include "schedule/schedule.hpp"
#include "scenario/common.hpp"

namespace tss::scenario {

struct FilterScenario {
  Header header;
  std::filesystem::path file;
  filter::State initial;
  // Rows (t0, r, dr, ddr): the parabola r + dr (t - t0) + ddr/2 (t - t0)^2 holds from t0 to the
  // next row. The segments of the file, or the samples of a CSV reference (derivatives from
  // the file, or backward differences when it has no dr column). First row at t = 0.
  schedule::Schedule<filter::Reference> reference;
  bool uses_sampled_reference = false;
  bool sampled_has_derivatives = false;  // a CSV reference with a dr column
  schedule::Schedule<filter::Bounds> bounds;  // first row at t = 0
  std::vector<std::string> filters;        // "proposed", "zm2002"

  // The reference sample at time t: on the parabola of the row in force.
  filter::Reference reference_at(double t) const;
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
