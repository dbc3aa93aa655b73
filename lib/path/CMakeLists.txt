add_library(tss_path line_path.cpp spline_path.cpp cyclic_path.cpp chain_rule.cpp time_law.cpp scaled_time_law.cpp
                     parameter_source.cpp)
target_include_directories(tss_path PUBLIC ${PROJECT_SOURCE_DIR}/lib)
# filter/types.hpp (the bounds handed to the scaling filter) is header-only plain data.
target_link_libraries(tss_path PUBLIC Eigen3::Eigen)
