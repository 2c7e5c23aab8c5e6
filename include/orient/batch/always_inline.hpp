// orient/batch/always_inline.hpp: ORIENT_BATCH_ALWAYS_INLINE, for the small functions a batch
// kernel's loop body is made of, and ORIENT_BATCH_UNROLLED, for its small loops over SIMD
// registers.
//
// A kernel vectorises only when everything its loop calls is inlined into it. GCC stops inlining
// once a translation unit has grown by --param inline-unit-growth, so in a large file (a program
// with many instantiations) the same kernel could stay scalar, calling `select` per element. The
// loop-body helpers of orient/batch/ are therefore forced inline on GCC and clang.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define ORIENT_BATCH_ALWAYS_INLINE [[gnu::always_inline]] inline
#else
#define ORIENT_BATCH_ALWAYS_INLINE inline
#endif

/// Placed before a loop of a few constant iterations over SIMD registers (the matrix element
/// groups of orient/batch/matrix_elements.hpp): unrolled completely at -O2 as at -O3. At -O2 GCC
/// kept such loops, with their arrays of vectors in memory: the array-of-structures quaternion →
/// matrix took 2.6× its -O3 time.
#if defined(__clang__)
#define ORIENT_BATCH_UNROLLED _Pragma("unroll")
#elif defined(__GNUC__)
#define ORIENT_BATCH_UNROLLED _Pragma("GCC unroll 16")
#else
#define ORIENT_BATCH_UNROLLED
#endif
