#pragma once
// Figures and video of a run (`tss run --plots --video`, docs/contracts.md#outputs), drawn from its trace.
//
// Filter runs: filter.png, the four panels x, dx/dt, d2x/dt2, jerk of every filter with the
// reference and bounds; video.mp4, the same panels growing over time.
// Manipulator runs: parameter.png (u_d and u; du/dt against R-, R+; d2u/dt2 against S-, S+;
// d3u/dt3 against U-, U+, non-finite bounds left out), joints.png (per joint the velocity,
// acceleration and jerk of the desired motion against the joint limits in force at each t;
// the jerk is the backward difference of ddq_des, or the dddq_des column for a decimated trace),
// torques.png (tau against the torque limits, dtau against the torque-rate limits);
// video.mp4, the arm posed from the q.i columns (camera framing the whole motion) beside du/dt
// against R-, R+ and the joint torques mapped into their limits, growing over time.
// The limits in force come from the scenario the run was made from (limits.at(t)).

#include <filesystem>
#include <map>
#include <span>
#include <utility>
#include <string>
#include <vector>

#include "render/figure.hpp"
#include "render/figure_renderer.hpp"
#include "render/image.hpp"
#include "render/trace_figures.hpp"
#include "runner/run.hpp"
#include "scenario/manipulator_scenario.hpp"

namespace tss::runner {

// Writes the PNG figures of run into dir (each atomically); returns them in order. run.trace
// may be a decimated envelope (run.decimated): figures are drawn at about 1000 points per line
// anyway, and the envelope keeps every peak.
// scenario is the one run was made from. Throws io::OutputError if a file cannot be written.
std::vector<std::filesystem::path> write_run_plots(const ScenarioRun& run, const scenario::Scenario& scenario,
                                                   const std::filesystem::path& dir);

// Writes dir/video.mp4 (atomically) at 30 frames per second over the run's duration, with a
// progress bar on stderr when it is a terminal; returns its path.
std::filesystem::path write_run_video(const ScenarioRun& run, const scenario::Scenario& scenario,
                                      const std::filesystem::path& dir);

// The joint quantities of a manipulator trace that have limits.
enum class JointQuantity { velocity, acceleration, jerk, torque, torque_rate };

// Columns of a manipulator trace for figures, with what the trace does not hold: the jerk of
// the desired motion (backward difference of ddq_des; NaN, so not drawn, at the first sample)
// and, per sample, the lower and upper limits in force (scenario.limits.at(t)). Spans stay
// valid while this object lives.
class ManipulatorColumns {
 public:
  // jerk_from_column: take the jerk from the dddq_des columns instead of differencing
  // ddq_des (for a decimated trace, whose rows are not one period apart).
  ManipulatorColumns(const io::Trace& trace, const scenario::ManipulatorScenario& scenario,
                     bool jerk_from_column = false);

  long joints() const { return joints_; }
  render::TraceColumns& trace() { return columns_; }
  std::span<const double> t() { return columns_["t"]; }
  // joint is 0-based.
  std::span<const double> value(JointQuantity quantity, long joint);
  std::span<const double> lower(JointQuantity quantity, long joint) const;
  std::span<const double> upper(JointQuantity quantity, long joint) const;
  // The value mapped linearly so that the lower limit is -1 and the upper +1 (NaN where the
  // interval is empty), so joints with different limits share one panel.
  std::span<const double> in_limits(JointQuantity quantity, long joint);

 private:
  render::TraceColumns columns_;
  long joints_;
  std::vector<std::vector<double>> jerk_;                      // [joint]
  std::vector<std::vector<std::vector<double>>> lower_, upper_;  // [quantity][joint]
  std::map<std::pair<int, long>, std::vector<double>> in_limits_;  // made on first use
};

// Name, unit and trace column (empty for the jerk) of a quantity.
struct JointQuantityInfo {
  const char* name;    // e.g. "velocity"
  const char* unit;    // e.g. "[rad/s]"
  const char* column;  // e.g. "dq_des"
};
JointQuantityInfo joint_quantity_info(JointQuantity quantity);

// "j1", "j2", ...: legend names short enough for six joints in a title row (joint is 0-based).
std::string short_joint_name(long joint);

// parameter.png's four panels. The derivative panels' y axes fit the data, widened toward
// their bounds by at most half the data's magnitude (farther bounds are clipped at the axis).
render::Figure parameter_figure(render::TraceColumns& columns);
// One panel per joint: the quantity against its limits.
render::Figure joint_figure(ManipulatorColumns& columns, JointQuantity quantity);
// A series unless every sample is non-finite (e.g. the bounds of a run without scaling).
void add_if_finite(render::Panel& panel, render::Series series);

// Renders figures side by side, each column_width x height, into one image (on one
// off-screen context).
render::Image render_columns(const std::vector<render::Figure>& figures, int column_width,
                             int height, const render::FigureStyle& style = {});

}  // namespace tss::runner
