#pragma once
// Figures and video of a run (`tss run --plots --video`, docs/contracts.md#outputs), drawn from
// its trace.
//
// Filter runs: filter.png, the four panels x, dx/dt, d2x/dt2, jerk of every filter with the
// reference and bounds (filter_figures.hpp); video.mp4, the same panels growing over time.
// Manipulator runs: parameter.png (parameter_figure), joints.png (per joint the velocity,
// acceleration and jerk of the desired motion against the joint limits in force at each t;
// the jerk is the backward difference of ddq_des, or the dddq_des column for a decimated trace),
// torques.png (tau against the torque limits, dtau against the torque-rate limits);
// video.mp4, the arm posed from the q.i columns (camera framing the whole motion) beside du/dt
// against R-, R+ and the joint torques mapped into their limits, growing over time.
// The limits in force come from the scenario the run was made from (limits.at(t)).

#include <filesystem>
#include <vector>

#include "io/trace.hpp"
#include "scenario/scenario.hpp"

namespace tss::plots {

// The trace of a run, as the figures take it.
struct RunTrace {
  const io::Trace& trace;
  // trace is a decimated envelope (io::EnvelopeTraceSink), not every row: figures are drawn at
  // about 1000 points per line anyway, and the envelope keeps every peak.
  bool decimated = false;
};

// Writes the PNG figures of run into dir (each atomically); returns them in order. scenario is
// the one run was made from. Throws io::OutputError if a file cannot be written.
std::vector<std::filesystem::path> write_run_plots(RunTrace run, const scenario::Scenario& scenario,
                                                   const std::filesystem::path& dir);

// Writes dir/video.mp4 (atomically) at 30 frames per second over the run's duration, with a
// progress bar on stderr when it is a terminal; returns its path.
std::filesystem::path write_run_video(RunTrace run, const scenario::Scenario& scenario,
                                      const std::filesystem::path& dir);

}  // namespace tss::plots
