#include "io/atomic_file.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "io/output_error.hpp"
#include "support/temp_dir.hpp"

namespace tss::io {
namespace {

namespace fs = std::filesystem;

std::size_t entries(const fs::path& dir) {
  std::size_t count = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++count;
  return count;
}

TEST(AtomicFile, UncommittedFileLeavesNothingBehind) {
  test::TempDir dir;
  const fs::path target = dir.path() / "out.txt";
  fs::path temporary;
  {
    AtomicFile file(target);
    temporary = file.temporary();
    file.write("partial");
    EXPECT_TRUE(fs::exists(temporary));
    EXPECT_FALSE(fs::exists(target));
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_FALSE(fs::exists(temporary));
  EXPECT_EQ(entries(dir.path()), 0u);
}

TEST(AtomicFile, ExceptionBeforeCommitLeavesNothingBehind) {
  test::TempDir dir;
  const fs::path target = dir.path() / "out.txt";
  try {
    AtomicFile file(target);
    file.write("half a result");
    throw std::runtime_error("simulated failure while producing output");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(entries(dir.path()), 0u);
}

TEST(AtomicFile, CommitReplacesAnExistingFileWhole) {
  test::TempDir dir;
  const fs::path target = dir.write("out.txt", "old content that is longer than the new one\n");
  {
    AtomicFile file(target);
    file.write("new\n");
    // Until commit the old file is untouched.
    EXPECT_EQ(test::read_text(target), "old content that is longer than the new one\n");
    file.commit();
  }
  EXPECT_EQ(test::read_text(target), "new\n");
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(AtomicFile, WriteFileAtomically) {
  test::TempDir dir;
  const fs::path target = dir.path() / "a.json";
  write_file_atomically(target, "{}\n");
  EXPECT_EQ(test::read_text(target), "{}\n");
  write_file_atomically(target, "[]\n");
  EXPECT_EQ(test::read_text(target), "[]\n");
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(AtomicFile, UnwritableDirectoryThrowsNamingTheTarget) {
  test::TempDir dir;
  // Missing folders and a regular file in place of a folder cannot be written even as root
  // (permission bits would not stop root, and these tests may run as root).
  const fs::path missing = dir.path() / "no" / "such" / "dir" / "out.csv";
  const fs::path under_file = dir.write("plain", "x") / "out.csv";
  const std::pair<fs::path, std::string> cases[] = {{missing, "No such file or directory"},
                                                     {under_file, "Not a directory"}};
  for (const auto& [target, reason] : cases) {
    try {
      AtomicFile file(target);
      ADD_FAILURE() << "opened " << target;
    } catch (const OutputError& error) {  // io's own error: the path and the system's reason
      EXPECT_NE(std::string(error.what()).find(target.string()), std::string::npos) << error.what();
      EXPECT_NE(std::string(error.what()).find(reason), std::string::npos) << error.what();
    }
    EXPECT_THROW(write_file_atomically(target, "x"), OutputError);
  }
  EXPECT_EQ(entries(dir.path()), 1u);  // only "plain"
}

}  // namespace
}  // namespace tss::io
