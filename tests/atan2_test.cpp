// tests/atan2_test.cpp: orient/detail/atan2.hpp, the atan2 that orient's conversions and batch
// kernels call for float and double, against a 50-digit atan2 of the same arguments (every
// quadrant, ratios from 1e-30 to 1e30, subnormal and huge arguments, and the hard points of the
// method: ratios at and around its fixed points and switching points, y = ±x), against
// std::atan2 at the special values, and its symmetries.
#include "support/bits.hpp"
#include "support/orient_test.hpp"

#include <orient/detail/atan2.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace {

using orient::test::Ref;

using orient::test::ulps_from;

/// A value with a random sign, a random binary exponent in [lo, hi] and random significand bits.
template<class T>
T random_value(std::mt19937_64& rng, int lo, int hi) {
    using L = std::numeric_limits<T>;
    std::uniform_int_distribution<int> e(std::max(lo, L::min_exponent - L::digits),
                                         std::min(hi, L::max_exponent - 1));
    std::uniform_real_distribution<T> m(T(1), T(2));
    const T v = std::ldexp(m(rng), e(rng));
    return (rng() & 1) ? -v : v;
}

template<class T>
T atan2_of(T y, T x) {
    return orient::detail::atan2_rounded(y, x);
}

/// The measured bound of each type (ulps of the result): float is rounded once from double, so
/// within half an ulp plus the double's own error; double is compensated (file comment).
template<class T>
double ulp_bound() {
    return std::is_same_v<T, float> ? 0.5 + 1.2e-6 : 0.6;
}

template<class T>
class Atan2 : public ::testing::Test {};
using Builtins = ::testing::Types<float, double>;
TYPED_TEST_SUITE(Atan2, Builtins);

/// Pairs (y, x): random over the quadrants and exponents, and the method's hard points.
template<class T>
std::vector<std::pair<T, T>> atan2_inputs(int count) {
    std::mt19937_64 rng(20261213);
    std::vector<std::pair<T, T>> v;
    for (int i = 0; i < count; ++i) {
        const int spread = i % 4 == 0 ? 100 : (i % 4 == 1 ? 8 : 1);
        const int base = static_cast<int>(rng() % 200) - 100;
        const T y = random_value<T>(rng, base - spread, base + spread);
        const T x = i % 97 == 0 ? std::numeric_limits<T>::denorm_min() * T(3)
                                : random_value<T>(rng, base - spread, base + spread);
        v.emplace_back(y, x);
    }
    // Ratios at, just beside and around the fixed points and switching points of both types'
    // reductions, and y = ±x, each in all four quadrants and at three scales.
    const double points[] = {0.1,
                             0.3,
                             0.535,
                             0.82,
                             51.0 / 256,
                             53.0 / 128,
                             171.0 / 256,
                             1.0,
                             0.09849140335716425,
                             0.30334668360734239,
                             0.53451113595079160,
                             0.82067879082866033,
                             0.19891236737965800691,
                             0.41421356237309504880,
                             0.66817863791929891999};
    std::uniform_real_distribution<double> jitter(-1e-3, 1e-3);
    for (double p : points)
        for (int j = 0; j < 40; ++j) {
            const T d = random_value<T>(rng, -3, 3);
            T n = static_cast<T>(std::abs(d) * p);
            if (j % 4 == 1) n = std::nextafter(n, T(0));
            if (j % 4 == 2) n = std::nextafter(n, T(10));
            if (j % 4 == 3) n = static_cast<T>(std::abs(d) * p * (1 + jitter(rng)));
            const T scale = j < 13 ? T(1) : (j < 26 ? T(1e-30) : T(1e30));
            const T sy = (j & 1) ? T(-1) : T(1), sx = (j & 2) ? T(-1) : T(1);
            v.emplace_back(sy * n * scale, sx * std::abs(d) * scale);
            v.emplace_back(sy * std::abs(d) * scale, sx * n * scale); // the swapped octant
        }
    return v;
}

TYPED_TEST(Atan2, WithinItsBoundOfTheTrueValue) {
    using T = TypeParam;
    const auto inputs = atan2_inputs<T>(orient::test::sweep_count(200000, 64));
    double worst = 0, worst_std = 0;
    for (const auto& [y, x] : inputs) {
        using boost::multiprecision::atan2;
        const Ref exact = atan2(Ref(y), Ref(x));
        const T got = atan2_of(y, x);
        const double e = ulps_from(got, exact);
        worst = std::max(worst, e);
        worst_std = std::max(worst_std, ulps_from(std::atan2(y, x), exact));
        ASSERT_LE(e, ulp_bound<T>()) << "atan2(" << y << ", " << x << ") = " << got;
    }
    std::cout << "[ measured ] orient atan2 (" << (std::is_same_v<T, float> ? "float" : "double")
              << "): worst " << worst << " ulp over " << inputs.size()
              << " pairs; std::atan2 on the same: " << worst_std << " ulp\n";
}

// The vectorised Euler kernel's float atan2 (atan2_float_two_point, in float): within 0.85 ulp
// of the true value for results above 2^−100 and 2 ulp below (subnormal results, where the
// remainder is not exact; 1.49 measured), over finite arguments below 2^127 (its precondition),
// with FMA and without, and the same signed zeros as std::atan2.
TEST(Atan2FloatTwoPoint, WithinItsBoundAndSignedZeros) {
    auto inputs = atan2_inputs<float>(orient::test::sweep_count(200000, 64));
    // Its own hard points: n/d at and beside 1/2 (the switching point: r = ±1/2 or −1/3) and
    // ratios whose results sit just above a power of two (0.25, 0.5: an ulp halves below them).
    std::mt19937_64 rng(20261222);
    for (const double p : {0.5, 0.25534192122103627, 0.54630248984379051})
        for (int j = 0; j < 64; ++j) {
            const float d = random_value<float>(rng, -20, 20);
            float n = static_cast<float>(std::abs(d) * p);
            for (int step = 0; step < j % 8; ++step)
                n = std::nextafter(n, (j & 8) ? 0.0f : 10.0f);
            const float sy = (j & 16) ? -1.0f : 1.0f, sx = (j & 32) ? -1.0f : 1.0f;
            inputs.emplace_back(sy * n, sx * std::abs(d));
            inputs.emplace_back(sy * std::abs(d), sx * n);
        }
    // Results below 2^−100 (the uncompensated range), subnormal ones among them: ratios from
    // 2^−150 to 2^−100, with x > 0 (atan2 ≈ y/x).
    for (int j = 0; j < 128; ++j) {
        const float x = random_value<float>(rng, -10, 10);
        const float y = random_value<float>(rng, -150, -100) * std::abs(x);
        inputs.emplace_back(y, std::abs(x));
    }
    double worst = 0, worst_small = 0;
    std::size_t counted = 0, small = 0;
    for (const auto& [y, x] : inputs) {
        if (!(std::max(std::abs(x), std::abs(y)) < 0x1p+127f)) continue;
        using boost::multiprecision::atan2;
        const Ref exact = atan2(Ref(y), Ref(x));
        const float got = orient::detail::atan2_float_two_point(y, x);
        const double e = ulps_from(got, exact);
        const bool compensated = std::abs(got) > 0x1p-100f;
        ASSERT_LE(e, compensated ? 0.85 : 2.0)
            << "atan2(" << std::hexfloat << y << ", " << x << ") = " << got;
        (compensated ? worst : worst_small) = std::max(compensated ? worst : worst_small, e);
        ++(compensated ? counted : small);
    }
    EXPECT_GT(counted, inputs.size() / 2);
    EXPECT_GE(small, 100u);
    std::cout << "[ measured ] orient atan2_float_two_point: worst " << worst << " ulp over "
              << counted << " pairs; " << worst_small << " ulp over " << small
              << " with results below 2^-100\n";
    for (const float y : {0.0f, -0.0f})
        for (const float x : {0.0f, -0.0f, 1.0f, -1.0f, 0x1p-149f, -0x1p+126f}) {
            const float got = orient::detail::atan2_float_two_point(y, x), want = std::atan2(y, x);
            EXPECT_EQ(got, want) << "atan2(" << y << ", " << x << ")";
            EXPECT_EQ(std::signbit(got), std::signbit(want)) << "atan2(" << y << ", " << x << ")";
            // And with the arguments exchanged: ±π/2, or ±0 and ±π for both zero.
            const float gx = orient::detail::atan2_float_two_point(x, y), wx = std::atan2(x, y);
            EXPECT_EQ(gx, wx) << "atan2(" << x << ", " << y << ")";
            EXPECT_EQ(std::signbit(gx), std::signbit(wx)) << "atan2(" << x << ", " << y << ")";
        }
}

// The two stages the Euler kernel runs as separate loops, with the forms for a non-negative x
// (the Tait–Bryan middle angle's |ab||cd|) and a non-negative y (the proper middle angle's
// 2|ab||cd|): the same bits as atan2_float_two_point where their precondition holds (+0
// included), including the signed zeros.
TEST(Atan2FloatTwoPoint, StagesAndSignSpecialisedFormsAreTheWholeForm) {
    auto inputs = atan2_inputs<float>(orient::test::sweep_count(100000, 64));
    for (const float z : {0.0f, -0.0f, 0x1p-149f, -0x1p-149f, 1.0f, -1.0f})
        for (const float w : {0.0f, 0x1p-149f, 1.0f, 0x1p+100f})
            inputs.emplace_back(z, w), inputs.emplace_back(w, z);
    namespace od = orient::detail;
    const auto bits = [](float v) { return std::bit_cast<std::uint32_t>(v); };
    std::size_t checked = 0;
    for (const auto& [y0, x0] : inputs) {
        if (!(std::max(std::abs(x0), std::abs(y0)) < 0x1p+127f)) continue;
        float r, r_lo, k;
        std::uint32_t signs;
        od::atan2_float_two_point_reduce(y0, x0, r, r_lo, k, signs);
        ASSERT_EQ(bits(od::atan2_float_two_point_finish(r, r_lo, k, signs)),
                  bits(od::atan2_float_two_point(y0, x0)))
            << std::hexfloat << "atan2(" << y0 << ", " << x0 << ")";
        // x with its sign bit cleared, then y so.
        const float x = std::abs(x0), y = std::abs(y0);
        od::atan2_float_two_point_reduce<true, false>(y0, x, r, r_lo, k, signs);
        ASSERT_EQ(bits(od::atan2_float_two_point_finish(r, r_lo, k, signs)),
                  bits(od::atan2_float_two_point(y0, x)))
            << std::hexfloat << "atan2(" << y0 << ", " << x << ")";
        od::atan2_float_two_point_reduce<false, true>(y, x0, r, r_lo, k, signs);
        ASSERT_EQ(bits(od::atan2_float_two_point_finish(r, r_lo, k, signs)),
                  bits(od::atan2_float_two_point(y, x0)))
            << std::hexfloat << "atan2(" << y << ", " << x0 << ")";
        ++checked;
    }
    EXPECT_GT(checked, inputs.size() / 2);
}

// The first-quadrant forms for to_axis_angle (atan2_nonnegative_compensated and
// atan2_nonnegative_float_method), with the squares as that conversion has them: y² and x²
// rounded, or y the rounded square root of a rounded sum of three squares (|v| of a quaternion),
// over the compensated form's range [2^-459, 2^509] of the larger argument, ratios from 2^-200 to
// 2^200 and the hard points of atan2_inputs. The compensated form within the bound of
// atan2_compensated; the float method, unrounded, within 7e-14 relative (its truncation, 6.5e-14,
// and the roundings of its double arithmetic), and
// rounded to float within half an ulp plus 1.2e-6.
TEST(Atan2Nonnegative, WithinTheirBoundsOverTheFirstQuadrant) {
    struct Case {
        double y, x, y2, x2;
    };
    std::vector<Case> cases;
    for (const auto& [y, x] : atan2_inputs<double>(orient::test::sweep_count(100000, 64))) {
        const double ay = std::abs(y), ax = std::abs(x);
        cases.push_back({ay, ax, ay * ay, ax * ax});
    }
    std::mt19937_64 rng(20261222);
    std::normal_distribution<double> gauss;
    for (int i = 0; i < orient::test::sweep_count(100000, 64); ++i) {
        const double scale = std::ldexp(1.0, static_cast<int>(rng() % 400) - 200);
        const double a = gauss(rng) * scale, b = gauss(rng) * scale, c = gauss(rng) * scale;
        const double s2 = a * a + b * b + c * c, w = std::abs(gauss(rng));
        cases.push_back({std::sqrt(s2), w, s2, w * w});
        cases.push_back({w, std::sqrt(s2), w * w, s2});
    }
    for (const double d : {1.0, 0x1p-459, 0x1p+509, 3.0})
        for (const double n : {0.0, 0x1p-1074, d * 1e-300, d / 3, d}) {
            cases.push_back({n, d, n * n, d * d});
            cases.push_back({d, n, d * d, n * n});
        }
    double worst = 0, worst_float = 0, worst_relative = 0;
    std::size_t counted = 0;
    for (const Case& c : cases) {
        const double m = std::max(c.y, c.x);
        if (!(m >= 0x1p-459 && m <= 0x1p+509)) continue;
        ++counted;
        using boost::multiprecision::atan2;
        const Ref exact = atan2(Ref(c.y), Ref(c.x));
        const double got = orient::detail::atan2_nonnegative_compensated(c.y, c.x, c.y2, c.x2);
        const double e = ulps_from(got, exact);
        worst = std::max(worst, e);
        ASSERT_LE(e, ulp_bound<double>())
            << std::hexfloat << "atan2(" << c.y << ", " << c.x << ") = " << got;
        const double f = orient::detail::atan2_nonnegative_float_method(c.y, c.x, c.y2, c.x2);
        // Relative where the result is well inside double's normal range (far below float's
        // smallest subnormal, so for its use unrestricted); 0 where the true value is 0.
        if (exact == 0) {
            EXPECT_EQ(f, 0.0);
        }
        if (exact >= Ref(0x1p-900)) {
            const double relative = static_cast<double>(abs(Ref(f) - exact) / exact);
            worst_relative = std::max(worst_relative, relative);
            ASSERT_LE(relative, 7e-14)
                << std::hexfloat << "atan2(" << c.y << ", " << c.x << ") = " << f;
        }
        // Rounded to float, where the float result is normal (subnormal results round coarsely).
        if (std::abs(static_cast<float>(exact)) >= std::numeric_limits<float>::min()) {
            const double ef = ulps_from(static_cast<float>(f), exact);
            worst_float = std::max(worst_float, ef);
            ASSERT_LE(ef, ulp_bound<float>()) << "atan2(" << c.y << ", " << c.x << ")";
        }
    }
    EXPECT_GT(counted, cases.size() / 2);
    // The diagonal and the axes exactly: π/4, 0 and π/2, rounded.
    for (const double v : {1.0, 0x1p-400, 0x1p+500, 0.1}) {
        EXPECT_EQ(orient::detail::atan2_nonnegative_compensated(v, v, v * v, v * v),
                  static_cast<double>(boost::math::constants::pi<Ref>() / 4));
        EXPECT_EQ(orient::detail::atan2_nonnegative_compensated(0.0, v, 0.0, v * v), 0.0);
        EXPECT_EQ(orient::detail::atan2_nonnegative_compensated(v, 0.0, v * v, 0.0),
                  static_cast<double>(boost::math::constants::pi<Ref>() / 2));
    }
    std::cout << "[ measured ] atan2_nonnegative_compensated: worst " << worst << " ulp; "
              << "atan2_nonnegative_float_method: worst relative " << worst_relative
              << ", rounded to float " << worst_float << " ulp; over " << counted << " pairs\n";
}

// Signed zeros, infinities against finite values and NaN behave as std::atan2 (IEEE 754); both
// arguments infinite give NaN (documented), where std::atan2 gives a multiple of π/4.
TYPED_TEST(Atan2, SpecialValuesAsStdAtan2) {
    using T = TypeParam;
    using L = std::numeric_limits<T>;
    const T inf = L::infinity();
    const T specials[] = {T(0),     T(-0.0),   T(1), T(-1), L::denorm_min(), -L::denorm_min(),
                          L::max(), -L::max(), inf,  -inf};
    for (T y : specials)
        for (T x : specials) {
            const T got = atan2_of(y, x);
            if (std::isinf(x) && std::isinf(y)) {
                EXPECT_TRUE(std::isnan(got)) << y << ", " << x;
                continue;
            }
            if (x != 0 && y != 0 && !std::isinf(x) && !std::isinf(y))
                continue; // not special: within the bound (above), as std::atan2 need not be
            const T want = std::atan2(y, x);
            EXPECT_EQ(got, want) << "atan2(" << y << ", " << x << ")";
            EXPECT_EQ(std::signbit(got), std::signbit(want)) << "atan2(" << y << ", " << x << ")";
        }
    const T nan = L::quiet_NaN();
    for (T v : specials) {
        EXPECT_TRUE(std::isnan(atan2_of(nan, v)));
        EXPECT_TRUE(std::isnan(atan2_of(v, nan)));
    }
}

// atan2(−y, x) = −atan2(y, x) bit for bit (the Euler conversion's extrinsic lock case relies on
// it), and the exact values: atan2(y, y) is π/4 rounded, atan2(y, −y) is 3π/4 rounded, atan2(0,
// x < 0) is π rounded.
TYPED_TEST(Atan2, OddInYAndExactAtTheDiagonals) {
    using T = TypeParam;
    std::mt19937_64 rng(3);
    for (int i = 0; i < 5000; ++i) {
        const T y = random_value<T>(rng, -40, 40), x = random_value<T>(rng, -40, 40);
        const T a = atan2_of(y, x), b = atan2_of(-y, x);
        ASSERT_EQ(a, -b) << y << ", " << x;
        const T d = std::abs(y);
        EXPECT_EQ(atan2_of(d, d), static_cast<T>(boost::math::constants::pi<Ref>() / 4)) << d;
        EXPECT_EQ(atan2_of(d, -d), static_cast<T>(3 * boost::math::constants::pi<Ref>() / 4)) << d;
    }
    EXPECT_EQ(atan2_of(T(0), T(-1)), orient::pi<T>());
}

} // namespace
