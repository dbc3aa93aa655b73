#include "io/atomic_file.hpp"

#include <cerrno>
#include <system_error>

#include <unistd.h>

#include "io/output_error.hpp"

namespace tss::io {

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  temporary_ = target_;
  temporary_ += ".tmp" + std::to_string(::getpid());
  file_ = std::fopen(temporary_.c_str(), "wb");
  if (file_ == nullptr) {
    throw output_error("cannot write", target_, errno);
  }
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) {
    std::fclose(file_);
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
}

void AtomicFile::write(const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) {
    throw output_error("write failed on", temporary_, errno);
  }
}

void AtomicFile::commit() {
  const bool flushed = std::fflush(file_) == 0 && ::fsync(::fileno(file_)) == 0;
  int reason = flushed ? 0 : errno;
  const bool closed = std::fclose(file_) == 0;
  if (!closed && reason == 0) reason = errno;
  file_ = nullptr;
  std::error_code error;
  if (flushed && closed) std::filesystem::rename(temporary_, target_, error);
  if (error) reason = error.value();
  if (!flushed || !closed || error) {
    std::filesystem::remove(temporary_, error);
    throw output_error("cannot finish writing", target_, reason);
  }
}

void write_file_atomically(const std::filesystem::path& target, const std::string& text) {
  AtomicFile file(target);
  file.write(text);
  file.commit();
}

}  // namespace tss::io
