find_package(GTest REQUIRED)
include(GoogleTest)

# tests/<module>/ tests lib/<module> (docs/architecture.md#tests); tests/support holds what
# several areas share, tests/app the binary, the other folders the repository's checks;
# benchmarks live in tests/benchmarks.
set(TSS_TEST_AREAS support io schedule filter path scaling estimation sensor mujoco_model control scenario
                   simulation render plots app sweep docs architecture install)
foreach(area IN LISTS TSS_TEST_AREAS)
  if(TSS_BUILD_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
if(TSS_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()
