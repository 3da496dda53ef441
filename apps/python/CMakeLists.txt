# strata for Python: the pybind11 module `strata._strata` and the pure-Python package around it
# (strata/__init__.py, strata/qmc.py), laid out in <build>/python so that
# PYTHONPATH=<build>/python /usr/bin/python3 -c "import strata" works from the build tree.
# Debian: pybind11-dev, python3-dev, python3-numpy (python3-scipy for strata.qmc, python3-pytest
# for the tests).
# Debian's interpreter, whatever else is on PATH: pybind11-dev and python3-numpy are installed for it.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(WARNING "The Python module is not built: it needs pybind11-dev and python3-dev "
                  "(tools/quickstart installs them); -DSTRATA_BUILD_PYTHON=OFF silences this.")
  return()
endif()
# The interpreter the module is built for: the tests run it.
set(STRATA_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "")

pybind11_add_module(strata_python MODULE module.cpp)
set_target_properties(strata_python PROPERTIES OUTPUT_NAME _strata
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/strata)
target_compile_options(strata_python PRIVATE -Wall -Wextra)
target_link_libraries(strata_python PRIVATE strata strata_app_common strata_render)

# The package's Python sources, its type stubs (checked by tests/python/test_typing.py with
# mypy --strict) and the PEP 561 marker that tells type checkers to read them.
set(strata_python_sources strata/__init__.py strata/qmc.py strata/dask.py strata/dask.pyi strata/__init__.pyi strata/qmc.pyi
    strata/_strata.pyi strata/py.typed)
foreach(file ${strata_python_sources})
  configure_file(${file} ${PROJECT_BINARY_DIR}/python/${file} COPYONLY)
endforeach()
# Package metadata beside the package (a dist-info directory, as pip would write), so that
# importlib.metadata.version("strata") is the project's version.
set(strata_dist_info strata-${PROJECT_VERSION}.dist-info)
configure_file(METADATA.in ${PROJECT_BINARY_DIR}/python/${strata_dist_info}/METADATA @ONLY)

# Installed into the prefix's site-packages for this Python: on Debian, lib/python3.X/
# dist-packages, which /usr/bin/python3 searches under /usr/local (the default prefix).
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
          "import sys; print(f'lib/python{sys.version_info[0]}.{sys.version_info[1]}/' + ('dist-packages' if 'dist-packages' in ''.join(sys.path) else 'site-packages'))"
  OUTPUT_VARIABLE STRATA_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
set(STRATA_PYTHON_INSTALL_DIR ${STRATA_PYTHON_SITE} CACHE STRING
    "Where cmake --install puts the strata Python package, relative to the prefix")
install(TARGETS strata_python LIBRARY DESTINATION ${STRATA_PYTHON_INSTALL_DIR}/strata
        COMPONENT python)
install(FILES ${strata_python_sources} DESTINATION ${STRATA_PYTHON_INSTALL_DIR}/strata
        COMPONENT python)
install(FILES ${PROJECT_BINARY_DIR}/python/${strata_dist_info}/METADATA
        DESTINATION ${STRATA_PYTHON_INSTALL_DIR}/${strata_dist_info} COMPONENT python)
