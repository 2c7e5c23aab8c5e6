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
//   split) and 1 − r²/2 as the exact sum of two parts: within 0.81 ulp measured (0.76 over
//   tests/sincos_test.cpp's sweep against a 50-digit reference, 0.806 the worst of 2·10^7
//   random arguments in [−4, 4] against long double; the test's bound is 0.85; glibc's: 0.56).
//   The largest errors are at |r| near π/4, where the roundings of r³·p(r²) add to the final
//   one (with that product exact the same arguments measured 0.60).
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
inline constexpr std::uint64_t sign_bit = std::uint64_t(1) << 63;

#if defined(__GNUC__)
/// Four doubles (and their bits, and four floats) as GCC/Clang vector-extension values: one AVX
/// register, or two SSE2 (or NEON) halves, as the target has. For sincos_lanes, whose three or
/// four independent arguments GCC does not put into one vector by itself.
using DoubleLanes = double __attribute__((vector_size(32)));
using BitLanes = std::uint64_t __attribute__((vector_size(32)));
using FloatLanes = float __attribute__((vector_size(16)));
// The bits of a double or of DoubleLanes. The builtin and not std::bit_cast: a function that
// returns a 32-byte vector by value draws -Wpsabi from GCC and Clang on targets without AVX (the
// functions below take such values by reference and return them inside SinCos for that reason).
#define ORIENT_SINCOS_BITS(To, x) __builtin_bit_cast(To, x)
#else
#define ORIENT_SINCOS_BITS(To, x) std::bit_cast<To>(x)
#endif

/// The bits of D = double (std::uint64_t) or of DoubleLanes (BitLanes).
template<class D>
struct BitsOfLanes {
    using type = std::uint64_t;
};
#if defined(__GNUC__)
template<>
struct BitsOfLanes<DoubleLanes> {
    using type = BitLanes;
};
#endif
template<class D>
using LaneBits = typename BitsOfLanes<D>::type;

/// (s, c) = (sin r, cos r) of the reduced argument, placed in quadrant `bits` (k mod 4 in the low
/// bits) and sin given the sign of x: sin x = (−1)^⌊k/2⌋·(k odd ? c : s), cos x =
/// (−1)^⌊(k+1)/2⌋·(k odd ? s : c). D = double (the choice by atan2_pick<Vector>) or DoubleLanes
/// (bit masks), lane by lane the same.
template<bool Vector, class D>
ORIENT_BATCH_ALWAYS_INLINE SinCos<D> place(const D& s, const D& c, const LaneBits<D>& bits,
                                           const D& x) {
    using B = LaneBits<D>;
    D ps, pc;
    if constexpr (std::is_same_v<D, double>) {
        const bool odd = (bits & 1) != 0;
        ps = atan2_pick<Vector, double>(odd, c, s), pc = atan2_pick<Vector, double>(odd, s, c);
    } else {
        const B odd = -(bits & 1), sb = ORIENT_SINCOS_BITS(B, s), cb = ORIENT_SINCOS_BITS(B, c);
        ps = ORIENT_SINCOS_BITS(D, (odd & cb) | (~odd & sb));
        pc = ORIENT_SINCOS_BITS(D, (odd & sb) | (~odd & cb));
    }
    const B sin_sign = ((bits >> 1) << 63) ^ (ORIENT_SINCOS_BITS(B, x) & sign_bit);
    const B cos_sign = ((bits + 1) >> 1) << 63;
    return {ORIENT_SINCOS_BITS(D, ORIENT_SINCOS_BITS(B, ps) ^ sin_sign),
            ORIENT_SINCOS_BITS(D, ORIENT_SINCOS_BITS(B, pc) ^ cos_sign)};
}

/// |x|, and k = round(|x|·2/π) for |x| ≤ 2^21 as a double with k mod 4 in the low bits of
/// `bits`; D = double or DoubleLanes.
template<class D>
ORIENT_BATCH_ALWAYS_INLINE void reduce_quadrant(const D& x, D& a, D& k, LaneBits<D>& bits) {
    if constexpr (std::is_same_v<D, double>)
        a = std::fabs(x);
    else
        a = ORIENT_SINCOS_BITS(D, ORIENT_SINCOS_BITS(LaneBits<D>, x) & ~sign_bit);
    const D t = a * two_over_pi + round_magic;
    bits = ORIENT_SINCOS_BITS(LaneBits<D>, t);
    k = t - round_magic;
}

/// sin x and cos x of a float x given as the double x (D = double, or DoubleLanes lane by lane),
/// in double, before their rounding to float (see the file comment).
template<bool Vector, class D>
ORIENT_BATCH_ALWAYS_INLINE SinCos<D> sincos_of_widened_float(const D& x) {
    D a, k;
    LaneBits<D> bits;
    reduce_quadrant(x, a, k, bits);
    const D r = ((a - k * c1) - k * c2) - k * c34; // the first difference is exact
    const D z = r * r;
    const D s =
        r + r * z *
                (-1.0 / 6 +
                 z * (1.0 / 120 + z * (-1.0 / 5040 + z * (1.0 / 362880 + z * (-1.0 / 39916800)))));
    const D c =
        1.0 - 0.5 * z +
        z * z *
            (1.0 / 24 +
             z * (-1.0 / 720 + z * (1.0 / 40320 + z * (-1.0 / 3628800 + z * (1.0 / 479001600)))));
    return place<Vector>(s, c, bits, x);
}

/// sin x and cos x of doubles x (D = double, or DoubleLanes lane by lane); see the file comment.
template<bool Vector, class D>
ORIENT_BATCH_ALWAYS_INLINE SinCos<D> sincos_of_double(const D& x) {
    D a, k;
    LaneBits<D> bits;
    reduce_quadrant(x, a, k, bits);
    // r + r_lo = a − k·(c1 + c2 + c3 + c4): exact first difference, then two-sums.
    const D r1 = a - k * c1;
    const D p2 = -(k * c2), h1 = r1 + p2;
    const D b1 = h1 - r1, e1 = (r1 - (h1 - b1)) + (p2 - b1);
    const D p3 = -(k * c3), h2 = h1 + p3;
    const D b2 = h2 - h1, e2 = (h1 - (h2 - b2)) + (p3 - b2);
    const D l = (e1 + e2) - k * c4;
    const D r = h2 + l, r_lo = l - (r - h2); // |h2| ≥ |l| (|r| ≥ 2^−60.5 in range)
    // z = r² as z + z_lo exactly (r = r_h + r_l, halves of 26 and 27 bits).
    const D z = r * r;
    const D r_h =
        ORIENT_SINCOS_BITS(D, ORIENT_SINCOS_BITS(LaneBits<D>, r) & ~((std::uint64_t(1) << 27) - 1));
    const D r_l = r - r_h;
    const D z_lo = ((r_h * r_h - z) + 2.0 * (r_h * r_l)) + r_l * r_l;
    // sin(r + r_lo) = r + r³·(−1/6 + r²·P(r²)) + r_lo·(1 − r²/2).
    const D sc = -1.0 / 6 +
                 z * (1.0 / 120 +
                      z * (-1.0 / 5040 +
                           z * (1.0 / 362880 +
                                z * (-1.0 / 39916800 +
                                     z * (1.0 / 6227020800 + z * (-1.0 / 1307674368000 +
                                                                  z * (1.0 / 355687428096000)))))));
    const D s = r + ((r * z) * sc + r_lo * (1.0 - 0.5 * z));
    const D cq =
        1.0 / 24 +
        z * (-1.0 / 720 +
             z * (1.0 / 40320 +
                  z * (-1.0 / 3628800 +
                       z * (1.0 / 479001600 +
                            z * (-1.0 / 87178291200 +
                                 z * (1.0 / 20922789888000 + z * (-1.0 / 6402373705728000)))))));
    // 1 − z/2 as w + tail exactly (z/2 ≤ 0.31), then the small terms.
    const D hz = 0.5 * z, w = 1.0 - hz, tail = (1.0 - w) - hz;
    const D c = w + ((tail - 0.5 * z_lo) + (z * z * cq - r * r_lo));
    return place<Vector>(s, c, bits, x);
}
} // namespace sincos_parts

/// sin x and cos x for float, computed in double and rounded once (see the file comment).
/// Precondition for a meaningful result: sincos_reduces(x). Vector: written for a loop to be
/// vectorised (atan2_pick); the same value.
template<bool Vector = false>
ORIENT_BATCH_ALWAYS_INLINE SinCos<float> sincos_float(float x) {
    const SinCos<double> p = sincos_parts::sincos_of_widened_float<Vector>(double(x));
    return {static_cast<float>(p.sin), static_cast<float>(p.cos)};
}

/// sin x and cos x for double (see the file comment): within 0.81 ulp measured. Precondition for
/// a meaningful result: sincos_reduces(x). Vector: written for a loop to be vectorised; the same
/// value.
template<bool Vector = false>
ORIENT_BATCH_ALWAYS_INLINE SinCos<double> sincos_double(double x) {
    return sincos_parts::sincos_of_double<Vector>(x);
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

/// Whether sincos_lanes evaluates its four arguments as one vector value (GCC and Clang, whose
/// vector extensions it is written in) rather than one at a time.
inline constexpr bool sincos_lanes_vectorised =
#if defined(__GNUC__)
    true;
#else
    false;
#endif

/// sin and cos of four arguments, lane k the same values as sincos<T, true>(x[k]) (and as
/// sincos<T>(x[k])): for scalar code with several independent angles (the three of an Euler
/// sequence). With GCC and Clang (sincos_lanes_vectorised) the four are one vector-extension
/// evaluation, in an AVX register or two SSE2 halves (measured with the three half-angles of
/// to_quat(EulerAngles), ZYX, 65536 elements, AVX2: float 21.7 → 15.7 ns, double 39.1 → 21.6 ns
/// with the C library's sin and cos; baseline x86-64: float 23.6 → 20.2, double 37.8 → 31.8);
/// elsewhere a loop over the lanes. The same precondition per lane: sincos_reduces(x[k]).
template<class T>
ORIENT_BATCH_ALWAYS_INLINE std::array<SinCos<T>, 4> sincos_lanes(const std::array<T, 4>& x) {
    static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>);
    std::array<SinCos<T>, 4> r{};
#if defined(__GNUC__)
    using sincos_parts::DoubleLanes;
    const DoubleLanes d = {double(x[0]), double(x[1]), double(x[2]), double(x[3])};
    if constexpr (std::is_same_v<T, float>) {
        const SinCos<DoubleLanes> p = sincos_parts::sincos_of_widened_float<true>(d);
        using sincos_parts::FloatLanes;
        const FloatLanes s = __builtin_convertvector(p.sin, FloatLanes),
                         c = __builtin_convertvector(p.cos, FloatLanes);
        for (std::size_t k = 0; k < 4; ++k)
            r[k] = {s[k], c[k]};
    } else {
        const SinCos<DoubleLanes> p = sincos_parts::sincos_of_double<true>(d);
        for (std::size_t k = 0; k < 4; ++k)
            r[k] = {p.sin[k], p.cos[k]};
    }
#else
    for (std::size_t k = 0; k < 4; ++k)
        r[k] = sincos<T, true>(x[k]);
#endif
    return r;
}

#undef ORIENT_SINCOS_BITS

} // namespace orient::detail
