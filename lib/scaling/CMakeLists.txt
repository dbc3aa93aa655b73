# scaling/scaling_settings.hpp is the plain data a scenario reads (scaling_options).
add_library(tss_scaling_settings INTERFACE)
tss_target_headers(tss_scaling_settings scaling_settings.hpp)

add_library(tss_scaling joint_limits.cpp torque_model.cpp speed_cap.cpp sliding_extremes.cpp bounds_estimator.cpp path_dynamics.cpp speed_profile.cpp feedback_reserve.cpp
                        trajectory_scaling_system.cpp profile_scaling_system.cpp toppra.cpp feedback_response.cpp)
tss_target_headers(tss_scaling)
find_package(Threads REQUIRED)
target_link_libraries(tss_scaling PUBLIC tss_scaling_settings tss_schedule tss_path tss_filter Eigen3::Eigen
                      PRIVATE Threads::Threads)
