// orient/batch/select.hpp: a branch-free choice between two values, for the batch kernels.
//
// `c ? a : b` in a loop body is a branch until the compiler if-converts it, and GCC will not
// if-convert when it has first sunk the computation of a or b into the branch (it does, when
// only one side needs the value) and, without AVX-512's masked arithmetic, may not evaluate
// floating-point work speculatively (-ftrapping-math). Selecting on the bit patterns with a mask
// is plain integer arithmetic on values already computed: nothing to sink, nothing to speculate,
// and the loop vectorises on SSE2 and AVX2 as well.
#pragma once

#include "../scalar.hpp"
#include "always_inline.hpp"

#include <bit>
#include <cstdint>
#include <type_traits>

namespace orient::batch::detail {

/// c ? a : b, bit for bit (signed zeros and NaN payloads kept), without a branch.
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE T select(bool c, const T& a, const T& b) {
    if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
        using Bits = orient::detail::BitsOf<T>;
        const Bits mask = Bits(0) - static_cast<Bits>(c); // all ones when c
        return std::bit_cast<T>(
            static_cast<Bits>((std::bit_cast<Bits>(a) & mask) | (std::bit_cast<Bits>(b) & ~mask)));
    } else {
        return c ? a : b;
    }
}

} // namespace orient::batch::detail
