# estimation/kalman_settings.hpp is the plain data a scenario reads (estimator).
add_library(tss_estimation_settings INTERFACE)
tss_target_headers(tss_estimation_settings kalman_settings.hpp)

add_library(tss_estimation joint_kalman_filter.cpp joint_state_estimator.cpp)
tss_target_headers(tss_estimation)
target_link_libraries(tss_estimation PUBLIC tss_estimation_settings Eigen3::Eigen)
