find_package(ZLIB REQUIRED)

add_executable(tss_render_tests
  image_test.cpp png_test.cpp axis_ticks_test.cpp decimate_test.cpp scene_renderer_test.cpp
  figure_renderer_test.cpp video_writer_test.cpp progress_bar_test.cpp run_video_test.cpp)
target_link_libraries(tss_render_tests PRIVATE tss_render tss_control ZLIB::ZLIB GTest::gtest_main)
target_include_directories(tss_render_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(tss_render_tests PRIVATE
  TSS_RENDER_TEST_MODEL="${PROJECT_SOURCE_DIR}/models/render_test_arm.xml")
gtest_discover_tests(tss_render_tests PROPERTIES ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/support/lsan.supp")
