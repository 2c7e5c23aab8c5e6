// orient/detail/sincos.hpp: sin and cos of one argument together, for float and double, written
// without branches, table lookups or library calls so that a loop over elements (the batch
// kernels) vectorises with SSE4.1, AVX2 and AVX-512.
//
// Method. x is taken as |x| (sin is odd: its sign bit is xor-ed back at the end, so
// sin(±0) = ±0), k = round(|x|·2/π) by the add-and-subtract of 1.5·2^52, and the quadrant k mod 4
// is read from that sum's low bits. Then r = |x| − k·π/2 by Cody–Waite reduction: π/2 =
// C1 + C2 + C3 + C4, where C1, C2, C3 have at most 32 significant bits (so k·C1, k·C2, k·C3
// are exact for k < 2^21) and C4 is the rest rounded to double (π/2 to 2^−150). |x| − k·C1 is
// exact (Sterbenz); the other parts are subtracted
// - double: in two-sums, so r is the unevaluated sum r + r_lo (error below 2^−126 for
//   |x| ≤ 2^21). The closest any double in that range comes to a multiple of π/2 is 2^−60.5
//   (x = 45.553093477052…, 6411027962775774·2^−47, found by scanning every k < 2^21), so r is
//   exact to 2^−66 relative. sin(r + r_lo) = r + (r·p(r²) + r_lo·(1 − r²/2)) and
//   cos(r + r_lo) = 1 − r²/2 + r⁴·q(r²) − r·r_lo, the Taylor series to r¹⁷ and r¹⁸
//   (truncation below 2^−58 relative on |r| ≤ π/4 + ε), with r² formed exactly (Dekker's
//   split) and 1 − r²/2 as the exact sum of two parts: within 0.76 ulp measured (the test's
//   bound is 0.8; tests/sincos_test.cpp, against a 50-digit reference; glibc's: 0.56). The
//   largest errors are at |r| near π/4, where the roundings of r³·p(r²) add to the final one.
// - float: in double, from the float argument (C3 rounded to double: π/2 to 2^−116), and the
//   Taylor series to r¹¹ / r¹² in double (truncation below 2^−36 relative), rounded once to
//   float: correctly rounded except within 2^−12 ulp of a tie, i.e. within 0.5 ulp plus 2^−12 ulp
//   (measured: 0.5 ulp). The closest float of |x| ≤ 2^21 to a multiple of π/2 is 2^−27.8 away
//   (x = 252.898208…), so r is exact to 2^−60 relative.
// Valid range: |x| ≤ 2^21 (sincos_reduces(x)); within it every result is as above. Outside it
// (larger |x|, ±∞, NaN) the values are unspecified (finite, or NaN for non-finite x), never UB:
// the batch kernels test sincos_reduces after their vector loop and recompute those elements
// with std::sin and std::cos.
#pragma once

#include "atan2.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace orient::detail {

/// sin x and cos x.
template<class T>
struct SinCos {
    T sin, cos;
};

/// The arguments sincos reduces exactly: |x| ≤ 2^21 (false for ±∞ and NaN).
template<class T>
ORIENT_BATCH_ALWAYS_INLINE bool sincos_reduces(T x) {
    return std::fabs(x) <= T(0x1p+21);
}

namespace sincos_parts {
/// π/2 = c1 + c2 + c3 + c4 (c1..c3: at most 32 significant bits each), and c3 + c4 rounded.
inline constexpr double c1 = 0x1.921fb544p+0, c2 = 0x1.0b4611ap-34, c3 = 0x1.898cc516p-64,
                        c4 = 0x1.01b839a25204ap-96, c34 = 0x1.898cc51701b84p-64;
inline constexpr double two_over_pi = 0x1.45f306dc9c883p-1;
inline constexpr double round_magic = 0x1.8p+52; // 1.5·2^52: adding it rounds to an integer

/// k = round(a·2/π) for 0 ≤ a ≤ 2^21, as a double, and k mod 4 in the low bits of `bits`.
ORIENT_BATCH_ALWAYS_INLINE double quadrant(double a, std::uint64_t& bits) {
    const double t = a * two_over_pi + round_magic;
    bits = std::bit_cast<std::uint64_t>(t);
    return t - round_magic;
}

/// (s, c) = (sin r, cos r) of the reduced argument, placed in quadrant `bits` (k mod 4 in the low
/// bits) and sin given the sign of x: sin x = (−1)^⌊k/2⌋·(k odd ? c : s), cos x =
/// (−1)^⌊(k+1)/2⌋·(k odd ? s : c).
template<bool Vector, class T>
ORIENT_BATCH_ALWAYS_INLINE SinCos<T> place(T s, T c, std::uint64_t bits, T x) {
    using B = BitsOf<T>;
    constexpr int top = 8 * sizeof(T) - 1;
    const bool odd = (bits & 1) != 0;
    const T ps = atan2_pick<Vector, T>(odd, c, s), pc = atan2_pick<Vector, T>(odd, s, c);
    const B sin_sign = (static_cast<B>(bits >> 1) << top) ^ (std::bit_cast<B>(x) & (B(1) << top));
    const B cos_sign = static_cast<B>((bits + 1) >> 1) << top;
    return {std::bit_cast<T>(static_cast<B>(std::bit_cast<B>(ps) ^ sin_sign)),
            std::bit_cast<T>(static_cast<B>(std::bit_cast<B>(pc) ^ cos_sign))};
}
} // namespace sincos_parts

/// sin x and cos x for float, computed in double and rounded once (see the file comment).
/// Precondition for a meaningful result: sincos_reduces(x). Vector: written for a loop to be
/// vectorised (atan2_pick); the same value.
template<bool Vector = false>
ORIENT_BATCH_ALWAYS_INLINE SinCos<float> sincos_float(float x) {
    using namespace sincos_parts;
    const double a = std::fabs(double(x));
    std::uint64_t bits;
    const double k = quadrant(a, bits);
    const double r = ((a - k * c1) - k * c2) - k * c34; // the first difference is exact
    const double z = r * r;
    const double s =
        r + r * z *
                (-1.0 / 6 +
                 z * (1.0 / 120 + z * (-1.0 / 5040 + z * (1.0 / 362880 + z * (-1.0 / 39916800)))));
    const double c =
        1.0 - 0.5 * z +
        z * z *
            (1.0 / 24 +
             z * (-1.0 / 720 + z * (1.0 / 40320 + z * (-1.0 / 3628800 + z * (1.0 / 479001600)))));
    const SinCos<double> p = place<Vector>(s, c, bits, double(x));
    return {static_cast<float>(p.sin), static_cast<float>(p.cos)};
}

/// sin x and cos x for double (see the file comment): within 0.76 ulp measured. Precondition for
/// a meaningful result: sincos_reduces(x). Vector: written for a loop to be vectorised; the same
/// value.
template<bool Vector = false>
ORIENT_BATCH_ALWAYS_INLINE SinCos<double> sincos_double(double x) {
    using namespace sincos_parts;
    const double a = std::fabs(x);
    std::uint64_t bits;
    const double k = quadrant(a, bits);
    // r + r_lo = a − k·(c1 + c2 + c3 + c4): exact first difference, then two-sums.
    const double r1 = a - k * c1;
    const double p2 = -(k * c2), h1 = r1 + p2;
    const double b1 = h1 - r1, e1 = (r1 - (h1 - b1)) + (p2 - b1);
    const double p3 = -(k * c3), h2 = h1 + p3;
    const double b2 = h2 - h1, e2 = (h1 - (h2 - b2)) + (p3 - b2);
    const double l = (e1 + e2) - k * c4;
    const double r = h2 + l, r_lo = l - (r - h2); // |h2| ≥ |l| (|r| ≥ 2^−60.5 in range)
    // z = r² as z + z_lo exactly (r = r_h + r_l, halves of 26 and 27 bits).
    const double z = r * r;
    const double r_h = clear_low_bits(r, 27), r_l = r - r_h;
    const double z_lo = ((r_h * r_h - z) + 2.0 * (r_h * r_l)) + r_l * r_l;
    // sin(r + r_lo) = r + r³·(−1/6 + r²·P(r²)) + r_lo·(1 − r²/2).
    const double sc =
        -1.0 / 6 +
        z * (1.0 / 120 + z * (-1.0 / 5040 +
                              z * (1.0 / 362880 + z * (-1.0 / 39916800 +
                                                       z * (1.0 / 6227020800 +
                                                            z * (-1.0 / 1307674368000 +
                                                                 z * (1.0 / 355687428096000)))))));
    const double s = r + ((r * z) * sc + r_lo * (1.0 - 0.5 * z));
    const double cq =
        1.0 / 24 +
        z * (-1.0 / 720 +
             z * (1.0 / 40320 +
                  z * (-1.0 / 3628800 +
                       z * (1.0 / 479001600 +
                            z * (-1.0 / 87178291200 +
                                 z * (1.0 / 20922789888000 + z * (-1.0 / 6402373705728000)))))));
    // 1 − z/2 as w + tail exactly (z/2 ≤ 0.31), then the small terms.
    const double hz = 0.5 * z, w = 1.0 - hz, tail = (1.0 - w) - hz;
    const double c = w + ((tail - 0.5 * z_lo) + (z * z * cq - r * r_lo));
    return place<Vector>(s, c, bits, x);
}

/// sin x and cos x for T = float or double (sincos_float, sincos_double). Precondition for a
/// meaningful result: sincos_reduces(x); outside it the values are unspecified (see the file
/// comment). Vector: written for a loop to be vectorised.
template<class T, bool Vector = false>
ORIENT_BATCH_ALWAYS_INLINE SinCos<T> sincos(T x) {
    static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>);
    if constexpr (std::is_same_v<T, float>)
        return sincos_float<Vector>(x);
    else
        return sincos_double<Vector>(x);
}

/// sin and cos of four arguments, lane k the same values as sincos<T, true>(x[k]) (the select
/// form: no branch on the quadrant, which varies from call to call): for scalar code with several
/// independent angles (the three of an Euler sequence). The compiler may turn the loop into one
/// vector evaluation; GCC 12 in to_quat(EulerAngles) keeps it scalar, which still measured faster
/// than three calls of the C library's sincosf. The same precondition per lane:
/// sincos_reduces(x[k]).
template<class T>
ORIENT_BATCH_ALWAYS_INLINE std::array<SinCos<T>, 4> sincos_lanes(const std::array<T, 4>& x) {
    std::array<SinCos<T>, 4> r{};
    for (std::size_t k = 0; k < 4; ++k)
        r[k] = sincos<T, true>(x[k]);
    return r;
}

} // namespace orient::detail
