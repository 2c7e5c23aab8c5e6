// orient/batch/inverse_sqrt.hpp: 1/√x in a form the compiler vectorises.
//
// std::sqrt sets errno for negative input, so without -fno-math-errno GCC and clang keep a branch
// around every sqrt call and will not vectorise a loop that has one. For float and double this
// computes 1/√x from the classic exponent-halving first guess (bit pattern, relative error below
// 3.5 %) refined by Newton's iteration y ← y·(3/2 − x y²/2), which takes a relative error e to
// about 1.5·e² (3.5 % → 1.8e−3 → 4.6e−6 → 3.2e−11 → 1.5e−21): two steps for float, three for
// double, then one more in the residual form y ← y + y·(1/2 − x y²/2), which leaves the result
// within 1 ulp of the correctly rounded 1/√x (one more step before it measured no closer: every
// float in [1, 4), where the error pattern repeats, and 2·10⁷ random doubles there were within
// 1 ulp of it either way; tests/batch_test.cpp measures it).
// Only multiplications, additions and integer operations: no branch, no call. Where the target
// has FMA, each step's x y²/2 is subtracted in a fused operation (orient/batch/multiply_add.hpp).
// Precondition: x normal and positive (callers select the result away elsewhere: for zero,
// subnormal, infinite or NaN x the value is meaningless but finite-time and harmless).
// Other scalar types use 1 / sqrt(x) (they are not vectorised anyway).
#pragma once

#include "../scalar.hpp"
#include "always_inline.hpp"
#include "multiply_add.hpp"

#include <bit>
#include <cstdint>
#include <type_traits>

namespace orient::batch::detail {

template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE T inverse_sqrt(const T& x) {
    if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
        using Bits = orient::detail::BitsOf<T>;
        constexpr Bits magic =
            std::is_same_v<T, float> ? Bits(0x5f375a86u) : Bits(0x5fe6eb50c7b537a9ull);
        constexpr int steps = std::is_same_v<T, float> ? 2 : 3;
        T y = std::bit_cast<T>(static_cast<Bits>(magic - (std::bit_cast<Bits>(x) >> 1)));
        const T half_x = T(0.5) * x;
        // 3/2 − (x/2)·y·y as (−(x/2)·y)·y + 3/2: the same bits unfused (negation is exact).
        for (int k = 0; k < steps; ++k)
            y = y * multiply_add(-half_x * y, y, T(1.5));
        return multiply_add(y, multiply_add(-half_x * y, y, T(0.5)), y);
    } else {
        using std::sqrt;
        return T(1) / sqrt(x);
    }
}

} // namespace orient::batch::detail
