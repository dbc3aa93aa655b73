find_package(nlohmann_json 3 REQUIRED)

# Reading and expanding sweep files (library), and tss sweep end to end through the real binary,
# including plan/collect with GNU parallel (Debian package parallel, installed by scripts/setup.sh).
add_executable(tss_sweep_tests sweep_file_test.cpp sweep_run_test.cpp)
target_link_libraries(tss_sweep_tests PRIVATE tss_sweep nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(tss_sweep_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(tss_sweep_tests PRIVATE TSS_BINARY="$<TARGET_FILE:tss>"
                                                   TSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(tss_sweep_tests tss)
# tss renders the box plots with OSMesa: the same leak suppressions as the other render tests.
gtest_discover_tests(tss_sweep_tests PROPERTIES ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/support/lsan.supp")
