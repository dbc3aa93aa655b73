find_package(ZLIB REQUIRED)

# The figures of a trace, without the binary.
add_executable(tss_plots_tests filter_figures_test.cpp)
target_link_libraries(tss_plots_tests PRIVATE tss_plots GTest::gtest_main)
gtest_discover_tests(tss_plots_tests PROPERTIES ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/support/lsan.supp")

# `tss run --plots --video` and `tss figures` end to end, and the columns the figures are drawn from.
add_executable(tss_run_figures_tests run_figures_test.cpp)
target_link_libraries(tss_run_figures_tests PRIVATE tss_runner tss_plots ZLIB::ZLIB GTest::gtest_main)
target_include_directories(tss_run_figures_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(tss_run_figures_tests PRIVATE TSS_BINARY="$<TARGET_FILE:tss>"
  TSS_MODELS_DIR="${PROJECT_SOURCE_DIR}/models" TSS_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")
add_dependencies(tss_run_figures_tests tss)
# tss renders with OSMesa, whose few never-freed allocations LeakSanitizer would report.
gtest_discover_tests(tss_run_figures_tests PROPERTIES ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/support/lsan.supp")
