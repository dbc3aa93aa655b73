# The optimality oracle (docs/filter.md#optimality-oracle): minimum samples to reach a reference, by GLPK LPs.
# Include it as "support/oracle.hpp".
find_library(GLPK_LIBRARY glpk REQUIRED)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)

add_library(tss_test_oracle STATIC oracle.cpp)
target_include_directories(tss_test_oracle PUBLIC ${PROJECT_SOURCE_DIR}/tests
                                           PRIVATE ${GLPK_INCLUDE_DIR})
target_link_libraries(tss_test_oracle PUBLIC tss_filter_types PRIVATE ${GLPK_LIBRARY})

add_executable(tss_test_oracle_tests oracle_test.cpp)
target_link_libraries(tss_test_oracle_tests PRIVATE tss_test_oracle GTest::gtest_main)
gtest_discover_tests(tss_test_oracle_tests)

# Manipulator scenario text and files for the tests of scenario, control, mujoco_model and
# simulation. Include it as "support/scenario_files.hpp".
add_library(tss_test_scenario_files STATIC scenario_files.cpp)
target_include_directories(tss_test_scenario_files PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(tss_test_scenario_files PUBLIC tss_scenario tss_io GTest::gtest)
target_compile_definitions(tss_test_scenario_files PRIVATE TSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
