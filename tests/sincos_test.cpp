// tests/sincos_test.cpp: orient/detail/sincos.hpp, the branch-free sin and cos of the batch
// kernels, for float and double, against a 50-digit sin and cos of the same argument: random
// arguments over every binade up to the bound 2^21 (tiny and subnormal ones included, both
// signs), arguments at and beside the multiples of π/2 up to the bound (the reduction's hard
// cases, with the closest ones of each type), around the bound itself, ±0 (sin keeps the sign)
// and which arguments sincos_reduces admits.
#include "support/bits.hpp"
#include "support/orient_test.hpp"

#include <orient/detail/sincos.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace {

using orient::test::Ref;

using orient::test::same_bits;
using orient::test::ulps_from;

/// The measured bound (ulps of the result): float is rounded once from double (within half an
/// ulp plus the double evaluation's 2^−12 ulp); double is reduced and summed in two parts
/// (measured up to 0.76 ulp over this sweep, 0.806 over 2·10^7 random arguments, near
/// |r| = π/4; the bound leaves room for arguments the sweep has not met).
template<class T>
double ulp_bound() {
    return std::is_same_v<T, float> ? 0.5 + 1.0 / 4096 : 0.85;
}

template<class T>
class SinCos : public ::testing::Test {};
using Builtins = ::testing::Types<float, double>;
TYPED_TEST_SUITE(SinCos, Builtins);

/// The arguments of the sweep: random exponents and significands over the valid range, and
/// neighbours of the multiples k·π/2 (every small k, random large ones).
template<class T>
std::vector<T> sincos_inputs(int count) {
    std::mt19937_64 rng(20261214);
    using L = std::numeric_limits<T>;
    std::vector<T> v;
    std::uniform_int_distribution<int> exponent(L::min_exponent - L::digits, 20);
    std::uniform_real_distribution<T> significand(T(1), T(2));
    for (int i = 0; i < count; ++i) {
        // A third over all binades (tiny and subnormal included), the rest in [2^−4, 2^21).
        const int e = i % 3 == 0 ? exponent(rng) : static_cast<int>(rng() % 25) - 4;
        const T x = std::ldexp(significand(rng), e);
        v.push_back((rng() & 1) ? -x : x);
    }
    // k·π/2 rounded to T and its two neighbours on each side, for k = 1 … 3000 and for random k
    // up to the bound; both signs.
    const Ref half_pi = boost::math::constants::pi<Ref>() / 2;
    std::uniform_int_distribution<long> big_k(1, long(0x1p+21 / 1.5707963267948966));
    const int multiples = orient::test::sweep_count(6000);
    for (int j = 0; j < multiples; ++j) {
        const long k = j < 3000 ? j + 1 : big_k(rng);
        T x = static_cast<T>(Ref(k) * half_pi);
        if (x > T(0x1p+21)) continue;
        x = std::nextafter(std::nextafter(x, T(0)), T(0));
        for (int s = 0; s < 5; ++s, x = std::nextafter(x, L::infinity())) {
            if (x > T(0x1p+21)) break;
            v.push_back(x);
            v.push_back(-x);
        }
    }
    // The closest arguments to a multiple of π/2 in the range (scanning every k < 2^21): double
    // 6411027962775774·2^−47 (2^−60.5 away) and its multiples by powers of two, and
    // 5520028710995367·2^−32; float 16573937·2^−16 (2^−27.8 away) and 9882596·2^−21.
    if constexpr (std::is_same_v<T, double>) {
        for (int e = -47; e <= -39; ++e)
            v.push_back(std::ldexp(6411027962775774.0, e));
        v.push_back(std::ldexp(5520028710995367.0, -32));
        v.push_back(std::ldexp(7295746205504726.0, -32));
    } else {
        for (int e = -16; e <= -10; ++e)
            v.push_back(std::ldexp(16573937.0f, e));
        v.push_back(std::ldexp(9882596.0f, -21));
        v.push_back(std::ldexp(8545886.0f, -3));
    }
    // Around the bound, and the smallest arguments.
    T b = T(0x1p+21);
    for (int s = 0; s < 8; ++s, b = std::nextafter(b, T(0)))
        v.push_back(b), v.push_back(-b);
    for (T t : {L::denorm_min(), L::min(), T(1e-30), L::epsilon(), T(0x1p-27), T(0.5), T(1)})
        v.push_back(t), v.push_back(-t);
    return v;
}

TYPED_TEST(SinCos, WithinItsBoundOfTheTrueValues) {
    using T = TypeParam;
    const auto inputs = sincos_inputs<T>(orient::test::sweep_count(120000, 32));
    double worst_sin = 0, worst_cos = 0, worst_std = 0;
    for (const T x : inputs) {
        ASSERT_TRUE(orient::detail::sincos_reduces(x)) << x;
        using boost::multiprecision::cos;
        using boost::multiprecision::sin;
        const Ref rs = sin(Ref(x)), rc = cos(Ref(x));
        const auto [s, c] = orient::detail::sincos(x);
        const double es = ulps_from(s, rs), ec = ulps_from(c, rc);
        worst_sin = std::max(worst_sin, es);
        worst_cos = std::max(worst_cos, ec);
        worst_std = std::max({worst_std, ulps_from(std::sin(x), rs), ulps_from(std::cos(x), rc)});
        ASSERT_LE(es, ulp_bound<T>()) << "sin(" << std::hexfloat << x << ") = " << s;
        ASSERT_LE(ec, ulp_bound<T>()) << "cos(" << std::hexfloat << x << ") = " << c;
    }
    std::cout << "[ measured ] orient sincos (" << (std::is_same_v<T, float> ? "float" : "double")
              << "): worst sin " << worst_sin << " ulp, cos " << worst_cos << " ulp over "
              << inputs.size() << " arguments; std::sin/std::cos on the same: " << worst_std
              << " ulp\n";
}

// The vector form (selects on bit masks) gives the very same values as the scalar one.
TYPED_TEST(SinCos, VectorFormEqualsScalarForm) {
    using T = TypeParam;
    for (const T x : sincos_inputs<T>(orient::test::sweep_count(20000))) {
        const auto a = orient::detail::sincos<T, false>(x);
        const auto b = orient::detail::sincos<T, true>(x);
        ASSERT_EQ(std::bit_cast<orient::detail::BitsOf<T>>(a.sin),
                  std::bit_cast<orient::detail::BitsOf<T>>(b.sin))
            << x;
        ASSERT_EQ(std::bit_cast<orient::detail::BitsOf<T>>(a.cos),
                  std::bit_cast<orient::detail::BitsOf<T>>(b.cos))
            << x;
    }
}

// The four lanes (one vector-extension evaluation with GCC and Clang) give each lane the scalar
// form's value: bit for bit, or where the compiler may contract a·b + c within 1 ulp (the vector
// and the scalar code are then fused separately).
TYPED_TEST(SinCos, LanesEqualTheScalarForm) {
    using T = TypeParam;
    const auto inputs = sincos_inputs<T>(orient::test::sweep_count(20000));
    const auto agree = [](T a, T b) { return orient::test::same_bits_unless_contracted(a, b, 1); };
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i + 4 <= inputs.size(); i += 3) { // overlapping groups: every lane
        const std::array<T, 4> x = {inputs[i], inputs[i + 1], inputs[i + 2], inputs[i + 3]};
        const auto lanes = orient::detail::sincos_lanes<T>(x);
        for (std::size_t k = 0; k < 4; ++k) {
            const auto want = orient::detail::sincos<T, true>(x[k]);
            if (!(agree(lanes[k].sin, want.sin) && agree(lanes[k].cos, want.cos)) &&
                ++mismatches <= 10)
                ADD_FAILURE() << "lane " << k << " of sincos_lanes(" << std::hexfloat << x[k]
                              << "): " << lanes[k].sin << ", " << lanes[k].cos << " vs " << want.sin
                              << ", " << want.cos;
        }
    }
    EXPECT_EQ(mismatches, 0u);
}

// sin is odd bit for bit and cos even; ±0 give (±0, 1); sin x = x for tiny x.
TYPED_TEST(SinCos, SymmetriesSignedZerosAndTinyArguments) {
    using T = TypeParam;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<T> u(T(-0x1p+21), T(0x1p+21));
    for (int i = 0; i < 20000; ++i) {
        const T x = i % 2 ? u(rng) : u(rng) * T(1e-4);
        const auto p = orient::detail::sincos(x), m = orient::detail::sincos(-x);
        ASSERT_EQ(p.sin, -m.sin) << x;
        ASSERT_EQ(p.cos, m.cos) << x;
    }
    const auto pz = orient::detail::sincos(T(0)), nz = orient::detail::sincos(T(-0.0));
    EXPECT_EQ(pz.sin, T(0));
    EXPECT_FALSE(std::signbit(pz.sin));
    EXPECT_EQ(nz.sin, T(0));
    EXPECT_TRUE(std::signbit(nz.sin));
    EXPECT_EQ(pz.cos, T(1));
    EXPECT_EQ(nz.cos, T(1));
    using L = std::numeric_limits<T>;
    for (T x : {L::denorm_min(), L::min(), T(1e-20), -T(1e-20)}) {
        EXPECT_EQ(orient::detail::sincos(x).sin, x);
        EXPECT_EQ(orient::detail::sincos(x).cos, T(1));
    }
}

// The valid range is |x| ≤ 2^21; infinities and NaN are outside it, and give NaN or finite
// values (never a trap): callers recompute them.
TYPED_TEST(SinCos, ValidRange) {
    using T = TypeParam;
    using L = std::numeric_limits<T>;
    using orient::detail::sincos_reduces;
    EXPECT_TRUE(sincos_reduces(T(0x1p+21)));
    EXPECT_TRUE(sincos_reduces(T(-0x1p+21)));
    EXPECT_FALSE(sincos_reduces(std::nextafter(T(0x1p+21), L::infinity())));
    EXPECT_FALSE(sincos_reduces(L::infinity()));
    EXPECT_FALSE(sincos_reduces(-L::infinity()));
    EXPECT_FALSE(sincos_reduces(L::quiet_NaN()));
    EXPECT_FALSE(sincos_reduces(L::max()));
    EXPECT_TRUE(std::isnan(orient::detail::sincos(L::quiet_NaN()).sin));
    EXPECT_TRUE(std::isnan(orient::detail::sincos(L::quiet_NaN()).cos));
    EXPECT_TRUE(std::isnan(orient::detail::sincos(L::infinity()).sin));
}

} // namespace
