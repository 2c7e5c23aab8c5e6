// orient/batch/dispatch.hpp: runtime dispatch of the batch kernels to AVX2 in builds without it.
//
// A program built for x86-64 without -march (what a Debian package, or a CMake Release build
// with default flags, gets) vectorises the batch kernels with SSE2 at most; the processors it
// runs on mostly have AVX2 (Intel from 2013, AMD from 2015). So where the build lacks AVX2
// (x86-64, GCC or clang), each kernel's loop over a chunk or block of float or double elements
// is also compiled for AVX2, as one function with everything it calls inlined (call_with_avx2:
// the attributes target("avx2") and flatten, so that the compiler vectorises it with 256-bit
// vectors), and call_kernel runs that form when the processor has AVX2 (cpu_has_avx2: the C
// runtime's answer, which includes the operating system's support for the AVX registers, asked
// once per program). Other processors run the kernels as compiled. Off with
// -DORIENT_BATCH_NO_RUNTIME_DISPATCH; nothing to do on other compilers and architectures, or in
// a build with AVX2 (-march=x86-64-v3, or -march=native on such a machine).
//
// Values: the same operations in the same order, and no FMA in the AVX2 form (the compiler
// cannot fuse there even where the build allows contraction; GCC 12 fused the quaternion
// product's multiply-adds in a target("avx2,fma") form although -ffp-contract=off was given),
// so the kernels that run in SSE2 builds give the same bits either way (tests/batch_test.cpp
// checks them bit for bit against the scalar functions where they evaluate the same formula).
// The batch angle conversions' kernels run only in this form on baseline x86-64 (elsewhere the
// scalar conversions: orient/batch/vector_target.hpp); the tests check them against the scalar
// conversions within their bounds, with and without the dispatch.
#pragma once

#include "always_inline.hpp"

#include <array>
#include <cstddef>
#include <type_traits>

namespace orient::batch::detail {

#if !defined(ORIENT_BATCH_NO_RUNTIME_DISPATCH) && (defined(__GNUC__) || defined(__clang__)) &&     \
    defined(__x86_64__) && !defined(__AVX2__)
#define ORIENT_BATCH_RUNTIME_DISPATCH 1
#else
#define ORIENT_BATCH_RUNTIME_DISPATCH 0
#endif

/// Whether the batch kernels are also compiled for AVX2 and chosen at run time (file comment).
inline constexpr bool runtime_dispatch = ORIENT_BATCH_RUNTIME_DISPATCH != 0;

/// Whether this processor runs AVX2 instructions, with the operating system's support for their
/// registers; asked once per program. false where there is no runtime dispatch.
inline bool cpu_has_avx2() {
#if ORIENT_BATCH_RUNTIME_DISPATCH
    static const bool has = [] {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") != 0;
    }();
    return has;
#else
    return false;
#endif
}

#if ORIENT_BATCH_RUNTIME_DISPATCH
// clang reports the kernel loops it was asked to vectorise and could not (-Wpass-failed) at the
// function they are inlined into, here; off for it, as around the batch headers' own code
// (orient/batch/loop.hpp, ORIENT_BATCH_DIAGNOSTICS_BEGIN).
#if defined(__clang__)
#pragma clang diagnostic push
#pragma clang diagnostic ignored "-Wpass-failed"
#endif
/// kernel(args...) compiled for AVX2: the kernel's body and all it calls inlined here (flatten).
/// Call only where cpu_has_avx2().
template<class Kernel, class... Args>
[[gnu::target("avx2"), gnu::flatten]] inline auto call_with_avx2(const Kernel& kernel,
                                                                 Args... args) {
    return kernel(args...);
}
#if defined(__clang__)
#pragma clang diagnostic pop
#endif
#endif

/// A kernel that call_kernel runs as compiled, without an AVX2 form: for the loops of scalar
/// code per element that measured slower so (the accurate slerp in double: 40 → 52 ns per
/// element at N = 65,536, its library calls of acos and sin taken from AVX2 code).
template<class Kernel>
struct AsCompiled {
    Kernel kernel;
    template<class... Args>
    auto operator()(Args... args) const {
        return kernel(args...);
    }
};

/// kernel, or AsCompiled{kernel} when not Dispatch.
template<bool Dispatch, class Kernel>
auto dispatched_if(const Kernel& kernel) {
    if constexpr (Dispatch)
        return kernel;
    else
        return AsCompiled<Kernel>{kernel};
}

/// Whether kernels over T have an AVX2 form: float and double where there is runtime dispatch
/// (the types the kernels vectorise; for others, such as Boost.Multiprecision's, flattening a
/// kernel would inline all their arithmetic into one function, for nothing).
template<class T>
inline constexpr bool dispatched_type = runtime_dispatch &&
                                        (std::is_same_v<T, float> || std::is_same_v<T, double>);

/// kernel(args...), a batch kernel's loop over a chunk or block of elements of scalar type T
/// (args: pointers and counts): compiled for AVX2 where dispatched_type<T> and the processor has
/// it, else as compiled.
template<class T, class Kernel, class... Args>
ORIENT_BATCH_ALWAYS_INLINE auto call_kernel(const Kernel& kernel, Args... args) {
#if ORIENT_BATCH_RUNTIME_DISPATCH
    if constexpr (dispatched_type<T>)
        if (cpu_has_avx2()) return call_with_avx2(kernel, args...);
#endif
    return kernel(args...);
}

/// An AsCompiled kernel: as compiled.
template<class T, class Kernel, class... Args>
ORIENT_BATCH_ALWAYS_INLINE auto call_kernel(const AsCompiled<Kernel>& kernel, Args... args) {
    return kernel(args...);
}

/// The scalar type of an output element of run_writing (orient/batch/streaming_stores.hpp): T
/// for T itself and for orient's element types (Quat<T>, Vec3<T>, Mat3<T>, ...), and for
/// std::array<T, N>.
template<class X>
struct ScalarOf {
    using type = X;
};
template<template<class> class Element, class T>
struct ScalarOf<Element<T>> {
    using type = T;
};
template<class T, std::size_t N>
struct ScalarOf<std::array<T, N>> {
    using type = T;
};
template<class X>
using scalar_of = typename ScalarOf<X>::type;

} // namespace orient::batch::detail
