#include "scenario/filter_scenario.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"
#include "support/expect_input_error.hpp"
#include "scenario/yaml_map.hpp"

namespace tss::scenario {
namespace {

using test::fails_at;

// The example of docs/contracts.md#kind-filter with a non-zero initial state.
const std::string kValid =
    "kind: filter\n"
    "name: test-case\n"
    "sample_time: 0.001\n"
    "duration: 18\n"
    "initial: {x: 0.5, dx: 0, ddx: 0}\n"
    "reference:\n"
    "  - {t: 0.0, r: 0}\n"
    "  - {t: 0.5, r: 4}\n"
    "  - {t: 3.0, r: 4, dr: -1}\n"
    "  - {t: 6.0, r: 1, dr: 0.5, ddr: 0.2}\n"
    "bounds:\n"
    "  - {t: 0.0, dx: [-3, 3.1], ddx: [-5.1, 6.9], dddx: [-25, 20]}\n"
    "  - {t: 6.4, dx: [-3, 2.75], ddx: [-3.6, 5.4], dddx: [-19, 19]}\n"
    "filters: [proposed, zm2002]\n";

// 1-based line of the first line containing needle (0 when absent).
int line_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  if (at == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

// kValid with one piece of text replaced (it must occur).
std::string with(const std::string& from, const std::string& to) {
  std::string text = kValid;
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test text lacks '" + from + "'");
  return text.replace(at, from.size(), to);
}

class FilterScenarioTest : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text) { return dir_.write("scenario.yaml", text); }
  FilterScenario read(const std::filesystem::path& file) {
    return read_filter_scenario(load_yaml_file(file), file);
  }
  test::TempDir dir_;
};

void expect_reference(const filter::Reference& got, double r, double dr, double ddr) {
  EXPECT_NEAR(got.r, r, 1e-12);
  EXPECT_NEAR(got.dr, dr, 1e-12);
  EXPECT_NEAR(got.ddr, ddr, 1e-12);
}

TEST_F(FilterScenarioTest, ReadsTheDesignExample) {
  const auto file = write(kValid);
  const FilterScenario s = read(file);
  EXPECT_EQ(s.header.kind, "filter");
  EXPECT_EQ(s.header.name, "test-case");
  EXPECT_EQ(s.header.sample_time, 0.001);
  EXPECT_EQ(s.header.duration, 18);
  EXPECT_EQ(s.header.sample_count(), 18001);
  EXPECT_EQ(s.file, file);
  EXPECT_EQ(s.initial.x, 0.5);
  EXPECT_FALSE(s.uses_sampled_reference);
  ASSERT_EQ(s.reference.size(), 4u);
  EXPECT_EQ(s.breakpoints(), (std::vector<double>{0.0, 0.5, 3.0, 6.0}));
  EXPECT_EQ(s.filters, (std::vector<std::string>{"proposed", "zm2002"}));

  // Step: constant until the next segment, which holds from its own start time on.
  expect_reference(s.reference_at(0.0), 0, 0, 0);
  expect_reference(s.reference_at(0.499), 0, 0, 0);
  expect_reference(s.reference_at(0.5), 4, 0, 0);
  expect_reference(s.reference_at(2.0), 4, 0, 0);
  // Ramp: r + dr (t - t0).
  expect_reference(s.reference_at(3.0), 4, -1, 0);
  expect_reference(s.reference_at(4.5), 2.5, -1, 0);
  // Parabola: r + dr (t - t0) + ddr/2 (t - t0)^2, held after the last breakpoint.
  expect_reference(s.reference_at(7.0), 1 + 0.5 + 0.1, 0.5 + 0.2, 0.2);
  expect_reference(s.reference_at(16.0), 1 + 5 + 10, 0.5 + 2, 0.2);

  ASSERT_EQ(s.bounds.size(), 2u);
  const filter::Bounds& first = s.bounds.at(0.0);
  EXPECT_EQ(first.dx_min, -3);
  EXPECT_EQ(first.dx_max, 3.1);
  EXPECT_EQ(first.ddx_min, -5.1);
  EXPECT_EQ(first.ddx_max, 6.9);
  EXPECT_EQ(first.dddx_min, -25);
  EXPECT_EQ(first.dddx_max, 20);
  EXPECT_EQ(s.bounds.at(6.399).dx_max, 3.1);
  EXPECT_EQ(s.bounds.at(6.4).dx_max, 2.75);
  EXPECT_EQ(s.bounds.at(6.4).dddx_min, -19);
  EXPECT_EQ(s.bounds.at(100).ddx_max, 5.4);
}

TEST_F(FilterScenarioTest, OptionalKeysHaveDefaults) {
  const auto file = write(
      "kind: filter\nname: minimal\nsample_time: 0.01\nduration: 1\n"
      "reference: [{t: 0, r: 1}]\n"
      "bounds: [{t: 0, dx: [-1, 1], ddx: [-2, 2], dddx: [-3, 3]}]\n");
  const FilterScenario s = read(file);
  EXPECT_EQ(s.initial.x, 0);
  EXPECT_EQ(s.initial.dx, 0);
  EXPECT_EQ(s.initial.ddx, 0);
  EXPECT_EQ(s.filters, (std::vector<std::string>{"proposed"}));
  EXPECT_EQ(s.header.sample_count(), 101);
  expect_reference(s.reference_at(0.7), 1, 0, 0);
}

struct BadCase {
  const char* what;
  std::string text;
  std::string line_needle;  // text on the line the error must point at
  std::string key_path;
  std::string words;
};

TEST_F(FilterScenarioTest, EveryClassOfBadInputNamesFileLineAndKey) {
  const std::vector<BadCase> cases{
      // Unknown keys, at each level.
      {"unknown root key", kValid + "colour: red\n", "colour", "colour", "unknown key"},
      {"unknown initial key", with("dx: 0, ddx", "v: 0, ddx"), "initial", "initial.v", "unknown"},
      {"unknown reference key", with("{t: 0.5, r: 4}", "{t: 0.5, r: 4, jerk: 1}"), "jerk",
       "reference[1].jerk", "unknown key"},
      {"unknown bounds key", with("[-19, 19]}", "[-19, 19], u: 1}"), "u: 1", "bounds[1].u",
       "unknown key"},
      // Wrong types.
      {"text period", with("sample_time: 0.001", "sample_time: fast"), "fast", "sample_time",
       "expected a number"},
      {"list name", with("name: test-case", "name: [a, b]"), "name:", "name", "expected text"},
      {"scalar reference", with("reference:\n", "reference: 5\nunused:\n"), "reference",
       "reference", "expected a list"},
      {"text level", with("{t: 0.5, r: 4}", "{t: 0.5, r: high}"), "high", "reference[1].r",
       "expected a number"},
      {"scalar interval", with("dx: [-3, 3.1]", "dx: 3.1"), "dx: 3.1", "bounds[0].dx",
       "list of numbers"},
      {"text bound", with("[-25, 20]", "[-25, x]"), "[-25, x]", "bounds[0].dddx[1]",
       "expected a number"},
      {"three-element interval", with("[-25, 20]", "[-25, 0, 20]"), "[-25, 0, 20]",
       "bounds[0].dddx", "list of 2 numbers"},
      {"scalar filters", with("filters: [proposed, zm2002]", "filters: proposed"), "filters",
       "filters", "list of names"},
      {"scalar initial", with("initial: {x: 0.5, dx: 0, ddx: 0}", "initial: 0.5"), "initial",
       "initial", "expected a mapping"},
      // Missing required keys.
      {"no duration", with("duration: 18\n", ""), "kind", "duration", "missing required key"},
      {"no bounds", with("bounds:", "limits:"), "kind", "bounds", "missing required key"},
      {"no level", with("{t: 3.0, r: 4, dr: -1}", "{t: 3.0, dr: -1}"), "{t: 3.0, dr: -1}",
       "reference[2].r", "missing required key"},
      {"no acceleration bound", with("ddx: [-3.6, 5.4], ", ""), "t: 6.4", "bounds[1].ddx",
       "missing required key"},
      // Inconsistent intervals.
      {"lower above upper", with("ddx: [-5.1, 6.9]", "ddx: [6.9, -5.1]"), "[6.9, -5.1]",
       "bounds[0].ddx", "lower <= upper"},
      // Non-finite numbers.
      {"infinite slope", with("r: 4, dr: -1", "r: 4, dr: .inf"), ".inf", "reference[2].dr",
       "finite"},
      {"infinite jerk bound", with("[-19, 19]", "[-.inf, 19]"), "-.inf", "bounds[1].dddx[0]",
       "finite"},
      {"nan period", with("sample_time: 0.001", "sample_time: .nan"), ".nan", "sample_time",
       "finite"},
      {"nan initial state", with("{x: 0.5", "{x: .nan"), ".nan", "initial.x", "finite"},
      // Bounds that do not contain 0.
      {"velocity above 0", with("dx: [-3, 2.75]", "dx: [0.5, 2.75]"), "[0.5, 2.75]",
       "bounds[1].dx", "lower <= 0 <= upper"},
      {"acceleration below 0", with("ddx: [-5.1, 6.9]", "ddx: [-5.1, -1]"), "[-5.1, -1]",
       "bounds[0].ddx", "lower <= 0 <= upper"},
      {"jerk touching 0", with("[-25, 20]", "[0, 20]"), "[0, 20]", "bounds[0].dddx",
       "lower < 0 < upper"},
      // Jerk bounds the filter cannot resolve: it stood still (1e20) or returned NaN (1e-200).
      {"huge jerk bound", with("[-25, 20]", "[-25, 1e20]"), "[-25, 1e20]", "bounds[0].dddx",
       "jerk bound 1e+20"},
      {"tiny jerk bound", with("[-19, 19]", "[-1e-200, 19]"), "[-1e-200, 19]", "bounds[1].dddx",
       "acceleration range"},
      // Times that do not increase, or do not start at 0.
      {"repeated segment time", with("{t: 3.0, r: 4", "{t: 0.5, r: 4"), "{t: 0.5, r: 4, dr",
       "reference[2].t", "increase strictly"},
      {"decreasing bound time", with("{t: 6.4,", "{t: 0.0,"), "[-3, 2.75]", "bounds[1].t",
       "increase strictly"},
      {"late first segment", with("{t: 0.0, r: 0}", "{t: 0.2, r: 0}"), "{t: 0.2, r: 0}",
       "reference", "start at t = 0"},
      {"late first bounds", with("{t: 0.0, dx", "{t: 1.0, dx"), "{t: 1.0, dx", "bounds",
       "start at t = 0"},
      {"no segments", with("reference:\n", "reference: []\nunused:\n"), "reference",
       "reference", "at least one segment"},
      // Filter names.
      {"unknown filter", with("[proposed, zm2002]", "[proposed, fancy]"), "filters", "filters",
       "unknown filter 'fancy'"},
      {"filter twice", with("[proposed, zm2002]", "[zm2002, zm2002]"), "filters", "filters",
       "listed twice"},
      {"no filters", with("[proposed, zm2002]", "[]"), "filters", "filters", "at least one"},
      // Header values.
      {"negative duration", with("duration: 18", "duration: -1"), "duration", "duration",
       "positive"},
      {"slash in name", with("name: test-case", "name: a/b"), "name", "name", "'/'"},
      {"long period", with("sample_time: 0.001", "sample_time: 2"), "sample_time", "sample_time",
       "(0, 1]"},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.what);
    const auto file = write(c.text);
    const int line = line_of(c.text, c.line_needle);
    ASSERT_GT(line, 0) << "needle '" << c.line_needle << "' not in the text";
    EXPECT_TRUE(fails_at([&] { read(file); }, file, line, c.key_path, c.words)) << c.text;
  }
}

std::string with_csv_reference(const std::string& spec) {
  return with(
      "reference:\n"
      "  - {t: 0.0, r: 0}\n"
      "  - {t: 0.5, r: 4}\n"
      "  - {t: 3.0, r: 4, dr: -1}\n"
      "  - {t: 6.0, r: 1, dr: 0.5, ddr: 0.2}\n",
      "reference: " + spec + "\n");
}

TEST_F(FilterScenarioTest, CsvReferenceWithoutDerivativesUsesBackwardDifferences) {
  dir_.write("ref.csv", "t,r\n0,0\n0.5,1\n1,3\n1.5,6\n");
  const FilterScenario s = read(write(with_csv_reference("{file: ref.csv}")));
  ASSERT_TRUE(s.uses_sampled_reference);
  EXPECT_FALSE(s.sampled_has_derivatives);
  std::vector<double> t, r, dr, ddr;
  for (const auto& row : s.reference.rows()) {
    t.push_back(row.t);
    r.push_back(row.value.r);
    dr.push_back(row.value.dr);
    ddr.push_back(row.value.ddr);
  }
  EXPECT_EQ(t, (std::vector<double>{0, 0.5, 1, 1.5}));
  EXPECT_EQ(r, (std::vector<double>{0, 1, 3, 6}));
  EXPECT_EQ(dr, (std::vector<double>{0, 2, 4, 6}));
  EXPECT_EQ(ddr, (std::vector<double>{0, 0, 4, 4}));
  expect_reference(s.reference_at(0.0), 0, 0, 0);
  // Between samples: the parabola of the last sample at or before t.
  expect_reference(s.reference_at(0.7), 1 + 2 * 0.2, 2, 0);
  expect_reference(s.reference_at(1.0), 3, 4, 4);
  expect_reference(s.reference_at(1.5), 6, 6, 4);
  EXPECT_EQ(s.breakpoints(), (std::vector<double>{0.0}));
}

TEST_F(FilterScenarioTest, CsvReferenceWithDerivativesUsesThem) {
  dir_.write("full.csv", "t,r,dr,ddr\n0,0,0.5,0.25\n1,2,1.5,-1\n");
  FilterScenario s = read(write(with_csv_reference("{file: full.csv}")));
  EXPECT_TRUE(s.sampled_has_derivatives);
  expect_reference(s.reference_at(0.5), 0.5 * 0.5 + 0.25 / 2 * 0.25, 0.5 + 0.25 * 0.5, 0.25);
  expect_reference(s.reference_at(1.0), 2, 1.5, -1);

  dir_.write("slope.csv", "t,r,dr\n0,0,0.5\n1,2,1.5\n");
  s = read(write(with_csv_reference("{file: slope.csv}")));
  EXPECT_TRUE(s.sampled_has_derivatives);
  expect_reference(s.reference_at(1.0), 2, 1.5, 0);
}

TEST_F(FilterScenarioTest, CsvReferencePathIsRelativeToTheScenario) {
  std::filesystem::create_directories(dir_.path() / "sub");
  dir_.write("sub/ref.csv", "t,r\n0,7\n");
  const auto file = dir_.write("sub/scenario.yaml", with_csv_reference("{file: ref.csv}"));
  EXPECT_EQ(read(file).reference_at(0.3).r, 7);
}

TEST_F(FilterScenarioTest, BadCsvReferencesNameTheKey) {
  dir_.write("no_r.csv", "t,x\n0,1\n");
  dir_.write("rows.csv", "t,r\n");
  dir_.write("order.csv", "t,r\n0,0\n1,1\n1,2\n");
  dir_.write("nan.csv", "t,r\n0,0\n1,nan\n");
  dir_.write("field.csv", "t,r\n0,0\n1,one\n");
  const std::string spec_line = "reference: {file:";
  struct CsvCase {
    const char* what;
    std::string spec;
    std::string key_path;
    std::string words;
  };
  const std::vector<CsvCase> cases{
      {"no r column", "{file: no_r.csv}", "reference.file", "columns t and r"},
      {"no rows", "{file: rows.csv}", "reference.file", "no rows"},
      {"t not increasing", "{file: order.csv}", "reference.file", "row 3"},
      {"non-finite r", "{file: nan.csv}", "reference.file", "non-finite"},
      {"bad field", "{file: field.csv}", "reference.file", "field.csv:3:"},
      {"missing file", "{file: nowhere.csv}", "reference.file", "cannot open"},
      {"unknown key", "{file: order.csv, scale: 2}", "reference.scale", "unknown key"},
  };
  for (const CsvCase& c : cases) {
    SCOPED_TRACE(c.what);
    const std::string text = with_csv_reference(c.spec);
    const auto file = write(text);
    EXPECT_TRUE(fails_at([&] { read(file); }, file, line_of(text, spec_line), c.key_path, c.words));
  }
  const std::string text = with_csv_reference("{path: ref.csv}");
  const auto file = write(text);
  EXPECT_TRUE(fails_at([&] { read(file); }, file, line_of(text, "reference:"), "reference.file",
                       "missing required key"));
}

TEST_F(FilterScenarioTest, CsvReferenceRejectsNonFiniteDerivatives) {
  dir_.write("dr.csv", "t,r,dr,ddr\n0,0,0,0\n1,1,inf,0\n");
  const std::string text = with_csv_reference("{file: dr.csv}");
  const auto file = write(text);
  EXPECT_TRUE(fails_at([&] { read(file); }, file, line_of(text, "reference: {file:"),
                       "reference.file", "non-finite"));
}

}  // namespace
}  // namespace tss::scenario
