#pragma once
// Scenario text for the manipulator tests: a valid base scenario per model, written to a fresh
// temporary folder so that error messages name a real file.

#include <filesystem>
#include <string>
#include <vector>

#include "io/input_error.hpp"
#include "scenario/manipulator_scenario.hpp"

namespace tss::testing {

std::filesystem::path source_dir();
std::filesystem::path model_path(const std::string& name);  // models/<name>.xml
// Every scaled scenario of scenarios/manipulator (*-scaled.yaml), sorted.
std::vector<std::filesystem::path> scaled_scenario_files();

// A planar2 scenario (line path, quintic law) as YAML text; the options switch parts of it.
struct Planar2Options {
  double noise_std = 0;
  double quantisation = 0;
  double mass_scale = 1;
  double duration = 2.0;
  double travel_time = 1.5;
  std::string jerk_psd = "[1.0e6, 1.0e6]";
};
std::string planar2_yaml(const Planar2Options& options = {});

// Writes text to <temp>/<name>.yaml and returns the path.
std::filesystem::path write_scenario(const std::string& name, const std::string& text);
// Writes then reads the scenario (throws io::InputError like the real reader).
scenario::ManipulatorScenario load_scenario(const std::string& name, const std::string& text);

// Reads text as a scenario and returns the InputError it must raise (a test failure if none).
io::InputError error_of(const std::string& name, const std::string& text);

// Expects reading text to fail at key and line with a message containing message_part.
void expect_error(const std::string& name, const std::string& text, const std::string& key, int line,
                  const std::string& message_part);

// Replaces the first occurrence of from (which must exist) by to.
std::string replace(std::string text, const std::string& from, const std::string& to);

}  // namespace tss::testing
