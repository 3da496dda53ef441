# The applications: users of libstrata, not part of it.  Their headers are included as
# "common/...", "quality/...", "render/...", "cli/..." (this folder is their include root).

# Scene files (apps/render) and JSON output: nlohmann-json (Debian nlohmann-json3-dev), a
# maintained parser with exact errors and a SAX interface for the structure checks.
find_package(nlohmann_json 3 REQUIRED)

# What the applications share: the one helper that creates files (exclusively, under random
# names, renamed into place under a lock) and JSON output.
add_library(strata_app_common STATIC common/staged_file.cpp common/points.cpp)
target_compile_options(strata_app_common PRIVATE -Wall -Wextra)
target_include_directories(strata_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(strata_app_common PUBLIC strata TBB::tbb nlohmann_json::nlohmann_json)

# Sample-quality measurements (discrepancy, test integrands, the `strata quality` report).
add_library(strata_quality STATIC quality/discrepancy.cpp quality/integrands.cpp
            quality/path_dimensions.cpp
            quality/report.cpp quality/spectrum.cpp)
target_compile_options(strata_quality PRIVATE -Wall -Wextra)
target_include_directories(strata_quality PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(strata_quality PUBLIC strata TBB::tbb)

# The example renderer (strata render) and its scene model: PNG output through libpng (Debian
# libpng-dev), the standard PNG encoder, instead of a hand-written one.
find_package(PNG REQUIRED)
add_library(strata_render STATIC render/scene.cpp render/renderer.cpp render/path_tracer.cpp)
target_compile_options(strata_render PRIVATE -Wall -Wextra)
target_include_directories(strata_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(strata_render PUBLIC strata TBB::tbb PRIVATE strata_app_common
                      nlohmann_json::nlohmann_json PNG::PNG)
# The quality report traces a path-traced scene beside its analytic integrands.
target_link_libraries(strata_quality PUBLIC strata_render)

# The commands as a library (parsers and runners): the executable and the argument fuzzer.
add_library(strata_cli_commands STATIC cli/main.cpp cli/generate.cpp cli/points.cpp cli/draw.cpp cli/trace.cpp cli/npy.cpp
            cli/arguments.cpp cli/verify.cpp cli/quality.cpp cli/render.cpp)
target_compile_options(strata_cli_commands PRIVATE -Wall -Wextra)
target_include_directories(strata_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# zlib (Debian zlib1g-dev, pulled in by libpng-dev): the CRC-32 of the data in each sidecar.
find_package(ZLIB REQUIRED)
target_link_libraries(strata_cli_commands PUBLIC strata strata_quality strata_render
                      strata_app_common TBB::tbb ZLIB::ZLIB)

if(STRATA_BUILD_CLI)
  add_executable(strata_cli cli/entry.cpp)
  set_target_properties(strata_cli PROPERTIES OUTPUT_NAME strata RUNTIME_OUTPUT_DIRECTORY
                        ${PROJECT_BINARY_DIR})
  target_link_libraries(strata_cli PRIVATE strata_cli_commands)
  # The figures of `strata quality` are drawn by this script (python3-matplotlib), found beside
  # the binary in the build tree and in share/strata once installed.
  configure_file(${PROJECT_SOURCE_DIR}/tools/plot_quality.py ${PROJECT_BINARY_DIR}/plot_quality.py
                 COPYONLY)
  configure_file(${PROJECT_SOURCE_DIR}/tools/safe_write.py ${PROJECT_BINARY_DIR}/safe_write.py
                 COPYONLY)
  install(TARGETS strata_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${PROJECT_SOURCE_DIR}/tools/plot_quality.py ${PROJECT_SOURCE_DIR}/tools/safe_write.py
          DESTINATION ${CMAKE_INSTALL_DATADIR}/strata)
endif()

# strata for Python (pybind11): a user of the library like the CLI.
if(STRATA_BUILD_PYTHON)
  add_subdirectory(python)
endif()
