find_package(GTest REQUIRED)
include(GoogleTest)

# Each area of tests has its own folder; benchmarks live in tests/benchmarks.
set(TSS_TEST_AREAS support schedule path filter io scenario manipulator scaling render plots app sweep docs architecture install)
foreach(area IN LISTS TSS_TEST_AREAS)
  if(TSS_BUILD_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
if(TSS_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()
