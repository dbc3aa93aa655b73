add_library(tss_mujoco_model model_layout.cpp)
tss_target_headers(tss_mujoco_model)
target_link_libraries(tss_mujoco_model PUBLIC mujoco::mujoco)
