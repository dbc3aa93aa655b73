add_executable(tss_scaling_tests
  joint_limits_test.cpp
  speed_cap_test.cpp
  sliding_extremes_test.cpp
  torque_model_test.cpp
  bounds_estimator_test.cpp
  path_dynamics_test.cpp
  profile_disturbance_test.cpp
  feedback_response_test.cpp)
target_link_libraries(tss_scaling_tests PRIVATE tss_scaling GTest::gtest_main)
gtest_discover_tests(tss_scaling_tests)

# Interposes malloc to count allocations, so it is a program of its own; not with the
# sanitizers, whose own malloc it would bypass.
if(NOT TSS_SANITIZE)
  add_executable(tss_scaling_allocation_tests no_allocation_test.cpp)
  target_link_libraries(tss_scaling_allocation_tests PRIVATE tss_scaling GTest::gtest_main)
  target_include_directories(tss_scaling_allocation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(tss_scaling_allocation_tests)
endif()

# The estimator in the loop with the jerk-limited filter of lib/filter.
add_executable(tss_scaling_loop_tests closed_loop_test.cpp)
target_link_libraries(tss_scaling_loop_tests PRIVATE tss_scaling tss_filter GTest::gtest_main)
gtest_discover_tests(tss_scaling_loop_tests)

# The TSS in the closed loop on both simulated arms, every sample of every scenario pair.
add_executable(tss_scaling_run_tests tss_runs_test.cpp)
target_link_libraries(tss_scaling_run_tests PRIVATE tss_simulation tss_runner tss_test_scenario_files GTest::gtest_main)
target_compile_definitions(tss_scaling_run_tests PRIVATE TSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tss_scaling_run_tests PROPERTIES TIMEOUT 300)

# The profile TSS on 210 seeded random splines over the three arms (long: not under the sanitizers).
add_executable(tss_scaling_random_path_tests random_paths_test.cpp)
target_link_libraries(tss_scaling_random_path_tests PRIVATE tss_simulation GTest::gtest_main)
target_compile_definitions(tss_scaling_random_path_tests PRIVATE TSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tss_scaling_random_path_tests PROPERTIES TIMEOUT 600)

# The TOPP-RA reference (scaling/toppra.hpp) on exact 1-DOF cases, two-link arms and random paths.
add_executable(tss_scaling_toppra_tests toppra_test.cpp)
target_link_libraries(tss_scaling_toppra_tests PRIVATE tss_simulation GTest::gtest_main)
target_include_directories(tss_scaling_toppra_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(tss_scaling_toppra_tests PRIVATE TSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tss_scaling_toppra_tests PROPERTIES TIMEOUT 300)

# Both TSS methods against the oracle and the fastest uniform slow-down on every scenario pair:
# a printed table, sanity assertions only.
add_executable(tss_time_optimality_tests time_optimality_test.cpp)
target_link_libraries(tss_time_optimality_tests PRIVATE tss_simulation tss_runner GTest::gtest_main)
target_compile_definitions(tss_time_optimality_tests PRIVATE TSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tss_time_optimality_tests PROPERTIES TIMEOUT 600)
