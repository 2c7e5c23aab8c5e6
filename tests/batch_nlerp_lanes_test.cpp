// The batch nlerp of float with one t in SIMD registers (orient/batch/nlerp_lanes.hpp: AVX
// targets without AVX-512, its 1/√ by the vector square root and division). Built as usual (no
// -march: the element kernel, the same assertions) and, where the compiler and this processor
// can, a second time for x86-64-v3 as batch_nlerp_lanes_test_avx2 (test names end in
// " (AVX2)"): the build that takes the lanes, which neither the default build nor an AVX-512
// machine's -march=native one compiles.
//
// Asserted against the scalar orient::nlerp, per component within 1.5 ulp (the bound of
// tests/batch_test.cpp for the batch nlerp): every length 0 … 40 (full vectors and the padded
// last one), t inside and outside [0, 1], hard pairs (equal, opposite, nearly so, at right angles
// with a·b = +0 and −0: −0 takes no flip, as `a·b < 0`), both layouts; and bit for bit, each
// element against the same element computed alone (the tail is computed as the full vectors
// are), in place of either input, and on two threads.
#include "support/bits.hpp"
#include "support/orient_test.hpp"

#include <orient/batch.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <span>
#include <vector>

namespace {

using orient::Quat;
namespace batch = orient::batch;
using Q = Quat<float>;

/// Random unit quaternions with the hard pairs of the nlerp at the front: b equal to a, opposite,
/// nearly equal and nearly opposite, and at right angles with a·b = +0 and a·b = −0.
struct Pairs {
    std::vector<Q> a, b;
};

Pairs test_pairs(std::size_t n, std::uint64_t seed) {
    orient::test::RandomQuats rq(seed);
    Pairs p;
    for (std::size_t i = 0; i < n; ++i)
        p.a.push_back(rq.next<float>()), p.b.push_back(rq.next<float>());
    if (n == 0) return p;
    const Q tilt = Q::from_xyzw(0.0f, 3e-4f, 0.0f, 0.0f);
    const Q hard_a[] = {p.a[0],
                        p.a[0],
                        p.a[0],
                        p.a[0],
                        Q::from_xyzw(1.0f, 0.0f, 0.0f, 0.0f),
                        Q::from_xyzw(1.0f, -0.0f, -0.0f, -0.0f)};
    const Q hard_b[] = {p.a[0],
                        -p.a[0],
                        orient::normalize(p.a[0] + tilt),
                        -orient::normalize(p.a[0] + tilt),
                        Q::from_xyzw(0.0f, 1.0f, 0.0f, 0.0f),
                        Q::from_xyzw(-0.0f, 1.0f, 0.0f, 0.0f)};
    for (std::size_t k = 0; k < std::size(hard_a) && k < n; ++k)
        p.a[k] = hard_a[k], p.b[k] = hard_b[k];
    return p;
}

/// The four component arrays of a quaternion array.
struct Columns {
    std::vector<float> x, y, z, w;
    explicit Columns(std::size_t n) : x(n), y(n), z(n), w(n) {}
    explicit Columns(const std::vector<Q>& q) : Columns(q.size()) {
        for (std::size_t i = 0; i < q.size(); ++i)
            x[i] = q[i].x, y[i] = q[i].y, z[i] = q[i].z, w[i] = q[i].w;
    }
    batch::QuatSoA<float> view() { return {x, y, z, w}; }
    batch::QuatSoA<const float> view() const { return {x, y, z, w}; }
    Q at(std::size_t i) const { return Q::from_xyzw(x[i], y[i], z[i], w[i]); }
};

using orient::test::same_bits;

const float test_ts[] = {0.3f, 0.5f, 1e-7f, 1.0f - 0x1p-24f, 0.7f, -0.4f, 1.7f};

TEST(BatchNlerpLanes, WithinTheScalarBoundAtEveryLength) {
    double worst = 0;
    for (std::size_t n = 0; n <= 40; ++n)
        for (const float t : test_ts) {
            const Pairs p = test_pairs(n, 100 + n);
            std::vector<Q> aos(n);
            batch::nlerp<float>(p.a, p.b, t, std::span(aos));
            const Columns ca(p.a), cb(p.b);
            Columns soa(n);
            batch::nlerp<float>(ca.view(), cb.view(), t, soa.view());
            for (std::size_t i = 0; i < n; ++i) {
                const Q s = orient::nlerp(p.a[i], p.b[i], t);
                const double e = orient::max_abs(aos[i] - s) / orient::epsilon<float>();
                worst = std::max(worst, e);
                ASSERT_LE(e, 1.5) << "n = " << n << ", t = " << t << ", element " << i << ": "
                                  << aos[i] << " vs " << s;
                ASSERT_TRUE(same_bits(soa.at(i), aos[i]))
                    << "n = " << n << ", t = " << t << ", element " << i << ": structure of "
                    << "arrays " << soa.at(i) << ", array of structures " << aos[i];
            }
        }
    std::cout << "[ measured ] batch nlerp, float, one t ("
              << (batch::detail::nlerp_lanes_available ? "SIMD lanes" : "element kernel")
              << "): worst " << worst << " ulp per component from the scalar nlerp\n";
}

TEST(BatchNlerpLanes, RightAnglesWithNegativeZeroDotTakeNoFlip) {
    // a·b = −0 exactly: `a·b < 0` is false, so b is not negated (a flip would give the other
    // half of the great circle, (1 − t)·a − t·b).
    const std::vector<Q> a(9, Q::from_xyzw(1.0f, -0.0f, -0.0f, -0.0f));
    const std::vector<Q> b(9, Q::from_xyzw(-0.0f, 1.0f, 0.0f, 0.0f));
    ASSERT_TRUE(std::signbit(orient::dot(a[0], b[0])) && orient::dot(a[0], b[0]) == 0.0f);
    std::vector<Q> out(9);
    batch::nlerp<float>(a, b, 0.25f, std::span(out));
    const float h = std::sqrt(10.0f); // |(3, 1)|: (1 − t, t) = (3/4, 1/4) normalised
    for (std::size_t i = 0; i < out.size(); ++i) {
        EXPECT_NEAR(out[i].x, 3.0f / h, 2 * orient::epsilon<float>()) << i;
        EXPECT_NEAR(out[i].y, 1.0f / h, 2 * orient::epsilon<float>()) << i;
    }
}

TEST(BatchNlerpLanes, EachElementAsComputedAloneInPlaceAndOnTwoThreads) {
    const std::size_t n =
        300; // on two threads below: chunks of 192 and 108, the second with a tail
    const Pairs p = test_pairs(n, 7);
    const float t = 0.3f;
    std::vector<Q> all(n);
    batch::nlerp<float>(p.a, p.b, t, std::span(all));
    for (std::size_t i = 0; i < n; ++i) {
        const std::vector<Q> a1{p.a[i]}, b1{p.b[i]};
        std::vector<Q> one(1);
        batch::nlerp<float>(a1, b1, t, std::span(one));
        ASSERT_TRUE(same_bits(one[0], all[i])) << "element " << i;
    }
    std::vector<Q> into_a = p.a, into_b = p.b;
    batch::nlerp<float>(into_a, p.b, t, std::span(into_a));
    batch::nlerp<float>(p.a, into_b, t, std::span(into_b));
    const Columns ca(p.a), cb(p.b);
    Columns in_place_a = ca, threads(n);
    batch::nlerp<float>(in_place_a.view(), cb.view(), t, in_place_a.view());
    batch::nlerp<float>(ca.view(), cb.view(), t, threads.view(), batch::parallel(2, 128));
    std::vector<Q> threads_aos(n);
    batch::nlerp<float>(p.a, p.b, t, std::span(threads_aos), batch::parallel(2, 128));
    for (std::size_t i = 0; i < n; ++i) {
        EXPECT_TRUE(same_bits(into_a[i], all[i])) << "in place of a, element " << i;
        EXPECT_TRUE(same_bits(into_b[i], all[i])) << "in place of b, element " << i;
        EXPECT_TRUE(same_bits(in_place_a.at(i), all[i])) << "SoA in place of a, element " << i;
        EXPECT_TRUE(same_bits(threads.at(i), all[i])) << "SoA, two threads, element " << i;
        EXPECT_TRUE(same_bits(threads_aos[i], all[i])) << "two threads, element " << i;
    }
}

} // namespace
