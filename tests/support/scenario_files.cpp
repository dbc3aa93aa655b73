#include <gtest/gtest.h>

#include "support/scenario_files.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include "scenario/yaml_map.hpp"

namespace tss::testing {

std::filesystem::path source_dir() { return TSS_SOURCE_DIR; }

std::filesystem::path model_path(const std::string& name) {
  return source_dir() / "models" / (name + ".xml");
}

std::vector<std::filesystem::path> scaled_scenario_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(source_dir() / "scenarios/manipulator")) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 12 && name.compare(name.size() - 12, 12, "-scaled.yaml") == 0) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string planar2_yaml(const Planar2Options& o) {
  const auto num = [](double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return std::string(buffer);
  };
  return "kind: manipulator\n"
         "name: planar2-test\n"
         "sample_time: 0.001\n"
         "duration: " + num(o.duration) + "\n"
         "model: " + model_path("planar2").string() + "\n"
         "physics_substeps: 4\n"
         "sensor:\n"
         "  noise_std: [" + num(o.noise_std) + ", " + num(o.noise_std) + "]\n"
         "  quantisation: [" + num(o.quantisation) + ", " + num(o.quantisation) + "]\n"
         "  seed: 7\n"
         "estimator:\n"
         "  jerk_psd: " + o.jerk_psd + "\n"
         "controller:\n"
         "  kp: [400, 400]\n"
         "  kd: [40, 40]\n"
         "  mass_scale: " + num(o.mass_scale) + "\n"
         "path:\n"
         "  type: line\n"
         "  start: [-1.2, 0.8]\n"
         "  end: [0.6, -0.4]\n"
         "time_law:\n"
         "  type: quintic\n"
         "  travel_time: " + num(o.travel_time) + "\n"
         "  start: 0.1\n"
         "limits:\n"
         "  velocity:     [[-2.5, 2.5], [-3.0, 3.0]]\n"
         "  acceleration: [[-8, 8], [-10, 10]]\n"
         "  jerk:         [[-60, 60], [-80, 80]]\n"
         "  torque:       [[-50, 50], [-20, 20]]\n"
         "  torque_rate:  [[-1500, 1500], [-800, 800]]\n"
         "scaling: false\n";
}

std::filesystem::path write_scenario(const std::string& name, const std::string& text) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("tss_scenario_files_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / (name + ".yaml");
  std::ofstream(file) << text;
  return file;
}

scenario::ManipulatorScenario load_scenario(const std::string& name, const std::string& text) {
  const std::filesystem::path file = write_scenario(name, text);
  return scenario::read_manipulator_scenario(scenario::load_yaml_file(file), file);
}

io::InputError error_of(const std::string& name, const std::string& text) {
  try {
    load_scenario(name, text);
  } catch (const io::InputError& error) {
    return error;
  }
  ADD_FAILURE() << name << ": no InputError";
  return io::InputError({}, "", "none");
}

void expect_error(const std::string& name, const std::string& text, const std::string& key, int line,
                  const std::string& message_part) {
  const io::InputError e = error_of(name, text);
  EXPECT_EQ(e.key(), key) << e.what();
  EXPECT_EQ(e.where().line, line) << e.what();
  EXPECT_EQ(e.where().file, write_scenario(name, text).string()) << e.what();
  EXPECT_NE(std::string(e.what()).find(message_part), std::string::npos) << e.what();
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test scenario has no '" + from + "'");
  return text.replace(at, from.size(), to);
}

}  // namespace tss::testing
