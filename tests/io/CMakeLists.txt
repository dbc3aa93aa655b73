add_executable(tss_io_tests
  trace_compare_test.cpp
  trace_csv_test.cpp
  atomic_file_test.cpp
  json_test.cpp
  csv_writer_test.cpp
  output_error_test.cpp
  threaded_trace_sink_test.cpp)
target_link_libraries(tss_io_tests PRIVATE tss_io GTest::gtest_main)
target_include_directories(tss_io_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(tss_io_tests)
