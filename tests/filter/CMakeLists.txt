add_executable(tss_filter_tests zm2002_filter_test.cpp)
target_link_libraries(tss_filter_tests PRIVATE tss_filter GTest::gtest_main)
gtest_discover_tests(tss_filter_tests)

# The optimality comparison needs the GLPK oracle of tests/support.
add_executable(tss_filter_optimality_tests optimality_test.cpp)
target_link_libraries(tss_filter_optimality_tests PRIVATE tss_filter tss_test_oracle GTest::gtest_main)
gtest_discover_tests(tss_filter_optimality_tests PROPERTIES TIMEOUT 600)

add_executable(tss_filter_property_tests properties_test.cpp)
target_link_libraries(tss_filter_property_tests PRIVATE tss_filter GTest::gtest_main)
gtest_discover_tests(tss_filter_property_tests PROPERTIES TIMEOUT 600)

# The fast path against the full decision, bit for bit.
add_executable(tss_filter_fast_path_tests fast_path_test.cpp)
target_link_libraries(tss_filter_fast_path_tests PRIVATE tss_filter GTest::gtest_main)
target_include_directories(tss_filter_fast_path_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
if(TSS_SANITIZE)
  target_compile_definitions(tss_filter_fast_path_tests PRIVATE TSS_NO_MALLOC_COUNT)  # ASan has its own malloc
endif()
gtest_discover_tests(tss_filter_fast_path_tests PROPERTIES TIMEOUT 600)
