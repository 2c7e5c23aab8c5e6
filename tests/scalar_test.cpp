// tests/scalar_test.cpp: orient/scalar.hpp's numerical building blocks, each against an
// independent reference: wrap_angle for huge angles (against a 50-digit remainder), and the
// safe-square bounds (against the limits they are derived from). The atan2 the conversions use:
// tests/atan2_test.cpp.
#include "support/orient_test.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace {

using orient::test::Ref;

// wrap_angle reduces any finite angle into (−π, π] by the exact remainder modulo 2π (as 2π is
// rounded in T): against that remainder (exact long double fmod), moved into range in 50 digits.
// The largest floats and doubles included, where a − 2π·floor(a/2π) keeps no digit.
template<class T>
class WrapAngle : public ::testing::Test {};
using Builtins = ::testing::Types<float, double>;
TYPED_TEST_SUITE(WrapAngle, Builtins);

TYPED_TEST(WrapAngle, HugeAnglesLandInRangeAsTheExactRemainder) {
    using T = TypeParam;
    const T p = orient::pi<T>();
    const Ref tp = Ref(orient::two_pi<T>()); // exactly the T value the reduction uses
    std::mt19937_64 rng(7);
    for (int i = 0; i < 2000; ++i) {
        const int e = static_cast<int>(rng() % std::numeric_limits<T>::max_exponent);
        std::uniform_real_distribution<double> m(1.0, 2.0);
        T a = static_cast<T>(std::ldexp(m(rng), e - 1));
        if (i == 0) a = std::numeric_limits<T>::max();
        if (i == 1) a = -std::numeric_limits<T>::max();
        if (rng() & 1) a = -a;
        const T w = orient::wrap_angle(a);
        ASSERT_GT(w, -p) << a;
        ASSERT_LE(w, p) << a;
        // The remainder by IEEE fmod in long double, which is exact (a 50-digit fmod is not for
        // |a| beyond 1e50: the quotient has more digits than it keeps).
        Ref r = Ref(std::fmod(static_cast<long double>(a), static_cast<long double>(tp)));
        if (r > Ref(p)) r -= tp;
        if (r <= -Ref(p)) r += tp;
        // One rounding of the remainder into T (fmod itself is exact).
        const double err = static_cast<double>(abs(Ref(w) - r));
        EXPECT_LE(err, 2 * std::numeric_limits<T>::epsilon() * 4) << "wrap_angle(" << a << ")";
    }
    EXPECT_EQ(orient::wrap_angle(p), p);
    EXPECT_EQ(orient::wrap_angle(-p), p) << "−π is +π's alias";
    EXPECT_EQ(orient::wrap_angle(T(1)), T(1)) << "angles in range are exact";
    EXPECT_TRUE(std::isnan(orient::wrap_angle(std::numeric_limits<T>::infinity())));
}

// The safe range of direct sums of squares: lo ≥ sqrt(min)/ε (no accuracy lost to underflow) and
// hi ≤ sqrt(max)/4 (four squares never overflow), and for built-in types both are powers of two.
TYPED_TEST(WrapAngle, SafeSquareBoundsLieInsideTheirLimits) {
    using T = TypeParam;
    using L = std::numeric_limits<T>;
    const T lo = orient::detail::SafeSquares<T>::lo(), hi = orient::detail::SafeSquares<T>::hi();
    EXPECT_GE(lo, std::sqrt(L::min()) / L::epsilon());
    EXPECT_LE(lo, 2 * std::sqrt(L::min()) / L::epsilon()) << "not needlessly tight";
    EXPECT_LE(hi, std::sqrt(L::max()) / 4);
    EXPECT_GE(hi, std::sqrt(L::max()) / 8) << "not needlessly tight";
    int e;
    EXPECT_EQ(std::frexp(lo, &e), T(0.5));
    EXPECT_EQ(std::frexp(hi, &e), T(0.5));
    EXPECT_TRUE(std::isfinite(4 * hi * hi));
}

// squared_norm_is_safe_for_branch decides on the bits what squared_norm_is_safe decides by
// comparisons: the same answer at the range's ends and their neighbours, signed zeros,
// subnormals, negative numbers, infinities, NaNs of either sign, and random bit patterns.
TYPED_TEST(WrapAngle, SafeSquaresByBitsAgreeWithTheComparisons) {
    using T = TypeParam;
    using L = std::numeric_limits<T>;
    using Bits = orient::detail::BitsOf<T>;
    const T lo = orient::detail::SafeSquares<T>::lo(), hi = orient::detail::SafeSquares<T>::hi();
    const T first = T(4) * (lo * lo), last = hi * hi;
    std::vector<T> v = {T(0),
                        -T(0),
                        T(1),
                        T(-1),
                        L::min(),
                        L::denorm_min(),
                        L::max(),
                        -L::max(),
                        L::infinity(),
                        -L::infinity(),
                        L::quiet_NaN(),
                        -L::quiet_NaN(),
                        L::signaling_NaN()};
    for (const T e : {first, last})
        for (const T d : {e, -e})
            v.insert(v.end(),
                     {d, std::nextafter(d, L::infinity()), std::nextafter(d, -L::infinity())});
    std::mt19937_64 rng(3);
    for (int i = 0; i < 100000; ++i)
        v.push_back(std::bit_cast<T>(static_cast<Bits>(rng())));
    int seen_safe = 0;
    for (const T n2 : v) {
        const bool want = orient::detail::squared_norm_is_safe(n2);
        seen_safe += want;
        EXPECT_EQ(orient::detail::squared_norm_is_safe_for_branch(n2), want) << std::hexfloat << n2;
    }
    EXPECT_GT(seen_safe, 100) << "the sample reaches into the safe range";
}

} // namespace
