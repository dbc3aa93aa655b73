#include "scenario/yaml_map.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"
#include "support/expect_input_error.hpp"

namespace tss::scenario {
namespace {

using test::fails_at;

// Line numbers below refer to this text.
const char* const kDocument =
    "kind: filter\n"            // 1
    "count: 3\n"                // 2
    "ratio: 0.5\n"              // 3
    "label: hello\n"            // 4
    "flag: true\n"              // 5
    "list: [1, 2, 3]\n"         // 6
    "pair: [-1, 2]\n"           // 7
    "inner:\n"                  // 8
    "  x: 1.5\n"                // 9
    "  y: [a, b]\n"             // 10
    "rows:\n"                   // 11
    "  - {t: 0, v: 1}\n"        // 12
    "  - {t: 1, v: 2}\n";       // 13

class YamlMapTest : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text) { return dir_.write("doc.yaml", text); }
  test::TempDir dir_;
};

TEST_F(YamlMapTest, ReadsEveryKindOfValue) {
  const auto file = write(kDocument);
  const YamlMap root = load_yaml_file(file);
  EXPECT_EQ(root.file(), file.string());
  EXPECT_EQ(root.text("kind"), "filter");
  EXPECT_EQ(root.integer("count"), 3);
  EXPECT_EQ(root.number("ratio"), 0.5);
  EXPECT_EQ(root.text("label"), "hello");
  EXPECT_TRUE(root.boolean_or("flag", false));
  EXPECT_EQ(root.numbers("list", 3), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(root.interval("pair"), (std::pair<double, double>{-1, 2}));
  const YamlMap inner = root.map("inner");
  EXPECT_EQ(inner.path(), "inner");
  EXPECT_EQ(inner.number("x"), 1.5);
  EXPECT_EQ(inner.texts("y"), (std::vector<std::string>{"a", "b"}));
  const std::vector<YamlMap> rows = root.maps("rows");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].path(), "rows[1]");
  EXPECT_EQ(rows[1].number("v"), 2);
  EXPECT_EQ(root.number_or("absent", 7.5), 7.5);
  EXPECT_EQ(root.integer_or("absent_too", -2), -2);
  EXPECT_EQ(root.text_or("absent_text", "x"), "x");
  EXPECT_FALSE(root.has("absent"));
  EXPECT_TRUE(root.has("inner"));
  for (const auto& row : rows) row.number("t");
  rows[0].number("v");
  for (const auto& row : rows) EXPECT_NO_THROW(row.finish());
  EXPECT_NO_THROW(inner.finish());
  EXPECT_NO_THROW(root.finish());
}

TEST_F(YamlMapTest, MissingKeyNamesTheEnclosingMappingAndThePath) {
  const auto file = write(kDocument);
  const YamlMap root = load_yaml_file(file);
  EXPECT_TRUE(fails_at([&] { root.number("absent"); }, file, 1, "absent", "missing required key"));
  EXPECT_TRUE(fails_at([&] { root.map("inner").number("z"); }, file, 9, "inner.z", "missing"));
  EXPECT_TRUE(fails_at([&] { root.maps("rows")[1].text("name"); }, file, 13, "rows[1].name",
                       "missing"));
}

TEST_F(YamlMapTest, WrongTypeNamesTheValue) {
  const auto file = write(kDocument);
  const YamlMap root = load_yaml_file(file);
  EXPECT_TRUE(fails_at([&] { root.number("label"); }, file, 4, "label", "expected a number"));
  EXPECT_TRUE(fails_at([&] { root.number("list"); }, file, 6, "list", "found a list"));
  EXPECT_TRUE(fails_at([&] { root.number("inner"); }, file, 9, "inner", "found a mapping"));
  EXPECT_TRUE(fails_at([&] { root.integer("ratio"); }, file, 3, "ratio", "whole number"));
  EXPECT_TRUE(fails_at([&] { root.text("inner"); }, file, 9, "inner", "expected text"));
  EXPECT_TRUE(fails_at([&] { root.boolean_or("count", false); }, file, 2, "count", "true or false"));
  EXPECT_TRUE(fails_at([&] { root.interval("list"); }, file, 6, "list", "list of 2 numbers"));
  EXPECT_TRUE(fails_at([&] { root.numbers("label"); }, file, 4, "label", "list of numbers"));
  EXPECT_TRUE(fails_at([&] { root.map("inner").numbers("y"); }, file, 10, "inner.y[0]", "'a'"));
  EXPECT_TRUE(fails_at([&] { root.map("label"); }, file, 4, "label", "expected a mapping"));
  EXPECT_TRUE(fails_at([&] { root.maps("inner"); }, file, 9, "inner", "expected a list"));
  EXPECT_TRUE(fails_at([&] { root.maps("list"); }, file, 6, "list[0]", "expected a mapping"));
  EXPECT_TRUE(fails_at([&] { root.texts("rows"); }, file, 12, "rows[0]", "expected a name"));
  EXPECT_TRUE(fails_at([&] { root.texts("label"); }, file, 4, "label", "list of names"));
}

TEST_F(YamlMapTest, NonFiniteNumbersAreRejected) {
  const auto file = write(
      "a: .nan\n"
      "b: .inf\n"
      "c: -.inf\n"
      "d: [0, .NaN]\n"
      "e: [.inf, 1]\n"
      "f: +.INF\n");
  const YamlMap root = load_yaml_file(file);
  EXPECT_TRUE(fails_at([&] { root.number("a"); }, file, 1, "a", "finite"));
  EXPECT_TRUE(fails_at([&] { root.number_or("a", 0); }, file, 1, "a", "finite"));
  EXPECT_TRUE(fails_at([&] { root.number("b"); }, file, 2, "b", "finite"));
  EXPECT_TRUE(fails_at([&] { root.number("c"); }, file, 3, "c", "finite"));
  EXPECT_TRUE(fails_at([&] { root.numbers("d"); }, file, 4, "d[1]", "finite"));
  EXPECT_TRUE(fails_at([&] { root.interval("e"); }, file, 5, "e[0]", "finite"));
  EXPECT_TRUE(fails_at([&] { root.number("f"); }, file, 6, "f", "finite"));
}

TEST_F(YamlMapTest, IntervalLowerAboveUpperIsRejected) {
  const auto file = write("ok: [2, 2]\nbad:\n  dx: [3, -3]\n");
  const YamlMap root = load_yaml_file(file);
  EXPECT_EQ(root.interval("ok"), (std::pair<double, double>{2, 2}));
  EXPECT_TRUE(fails_at([&] { root.map("bad").interval("dx"); }, file, 3, "bad.dx", "lower <= upper"));
}

TEST_F(YamlMapTest, UnknownKeysAreRejectedByFinish) {
  const auto file = write(
      "known: 1\n"
      "inner:\n"
      "  x: 1\n"
      "  typo: 2\n"
      "rows:\n"
      "  - {t: 0}\n"
      "  - {t: 1, w: 3}\n"
      "extra: 4\n");
  const YamlMap root = load_yaml_file(file);
  root.number("known");
  const YamlMap inner = root.map("inner");
  inner.number("x");
  EXPECT_TRUE(fails_at([&] { inner.finish(); }, file, 4, "inner.typo", "unknown key"));
  const auto rows = root.maps("rows");
  for (const auto& row : rows) row.number("t");
  EXPECT_NO_THROW(rows[0].finish());
  EXPECT_TRUE(fails_at([&] { rows[1].finish(); }, file, 7, "rows[1].w", "unknown key"));
  EXPECT_TRUE(fails_at([&] { root.finish(); }, file, 8, "extra", "unknown key"));
}

TEST_F(YamlMapTest, OptionalKeysCountAsReadWhenAbsent) {
  const auto file = write("a: 1\n");
  const YamlMap root = load_yaml_file(file);
  root.number("a");
  root.number_or("b", 0);
  root.boolean_or("c", false);
  EXPECT_NO_THROW(root.finish());
}

TEST_F(YamlMapTest, SyntaxErrorsNameFileAndLine) {
  auto file = dir_.write("indent.yaml", "a: 1\nb: 2\n  c: 3\n");
  EXPECT_TRUE(fails_at([&] { load_yaml_file(file); }, file, 3, "", "YAML syntax error"));
  file = dir_.write("tab.yaml", "a: 1\n\tb: 2\n");
  EXPECT_TRUE(fails_at([&] { load_yaml_file(file); }, file, 2, "", "YAML syntax error"));
  file = dir_.write("flow.yaml", "a: 1\nb: [1, 2\nc: 3\n");
  EXPECT_TRUE(fails_at([&] { load_yaml_file(file); }, file, 3, "", "YAML syntax error"));
}

TEST_F(YamlMapTest, DocumentsThatAreNotMappingsAreRejected) {
  const auto list = dir_.write("list.yaml", "- a\n- b\n");
  EXPECT_TRUE(fails_at([&] { load_yaml_file(list); }, list, 1, "", "expected a mapping"));
  for (const std::string name : {"empty.yaml", "missing.yaml"}) {
    const auto file = name == "empty.yaml" ? dir_.write(name, "# only a comment\n") : dir_.path() / name;
    try {
      load_yaml_file(file);
      ADD_FAILURE() << "loaded " << file;
    } catch (const io::InputError& error) {
      EXPECT_EQ(error.where().file, file.string());
      EXPECT_EQ(std::string(error.what()).rfind(file.string() + ": ", 0), 0u) << error.what();
    }
  }
}

TEST_F(YamlMapTest, DuplicateKeysAreRejected) {
  const auto file = write("duration: 18\nduration: 5\n");
  EXPECT_TRUE(fails_at([&] { load_yaml_file(file); }, file, 2, "duration"));
}

}  // namespace
}  // namespace tss::scenario
