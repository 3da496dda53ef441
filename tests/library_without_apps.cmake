# ctest: configure strata with STRATA_BUILD_APPS=OFF while the applications' dependencies cannot
# be found; it must succeed and define the library and none of the applications.
file(REMOVE_RECURSE ${BUILD})
execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${BUILD} -G ${GENERATOR} -DSTRATA_BUILD_APPS=OFF
          -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON -DCMAKE_DISABLE_FIND_PACKAGE_PNG=ON
          -DCMAKE_DISABLE_FIND_PACKAGE_ZLIB=ON -DCMAKE_DISABLE_FIND_PACKAGE_pybind11=ON
          -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON
  RESULT_VARIABLE failed OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(failed)
  message(FATAL_ERROR "STRATA_BUILD_APPS=OFF does not configure without the applications' "
                      "dependencies:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD} --target help OUTPUT_VARIABLE targets)
foreach(app strata_cli strata_app_common strata_render strata_quality strata_python strata_tests
            strata_bench)
  string(REGEX MATCH "(^|\n)${app}[: ]" found "${targets}")
  if(found)
    message(FATAL_ERROR "STRATA_BUILD_APPS=OFF still defines ${app}")
  endif()
endforeach()
string(REGEX MATCH "(^|\n)strata[: ]" library "${targets}")
if(NOT library)
  message(FATAL_ERROR "STRATA_BUILD_APPS=OFF defines no strata library target:\n${targets}")
endif()
file(REMOVE_RECURSE ${BUILD})
message(STATUS "the library configures alone")
