#include "render/run_video.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <stdexcept>

#include "mujoco_model/mujoco_ptr.hpp"
#include "render/offscreen_context.hpp"
#include "render/progress_bar.hpp"

namespace tss::render {
namespace {

// Cuts every series of shown at time t, taking the data from whole (same layout).
void cut_at(Figure& shown, const Figure& whole, double t) {
  for (std::size_t p = 0; p < whole.panels.size(); ++p) {
    for (std::size_t s = 0; s < whole.panels[p].series.size(); ++s) {
      const Series& full = whole.panels[p].series[s];
      const auto end = std::upper_bound(full.x.begin(), full.x.end(), t);
      const auto n = static_cast<std::size_t>(end - full.x.begin());
      shown.panels[p].series[s].x = full.x.first(n);
      shown.panels[p].series[s].y = full.y.first(n);
    }
  }
}

// Checks what both videos need before anything is created: a usable duration and series
// that can be cut at t.
void check_video_input(const char* who, const Figure& figure, double duration) {
  if (!(duration >= 0.0) || !std::isfinite(duration)) {
    throw std::invalid_argument(std::string(who) + ": duration must be finite and >= 0");
  }
  for (const Panel& panel : figure.panels) {
    for (const Series& series : panel.series) {
      if (series.x.size() != series.y.size()) {
        throw std::invalid_argument(std::string(who) + ": series '" + series.name +
                                    "' has x and y of different lengths");
      }
      if (!std::is_sorted(series.x.begin(), series.x.end())) {
        throw std::invalid_argument(std::string(who) + ": series '" + series.name +
                                    "' is not sorted by x");
      }
    }
  }
}

// A figure whose series grow with t, its axes fixed to the whole data so they stay still.
class GrowingFigure {
 public:
  GrowingFigure(const Figure& figure, const OffscreenContext& context, int width, int height,
                const FigureStyle& style)
      : whole_(figure), renderer_(context, width, height, style) {
    freeze_ranges(whole_);
    shown_ = whole_;
  }
  const Image& render(double t) {
    cut_at(shown_, whole_, t);
    renderer_.render(shown_, image_);
    return image_;
  }

 private:
  Figure whole_;
  Figure shown_;
  FigureRenderer renderer_;
  Image image_;
};

// The frame loop of every video: frames at t = k / fps, k = 0 .. floor(duration x fps), each
// drawn by draw(t, frame) at width x height (even), with a progress bar.
void write_frames(const std::filesystem::path& path, int width, int height, double duration,
                  const VideoOptions& options, const std::string& label,
                  const std::function<void(double t, Image& frame)>& draw) {
  const double fps = options.fps;
  const int frames = static_cast<int>(std::floor(duration * fps + 1e-9)) + 1;
  VideoWriter video(path, width, height, options);
  ProgressBar progress(label, static_cast<std::size_t>(frames));
  Image frame;
  for (int k = 0; k < frames; ++k) {
    draw(k / fps, frame);
    video.write(frame);
    progress.update(static_cast<std::size_t>(k + 1));
  }
  video.finish();
  progress.finish();
}

int even(int pixels) { return (pixels + 1) / 2 * 2; }

}  // namespace

void write_run_video(const std::filesystem::path& path, const mjModel& model,
                     const Figure& figure, double duration, const PoseFunction& pose,
                     const RunVideoSettings& settings) {
  check_video_input("write_run_video", figure, duration);

  // The scene's multisampling is a property of the model; a copy carries the override.
  mujoco_model::ModelPtr copy;
  const mjModel* shown_model = &model;
  if (settings.scene_samples && *settings.scene_samples != model.vis.quality.offsamples) {
    copy = mujoco_model::copy_model(model);
    copy->vis.quality.offsamples = *settings.scene_samples;
    shown_model = copy.get();
  }
  const mujoco_model::DataPtr data = mujoco_model::make_data(*shown_model);

  OffscreenContext context;
  SceneRenderer scene(context, *shown_model, settings.scene_width, settings.scene_height,
                      settings.scene_style);
  if (settings.camera) scene.set_camera(*settings.camera);
  GrowingFigure plots(figure, context, settings.plot_width, settings.plot_height,
                      settings.plot_style);

  Image scene_image;
  char clock[32];
  write_frames(path, even(settings.scene_width + settings.plot_width),
               even(std::max(settings.scene_height, settings.plot_height)), duration,
               settings.video, settings.progress_label, [&](double t, Image& frame) {
                 pose(t, *data);
                 mj_kinematics(shown_model, data.get());
                 mj_camlight(shown_model, data.get());
                 std::snprintf(clock, sizeof clock, "t = %.3f s", t);
                 scene.render(*data, scene_image, settings.show_time ? clock : nullptr);
                 compose_side_by_side(scene_image, plots.render(t), frame, {255, 255, 255});
               });
}

void write_figure_video(const std::filesystem::path& path, const Figure& figure, double duration,
                        const FigureVideoSettings& settings) {
  check_video_input("write_figure_video", figure, duration);
  OffscreenContext context;
  GrowingFigure plots(figure, context, even(settings.width), even(settings.height),
                      settings.style);
  write_frames(path, even(settings.width), even(settings.height), duration, settings.video,
               settings.progress_label,
               [&](double t, Image& frame) { frame = plots.render(t); });
}

}  // namespace tss::render
