#include "scenario/common.hpp"

#include <cmath>

namespace tss::scenario {

long Header::sample_count() const {
  return static_cast<long>(std::floor(duration / sample_time + 1e-9)) + 1;
}

Header read_header(const YamlMap& root) {
  Header header;
  header.kind = root.text("kind");
  header.name = root.text("name");
  // The name becomes a folder (results/runs/<name>/) and a golden file (<name>.csv): it must be
  // one plain file name, not a path and not "." or "..".
  if (header.name.empty() || header.name == "." || header.name == ".." ||
      header.name.find_first_of(std::string("/\0", 2)) != std::string::npos) {
    std::string shown;
    for (const char c : header.name) shown += c == '\0' ? std::string("\\0") : std::string(1, c);
    root.fail("name", "expected a plain file name (not empty, '.' or '..', no '/' or NUL byte), found '" +
                          shown + "'");
  }
  header.sample_time = root.number("sample_time");
  if (!(header.sample_time > 0) || header.sample_time > 1) {
    root.fail("sample_time", "expected a period in (0, 1] s");
  }
  header.duration = root.number("duration");
  if (!(header.duration > 0)) root.fail("duration", "expected a positive duration in s");
  if (header.duration / header.sample_time > 1e8) {
    root.fail("duration", "more than 1e8 samples; shorten the run or lengthen sample_time");
  }
  return header;
}

}  // namespace tss::scenario
