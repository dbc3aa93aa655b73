#pragma once
// An output that cannot be written (a run's folder or files, the figures, a golden trace): exit
// status 2, like a bad input (docs/contracts.md#exit-status). io raises it itself, naming the
// file or folder and the system's reason, so that no caller has to re-wrap what io throws.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace tss::io {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "WHAT PATH: REASON", REASON the text of the errno value.
OutputError output_error(const std::string& what, const std::filesystem::path& path, int errno_value);

// Creates folder and its parents unless it is a folder already. Throws OutputError
// "cannot create output folder SHOWN: REASON" (the system's reason, or that a file of that name
// exists); SHOWN is the folder the user asked for, which may be below folder.
void create_output_folder(const std::filesystem::path& folder, const std::string& shown);

}  // namespace tss::io
