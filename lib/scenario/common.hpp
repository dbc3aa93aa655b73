#pragma once
// Keys every scenario has (docs/contracts.md#common-keys): kind, name, sample_time, duration.

#include <string>

#include "scenario/yaml_map.hpp"

namespace tss::scenario {

struct Header {
  std::string kind;
  std::string name;
  double sample_time = 0;  // control period T [s]
  double duration = 0;     // [s]
  long sample_count() const;  // samples at t = 0, T, ..., covering [0, duration]
};

// Reads and checks the header keys of a scenario document.
Header read_header(const YamlMap& root);

}  // namespace tss::scenario
