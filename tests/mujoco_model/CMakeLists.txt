# The models of models/ against independent computations, through the glue and the controller.
add_executable(tss_mujoco_model_tests models_test.cpp)
target_link_libraries(tss_mujoco_model_tests PRIVATE tss_mujoco_model tss_control tss_test_scenario_files
                                                     GTest::gtest_main)
gtest_discover_tests(tss_mujoco_model_tests)
