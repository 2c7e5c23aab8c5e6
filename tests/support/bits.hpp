// tests/support/bits.hpp: comparing results bit for bit, and distances in ulps from a 50-digit
// value: what the tests of two paths that must round alike (batch kernels against the scalar
// functions, fast paths against general ones) and of correctly rounded functions share.
#pragma once

#include "orient_test.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace orient::test {

/// True where the compiler may fuse a·b + c into one FMA: an FMA target (-march=native,
/// x86-64-v3, AArch64), where GCC's GNU modes fuse by default and clang fuses within an
/// expression. It fuses call site by call site after inlining, so two algebraically identical
/// paths need not round alike there. (-ffp-contract=off, which orient's programs use, turns it
/// off; the preprocessor cannot see that, so this is "may", and such tests are looser there.)
#if defined(__FP_FAST_FMA) || defined(__FMA__) || defined(__ARM_FEATURE_FMA) || defined(__aarch64__)
inline constexpr bool fp_contraction_possible = true;
#else
inline constexpr bool fp_contraction_possible = false;
#endif

/// a and b the same value with the same sign (so +0 and −0 differ; == for non-built-in types),
/// or both NaN (a NaN's sign and payload are not specified).
template<class T>
bool same_bits(const T& a, const T& b) {
    if (a != a || b != b) return a != a && b != b; // NaN
    if constexpr (std::is_floating_point_v<T>)
        return a == b && std::signbit(a) == std::signbit(b);
    else
        return a == b;
}
template<class T>
bool same_bits(const Quat<T>& a, const Quat<T>& b) {
    return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z) && same_bits(a.w, b.w);
}
template<class T>
bool same_bits(const Vec3<T>& a, const Vec3<T>& b) {
    return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

/// a and b the same bits (same_bits), or, where a·b + c may be contracted
/// (fp_contraction_possible) and neither is NaN, within `ulps` units in the last place of the
/// larger magnitude: there the compiler may fuse two paths' terms differently.
template<class T>
bool same_bits_unless_contracted(T a, T b, int ulps) {
    if (!fp_contraction_possible || std::isnan(a) || std::isnan(b)) return same_bits(a, b);
    using std::abs;
    const T m = std::max(abs(a), abs(b));
    return abs(a - b) <= T(ulps) * (std::nextafter(m, std::numeric_limits<T>::infinity()) - m);
}

/// The distance from x to the exact value r in units of the last place of T at r.
template<class T>
double ulps_from(T x, const Ref& r) {
    using std::abs;
    const T rt = static_cast<T>(r);
    const T up = std::nextafter(std::abs(rt), std::numeric_limits<T>::infinity());
    const Ref ulp = Ref(up) - Ref(std::abs(rt));
    return static_cast<double>(abs(Ref(x) - r) / ulp);
}

} // namespace orient::test
