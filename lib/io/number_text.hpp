#pragma once
// Numbers in text meant for people (input errors, a run's notes): `digits` significant digits.

#include <cstdio>
#include <string>

namespace tss::io {

inline std::string number_text(double value, int digits) {
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return text;
}

}  // namespace tss::io
