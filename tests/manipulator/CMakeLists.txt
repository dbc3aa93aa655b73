add_executable(tss_manipulator_tests
  test_models.cpp
  test_path.cpp
  test_sensor.cpp
  test_estimation.cpp
  test_control.cpp
  test_manipulator_scenario.cpp
  test_manipulator_run.cpp
  test_faults.cpp
  own_model_test.cpp
  test_disturbance.cpp
  scenario_files.cpp)
target_link_libraries(tss_manipulator_tests PRIVATE tss_simulation GTest::gtest_main)
target_compile_definitions(tss_manipulator_tests PRIVATE
  TSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tss_manipulator_tests)
