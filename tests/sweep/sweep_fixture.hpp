#pragma once
// Short base scenarios for the sweep tests: the planar2 torque pair cut to 2.2 s (the motion ends
// at 0.5 s without scaling and at about 2 s with it), with the model path made absolute.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/temp_dir.hpp"

namespace tss::test {

inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Writes short-noscale.yaml and short-scaled.yaml into dir; returns nothing, names are fixed.
inline void write_short_bases(const TempDir& dir) {
  for (const char* kind : {"noscale", "scaled"}) {
    std::string text = read_file(std::string(TSS_SOURCE_DIR) + "/scenarios/manipulator/planar2-torque-" + kind + ".yaml");
    text = replaced(text, "duration: 2.5", "duration: 2.2");
    text = replaced(text, "model: ../../models/planar2.xml", "model: " TSS_SOURCE_DIR "/models/planar2.xml");
    text = replaced(text, std::string("name: planar2-torque-") + kind, std::string("name: short-") + kind);
    dir.write(std::string("short-") + kind + ".yaml", text);
  }
}

}  // namespace tss::test
