// `tss run --plots --video` and `tss figures` end to end: the PNGs are real images of the
// expected size with something drawn, the videos decode with one frame per 1/30 s, the figure
// columns (jerk, limits in force) are what the trace and scenario say, and `tss figures`
// makes exactly the figures asked for, pairing scenarios that differ only in `scaling`.

#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "plots/manipulator_figures.hpp"
#include "runner/run.hpp"
#include "support/shell.hpp"
#include "support/temp_dir.hpp"
#include "scenario/yaml_map.hpp"

namespace {

namespace fs = std::filesystem;

using Result = tss::test::ShellResult;
using tss::test::shell;

Result tss(const std::string& arguments) { return shell(std::string(TSS_BINARY) + " " + arguments); }

std::string frames_of(const fs::path& video) {
  return shell("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
               "stream=width,height,nb_read_frames -of csv=p=0 '" + video.string() + "'")
      .output;
}

std::uint32_t big_endian(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i) value = value << 8 | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

// A PNG as this project writes it (8-bit RGB, unfiltered scanlines), decoded enough to judge.
struct PngInfo {
  bool signature = false;
  std::uint32_t width = 0, height = 0;
  double grey_variance = 0;   // 0 for a blank image
  std::size_t colours = 0;    // distinct colours among a sample of pixels
};

PngInfo read_png(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string file{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  PngInfo info;
  info.signature = file.size() > 33 && file.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
  if (!info.signature) return info;
  info.width = big_endian(file, 16);
  info.height = big_endian(file, 20);
  std::string idat;
  for (std::size_t at = 8; at + 8 <= file.size();) {
    const std::uint32_t length = big_endian(file, at);
    if (file.compare(at + 4, 4, "IDAT") == 0) idat += file.substr(at + 8, length);
    at += 12 + length;
  }
  const std::size_t row = 1 + 3 * static_cast<std::size_t>(info.width);
  std::vector<unsigned char> raw(row * info.height);
  uLongf size = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &size, reinterpret_cast<const Bytef*>(idat.data()),
                 static_cast<uLong>(idat.size())) != Z_OK ||
      size != raw.size()) {
    return info;
  }
  double sum = 0, sum_sq = 0;
  std::vector<std::uint32_t> seen;
  for (std::size_t y = 0; y < info.height; ++y) {
    for (std::size_t x = 0; x < info.width; ++x) {
      const unsigned char* p = &raw[y * row + 1 + 3 * x];
      const double g = (p[0] + p[1] + p[2]) / 3.0;
      sum += g;
      sum_sq += g * g;
      const std::uint32_t rgb = static_cast<std::uint32_t>(p[0] << 16 | p[1] << 8 | p[2]);
      if ((x + y) % 7 == 0 && seen.size() < 4096 &&
          std::find(seen.begin(), seen.end(), rgb) == seen.end()) {
        seen.push_back(rgb);
      }
    }
  }
  const double n = static_cast<double>(info.width) * info.height;
  info.grey_variance = sum_sq / n - (sum / n) * (sum / n);
  info.colours = seen.size();
  return info;
}

void expect_figure(const fs::path& path, std::uint32_t width, std::uint32_t height) {
  ASSERT_TRUE(fs::exists(path)) << path;
  const PngInfo png = read_png(path);
  EXPECT_TRUE(png.signature) << path;
  EXPECT_EQ(png.width, width) << path;
  EXPECT_EQ(png.height, height) << path;
  // White paper with dark text, grid, and several coloured lines.
  EXPECT_GT(png.grey_variance, 100.0) << path;
  EXPECT_GT(png.colours, 20u) << path;
}

class RunFiguresTest : public ::testing::Test {
 protected:
  fs::path write(const fs::path& name, const std::string& text) {
    fs::create_directories((dir_ / name).parent_path());
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  std::vector<std::string> files_in(const fs::path& dir) const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  tss::test::TempDir temp_;
  const fs::path dir_ = temp_.path();
};

const std::string kFilter = R"(kind: filter
name: small
sample_time: 0.01
duration: 1
reference:
  - {t: 0.0, r: 0}
  - {t: 0.1, r: 0.2}
bounds:
  - {t: 0.0, dx: [-1, 1], ddx: [-2, 2], dddx: [-10, 10]}
  - {t: 0.5, dx: [-1, 0.5], ddx: [-2, 2], dddx: [-10, 10]}
filters: [proposed, zm2002]
)";

// A short two-link run whose velocity limit drops at t = 0.5 s.
std::string manipulator(const std::string& name, const std::string& extra = "") {
  return "kind: manipulator\nname: " + name + "\nsample_time: 0.002\nduration: 1.0\nmodel: " +
         std::string(TSS_MODELS_DIR) + R"(/planar2.xml
physics_substeps: 2
sensor:
  noise_std: [1.0e-5, 1.0e-5]
  seed: 1
estimator:
  jerk_psd: [100, 100]
controller:
  kp: [400, 400]
  kd: [40, 40]
path:
  type: line
  start: [-0.5, 0.5]
  end: [0.3, -0.2]
time_law:
  type: quintic
  travel_time: 0.8
  start: 0.1
limits:
  velocity:     [[-2.5, 2.5], [-3.0, 3.0]]
  acceleration: [[-8, 8], [-10, 10]]
  jerk:         [[-60, 60], [-80, 80]]
  torque:       [[-50, 50], [-20, 20]]
  torque_rate:  [[-1500, 1500], [-800, 800]]
limit_changes:
  - {t: 0.5, velocity: [[-1.5, 1.0], [-3.0, 3.0]]}
)" + extra;
}

// A manipulator trace's parameter columns: du rises to 2; R+ is near it (2.2) until 1 s, then
// far above (100); R- is 0; S and U are unbounded.
tss::io::Trace parameter_trace() {
  const std::vector<std::string> columns{"t", "u_d", "u", "du", "ddu", "dddu", "du_min", "du_max",
                                         "ddu_min", "ddu_max", "dddu_min", "dddu_max"};
  tss::io::Trace trace(columns);
  const double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.01 * k;
    trace.add_row(std::vector<double>{t, t * t, t * t, t, 1, 0, 0, t < 1 ? 2.2 : 100, -inf,
                                      inf, -inf, inf});
  }
  return trace;
}

TEST(ParameterFigure, LeavesOutUnboundedBoundsAndDrawsFarBoundsWhole) {
  const tss::io::Trace trace = parameter_trace();
  tss::plots::TraceColumns columns(trace);
  const tss::render::Figure figure = tss::plots::parameter_figure(columns);
  ASSERT_EQ(figure.panels.size(), 4u);
  const tss::render::Panel& du = figure.panels[1];
  ASSERT_EQ(du.series.size(), 3u);  // du, R+, R-
  EXPECT_EQ(du.series[1].name, "R+");
  // The axis fits every series: R+ = 100 is not cut at the frame.
  EXPECT_FALSE(du.y_range.has_value());
  const auto extent = tss::render::y_extent(du);
  ASSERT_TRUE(extent.has_value());
  EXPECT_DOUBLE_EQ(extent->min, 0.0);
  EXPECT_DOUBLE_EQ(extent->max, 100.0);
  EXPECT_EQ(figure.panels[2].series.size(), 1u);  // S- and S+ are infinite throughout
  EXPECT_EQ(figure.panels[3].series.size(), 1u);
}

TEST_F(RunFiguresTest, FilterRunWritesTheFourPanelFigureAndAGrowingVideo) {
  const fs::path out = dir_ / "out";
  const Result r = tss("run " + write("s.yaml", kFilter).string() + " -o " + out.string() + " --plots --video");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(files_in(out), (std::vector<std::string>{"filter.png", "summary.json", "trace.csv", "video.mp4"}));
  expect_figure(out / "filter.png", 1200, 900);
  EXPECT_EQ(frames_of(out / "video.mp4"), "1280,720,31\n");  // 1 s at 30 fps, t = 0 included
  EXPECT_NE(r.output.find("wrote " + (out / "video.mp4").string()), std::string::npos);
}

TEST_F(RunFiguresTest, ManipulatorRunWritesParameterJointAndTorqueFiguresAndTheArmVideo) {
  const fs::path out = dir_ / "out";
  const Result r = tss("run " + write("m.yaml", manipulator("arm")).string() + " -o " + out.string() +
                       " --plots --video");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(files_in(out), (std::vector<std::string>{"joints.png", "parameter.png", "summary.json",
                                                     "torques.png", "trace.csv", "video.mp4"}));
  expect_figure(out / "parameter.png", 1200, 900);
  expect_figure(out / "joints.png", 3 * 600, 900);
  expect_figure(out / "torques.png", 2 * 700, 900);
  // The scene (640 x 480) beside the plots of du/dt and two torques.
  EXPECT_EQ(frames_of(out / "video.mp4"), "1280,480,31\n");
}

TEST_F(RunFiguresTest, PlotsOnlyWhenAsked) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(tss("run " + write("s.yaml", kFilter).string() + " -o " + out.string()).status, 0);
  EXPECT_EQ(files_in(out), (std::vector<std::string>{"summary.json", "trace.csv"}));
}

TEST_F(RunFiguresTest, JointColumnsHoldTheBackwardDifferenceJerkAndTheLimitsInForce) {
  const fs::path file = write("m.yaml", manipulator("arm"));
  const tss::runner::LoadedScenario loaded = tss::runner::load_scenario(file);
  const tss::runner::ScenarioRun run = tss::runner::run_scenario(loaded);
  const auto& scenario = std::get<tss::scenario::ManipulatorScenario>(loaded.scenario);
  tss::plots::ManipulatorColumns columns(run.trace, scenario);
  using tss::plots::JointQuantity;
  const auto t = columns.t();
  const auto ddq = run.trace.column(run.trace.column_index("ddq_des.1"));
  const auto jerk = columns.value(JointQuantity::jerk, 0);
  EXPECT_TRUE(std::isnan(jerk[0]));
  double largest = 0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    EXPECT_DOUBLE_EQ(jerk[k], (ddq[k] - ddq[k - 1]) / 0.002);
    largest = std::max(largest, std::abs(jerk[k]));
  }
  EXPECT_GT(largest, 1.0);  // the quintic moves
  for (std::size_t k = 0; k < t.size(); ++k) {
    const bool changed = t[k] >= 0.5 - 1e-12;
    EXPECT_EQ(columns.upper(JointQuantity::velocity, 0)[k], changed ? 1.0 : 2.5) << t[k];
    EXPECT_EQ(columns.lower(JointQuantity::velocity, 0)[k], changed ? -1.5 : -2.5) << t[k];
    EXPECT_EQ(columns.upper(JointQuantity::velocity, 1)[k], 3.0);
    // in_limits maps [lower, upper] onto [-1, 1].
    const double lo = columns.lower(JointQuantity::torque, 1)[k];
    const double hi = columns.upper(JointQuantity::torque, 1)[k];
    const double v = columns.value(JointQuantity::torque, 1)[k];
    EXPECT_NEAR(lo + (columns.in_limits(JointQuantity::torque, 1)[k] + 1) / 2 * (hi - lo), v, 1e-9);
  }
}

TEST_F(RunFiguresTest, FiguresWritesOnlyTheNamedFigure) {
  const fs::path out = dir_ / "figures";
  const Result r = tss("figures fig-1-17 -o " + out.string() + " --scenarios " + TSS_SCENARIOS_DIR);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(files_in(out), std::vector<std::string>{"fig-1-17.png"});
  expect_figure(out / "fig-1-17.png", 1200, 900);
}

TEST_F(RunFiguresTest, UnknownFigureExitsTwoNamingTheKnownOnesAndWritesNothing) {
  const fs::path out = dir_ / "figures";
  const Result r = tss("figures fig-9-9 -o " + out.string() + " --scenarios " + TSS_SCENARIOS_DIR);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("unknown figure 'fig-9-9'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fig-1-16, fig-1-17"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(RunFiguresTest, PairsScenariosThatDifferOnlyInScaling) {
  const auto known = [&] {
    return tss("figures nothing -o " + (dir_ / "out").string() + " --scenarios " + dir_.string()).output;
  };
  write("manipulator/arm-noscale.yaml", manipulator("arm-noscale", "scaling: false\n"));
  // Differs in more than scaling: no pair, so each scenario gets a figure of its own.
  std::string longer = manipulator("longer-scaled", "scaling: true\n");
  longer.replace(longer.find("duration: 1.0"), 13, "duration: 0.8");
  write("manipulator/longer-scaled.yaml", longer);
  EXPECT_NE(known().find("(known: fig-2-arm-noscale, fig-2-longer-scaled)"), std::string::npos) << known();
  // Its true partner: one comparison figure replaces the single ones, and one with each TSS
  // method (the scenario's is the default, the profile method).
  write("manipulator/arm-scaled.yaml", manipulator("arm-scaled", "scaling: true\n"));
  EXPECT_NE(known().find("(known: fig-2-arm, fig-2-arm-profile, fig-2-arm-reactive)"), std::string::npos) << known();
  // A pair that picks the reactive method gets no second figure of it.
  write("manipulator/arm-noscale.yaml", manipulator("arm-noscale", "scaling: false\nscaling_options: {method: reactive}\n"));
  write("manipulator/arm-scaled.yaml", manipulator("arm-scaled", "scaling: true\nscaling_options: {method: reactive}\n"));
  EXPECT_NE(known().find("(known: fig-2-arm, fig-2-arm-profile)"), std::string::npos) << known();
}

TEST_F(RunFiguresTest, UnpairedManipulatorScenarioGetsItsOwnFigure) {
  write("manipulator/arm.yaml", manipulator("arm"));
  const fs::path out = dir_ / "out";
  const Result r = tss("figures fig-2-arm.png -o " + out.string() + " --scenarios " + dir_.string());
  ASSERT_EQ(r.status, 0) << r.output;
  expect_figure(out / "fig-2-arm.png", 950, 1200);
}

}  // namespace
