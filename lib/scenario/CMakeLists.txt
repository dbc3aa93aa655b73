add_library(tss_scenario yaml_map.cpp common.cpp filter_scenario.cpp manipulator_scenario.cpp scenario.cpp)
tss_target_headers(tss_scenario)
# The settings of the other modules are plain data (INTERFACE targets); the joint limits are
# read into the TSS's own scaling::JointLimits and checked as the TSS will (tss_scaling).
# Reading a manipulator scenario builds its path, and loads the MuJoCo model and checks its
# layout as the controller will.
target_link_libraries(tss_scenario
  PUBLIC tss_io tss_schedule yaml-cpp tss_filter_types tss_path tss_scaling tss_estimation_settings tss_sensor_settings
         tss_control_settings mujoco::mujoco Eigen3::Eigen
  PRIVATE tss_mujoco_model)
