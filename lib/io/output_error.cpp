#include "io/output_error.hpp"

#include <system_error>

namespace tss::io {

OutputError output_error(const std::string& what, const std::filesystem::path& path, int errno_value) {
  return OutputError(what + " " + path.string() + ": " + std::generic_category().message(errno_value));
}

void create_output_folder(const std::filesystem::path& folder, const std::string& shown) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error || !std::filesystem::is_directory(folder)) {
    throw OutputError("cannot create output folder " + shown + ": " +
                      (error ? error.message() : "a file of that name exists"));
  }
}

}  // namespace tss::io
