# The Kalman filters on readings of the sensor.
add_executable(tss_estimation_tests joint_state_estimator_test.cpp)
target_link_libraries(tss_estimation_tests PRIVATE tss_estimation tss_sensor GTest::gtest_main)
gtest_discover_tests(tss_estimation_tests)
