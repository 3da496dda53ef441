cmake_minimum_required(VERSION 3.25)
project(strata VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Stratified and low-discrepancy sample patterns for renderers")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STRATA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(STRATA_BUILD_CLI "Build the strata command-line tool" ON)
option(STRATA_BUILD_BENCH "Build the Google Benchmark suite (strata_bench)" ON)
option(STRATA_BUILD_FUZZERS "Build the fuzz targets with libFuzzer (clang; see tools/fuzz)" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(TBB 2021 REQUIRED)
# Scene files: nlohmann-json (Debian nlohmann-json3-dev), header-only and used only inside
# src/scene.cpp, so the installed package does not depend on it.
find_package(nlohmann_json 3 REQUIRED)
add_subdirectory(kernels)

add_library(strata
  ${STRATA_KERNEL_OBJECTS}
  src/prepared_film.cpp
  src/sequence_batch.cpp
  src/reference/sequences.cpp
  src/reference/pixel_samplers.cpp
  src/layout.cpp
  src/dispatch.cpp
  src/engine.cpp
  src/scene.cpp)
add_library(strata::strata ALIAS strata)
target_compile_features(strata PUBLIC cxx_std_20)
target_compile_options(strata PRIVATE -Wall -Wextra)
target_include_directories(strata
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(strata PRIVATE TBB::tbb $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
set_target_properties(strata PROPERTIES VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR} POSITION_INDEPENDENT_CODE ON)

# Sample-quality measurements (discrepancy, test integrands, the `strata quality` report):
# internal, used by the CLI and the tests.
add_library(strata_quality STATIC src/quality/discrepancy.cpp src/quality/integrands.cpp
            src/quality/report.cpp)
target_compile_options(strata_quality PRIVATE -Wall -Wextra)
target_include_directories(strata_quality PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(strata_quality PUBLIC strata TBB::tbb)

# The example renderer (strata render): PNG output through libpng (Debian libpng-dev), the
# standard PNG encoder, instead of a hand-written one.
find_package(PNG REQUIRED)
add_library(strata_render STATIC src/render/renderer.cpp)
target_compile_options(strata_render PRIVATE -Wall -Wextra)
target_include_directories(strata_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(strata_render PUBLIC strata TBB::tbb PRIVATE PNG::PNG)

# What the applications share: the one helper that creates files (exclusively, under random
# names, renamed into place under a lock) and JSON output through nlohmann-json.
add_library(strata_app_common STATIC apps/common/staged_file.cpp)
target_compile_options(strata_app_common PRIVATE -Wall -Wextra)
target_include_directories(strata_app_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_app_common PUBLIC nlohmann_json::nlohmann_json)

if(STRATA_BUILD_CLI)
  # The commands as a library (parsers and runners): the executable and the argument fuzzer.
  add_library(strata_cli_commands STATIC src/cli/main.cpp src/cli/generate.cpp
              src/cli/points.cpp src/cli/npy.cpp src/cli/arguments.cpp src/cli/verify.cpp
              src/cli/quality.cpp src/cli/render.cpp)
  target_compile_options(strata_cli_commands PRIVATE -Wall -Wextra)
  target_include_directories(strata_cli_commands PUBLIC ${PROJECT_SOURCE_DIR}/src)
  # zlib (Debian zlib1g-dev, pulled in by libpng-dev): the CRC-32 of the data in each sidecar.
  find_package(ZLIB REQUIRED)
  target_link_libraries(strata_cli_commands PUBLIC strata strata_quality strata_render
                        strata_app_common TBB::tbb ZLIB::ZLIB)
  add_executable(strata_cli src/cli/entry.cpp)
  set_target_properties(strata_cli PROPERTIES OUTPUT_NAME strata)
  target_link_libraries(strata_cli PRIVATE strata_cli_commands)
  # The figures of `strata quality` are drawn by this script (python3-matplotlib), found beside
  # the binary in the build tree and in share/strata once installed.
  configure_file(tools/plot_quality.py ${PROJECT_BINARY_DIR}/plot_quality.py COPYONLY)
  configure_file(tools/safe_write.py ${PROJECT_BINARY_DIR}/safe_write.py COPYONLY)
  install(TARGETS strata_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES tools/plot_quality.py tools/safe_write.py DESTINATION ${CMAKE_INSTALL_DATADIR}/strata)
endif()

# Package: exported targets, config and version files (find_package(strata)).
install(TARGETS strata EXPORT strataTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT strataTargets NAMESPACE strata:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/strata)
configure_package_config_file(cmake/strataConfig.cmake.in ${PROJECT_BINARY_DIR}/strataConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/strata)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/strataConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/strataConfig.cmake ${PROJECT_BINARY_DIR}/strataConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/strata)

if(STRATA_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(STRATA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
