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
// Runtime dispatch (x86-64 built without AVX2, by GCC or clang; off with
// -DORIENT_BATCH_NO_RUNTIME_DISPATCH): each angle kernel is also compiled for AVX2 and FMA, as one
// function with everything it calls inlined (call_with_avx2: the attributes target("avx2,fma")
// and flatten), and runs so when the processor has both (cpu_has_avx2_fma, asked once). So a
// default build (what a Debian package or a program built without -march gets) runs the
// vectorised kernels on the processors that can, and on baseline x86-64 processors the scalar
// conversions element by element (bit for bit theirs), as before. Values: the kernels' own,
// within their bounds of the scalar results (the tests check both ways); with FMA the compiler
// may contract multiply-adds where the build allows it (see README, "Floating-point
// contraction"), as in a -march build.
#pragma once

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

#if !defined(ORIENT_BATCH_NO_RUNTIME_DISPATCH) && (defined(__GNUC__) || defined(__clang__)) &&     \
    defined(__x86_64__) && !defined(__AVX2__)
#define ORIENT_BATCH_RUNTIME_DISPATCH 1
#else
#define ORIENT_BATCH_RUNTIME_DISPATCH 0
#endif

/// Whether the angle kernels are also compiled for AVX2 and chosen at run time (file comment).
inline constexpr bool runtime_dispatch = ORIENT_BATCH_RUNTIME_DISPATCH != 0;

/// Whether this processor runs AVX2 and FMA instructions (the C runtime's answer, which includes
/// the operating system's support for the AVX registers); asked once per program. false where
/// there is no runtime dispatch.
inline bool cpu_has_avx2_fma() {
#if ORIENT_BATCH_RUNTIME_DISPATCH
    static const bool has = [] {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    }();
    return has;
#else
    return false;
#endif
}

/// The scalar types for which the batch angle conversions' kernels are compiled: those of
/// angle_kernels_vectorise, and float and double where there is runtime dispatch.
template<class T>
inline constexpr bool angle_kernels_compiled =
    (std::is_same_v<T, float> || std::is_same_v<T, double>)&&(target_vectorises_angle_kernels ||
                                                              runtime_dispatch);

/// Whether the batch angle conversions run their kernels for T in this program: where they
/// vectorise on the compilation target, or by runtime dispatch on a processor with AVX2 and FMA
/// (otherwise they call the scalar conversions element by element).
template<class T>
inline bool angle_kernels_run() {
    if constexpr (angle_kernels_vectorise<T>)
        return true;
    else if constexpr (angle_kernels_compiled<T>)
        return cpu_has_avx2_fma();
    else
        return false;
}

#if ORIENT_BATCH_RUNTIME_DISPATCH
/// kernel(args...) compiled for AVX2 and FMA: the kernel's body and all it calls inlined here
/// (flatten), so that the compiler vectorises its loop with 256-bit vectors. Call only where
/// cpu_has_avx2_fma().
template<class Kernel, class... Args>
[[gnu::target("avx2,fma"), gnu::flatten]] inline auto call_with_avx2(const Kernel& kernel,
                                                                     Args... args) {
    return kernel(args...);
}
#endif

/// kernel(args...), an angle kernel's loop over a block (args: pointers and counts): compiled for
/// AVX2 and FMA where there is runtime dispatch and the processor has them, else as compiled.
template<class Kernel, class... Args>
inline auto call_angle_kernel(const Kernel& kernel, Args... args) {
#if ORIENT_BATCH_RUNTIME_DISPATCH
    if (cpu_has_avx2_fma()) return call_with_avx2(kernel, args...);
#endif
    return kernel(args...);
}

} // namespace orient::batch::detail
