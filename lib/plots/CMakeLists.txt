add_library(tss_plots
  columns.cpp style.cpp filter_figures.cpp manipulator_figures.cpp run_plots.cpp thesis_figures.cpp
  phase_plane_figure.cpp)
tss_target_headers(tss_plots)
target_link_libraries(tss_plots PUBLIC tss_render tss_scenario tss_simulation tss_io PRIVATE tss_mujoco_model)
