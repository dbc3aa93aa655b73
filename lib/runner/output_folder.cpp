#include "runner/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "io/output_error.hpp"

namespace tss::runner {

namespace fs = std::filesystem;

namespace {

std::string reason(int error) { return std::generic_category().message(error); }

// The folder as a plain path without a trailing '/' or '.' components, so that DIR.tmp-PID and
// DIR.lock are siblings of DIR.
fs::path normalised(const fs::path& dir) {
  fs::path path = fs::absolute(dir).lexically_normal();
  if (path.filename().empty()) path = path.parent_path();
  return path;
}

}  // namespace

bool is_run_output_name(const std::string& name) {
  for (const char* known : {"trace.csv", "summary.json", "filter.png", "parameter.png", "joints.png", "torques.png",
                            "video.mp4"}) {
    if (name == known) return true;
  }
  return false;
}

OutputFolder::OutputFolder(fs::path target)
    : OutputFolder(
          std::move(target),
          [](const fs::directory_entry& entry) {
            return is_run_output_name(entry.path().filename().string()) && entry.is_regular_file();
          },
          "a run") {}

OutputFolder::OutputFolder(fs::path target, const std::function<bool(const fs::directory_entry&)>& replaceable,
                           const std::string& writer)
    : target_(normalised(target)) {
  if (target_ == target_.root_path()) throw io::OutputError("cannot use " + target_.string() + " as an output folder");
  const std::string shown = target.string();
  io::create_output_folder(target_.parent_path(), shown);
  std::error_code error;
  if (fs::exists(fs::symlink_status(target_)) && !fs::is_directory(fs::symlink_status(target_))) {
    throw io::OutputError("cannot create output folder " + shown + ": a file of that name exists");
  }

  // The lock, held until destruction. A lock file may be unlinked by its previous holder
  // between our open and our flock: then the file we hold is not the one at the path; retry.
  lock_path_ = target_;
  lock_path_ += ".lock";
  for (int attempt = 0;; ++attempt) {
    lock_fd_ = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock_fd_ < 0) {
      throw io::OutputError("cannot create output folder " + shown + ": cannot create the lock file " +
                        lock_path_.string() + ": " + reason(errno));
    }
    if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
      const int flock_error = errno;
      char holder[32] = {};
      const ssize_t n = ::pread(lock_fd_, holder, sizeof holder - 1, 0);
      ::close(lock_fd_);
      lock_fd_ = -1;
      if (flock_error == EWOULDBLOCK) {
        std::string pid = n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : "unknown";
        while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
        throw io::OutputError("output folder " + shown + " is in use by another tss run (pid " + pid + ", lock file " +
                          lock_path_.string() + "); wait for it or choose another folder");
      }
      throw io::OutputError("cannot lock " + lock_path_.string() + ": " + reason(flock_error));
    }
    struct stat held {}, named {};
    if (::fstat(lock_fd_, &held) == 0 && ::stat(lock_path_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev) {
      break;
    }
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (attempt == 100) throw io::OutputError("cannot lock " + lock_path_.string() + ": it keeps being replaced");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(lock_fd_, 0) != 0 || ::pwrite(lock_fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    const int write_error = errno;
    ::unlink(lock_path_.c_str());
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw io::OutputError("cannot write the lock file " + lock_path_.string() + ": " + reason(write_error));
  }

  try {
    if (fs::is_directory(target_)) {
      for (const auto& entry : fs::directory_iterator(target_)) {
        const std::string name = entry.path().filename().string();
        if (!replaceable(entry)) {
          throw io::OutputError("output folder " + shown + " holds '" + name + "', which " + writer +
                            " does not write; " + writer +
                            " replaces the whole folder, so choose an empty or new folder");
        }
      }
    }
    staging_ = target_;
    staging_ += ".tmp-" + std::to_string(::getpid());
    fs::remove_all(staging_, error);  // left by a killed run that had our PID
    if (!fs::create_directory(staging_, error) || error) {
      throw io::OutputError("cannot create output folder " + shown + ": " +
                        (error ? error.message() : std::string("cannot create ") + staging_.string()));
    }
  } catch (...) {
    ::unlink(lock_path_.c_str());
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw;
  }
}

OutputFolder::~OutputFolder() {
  std::error_code ignored;
  if (!committed_ && !staging_.empty()) fs::remove_all(staging_, ignored);
  if (lock_fd_ >= 0) {
    ::unlink(lock_path_.c_str());  // while still holding it: see the retry in the constructor
    ::close(lock_fd_);
  }
}

double OutputFolder::free_bytes() const {
  struct statvfs info {};
  if (::statvfs(staging_.c_str(), &info) != 0) return 1e300;
  return static_cast<double>(info.f_bavail) * static_cast<double>(info.f_frsize);
}

void OutputFolder::commit() {
  std::error_code error;
  fs::path old;
  if (fs::exists(fs::symlink_status(target_))) {
    old = target_;
    old += ".old-" + std::to_string(::getpid());
    fs::remove_all(old, error);
    fs::rename(target_, old, error);
    if (error) throw io::OutputError("cannot replace " + target_.string() + ": " + error.message());
  }
  fs::rename(staging_, target_, error);
  if (error) {
    std::error_code ignored;
    if (!old.empty()) fs::rename(old, target_, ignored);  // put the previous run back
    throw io::OutputError("cannot move " + staging_.string() + " to " + target_.string() + ": " + error.message());
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, error);
  // Make the renames durable.
  const int dir = ::open(target_.parent_path().c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace tss::runner
