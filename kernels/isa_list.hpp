// SPDX-License-Identifier: MIT
// The ISAs strata compiles its kernels for, best first: the one list.  CMake reads it
// (kernels/CMakeLists.txt: one translation unit per line, with these flags, and the tag
// hierarchy); the dispatch registry expands it (src/dispatch.cpp: the CPU test, the entry
// points); the tests run every ISA of the registry.  Each line is
//   STRATA_ISA(name, xsimd architecture, parent, "description", "compiler flags", "CPU features")
// name:        the namespace of its kernels, its folder kernels/<name>/ (whose primitives.hpp, if
//              any, overloads the parent's), and its spelling for --isa and STRATA_ISA; it must
//              match strata::isa_kind (include/strata/isa.hpp), which src/dispatch.cpp checks.
// parent:      the ISA whose primitives it falls back to (generic: the portable ones).
// CPU features: names of __builtin_cpu_supports, all of which the CPU must have.
// Keep one line per ISA: CMake reads the file line by line.
// clang-format off
STRATA_ISA(avx512icl, xsimd::avx512bw, avx512, "AVX-512BW + GFNI + VBMI (Ice Lake / Zen 4 class): 16 lanes, GFNI bit reversal", "-mavx512f -mavx512cd -mavx512dq -mavx512bw -mavx512vl -mgfni -mavx512vbmi", "avx512f avx512bw avx512dq avx512vl avx512cd gfni avx512vbmi")
STRATA_ISA(avx512, xsimd::avx512bw, avx2, "AVX-512F/BW/DQ/VL/CD: 16 lanes, masked tail stores", "-mavx512f -mavx512cd -mavx512dq -mavx512bw -mavx512vl", "avx512f avx512bw avx512dq avx512vl avx512cd")
STRATA_ISA(avx2, xsimd::avx2, sse4_2, "AVX2: 8 lanes", "-mavx2", "avx2")
STRATA_ISA(sse4_2, xsimd::sse4_2, generic, "SSE4.2: 4 lanes", "-msse4.2", "sse4.2")
// clang-format on
