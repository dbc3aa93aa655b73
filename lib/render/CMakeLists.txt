find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_package(ZLIB REQUIRED)

add_library(tss_render
  offscreen_context.cpp image.cpp png.cpp scene_renderer.cpp axis_ticks.cpp decimate.cpp
  figure.cpp figure_renderer.cpp video_writer.cpp progress_bar.cpp
  run_video.cpp)
tss_target_headers(tss_render)
target_link_libraries(tss_render PUBLIC tss_io mujoco::mujoco PRIVATE tss_mujoco_model ${OSMESA_LIBRARY} ZLIB::ZLIB)
