#include "io/csv_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "io/output_error.hpp"

namespace tss::io {

namespace {

constexpr std::size_t kBufferBytes = 1 << 20;

[[noreturn]] void fail(const std::filesystem::path& path, int error) {
  throw output_error("cannot write", path, error);
}

}  // namespace

char* format_csv_number(char* out, double value, int significant_digits) {
  if (significant_digits <= 0) {
    return std::to_chars(out, out + kMaxNumberChars, value).ptr;
  }
  const int n = std::snprintf(out, kMaxNumberChars, "%.*g", significant_digits, value);
  return out + (n < 0 ? 0 : std::min<int>(n, static_cast<int>(kMaxNumberChars) - 1));
}

CsvTraceWriter::CsvTraceWriter(std::filesystem::path path, int significant_digits)
    : path_(std::move(path)), digits_(significant_digits), buffer_(kBufferBytes + 64 * kMaxNumberChars) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(path_, errno);
  if (const char* limit = std::getenv("TSS_TEST_FAIL_WRITE_AFTER"); limit != nullptr && *limit != '\0') {
    fail_after_ = std::atoll(limit);
  }
}

CsvTraceWriter::~CsvTraceWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void CsvTraceWriter::begin(const std::vector<std::string>& columns, std::size_t) {
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (used_ + columns[c].size() + 1 > buffer_.size()) flush();
    if (columns[c].size() + 1 > buffer_.size()) buffer_.resize(columns[c].size() + 1);
    std::memcpy(buffer_.data() + used_, columns[c].data(), columns[c].size());
    used_ += columns[c].size();
    buffer_[used_++] = c + 1 < columns.size() ? ',' : '\n';
  }
}

void CsvTraceWriter::add_row(std::span<const double> row) {
  if (used_ + row.size() * (kMaxNumberChars + 1) > buffer_.size()) {
    flush();
    if (row.size() * (kMaxNumberChars + 1) > buffer_.size()) buffer_.resize(row.size() * (kMaxNumberChars + 1));
  }
  char* out = buffer_.data() + used_;
  for (std::size_t c = 0; c < row.size(); ++c) {
    out = format_csv_number(out, row[c], digits_);
    *out++ = ',';
  }
  if (!row.empty()) out[-1] = '\n';
  used_ = static_cast<std::size_t>(out - buffer_.data());
  if (used_ >= kBufferBytes) flush();
}

void CsvTraceWriter::flush() {
  const char* data = buffer_.data();
  std::size_t left = used_;
  while (left > 0) {
    if (fail_after_ >= 0 && written_ + left > static_cast<std::size_t>(fail_after_)) fail(path_, ENOSPC);
    const ssize_t n = ::write(fd_, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(path_, errno);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
    written_ += static_cast<std::size_t>(n);
  }
  used_ = 0;
}

void CsvTraceWriter::end() {
  flush();
  const bool synced = ::fsync(fd_) == 0;
  const int error = errno;
  const bool closed = ::close(fd_) == 0;
  fd_ = -1;
  if (!synced || !closed) fail(path_, synced ? errno : error);
}

}  // namespace tss::io
