// Clones of a vector loop for the widest units the processor has (files built with
// -ffp-contract=off, src/CMakeLists.txt, so that every clone rounds alike).
#pragma once

#if defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define ASBAL_LANE_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define ASBAL_LANE_CLONES
#endif
// Inlining everything a clone calls, so that it runs in the clone's vector units (GCC; clang refuses
// flatten beside target_clones and is only the fuzzers' compiler here).
#if defined(__GNUC__) && !defined(__clang__)
#define ASBAL_LANE_FLATTEN __attribute__((flatten))
#else
#define ASBAL_LANE_FLATTEN
#endif
