cmake_minimum_required(VERSION 3.20)
project(tss VERSION 0.1 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TSS_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TSS_BUILD_TESTS "Build the unit tests" ON)
option(TSS_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(TSS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(mujoco REQUIRED)

include(GNUInstallDirs)
add_subdirectory(lib)
add_subdirectory(app)

# `cmake --install`: the libraries and their headers, the tss program and a package config, so
# that another project builds against them with find_package(tss) (tests/install).
include(CMakePackageConfigHelpers)
set(TSS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tss)
install(EXPORT tssTargets NAMESPACE tss:: DESTINATION ${TSS_CMAKE_DIR})
configure_package_config_file(cmake/tssConfig.cmake.in ${PROJECT_BINARY_DIR}/tssConfig.cmake
                              INSTALL_DESTINATION ${TSS_CMAKE_DIR})
# 0.x: a minor version may change the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tssConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/tssConfig.cmake ${PROJECT_BINARY_DIR}/tssConfigVersion.cmake
        DESTINATION ${TSS_CMAKE_DIR})

if(TSS_BUILD_TESTS OR TSS_BUILD_BENCHMARKS)
  enable_testing()
  add_subdirectory(tests)
endif()
