find_package(Threads REQUIRED)
add_library(tss_simulation plant.cpp closed_loop.cpp manipulator_run.cpp controller_dynamics.cpp
                           trajectory_scaling.cpp feedback_share.cpp holding_torque.cpp torque_disturbance.cpp uniform_slowdown.cpp
                           phase_plane.cpp)
tss_target_headers(tss_simulation)
target_link_libraries(tss_simulation PUBLIC tss_scenario tss_control tss_scaling tss_estimation tss_sensor tss_path tss_io
                                            tss_mujoco_model mujoco::mujoco Eigen3::Eigen
                                     PRIVATE Threads::Threads)
