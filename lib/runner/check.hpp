#pragma once
// Regression check (docs/contracts.md#command-line `tss check`): every scenario under scenarios/ is run and its
// trace compared with its golden trace in results/golden/<name>.csv.
//
// Goldens keep every k-th row (k chosen so a golden holds at most max_golden_rows rows, row 0
// always kept) with golden_digits significant digits, to stay small; the check decimates the
// fresh trace the same way, k being read back from the golden's t column, and compares within
// a tolerance well above the rounding to golden_digits.
//
// Every scenario is tried and every problem reported, not only the first: a scenario that does
// not read or run (invalid), two scenarios with the same name (they would share one golden;
// neither is run), and goldens whose name no scenario has (orphans, reported when all scenarios
// are checked).

#include <filesystem>
#include <string>
#include <vector>

#include "io/trace_compare.hpp"

namespace tss::runner {

struct CheckOptions {
  std::filesystem::path scenarios_dir = "scenarios";
  std::filesystem::path golden_dir = "results/golden";
  bool update = false;  // write goldens instead of comparing
  // Only the scenarios of these names (checked or updated); empty: all. A name no scenario has
  // is an io::InputError, raised before anything is run.
  std::vector<std::string> names;
  io::Tolerance tolerance{1e-7, 1e-9};
  std::size_t max_golden_rows = 400;
  int golden_digits = 10;
};

struct CheckEntry {
  std::filesystem::path scenario;  // for an orphan: the golden file
  std::string name;
  enum class Outcome { same, differ, missing_golden, updated, invalid, duplicate_name, orphan_golden } outcome =
      Outcome::same;
  std::string report;  // the comparison report, the input error, or the other files of a duplicate
};

// Scenario files (*.yaml, not *.sweep.yaml) under dir, sorted.
std::vector<std::filesystem::path> find_scenarios(const std::filesystem::path& dir);

// Throws io::InputError for a missing or empty scenario folder and for an unknown name in
// options.names; every other problem is an entry.
std::vector<CheckEntry> check_goldens(const CheckOptions& options);

}  // namespace tss::runner
