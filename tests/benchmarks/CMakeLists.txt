find_package(benchmark REQUIRED)

add_executable(tss_bench_filter bench_filter.cpp)
target_link_libraries(tss_bench_filter PRIVATE tss_filter tss_scenario benchmark::benchmark)
target_compile_definitions(tss_bench_filter PRIVATE TSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(tss_bench_manipulator bench_manipulator.cpp)
target_link_libraries(tss_bench_manipulator PRIVATE tss_simulation benchmark::benchmark)
target_compile_definitions(tss_bench_manipulator PRIVATE TSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(tss_bench_render bench_render.cpp)
target_link_libraries(tss_bench_render PRIVATE tss_render benchmark::benchmark)
target_compile_definitions(tss_bench_render PRIVATE
  TSS_RENDER_TEST_MODEL="${PROJECT_SOURCE_DIR}/models/render_test_arm.xml")

add_executable(tss_bench_scaling bench_scaling.cpp)
target_include_directories(tss_bench_scaling PRIVATE ${PROJECT_SOURCE_DIR}/tests/scaling)
target_link_libraries(tss_bench_scaling PRIVATE tss_scaling benchmark::benchmark)

add_executable(tss_bench_tss bench_tss.cpp)
target_link_libraries(tss_bench_tss PRIVATE tss_simulation benchmark::benchmark)
target_compile_definitions(tss_bench_tss PRIVATE TSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(tss_bench_csv bench_csv.cpp)
target_link_libraries(tss_bench_csv PRIVATE tss_io benchmark::benchmark)

add_executable(tss_bench_sweep bench_sweep.cpp)
target_link_libraries(tss_bench_sweep PRIVATE tss_sweep benchmark::benchmark)
target_compile_definitions(tss_bench_sweep PRIVATE TSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
