#include "scenario/yaml_map.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <system_error>

#include <yaml-cpp/depthguard.h>

namespace tss::scenario {

namespace {

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    default: return "an undefined value";
  }
}

}  // namespace

io::SourceLocation location_of(const YAML::Node& node, const std::string& file) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return {file, 0, 0};
  return {file, mark.line + 1, mark.column + 1};
}

YamlMap::YamlMap(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) fail_here("expected a mapping, found " + describe(node_));
  // yaml-cpp keeps duplicate keys and lookups see only the first: refuse them.
  std::set<std::string> seen;
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (!seen.insert(key).second) {
      throw io::InputError(location_of(entry.first, file_), key_path(key), "key given twice");
    }
  }
}

std::string YamlMap::key_path(const std::string& key) const {
  if (path_.empty()) return key;
  if (key.empty()) return path_;
  return path_ + "." + key;
}

io::SourceLocation YamlMap::location(const std::string& key) const {
  if (!key.empty() && node_[key]) return location_of(node_[key], file_);
  return location_of(node_, file_);
}

void YamlMap::fail(const std::string& key, const std::string& message) const {
  throw io::InputError(location(key), key_path(key), message);
}

void YamlMap::fail_here(const std::string& message) const {
  throw io::InputError(location_of(node_, file_), path_, message);
}

bool YamlMap::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node YamlMap::required(const std::string& key) const {
  used_.insert(key);
  const YAML::Node value = node_[key];
  if (!value) fail("", "missing required key '" + key_path(key) + "'");
  return value;
}

double YamlMap::to_number(const YAML::Node& value, const std::string& key) const {
  double number = 0;
  if (!value.IsScalar() || !YAML::convert<double>::decode(value, number)) {
    throw io::InputError(location_of(value, file_), key_path(key),
                         "expected a number, found " + describe(value));
  }
  if (!std::isfinite(number)) {
    throw io::InputError(location_of(value, file_), key_path(key),
                         "expected a finite number, found " + describe(value));
  }
  return number;
}

double YamlMap::number(const std::string& key) const { return to_number(required(key), key); }

double YamlMap::number_or(const std::string& key, double fallback) const {
  return has(key) ? number(key) : (used_.insert(key), fallback);
}

long YamlMap::integer(const std::string& key) const {
  const YAML::Node value = required(key);
  long number = 0;
  if (!value.IsScalar() || !YAML::convert<long>::decode(value, number)) {
    fail(key, "expected a whole number, found " + describe(value));
  }
  return number;
}

std::uint64_t YamlMap::seed(const std::string& key) const {
  const YAML::Node value = required(key);
  std::uint64_t number = 0;
  const std::string& text = value.IsScalar() ? value.Scalar() : std::string();
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, number);
  if (!value.IsScalar() || text.empty() || error != std::errc() || stop != end) {
    fail(key, "expected a whole number in [0, 18446744073709551615], found " + describe(value));
  }
  return number;
}

long YamlMap::integer_or(const std::string& key, long fallback) const {
  return has(key) ? integer(key) : (used_.insert(key), fallback);
}

std::string YamlMap::text(const std::string& key) const {
  const YAML::Node value = required(key);
  if (!value.IsScalar()) fail(key, "expected text, found " + describe(value));
  return value.Scalar();
}

std::string YamlMap::text_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : (used_.insert(key), fallback);
}

bool YamlMap::boolean_or(const std::string& key, bool fallback) const {
  used_.insert(key);
  if (!has(key)) return fallback;
  const YAML::Node value = node_[key];
  bool flag = false;
  if (!value.IsScalar() || !YAML::convert<bool>::decode(value, flag)) {
    fail(key, "expected true or false, found " + describe(value));
  }
  return flag;
}

std::pair<double, double> YamlMap::interval(const std::string& key) const {
  const std::vector<double> pair = numbers(key, 2);
  if (pair[0] > pair[1]) {
    fail(key, "expected [lower, upper] with lower <= upper, found [" + std::to_string(pair[0]) +
                  ", " + std::to_string(pair[1]) + "]");
  }
  return {pair[0], pair[1]};
}

std::vector<double> YamlMap::numbers(const std::string& key, long expected_size) const {
  const YAML::Node value = required(key);
  if (!value.IsSequence()) fail(key, "expected a list of numbers, found " + describe(value));
  if (expected_size >= 0 && static_cast<long>(value.size()) != expected_size) {
    fail(key, "expected a list of " + std::to_string(expected_size) + " numbers, found " +
                  std::to_string(value.size()));
  }
  std::vector<double> out;
  out.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    out.push_back(to_number(value[i], key + "[" + std::to_string(i) + "]"));
  }
  return out;
}

std::vector<std::string> YamlMap::texts(const std::string& key) const {
  const YAML::Node value = required(key);
  if (!value.IsSequence()) fail(key, "expected a list of names, found " + describe(value));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (!value[i].IsScalar()) {
      throw io::InputError(location_of(value[i], file_), key_path(key) + "[" + std::to_string(i) + "]",
                           "expected a name, found " + describe(value[i]));
    }
    out.push_back(value[i].Scalar());
  }
  return out;
}

YamlMap YamlMap::map(const std::string& key) const {
  return YamlMap(required(key), file_, key_path(key));
}

std::vector<YamlMap> YamlMap::maps(const std::string& key) const {
  const YAML::Node value = required(key);
  if (!value.IsSequence()) fail(key, "expected a list, found " + describe(value));
  std::vector<YamlMap> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    out.emplace_back(value[i], file_, key_path(key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

YAML::Node YamlMap::node(const std::string& key) const { return required(key); }

void YamlMap::finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (!used_.contains(key)) {
      throw io::InputError(location_of(entry.first, file_), key_path(key), "unknown key");
    }
  }
}

namespace {

// Reads at most kMaxScenarioBytes (+1 to notice more): a device like /dev/zero or a huge file
// is refused before the parser sees it.
std::string read_bounded(const std::filesystem::path& file) {
  std::error_code error;
  if (std::filesystem::is_directory(file, error)) {
    throw io::InputError({file.string(), 0, 0}, "", "is a directory, expected a scenario file (YAML)");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw io::InputError({file.string(), 0, 0}, "", "cannot open scenario file");
  std::string text(kMaxScenarioBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw io::InputError({file.string(), 0, 0}, "", "cannot read scenario file");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxScenarioBytes) {
    throw io::InputError({file.string(), 0, 0}, "",
                         "larger than the " + std::to_string(kMaxScenarioBytes / (1024 * 1024)) +
                             " MB limit for scenario files");
  }
  return text;
}

// Where the first byte that is not UTF-8 is, so the error can point at it (yaml-cpp would
// pass it on into names and messages).
void require_utf8(const std::string& text, const std::filesystem::path& file) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    std::size_t length = byte < 0x80 ? 1 : (byte >> 5) == 0x6 ? 2 : (byte >> 4) == 0xE ? 3 : (byte >> 3) == 0x1E ? 4 : 0;
    bool valid = length > 0 && i + length <= text.size() && !(length == 2 && byte < 0xC2);
    for (std::size_t k = 1; valid && k < length; ++k) {
      valid = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
    }
    if (!valid) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", byte);
      throw io::InputError({file.string(), line, column}, "",
                           std::string("byte ") + hex + " is not UTF-8 (scenario files are UTF-8 text)");
    }
    if (byte == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += length;
  }
}

}  // namespace

YamlMap load_yaml_file(const std::filesystem::path& file) {
  const std::string text = read_bounded(file);
  require_utf8(text, file);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& error) {
    throw io::InputError({file.string(), error.mark.line + 1, error.mark.column + 1}, "",
                         "YAML nesting too deep (the reader stops at about 500 levels)");
  } catch (const YAML::Exception& error) {
    const int line = error.mark.is_null() ? 0 : error.mark.line + 1;
    const int column = error.mark.is_null() ? 0 : error.mark.column + 1;
    throw io::InputError({file.string(), line, column}, "", "YAML syntax error: " + error.msg);
  }
  if (!root || root.IsNull()) throw io::InputError({file.string(), 0, 0}, "", "the file is empty");
  return YamlMap(root, file.string(), "");
}

}  // namespace tss::scenario
