#pragma once
// The panels of a manipulator run's figures, drawn from its trace
// (docs/contracts.md#manipulator-trace-columns) and the limits in force in the scenario it was
// made from (limits.at(t)).

#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "io/trace.hpp"
#include "plots/columns.hpp"
#include "render/figure.hpp"
#include "render/figure_renderer.hpp"
#include "render/image.hpp"
#include "scenario/manipulator_scenario.hpp"

namespace tss::plots {

// The joint quantities of a manipulator trace that have limits.
enum class JointQuantity { velocity, acceleration, jerk, torque, torque_rate };

// Name, unit and trace column (empty for the jerk) of a quantity.
struct JointQuantityInfo {
  const char* name;    // e.g. "velocity"
  const char* unit;    // e.g. "[rad/s]"
  const char* column;  // e.g. "dq_des"
};
JointQuantityInfo joint_quantity_info(JointQuantity quantity);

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
  TraceColumns& trace() { return columns_; }
  std::span<const double> t() { return columns_["t"]; }
  // joint is 0-based.
  std::span<const double> value(JointQuantity quantity, long joint);
  std::span<const double> lower(JointQuantity quantity, long joint) const;
  std::span<const double> upper(JointQuantity quantity, long joint) const;
  // The value mapped linearly so that the lower limit is -1 and the upper +1 (NaN where the
  // interval is empty), so joints with different limits share one panel.
  std::span<const double> in_limits(JointQuantity quantity, long joint);
  // +1 and -1 at every sample: the limits of an in_limits panel.
  std::span<const double> plus_one() const { return plus_one_; }
  std::span<const double> minus_one() const { return minus_one_; }

 private:
  TraceColumns columns_;
  long joints_;
  std::vector<std::vector<double>> jerk_;                      // [joint]
  std::vector<std::vector<std::vector<double>>> lower_, upper_;  // [quantity][joint]
  std::map<std::pair<int, long>, std::vector<double>> in_limits_;  // made on first use
  std::vector<double> plus_one_, minus_one_;
};

// "j1", "j2", ...: legend names short enough for six joints in a title row (joint is 0-based).
std::string short_joint_name(long joint);

// The four panels of parameter.png: u_d and u; du/dt against R-, R+; d2u/dt2 against S-, S+;
// d3u/dt3 against U-, U+ (non-finite bounds left out). Every axis holds its bounds whole, so
// that no line is cut at the frame.
render::Figure parameter_figure(TraceColumns& columns);
// One panel per joint: the quantity against its limits.
render::Figure joint_figure(ManipulatorColumns& columns, JointQuantity quantity);
// Every joint's quantity mapped into its limits (in_limits), against the lines -1 and +1.
render::Panel in_limits_panel(ManipulatorColumns& columns, JointQuantity quantity, std::string title);

// Gives both figures the union of their axis ranges, so that they compare at a glance.
void share_axes(render::Figure& a, render::Figure& b);

// Renders figures side by side, each column_width x height, into one image (on one
// off-screen context).
render::Image render_columns(const std::vector<render::Figure>& figures, int column_width,
                             int height, const render::FigureStyle& style = {});

}  // namespace tss::plots
