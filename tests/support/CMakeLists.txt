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

# References for the Trajectory Scaling System: time-optimal path parameterisation (TOPP-RA) and
# the fastest uniform slow-down of a time law. Include as "support/toppra.hpp" and
# "support/uniform_slowdown.hpp".
add_library(tss_test_topp STATIC toppra.cpp uniform_slowdown.cpp)
target_include_directories(tss_test_topp PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(tss_test_topp PUBLIC tss_simulation tss_scenario tss_path tss_scaling Eigen3::Eigen)

add_executable(tss_test_topp_tests toppra_test.cpp uniform_slowdown_test.cpp)
target_link_libraries(tss_test_topp_tests PRIVATE tss_test_topp tss_control GTest::gtest_main)
target_compile_definitions(tss_test_topp_tests PRIVATE TSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tss_test_topp_tests PROPERTIES TIMEOUT 300)

# Both TSS methods against the oracle and the fastest uniform slow-down on every scenario pair:
# a printed table, sanity assertions only.
add_executable(tss_time_optimality_tests time_optimality_test.cpp)
target_link_libraries(tss_time_optimality_tests PRIVATE tss_test_topp tss_simulation tss_runner GTest::gtest_main)
target_compile_definitions(tss_time_optimality_tests PRIVATE TSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tss_time_optimality_tests PROPERTIES TIMEOUT 600)
