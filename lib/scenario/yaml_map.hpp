#pragma once
// Strict reading of YAML mappings: every read names the file, line and dotted key path on
// error, numbers must be finite, and finish() rejects keys nobody asked for.

#include <filesystem>
#include <optional>
#include <set>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "io/input_error.hpp"

namespace tss::scenario {

class YamlMap {
 public:
  // node must be a mapping; path is the dotted key path of node ("" for the document root).
  YamlMap(YAML::Node node, std::string file, std::string path);

  bool has(const std::string& key) const;

  double number(const std::string& key) const;
  double number_or(const std::string& key, double fallback) const;
  long integer(const std::string& key) const;
  long integer_or(const std::string& key, long fallback) const;
  // A random generator's seed: a whole number in [0, 2^64 - 1] (the range of the generators).
  std::uint64_t seed(const std::string& key) const;
  std::string text(const std::string& key) const;
  std::string text_or(const std::string& key, const std::string& fallback) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  // A two-element sequence [lower, upper] with lower <= upper.
  std::pair<double, double> interval(const std::string& key) const;
  // A sequence of finite numbers; when expected_size >= 0 its length must match.
  std::vector<double> numbers(const std::string& key, long expected_size = -1) const;
  std::vector<std::string> texts(const std::string& key) const;
  YamlMap map(const std::string& key) const;
  std::vector<YamlMap> maps(const std::string& key) const;  // a sequence of mappings
  // The raw node, for callers that accept several shapes; marks the key as used.
  YAML::Node node(const std::string& key) const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  [[noreturn]] void fail_here(const std::string& message) const;
  io::SourceLocation location(const std::string& key) const;
  std::string key_path(const std::string& key) const;
  const std::string& file() const { return file_; }
  // The mapping itself, for callers that compare whole documents (reading does not change it).
  const YAML::Node& document() const { return node_; }
  const std::string& path() const { return path_; }

  // Throws naming the first key that was never read.
  void finish() const;

 private:
  YAML::Node required(const std::string& key) const;
  double to_number(const YAML::Node& value, const std::string& key_for_errors) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  mutable std::set<std::string> used_;
};

// Largest scenario file read (a device such as /dev/zero, or a huge file, is refused unparsed).
inline constexpr std::size_t kMaxScenarioBytes = 4 * 1024 * 1024;

// Loads a YAML file whose document is a mapping. Parse errors become InputError with the line;
// a directory, a file over kMaxScenarioBytes, bytes that are not UTF-8 and nesting past the
// reader's depth limit are InputErrors too.
YamlMap load_yaml_file(const std::filesystem::path& file);

io::SourceLocation location_of(const YAML::Node& node, const std::string& file);

}  // namespace tss::scenario
