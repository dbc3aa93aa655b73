// Hostile inputs to the `tss` command: directories and devices where files belong, huge files,
// lines and numbers, deep nesting, YAML aliases, bytes that are not UTF-8, names that are paths,
// duplicate or unknown column names, a missing ffmpeg. Each case runs the real binary under
// `timeout` and asserts: the exit status (2 for bad input; 0 for inputs that are accepted), a
// message naming the file (and the line and key where there is one), no file left in the output
// folder, and that it finished within the time limit. Then runs stopped by SIGINT/SIGTERM (also
// while ffmpeg encodes), two runs into one folder, a read-only output folder and a full disk
// (a 64 KB tmpfs when the test may mount one; an injected write failure in every case).

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "io/trace.hpp"
#include "support/filter_scenario_text.hpp"
#include "support/shell.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;

constexpr int kTimeLimitSeconds = 20;

const std::string kValid = tss::test::small_filter_scenario("hostile");

std::string with(const std::string& from, const std::string& to, std::string text = kValid) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test text has no '" + from + "'");
  return text.replace(at, from.size(), to);
}

// The scenario with its reference read from a CSV file (key reference.file, line 5).
std::string sampled(const std::string& csv) {
  return with("reference:\n  - {t: 0.0, r: 0}\n  - {t: 0.1, r: 1}\n", "reference: {file: " + csv + "}\n");
}

class Workspace {
 public:
  explicit Workspace(const std::string& name)
      : dir_(fs::temp_directory_path() / ("tss_hostile_" + std::to_string(::getpid()) + "_" + name)) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~Workspace() { fs::remove_all(dir_); }
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;

  const fs::path& dir() const { return dir_; }
  fs::path out() const { return dir_ / "out"; }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return (dir_ / name).string();
  }
  std::string mkdir(const std::string& name) const {
    fs::create_directories(dir_ / name);
    return (dir_ / name).string();
  }

 private:
  fs::path dir_;
};

// What one case runs: the arguments after the binary, an optional prefix (environment), and the
// substrings the message must hold (file, line, key).
struct Invocation {
  Invocation(std::string arguments_, std::vector<std::string> expect_, std::string prefix_ = "")
      : arguments(std::move(arguments_)), expect(std::move(expect_)), prefix(std::move(prefix_)) {}
  std::string arguments;
  std::vector<std::string> expect;
  std::string prefix;
};

struct Case {
  std::string name;
  int status;
  std::function<Invocation(const Workspace&)> make;
};

std::string run_into(const Workspace& w, const std::string& scenario) {
  return "run " + scenario + " -o " + w.out().string();
}

// "FILE:LINE:" for a located message.
std::string at(const std::string& file, int line) { return file + ":" + std::to_string(line) + ":"; }

// "Billion laughs": a29 refers 10 times to a28, ... : 10^30 "lol"s if aliases were expanded.
std::string laughs(const std::string& indent) {
  std::string out = indent + "a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int i = 1; i < 30; ++i) {
    const std::string here = std::to_string(i), before = std::to_string(i - 1);
    out.append(indent).append("a").append(here).append(": &a").append(here).append(" [");
    for (int k = 0; k < 10; ++k) out.append(k ? ", *a" : "*a").append(before);
    out.append("]\n");
  }
  return out;
}

std::vector<Case> cases() {
  std::vector<Case> out;
  const auto add = [&](std::string name, int status, std::function<Invocation(const Workspace&)> make) {
    out.push_back({std::move(name), status, std::move(make)});
  };

  // --- the scenario file itself
  add("DirectoryAsScenarioRun", 2, [](const Workspace& w) {
    const std::string d = w.mkdir("scenario.yaml");
    return Invocation{run_into(w, d), {d + ": is a directory"}};
  });
  add("DirectoryAsScenarioValidate", 2, [](const Workspace& w) {
    const std::string d = w.mkdir("folder");
    return Invocation{"validate " + d, {d + ": is a directory"}};
  });
  add("DevZeroAsScenario", 2, [](const Workspace& w) {
    return Invocation{run_into(w, "/dev/zero"), {"/dev/zero: larger than the 4 MB limit"}};
  });
  add("HugeScenarioFile", 2, [](const Workspace& w) {
    std::string text = kValid;
    const std::string comment = "# " + std::string(98, 'x') + "\n";
    while (text.size() <= 4 * 1024 * 1024) text += comment;
    const std::string f = w.write("huge.yaml", text);
    return Invocation{run_into(w, f), {f + ": larger than the 4 MB limit"}};
  });
  add("MissingScenario", 2, [](const Workspace& w) {
    const std::string f = (w.dir() / "none.yaml").string();
    return Invocation{run_into(w, f), {f + ": cannot open"}};
  });
  add("EmptyScenario", 2, [](const Workspace& w) {
    const std::string f = w.write("empty.yaml", "");
    return Invocation{run_into(w, f), {f + ": the file is empty"}};
  });
  add("ScenarioIsAList", 2, [](const Workspace& w) {
    const std::string f = w.write("list.yaml", "- kind: filter\n- name: x\n");
    return Invocation{run_into(w, f), {at(f, 1), "expected a mapping"}};
  });
  add("TruncatedYamlInsideAFlowList", 2, [](const Workspace& w) {
    const std::string text = kValid.substr(0, kValid.find("ddx: [-2") + 8);
    const std::string f = w.write("truncated.yaml", text);
    return Invocation{run_into(w, f), {f + ":", "YAML syntax error"}};
  });
  add("TruncatedYamlAfterAKey", 2, [](const Workspace& w) {
    const std::string f = w.write("truncated.yaml", kValid.substr(0, kValid.find("bounds:") + 8));
    return Invocation{run_into(w, f), {f + ":", "key 'bounds'", "expected a list"}};
  });
  add("RepeatedKey", 2, [](const Workspace& w) {
    const std::string f = w.write("twice.yaml", with("duration: 2", "duration: 2\nduration: 3"));
    return Invocation{run_into(w, f), {at(f, 5), "key 'duration'", "given twice"}};
  });

  // --- numbers
  add("DurationOverflowsDouble", 2, [](const Workspace& w) {
    const std::string f = w.write("big.yaml", with("duration: 2", "duration: 1e400"));
    return Invocation{run_into(w, f), {at(f, 4), "key 'duration'", "expected a number"}};
  });
  add("BoundOverflowsDouble", 2, [](const Workspace& w) {
    const std::string f = w.write("big.yaml", with("dx: [-1, 1]", "dx: [-1e400, 1]"));
    return Invocation{run_into(w, f), {at(f, 9), "key 'bounds[0].dx[0]'"}};
  });
  add("SampleTimeUnderflows", 2, [](const Workspace& w) {
    const std::string f = w.write("tiny.yaml", with("sample_time: 0.01", "sample_time: 1e-400"));
    return Invocation{run_into(w, f), {at(f, 3), "key 'sample_time'"}};
  });
  add("DurationOfAGigaSamples", 2, [](const Workspace& w) {
    const std::string f = w.write("long.yaml", with("duration: 2", "duration: 1e300"));
    return Invocation{run_into(w, f), {at(f, 4), "key 'duration'", "more than 1e8 samples"}};
  });
  // 99999 s at 1 ms: 1e8 samples x 18 columns, 1.8e9 numbers (about 40 GB of trace.csv); refused
  // before the run.
  add("TraceTooLargeForDisk", 2, [](const Workspace& w) {
    const std::string f =
        w.write("long.yaml", with("sample_time: 0.01\nduration: 2", "sample_time: 0.001\nduration: 99999"));
    return Invocation{run_into(w, f), {at(f, 4), "key 'duration'", "1.8e+09 numbers", "limit of 1e9 numbers"}};
  });

  // --- nesting and aliases
  add("FlowNestingDeeperThan500", 2, [](const Workspace& w) {
    const std::string f =
        w.write("deep.yaml", with("duration: 2", "duration: " + std::string(600, '[') + std::string(600, ']')));
    return Invocation{run_into(w, f), {f + ":4:", "nesting too deep"}};
  });
  add("BlockNestingDeeperThan500", 2, [](const Workspace& w) {
    std::string deep = "deep:\n";
    for (int level = 1; level <= 600; ++level) deep += std::string(static_cast<std::size_t>(level), ' ') + "k:\n";
    const std::string f = w.write("deep.yaml", kValid + deep);
    return Invocation{run_into(w, f), {f + ":", "nesting too deep"}};
  });
  add("UndefinedAlias", 2, [](const Workspace& w) {
    const std::string f = w.write("alias.yaml", with("name: hostile", "name: *nowhere"));
    return Invocation{run_into(w, f), {at(f, 2), "YAML syntax error"}};
  });
  add("AliasOfAListWhereANumberBelongs", 2, [](const Workspace& w) {
    std::string text = with("bounds:\n", "bounds: &rows\n");
    text = with("duration: 2", "duration: *rows", text);
    text = with("duration: *rows\n", "", text) ;
    text = with("filters:", "duration: *rows\nfilters:", text);
    const std::string f = w.write("alias.yaml", text);
    return Invocation{run_into(w, f), {at(f, 7), "key 'duration'", "expected a number, found a list"}};
  });
  add("BillionLaughsUnderAnUnknownKey", 2, [](const Workspace& w) {
    const std::string f = w.write("laughs.yaml", kValid + "laughs:\n" + laughs("  "));
    return Invocation{run_into(w, f), {at(f, 11), "key 'laughs'", "unknown key"}};
  });
  add("BillionLaughsAsTheFilterList", 2, [](const Workspace& w) {
    const std::string f = w.write("laughs.yaml", laughs("") + with("filters: [proposed, zm2002]", "filters: *a29"));
    return Invocation{run_into(w, f), {f + ":", "key 'filters[0]'", "expected a name"}};
  });

  // --- bytes
  add("NonUtf8ByteInName", 2, [](const Workspace& w) {
    const std::string f = w.write("latin1.yaml", with("name: hostile", "name: caf\xe9"));
    return Invocation{run_into(w, f), {at(f, 2) + "10:", "0xE9 is not UTF-8"}};
  });
  add("NonUtf8ByteInComment", 2, [](const Workspace& w) {
    const std::string f = w.write("latin1.yaml", "# \xff\xfe\n" + kValid);
    return Invocation{run_into(w, f), {at(f, 1) + "3:", "0xFF is not UTF-8"}};
  });

  // --- names that are not plain file names
  for (const auto& [label, yaml, shown] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"NameDotDot", "\"..\"", "'..'"},
           {"NameDot", "\".\"", "'.'"},
           {"NameWithSlash", "runs/../../escape", "'runs/../../escape'"},
           {"NameWithNul", "\"a\\0b\"", "'a\\0b'"},
           {"NameEmpty", "\"\"", "''"}}) {
    add(label, 2, [yaml = yaml, shown = shown](const Workspace& w) {
      const std::string f = w.write("name.yaml", with("name: hostile", "name: " + yaml));
      return Invocation{run_into(w, f), {at(f, 2), "key 'name'", "plain file name", shown}};
    });
  }
  add("NameDotDotWithoutOutputFolder", 2, [](const Workspace& w) {
    const std::string f = w.write("name.yaml", with("name: hostile", "name: \"..\""));
    return Invocation{"validate " + f, {at(f, 2), "key 'name'"}};
  });

  // --- a reference CSV
  add("DevZeroAsReferenceCsv", 2, [](const Workspace& w) {
    const std::string f = w.write("s.yaml", sampled("/dev/zero"));
    return Invocation{run_into(w, f), {at(f, 5), "key 'reference.file'", "/dev/zero:1:", "64 KB"}};
  });
  add("DirectoryAsReferenceCsv", 2, [](const Workspace& w) {
    const std::string d = w.mkdir("ref.csv");
    const std::string f = w.write("s.yaml", sampled(d));
    return Invocation{run_into(w, f), {at(f, 5), "key 'reference.file'", d + ": is a directory"}};
  });
  add("ReferenceCsvLineOver64KB", 2, [](const Workspace& w) {
    const std::string csv = w.write("ref.csv", "t,r\n0," + std::string(70000, '1') + "\n");
    const std::string f = w.write("s.yaml", sampled(csv));
    return Invocation{run_into(w, f), {at(f, 5), "key 'reference.file'", at(csv, 2), "64 KB"}};
  });
  add("ReferenceCsvNulByte", 2, [](const Workspace& w) {
    const std::string csv = w.write("ref.csv", std::string("t,r\n0,0\n1,1\0\n", 14));
    const std::string f = w.write("s.yaml", sampled(csv));
    return Invocation{run_into(w, f), {at(f, 5), "key 'reference.file'", at(csv, 3), "NUL byte"}};
  });
  add("ReferenceCsvRepeatedColumn", 2, [](const Workspace& w) {
    const std::string csv = w.write("ref.csv", "t,r,r\n0,0,0\n");
    const std::string f = w.write("s.yaml", sampled(csv));
    return Invocation{run_into(w, f), {at(f, 5), at(csv, 1), "key 'r'", "appears twice"}};
  });
  add("ReferenceCsvNumberOverflows", 2, [](const Workspace& w) {
    const std::string csv = w.write("ref.csv", "t,r\n0,0\n1,1e400\n");
    const std::string f = w.write("s.yaml", sampled(csv));
    return Invocation{run_into(w, f), {at(f, 5), at(csv, 3) + "2:", "key 'r'", "expected a number"}};
  });
  add("ReferenceCsvNonUtf8Header", 2, [](const Workspace& w) {
    const std::string csv = w.write("ref.csv", "t,r\xff\n0,0\n");
    const std::string f = w.write("s.yaml", sampled(csv));
    return Invocation{run_into(w, f), {at(f, 5), "key 'reference.file'", "needs columns t and r"}};
  });
  add("ReferenceCsvEmpty", 2, [](const Workspace& w) {
    const std::string csv = w.write("ref.csv", "");
    const std::string f = w.write("s.yaml", sampled(csv));
    return Invocation{run_into(w, f), {at(f, 5), csv + ":", "no header row"}};
  });

  // --- tss compare
  add("CompareDevZero", 2, [](const Workspace& w) {
    const std::string a = w.write("a.csv", "t,x\n0,1\n");
    return Invocation{"compare /dev/zero " + a, {"/dev/zero:1:", "64 KB"}};
  });
  add("CompareDirectory", 2, [](const Workspace& w) {
    const std::string a = w.write("a.csv", "t,x\n0,1\n");
    const std::string d = w.mkdir("b.csv");
    return Invocation{"compare " + a + " " + d, {d + ": is a directory"}};
  });
  add("CompareRepeatedColumnInA", 2, [](const Workspace& w) {
    const std::string a = w.write("a.csv", "t,x,y,x\n0,1,2,3\n");
    const std::string b = w.write("b.csv", "t,x,y\n0,1,2\n");
    return Invocation{"compare " + a + " " + b, {at(a, 1), "key 'x'", "appears twice", "columns 2 and 4"}};
  });
  add("CompareRepeatedColumnInB", 2, [](const Workspace& w) {
    const std::string a = w.write("a.csv", "t,x\n0,1\n");
    const std::string b = w.write("b.csv", "t,x,t\n0,1,0\n");
    return Invocation{"compare " + a + " " + b, {at(b, 1), "key 't'", "appears twice"}};
  });
  add("CompareUnknownIgnoreAndColumn", 2, [](const Workspace& w) {
    const std::string a = w.write("a.csv", "t,x\n0,1\n");
    const std::string b = w.write("b.csv", "t,x\n0,1\n");
    return Invocation{"compare " + a + " " + b + " --ignore y --ignore x --column z=1e-3,0",
                      {"'--ignore y'", "'--column z'", a, b}};
  });

  // --- where the outputs go
  // A disk that fills up during the run (the write failure injected after 4 KB of trace.csv):
  // exit 2 naming the file and the reason, nothing left.
  add("DiskFullWhileWritingTheTrace", 2, [](const Workspace& w) {
    const std::string f = w.write("s.yaml", with("duration: 2", "duration: 20"));
    return Invocation{run_into(w, f), {"cannot write", "trace.csv", "No space left on device"},
                      "env TSS_TEST_FAIL_WRITE_AFTER=4096 "};
  });
  add("OutputFolderIsAFile", 2, [](const Workspace& w) {
    const std::string file = w.write("file", "not a folder");
    return Invocation{"run " + w.write("s.yaml", kValid) + " -o " + file,
                      {"cannot create output folder " + file, "a file of that name exists"}};
  });

  // --- the command line and the environment
  add("VideoWithoutFfmpeg", 2, [](const Workspace& w) {
    const std::string f = w.write("s.yaml", kValid);
    return Invocation{run_into(w, f) + " --video", {"--video", "ffmpeg", "not on PATH"}, "env PATH=/nonexistent "};
  });
  add("UnknownSubcommand", 2, [](const Workspace& w) {
    const std::string f = w.write("s.yaml", kValid);
    return Invocation{"rnu " + f, {"unknown subcommand 'rnu'; did you mean 'run'?"}};
  });
  add("CheckEmptyScenarioFolder", 2, [](const Workspace& w) {
    const std::string d = w.mkdir("scenarios");
    return Invocation{"check --scenarios " + d + " --golden " + w.out().string(), {d + ": no scenario files"}};
  });
  add("CheckUpdateUnknownName", 2, [](const Workspace& w) {
    const std::string d = w.mkdir("scenarios");
    w.write("scenarios/s.yaml", kValid);
    return Invocation{"check --scenarios " + d + " --golden " + w.out().string() + " --update hostile nobody",
                      {"'nobody'", d}};
  });
  add("CheckInvalidScenario", 2, [](const Workspace& w) {
    const std::string d = w.mkdir("scenarios");
    const std::string f = w.write("scenarios/s.yaml", with("name: hostile", "name: \"..\""));
    return Invocation{"check --scenarios " + d + " --golden " + w.out().string() + " --update",
                      {"INVALID", at(f, 2), "key 'name'"}};
  });
  return out;
}

class HostileInput : public ::testing::TestWithParam<Case> {};

TEST_P(HostileInput, FailsCleanlyOrIsAccepted) {
  const Case& c = GetParam();
  const Workspace w(c.name);
  const Invocation inv = c.make(w);
  const auto start = std::chrono::steady_clock::now();
  const tss::test::ShellResult r = tss::test::shell("timeout " + std::to_string(kTimeLimitSeconds) + " " +
                                                    inv.prefix + TSS_BINARY + " " + inv.arguments);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(r.status, 124) << "timed out after " << kTimeLimitSeconds << " s";
  EXPECT_LT(seconds, kTimeLimitSeconds);
  EXPECT_EQ(r.status, c.status) << r.output;
  for (const auto& part : inv.expect) EXPECT_NE(r.output.find(part), std::string::npos) << part << "\n" << r.output;
  // Nothing written: no output folder (or an empty one), no temporary files anywhere.
  if (fs::exists(w.out())) {
    EXPECT_TRUE(fs::is_empty(w.out())) << "output left in " << w.out();
  }
  for (const auto& entry : fs::recursive_directory_iterator(w.dir())) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << entry.path();
    EXPECT_EQ(name.find(".lock"), std::string::npos) << entry.path();  // the output folder's lock
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, HostileInput, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& param) { return param.param.name; });

// Odd but well-formed inputs that are accepted: a UTF-8 BOM, a quoted header, an alias.
tss::test::ShellResult tss_timed(const std::string& arguments) {
  return tss::test::shell("timeout " + std::to_string(kTimeLimitSeconds) + " " + TSS_BINARY + " " + arguments);
}

TEST(AcceptedInput, ReferenceCsvWithBomAndQuotedHeader) {
  const Workspace w("bom");
  const std::string plain = w.write("plain.csv", "t,r\n0,0\n0.5,1\n1,1\n");
  const std::string odd = w.write("odd.csv", "\xEF\xBB\xBF\"t\",\"r\"\r\n0,0\r\n0.5,\"1\"\r\n1,1\r\n");
  const std::string a = w.write("a.yaml", sampled(plain));
  const std::string b = w.write("b.yaml", sampled(odd));
  ASSERT_EQ(tss_timed("run " + a + " -o " + (w.dir() / "a").string()).status, 0);
  const tss::test::ShellResult r = tss_timed("run " + b + " -o " + (w.dir() / "b").string());
  ASSERT_EQ(r.status, 0) << r.output;
  // The same reference read both ways: the same trace.
  const tss::test::ShellResult same =
      tss_timed("compare " + (w.dir() / "a" / "trace.csv").string() + " " + (w.dir() / "b" / "trace.csv").string() +
                " --rtol 0 --atol 0");
  EXPECT_EQ(same.status, 0) << same.output;
  // And compare reads the odd file as the plain one.
  EXPECT_EQ(tss_timed("compare " + plain + " " + odd + " --rtol 0 --atol 0").status, 0);
}

TEST(AcceptedInput, ScenarioWithBomAndAliases) {
  const Workspace w("alias");
  std::string text = with("sample_time: 0.01", "sample_time: &period 0.01");
  text = with("dx: [-1, 1]", "dx: &unit [-1, 1]", text);
  text = with("- {t: 0.0, dx: &unit [-1, 1], ddx: [-2, 2], dddx: [-10, 10]}",
              "- {t: 0.0, dx: &unit [-1, 1], ddx: [-2, 2], dddx: [-10, 10]}\n  - {t: 1.0, dx: *unit, ddx: [-2, 2], "
              "dddx: [-10, 10]}",
              text);
  const std::string f = w.write("s.yaml", "\xEF\xBB\xBF" + text);
  const tss::test::ShellResult r = tss_timed("validate " + f);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("201 samples"), std::string::npos) << r.output;
}

// The 1e8-row limit, with a small limit so the test does not need a 400 MB file.
TEST(CsvLimits, RowLimitIsALocatedError) {
  const Workspace w("rows");
  const std::string csv = w.write("rows.csv", "t,r\n0,0\n1,1\n\n2,2\n3,3\n");
  tss::io::CsvLimits limits;
  limits.max_rows = 3;
  try {
    tss::io::read_trace_csv(csv, limits);
    FAIL() << "read more rows than the limit";
  } catch (const tss::io::InputError& error) {
    EXPECT_EQ(error.where().file, csv);
    EXPECT_EQ(error.where().line, 6);
    EXPECT_NE(std::string(error.what()).find("more than the limit of 3 data rows"), std::string::npos) << error.what();
  }
  limits.max_rows = 4;
  EXPECT_EQ(tss::io::read_trace_csv(csv, limits).row_count(), 4u);
  EXPECT_EQ(tss::io::CsvLimits{}.max_rows, 100'000'000u);
  EXPECT_EQ(tss::io::CsvLimits{}.max_line_bytes, 64u * 1024);
}

// --- runs that are stopped, run twice at once, or cannot write: through the real binary, started
// with posix_spawn so that the test can signal it.

// A running tss: its pid and where its stdout and stderr go.
class Spawned {
 public:
  Spawned(const std::vector<std::string>& arguments, const fs::path& log) : log_(log) {
    std::vector<std::string> args{TSS_BINARY};
    args.insert(args.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& arg : args) argv.push_back(arg.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    const int error = posix_spawn(&pid_, TSS_BINARY, &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (error != 0) throw std::runtime_error("cannot start " + std::string(TSS_BINARY));
  }
  ~Spawned() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
  }
  Spawned(const Spawned&) = delete;
  Spawned& operator=(const Spawned&) = delete;

  pid_t pid() const { return pid_; }
  void signal(int number) const { ::kill(pid_, number); }
  // The exit status, or -1 (and the process killed) after the time limit, or 128 + signal if
  // it died of one.
  int wait(double limit_seconds = kTimeLimitSeconds) {
    const auto start = std::chrono::steady_clock::now();
    int status = 0;
    while (::waitpid(pid_, &status, WNOHANG) == 0) {
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > limit_seconds) {
        return -1;  // the destructor kills it
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  std::string output() const {
    std::ifstream in(log_);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

 private:
  fs::path log_;
  pid_t pid_ = -1;
};

// Waits until path exists (true) or the limit passes (false).
bool appears(const fs::path& path, double limit_seconds = 10) {
  const auto start = std::chrono::steady_clock::now();
  while (!fs::exists(path)) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > limit_seconds) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

// A filter run long enough to be stopped: 5e6 samples at 1 ms.
const std::string kLong = with("sample_time: 0.01\nduration: 2", "sample_time: 0.001\nduration: 5000");

// Names a run leaves behind only when something went wrong.
void expect_no_leftovers(const fs::path& dir) {
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << entry.path();
    EXPECT_EQ(name.find(".lock"), std::string::npos) << entry.path();
    EXPECT_EQ(name.find(".old-"), std::string::npos) << entry.path();
  }
}

void expect_stopped_by(int signal, int status) {
  const Workspace w(signal == SIGINT ? "sigint" : "sigterm");
  const std::string f = w.write("long.yaml", kLong);
  Spawned run({"run", f, "-o", w.out().string()}, w.dir() / "log.txt");
  const fs::path staging = w.out().string() + ".tmp-" + std::to_string(run.pid());
  ASSERT_TRUE(appears(staging / "trace.csv")) << "the run never started writing";
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  run.signal(signal);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(run.wait(), status) << run.output();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  EXPECT_NE(run.output().find(signal == SIGINT ? "interrupted by SIGINT" : "interrupted by SIGTERM"),
            std::string::npos)
      << run.output();
  EXPECT_FALSE(fs::exists(w.out()));
  fs::remove(w.dir() / "log.txt");
  expect_no_leftovers(w.dir());
}

TEST(StoppedRun, SigintMidRunExits130AndLeavesNothing) { expect_stopped_by(SIGINT, 130); }
TEST(StoppedRun, SigtermMidRunExits143AndLeavesNothing) { expect_stopped_by(SIGTERM, 143); }

// SIGINT while ffmpeg encodes: the child is stopped and waited for, its file removed.
TEST(StoppedRun, SigintDuringTheVideoStopsFfmpeg) {
  if (tss::test::shell("command -v ffmpeg").status != 0) GTEST_SKIP() << "ffmpeg not installed";
  const Workspace w("sigvideo");
  const std::string f = w.write("s.yaml", with("duration: 2", "duration: 600"));  // 18000 frames
  Spawned run({"run", f, "-o", w.out().string(), "--video"}, w.dir() / "log.txt");
  const fs::path staging = w.out().string() + ".tmp-" + std::to_string(run.pid());
  ASSERT_TRUE(appears(staging / ("video.mp4.tmp" + std::to_string(run.pid())), 15)) << run.output();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  // ffmpeg is tss's child.
  std::vector<pid_t> children;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    std::ifstream stat(entry.path() / "stat");
    std::string pid, name, state;
    long parent = 0;
    if (stat >> pid >> name >> state >> parent && parent == run.pid()) children.push_back(std::stoi(pid));
  }
  EXPECT_FALSE(children.empty());
  run.signal(SIGINT);
  EXPECT_EQ(run.wait(), 130) << run.output();
  for (const pid_t child : children) EXPECT_FALSE(fs::exists("/proc/" + std::to_string(child) + "/exe")) << child;
  EXPECT_FALSE(fs::exists(w.out()));
  fs::remove(w.dir() / "log.txt");
  expect_no_leftovers(w.dir());
}

// Two runs into one folder: the second is refused at once, naming the first; the first is not
// disturbed (and is then stopped).
TEST(ConcurrentRuns, SecondRunIntoTheSameFolderFailsNamingTheHolder) {
  const Workspace w("concurrent");
  const std::string f = w.write("long.yaml", kLong);
  Spawned first({"run", f, "-o", w.out().string()}, w.dir() / "first.txt");
  ASSERT_TRUE(appears(w.out().string() + ".tmp-" + std::to_string(first.pid()))) << first.output();
  const auto start = std::chrono::steady_clock::now();
  const tss::test::ShellResult second = tss_timed("run " + w.write("s.yaml", kValid) + " -o " + w.out().string());
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  EXPECT_EQ(second.status, 2) << second.output;
  EXPECT_NE(second.output.find("in use by another tss run (pid " + std::to_string(first.pid()) + ","),
            std::string::npos)
      << second.output;
  EXPECT_NE(second.output.find(w.out().string() + ".lock"), std::string::npos) << second.output;
  first.signal(SIGTERM);
  EXPECT_EQ(first.wait(), 143) << first.output();
  EXPECT_FALSE(fs::exists(w.out()));
  fs::remove(w.dir() / "first.txt");
  expect_no_leftovers(w.dir());
}

// A lock file left by a killed run (nobody holds it) does not block the next run.
TEST(ConcurrentRuns, StaleLockFileIsTakenOver) {
  const Workspace w("stale");
  w.write("out.lock", "99999999\n");
  const tss::test::ShellResult r = tss_timed("run " + w.write("s.yaml", kValid) + " -o " + w.out().string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(w.out() / "trace.csv"));
  expect_no_leftovers(w.dir());
}

// A second run replaces the first one's folder as a whole: the video of the first is gone.
TEST(OutputFolder, RerunReplacesThePreviousSet) {
  const Workspace w("rerun");
  fs::create_directories(w.out());
  std::ofstream(w.out() / "video.mp4") << "from an earlier run";
  std::ofstream(w.out() / "trace.csv") << "t\n0\n";
  const tss::test::ShellResult r = tss_timed("run " + w.write("s.yaml", kValid) + " -o " + w.out().string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(w.out())) files.push_back(entry.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"summary.json", "trace.csv"}));
  EXPECT_EQ(tss::io::read_trace_csv(w.out() / "trace.csv").row_count(), 201u);
  expect_no_leftovers(w.dir());
}

// A folder holding files a run does not write is not replaced (that would delete them).
TEST(OutputFolder, FolderWithOtherFilesIsRefusedAndKept) {
  const Workspace w("foreign");
  fs::create_directories(w.out());
  std::ofstream(w.out() / "notes.txt") << "mine";
  const tss::test::ShellResult r = tss_timed("run " + w.write("s.yaml", kValid) + " -o " + w.out().string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("holds 'notes.txt'"), std::string::npos) << r.output;
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(w.out())) files.push_back(entry.path().filename().string());
  EXPECT_EQ(files, (std::vector<std::string>{"notes.txt"}));
  expect_no_leftovers(w.dir());
}

// A small file system mounted for one test (root only); unmounted before the folder goes.
class Mount {
 public:
  Mount(const fs::path& dir, const std::string& options) : dir_(dir) {
    fs::create_directories(dir);
    mounted_ = ::geteuid() == 0 &&
               tss::test::shell("mount -t tmpfs -o " + options + " tmpfs " + dir.string()).status == 0;
  }
  ~Mount() {
    if (mounted_) tss::test::shell("umount " + dir_.string());
  }
  Mount(const Mount&) = delete;
  Mount& operator=(const Mount&) = delete;
  bool mounted() const { return mounted_; }

 private:
  fs::path dir_;
  bool mounted_ = false;
};

// An output folder on a read-only file system (a read-only tmpfs as root, a 0555 folder
// otherwise): exit 2 naming the folder and the reason, nothing written.
TEST(UnwritableOutput, ReadOnlyOutputFolder) {
  const Workspace w("readonly");
  const fs::path ro = w.dir() / "ro";
  const Mount mount(ro, "ro,size=64k");
  if (!mount.mounted()) {
    if (::geteuid() == 0) GTEST_SKIP() << "cannot mount here, and root ignores file permissions";
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  }
  const std::string out = (ro / "out").string();
  const auto start = std::chrono::steady_clock::now();
  const tss::test::ShellResult r = tss_timed("run " + w.write("s.yaml", kValid) + " -o " + out);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), kTimeLimitSeconds);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("cannot create output folder " + out), std::string::npos) << r.output;
  EXPECT_TRUE(r.output.find("Read-only file system") != std::string::npos ||
              r.output.find("Permission denied") != std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::is_empty(ro));
  if (!mount.mounted()) fs::permissions(ro, fs::perms::owner_all);
}

// A file system too small for the trace (a 64 KB tmpfs): refused before the run, nothing left.
TEST(UnwritableOutput, FullDiskIsRefusedBeforeTheRun) {
  const Workspace w("fulldisk");
  const fs::path small = w.dir() / "small";
  const Mount mount(small, "size=64k");
  if (!mount.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (the injected write failure covers a full disk)";
  const std::string f = w.write("s.yaml", with("duration: 2", "duration: 20"));  // 2001 x 18 numbers
  const tss::test::ShellResult r = tss_timed("run " + f + " -o " + (small / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("trace.csv needs about"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("are free where " + (small / "out").string()), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(small));
}

}  // namespace
