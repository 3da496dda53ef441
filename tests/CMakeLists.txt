find_package(GTest 1.12 REQUIRED)
include(GoogleTest)

# Exact rational oracles (radical inverse, folded radical inverse) use GMP: independent of the
# code under test and exact, unlike long double.
find_path(GMPXX_INCLUDE_DIR gmpxx.h REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(GMPXX_LIBRARY gmpxx REQUIRED)

add_executable(strata_tests
  test_convert.cpp
  test_sequences.cpp
  test_radical_inverse.cpp
  test_digit_scramble.cpp
  test_hash.cpp
  test_samplers.cpp
  test_engine.cpp
  test_kernels.cpp
  test_cli.cpp
  test_quality.cpp
  test_scene.cpp
  test_boundaries.cpp
  test_hostile_cli.cpp
  test_nothing_lost.cpp
  test_sobol.cpp
  test_sobol_samplers.cpp
  test_draws.cpp
  test_blue_noise.cpp
  test_frames.cpp
  test_ray_batches.cpp
  test_lattice.cpp
  test_pmj.cpp
  test_cli_draw.cpp
  test_path_tracer.cpp
  test_statistics.cpp)
target_compile_options(strata_tests PRIVATE -Wall -Wextra)
target_include_directories(strata_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR} ${STRATA_GENERATED_DIR}
                           ${GMPXX_INCLUDE_DIR})
find_package(ZLIB REQUIRED)
target_link_libraries(strata_tests PRIVATE strata strata_quality strata_render strata_app_common
                      strata_blue_noise_optimizer
                      TBB::tbb ZLIB::ZLIB GTest::gtest_main
                      ${GMPXX_LIBRARY} ${GMP_LIBRARY})
target_compile_definitions(strata_tests PRIVATE
  STRATA_CLI_PATH="$<TARGET_FILE:strata_cli>" STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  STRATA_BINARY_DIR="${PROJECT_BINARY_DIR}" STRATA_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(strata_tests strata_cli)
gtest_discover_tests(strata_tests DISCOVERY_MODE PRE_TEST)

# Package test: install to a temporary prefix, then build and run a consumer with find_package.
# A fresh prefix each time, so that files an older build installed cannot hide a change.
add_test(NAME package_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${PROJECT_BINARY_DIR}/_install)
set_tests_properties(package_clean PROPERTIES FIXTURES_SETUP strata_install_prefix)
add_test(NAME package_install
         COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${PROJECT_BINARY_DIR}/_install)
set_tests_properties(package_install PROPERTIES FIXTURES_REQUIRED strata_install_prefix)
set_tests_properties(package_install PROPERTIES FIXTURES_SETUP strata_installed)
add_test(NAME package_consumer
         COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${PROJECT_BINARY_DIR}/consumer
                 --build-generator ${CMAKE_GENERATOR}
                 --build-options -DCMAKE_PREFIX_PATH=${PROJECT_BINARY_DIR}/_install
                                 -DCMAKE_BUILD_TYPE=Release
                 --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure)
set_tests_properties(package_consumer PROPERTIES FIXTURES_REQUIRED strata_installed)
add_test(NAME package_dependencies
         COMMAND ${CMAKE_COMMAND} -DPREFIX=${PROJECT_BINARY_DIR}/_install
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package_dependencies.cmake)
set_tests_properties(package_dependencies PROPERTIES FIXTURES_REQUIRED strata_installed)
# pkg-config: the installed strata.pc compiles and links the same consumer (Debian pkg-config).
add_test(NAME package_pkg_config
         COMMAND ${CMAKE_COMMAND} -DPREFIX=${PROJECT_BINARY_DIR}/_install
                 -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -DCXX=${CMAKE_CXX_COMPILER}
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer/main.cpp
                 -DOUT=${PROJECT_BINARY_DIR}/pkg_config_consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package_pkg_config.cmake)
set_tests_properties(package_pkg_config PROPERTIES FIXTURES_REQUIRED strata_installed)
# The library alone: STRATA_BUILD_APPS=OFF configures with nlohmann-json, libpng and zlib made
# unfindable, and defines no application target (the library's sources are the ones this build
# compiles; configuring is the part that could reach for an application's dependency).
add_test(NAME library_without_apps
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DBUILD=${PROJECT_BINARY_DIR}/library_only -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/library_without_apps.cmake)
# Sobol' against scipy's own generator (the same direction numbers), when Debian's scipy is here.
execute_process(COMMAND /usr/bin/python3 -c "import scipy.stats" RESULT_VARIABLE strata_no_scipy
                OUTPUT_QUIET ERROR_QUIET)
if(strata_no_scipy EQUAL 0)
  add_test(NAME sobol_matches_scipy
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sobol_matches_scipy.py
                   $<TARGET_FILE:strata_cli>)
else()
  message(STATUS "python3-scipy not found: the sobol_matches_scipy test is left out")
endif()
add_subdirectory(fuzz)

# The Python binding (pytest, Debian python3-pytest): films and points bit-identical to the CLI's
# files, scipy's engine contract, errors, threads.
if(TARGET strata_python)
  add_test(NAME python_binding
           COMMAND ${STRATA_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_binding PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;STRATA_CLI=$<TARGET_FILE:strata_cli>;STRATA_SOURCE_DIR=${PROJECT_SOURCE_DIR};STRATA_PROJECT_VERSION=${PROJECT_VERSION}")
  # cmake --install puts the package into the prefix's site-packages: import it from there.
  set(strata_site ${PROJECT_BINARY_DIR}/_install/${STRATA_PYTHON_INSTALL_DIR})
  add_test(NAME python_installed
           COMMAND ${STRATA_PYTHON_EXECUTABLE} -c
                   "import strata, sys; assert strata.__file__.startswith(sys.argv[1]), strata.__file__; a = strata.Film(sampler='sobol', width=4, height=2, spp=4, lens=True).generate(); assert a.shape == (2, 4, 4, 4) and a.max() < 1; print(strata.__file__)"
                   ${strata_site})
  set_tests_properties(python_installed PROPERTIES ENVIRONMENT "PYTHONPATH=${strata_site}"
                       FIXTURES_REQUIRED strata_installed)
endif()
