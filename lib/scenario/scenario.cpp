#include "scenario/scenario.hpp"

#include <string>

namespace tss::scenario {

Scenario read_scenario(const YamlMap& root, const std::filesystem::path& file) {
  // The one place the kind key's text matters: which reader reads the file.
  const std::string kind = root.text("kind");
  if (kind == "filter") return read_filter_scenario(root, file);
  if (kind == "manipulator") return read_manipulator_scenario(root, file);
  root.fail("kind", "expected 'filter' or 'manipulator', found '" + kind + "'");
}

const Header& header_of(const Scenario& scenario) {
  return std::visit([](const auto& s) -> const Header& { return s.header; }, scenario);
}

}  // namespace tss::scenario
