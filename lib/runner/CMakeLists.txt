add_library(tss_runner filter_run.cpp run.cpp check.cpp figures.cpp output_folder.cpp)
tss_target_headers(tss_runner)
target_link_libraries(tss_runner PUBLIC tss_filter tss_scenario tss_io tss_simulation PRIVATE tss_plots tss_render)
