# The optimality oracle (docs/filter.md#optimality-oracle): minimum samples to reach a reference, by GLPK LPs.
# Include it as "support/oracle.hpp".
find_library(GLPK_LIBRARY glpk REQUIRED)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)

add_library(tss_test_oracle STATIC oracle.cpp)
target_include_directories(tss_test_oracle PUBLIC ${PROJECT_SOURCE_DIR}/tests
                                           PRIVATE ${GLPK_INCLUDE_DIR})
target_link_libraries(tss_test_oracle PUBLIC tss_filter_types PRIVATE ${GLPK_LIBRARY})

add_executable(tss_test_oracle_tests test_oracle.cpp)
target_link_libraries(tss_test_oracle_tests PRIVATE tss_test_oracle GTest::gtest_main)
gtest_discover_tests(tss_test_oracle_tests)

# The fastest uniform slow-down of a time law (simulation/uniform_slowdown.hpp).
add_executable(tss_test_topp_tests uniform_slowdown_test.cpp)
target_link_libraries(tss_test_topp_tests PRIVATE tss_simulation GTest::gtest_main)
target_compile_definitions(tss_test_topp_tests PRIVATE TSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tss_test_topp_tests PROPERTIES TIMEOUT 300)
