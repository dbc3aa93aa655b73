add_executable(tss_simulation_tests
  manipulator_run_test.cpp faults_test.cpp own_model_test.cpp torque_disturbance_test.cpp holding_torque_test.cpp
  feedback_share_test.cpp path_dynamics_table_test.cpp)
target_link_libraries(tss_simulation_tests PRIVATE tss_simulation tss_test_scenario_files GTest::gtest_main)
gtest_discover_tests(tss_simulation_tests)

# The fastest uniform slow-down of a time law (simulation/uniform_slowdown.hpp): closed-loop runs,
# so a program of its own with a longer timeout.
add_executable(tss_simulation_uniform_slowdown_tests uniform_slowdown_test.cpp)
target_link_libraries(tss_simulation_uniform_slowdown_tests PRIVATE tss_simulation GTest::gtest_main)
target_compile_definitions(tss_simulation_uniform_slowdown_tests PRIVATE TSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tss_simulation_uniform_slowdown_tests PROPERTIES TIMEOUT 300)
