# control/controller_settings.hpp is the plain data a scenario reads (controller).
add_library(tss_control_settings INTERFACE)
tss_target_headers(tss_control_settings controller_settings.hpp)

add_library(tss_control inverse_dynamics_controller.cpp)
tss_target_headers(tss_control)
target_link_libraries(tss_control PUBLIC tss_control_settings tss_mujoco_model tss_path Eigen3::Eigen)
