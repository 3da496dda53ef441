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
option(STRATA_BUILD_PYTHON "Build the Python module (pybind11-dev, python3-dev, python3-numpy)" ON)

# The Python module is a shared object that links the static libraries: they are built
# position-independent (on x86-64 that costs nothing measurable: RIP-relative addressing).
if(STRATA_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(TBB 2021 REQUIRED)
add_subdirectory(kernels)

# The library: include/strata (the API) and src/ (reference, engine, dispatch, layout).  It needs
# oneTBB and nothing else; the applications' dependencies (nlohmann-json, libpng, zlib) stay in
# apps/.
add_library(strata
  ${STRATA_KERNEL_OBJECTS}
  src/prepared_film.cpp
  src/sequence_batch.cpp
  src/reference/sequences.cpp
  src/reference/affine_digit_scramble.cpp
  src/reference/pixel_samplers.cpp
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
  PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(strata PRIVATE TBB::tbb)
set_target_properties(strata PROPERTIES VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR} POSITION_INDEPENDENT_CODE ON)

# The users of the library: the strata command, the quality report, the example renderer.
add_subdirectory(apps)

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
