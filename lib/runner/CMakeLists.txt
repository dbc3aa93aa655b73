add_library(tss_runner filter_run.cpp run.cpp check.cpp run_figures.cpp figures.cpp output_folder.cpp phase_plane_figure.cpp)
tss_target_headers(tss_runner)
target_link_libraries(tss_runner PUBLIC tss_filter tss_scenario tss_io tss_simulation tss_render PRIVATE tss_mujoco_model)
