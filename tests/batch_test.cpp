// Batch kernels (orient/batch.hpp) against the scalar functions they batch, element by element,
// on random inputs and on the hard cases: identity, half turns (w = 0, tie-break of canonical),
// tiny angles, nearly opposite keys, gimbal lock in every sequence, non-unit, huge, tiny, zero and
// NaN quaternions. Bit-for-bit equality where the kernel uses the scalar formula, a stated bound
// in ε where it does not; structure of arrays against array of structures; several threads
// against one; and a few hand-worked values.
#include "support/bits.hpp"
#include "support/orient_test.hpp"

#include <orient/batch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using orient::AxisAngle;
using orient::EulerSequence;
using orient::Mat3;
using orient::Quat;
using orient::RotationVector;
using orient::Vec3;
namespace batch = orient::batch;

// Without FMA contraction (no FMA target, or -ffp-contract=off), a kernel that evaluates the
// scalar function's expression gives the same bits, and so do several threads. Where the compiler
// may contract (the "(native)" copy of this test), it may contract the two differently, so
// "exact" becomes a few ulps.
constexpr bool contraction_possible = orient::test::fp_contraction_possible;

/// Whether the batch angle conversions (Euler both ways, axis-angle, rotation vectors) run their
/// vectorised kernels for T in this program: the library's own answer (compiled for a target
/// that vectorises them, or for AVX2 by runtime dispatch on a processor that has it; otherwise
/// they call the scalar conversions, and then the same bits are expected).
template<class T>
bool detail_vectorised() {
    return orient::batch::detail::angle_kernels_run<T>();
}

using orient::test::same_bits;

template<class T>
T ulps_apart(const T& a, const T& b, const T& scale) {
    using std::abs;
    return abs(a - b) / (orient::epsilon<T>() * scale);
}

/// ulps_apart of two angles in (−π, π] as angles, in units of ε·π: their difference taken the
/// short way round, so π and −π + δ (the same turn to within δ; which one a result lands on near
/// ±π depends on the sign of a near-zero atan2 argument, where contraction may differ) are δ
/// apart, not 2π.
template<class T>
T angle_ulps_apart(const T& a, const T& b) {
    using std::abs;
    using std::min;
    const T d = abs(a - b);
    return min(d, abs(T(2) * orient::pi<T>() - d)) / (orient::epsilon<T>() * orient::pi<T>());
}

/// Expects a and b equal component by component: bit for bit, or within `ulps` when FMA
/// contraction may differ.
template<class T>
void expect_same(const Quat<T>& a, const Quat<T>& b, const char* what, std::size_t i) {
    if (!contraction_possible) {
        EXPECT_TRUE(same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z) &&
                    same_bits(a.w, b.w))
            << what << " element " << i << ": " << a << " vs " << b;
    } else {
        if (!orient::is_finite(a) && !orient::is_finite(b)) return; // NaN in, NaN out
        // Near w = 0 an ulp of w decides the canonical sign: compare q and −q alike.
        const T s = T(1) + orient::max_abs(b);
        const T d = std::min(orient::max_abs(a - b), orient::max_abs(a + b));
        EXPECT_LE(d / (orient::epsilon<T>() * s), T(4))
            << what << " element " << i << ": " << a << " vs " << b;
    }
}
template<class T>
void expect_same(const Vec3<T>& a, const Vec3<T>& b, const char* what, std::size_t i) {
    if (!contraction_possible) {
        EXPECT_TRUE(same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z))
            << what << " element " << i << ": " << a << " vs " << b;
    } else {
        const T s = T(1) + orient::max_abs(b);
        EXPECT_LE(orient::max_abs(a - b) / (orient::epsilon<T>() * s), T(4))
            << what << " element " << i;
    }
}
template<class T>
void expect_same(const Mat3<T>& a, const Mat3<T>& b, const char* what, std::size_t i) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            if (!contraction_possible)
                EXPECT_TRUE(same_bits(a(r, c), b(r, c)))
                    << what << " element " << i << " (" << r << ", " << c << ")";
            else
                EXPECT_LE(ulps_apart(a(r, c), b(r, c), T(1)), T(4)) << what << " element " << i;
        }
}
/// For the kernels whose float and double forms are vectorised with another formula than the
/// scalar function's (sin/cos of orient/detail/sincos.hpp, a compensated atan2, the batch 1/√):
/// within 4 ε (q and −q alike) of the scalar result for float and double (tests/
/// batch_angles_test.cpp measures the worst cases), the same bits for the other types.
template<class T>
void expect_close(const Quat<T>& a, const Quat<T>& b, const char* what, std::size_t i) {
    if (!detail_vectorised<T>()) return expect_same(a, b, what, i);
    if (!orient::is_finite(a) && !orient::is_finite(b)) return;
    const T d = std::min(orient::max_abs(a - b), orient::max_abs(a + b));
    EXPECT_LE(d / orient::epsilon<T>(), T(4))
        << what << " element " << i << ": " << a << " vs " << b;
}
template<class T>
void expect_close(const Vec3<T>& a, const Vec3<T>& b, const char* what, std::size_t i) {
    if (!detail_vectorised<T>()) return expect_same(a, b, what, i);
    const T s = T(1) + orient::max_abs(b);
    EXPECT_LE(orient::max_abs(a - b) / (orient::epsilon<T>() * s), T(4))
        << what << " element " << i << ": " << a << " vs " << b;
}
template<class T>
void expect_same(const std::array<T, 3>& a, const std::array<T, 3>& b, const char* what,
                 std::size_t i) {
    // Angles come from atan2 of products: the same expressions in the same order, so the same
    // bits (FMA may contract the products differently: then a few ulps of π).
    for (std::size_t k = 0; k < 3; ++k) {
        if (!contraction_possible)
            EXPECT_TRUE(same_bits(a[k], b[k]))
                << what << " element " << i << " angle " << k << ": " << a[k] << " vs " << b[k];
        else
            EXPECT_LE(ulps_apart(a[k], b[k], orient::pi<T>()), T(8)) << what << " element " << i;
    }
}

/// Random unit quaternions, then the hard cases.
template<class T>
std::vector<Quat<T>> test_quats(std::size_t random_count, std::uint64_t seed) {
    orient::test::RandomQuats rq(seed);
    std::vector<Quat<T>> v;
    for (std::size_t i = 0; i < random_count; ++i)
        v.push_back(rq.next<T>());
    using std::sqrt;
    const T z(0), o(1), h = T(1) / sqrt(T(2));
    const T tiny = T(1e-4) * orient::epsilon<T>(); // a rotation far below ε
    for (const Quat<T>& q : {
             Quat<T>::identity(),
             -Quat<T>::identity(),
             Quat<T>::from_xyzw(o, z, z, z),
             Quat<T>::from_xyzw(-o, z, z, z),
             Quat<T>::from_xyzw(z, -o, z, z),
             Quat<T>::from_xyzw(z, z, -o, z),
             Quat<T>::from_xyzw(h, -h, z, z),
             Quat<T>::from_xyzw(z, h, -h, z),
             Quat<T>::from_xyzw(-z, -z, o, z),
             Quat<T>::from_xyzw(h, z, z, h),
             Quat<T>::from_xyzw(z, z, h, -h),
             orient::normalize(Quat<T>::from_xyzw(tiny, z, z, o)),
             orient::normalize(Quat<T>::from_xyzw(z, -tiny, tiny, o)),
             orient::normalize(Quat<T>::from_xyzw(o, z, z, tiny)), // nearly a half turn
             orient::normalize(Quat<T>::from_xyzw(z, o, o, -tiny)),
         })
        v.push_back(q);
    // Gimbal lock and near-lock in every sequence: middle angle at both limits and close to them.
    for (const EulerSequence& s : orient::seq::all) {
        const T lim = s.is_tait_bryan() ? orient::half_pi<T>() : orient::pi<T>();
        const T lo = s.is_tait_bryan() ? -lim : T(0);
        for (const T& m : {lim, lo, lim - T(8) * orient::epsilon<T>(), lo + T(1e-3)})
            v.push_back(orient::to_quat(orient::EulerAngles<T>(s, T(0.7), m, T(-0.4))));
    }
    return v;
}

template<class T>
std::vector<Vec3<T>> test_vectors(std::size_t n, std::uint64_t seed) {
    orient::test::RandomQuats rq(seed);
    std::vector<Vec3<T>> v;
    for (std::size_t i = 0; i < n; ++i)
        v.push_back(Vec3<T>{T(rq.uniform(-3, 3)), T(rq.uniform(-3, 3)), T(rq.uniform(-3, 3))});
    return v;
}

/// SoA storage for n quaternions.
template<class T>
struct QuatArrays {
    std::vector<T> x, y, z, w;
    explicit QuatArrays(std::size_t n) : x(n), y(n), z(n), w(n) {}
    explicit QuatArrays(const std::vector<Quat<T>>& q) : QuatArrays(q.size()) {
        for (std::size_t i = 0; i < q.size(); ++i)
            view().set(i, q[i]);
    }
    batch::QuatSoA<T> view() { return {x, y, z, w}; }
};
template<class T>
struct VecArrays {
    std::vector<T> x, y, z;
    explicit VecArrays(std::size_t n) : x(n), y(n), z(n) {}
    explicit VecArrays(const std::vector<Vec3<T>>& v) : VecArrays(v.size()) {
        for (std::size_t i = 0; i < v.size(); ++i)
            view().set(i, v[i]);
    }
    batch::Vec3SoA<T> view() { return {x, y, z}; }
};

template<class T>
class BatchTest : public ::testing::Test {};
TYPED_TEST_SUITE(BatchTest, orient::test::Scalars);

// Boost's quad is slow: fewer random elements for it.
template<class T>
std::size_t random_count() {
    return std::is_floating_point_v<T> ? 1000 : 40;
}

// multiply_add rounds once where the target has FMA and twice elsewhere: a = 1 + 2^−h (h half the
// digits, rounded up), a·a = 1 + 2^(1−h) + 2^(−2h) exactly, whose last term is half an ulp of 1
// or less: a·a rounds to 1 + 2^(1−h), so a·a − (1 + 2^(1−h)) is 0 in two roundings and 2^(−2h)
// fused (exact). For other types (multiprecision) never fused.
TYPED_TEST(BatchTest, MultiplyAddFusesExactlyWhereTheTargetHasFma) {
    using T = TypeParam;
    using std::ldexp;
    const int h = (std::numeric_limits<T>::digits + 1) / 2;
    const T a = T(1) + ldexp(T(1), -h), c = -(T(1) + ldexp(T(1), 1 - h));
    const T fused = batch::detail::multiply_add(a, a, c);
    const bool fuses = batch::detail::multiply_add_fuses<T>;
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA)
    EXPECT_EQ(fuses, (std::is_same_v<T, float> || std::is_same_v<T, double>));
#else
    EXPECT_FALSE(fuses);
#endif
    if (fuses)
        EXPECT_EQ(fused, ldexp(T(1), -2 * h));
    else
        EXPECT_EQ(fused, a * a + c);
}

TYPED_TEST(BatchTest, MultiplyEqualsScalarProduct) {
    using T = TypeParam;
    const auto a = test_quats<T>(random_count<T>(), 1), b0 = test_quats<T>(random_count<T>(), 2);
    std::vector<Quat<T>> b(b0.rbegin(), b0.rend()); // pair hard cases with random ones
    std::vector<Quat<T>> out(a.size()), left(a.size()), right(a.size());
    batch::multiply<T>(a, b, std::span(out));
    batch::multiply(a[3], std::span<const Quat<T>>(b), std::span(left));
    batch::multiply(std::span<const Quat<T>>(a), b[5], std::span(right));
    QuatArrays<T> sa(a), sb(b), so(a.size()), sleft(a.size());
    batch::multiply<T>(sa.view(), sb.view(), so.view());
    batch::multiply<T>(a[3], sb.view(), sleft.view());
    for (std::size_t i = 0; i < a.size(); ++i) {
        expect_same(out[i], a[i] * b[i], "multiply", i);
        expect_same(left[i], a[3] * b[i], "multiply(one, many)", i);
        expect_same(right[i], a[i] * b[5], "multiply(many, one)", i);
        expect_same(so.view()[i], out[i], "multiply SoA", i);
        expect_same(sleft.view()[i], left[i], "multiply(one, many) SoA", i);
    }
}

TYPED_TEST(BatchTest, RotateEqualsScalarRotate) {
    using T = TypeParam;
    const auto q = test_quats<T>(random_count<T>(), 3);
    const auto v = test_vectors<T>(q.size(), 4);
    std::vector<Vec3<T>> many(q.size()), one(q.size());
    batch::rotate<T>(q, v, std::span(many));
    QuatArrays<T> sq(q);
    VecArrays<T> sv(v), smany(q.size()), sone(q.size());
    batch::rotate<T>(sq.view(), sv.view(), smany.view());
    for (std::size_t k : {std::size_t(0), std::size_t(7), q.size() - 1}) {
        batch::rotate(q[k], std::span<const Vec3<T>>(v), std::span(one));
        batch::rotate<T>(q[k], sv.view(), sone.view());
        for (std::size_t i = 0; i < q.size(); ++i) {
            // One rotation, many vectors: through q's matrix, another formula. Both are within
            // about 2ε|v| of the exact image; allow 4ε|v| between them.
            const Vec3<T> r = orient::rotate(q[k], v[i]);
            EXPECT_LE(orient::max_abs(one[i] - r) / (orient::epsilon<T>() * orient::norm(v[i])),
                      T(4))
                << "rotate(one, many) element " << i << ": " << one[i] << " vs " << r;
            expect_same(sone.view()[i], one[i], "rotate(one, many) SoA", i);
        }
    }
    for (std::size_t i = 0; i < q.size(); ++i) {
        expect_same(many[i], orient::rotate(q[i], v[i]), "rotate(many, many)", i);
        expect_same(smany.view()[i], many[i], "rotate(many, many) SoA", i);
    }
}

TYPED_TEST(BatchTest, RotateByHand) {
    using T = TypeParam;
    // 90° about z takes x to y, y to −x; 180° about x takes y to −y.
    const Quat<T> qz = orient::rotation_z(orient::half_pi<T>());
    const std::vector<Vec3<T>> v = {Vec3<T>::unit_x(), Vec3<T>::unit_y(), Vec3<T>::unit_z()};
    std::vector<Vec3<T>> out(3);
    batch::rotate(qz, std::span<const Vec3<T>>(v), std::span(out));
    const T tol = T(4) * orient::epsilon<T>();
    EXPECT_LE(orient::max_abs(out[0] - Vec3<T>::unit_y()), tol);
    EXPECT_LE(orient::max_abs(out[1] + Vec3<T>::unit_x()), tol);
    EXPECT_LE(orient::max_abs(out[2] - Vec3<T>::unit_z()), tol);
    const std::vector<Quat<T>> qx(3, Quat<T>::from_xyzw(T(1), T(0), T(0), T(0)));
    batch::rotate<T>(qx, v, std::span(out));
    EXPECT_EQ(out[0], Vec3<T>::unit_x());
    EXPECT_EQ(out[1], -Vec3<T>::unit_y());
    EXPECT_EQ(out[2], -Vec3<T>::unit_z());
}

TYPED_TEST(BatchTest, NormalizeWithinAnUlpOfScalarAndExactOutsideTheSafeRange) {
    using T = TypeParam;
    using std::abs;
    auto q = test_quats<T>(random_count<T>(), 5);
    orient::test::RandomQuats rq(6);
    for (std::size_t i = 0; i < q.size(); ++i)
        q[i] = q[i] * T(rq.uniform(0.25, 4)); // non-unit
    using std::sqrt;
    const T big = sqrt(std::numeric_limits<T>::max()), small = std::numeric_limits<T>::min();
    const T nan = std::numeric_limits<T>::quiet_NaN();
    const std::vector<Quat<T>> special = {
        Quat<T>::from_xyzw(big, -big, T(0), big), Quat<T>::from_xyzw(small, T(0), small, -small),
        Quat<T>::from_xyzw(T(0), T(0), T(0), T(0)), Quat<T>::from_xyzw(nan, T(0), T(0), T(1)),
        Quat<T>::from_xyzw(std::numeric_limits<T>::infinity(), T(0), T(0), T(1))};
    q.insert(q.begin() + 17, special.begin(), special.end());
    std::vector<Quat<T>> out(q.size());
    batch::normalize<T>(q, std::span(out));
    QuatArrays<T> sq(q), so(q.size());
    batch::normalize<T>(sq.view(), so.view());
    std::vector<Quat<T>> in_place = q;
    batch::normalize<T>(in_place, std::span(in_place));
    batch::normalize<T>(sq.view(), sq.view()); // SoA in place
    for (std::size_t i = 0; i < q.size(); ++i) {
        const Quat<T> s = orient::normalize(q[i]);
        const bool is_special = i >= 17 && i < 17 + special.size();
        if (is_special) {
            // Handled by the scalar normalize itself: identical, NaN included.
            EXPECT_TRUE(same_bits(out[i].x, s.x) && same_bits(out[i].y, s.y) &&
                        same_bits(out[i].z, s.z) && same_bits(out[i].w, s.w))
                << "normalize element " << i << ": " << out[i] << " vs " << s;
        } else {
            // x·(1/|q|) against x/|q|: two roundings against one, at most 1.5 ulp apart.
            EXPECT_LE(orient::max_abs(out[i] - s) / orient::epsilon<T>(), T(1.5))
                << "normalize element " << i << ": " << out[i] << " vs " << s;
            EXPECT_LE(abs(orient::norm(out[i]) - T(1)), T(3) * orient::epsilon<T>());
        }
        expect_same(so.view()[i], out[i], "normalize SoA", i);
        expect_same(in_place[i], out[i], "normalize in place", i);
        expect_same(sq.view()[i], out[i], "normalize SoA in place", i);
    }
}

TYPED_TEST(BatchTest, QuatToMatrixEqualsScalar) {
    using T = TypeParam;
    const auto q = test_quats<T>(random_count<T>(), 7);
    std::vector<Mat3<T>> out(q.size());
    batch::to_mat3<T>(q, std::span(out));
    QuatArrays<T> sq(q);
    std::array<std::vector<T>, 9> m;
    std::array<std::span<T>, 9> spans;
    for (std::size_t k = 0; k < 9; ++k)
        m[k].resize(q.size()), spans[k] = m[k];
    const batch::Mat3SoA<T> sm(spans);
    batch::to_mat3<T>(sq.view(), sm);
    for (std::size_t i = 0; i < q.size(); ++i) {
        expect_same(out[i], orient::to_mat3(q[i]), "to_mat3", i);
        expect_same(sm[i], out[i], "to_mat3 SoA", i);
    }
}

TYPED_TEST(BatchTest, MatrixToQuatWithinFewEpsOfScalarAndCanonical) {
    using T = TypeParam;
    const auto q = test_quats<T>(random_count<T>(), 8);
    std::vector<Mat3<T>> m(q.size());
    for (std::size_t i = 0; i < q.size(); ++i)
        m[i] = orient::to_mat3(q[i]);
    std::vector<Quat<T>> out(q.size());
    batch::to_quat<T>(m, std::span(out));
    std::array<std::vector<T>, 9> cols;
    std::array<std::span<T>, 9> spans;
    for (std::size_t k = 0; k < 9; ++k) {
        cols[k].resize(q.size()), spans[k] = cols[k];
        for (std::size_t i = 0; i < q.size(); ++i)
            cols[k][i] = m[i](static_cast<int>(k / 3), static_cast<int>(k % 3));
    }
    QuatArrays<T> so(q.size());
    batch::to_quat<T>(batch::Mat3SoA<T>(spans), so.view());
    for (std::size_t i = 0; i < q.size(); ++i) {
        const Quat<T> s = orient::to_quat(m[i]);
        // Same candidate, same sign rule; normalised by x·(1/n) instead of x/n: ≤ 1.5 ulp per
        // component.
        EXPECT_LE(orient::max_abs(out[i] - s) / orient::epsilon<T>(), T(1.5))
            << "to_quat(mat3) element " << i << ": " << out[i] << " vs " << s;
        EXPECT_TRUE(out[i].w > T(0) || (out[i].w == T(0) && s.w == T(0)))
            << "w ≥ 0 rule, element " << i << ": " << out[i];
        // The tie-break at w = 0 picks the same representative as canonical.
        if (s.w == T(0)) {
            EXPECT_EQ(out[i].x > T(0), s.x > T(0)) << i;
            EXPECT_EQ(out[i].y > T(0), s.y > T(0)) << i;
        }
        EXPECT_SAME_ROTATION(out[i], q[i], 4 * orient::test::conversion_bound<T>());
        expect_same(so.view()[i], out[i], "to_quat(mat3) SoA", i);
    }
}

TYPED_TEST(BatchTest, MatrixToQuatByHand) {
    using T = TypeParam;
    // 180° about −x (w = 0): canonical picks +x. 90° about y: (0, sin 45°, 0 | cos 45°).
    const std::vector<Mat3<T>> m = {
        Mat3<T>::from_rows(T(1), T(0), T(0), T(0), T(-1), T(0), T(0), T(0), T(-1)),
        Mat3<T>::from_rows(T(0), T(0), T(1), T(0), T(1), T(0), T(-1), T(0), T(0))};
    std::vector<Quat<T>> out(2);
    batch::to_quat<T>(m, std::span(out));
    EXPECT_EQ(out[0], Quat<T>::from_xyzw(T(1), T(0), T(0), T(0)));
    using std::sqrt;
    const T h = sqrt(T(2)) / T(2);
    EXPECT_LE(orient::max_abs(out[1] - Quat<T>::from_xyzw(T(0), h, T(0), h)),
              T(2) * orient::epsilon<T>());
}

TYPED_TEST(BatchTest, NlerpWithinAnUlpOfScalarExactAtEnds) {
    using T = TypeParam;
    const auto a = test_quats<T>(random_count<T>(), 9);
    auto b = test_quats<T>(random_count<T>(), 10);
    // Nearly equal and nearly opposite keys.
    b[0] = a[0], b[1] = -a[1];
    b[2] = orient::normalize(a[2] +
                             Quat<T>::from_xyzw(T(0), T(1e-3), T(0), T(0)) * orient::epsilon<T>());
    std::vector<T> ts(a.size());
    orient::test::RandomQuats rq(11);
    for (auto& t : ts)
        t = T(rq.uniform(-0.5, 1.5));
    ts[3] = T(0), ts[4] = T(1), ts[5] = T(0.5);
    std::vector<Quat<T>> per(a.size());
    batch::nlerp<T>(a, b, ts, std::span(per));
    QuatArrays<T> sa(a), sb(b), sper(a.size());
    batch::nlerp<T>(sa.view(), sb.view(), ts, sper.view());
    for (std::size_t i = 0; i < a.size(); ++i) {
        const Quat<T> s = orient::nlerp(a[i], b[i], ts[i]);
        if (ts[i] == T(0) || ts[i] == T(1)) {
            EXPECT_EQ(per[i], s) << "nlerp end point, element " << i;
        } else {
            EXPECT_LE(orient::max_abs(per[i] - s) / orient::epsilon<T>(), T(1.5))
                << "nlerp element " << i << ": " << per[i] << " vs " << s;
        }
        expect_same(sper.view()[i], per[i], "nlerp SoA", i);
    }
    for (const T& t : {T(0), T(1), T(0.3)}) {
        std::vector<Quat<T>> one(a.size());
        batch::nlerp<T>(a, b, t, std::span(one));
        QuatArrays<T> sone(a.size());
        batch::nlerp<T>(sa.view(), sb.view(), t, sone.view());
        for (std::size_t i = 0; i < a.size(); ++i) {
            const Quat<T> s = orient::nlerp(a[i], b[i], t);
            if (t == T(0) || t == T(1))
                EXPECT_EQ(one[i], s) << "nlerp(t = " << t << ") element " << i;
            else
                EXPECT_LE(orient::max_abs(one[i] - s) / orient::epsilon<T>(), T(1.5)) << i;
            expect_same(sone.view()[i], one[i], "nlerp SoA, one t", i);
        }
        // In place, out = a and out = b exactly (the array-of-structures form runs in blocks of
        // component arrays: each block is read before it is written).
        std::vector<Quat<T>> into_a = a, into_b = b;
        batch::nlerp<T>(into_a, b, t, std::span(into_a));
        batch::nlerp<T>(a, into_b, t, std::span(into_b));
        for (std::size_t i = 0; i < a.size(); ++i) {
            expect_same(into_a[i], one[i], "nlerp in place of a", i);
            expect_same(into_b[i], one[i], "nlerp in place of b", i);
        }
    }
}

TYPED_TEST(BatchTest, SlerpEqualsScalar) {
    using T = TypeParam;
    const auto a = test_quats<T>(random_count<T>(), 12);
    auto b = test_quats<T>(random_count<T>(), 13);
    b[0] = a[0], b[1] = -a[1];
    std::vector<T> ts(a.size());
    orient::test::RandomQuats rq(14);
    for (auto& t : ts)
        t = T(rq.uniform(-0.5, 1.5));
    std::vector<Quat<T>> per(a.size()), one(a.size());
    batch::slerp<T>(a, b, ts, std::span(per));
    batch::slerp<T>(a, b, T(0.25), std::span(one));
    QuatArrays<T> sa(a), sb(b), sone(a.size()), sper(a.size());
    batch::slerp<T>(sa.view(), sb.view(), T(0.25), sone.view());
    batch::slerp<T>(sa.view(), sb.view(), ts, sper.view());
    for (std::size_t i = 0; i < a.size(); ++i) {
        expect_same(per[i], orient::slerp(a[i], b[i], ts[i]), "slerp", i);
        expect_same(one[i], orient::slerp(a[i], b[i], T(0.25)), "slerp, one t", i);
        expect_same(sone.view()[i], one[i], "slerp SoA", i);
        expect_same(sper.view()[i], per[i], "slerp SoA, t per pair", i);
    }
}

TYPED_TEST(BatchTest, SlerpFastWithinFewEpsOfScalarSlerpFast) {
    using T = TypeParam;
    const auto a = test_quats<T>(random_count<T>(), 19);
    auto b = test_quats<T>(random_count<T>(), 20);
    b[0] = a[0], b[1] = -a[1];
    std::vector<T> ts(a.size());
    orient::test::RandomQuats rq(21);
    for (auto& t : ts)
        t = T(rq.uniform(0, 1));
    ts[2] = T(0), ts[3] = T(1), ts[4] = T(0.5);
    std::vector<Quat<T>> per(a.size());
    batch::slerp_fast<T>(a, b, ts, std::span(per));
    QuatArrays<T> sa(a), sb(b), sper(a.size());
    batch::slerp_fast<T>(sa.view(), sb.view(), ts, sper.view());
    for (std::size_t i = 0; i < a.size(); ++i) {
        expect_same(sper.view()[i], per[i], "slerp_fast SoA, t per pair", i);
        const Quat<T> s = orient::slerp_fast(a[i], b[i], ts[i]);
        // The midpoint is normalised by x·(1/n) instead of x/n, and cos of the half arc derived
        // from it: a few ε apart.
        EXPECT_LE(orient::max_abs(per[i] - s) / orient::epsilon<T>(), T(6))
            << "slerp_fast element " << i << " t = " << ts[i] << ": " << per[i] << " vs " << s;
        if (ts[i] == T(0)) {
            EXPECT_EQ(per[i], a[i]) << i;
        }
    }
    // 0.5 and the next number after it: the last t on the first half and the first on the second.
    for (const T& t : {T(0.2), T(0.5), T(0.8), T(0.5) + orient::epsilon<T>() / T(2)}) {
        std::vector<Quat<T>> one(a.size());
        batch::slerp_fast<T>(a, b, t, std::span(one));
        QuatArrays<T> sone(a.size());
        batch::slerp_fast<T>(sa.view(), sb.view(), t, sone.view());
        for (std::size_t i = 0; i < a.size(); ++i) {
            EXPECT_LE(orient::max_abs(one[i] - orient::slerp_fast(a[i], b[i], t)) /
                          orient::epsilon<T>(),
                      T(6))
                << "slerp_fast(t = " << t << ") element " << i;
            expect_same(sone.view()[i], one[i], "slerp_fast SoA", i);
        }
        // One t takes the kernel of its half of the arc (no per-element choice of the half's
        // ends); a t per pair chooses per element: the same values.
        const std::vector<T> same_t(a.size(), t);
        std::vector<Quat<T>> per_pair(a.size());
        batch::slerp_fast<T>(a, b, same_t, std::span(per_pair));
        for (std::size_t i = 0; i < a.size(); ++i)
            expect_same(one[i], per_pair[i], "slerp_fast, one t against t per pair", i);
        std::vector<Quat<T>> into_a = a;
        batch::slerp_fast<T>(into_a, b, t, std::span(into_a));
        for (std::size_t i = 0; i < a.size(); ++i)
            expect_same(into_a[i], one[i], "slerp_fast in place", i);
    }
}

TYPED_TEST(BatchTest, AxisAngleAndRotationVectorMatchScalar) {
    using T = TypeParam;
    const auto q = test_quats<T>(random_count<T>(), 15);
    std::vector<AxisAngle<T>> aa(q.size());
    std::vector<RotationVector<T>> rv(q.size());
    std::vector<Quat<T>> from_aa(q.size()), from_rv(q.size());
    batch::to_axis_angle<T>(q, std::span(aa));
    batch::to_rotation_vector<T>(q, std::span(rv));
    batch::to_quat<T>(std::span<const AxisAngle<T>>(aa), std::span(from_aa));
    batch::to_quat<T>(std::span<const RotationVector<T>>(rv), std::span(from_rv));
    for (std::size_t i = 0; i < q.size(); ++i) {
        const AxisAngle<T> s = orient::to_axis_angle(q[i]);
        expect_same(aa[i].axis, s.axis, "to_axis_angle axis", i);
        EXPECT_TRUE(same_bits(aa[i].angle, s.angle)) << i;
        expect_close(rv[i].v, orient::to_rotation_vector(q[i]).v, "to_rotation_vector", i);
        expect_close(from_aa[i], orient::to_quat(aa[i]), "to_quat(axis angle)", i);
        expect_close(from_rv[i], orient::to_quat(rv[i]), "to_quat(rotation vector)", i);
    }
}

// to_euler: float and double have their own vectorised kernel (orient/batch/euler.hpp), which
// computes the middle angle by another formula: it equals the scalar to_euler within a few ulps,
// and its lock decision may differ only within rounding of the threshold (then the two results
// are the same rotation within the lock tolerance). Every batch result is also checked as a
// rotation against the input in 50 digits: within the core's conversion bound. to_quat is
// vectorised too (sin and cos of orient/detail/sincos.hpp): within 4 ε of the scalar to_quat.
// Other types are the scalar functions element by element: the same bits.
template<class T>
void expect_euler_matches_scalar(const std::array<T, 3>& got, bool got_locked,
                                 const orient::EulerResult<T>& scalar, const Quat<T>& q,
                                 const EulerSequence& s, std::size_t i, double& worst_ulps,
                                 double& worst_eps) {
    const Quat<T> back = orient::to_quat(orient::EulerAngles<T>(s, got));
    // The rotation of the angles against the input, in 50 digits (to_quat's own error included).
    const double err = orient::test::error_in_eps(back, q);
    worst_eps = std::max(worst_eps, err);
    if (got_locked == scalar.gimbal_lock) {
        EXPECT_LE(err, orient::test::conversion_bound<T>() + (got_locked ? 2.0 : 0.0))
            << s << " element " << i << ": " << q;
    } else {
        // Decided differently at the threshold: the same rotation within the lock tolerance.
        EXPECT_LE(err, 2.0 + orient::test::conversion_bound<T>()) << s << " element " << i;
        return;
    }
    if (!detail_vectorised<T>()) {
        expect_same(got, scalar.angles.angles, s.name().c_str(), i);
        return;
    }
    for (std::size_t k = 0; k < 3; ++k) {
        const double u = double(angle_ulps_apart(got[k], scalar.angles.angles[k]));
        worst_ulps = std::max(worst_ulps, u);
        EXPECT_LE(u, 4.0) << s << " element " << i << " angle " << k << ": " << got[k] << " vs "
                          << scalar.angles.angles[k];
    }
}

TYPED_TEST(BatchTest, EulerBothWaysMatchScalarInEverySequence) {
    using T = TypeParam;
    const auto q = test_quats<T>(std::is_floating_point_v<T> ? 200 : 10, 16);
    QuatArrays<T> sq(q);
    std::vector<T> e0(q.size()), e1(q.size()), e2(q.size());
    double worst_ulps = 0, worst_eps = 0;
    int sequence_index = 0;
    for (const EulerSequence& s : orient::seq::all) {
        // The Boost type under the sanitizers (about 1 ms per element): every fourth sequence.
        if (!std::is_floating_point_v<T> && orient::test::sanitized && sequence_index++ % 4 != 0)
            continue;
        std::vector<std::array<T, 3>> angles(q.size());
        std::unique_ptr<bool[]> locked(new bool[q.size()]), slocked(new bool[q.size()]);
        batch::to_euler<T>(q, s, std::span(angles), std::span(locked.get(), q.size()));
        batch::to_euler<T>(sq.view(), s, batch::EulerAnglesSoA<T>(e0, e1, e2),
                           std::span(slocked.get(), q.size()));
        std::vector<Quat<T>> back(q.size());
        batch::to_quat<T>(angles, s, std::span(back));
        QuatArrays<T> sback(q.size());
        batch::to_quat<T>(batch::EulerAnglesSoA<const T>(e0, e1, e2), s, sback.view());
        for (std::size_t i = 0; i < q.size(); ++i) {
            const orient::EulerResult<T> r = orient::to_euler(q[i], s);
            expect_euler_matches_scalar(angles[i], locked[i], r, q[i], s, i, worst_ulps, worst_eps);
            // The two layouts run the same kernel: the same bits.
            expect_same(std::array<T, 3>{e0[i], e1[i], e2[i]}, angles[i], "to_euler SoA", i);
            EXPECT_EQ(slocked[i], locked[i]) << s << " element " << i;
            expect_close(back[i], orient::to_quat(orient::EulerAngles<T>(s, angles[i])),
                         "to_quat(euler)", i);
            expect_same(sback.view()[i], back[i], "to_quat(euler) SoA", i);
        }
    }
    std::cout << "[ measured ] batch to_euler vs scalar: worst " << worst_ulps
              << " ulps of pi per angle; as a rotation vs the input (50 digits): worst "
              << worst_eps << " eps\n";
}

// Quaternions far from unit length (outside the vectorised kernel's range, recomputed by the
// scalar path) and inside it, mixed in one array: each element as the scalar to_euler of it.
TYPED_TEST(BatchTest, EulerOfQuaternionsOfAnyScale) {
    using T = TypeParam;
    if constexpr (std::is_floating_point_v<T>) {
        const auto base = test_quats<T>(64, 21);
        const T scales[] = {T(1),
                            T(1e-30),
                            T(1e30),
                            T(3e-19),
                            T(7e18),
                            T(1e-10),
                            T(1e10),
                            T(0.25),
                            std::numeric_limits<T>::min() * T(64),
                            std::numeric_limits<T>::max() / T(64)};
        std::vector<Quat<T>> q;
        for (std::size_t i = 0; i < base.size(); ++i)
            q.push_back(base[i] * scales[i % std::size(scales)]);
        std::vector<std::array<T, 3>> a(q.size());
        std::unique_ptr<bool[]> locked(new bool[q.size()]);
        batch::to_euler<T>(q, orient::seq::ZYX, std::span(a), std::span(locked.get(), q.size()));
        double worst_ulps = 0, worst_eps = 0;
        for (std::size_t i = 0; i < q.size(); ++i)
            expect_euler_matches_scalar(a[i], locked[i], orient::to_euler(q[i], orient::seq::ZYX),
                                        q[i], orient::seq::ZYX, i, worst_ulps, worst_eps);
    }
}

TYPED_TEST(BatchTest, EulerByHandAndLockFlag) {
    using T = TypeParam;
    // 90° about z then nothing else: intrinsic ZYX (π/2, 0, 0); pitch +90° in ZYX is gimbal lock.
    const std::vector<Quat<T>> q = {orient::rotation_z(orient::half_pi<T>()),
                                    orient::rotation_y(orient::half_pi<T>())};
    std::vector<std::array<T, 3>> a(2);
    std::unique_ptr<bool[]> locked(new bool[2]);
    batch::to_euler<T>(q, orient::seq::ZYX, std::span(a), std::span(locked.get(), 2));
    const T tol = T(4) * orient::epsilon<T>();
    EXPECT_LE(orient::max_abs(Vec3<T>{a[0][0] - orient::half_pi<T>(), a[0][1], a[0][2]}), tol);
    EXPECT_FALSE(locked[0]);
    EXPECT_TRUE(locked[1]);
    EXPECT_EQ(a[1][2], T(0)); // third angle set to 0 at the lock
    EXPECT_LE(orient::max_abs(Vec3<T>{a[1][0], a[1][1] - orient::half_pi<T>(), a[1][2]}), tol);
}

template<class T>
class BatchThreadsTest : public ::testing::Test {};
using FloatTypes = ::testing::Types<float, double>;
TYPED_TEST_SUITE(BatchThreadsTest, FloatTypes);

TYPED_TEST(BatchThreadsTest, SeveralThreadsGiveTheSameBitsAsOne) {
    using T = TypeParam;
    const std::size_t n = 10007; // not a multiple of the 64-element chunk alignment
    orient::test::RandomQuats rq(17);
    std::vector<Quat<T>> a(n), b(n);
    for (std::size_t i = 0; i < n; ++i)
        a[i] = rq.next<T>(), b[i] = rq.next<T>();
    const auto v = test_vectors<T>(n, 18);
    for (const unsigned threads : {2u, 3u, 7u}) {
        const batch::parallel par(threads, 1);
        std::vector<Quat<T>> p1(n), p2(n), n1(n), n2(n), m1(n), m2(n);
        batch::multiply<T>(a, b, std::span(p1));
        batch::multiply<T>(a, b, std::span(p2), par);
        batch::nlerp<T>(a, b, T(0.3), std::span(n1));
        batch::nlerp<T>(a, b, T(0.3), std::span(n2), par);
        batch::normalize<T>(a, std::span(m1));
        batch::normalize<T>(a, std::span(m2), par);
        std::vector<Vec3<T>> r1(n), r2(n);
        batch::rotate<T>(a, v, std::span(r1));
        batch::rotate<T>(a, v, std::span(r2), par);
        std::vector<std::array<T, 3>> e1(n), e2(n);
        batch::to_euler<T>(a, orient::seq::zxz, std::span(e1));
        batch::to_euler<T>(a, orient::seq::zxz, std::span(e2), {},
                           orient::default_gimbal_lock_tolerance<T>(), par);
        if (!contraction_possible) {
            EXPECT_EQ(0, std::memcmp(p1.data(), p2.data(), n * sizeof(Quat<T>))) << threads;
            EXPECT_EQ(0, std::memcmp(n1.data(), n2.data(), n * sizeof(Quat<T>))) << threads;
            EXPECT_EQ(0, std::memcmp(m1.data(), m2.data(), n * sizeof(Quat<T>))) << threads;
            EXPECT_EQ(0, std::memcmp(r1.data(), r2.data(), n * sizeof(Vec3<T>))) << threads;
            EXPECT_EQ(0, std::memcmp(e1.data(), e2.data(), n * sizeof(std::array<T, 3>)))
                << threads;
        } else {
            // With FMA contraction the vector loop and its scalar remainder may round an element
            // differently, and chunk edges move elements between them: a few ulps.
            for (std::size_t i = 0; i < n; ++i) {
                expect_same(p2[i], p1[i], "multiply, threads", i);
                expect_same(n2[i], n1[i], "nlerp, threads", i);
                expect_same(m2[i], m1[i], "normalize, threads", i);
                expect_same(r2[i], r1[i], "rotate, threads", i);
                expect_same(e2[i], e1[i], "to_euler, threads", i);
            }
        }
    }
}

template<class T>
class BatchBlocksTest : public ::testing::Test {};
TYPED_TEST_SUITE(BatchBlocksTest, FloatTypes);

// The array-of-structures matrix kernels move matrices into element arrays and back in SIMD
// registers (orient/batch/matrix_elements.hpp): every count of a block, at every offset into an
// array, moves each value exactly and reads and writes nothing outside its matrices (the loads
// from arrays of exactly `count` matrices, which ASan checks; the stores between guard values).
TYPED_TEST(BatchBlocksTest, MatrixElementsMoveExactlyAndStayInsideTheirMatrices) {
    using T = TypeParam;
    namespace bd = orient::batch::detail;
    // Distinct values: element (r, c) of matrix e is e + (3r + c)/16 (exact in float for e < 2^19).
    const auto value = [](std::size_t e, std::size_t k) { return T(e) + T(k) / T(16); };
    const T guard = T(-12345.5);
    for (std::size_t count = 0; count <= bd::aos_block; ++count) {
        std::vector<Mat3<T>> a(count);
        for (std::size_t e = 0; e < count; ++e)
            for (std::size_t k = 0; k < 9; ++k)
                a[e].m[k / 3][k % 3] = value(e, k);
        // On the heap: GCC 12.2 at -O2 gave a 9 KB block declared in this loop the stack slot of
        // a GoogleTest assertion result in the loop below (its expansion's partition map lists
        // both in one partition; -fstack-reuse=none or a block declared outside the loop avoids
        // it), and the result's bytes overwrote the first two elements.
        const auto owned = std::make_unique<bd::Mat3Block<T>>();
        bd::Mat3Block<T>& block = *owned;
        block.load(a.data(), count);
        for (std::size_t e = 0; e < count; ++e)
            for (std::size_t k = 0; k < 9; ++k)
                ASSERT_EQ(block.m[k][e], value(e, k))
                    << "load, count " << count << ", matrix " << e << ", element " << k;
        // Stored into the middle of an array of guard matrices, from every offset 0..3.
        for (std::size_t offset = 0; offset < 4; ++offset) {
            Mat3<T> g;
            for (std::size_t k = 0; k < 9; ++k)
                g.m[k / 3][k % 3] = guard;
            std::vector<Mat3<T>> out(count + offset + 1, g);
            block.store(out.data() + offset, count);
            for (std::size_t e = 0; e < out.size(); ++e)
                for (std::size_t k = 0; k < 9; ++k) {
                    const bool written = e >= offset && e < offset + count;
                    ASSERT_EQ(out[e].m[k / 3][k % 3], written ? value(e - offset, k) : guard)
                        << "store, count " << count << ", offset " << offset << ", matrix " << e
                        << ", element " << k;
                }
        }
    }
}

// The square roots the Euler and axis-angle kernels take in a pass over a block
// (orient/batch/square_root.hpp): every element correctly rounded, at every length 0 … 40 (full
// 256-bit and 128-bit vectors and single elements) and every offset 0 … 7 into an array, and
// nothing outside [0, m) written. The reference for float is the double square root rounded to
// float (double has more than 2·24 + 2 bits, so that rounding is the correctly rounded float
// root), for double std::sqrt (IEEE 754's correctly rounded root); the inputs span the exponent
// range, with 0, −0, subnormals, the largest finite value, +∞ and NaN.
TYPED_TEST(BatchBlocksTest, SquareRootsInPlaceAreCorrectlyRoundedAtEveryLengthAndOffset) {
    using T = TypeParam;
    using L = std::numeric_limits<T>;
    std::mt19937_64 gen(29);
    std::uniform_real_distribution<double> mantissa(1.0, 2.0);
    std::uniform_int_distribution<int> exponent(L::min_exponent - L::digits, L::max_exponent - 1);
    std::vector<T> values = {T(0),     -T(0),         L::denorm_min(), L::min(),
                             L::max(), L::infinity(), L::quiet_NaN(),  T(1),
                             T(2),     T(4)};
    while (values.size() < 48)
        values.push_back(std::ldexp(T(mantissa(gen)), exponent(gen)));
    const auto reference = [](T x) {
        if constexpr (std::is_same_v<T, float>)
            return static_cast<float>(std::sqrt(static_cast<double>(x)));
        else
            return std::sqrt(x);
    };
    const T guard = T(-7.25);
    for (std::size_t m = 0; m <= 40; ++m)
        for (std::size_t offset = 0; offset < 8; ++offset) {
            std::vector<T> x(offset + m + 1, guard);
            for (std::size_t e = 0; e < m; ++e)
                x[offset + e] = values[(e + 5 * offset) % values.size()];
            orient::batch::detail::square_roots_in_place(x.data() + offset, m);
            for (std::size_t i = 0; i < x.size(); ++i) {
                const bool inside = i >= offset && i < offset + m;
                const T want =
                    inside ? reference(values[(i - offset + 5 * offset) % values.size()]) : guard;
                ASSERT_TRUE(orient::test::same_bits(x[i], want))
                    << "length " << m << ", offset " << offset << ", element " << i << ": " << x[i]
                    << " vs " << want;
            }
        }
}

// Built for a target without AVX2 on x86-64 (GCC, clang), the batch angle conversions run their
// kernels compiled for AVX2 where the processor has AVX2 (runtime dispatch,
// orient/batch/vector_target.hpp); the library's answers against the processor's own flags
// (/proc/cpuinfo on Linux), in this program and its " (no dispatch)" build.
TEST(BatchDispatch, AngleKernelsRunWhereTheProcessorCan) {
    namespace bd = orient::batch::detail;
    EXPECT_FALSE(bd::angle_kernels_run<long double>()); // never: the scalar conversions
    if (!bd::runtime_dispatch) {
        EXPECT_FALSE(bd::cpu_has_avx2());
    }
#if defined(__linux__) && defined(__x86_64__)
    std::ifstream cpuinfo("/proc/cpuinfo");
    bool avx2 = false, found = false;
    for (std::string line; !found && std::getline(cpuinfo, line);) {
        if (line.rfind("flags", 0) != 0) continue;
        found = true;
        std::istringstream words(line);
        for (std::string w; words >> w;)
            avx2 |= w == "avx2";
    }
    if (!found) GTEST_SKIP() << "no flags line in /proc/cpuinfo";
    if (bd::runtime_dispatch) {
        EXPECT_EQ(bd::cpu_has_avx2(), avx2);
    }
    for (const bool runs : {bd::angle_kernels_run<float>(), bd::angle_kernels_run<double>()})
        EXPECT_EQ(runs, bd::angle_kernels_vectorise<float> || (bd::runtime_dispatch && avx2))
            << "avx2 " << avx2 << ", dispatch " << bd::runtime_dispatch;
#endif
}

TEST(BatchArguments, MismatchedLengthsAndShortSequencesThrow) {
    std::vector<Quat<double>> a(4), b(5), out(4);
    EXPECT_THROW(batch::multiply<double>(a, b, std::span(out)), orient::invalid_input);
    EXPECT_THROW(batch::normalize<double>(b, std::span(out)), orient::invalid_input);
    std::vector<double> x(3), y(4);
    EXPECT_THROW(batch::QuatSoA<double>(x, y, y, y), orient::invalid_input);
    std::vector<std::array<double, 3>> e(4);
    EXPECT_THROW(batch::to_euler<double>(a, EulerSequence("ZY"), std::span(e)),
                 orient::invalid_input);
    EXPECT_THROW(batch::to_quat<double>(e, EulerSequence("x"), std::span(out)),
                 orient::invalid_input);
    // An empty batch is fine.
    std::vector<Quat<double>> none;
    EXPECT_NO_THROW(batch::multiply<double>(none, none, std::span(none), batch::parallel(4)));
}

} // namespace
