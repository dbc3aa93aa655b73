add_library(tss_simulation position_sensor.cpp plant.cpp closed_loop.cpp manipulator_run.cpp
                           trajectory_scaling.cpp feedback_share.cpp)
target_include_directories(tss_simulation PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(tss_simulation PUBLIC tss_scenario tss_control tss_scaling tss_estimation tss_path tss_io
                                            mujoco::mujoco Eigen3::Eigen)
