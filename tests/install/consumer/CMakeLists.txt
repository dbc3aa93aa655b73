# A program outside the project, built against the installed package only.
cmake_minimum_required(VERSION 3.20)
project(tss_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(tss 0.1 REQUIRED)

add_executable(tss_consumer main.cpp)
target_link_libraries(tss_consumer PRIVATE tss::filter)
