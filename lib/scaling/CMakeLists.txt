add_library(tss_scaling joint_limits.cpp torque_model.cpp speed_cap.cpp bounds_estimator.cpp path_dynamics.cpp speed_profile.cpp
                        trajectory_scaling_system.cpp profile_scaling_system.cpp)
target_include_directories(tss_scaling PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(tss_scaling PUBLIC tss_path tss_filter Eigen3::Eigen)
