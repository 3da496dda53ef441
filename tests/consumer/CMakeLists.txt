# A program that uses an installed strata exactly as a renderer would.
cmake_minimum_required(VERSION 3.25)
project(strata_consumer LANGUAGES CXX)
find_package(strata 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE strata::strata)
enable_testing()
add_test(NAME consumer_runs COMMAND consumer)
