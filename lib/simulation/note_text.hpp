#pragma once
// Numbers in a run's notes (summary.json `notes`, `tss: note:` lines): four significant digits,
// enough to read a torque against its limit.

#include <cstdio>
#include <string>

namespace tss::simulation {

inline std::string note_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

}  // namespace tss::simulation
