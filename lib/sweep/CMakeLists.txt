find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

add_library(tss_sweep sweep.cpp sweep_file.cpp table.cpp plots.cpp)
tss_target_headers(tss_sweep)
target_link_libraries(tss_sweep PUBLIC tss_runner tss_scenario tss_render tss_io yaml-cpp
                                PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
