# Fuzz targets.  With clang and -DSTRATA_BUILD_FUZZERS=ON (tools/fuzz) they link libFuzzer;
# otherwise each is built with replay_main.cpp and ctest replays its seed corpus and every kept
# regression input, so a crash once found stays a test.
set(STRATA_FUZZ_TARGETS arguments scene kernels)
set(fuzz_sources_arguments fuzz_arguments.cpp)
set(fuzz_sources_scene fuzz_scene.cpp)
set(fuzz_sources_kernels fuzz_kernels.cpp)

foreach(target ${STRATA_FUZZ_TARGETS})
  if(STRATA_BUILD_FUZZERS)
    add_executable(fuzz_${target} ${fuzz_sources_${target}})
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${target} ${fuzz_sources_${target}} replay_main.cpp)
    add_test(NAME fuzz_replay_${target}
             COMMAND fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  endif()
  target_compile_options(fuzz_${target} PRIVATE -Wall -Wextra)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/src ${STRATA_GENERATED_DIR})
  target_link_libraries(fuzz_${target} PRIVATE strata strata_render TBB::tbb)
endforeach()
# The argument fuzzer drives the real command parsers (the CLI's own library).
target_link_libraries(fuzz_arguments PRIVATE strata_cli_commands)
