// The one helper that makes output folders (lib/io/output_error.hpp).
#include "io/output_error.hpp"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"

namespace tss::io {
namespace {

namespace fs = std::filesystem;

TEST(CreateOutputFolder, MakesTheFolderAndItsParentsAndAcceptsOneThatExists) {
  test::TempDir dir;
  const fs::path folder = dir.path() / "a" / "b" / "c";
  create_output_folder(folder, "c");
  EXPECT_TRUE(fs::is_directory(folder));
  EXPECT_NO_THROW(create_output_folder(folder, "c"));
}

TEST(CreateOutputFolder, AFileInTheWayIsAnOutputErrorNamingTheFolderAsShown) {
  test::TempDir dir;
  const fs::path file = dir.write("taken", "x");
  // The folder itself, or one below it: both fail, with the system's reason (libstdc++ says
  // ENOTDIR for either) or, when it gives none, that a file is in the way.
  for (const fs::path& folder : {file, file / "below"}) {
    try {
      create_output_folder(folder, "results/shown");
      ADD_FAILURE() << "created " << folder;
    } catch (const OutputError& error) {
      const std::string what = error.what();
      const std::string prefix = "cannot create output folder results/shown: ";
      EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
      EXPECT_GT(what.size(), prefix.size()) << what;
    }
    EXPECT_TRUE(fs::is_regular_file(file));
  }
}

}  // namespace
}  // namespace tss::io
