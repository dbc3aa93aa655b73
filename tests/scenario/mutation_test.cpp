// Mutation tests of the scenario loader: random edits of every valid scenario in scenarios/
// end either in a valid scenario or in an InputError naming the file — never another
// exception, a crash or a hang. The same for the sweep files in scenarios/sweeps/.

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "support/temp_dir.hpp"
#include "runner/check.hpp"
#include "runner/run.hpp"
#include "sweep/sweep_file.hpp"

namespace tss::scenario {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// One random edit: characters, tokens or whole lines.
std::string mutate(std::string text, std::mt19937_64& rng) {
  static const char* const kTokens[] = {"nan", ".nan", "-.inf", "1e400", "-1", "0", "[", "]", "{", "}",
                                        ":", ",", "- ", "x", "''", "\"", "#", "\t", "~", "[1, 2, 3]",
                                        "{t: 0}", "*alias", "&anchor", "!!binary", "1e-320"};
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  if (text.empty()) return text;
  switch (pick(6)) {
    case 0: text.erase(pick(text.size()), 1 + pick(8)); break;
    case 1: text.insert(pick(text.size()), kTokens[pick(std::size(kTokens))]); break;
    case 2: {  // replace a number with a token
      const std::size_t at = text.find_first_of("0123456789", pick(text.size()));
      if (at != std::string::npos) text.replace(at, 1, kTokens[pick(std::size(kTokens))]);
      break;
    }
    case 3: {  // duplicate a line
      const std::size_t start = text.rfind('\n', pick(text.size()));
      const std::size_t from = start == std::string::npos ? 0 : start + 1;
      const std::size_t end = text.find('\n', from);
      text.insert(from, text.substr(from, end == std::string::npos ? std::string::npos : end - from + 1));
      break;
    }
    case 4: {  // delete a line
      const std::size_t start = text.rfind('\n', pick(text.size()));
      const std::size_t from = start == std::string::npos ? 0 : start + 1;
      const std::size_t end = text.find('\n', from);
      text.erase(from, end == std::string::npos ? std::string::npos : end - from + 1);
      break;
    }
    default: std::swap(text[pick(text.size())], text[pick(text.size())]); break;
  }
  return text;
}

// Edits per scenario file: fewer under the sanitizers, where each load (a MuJoCo model for the
// manipulator scenarios) costs ten times as much.
#ifdef TSS_SANITIZED
constexpr int kEditsPerScenario = 60;
constexpr int kEditsPerSweep = 20;
#else
constexpr int kEditsPerScenario = 300;
constexpr int kEditsPerSweep = 100;  // each read loads and checks every base scenario
#endif

TEST(ScenarioMutation, RandomEditsEndInValidOrInputError) {
  test::TempDir dir;
  std::mt19937_64 rng(424242);
  const auto scenarios = runner::find_scenarios(TSS_SOURCE_DIR "/scenarios");
  ASSERT_FALSE(scenarios.empty());
  int valid = 0, rejected = 0;
  for (const auto& original : scenarios) {
    // Keep relative references (CSV files, models) resolvable from the mutated copy.
    for (const auto& sibling : std::filesystem::directory_iterator(original.parent_path())) {
      if (sibling.path().extension() != ".yaml") {
        std::filesystem::copy(sibling.path(), dir.path() / sibling.path().filename(),
                              std::filesystem::copy_options::overwrite_existing |
                                  std::filesystem::copy_options::recursive);
      }
    }
    const std::string text = read_text(original);
    for (int i = 0; i < kEditsPerScenario; ++i) {
      std::string edited = text;
      const int edits = 1 + static_cast<int>(rng() % 3);
      for (int e = 0; e < edits; ++e) edited = mutate(edited, rng);
      const auto file = dir.path() / "mutated.yaml";
      std::ofstream(file) << edited;
      try {
        runner::validate_scenario_file(file);
        ++valid;
      } catch (const io::InputError& error) {
        ++rejected;
        EXPECT_NE(std::string(error.what()).find(file.string()), std::string::npos) << error.what();
      } catch (const std::exception& error) {
        ADD_FAILURE() << "not an InputError: " << error.what() << "\n--- input ---\n" << edited;
      }
    }
  }
  std::printf("%d mutated scenarios: %d still valid, %d rejected with a located message\n", valid + rejected,
              valid, rejected);
}

TEST(SweepMutation, RandomEditsEndInValidOrInputError) {
  test::TempDir dir;
  std::mt19937_64 rng(4242);
  int valid = 0, rejected = 0, files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(TSS_SOURCE_DIR "/scenarios/sweeps")) {
    if (!entry.path().string().ends_with(".sweep.yaml")) continue;
    ++files;
    // The base scenarios by absolute path, so that the copy in dir finds them.
    std::string text = read_text(entry.path());
    for (std::size_t at; (at = text.find("../manipulator/")) != std::string::npos;) {
      text.replace(at, 15, TSS_SOURCE_DIR "/scenarios/manipulator/");
    }
    for (int i = 0; i < kEditsPerSweep; ++i) {
      std::string edited = text;
      const int edits = 1 + static_cast<int>(rng() % 3);
      for (int e = 0; e < edits; ++e) edited = mutate(edited, rng);
      const auto file = dir.path() / "mutated.sweep.yaml";
      std::ofstream(file) << edited;
      try {
        sweep::read_sweep_file(file);
        ++valid;
      } catch (const io::InputError& error) {
        ++rejected;
        EXPECT_NE(std::string(error.what()).find(".yaml"), std::string::npos) << error.what();
      } catch (const std::exception& error) {
        ADD_FAILURE() << "not an InputError: " << error.what() << "\n--- input ---\n" << edited;
      }
    }
  }
  EXPECT_GE(files, 2);
  std::printf("%d mutated sweep files: %d still valid, %d rejected with a located message\n", valid + rejected, valid,
              rejected);
}

}  // namespace
}  // namespace tss::scenario
