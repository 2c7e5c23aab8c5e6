// orient/batch/vector_target.hpp: whether the compilation target's vector instructions carry the
// batch angle kernels (axis-angle, rotation-vector and Euler conversions), and where they do not,
// the kernels compiled for AVX2 and chosen at run time.
//
// Those kernels are branch-free: every choice is a bit-mask select on 64-bit lanes (double, and
// float evaluated in double), which needs a 64-bit vector comparison. Baseline x86-64 (SSE2, no
// -march) has none, so GCC keeps the kernels' loops scalar there, and a scalar loop that computes
// both sides of every choice is slower than the scalar conversions (measured, 8192 elements,
// float / double: batch to_euler 124 / 128 ns per element against the scalar loop's 47 / 73).
// With SSE4.1 (-march=x86-64-v2) and up, and on other architectures, the kernels run (measured:
// 2–5× the scalar loop from x86-64-v2 on, 4–13× with -march=native on an AVX-512 machine).
//
// Built for x86-64 without AVX2, the kernels also run compiled for AVX2 where the processor has
// it (orient/batch/dispatch.hpp); the scalar conversions element by element remain the path of
// baseline x86-64 processors without AVX2.
#pragma once

#include "dispatch.hpp"

#include <type_traits>

namespace orient::batch::detail {

#if (defined(__x86_64__) || defined(_M_X64) || defined(__i386__)) && !defined(__SSE4_1__) &&       \
    !defined(__AVX__)
inline constexpr bool target_vectorises_angle_kernels = false;
#else
inline constexpr bool target_vectorises_angle_kernels = true;
#endif

/// The scalar types whose angle-kernel code (orient's branch-free atan2 and sincos in their
/// select forms) vectorises on this target: float and double, where
/// target_vectorises_angle_kernels. The batch angle conversions run their kernels for these
/// types, and the scalar Euler conversions evaluate their independent atan2 (and, for float,
/// sin and cos) in lanes.
template<class T>
inline constexpr bool angle_kernels_vectorise =
    (std::is_same_v<T, float> || std::is_same_v<T, double>)&&target_vectorises_angle_kernels;

/// The scalar types for which the batch angle conversions' kernels are compiled: those of
/// angle_kernels_vectorise, and float and double where there is runtime dispatch.
template<class T>
inline constexpr bool angle_kernels_compiled =
    (std::is_same_v<T, float> || std::is_same_v<T, double>)&&(target_vectorises_angle_kernels ||
                                                              runtime_dispatch);

/// Whether the batch angle conversions run their kernels for T in this program: where they
/// vectorise on the compilation target, or by runtime dispatch on a processor with AVX2
/// (otherwise they call the scalar conversions element by element).
template<class T>
inline bool angle_kernels_run() {
    if constexpr (angle_kernels_vectorise<T>)
        return true;
    else if constexpr (angle_kernels_compiled<T>)
        return cpu_has_avx2();
    else
        return false;
}

} // namespace orient::batch::detail
