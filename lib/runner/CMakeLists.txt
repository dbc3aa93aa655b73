add_library(tss_runner filter_run.cpp run.cpp check.cpp run_figures.cpp figures.cpp output_folder.cpp)
target_include_directories(tss_runner PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(tss_runner PUBLIC tss_filter tss_scenario tss_io tss_simulation tss_render)
