// The `tss` command end to end (docs/contracts.md#scenario-files, #outputs, #command-line, #exit-status): exit statuses, error messages naming file,
// line and key, no output left behind on bad input, outputs with the contracted columns.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/trace.hpp"
#include "support/filter_scenario_text.hpp"
#include "support/shell.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

using Result = tss::test::ShellResult;

Result tss(const std::string& arguments) { return tss::test::shell(std::string(TSS_BINARY) + " " + arguments); }

class CliTest : public ::testing::Test {
 protected:
  fs::path write(const std::string& name, const std::string& text) { return temp_.write(name, text); }
  tss::test::TempDir temp_;
  const fs::path dir_ = temp_.path();
};

const std::string kValid = tss::test::small_filter_scenario("cli");

std::string replaced(const std::string& from, const std::string& to) {
  std::string text = kValid;
  return text.replace(text.find(from), from.size(), to);
}

TEST_F(CliTest, RunWritesTheContractedColumns) {
  const fs::path out = dir_ / "out";
  const Result r = tss("run " + write("s.yaml", kValid).string() + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const tss::io::Trace trace = tss::io::read_trace_csv(out / "trace.csv");
  const std::vector<std::string> expected{"t", "r", "dr", "ddr", "dx_min", "dx_max", "ddx_min", "ddx_max",
                                          "dddx_min", "dddx_max", "proposed.x", "proposed.dx", "proposed.ddx",
                                          "proposed.dddx", "zm2002.x", "zm2002.dx", "zm2002.ddx", "zm2002.dddx"};
  EXPECT_EQ(trace.columns(), expected);
  EXPECT_EQ(trace.row_count(), 201u);
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);  // throws (failing the test) on anything that is not JSON
}

// summary.json parsed, and its values checked against the scenario (T = 0.01 s, 2 s, two filters).
TEST_F(CliTest, FilterSummaryHoldsTheRunsValues) {
  const fs::path out = dir_ / "out";
  const Result r = tss("run " + write("s.yaml", kValid).string() + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json summary = read_json(out / "summary.json");
  EXPECT_EQ(summary.at("name"), "cli");
  EXPECT_EQ(summary.at("kind"), "filter");
  EXPECT_DOUBLE_EQ(summary.at("sample_time").get<double>(), 0.01);
  // samples at 0, T, ..., duration: duration / T + 1, and as many as trace.csv has rows.
  ASSERT_TRUE(summary.at("samples").is_number_integer()) << summary.dump();
  EXPECT_EQ(summary.at("samples").get<long>(), 2 / 0.01 + 1);
  EXPECT_EQ(summary.at("samples").get<std::size_t>(), tss::io::read_trace_csv(out / "trace.csv").row_count());
  const nlohmann::json& filters = summary.at("filters");
  ASSERT_TRUE(filters.is_array());
  ASSERT_EQ(filters.size(), 2u);
  EXPECT_EQ(filters[0].at("name"), "proposed");
  EXPECT_EQ(filters[1].at("name"), "zm2002");
  for (const auto& f : filters) {
    const nlohmann::json& v = f.at("max_violation");
    for (const char* key : {"dx_min", "dx_max", "ddx_min", "ddx_max", "dddx_min", "dddx_max"}) {
      ASSERT_TRUE(v.at(key).is_number()) << f.at("name") << " " << key << ": " << v.dump();
      EXPECT_GE(v.at(key).get<double>(), 0) << key;
    }
    // The jerk bound holds exactly for both filters.
    EXPECT_EQ(v.at("dddx_min").get<double>(), 0);
    EXPECT_EQ(v.at("dddx_max").get<double>(), 0);
    ASSERT_TRUE(f.at("jerk_sign_changes").is_number_integer());
    EXPECT_GE(f.at("jerk_sign_changes").get<long>(), 1);  // a step up needs at least one reversal
    EXPECT_GT(f.at("mean_step_ns").get<double>(), 0);
    EXPECT_GE(f.at("max_step_ns").get<double>(), f.at("mean_step_ns").get<double>());
    const nlohmann::json& reach = f.at("reach");
    ASSERT_EQ(reach.size(), 2u);  // the two reference segments
    EXPECT_EQ(reach[0].at("t").get<double>(), 0.0);
    EXPECT_EQ(reach[1].at("t").get<double>(), 0.1);
  }
  // The proposed filter lands on r = 1 within the 1.9 s after the step, exactly.
  const nlohmann::json& step = filters[0].at("reach")[1];
  ASSERT_TRUE(step.at("settle_time").is_number()) << step.dump();
  ASSERT_TRUE(step.at("exact_time").is_number()) << step.dump();
  EXPECT_GT(step.at("settle_time").get<double>(), 0);
  EXPECT_LE(step.at("settle_time").get<double>(), step.at("exact_time").get<double>());
  EXPECT_LT(step.at("exact_time").get<double>(), 1.9);
}

TEST_F(CliTest, SameScenarioTwiceGivesByteIdenticalTraces) {
  const fs::path scenario = write("s.yaml", kValid);
  ASSERT_EQ(tss("run " + scenario.string() + " -o " + (dir_ / "a").string()).status, 0);
  ASSERT_EQ(tss("run " + scenario.string() + " -o " + (dir_ / "b").string()).status, 0);
  const auto read = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(read(dir_ / "a" / "trace.csv"), read(dir_ / "b" / "trace.csv"));
}

// Each bad input of docs/contracts.md#scenario-files: exit 2, a message naming file, line and key, and no output.
TEST_F(CliTest, BadScenariosFailWithFileLineAndKeyAndLeaveNoOutput) {
  struct Bad {
    std::string text;
    int line;
    std::string key;
  };
  const std::vector<Bad> cases{
      {replaced("duration: 2", "duration: 2\ncolour: red"), 5, "colour"},                 // unknown key
      {replaced("duration: 2", "duration: two"), 4, "duration"},                          // wrong type
      {replaced("sample_time: 0.01\n", ""), 1, "sample_time"},                            // missing key
      {replaced("dx: [-1, 1]", "dx: [1, -1]"), 9, "bounds[0].dx"},                        // lower > upper
      {replaced("duration: 2", "duration: .nan"), 4, "duration"},                         // non-finite
      {replaced("ddx: [-2, 2]", "ddx: [-2, .inf]"), 9, "bounds[0].ddx[1]"},               // non-finite
      {replaced("{t: 0.1, r: 1}", "{t: 0.1, r: 1, dr: oops}"), 7, "reference[1].dr"},    // wrong type
      {replaced("filters: [proposed, zm2002]", "filters: [fastest]"), 10, "filters"},     // unknown name
      {replaced("kind: filter", "kind: spaceship"), 1, "kind"},                           // unknown kind
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path scenario = write("bad" + std::to_string(i) + ".yaml", cases[i].text);
    const fs::path out = dir_ / ("out" + std::to_string(i));
    for (const std::string command : {"run", "validate"}) {
      const Result r = tss(command + " " + scenario.string() + (command == "run" ? " -o " + out.string() : ""));
      EXPECT_EQ(r.status, 2) << cases[i].text << r.output;
      EXPECT_NE(r.output.find(scenario.string() + ":" + std::to_string(cases[i].line) + ":"), std::string::npos)
          << "case " << i << ": " << r.output;
      EXPECT_NE(r.output.find("'" + cases[i].key + "'"), std::string::npos) << "case " << i << ": " << r.output;
      EXPECT_FALSE(fs::exists(out)) << "case " << i << " left output behind";
    }
  }
}

TEST_F(CliTest, UsageErrorsAndMissingFilesExitTwo) {
  EXPECT_EQ(tss("").status, 2);
  EXPECT_EQ(tss("frobnicate").status, 2);
  EXPECT_EQ(tss("run").status, 2);
  const Result missing = tss("run " + (dir_ / "none.yaml").string());
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.output.find("none.yaml"), std::string::npos) << missing.output;
}

TEST_F(CliTest, VersionNamesTheProjectVersionAndTheGitDescription) {
  const Result r = tss("--version");
  EXPECT_EQ(r.status, 0) << r.output;
  // "tss 0.1 (44e697f-dirty)": the CMake project version, then git describe (or "unknown").
  EXPECT_EQ(r.output.rfind("tss " TSS_VERSION " (", 0), 0u) << r.output;
  const auto open = r.output.find('('), close = r.output.find(')');
  ASSERT_NE(close, std::string::npos) << r.output;
  EXPECT_GT(close, open + 1) << "empty git description: " << r.output;
}

TEST_F(CliTest, UnknownSubcommandSuggestsTheNearest) {
  const Result typo = tss("rnu " + (dir_ / "s.yaml").string());
  EXPECT_EQ(typo.status, 2);
  EXPECT_NE(typo.output.find("unknown subcommand 'rnu'; did you mean 'run'?"), std::string::npos) << typo.output;
  const Result check = tss("chekc");
  EXPECT_EQ(check.status, 2);
  EXPECT_NE(check.output.find("did you mean 'check'?"), std::string::npos) << check.output;
  const Result far = tss("frobnicate");
  EXPECT_EQ(far.status, 2);
  EXPECT_NE(far.output.find("unknown subcommand 'frobnicate'"), std::string::npos) << far.output;
  EXPECT_NE(far.output.find("validate"), std::string::npos) << far.output;  // lists what exists
}

TEST_F(CliTest, UnwritableOutputFolderExitsTwoWithoutPartialFiles) {
  const fs::path blocker = write("blocker", "a file where a folder should be");
  const Result r = tss("run " + write("s.yaml", kValid).string() + " -o " + (blocker / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("cannot create output folder"), std::string::npos) << r.output;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

TEST_F(CliTest, CompareReportsTheFirstDivergence) {
  write("a.csv", "t,x\n0,1\n0.1,2\n0.2,3\n");
  write("b.csv", "t,x\n0,1\n0.1,2.5\n0.2,3\n");
  const Result same = tss("compare " + (dir_ / "a.csv").string() + " " + (dir_ / "a.csv").string());
  EXPECT_EQ(same.status, 0) << same.output;
  const Result differ = tss("compare " + (dir_ / "a.csv").string() + " " + (dir_ / "b.csv").string());
  EXPECT_EQ(differ.status, 1) << differ.output;
  EXPECT_NE(differ.output.find("x"), std::string::npos);
  EXPECT_NE(differ.output.find("2.5"), std::string::npos) << differ.output;
  EXPECT_EQ(tss("compare " + (dir_ / "a.csv").string() + " " + (dir_ / "b.csv").string() + " --atol 1").status, 0);
  write("bad.csv", "t,x\n0,1\n0.1,zz\n");
  const Result bad = tss("compare " + (dir_ / "a.csv").string() + " " + (dir_ / "bad.csv").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("bad.csv:3"), std::string::npos) << bad.output;
}

// tss check over a scenario folder of its own: every problem reported, exit status by the worst.
class CheckTest : public CliTest {
 protected:
  Result check(const std::string& extra) {
    return tss("check --scenarios " + (dir_ / "scenarios").string() + " --golden " + (dir_ / "golden").string() +
               " " + extra);
  }
  void scenario(const std::string& file, const std::string& name) {
    fs::create_directories(dir_ / "scenarios");
    std::ofstream(dir_ / "scenarios" / file) << replaced("name: cli", "name: " + name);
  }
};

TEST_F(CheckTest, EmptyScenarioFolderFails) {
  fs::create_directories(dir_ / "scenarios");
  const Result r = check("");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("no scenario files"), std::string::npos) << r.output;
}

TEST_F(CheckTest, UpdateNamedUpdatesOnlyThose) {
  scenario("a.yaml", "alpha");
  scenario("b.yaml", "beta");
  scenario("c.yaml", "gamma");
  const Result named = check("--update alpha gamma");
  ASSERT_EQ(named.status, 0) << named.output;
  EXPECT_TRUE(fs::exists(dir_ / "golden" / "alpha.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "golden" / "beta.csv")) << named.output;
  EXPECT_TRUE(fs::exists(dir_ / "golden" / "gamma.csv"));
  // beta has none yet: MISSING, with the command that makes it.
  const Result missing = check("");
  EXPECT_EQ(missing.status, 1) << missing.output;
  EXPECT_NE(missing.output.find("MISSING   beta (no golden; run tss check --update beta)"), std::string::npos)
      << missing.output;
  EXPECT_NE(missing.output.find("same      alpha"), std::string::npos) << missing.output;
  const Result unknown = check("--update alpha delta");
  EXPECT_EQ(unknown.status, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("'delta'"), std::string::npos) << unknown.output;
  ASSERT_EQ(check("--update").status, 0);  // plain --update: all of them
  EXPECT_TRUE(fs::exists(dir_ / "golden" / "beta.csv"));
  const Result all = check("");
  EXPECT_EQ(all.status, 0) << all.output;
  EXPECT_NE(all.output.find("check: 3 passed, 0 failed"), std::string::npos) << all.output;
}

TEST_F(CheckTest, ReportsEveryFailureDuplicatesAndOrphans) {
  scenario("a.yaml", "alpha");
  scenario("b.yaml", "twin");
  scenario("c.yaml", "twin");
  scenario("d.yaml", "delta");
  ASSERT_EQ(check("--update alpha delta").status, 0);
  std::string bad = replaced("duration: 2", "duration: two");
  std::ofstream(dir_ / "scenarios" / "a0-bad.yaml") << bad.replace(bad.find("name: cli"), 9, "name: bad1");
  bad = replaced("sample_time: 0.01", "sample_time: -1");
  std::ofstream(dir_ / "scenarios" / "z-bad.yaml") << bad.replace(bad.find("name: cli"), 9, "name: bad2");
  std::ofstream(dir_ / "golden" / "renamed.csv") << "t,x\n0,1\n";
  const Result r = check("");
  EXPECT_EQ(r.status, 2) << r.output;  // invalid scenarios are bad input
  // Both invalid scenarios, not only the first; the valid ones were still checked.
  EXPECT_NE(r.output.find("a0-bad.yaml:4:11: key 'duration'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("z-bad.yaml:3:14: key 'sample_time'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("same      alpha"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("same      delta"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("DUPLICATE twin: " + (dir_ / "scenarios" / "b.yaml").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("DUPLICATE twin: " + (dir_ / "scenarios" / "c.yaml").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ORPHAN    " + (dir_ / "golden" / "renamed.csv").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("check: 2 passed, 5 failed"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "golden" / "twin.csv"));
}

TEST_F(CheckTest, DifferingGoldenFailsWithOne) {
  scenario("a.yaml", "alpha");
  ASSERT_EQ(check("--update").status, 0);
  std::string changed = replaced("name: cli", "name: alpha");
  std::ofstream(dir_ / "scenarios" / "a.yaml") << changed.replace(changed.find("r: 1}"), 5, "r: 2}");
  const Result r = check("");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("DIFFER    alpha"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("first divergence: column 'r', line "), std::string::npos) << r.output;
}

}  // namespace
