add_library(tss_path line_path.cpp spline_path.cpp cyclic_path.cpp chain_rule.cpp time_law.cpp scaled_time_law.cpp
                     parameter_source.cpp)
tss_target_headers(tss_path)
target_link_libraries(tss_path PUBLIC Eigen3::Eigen)
