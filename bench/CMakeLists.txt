find_package(benchmark 1.7 REQUIRED)
add_executable(strata_bench bench_generate.cpp bench_sequence.cpp)
target_compile_options(strata_bench PRIVATE -Wall -Wextra)
target_link_libraries(strata_bench PRIVATE strata benchmark::benchmark TBB::tbb)
