#pragma once
// Numbers in input errors: six significant digits, enough to find the value in the file.

#include <cstdio>
#include <string>

namespace tss::scenario {

inline std::string format_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

}  // namespace tss::scenario
