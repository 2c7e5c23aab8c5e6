// orient/batch/square_root.hpp: square roots of a block of elements in place, for the batch
// kernels that take their square roots in a pass of their own (square_roots_in_place).
//
// Why a pass: std::sqrt may set errno, so GCC and clang (without -fno-math-errno, which a library
// cannot impose on its users) keep every std::sqrt of a loop scalar and do not vectorise the loop.
// Inside an element kernel the batch code therefore takes 1/√ by orient/batch/inverse_sqrt.hpp's
// Newton iteration (about fourteen multiplications and multiply-adds per element, on the pipes
// that carry the kernel's other arithmetic; within about 1 ulp, or std::sqrt's value with one
// more corrected step). A kernel that can leave its square roots to a loop of their own over a
// block takes them here instead: on x86 (SSE2 and up) the vector square root instruction, which
// runs in the divider beside the arithmetic of the kernel's other loops; elsewhere std::sqrt per
// element. Either way each is correctly rounded: std::sqrt's value.
// Measured (Zen 5, cycles per element from 64 to 256 elements, in-process minima): the batch
// quaternion → Euler kernel (one square root per element for its middle angle; float, structure
// of arrays), x86-64-v3 (AVX2, FMA) ZYX 10.7–10.8 → 9.7, ZXZ 10.4 → 9.4, -march=native (AVX-512)
// 6.1–6.2 → 5.7–5.9, a build without -march (its AVX2 form by runtime dispatch, 128-bit
// instructions) 15.0 → 14.2; double x86-64-v3 42.4–42.8 → 41.0. 128-bit instructions in an AVX
// build measured ZYX 10.0–10.1, so AVX builds take 256-bit ones.
#pragma once

#include "always_inline.hpp"

#include <cmath>
#include <cstddef>
#include <type_traits>

#if defined(__SSE2__) || defined(_M_X64) || (defined(_M_IX86_FP) && _M_IX86_FP >= 2)
#define ORIENT_BATCH_SQRT_SSE2 1
#include <immintrin.h>
#else
#define ORIENT_BATCH_SQRT_SSE2 0
#endif

namespace orient::batch::detail {

/// Whether square_roots_in_place takes the processor's vector square root (correctly rounded):
/// on x86 with SSE2, which every x86-64 processor has (256-bit instructions in AVX builds).
inline constexpr bool square_roots_by_instruction = ORIENT_BATCH_SQRT_SSE2 != 0;

/// x[e] = √x[e] for e in [0, m), float or double, each correctly rounded (std::sqrt's value: +0,
/// +∞ and NaN stay, a negative x[e] gives NaN), whatever its place in the array (the vector and
/// the single-element instructions round alike). No alignment required. Where not
/// square_roots_by_instruction, std::sqrt element by element (errno is set for negative x[e]).
template<class T>
ORIENT_BATCH_ALWAYS_INLINE void square_roots_in_place(T* x, std::size_t m) {
    static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>);
    std::size_t e = 0;
#if ORIENT_BATCH_SQRT_SSE2
    if constexpr (std::is_same_v<T, float>) {
#if defined(__AVX__)
        for (; e + 8 <= m; e += 8)
            _mm256_storeu_ps(x + e, _mm256_sqrt_ps(_mm256_loadu_ps(x + e)));
#endif
        for (; e + 4 <= m; e += 4)
            _mm_storeu_ps(x + e, _mm_sqrt_ps(_mm_loadu_ps(x + e)));
        for (; e < m; ++e)
            x[e] = _mm_cvtss_f32(_mm_sqrt_ss(_mm_set_ss(x[e])));
    } else {
#if defined(__AVX__)
        for (; e + 4 <= m; e += 4)
            _mm256_storeu_pd(x + e, _mm256_sqrt_pd(_mm256_loadu_pd(x + e)));
#endif
        for (; e + 2 <= m; e += 2)
            _mm_storeu_pd(x + e, _mm_sqrt_pd(_mm_loadu_pd(x + e)));
        for (; e < m; ++e)
            x[e] = _mm_cvtsd_f64(_mm_sqrt_sd(_mm_setzero_pd(), _mm_set_sd(x[e])));
    }
#else
    for (; e < m; ++e)
        x[e] = std::sqrt(x[e]);
#endif
}

} // namespace orient::batch::detail
