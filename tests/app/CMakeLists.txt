# The end-to-end tests read summary.json with a real JSON parser (tests only; the library writes
# its JSON itself).
find_package(nlohmann_json 3 REQUIRED)

add_executable(tss_cli_tests cli_test.cpp)
target_link_libraries(tss_cli_tests PRIVATE tss_io nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(tss_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(tss_cli_tests PRIVATE TSS_BINARY="$<TARGET_FILE:tss>" TSS_VERSION="${PROJECT_VERSION}")
add_dependencies(tss_cli_tests tss)
gtest_discover_tests(tss_cli_tests)

# Hostile inputs, each through the real binary under `timeout` (tests/app/hostile_input_test.cpp).
add_executable(tss_hostile_input_tests hostile_input_test.cpp)
target_link_libraries(tss_hostile_input_tests PRIVATE tss_io GTest::gtest_main)
target_include_directories(tss_hostile_input_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(tss_hostile_input_tests PRIVATE TSS_BINARY="$<TARGET_FILE:tss>")
add_dependencies(tss_hostile_input_tests tss)
# Some cases render (--video) with OSMesa: the same leak suppressions as above.
gtest_discover_tests(tss_hostile_input_tests PROPERTIES ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/support/lsan.supp")
