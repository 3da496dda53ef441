# One OBJECT library per ISA, each compiled with that ISA's flags only.  xsimd stays private to
# these objects: nothing of it reaches the exported interface.
find_package(xsimd 8.1 REQUIRED)
if(NOT TARGET xtl)
  # Debian's xsimd 8.1 names an `xtl` link dependency it never defines; it is header-only here.
  add_library(xtl INTERFACE IMPORTED)
endif()

set(STRATA_ISA_FLAGS_sse4_2 -msse4.2)
set(STRATA_ISA_FLAGS_avx2 -mavx2)
set(STRATA_ISA_FLAGS_avx512 -mavx512f -mavx512cd -mavx512dq -mavx512bw -mavx512vl)
set(STRATA_ISA_FLAGS_avx512icl -mavx512f -mavx512cd -mavx512dq -mavx512bw -mavx512vl -mgfni
    -mavx512vbmi)

# Sanitizer builds lower this: instrumented -O3 xsimd bodies take minutes per translation unit.
set(STRATA_KERNEL_OPT -O3 CACHE STRING "Optimization flag of the kernel translation units")
# Extra flags for the kernel translation units only (tools/sanitize: which sanitizers apply).
set(STRATA_KERNEL_EXTRA_FLAGS "" CACHE STRING "Extra compile flags of the kernel translation units")
separate_arguments(strata_kernel_extra UNIX_COMMAND "${STRATA_KERNEL_EXTRA_FLAGS}")

set(STRATA_KERNEL_OBJECTS "")
foreach(isa sse4_2 avx2 avx512 avx512icl)
  add_library(strata_kernels_${isa} OBJECT ${isa}/kernels.cpp)
  # -O3 in every build type: it is worth about 30 % on the pixel kernels here, and g++ 12
  # cannot compile xsimd's AVX-512 select at -O0 anyway (Debug).  g++ 12 reports false
  # (maybe-)uninitialized warnings inside its own avx512fintrin.h (__Y), so those are off here.
  target_compile_options(strata_kernels_${isa} PRIVATE ${STRATA_ISA_FLAGS_${isa}} ${STRATA_KERNEL_OPT} -Wall
                         -Wextra -Wno-maybe-uninitialized -Wno-uninitialized ${strata_kernel_extra})
  target_include_directories(strata_kernels_${isa} PRIVATE ${PROJECT_SOURCE_DIR}
                             ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/include ${STRATA_GENERATED_DIR})
  target_link_libraries(strata_kernels_${isa} PRIVATE xsimd)
  set_target_properties(strata_kernels_${isa} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  list(APPEND STRATA_KERNEL_OBJECTS $<TARGET_OBJECTS:strata_kernels_${isa}>)
endforeach()
set(STRATA_KERNEL_OBJECTS ${STRATA_KERNEL_OBJECTS} PARENT_SCOPE)
