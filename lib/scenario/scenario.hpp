#pragma once
// A scenario file as read: one of the two kinds (docs/contracts.md#scenario-files). A file is
// parsed and checked once, into this value; whatever runs, draws or checks it receives the
// value and tells the kinds apart by type (std::visit), not by the kind key's text.

#include <filesystem>
#include <variant>

#include "scenario/filter_scenario.hpp"
#include "scenario/manipulator_scenario.hpp"
#include "scenario/yaml_map.hpp"

namespace tss::scenario {

using Scenario = std::variant<FilterScenario, ManipulatorScenario>;

// Reads the scenario of the kind its `kind` key names. Throws io::InputError.
Scenario read_scenario(const YamlMap& root, const std::filesystem::path& file);

const Header& header_of(const Scenario& scenario);

// std::visit(Overloaded{[](const FilterScenario&) {...}, [](const ManipulatorScenario&) {...}}, s)
template <typename... Handlers>
struct Overloaded : Handlers... {
  using Handlers::operator()...;
};

}  // namespace tss::scenario
