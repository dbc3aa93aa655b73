#pragma once
// A small valid filter scenario as YAML text (one step of the reference, both filters, 2 s), for
// the tests that drive the tss binary with it or with edits of it.

#include <string>

namespace tss::test {

inline std::string small_filter_scenario(const std::string& name) {
  return "kind: filter\nname: " + name + R"(
sample_time: 0.01
duration: 2
reference:
  - {t: 0.0, r: 0}
  - {t: 0.1, r: 1}
bounds:
  - {t: 0.0, dx: [-1, 1], ddx: [-2, 2], dddx: [-10, 10]}
filters: [proposed, zm2002]
)";
}

}  // namespace tss::test
