// orient/detail/atan2.hpp: the atan2 that orient's conversions call (atan2_rounded), for float and
// double written without branches so that the batch kernels vectorise the very same code.
//
// Both reduce atan2(y, x) to atan(n/d) with 0 ≤ n = min(|x|, |y|) ≤ d = max(|x|, |y|), then to
// atan(t_k) + atan(r), r = (n − t_k·d)/(d + t_k·n), with t_k the one of five fixed points
// nearest n/d (|r| ≤ 0.102), then undo the octant: π/2 − a when |y| > |x|, π − a when x is
// negative (or −0), −a when y is. The five points are chosen by comparisons and selects, not by
// indexing a table, so a loop over elements has no branch and no gather.
// - float: atan2_float, evaluated in double (t_k = tan(kπ/16), the odd Taylor polynomial to r¹¹,
//   truncation below 6.5e-14 relative) and rounded once to float: within half an ulp plus 1.2e-6
//   ulp, i.e. correctly rounded except near ties (glibc's atan2f errs by up to 1.5 ulp).
// - double: atan2_double = atan2_compensated<double>: t_k are short binary fractions (51/256,
//   53/128, 171/256, 1), so t_k·d_hi is exact for d_hi, d with its last 8 significand bits
//   cleared, and n − t_k·d_hi is exact (Sterbenz: n/(t_k·d) stays within [0.5, 2] by the choice
//   of the switching points); numerator and denominator are kept in two exact parts, the
//   quotient's remainder is formed exactly (halves of r and d), atan(t_k), π/2 and π are
//   two-part constants, the octant is undone by exact two-sums, and a degree-15 odd polynomial
//   (Taylor, truncation below 0.07 ulp) gives atan(r). Within 0.53 ulp over the measured inputs
//   (glibc's atan2: 0.51); faster than glibc's, which it does not call.
// - atan2_float_two_point: float in float, for the vectorised Euler kernel (at twice
//   atan2_float's vector width, and shorter): two fixed points (0 and 1, n − d exact by
//   Sterbenz for n ≥ d/2), a compensated quotient, a fitted degree-11 odd polynomial and the
//   octant as one exact multiple of π/4 in two parts: within 0.85 ulp for results above 2^−100,
//   2 ulp below (tests/atan2_test.cpp), for finite arguments below 2^127.
// The forms take their multiply-adds with exact products (t_k times a short part, ±1 times a
// value, k times π/4's leading part) as batch::detail::multiply_add: one instruction where the
// target has FMA, and the same value either way.
// Signed zeros as std::atan2: atan2(±0, +0) = ±0, atan2(±0, −0) = ±π, atan2(±0, x < 0) = ±π.
// NaN in either argument gives NaN. Infinite arguments (outside every caller's preconditions):
// atan2(±∞, ±∞) gives NaN, where std::atan2 gives ±π/4 or ±3π/4; one infinite argument gives
// std::atan2's result.
#pragma once

#include "../batch/always_inline.hpp"
#include "../batch/multiply_add.hpp"
#include "../batch/select.hpp"
#include "../batch/vector_target.hpp"
#include "../scalar.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#if defined(__AVX__)
#include <immintrin.h> // lanes_of
#elif defined(__SSE__)
#include <xmmintrin.h> // lanes_of
#endif

namespace orient::detail {

/// x with the last `bits` bits of its significand cleared (x's leading part, for exact products).
template<class T>
ORIENT_BATCH_ALWAYS_INLINE T clear_low_bits(T x, int bits) {
    return std::bit_cast<T>(
        static_cast<BitsOf<T>>(std::bit_cast<BitsOf<T>>(x) & ~((BitsOf<T>(1) << bits) - 1)));
}

/// c ? a : b for the atan2 below, in the form that suits its caller: in a loop the compiler is to
/// vectorise (Vector = true), batch::detail::select (bit masks; GCC vectorises them with SSE4.1
/// and up, and in the kernels compiled for AVX2 by runtime dispatch, which are the only ones that
/// run on baseline x86-64: orient/batch/vector_target.hpp; without dispatch there, the plain
/// conditional, as nothing vectorises it); in scalar code (Vector = false) the plain conditional,
/// which the compiler turns into the cheapest scalar code (bit masks through integer registers
/// cost about twice as much there). The same value either way.
template<bool Vector, class T>
ORIENT_BATCH_ALWAYS_INLINE T atan2_pick(bool c, T a, T b) {
    if constexpr (Vector && (batch::detail::target_vectorises_angle_kernels ||
                             batch::detail::runtime_dispatch))
        return batch::detail::select(c, a, b);
    else
        return c ? a : b;
}

/// ±1 with the sign bit of x, and a (≥ 0) with the sign bit of x: bit operations only, as
/// std::signbit and 64-bit integer comparisons do not vectorise on SSE2.
template<class T>
ORIENT_BATCH_ALWAYS_INLINE T sign_of(T x) {
    constexpr BitsOf<T> sign = BitsOf<T>(1) << (8 * sizeof(T) - 1);
    return std::bit_cast<T>(static_cast<BitsOf<T>>(std::bit_cast<BitsOf<T>>(T(1)) |
                                                   (std::bit_cast<BitsOf<T>>(x) & sign)));
}
template<class T>
ORIENT_BATCH_ALWAYS_INLINE T with_sign_of(T a, T x) {
    constexpr BitsOf<T> sign = BitsOf<T>(1) << (8 * sizeof(T) - 1);
    return std::bit_cast<T>(
        static_cast<BitsOf<T>>(std::bit_cast<BitsOf<T>>(a) | (std::bit_cast<BitsOf<T>>(x) & sign)));
}

/// 2^−e for x = m·2^e with m in [1, 2) (x positive and normal); 2^(emax − 1) for 0 and subnormal
/// x, which it brings into the normal range. Meaningless for infinite or NaN x.
template<class T>
ORIENT_BATCH_ALWAYS_INLINE T exponent_scale(T x) {
    using B = BitsOf<T>;
    constexpr int mantissa = std::numeric_limits<T>::digits - 1;
    constexpr B exponent_mask = ((B(1) << (8 * sizeof(T) - 1)) - 1) & ~((B(1) << mantissa) - 1);
    constexpr B two_bias = B(2 * (std::numeric_limits<T>::max_exponent - 1)) << mantissa;
    return std::bit_cast<T>(static_cast<B>(two_bias - (std::bit_cast<B>(x) & exponent_mask)));
}

/// A constant c as the two parts hi + lo of T (hi = c rounded to T), from its double parts.
template<class T>
struct TwoPart {
    T hi, lo;
    constexpr TwoPart(double dhi, double dlo)
        : hi(static_cast<T>(dhi)), lo(static_cast<T>((dhi - double(static_cast<T>(dhi))) + dlo)) {}
};

/// The reduction of atan2_float's method: the fixed points t_k = tan(kπ/16) and their angles
/// kπ/16 (k = 0 … 4), and the switching points tan((2k − 1)π/32) between them (k = 1 … 4).
inline constexpr double float_method_tan[5] = {0.0, 0.19891236737965800691, 0.41421356237309504880,
                                               0.66817863791929891999, 1.0};
inline constexpr double float_method_angle[5] = {0.0, 0.19634954084936207740,
                                                 0.39269908169872415481, 0.58904862254808623221,
                                                 0.78539816339744830962};
inline constexpr double float_method_switch[4] = {0.09849140335716425, 0.30334668360734239,
                                                  0.53451113595079160, 0.82067879082866033};

/// v[c1 + c2 + c3 + c4] for nested comparisons (c4 implies c3, c3 implies c2, c2 implies c1:
/// the count of switching points passed): a chain of selects where Vector (a loop to be
/// vectorised: no gather), an index into v otherwise (scalar code: no jump). The same value.
template<bool Vector, class T>
ORIENT_BATCH_ALWAYS_INLINE T pick_fixed_point(const T (&v)[5], bool c1, bool c2, bool c3, bool c4) {
    constexpr auto select = atan2_pick<Vector, T>;
    if constexpr (Vector)
        return select(c4, v[4], select(c3, v[3], select(c2, v[2], select(c1, v[1], v[0]))));
    else
        return v[int(c1) + int(c2) + int(c3) + int(c4)];
}

/// atan(n/d) in [0, π/4] for 0 ≤ n ≤ d by atan2_float's method, in double, from the chosen fixed
/// point t = t_k and its angle kπ/16: r = (n − t·d)/(d + t·n) (|r| ≤ tan(π/32) = 0.0985), atan(r)
/// by the odd Taylor polynomial to r¹¹ (truncation below 6.5e-14 relative: r¹²/13 at the largest
/// |r|). The multiply-adds are
/// batch::detail::multiply_add (fused where the target has FMA). d = 0 (then n = 0) gives 0.
/// Guarded (arguments may be infinite): for k = 0 (c1 false) the quotient is n/d itself, as
/// t·∞ would be NaN.
template<bool Vector, bool Guarded>
ORIENT_BATCH_ALWAYS_INLINE double atan_float_method(double n, double d, bool c1, double t,
                                                    double angle) {
    constexpr auto select = atan2_pick<Vector, double>;
    constexpr auto fma = batch::detail::multiply_add<double>;
    const double num0 = fma(-t, d, n), den0 = fma(t, n, d);
    const double num = Guarded ? select(c1, num0, n) : num0;
    const double den = Guarded ? select(c1, den0, d) : den0;
    const double r = num / select(den == 0.0, 1.0, den); // 0/0 → 0 (both zero); NaN stays NaN
    const double r2 = r * r;
    const double p =
        fma(r * r2,
            fma(r2, fma(r2, fma(r2, fma(r2, -1.0 / 11, 1.0 / 9), -1.0 / 7), 1.0 / 5), -1.0 / 3), r);
    return angle + p;
}

/// atan2(y, x) for float, computed in double and rounded once (see the file comment), every
/// choice made by a select (atan2_pick; Vector: written for a loop to be vectorised). atan2_float
/// is this for loops and atan2_float_indexed, the same value, for scalar code.
template<bool Vector = false>
ORIENT_BATCH_ALWAYS_INLINE float atan2_float_selects(float y, float x) {
    constexpr auto select = atan2_pick<Vector, double>;
    const double dx = double(x), dy = double(y);
    const double ax = std::fabs(dx), ay = std::fabs(dy);
    const bool swap = ay > ax;
    const double n = select(swap, ax, ay), d = select(swap, ay, ax); // 0 ≤ n ≤ d
    // k: the multiple of π/16 nearest atan(n/d), from n/d against the switching points.
    const bool c1 = n > float_method_switch[0] * d, c2 = n > float_method_switch[1] * d,
               c3 = n > float_method_switch[2] * d, c4 = n > float_method_switch[3] * d;
    const double t = pick_fixed_point<Vector>(float_method_tan, c1, c2, c3, c4);
    const double c = pick_fixed_point<Vector>(float_method_angle, c1, c2, c3, c4);
    double a = atan_float_method<Vector, true>(n, d, c1, t, c); // atan(n/d) in [0, π/4]
    a = select(swap, 1.57079632679489661923 - a, a);            // atan(ay/ax) in [0, π/2]
    // x < 0 or x = −0: π − a, as 0.5·(1 − sx)·π + sx·a with sx = ±1 (exact but for the sum).
    const double sx = sign_of(dx);
    a = (0.5 * (1.0 - sx)) * 3.14159265358979323846 + sx * a;
    return static_cast<float>(with_sign_of(a, dy));
}

/// atan2(y, x) for y, x ≥ 0 by atan2_float's method, in double and not rounded: for float
/// results computed in double (to_axis_angle<float> and its batch kernel), within 7e-14 relative
/// of the true value, so that rounding it to float is correct but within 1.2e-6 ulp of a tie.
/// y2 and x2 are y² and x² as the caller has them (rounded, or a rounded sum of squares whose
/// rounded square root is y): the fixed point is chosen from them, so that the choice does not
/// wait for y and x (in to_axis_angle y is the square root of y2, which takes longer than the
/// choice); near a switching point either choice is exact enough. Vector: written for a loop to
/// be vectorised (selects); otherwise indexed tables (no jump). The same value either way.
/// Precondition: y, x, y2, x2 finite and ≥ 0, x + y > 0.
template<bool Vector = false>
ORIENT_BATCH_ALWAYS_INLINE double atan2_nonnegative_float_method(double y, double x, double y2,
                                                                 double x2) {
    const bool swap = y > x;
    const double n = y < x ? y : x, d = x < y ? y : x;           // min and max: no jump
    const double n2 = y2 < x2 ? y2 : x2, d2 = x2 < y2 ? y2 : x2; // about n², d²
    const bool c1 = n2 > float_method_switch[0] * float_method_switch[0] * d2,
               c2 = n2 > float_method_switch[1] * float_method_switch[1] * d2,
               c3 = n2 > float_method_switch[2] * float_method_switch[2] * d2,
               c4 = n2 > float_method_switch[3] * float_method_switch[3] * d2;
    const double t = pick_fixed_point<Vector>(float_method_tan, c1, c2, c3, c4);
    const double c = pick_fixed_point<Vector>(float_method_angle, c1, c2, c3, c4);
    const double a = atan_float_method<Vector, false>(n, d, c1, t, c);
    if constexpr (Vector) {
        return atan2_pick<true, double>(swap, 1.57079632679489661923 - a, a);
    } else {
        // π/2 − a or a, as base + sign·a (the product exact, so fused or not the same value).
        static constexpr double swap_base[2] = {0.0, 1.57079632679489661923};
        static constexpr double swap_sign[2] = {1.0, -1.0};
        return batch::detail::multiply_add(swap_sign[int(swap)], a, swap_base[int(swap)]);
    }
}

/// The remainder (num_hi + num_lo) − r·(den_hi + den_lo) of a quotient r ≈ num/den (float or
/// double): num_hi − r·den_hi exactly from halves of r and den_hi (every product of halves
/// exact), then the two small terms. Rounds each operation on its own (no FMA needed).
template<class T>
ORIENT_BATCH_ALWAYS_INLINE T atan2_remainder(T num_hi, T num_lo, T den_hi, T den_lo, T r) {
    constexpr int half_bits = std::is_same_v<T, float> ? 12 : 27;
    const T r_h = clear_low_bits(r, half_bits), r_l = r - r_h;
    const T q_h = clear_low_bits(den_hi, half_bits), q_l = den_hi - q_h;
    return ((((num_hi - r_h * q_h) - r_h * q_l) - r_l * q_h) - r_l * q_l) + num_lo - r * den_lo;
}

/// The same remainder fused where the target has FMA (batch::detail::multiply_add_fuses):
/// num_hi − r·den_hi by one FMA, exact as the halves' form is, so the same value; then the two
/// small terms in the same order. atan2_remainder elsewhere.
template<class T>
ORIENT_BATCH_ALWAYS_INLINE T quotient_remainder(T num_hi, T num_lo, T den_hi, T den_lo, T r) {
    if constexpr (batch::detail::multiply_add_fuses<T>)
        return (std::fma(-r, den_hi, num_hi) + num_lo) - r * den_lo;
    else
        return atan2_remainder<T>(num_hi, num_lo, den_hi, den_lo, r);
}

/// atan(r + r_lo) − r for atan2_compensated: r_lo/(1 + r²) + (atan(r) − r), the last by the odd
/// Taylor series to r¹⁵ (truncation below 0.07 ulp), its polynomial in r² evaluated by Estrin's
/// scheme (pairs, then r⁴ and r⁸: a shorter chain than Horner's) with multiply_add.
ORIENT_BATCH_ALWAYS_INLINE double atan2_correction(double r, double r_lo) {
    constexpr auto fma = batch::detail::multiply_add<double>;
    const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
    const double low = fma(r4, fma(r2, 1.0 / 9, -1.0 / 7), fma(r2, 1.0 / 5, -1.0 / 3));
    const double high = fma(r4, -1.0 / 15, fma(r2, 1.0 / 13, -1.0 / 11));
    const double series = fma(r8, high, low);
    return fma(r * r2, series, r_lo * (1.0 - r2));
}

/// The fixed points of atan2_compensated's reduction, k = 0 … 4: t_k (short binary fractions,
/// at most 8 significant bits) and atan(t_k) in two parts.
struct CompensatedFixedPoints {
    static constexpr TwoPart<double> at1{0x1.92ba37d050272p-3, -0x1.0d3ded0ff4764p-57};
    static constexpr TwoPart<double> at2{0x1.91fde7cd0c662p-2, 0x1.1074188054b53p-56};
    static constexpr TwoPart<double> at3{0x1.2d84c2961e48cp-1, -0x1.f25420a36e506p-56};
    static constexpr TwoPart<double> at4{0x1.921fb54442d18p-1, 0x1.1a62633145c07p-55};
    static constexpr double t[5] = {0.0, 0x1.98p-3 /* 51/256 */, 0x1.a8p-2 /* 53/128 */,
                                    0x1.56p-1 /* 171/256 */, 1.0};
    static constexpr double hi[5] = {0.0, at1.hi, at2.hi, at3.hi, at4.hi};
    static constexpr double lo[5] = {0.0, at1.lo, at2.lo, at3.lo, at4.lo};
    /// Switching points between them, each within [t_k/2, 2·t_(k−1)] (Sterbenz, below).
    static constexpr double switch_at[4] = {0.1, 0.3, 0.535, 0.82};
    static constexpr TwoPart<double> half_pi{0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54};
    static constexpr TwoPart<double> pi{0x1.921fb54442d18p+1, 0x1.1a62633145c07p-53};
};

/// The arithmetic of every compensated form: base + sa·atan(n/d) for 0 ≤ n ≤ d, from the fixed
/// point t = t_k and atan(t_k) = a_hi + a_lo chosen by the caller (c1: k > 0) and the octant's
/// base = base_hi + base_lo (0, π/2 or π) and sa = ±1.
/// r + r_lo = (n − t·d)/(d + t·n): with d = d_hi + d_lo and n = n_hi + n_lo (d_hi, n_hi with
/// their last 8 significand bits cleared, so every t·d_hi, t·d_lo, t·n_hi, t·n_lo is exact),
/// n − t·d_hi is exact (Sterbenz: n/(t·d) stays within [0.5, 2] by the choice of the switching
/// points), the numerator and denominator are kept in two exact parts, and the remainder of
/// the rounded quotient is formed exactly (quotient_remainder); atan(r + r_lo) − r by
/// atan2_correction; the octant is undone by exact fast two-sums, base_hi + sa·a_hi and then
/// + sa·r (|a_hi| ≤ π/4 ≤ base_hi and |r| ≤ 0.102 < |a_hi| unless the partial sum is 0), and
/// the small terms are added last. The multiply-adds with exact products (t times a short
/// part, ±1 times a value) are batch::detail::multiply_add: one instruction where the target
/// has FMA, and the same value either way.
/// Guarded (arguments may be infinite): for k = 0 the quotient is n/d itself and an infinite d
/// gives r_lo = 0 (t·∞ would be NaN). d should be scaled so that 1/d and the remainder's
/// products stay normal wherever the result is (the callers scale by a power of two, or
/// require a range).
template<bool Vector, bool Guarded>
ORIENT_BATCH_ALWAYS_INLINE double atan2_compensated_from(double n, double d, bool c1, double t,
                                                         double a_hi, double a_lo, double base_hi,
                                                         double base_lo, double sa) {
    using T = double;
    constexpr auto select = atan2_pick<Vector, T>;
    constexpr int short_bits = 8;
    constexpr auto exact_fma = batch::detail::multiply_add<T>;
    const T d_hi = clear_low_bits(d, short_bits), d_lo = d - d_hi;
    const T n_hi = clear_low_bits(n, short_bits), n_lo = n - n_hi;
    // (Unguarded: for k = 0 these are n, −0, d and 0, the same sums as n, 0, d, 0.)
    const T num_hi0 = exact_fma(-t, d_hi, n); // exact (Sterbenz)
    const T num_lo0 = -(t * d_lo);
    const T den_hi0 = exact_fma(t, n_hi, d); // d ≥ t·n_hi: fast two-sum exact
    const T num_hi = Guarded ? select(c1, num_hi0, n) : num_hi0;
    const T num_lo = Guarded ? select(c1, num_lo0, T(0)) : num_lo0;
    const T den_hi = Guarded ? select(c1, den_hi0, d) : den_hi0;
    const T den_lo0 = exact_fma(t, n_lo, exact_fma(t, n_hi, d - den_hi));
    const T den_lo = Guarded ? select(c1, den_lo0, T(0)) : den_lo0;
    // d = 0 (then n = 0) gives r = 0; NaN stays NaN; infinite d gives r = n/∞ = 0, r_lo = 0.
    const T inv = T(1) / select(den_hi == T(0), T(1), den_hi);
    const T r = (num_hi + num_lo) * inv;
    const T rem = quotient_remainder<T>(num_hi, num_lo, den_hi, den_lo, r);
    const T r_lo =
        Guarded ? select(d == std::numeric_limits<T>::infinity(), T(0), rem * inv) : rem * inv;
    const T p = atan2_correction(r, r_lo);
    const T s1 = exact_fma(sa, a_hi, base_hi);
    const T e1 = exact_fma(sa, a_hi, base_hi - s1);
    const T s2 = exact_fma(sa, r, s1);
    const T e2 = exact_fma(sa, r, s1 - s2);
    return s2 + exact_fma(sa, p, (e1 + e2) + exact_fma(sa, a_lo, base_lo));
}

/// atan2(y, x) for double, compensated (see the file comment): within about 0.6 ulp, every
/// choice made by a select (atan2_pick; Vector: written for a loop to be vectorised).
/// atan2_compensated is this for loops and atan2_compensated_indexed, the same value, for scalar
/// code. (T is double: the type is a parameter so that kernels can name it generically.)
/// Finite: the caller guarantees finite arguments below 2^1023; then the selects that keep an
/// infinite or top-binade d out of the arithmetic are left out (the same values for those
/// arguments, as atan2_compensated_indexed computes them).
template<class T, bool Vector = false, bool Finite = false>
ORIENT_BATCH_ALWAYS_INLINE T atan2_compensated_selects(T y, T x) {
    static_assert(std::is_same_v<T, double>, "the float atan2 are atan2_float and "
                                             "atan2_float_two_point");
    using F = CompensatedFixedPoints;
    constexpr auto select = atan2_pick<Vector, T>;
    const T ax = std::fabs(x), ay = std::fabs(y);
    const bool swap = ay > ax;
    const T sx = sign_of(x);             // −1 for x < 0 or x = −0
    const T xneg = T(0.5) * (T(1) - sx); // 1 or 0
    const T d0 = select(swap, ay, ax);
    // Scaled exactly by the power of two that brings d into [1, 2) (the ratio is unchanged):
    // then 1/d and d + t·n cannot overflow, and the remainder's products stay normal wherever
    // the result is. Infinite d is left as it is; d in the top binade (whose 2^−e is
    // subnormal) is brought into [2, 4).
    using L = std::numeric_limits<T>;
    constexpr T top = T(0x1p+1023), top_scale = L::min();
    const T sc = Finite ? exponent_scale(d0)
                        : select(d0 == L::infinity(), T(1),
                                 select(d0 >= top, top_scale, exponent_scale(d0)));
    const T n = select(swap, ax, ay) * sc, d = d0 * sc; // 0 ≤ n ≤ d
    const bool c1 = n > T(F::switch_at[0]) * d, c2 = n > T(F::switch_at[1]) * d,
               c3 = n > T(F::switch_at[2]) * d, c4 = n > T(F::switch_at[3]) * d;
    const T t = pick_fixed_point<Vector>(F::t, c1, c2, c3, c4);
    const T a_hi = pick_fixed_point<Vector>(F::hi, c1, c2, c3, c4);
    const T a_lo = pick_fixed_point<Vector>(F::lo, c1, c2, c3, c4);
    // The octant: base + sa·atan(n/d), base 0, π/2 or π (two parts) and sa = ±1.
    const T base_hi = select(swap, F::half_pi.hi, xneg * F::pi.hi);
    const T base_lo = select(swap, F::half_pi.lo, xneg * F::pi.lo);
    const T sa = select(swap, -sx, sx);
    const T a =
        atan2_compensated_from<Vector, !Finite>(n, d, c1, t, a_hi, a_lo, base_hi, base_lo, sa);
    return with_sign_of(a, y); // a ≥ 0
}

/// atan2(y, x) for y, x ≥ 0 by atan2_compensated's method (within 0.6 ulp), for callers whose
/// arguments are in range and non-negative by construction (to_axis_angle<double> and its
/// batch kernel: |v| and |w| of a quaternion with safe squares): no octant signs and no
/// scaling. y2 and x2 are y² and x² as the caller has them (rounded, or a rounded sum of
/// squares whose rounded square root is y; 0 where they underflow): the fixed point is chosen
/// from them, so that the choice does not wait for y and x (the square root of y2, in
/// to_axis_angle); near a switching point either choice satisfies the reduction's conditions.
/// Vector: written for a loop to be vectorised (selects); otherwise indexed tables (no jump).
/// The same value either way.
/// Precondition: y, x finite and ≥ 0, max(y, x) in [2^−459, 2^509] (the safe squares of
/// orient::detail::SafeSquares<double>; the arithmetic is then that of atan2_compensated
/// without its power-of-two scale); y2 and x2 finite and ≥ 0.
template<bool Vector = false>
ORIENT_BATCH_ALWAYS_INLINE double atan2_nonnegative_compensated(double y, double x, double y2,
                                                                double x2) {
    using F = CompensatedFixedPoints;
    const bool swap = y > x;
    const double n = y < x ? y : x, d = x < y ? y : x;           // min and max: no jump
    const double n2 = y2 < x2 ? y2 : x2, d2 = x2 < y2 ? y2 : x2; // about n², d²
    const bool c1 = n2 > F::switch_at[0] * F::switch_at[0] * d2,
               c2 = n2 > F::switch_at[1] * F::switch_at[1] * d2,
               c3 = n2 > F::switch_at[2] * F::switch_at[2] * d2,
               c4 = n2 > F::switch_at[3] * F::switch_at[3] * d2;
    const double t = pick_fixed_point<Vector>(F::t, c1, c2, c3, c4);
    const double a_hi = pick_fixed_point<Vector>(F::hi, c1, c2, c3, c4);
    const double a_lo = pick_fixed_point<Vector>(F::lo, c1, c2, c3, c4);
    // The octant: a (base 0, sa = 1) or π/2 − a (base π/2, sa = −1).
    double base_hi, base_lo, sa;
    if constexpr (Vector) {
        constexpr auto select = atan2_pick<true, double>;
        base_hi = select(swap, F::half_pi.hi, 0.0);
        base_lo = select(swap, F::half_pi.lo, 0.0);
        sa = select(swap, -1.0, 1.0);
    } else {
        struct Octant {
            double hi, lo, sa;
        };
        static constexpr Octant octant[2] = {{0.0, 0.0, 1.0}, {F::half_pi.hi, F::half_pi.lo, -1.0}};
        const Octant& o = octant[int(swap)];
        base_hi = o.hi, base_lo = o.lo, sa = o.sa;
    }
    return atan2_compensated_from<Vector, false>(n, d, c1, t, a_hi, a_lo, base_hi, base_lo, sa);
}

/// The first stage of atan2_float_two_point(y, x) (below, with the method): writes r and r_lo (the
/// reduced argument in two parts), k (the multiple of π/4 of the octant and the reduction, 0 … 4)
/// and signs: bit 31 the sign sa of atan(r) in the result, bit 30 the sign of y. XNonNegative: the
/// caller guarantees that x's sign bit is clear (x ≥ +0), YNonNegative the same for y; the values
/// are then those of the general form with fewer operations.
template<bool XNonNegative = false, bool YNonNegative = false>
ORIENT_BATCH_ALWAYS_INLINE void atan2_float_two_point_reduce(float y, float x, float& r_out,
                                                             float& r_lo_out, float& k_out,
                                                             std::uint32_t& signs_out) {
    using batch::detail::select;
    constexpr std::uint32_t sign = 0x80000000u;
    const float ax = std::fabs(x), ay = std::fabs(y);
    const bool swap = ay > ax;
    // Both scaled exactly by the power of two that brings d into [1, 2) (subnormal d too; the
    // ratio is unchanged): then 1/(n + d) is in (1/4, 1] and the remainder below stays exact
    // wherever the result is above 2^−100. d = 0 (then n = 0) becomes 2^−100, which gives r = 0
    // without a select (for d in [1, 2) the 2^−100 rounds away).
    const float d0 = select(swap, ay, ax), sc = exponent_scale(d0);
    const float n = select(swap, ax, ay) * sc;                      // 0 ≤ n ≤ d
    const float d = batch::detail::multiply_add(d0, sc, 0x1p-100f); // d0·sc exact
    const bool big = n + n > d;
    const float num = n - select(big, d, 0.0f); // exact
    const float m = select(big, n, 0.0f);
    const float den = d + m, den_lo = (d - den) + m; // den + den_lo = d + m exactly
    const float inv = 1.0f / den;
    const float r = num * inv;
    // num − r·(den + den_lo), exactly: fused, or from halves of r and den (atan2_remainder).
    float rem;
    if constexpr (batch::detail::multiply_add_fuses<float>)
        rem = std::fma(-r, den_lo, std::fma(-r, den, num));
    else
        rem = atan2_remainder<float>(num, 0.0f, den, den_lo, r);
    // The octant, as base + sa·atan(n/d): base 0 (x ≥ 0) or π (x < 0, or −0) and sa = the sign
    // of x when |y| ≤ |x|; base π/2 and sa = −(the sign of x) when |y| > |x|. With atan(n/d) =
    // kc·π/4 + atan(r): k = base/(π/4) + sa·kc, and the result k·π/4 + sa·atan(r).
    const std::uint32_t swap_bit = swap ? sign : 0u;
    const std::uint32_t sa =
        XNonNegative ? swap_bit : (std::bit_cast<std::uint32_t>(x) & sign) ^ swap_bit;
    float base_k;
    if constexpr (XNonNegative) {
        base_k = select(swap, 2.0f, 0.0f);
    } else {
        const std::uint32_t x_negative =
            static_cast<std::uint32_t>(std::bit_cast<std::int32_t>(x) >> 31); // all ones or 0
        base_k = select(swap, 2.0f,
                        std::bit_cast<float>(x_negative & std::bit_cast<std::uint32_t>(4.0f)));
    }
    const float kc = select(big, 1.0f, 0.0f);
    r_out = r;
    r_lo_out = rem * inv;
    k_out = base_k + std::bit_cast<float>(std::bit_cast<std::uint32_t>(kc) ^ sa); // exact
    signs_out = YNonNegative ? sa : sa | ((std::bit_cast<std::uint32_t>(y) & sign) >> 1);
}

/// The second stage of atan2_float_two_point: the result from atan2_float_two_point_reduce's
/// r, r_lo, k and signs.
ORIENT_BATCH_ALWAYS_INLINE float atan2_float_two_point_finish(float r, float r_lo, float k,
                                                              std::uint32_t signs) {
    constexpr auto fma = batch::detail::multiply_add<float>;
    constexpr std::uint32_t sign = 0x80000000u;
    // π/4 = quarter_hi + quarter_lo, quarter_hi with 22 significant bits.
    constexpr float quarter_hi = 0x1.921fbp-1f;
    constexpr float quarter_lo = float(0.78539816339744830962 - double(quarter_hi));
    const float s = r * r;
    const float poly = fma(fma(fma(fma(fma(0x1.5a2b0ep-5f, s, -0x1.51538ap-4f), s, 0x1.c2d782p-4f),
                                   s, -0x1.247348p-3f),
                               s, 0x1.9998f2p-3f),
                           s, -0x1.555556p-2f);
    const float tail = fma(r * s, poly, fma(-r_lo, s, r_lo)); // atan(r + r_lo) − r
    const std::uint32_t sa = signs & sign;
    const auto with_sa = [sa](float v) {
        return std::bit_cast<float>(std::bit_cast<std::uint32_t>(v) ^ sa);
    };
    const float base = k * quarter_hi; // exact
    // base + sa·r by a fast two-sum (|base| ≥ π/4 > |r|, or base = 0).
    const float head = base + with_sa(r);
    const float err = (base - head) + with_sa(r);
    const float a = head + (err + (with_sa(tail) + k * quarter_lo)); // ≥ 0
    return std::bit_cast<float>(std::bit_cast<std::uint32_t>(a) | ((signs << 1) & sign));
}

/// atan2(y, x) for float in float, for the vectorised Euler kernel: within 0.85 ulp for results
/// above 2^−100, 2 ulp below (tests/atan2_test.cpp measures both; glibc's atan2f: 1.5 ulp), at
/// twice the vector width of atan2_float (which evaluates in double) and with two fixed points
/// where atan2_compensated has five (with that method in float, which this replaced, the Euler
/// kernel took 1.7 times as long). Precondition: |x|, |y| finite and below 2^127 (the top binade,
/// whose scale would be subnormal); other arguments give an unspecified value, without a trap.
/// Signed zeros as std::atan2. Where the target has FMA (batch::detail::multiply_add_fuses) the
/// remainder and the polynomial are fused, which changes their last bits only.
/// Method: n = min(|x|, |y|), d = max(|x|, |y|), both scaled by the power of two that brings d
/// into [1, 2) (exactly: the ratio is unchanged); r = n/d for n ≤ d/2, else r = (n − d)/(n + d)
/// and atan(n/d) = π/4 + atan(r) (−1/3 ≤ r ≤ 1/2; n − d exact by Sterbenz). The quotient is
/// compensated: n + d as den + den_lo (fast two-sum), r = num·(1/den), its remainder
/// num − r·(den + den_lo) formed exactly (atan2_remainder) and r_lo = remainder/den; then
/// atan(r + r_lo) = r + r³·P(r²) + r_lo·(1 − r²), P of degree 5 fitted (Chebyshev) to within
/// 4.5e-9 relative (0.08 ulp) on |r| ≤ 1/2 with its coefficients in float. The octant and the
/// π/4 of the reduction make one multiple k·π/4 (k = 0 … 4) in two parts, k·hi exact (hi is π/4
/// to 22 bits); k·hi + sa·r (sa = ±1) is summed by an exact fast two-sum and the small terms
/// are added to its error, so the result rounds about once (and is ±(r + small terms) for k = 0,
/// keeping the relative accuracy of small results). Products by sa = ±1 are sign-bit flips.
/// In two stages, atan2_float_two_point_reduce (up to r, r_lo, k and the signs) and
/// atan2_float_two_point_finish (the polynomial and the octant), so that a kernel can run them
/// as two loops over a block: each loop's dependency chain is then half as long, and the
/// processor overlaps more elements (the float Euler kernel, orient/batch/euler.hpp, is 1.1
/// times as fast as with both stages in one loop: AVX2 on Zen 5). atan2_float_two_point is the two
/// in one.
ORIENT_BATCH_ALWAYS_INLINE float atan2_float_two_point(float y, float x) {
    float r, r_lo, k;
    std::uint32_t signs;
    atan2_float_two_point_reduce(y, x, r, r_lo, k, signs);
    return atan2_float_two_point_finish(r, r_lo, k, signs);
}

// The scalar forms. In scalar code a select is a `c ? a : b`, and GCC compiles those of the
// reductions above into conditional jumps (there is no floating-point conditional move): on
// arguments that vary from call to call (a loop over random rotations) the choice of the fixed
// point t_k and of the octant is mispredicted about every other call, and the mispredictions
// cost more than the arithmetic. The forms below compute the very same values with the choices
// made by indexing small constant tables: the fixed point's index is the count of switching
// points passed (each comparison is 0 or 1 and they are nested), the octant's the swap flag
// and x's sign bit. Where a select guarded only an infinite or top-binade argument (t·∞ would
// be NaN), a branch taken almost never sends those arguments to the select form. The
// equivalence, bit for bit, is tested in tests/convert_speed_paths_test.cpp.

/// atan2_float_selects, the same value, with the choices made by table lookups (scalar code).
ORIENT_BATCH_ALWAYS_INLINE float atan2_float_indexed(float y, float x) {
    // The swap's step a → base + sign·a: a itself, or π/2 − a (the same rounding).
    static constexpr double swap_base[2] = {0.0, 1.57079632679489661923};
    static constexpr double swap_sign[2] = {1.0, -1.0};
    const double dx = double(x), dy = double(y);
    // min and max of |x|, |y| on their bit patterns (ordered as the values, NaN above ∞), exchanged
    // by a mask: GCC turns `c ? a : b` (floating-point, and integer here too) into a jump.
    const std::uint32_t bx = std::bit_cast<std::uint32_t>(x) & 0x7fffffffu;
    const std::uint32_t by = std::bit_cast<std::uint32_t>(y) & 0x7fffffffu;
    const bool swap = by > bx; // |y| > |x| for non-NaN arguments
    const std::uint32_t exchange = (bx ^ by) & (0u - static_cast<std::uint32_t>(swap));
    const double n = double(std::bit_cast<float>(by ^ exchange));
    const double d = double(std::bit_cast<float>(bx ^ exchange));
    // Infinite or NaN d (a NaN argument always lands in d): the select form (t·d would be NaN).
    if (!(d <= double(std::numeric_limits<float>::max()))) [[unlikely]]
        return atan2_float_selects<false>(y, x);
    const bool c1 = n > float_method_switch[0] * d, c2 = n > float_method_switch[1] * d,
               c3 = n > float_method_switch[2] * d, c4 = n > float_method_switch[3] * d;
    const double t = pick_fixed_point<false>(float_method_tan, c1, c2, c3, c4);
    const double c = pick_fixed_point<false>(float_method_angle, c1, c2, c3, c4);
    // For k = 0 (t = 0, d finite) n − t·d is n and d + t·n is d, as the select form takes them.
    double a = atan_float_method<false, false>(n, d, c1, t, c);
    a = swap_base[int(swap)] + swap_sign[int(swap)] * a;
    const double sx = sign_of(dx);
    a = (0.5 * (1.0 - sx)) * 3.14159265358979323846 + sx * a;
    return static_cast<float>(with_sign_of(a, dy));
}

/// atan2_compensated_selects, the same value, with the choices made by table lookups (scalar
/// code).
template<class T>
ORIENT_BATCH_ALWAYS_INLINE T atan2_compensated_indexed(T y, T x) {
    static_assert(std::is_same_v<T, double>, "the float atan2 are atan2_float and "
                                             "atan2_float_two_point");
    using F = CompensatedFixedPoints;
    // The octant's base (0, π/2 or π, two parts) and sign sa, at 2·swap + (x's sign bit).
    struct Octant {
        T hi, lo, sa;
    };
    static constexpr Octant octant[4] = {{T(0), T(0), T(1)},
                                         {F::pi.hi, F::pi.lo, T(-1)},
                                         {F::half_pi.hi, F::half_pi.lo, T(-1)},
                                         {F::half_pi.hi, F::half_pi.lo, T(1)}};
    constexpr T top = T(0x1p+1023);

    // min and max of |x|, |y| on their bit patterns (ordered as the values, NaN above ∞), exchanged
    // by a mask: GCC turns `c ? a : b` (floating-point, and integer here too) into a jump.
    using B = BitsOf<T>;
    constexpr B magnitude = ~(B(1) << (8 * sizeof(T) - 1));
    const B bx = std::bit_cast<B>(x) & magnitude, by = std::bit_cast<B>(y) & magnitude;
    const bool swap = by > bx; // |y| > |x| for non-NaN arguments
    const B exchange = (bx ^ by) & (B(0) - static_cast<B>(swap));
    const T n0 = std::bit_cast<T>(by ^ exchange), d0 = std::bit_cast<T>(bx ^ exchange);
    // Top-binade, infinite or NaN d (a NaN argument always lands in d): the select form (its own
    // scale, and t·∞ would be NaN).
    if (!(d0 < top)) [[unlikely]]
        return atan2_compensated_selects<T, false>(y, x);
    const T sc = exponent_scale(d0);
    const T n = n0 * sc, d = d0 * sc; // 0 ≤ n ≤ d
    const bool c1 = n > T(F::switch_at[0]) * d, c2 = n > T(F::switch_at[1]) * d,
               c3 = n > T(F::switch_at[2]) * d, c4 = n > T(F::switch_at[3]) * d;
    const T t = pick_fixed_point<false>(F::t, c1, c2, c3, c4);
    const T a_hi = pick_fixed_point<false>(F::hi, c1, c2, c3, c4);
    const T a_lo = pick_fixed_point<false>(F::lo, c1, c2, c3, c4);
    const auto sign_bit = static_cast<int>(std::bit_cast<BitsOf<T>>(x) >> (8 * sizeof(T) - 1));
    const Octant& o = octant[2 * int(swap) + sign_bit];
    // d finite here: the unguarded arithmetic (for k = 0 the same sums as the select form's).
    const T a = atan2_compensated_from<false, false>(n, d, c1, t, a_hi, a_lo, o.hi, o.lo, o.sa);
    return with_sign_of(a, y); // a ≥ 0
}

/// atan2(y, x) for float, computed in double and rounded once (see the file comment). Vector:
/// written for a loop to be vectorised (atan2_float_selects); otherwise atan2_float_indexed. The
/// same value either way.
template<bool Vector = false>
ORIENT_BATCH_ALWAYS_INLINE float atan2_float(float y, float x) {
    if constexpr (Vector)
        return atan2_float_selects<true>(y, x);
    else
        return atan2_float_indexed(y, x);
}

/// atan2(y, x) for T = double, compensated (see the file comment): within about 0.6 ulp.
/// Vector: written for a loop to be vectorised (atan2_compensated_selects); otherwise
/// atan2_compensated_indexed. The same value either way.
template<class T, bool Vector = false>
ORIENT_BATCH_ALWAYS_INLINE T atan2_compensated(T y, T x) {
    if constexpr (Vector)
        return atan2_compensated_selects<T, true>(y, x);
    else
        return atan2_compensated_indexed<T>(y, x);
}

/// atan2(y, x) for double, compensated (see the file comment): within about 0.6 ulp.
ORIENT_BATCH_ALWAYS_INLINE double atan2_double(double y, double x) {
    return atan2_compensated(y, x);
}

/// atan2(y, x) as orient's conversions take it: atan2_float for float, atan2_double for double
/// (both more accurate than or as accurate as the C library's, faster, and branch-free so the
/// batch kernels give the same results), std::atan2 through ADL for every other scalar.
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE T atan2_rounded(const T& y, const T& x) {
    if constexpr (std::is_same_v<T, float>) {
        return atan2_float(y, x);
    } else if constexpr (std::is_same_v<T, double>) {
        return atan2_double(y, x);
    } else {
        using std::atan2;
        return atan2(y, x);
    }
}

/// The four values as one array, written by one vector store where the target has AVX (double)
/// or SSE (float), the same values as the plain array {a, b, c, d}. For atan2_rounded_lanes,
/// whose lane loop the compiler turns into vector code that loads the array whole: from four
/// separate scalar stores that load cannot be forwarded and waits until they reach the cache
/// (on AMD Zen, measured: to_euler's lanes took 48 ns per call in double instead of 26).
template<class T>
ORIENT_BATCH_ALWAYS_INLINE std::array<T, 4> lanes_of(T a, T b, T c, T d) {
    std::array<T, 4> v;
#if defined(__AVX__)
    if constexpr (std::is_same_v<T, double>) {
        _mm256_storeu_pd(v.data(), _mm256_set_pd(d, c, b, a));
        return v;
    }
#endif
#if defined(__SSE__)
    if constexpr (std::is_same_v<T, float>) {
        _mm_storeu_ps(v.data(), _mm_set_ps(d, c, b, a));
        return v;
    }
#endif
    v = {a, b, c, d};
    return v;
}

/// atan2_rounded of four argument pairs at once, lane k the same value as atan2_rounded(y_k,
/// x_k): the select forms (atan2_float_selects, atan2_compensated_selects) in a loop over the
/// four lanes, which the compiler can turn into one vector evaluation (GCC 12 does in to_euler:
/// four doubles in an AVX register). For scalar code with several independent atan2 (the three
/// angles of to_euler). The arguments come as scalars, gathered by lanes_of. float and double
/// only; worth calling where batch::detail::angle_kernels_vectorise<T> (elsewhere the loop runs
/// the select forms one lane at a time, slower than separate atan2_rounded calls). Finite (double
/// only): the caller guarantees finite arguments below 2^1023, and the lanes leave out the selects
/// for other ones (atan2_compensated_selects); the same values.
template<class T, bool Finite = false>
ORIENT_BATCH_ALWAYS_INLINE std::array<T, 4> atan2_rounded_lanes(T y0, T y1, T y2, T y3, T x0, T x1,
                                                                T x2, T x3) {
    static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>);
    const std::array<T, 4> y = lanes_of(y0, y1, y2, y3), x = lanes_of(x0, x1, x2, x3);
    std::array<T, 4> r{};
    for (std::size_t k = 0; k < 4; ++k) {
        if constexpr (std::is_same_v<T, float>)
            r[k] = atan2_float_selects<true>(y[k], x[k]);
        else
            r[k] = atan2_compensated_selects<double, true, Finite>(y[k], x[k]);
    }
    return r;
}

} // namespace orient::detail
