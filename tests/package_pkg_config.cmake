# ctest: build and run the consumer with nothing but `pkg-config --cflags --libs strata` from the
# installed prefix (PREFIX/LIBDIR/pkgconfig/strata.pc).
find_program(PKG_CONFIG pkg-config REQUIRED)
set(ENV{PKG_CONFIG_PATH} "${PREFIX}/${LIBDIR}/pkgconfig")
execute_process(COMMAND ${PKG_CONFIG} --cflags --libs strata OUTPUT_VARIABLE flags
                RESULT_VARIABLE failed OUTPUT_STRIP_TRAILING_WHITESPACE)
if(failed)
  message(FATAL_ERROR "pkg-config --cflags --libs strata failed under ${PREFIX}")
endif()
# The include directory must be the prefix's own (not another strata found elsewhere).
string(REGEX MATCH "-I([^ ]*/include)" include_flag "${flags}")
file(REAL_PATH "${CMAKE_MATCH_1}" include_dir)
file(REAL_PATH "${PREFIX}/include" expected_dir)
if(NOT include_dir STREQUAL expected_dir)
  message(FATAL_ERROR "strata.pc's -I is not ${expected_dir}: ${flags}")
endif()
separate_arguments(flag_list UNIX_COMMAND "${flags}")
execute_process(COMMAND ${CXX} -std=c++20 -O1 ${SOURCE} -o ${OUT} ${flag_list}
                RESULT_VARIABLE failed ERROR_VARIABLE errors)
if(failed)
  message(FATAL_ERROR "the consumer does not build with ${flags}:\n${errors}")
endif()
execute_process(COMMAND ${OUT} RESULT_VARIABLE failed OUTPUT_VARIABLE said)
if(failed)
  message(FATAL_ERROR "the consumer built with pkg-config fails: ${said}")
endif()
message(STATUS "pkg-config: ${flags}; the consumer says: ${said}")
