add_executable(tss_scenario_tests yaml_map_test.cpp filter_scenario_test.cpp manipulator_scenario_test.cpp)
target_link_libraries(tss_scenario_tests PRIVATE tss_scenario tss_io tss_test_scenario_files GTest::gtest_main)
target_include_directories(tss_scenario_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(tss_scenario_tests)

add_executable(tss_scenario_mutation_tests mutation_test.cpp)
target_link_libraries(tss_scenario_mutation_tests PRIVATE tss_runner tss_sweep GTest::gtest_main)
target_include_directories(tss_scenario_mutation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(tss_scenario_mutation_tests PRIVATE TSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                          $<$<BOOL:${TSS_SANITIZE}>:TSS_SANITIZED>)
gtest_discover_tests(tss_scenario_mutation_tests)
