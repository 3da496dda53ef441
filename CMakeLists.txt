cmake_minimum_required(VERSION 3.25)
# The version is written once, in include/strata/version.hpp.
file(STRINGS include/strata/version.hpp strata_version_line
     REGEX "version_string = \"[0-9]+\\.[0-9]+\\.[0-9]+\"")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" strata_version "${strata_version_line}")
if(NOT strata_version)
  message(FATAL_ERROR "include/strata/version.hpp holds no version_string = \"X.Y.Z\"")
endif()
project(strata VERSION ${strata_version} LANGUAGES CXX
        DESCRIPTION "Stratified and low-discrepancy sample patterns for renderers")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# A renderer that adds strata as a subproject gets the library alone by default: tests and
# benchmarks are on only when strata is the top-level project.
option(STRATA_BUILD_APPS
       "Build the applications (CLI, quality report, renderer, Python): nlohmann-json, libpng, zlib"
       ON)
option(STRATA_BUILD_TESTS "Build the GoogleTest suite (needs the applications)" ${PROJECT_IS_TOP_LEVEL})
option(STRATA_BUILD_CLI "Build the strata command-line tool" ON)
option(STRATA_BUILD_BENCH "Build the Google Benchmark suite (strata_bench; needs the applications)"
       ${PROJECT_IS_TOP_LEVEL})
option(STRATA_BUILD_FUZZERS "Build the fuzz targets with libFuzzer (clang; see tools/fuzz)" OFF)
option(STRATA_BUILD_PYTHON "Build the Python module (pybind11-dev, python3-dev, python3-numpy)" ON)
if(NOT STRATA_BUILD_APPS)
  # The tests and benchmarks drive the applications (the CLI, the scene model): off with them.
  foreach(dependent STRATA_BUILD_TESTS STRATA_BUILD_BENCH STRATA_BUILD_CLI STRATA_BUILD_PYTHON
                    STRATA_BUILD_FUZZERS)
    set(${dependent} OFF)
  endforeach()
endif()

# The Python module is a shared object that links the static libraries: they are built
# position-independent (on x86-64 that costs nothing measurable: RIP-relative addressing).
if(STRATA_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(TBB 2021 REQUIRED)
include(cmake/strata_families.cmake)
add_subdirectory(kernels)

# The library: include/strata (the API) and src/ (reference, engine, dispatch, layout).  It needs
# oneTBB and nothing else; the applications' dependencies (nlohmann-json, libpng, zlib) stay in
# apps/.
add_library(strata
  ${STRATA_KERNEL_OBJECTS}
  ${STRATA_FAMILY_SOURCES}
  src/samplers/film_plan.cpp
  src/samplers/kernel_builder.cpp
  src/samplers/table.cpp
  src/prepared_film.cpp
  src/sequence_batch.cpp
  src/reference/sequences.cpp
  src/reference/affine_digit_scramble.cpp
  src/reference/sobol_samplers.cpp
  src/layout.cpp
  src/dispatch.cpp
  src/engine.cpp)
add_library(strata::strata ALIAS strata)
target_compile_features(strata PUBLIC cxx_std_20)
target_compile_options(strata PRIVATE -Wall -Wextra)
target_include_directories(strata
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR} ${STRATA_GENERATED_DIR})
target_link_libraries(strata PRIVATE TBB::tbb)
set_target_properties(strata PROPERTIES VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR} POSITION_INDEPENDENT_CODE ON)

# The users of the library: the strata command, the quality report, the example renderer.
if(STRATA_BUILD_APPS)
  add_subdirectory(apps)
  add_subdirectory(tools/blue_noise)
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
# pkg-config, for build systems other than CMake: relocatable (paths from the .pc file's place).
file(RELATIVE_PATH STRATA_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" STRATA_PC_TO_PREFIX "${STRATA_PC_TO_PREFIX}")
configure_file(cmake/strata.pc.in ${PROJECT_BINARY_DIR}/strata.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/strata.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/strata)

if(STRATA_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(STRATA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
