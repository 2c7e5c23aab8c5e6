// orient/batch/multiply_add.hpp: a·b + c for the batch kernels, fused where the target has FMA.
//
// orient's scalar functions round every operation on its own (README, "Floating-point
// contraction"). The batch kernels that call multiply_add instead take a·b + c in one fused
// operation (one rounding) where the target has FMA instructions (x86-64 with -mfma, which
// -march=x86-64-v3 and AVX2 machines' -march=native include; ARMv8): half the instructions of
// their polynomials, dot products and Newton steps. Their results then differ from the scalar
// path's by rounding only, within the bounds tests/batch_test.cpp asserts (compiled for such a
// target as its `(native)` copy). Where the target has no FMA instruction a·b + c is two roundings,
// as in the scalar path (std::fma there would be a slow library call).
#pragma once

#include "../quaternion.hpp"
#include "../scalar.hpp"
#include "always_inline.hpp"

#include <cmath>
#include <type_traits>

namespace orient::batch::detail {

/// Whether multiply_add fuses for T: float or double on a target with FMA instructions.
template<Scalar T>
inline constexpr bool multiply_add_fuses =
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA)
    std::is_same_v<T, float> || std::is_same_v<T, double>;
#else
    false;
#endif

/// a·b + c: std::fma where multiply_add_fuses<T> (GCC and clang vectorise it into FMA
/// instructions), a * b + c otherwise.
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE T multiply_add(const T& a, const T& b, const T& c) {
    if constexpr (multiply_add_fuses<T>)
        return std::fma(a, b, c);
    else
        return a * b + c;
}

/// |q|² summed in the order of orient::squared_norm (x, y, z, w), each step after the first one
/// multiply_add: the squared norm the batch nlerp and fast slerp normalise with.
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE T fused_squared_norm(const Quat<T>& q) {
    return multiply_add(q.w, q.w, multiply_add(q.z, q.z, multiply_add(q.y, q.y, q.x * q.x)));
}

} // namespace orient::batch::detail
