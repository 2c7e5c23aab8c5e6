// tests/scalar_test.cpp: orient/scalar.hpp's numerical building blocks, each against an
// independent reference: the float atan2 that the conversions use (against a 50-digit atan2 of
// the same float arguments, and against std::atan2 at the special values), wrap_angle for huge
// angles (against a 50-digit remainder), and the safe-square bounds (against the limits they
// are derived from).
#include "support/orient_test.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

namespace {

using orient::test::Ref;

/// The distance from x to the exact value r in units of the last place of float at r.
double ulps_from(float x, const Ref& r) {
    using std::abs;
    const float rf = static_cast<float>(r);
    const float up = std::nextafter(std::abs(rf), std::numeric_limits<float>::infinity());
    const double ulp = double(up) - double(std::abs(rf));
    return static_cast<double>(abs(Ref(x) - r) / Ref(ulp));
}

/// A float with a random sign, a random exponent in [lo, hi] and random significand bits.
float random_float(std::mt19937_64& rng, int lo, int hi) {
    std::uniform_int_distribution<int> e(std::max(lo, -149), std::min(hi, 127));
    std::uniform_real_distribution<float> m(1.0f, 2.0f);
    const float v = std::ldexp(m(rng), e(rng));
    return (rng() & 1) ? -v : v;
}

// detail::atan2_float is computed in double and rounded once: within half an ulp (plus the
// double's own error, some 1e-12 ulp) of the true atan2 of the float arguments, over every
// quadrant and ratios from 1e-30 to 1e30, including subnormal arguments.
TEST(Atan2Float, WithinHalfAnUlpOfTheTrueValue) {
    std::mt19937_64 rng(20261213);
    const int n = orient::test::sweep_count(200000);
    double worst = 0;
    for (int i = 0; i < n; ++i) {
        const int spread = i % 4 == 0 ? 100 : (i % 4 == 1 ? 8 : 1);
        const int base = static_cast<int>(rng() % 200) - 100;
        const float y = random_float(rng, base - spread, base + spread);
        const float x = i % 97 == 0 ? std::ldexp(1.0f, -140) // subnormal
                                    : random_float(rng, base - spread, base + spread);
        using boost::multiprecision::atan2;
        const Ref exact = atan2(Ref(y), Ref(x));
        const float got = orient::detail::atan2_float(y, x);
        const double e = ulps_from(got, exact);
        worst = std::max(worst, e);
        ASSERT_LE(e, 0.5 + 1e-6) << "atan2(" << y << ", " << x << ") = " << got;
    }
    std::cout << "[ measured ] atan2_float: worst " << worst << " ulp over " << n << " pairs\n";
}

// Signed zeros, infinities against finite values and NaN behave as std::atan2 (IEEE 754); both
// arguments infinite give NaN (documented), where std::atan2 gives a multiple of π/4.
TEST(Atan2Float, SpecialValuesAsStdAtan2) {
    const float inf = std::numeric_limits<float>::infinity();
    const float specials[] = {0.0f, -0.0f, 1.0f, -1.0f, 3e-45f, -3e-45f, 3e38f, -3e38f, inf, -inf};
    for (float y : specials)
        for (float x : specials) {
            const float got = orient::detail::atan2_float(y, x);
            if (std::isinf(x) && std::isinf(y)) {
                EXPECT_TRUE(std::isnan(got)) << y << ", " << x;
                continue;
            }
            if (x != 0 && y != 0 && !std::isinf(x) && !std::isinf(y))
                continue; // not special: within half an ulp (above), as std::atan2 need not be
            const float want = std::atan2(y, x);
            EXPECT_EQ(got, want) << "atan2(" << y << ", " << x << ")";
            EXPECT_EQ(std::signbit(got), std::signbit(want)) << "atan2(" << y << ", " << x << ")";
        }
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (float v : specials) {
        EXPECT_TRUE(std::isnan(orient::detail::atan2_float(nan, v)));
        EXPECT_TRUE(std::isnan(orient::detail::atan2_float(v, nan)));
    }
}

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

} // namespace
