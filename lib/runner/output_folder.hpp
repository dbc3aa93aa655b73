#pragma once
// A run's output folder appears as one complete set of files or not at all, and one run at a
// time writes it:
// - a lock: DIR.lock beside the folder, held with flock(2) for the whole run and holding the
//   holder's PID; a second run into DIR fails at once (io::OutputError naming the PID);
// - everything is written into DIR.tmp-PID beside DIR, renamed to DIR by commit(); an
//   existing DIR is renamed aside to DIR.old-PID first and removed after (the only moment
//   without DIR is between the two renames);
// - without commit() (an error, an exception, SIGINT/SIGTERM unwinding) the temporary
//   folder is removed; the lock file is removed in every case.
// An existing DIR is replaced only if it holds nothing but files a run writes (trace.csv,
// summary.json, the PNGs, video.mp4): a folder with anything else is refused, not deleted.

#include <filesystem>
#include <functional>
#include <string>

namespace tss::runner {

class OutputFolder {
 public:
  // Throws io::OutputError if the folder cannot be made, is locked or holds other files.
  explicit OutputFolder(std::filesystem::path target);
  // The same for another writer (e.g. a sweep): an existing DIR is replaced only if
  // replaceable accepts every entry in it; writer names it in the refusal ("a sweep").
  OutputFolder(std::filesystem::path target,
               const std::function<bool(const std::filesystem::directory_entry&)>& replaceable,
               const std::string& writer);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::filesystem::path& target() const { return target_; }
  // Where the files go until commit().
  const std::filesystem::path& staging() const { return staging_; }
  // Moves the staging folder into place. Throws io::OutputError.
  void commit();

  // Free bytes on the file system of the staging folder.
  double free_bytes() const;

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  std::filesystem::path lock_path_;
  int lock_fd_ = -1;
  bool committed_ = false;
};

// The names a run writes into its folder.
bool is_run_output_name(const std::string& file_name);

}  // namespace tss::runner
