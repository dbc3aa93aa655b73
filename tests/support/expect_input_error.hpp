#pragma once
// Checks that an action fails with an InputError that says where: the file, the 1-based line
// and the dotted key path (all three must appear in the message, as users see only that).
// An empty key_path is for errors that concern no key (YAML syntax).

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "io/input_error.hpp"

namespace tss::test {

template <typename Action>
::testing::AssertionResult fails_at(Action&& action, const std::filesystem::path& file, int line,
                                    const std::string& key_path, const std::string& words = "") {
  try {
    action();
  } catch (const io::InputError& error) {
    const std::string what = error.what();
    const std::string place = file.string() + ":" + std::to_string(line) + ":";
    if (error.where().file != file.string() || error.where().line != line ||
        what.rfind(place, 0) != 0) {
      return ::testing::AssertionFailure() << "expected the error at " << place << " got: " << what;
    }
    if (!key_path.empty() && what.find("'" + key_path + "'") == std::string::npos) {
      return ::testing::AssertionFailure() << "key path '" << key_path << "' not named in: " << what;
    }
    if (what.find(words) == std::string::npos) {
      return ::testing::AssertionFailure() << "'" << words << "' not in: " << what;
    }
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "no InputError (expected one at line " << line
                                       << " naming '" << key_path << "')";
}

}  // namespace tss::test
