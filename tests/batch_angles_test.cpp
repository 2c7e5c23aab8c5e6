// tests/batch_angles_test.cpp: the vectorised batch conversions that need sin, cos or atan2 per
// element (orient/batch/axis_angle.hpp, and to_quat of orient/batch/euler.hpp) against the
// scalar conversions they batch, element by element: axis/angle → quaternion, rotation vector →
// quaternion, quaternion → axis/angle and → rotation vector, Euler angles → quaternion in all 24
// conventions, array of structures and structure of arrays, float and double (within a stated
// bound in ε, rotations compared as rotations, w ≥ 0 kept), on random inputs and on the hard
// cases (zero, tiny and half-turn angles, angles beyond π, negative and beyond sincos's range,
// gimbal lock, non-unit, huge, tiny and NaN input: those the kernels hand to the scalar function
// must come out bit for bit as it gives them); lengths that are not a multiple of the vector
// width or of the block; in place; several threads; long double bit for bit. The Euler results
// are also checked as rotations against a 50-digit evaluation of the same angles.
#include "support/bits.hpp"
#include "support/orient_test.hpp"

#include <orient/batch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace {

using orient::AxisAngle;
using orient::EulerSequence;
using orient::Quat;
using orient::RotationVector;
using orient::Vec3;
namespace batch = orient::batch;

using orient::test::same_bits;

/// The bound of a vectorised element against the scalar one, in ε of T (relative to the
/// quantity's scale): each sin, cos or atan2 within an ulp of either side's, a few roundings.
constexpr double kBound = 6.0;

/// max |a − b| over the components, in ε·scale, with q and −q alike (quaternions).
template<class T>
double quat_apart(const Quat<T>& a, const Quat<T>& b) {
    const T d = std::min(orient::max_abs(a - b), orient::max_abs(a + b));
    return double(d / (orient::epsilon<T>() * (T(1) + orient::max_abs(b))));
}
template<class T>
double vec_apart(const Vec3<T>& a, const Vec3<T>& b, T scale) {
    return double(orient::max_abs(a - b) / (orient::epsilon<T>() * scale));
}

/// A vectorised result against the scalar one: bit for bit when the scalar path made it
/// (`exact`), else within kBound and with w ≥ 0. Returns the distance in ε.
template<class T>
double expect_quat_matches(const Quat<T>& got, const Quat<T>& want, bool exact, const char* what,
                           std::size_t i) {
    if (exact || !orient::is_finite(want)) {
        EXPECT_TRUE(same_bits(got, want))
            << what << " element " << i << ": " << got << " vs " << want;
        return 0;
    }
    const double d = quat_apart(got, want);
    EXPECT_LE(d, kBound) << what << " element " << i << ": " << got << " vs " << want;
    EXPECT_GE(got.w, T(0)) << what << " element " << i << ": " << got;
    return d;
}

template<class T>
class BatchAngles : public ::testing::Test {};
using Builtins = ::testing::Types<float, double>;
TYPED_TEST_SUITE(BatchAngles, Builtins);

/// Lengths that exercise the vector loops' remainders and the blocks' edges.
const std::size_t kLengths[] = {0, 1, 3, 7, 15, 17, 33, 255, 256, 257, 1003};

/// Unit axes with angles: random (both signs, up to 4π), then the hard cases.
template<class T>
std::vector<AxisAngle<T>> test_axis_angles(std::size_t random_count, std::uint64_t seed) {
    orient::test::RandomQuats rq(seed);
    std::vector<AxisAngle<T>> v;
    const auto axis = [&] {
        const Quat<double> q = rq.next<double>();
        const Vec3<double> a = orient::normalized(Vec3<double>{q.x, q.y, q.z});
        return Vec3<T>{T(a.x), T(a.y), T(a.z)};
    };
    for (std::size_t i = 0; i < random_count; ++i)
        v.push_back({axis(), T(rq.uniform(-4 * M_PI, 4 * M_PI))});
    const T pi = orient::pi<T>();
    const T hard[] = {T(0),
                      T(-0.0),
                      T(1e-20),
                      T(-1e-20),
                      T(1e-6),
                      pi - T(1e-7),
                      pi,
                      -pi,
                      std::nextafter(pi, T(4)),
                      T(5),
                      T(-5),
                      2 * pi,
                      3 * pi,
                      T(1000.5),
                      T(3e6),     // the half within sincos's range (2^21)
                      T(0x1p+22), // the half at its bound
                      std::nextafter(T(0x1p+22), T(1e30)),
                      T(1e7),
                      T(-1e30),
                      std::numeric_limits<T>::infinity(),
                      std::numeric_limits<T>::quiet_NaN()};
    for (const T a : hard)
        for (int k = 0; k < 3; ++k)
            v.push_back({k == 0 ? Vec3<T>::unit_x() : axis(), a});
    return v;
}

/// Whether the kernels hand an angle (or a half-angle of an Euler triple) to the scalar path.
template<class T>
bool beyond_sincos(T angle) {
    return !(std::abs(angle / T(2)) <= T(0x1p+21));
}

TYPED_TEST(BatchAngles, AxisAngleToQuatMatchesScalar) {
    using T = TypeParam;
    const auto aa = test_axis_angles<T>(2000, 1);
    std::vector<Quat<T>> out(aa.size());
    batch::to_quat<T>(std::span<const AxisAngle<T>>(aa), std::span(out));
    double worst = 0;
    for (std::size_t i = 0; i < aa.size(); ++i)
        worst = std::max(worst, expect_quat_matches(out[i], orient::to_quat(aa[i]),
                                                    beyond_sincos(aa[i].angle), "to_quat(aa)", i));
    // The remainder loops: every prefix length gives the same elements.
    for (const std::size_t n : kLengths) {
        std::vector<Quat<T>> part(n);
        batch::to_quat<T>(std::span<const AxisAngle<T>>(aa.data(), n), std::span(part));
        for (std::size_t i = 0; i < n; ++i)
            ASSERT_TRUE(same_bits(part[i], out[i])) << "length " << n << " element " << i;
    }
    std::cout << "[ measured ] batch to_quat(axis angle) vs scalar: worst " << worst << " eps\n";
}

/// Rotation vectors: random directions and lengths up to 3π, then the hard cases.
template<class T>
std::vector<RotationVector<T>> test_rotation_vectors(std::size_t random_count, std::uint64_t seed) {
    std::vector<RotationVector<T>> v;
    for (const AxisAngle<T>& a : test_axis_angles<T>(random_count, seed))
        v.push_back({a.axis * a.angle});
    using L = std::numeric_limits<T>;
    const T lengths[] = {T(0), T(1e-30), T(1e-20), T(1e-10), T(1e-6), T(1e-3), L::max() / T(2)};
    for (const T s : lengths) {
        v.push_back({Vec3<T>{s, T(0), T(0)}});
        v.push_back({Vec3<T>{-s, s, s / T(3)}});
    }
    v.push_back({Vec3<T>{L::denorm_min(), T(0), T(0)}});
    v.push_back({Vec3<T>{L::max(), L::max(), T(0)}});
    v.push_back({Vec3<T>{L::quiet_NaN(), T(0), T(0)}});
    v.push_back({Vec3<T>{T(-0.0), T(0), T(-0.0)}});
    return v;
}

TYPED_TEST(BatchAngles, RotationVectorToQuatMatchesScalar) {
    using T = TypeParam;
    const auto rv = test_rotation_vectors<T>(2000, 2);
    std::vector<Quat<T>> out(rv.size());
    batch::to_quat<T>(std::span<const RotationVector<T>>(rv), std::span(out));
    double worst = 0;
    for (std::size_t i = 0; i < rv.size(); ++i) {
        const Vec3<T>& v = rv[i].v;
        const T n2 = orient::dot(v, v);
        // The kernel takes |r|² within the safe squares (or r = 0) and |r|/2 within sincos's
        // range; the rest is the scalar path's, bit for bit.
        const bool scalar_path = !(orient::detail::squared_norm_is_safe(n2) || n2 == T(0)) ||
                                 beyond_sincos(std::sqrt(n2));
        worst = std::max(worst, expect_quat_matches(out[i], orient::to_quat(rv[i]), scalar_path,
                                                    "to_quat(rv)", i));
    }
    for (const std::size_t n : kLengths) {
        std::vector<Quat<T>> part(n);
        batch::to_quat<T>(std::span<const RotationVector<T>>(rv.data(), n), std::span(part));
        for (std::size_t i = 0; i < n; ++i)
            ASSERT_TRUE(same_bits(part[i], out[i])) << "length " << n << " element " << i;
    }
    // The zero vector (here with signed zeros) gives the identity.
    EXPECT_EQ(out[rv.size() - 1], Quat<T>::identity()) << out[rv.size() - 1];
    std::cout << "[ measured ] batch to_quat(rotation vector) vs scalar: worst " << worst
              << " eps\n";
}

/// Quaternions: random unit ones and of other lengths, then the hard cases.
template<class T>
std::vector<Quat<T>> test_quats(std::size_t random_count, std::uint64_t seed) {
    orient::test::RandomQuats rq(seed);
    std::vector<Quat<T>> v;
    for (std::size_t i = 0; i < random_count; ++i) {
        const Quat<T> q = rq.next<T>();
        const T scale = i % 5 == 0 ? T(1) + T(rq.uniform(-1e-3, 1e-3)) : T(1);
        v.push_back(i % 2 ? q * scale : -q * scale);
    }
    using L = std::numeric_limits<T>;
    for (const T t : {T(0), T(1e-30), T(1e-20), T(1e-10), T(1e-6), T(1e-3)}) {
        const T w = std::sqrt(T(1) - t * t);
        v.push_back(Quat<T>::from_xyzw(t, T(0), T(0), w));         // a tiny turn
        v.push_back(Quat<T>::from_xyzw(-t, t, T(0), -w));          // the same, w < 0
        v.push_back(Quat<T>::from_xyzw(w, T(0), T(0), t));         // near a half turn
        v.push_back(Quat<T>::from_xyzw(T(0), -w / 2, w, -t / 3));  // near a half turn, w < 0
        v.push_back(Quat<T>::from_xyzw(t, t, t, w) * T(1000));     // not unit
        v.push_back(Quat<T>::from_xyzw(t, -t, T(0), w) * T(1e-3)); // not unit
    }
    v.push_back(Quat<T>::from_xyzw(T(1), T(0), T(0), T(0)));  // half turn: w = 0
    v.push_back(Quat<T>::from_xyzw(T(0), T(-1), T(0), T(0))); // half turn, tie-break
    v.push_back(Quat<T>::from_xyzw(T(0), T(0), T(0), T(-1)));
    v.push_back(Quat<T>::from_xyzw(T(3), T(-4), T(0), T(12)) * (L::max() / T(16)));
    v.push_back(Quat<T>::from_xyzw(T(3), T(-4), T(0), T(12)) * (L::min() * T(4)));
    v.push_back(Quat<T>::from_xyzw(L::denorm_min(), T(0), T(0), T(1)));
    v.push_back(Quat<T>::from_xyzw(L::quiet_NaN(), T(0), T(0), T(1)));
    return v;
}

/// Whether the quaternion → axis kernels hand q to the scalar path (their documented test).
template<class T>
bool quat_scalar_path(const Quat<T>& q) {
    const Vec3<T> v = q.vec();
    const T n2v = orient::dot(v, v);
    return !orient::detail::squared_norm_is_safe(orient::dot(q, q)) ||
           !(orient::detail::squared_norm_is_safe(n2v) || v == Vec3<T>{}) || q.w == T(0);
}

TYPED_TEST(BatchAngles, QuatToAxisAngleMatchesScalar) {
    using T = TypeParam;
    const auto q = test_quats<T>(2000, 3);
    std::vector<AxisAngle<T>> out(q.size());
    batch::to_axis_angle<T>(q, std::span(out));
    double worst_axis = 0, worst_angle = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
        const AxisAngle<T> s = orient::to_axis_angle(q[i]);
        if (quat_scalar_path(q[i])) {
            EXPECT_TRUE(same_bits(out[i].axis, s.axis) && same_bits(out[i].angle, s.angle))
                << "element " << i << ": " << q[i];
            continue;
        }
        const double da = vec_apart(out[i].axis, s.axis, T(1));
        const double dt = double(std::abs(out[i].angle - s.angle) /
                                 (orient::epsilon<T>() * std::max(s.angle, T(1e-30))));
        worst_axis = std::max(worst_axis, da);
        worst_angle = std::max(worst_angle, dt);
        EXPECT_LE(da, kBound) << "axis of element " << i << ": " << q[i];
        EXPECT_LE(dt, kBound) << "angle of element " << i << ": " << q[i] << ", " << out[i].angle
                              << " vs " << s.angle;
        EXPECT_GE(out[i].angle, T(0)) << i;
        EXPECT_LE(out[i].angle, orient::pi<T>()) << i;
    }
    for (const std::size_t n : kLengths) {
        std::vector<AxisAngle<T>> part(n);
        batch::to_axis_angle<T>(std::span<const Quat<T>>(q.data(), n), std::span(part));
        for (std::size_t i = 0; i < n; ++i)
            ASSERT_TRUE(same_bits(part[i].axis, out[i].axis) &&
                        same_bits(part[i].angle, out[i].angle))
                << "length " << n << " element " << i;
    }
    // The identity: axis (1, 0, 0), angle 0, from the vector kernel.
    std::vector<Quat<T>> ids(9, Quat<T>::identity());
    ids[4] = -Quat<T>::identity();
    std::vector<AxisAngle<T>> id_out(ids.size());
    batch::to_axis_angle<T>(ids, std::span(id_out));
    for (const AxisAngle<T>& a : id_out) {
        EXPECT_TRUE(same_bits(a.axis, Vec3<T>::unit_x())) << a.axis;
        EXPECT_TRUE(same_bits(a.angle, T(0))) << a.angle;
    }
    std::cout << "[ measured ] batch to_axis_angle vs scalar: worst axis " << worst_axis
              << " eps, angle " << worst_angle << " eps (relative)\n";
}

TYPED_TEST(BatchAngles, QuatToRotationVectorMatchesScalar) {
    using T = TypeParam;
    const auto q = test_quats<T>(2000, 4);
    std::vector<RotationVector<T>> out(q.size());
    batch::to_rotation_vector<T>(q, std::span(out));
    double worst = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
        const RotationVector<T> s = orient::to_rotation_vector(q[i]);
        // float is computed in double: only NaN, zero and w = 0 go to the scalar path.
        const bool scalar_path = std::is_same_v<T, float>
                                     ? quat_scalar_path(orient::test::quat_cast<double>(q[i]))
                                     : quat_scalar_path(q[i]);
        if (scalar_path) {
            EXPECT_TRUE(same_bits(out[i].v, s.v)) << "element " << i << ": " << q[i];
            continue;
        }
        const T len = orient::stable_norm(s.v);
        const double d = vec_apart(out[i].v, s.v, std::max(len, T(1e-30)));
        worst = std::max(worst, d);
        EXPECT_LE(d, kBound) << "element " << i << ": " << q[i] << ", " << out[i].v << " vs "
                             << s.v;
        EXPECT_LE(orient::stable_norm(out[i].v),
                  orient::pi<T>() * (T(1) + 4 * orient::epsilon<T>()));
    }
    for (const std::size_t n : kLengths) {
        std::vector<RotationVector<T>> part(n);
        batch::to_rotation_vector<T>(std::span<const Quat<T>>(q.data(), n), std::span(part));
        for (std::size_t i = 0; i < n; ++i)
            ASSERT_TRUE(same_bits(part[i].v, out[i].v)) << "length " << n << " element " << i;
    }
    std::vector<Quat<T>> ids(5, Quat<T>::identity());
    std::vector<RotationVector<T>> id_out(ids.size());
    batch::to_rotation_vector<T>(ids, std::span(id_out));
    for (const RotationVector<T>& r : id_out)
        EXPECT_TRUE(same_bits(r.v, Vec3<T>{})) << r.v;
    std::cout << "[ measured ] batch to_rotation_vector vs scalar: worst " << worst
              << " eps (relative to |r|)\n";
}

/// Euler triples: random (each angle in [−2π, 2π]), gimbal lock (middle angle at its limits),
/// zeros, and angles the kernel hands to the scalar path (beyond 2^22, NaN).
template<class T>
std::vector<std::array<T, 3>> test_euler_angles(const EulerSequence& s, std::size_t random_count,
                                                std::uint64_t seed) {
    orient::test::RandomQuats rq(seed);
    std::vector<std::array<T, 3>> v;
    const auto u = [&] { return T(rq.uniform(-2 * M_PI, 2 * M_PI)); };
    for (std::size_t i = 0; i < random_count; ++i)
        v.push_back({u(), u(), u()});
    const T pi = orient::pi<T>(), half = pi / 2;
    const T locks[] = {s.is_tait_bryan() ? half : T(0), s.is_tait_bryan() ? -half : pi};
    for (const T m : locks)
        for (int k = 0; k < 4; ++k)
            v.push_back({u(), m, k % 2 ? T(0) : u()});
    v.push_back({T(0), T(0), T(0)});
    v.push_back({T(-0.0), T(-0.0), T(-0.0)});
    v.push_back({pi, pi, pi});
    v.push_back({T(1e-20), T(-1e-6), T(3e6)});
    v.push_back({T(1e7), T(0.5), T(-0.5)});
    v.push_back({T(0.5), std::numeric_limits<T>::quiet_NaN(), T(-0.5)});
    v.push_back({T(0.5), T(0.25), std::numeric_limits<T>::infinity()});
    return v;
}

/// Whether the scalar to_quat(EulerAngles) takes the batch kernel's sincos in lanes, so that the
/// two agree bit for bit (where the compiler cannot contract either differently).
template<class T>
constexpr bool kernel_is_the_scalar =
    orient::detail::sincos_lanes_preferred<T>&& orient::batch::detail::angle_kernels_vectorise<T> &&
    !orient::test::fp_contraction_possible;

TYPED_TEST(BatchAngles, EulerToQuatMatchesScalarInEverySequence) {
    using T = TypeParam;
    using orient::test::Ref;
    double worst = 0, worst_ref = 0;
    const std::size_t count = orient::test::sanitized ? 150 : 600;
    for (const EulerSequence& s : orient::seq::all) {
        const auto angles = test_euler_angles<T>(s, count, 5);
        const std::size_t n = angles.size();
        std::vector<Quat<T>> out(n);
        batch::to_quat<T>(angles, s, std::span(out));
        std::vector<T> e0(n), e1(n), e2(n);
        for (std::size_t i = 0; i < n; ++i)
            e0[i] = angles[i][0], e1[i] = angles[i][1], e2[i] = angles[i][2];
        std::vector<T> x(n), y(n), z(n), w(n);
        batch::to_quat<T>(batch::EulerAnglesSoA<const T>(e0, e1, e2), s,
                          batch::QuatSoA<T>(x, y, z, w));
        for (std::size_t i = 0; i < n; ++i) {
            const auto& a = angles[i];
            const bool scalar_path = beyond_sincos(a[0]) || beyond_sincos(a[1]) ||
                                     beyond_sincos(a[2]) || out[i].w == T(0);
            const Quat<T> want = orient::to_quat(orient::EulerAngles<T>(s, a));
            worst = std::max(worst, expect_quat_matches(out[i], want,
                                                        scalar_path || kernel_is_the_scalar<T>,
                                                        "euler", i));
            // The two layouts run the same kernel: the same bits.
            EXPECT_TRUE(same_bits(Quat<T>::from_xyzw(x[i], y[i], z[i], w[i]), out[i]))
                << s << " SoA element " << i;
            // As a rotation, against the same angles in 50 digits (a sample: Boost's sin is slow).
            if (!scalar_path && i % 4 == 0) {
                const Quat<Ref> r =
                    orient::to_quat(orient::EulerAngles<Ref>(s, Ref(a[0]), Ref(a[1]), Ref(a[2])));
                const Ref d = orient::angle_between(
                    orient::normalize(orient::test::quat_cast<Ref>(out[i])), orient::normalize(r));
                const double e = static_cast<double>(d / Ref(orient::epsilon<T>()));
                worst_ref = std::max(worst_ref, e);
                EXPECT_LE(e, orient::test::conversion_bound<T>()) << s << " element " << i;
            }
        }
        // Remainders, and in place (the angles in three of the quaternion's own arrays).
        for (const std::size_t m : kLengths) {
            if (m > n) continue;
            std::vector<T> px(e0.begin(), e0.begin() + m), py(e1.begin(), e1.begin() + m),
                pz(e2.begin(), e2.begin() + m), pw(m);
            batch::to_quat<T>(batch::EulerAnglesSoA<const T>(px, py, pz), s,
                              batch::QuatSoA<T>(px, py, pz, pw));
            for (std::size_t i = 0; i < m; ++i)
                ASSERT_TRUE(same_bits(Quat<T>::from_xyzw(px[i], py[i], pz[i], pw[i]), out[i]))
                    << s << " in place, length " << m << " element " << i;
        }
    }
    std::cout << "[ measured ] batch to_quat(euler) vs scalar: worst " << worst
              << " eps; as a rotation vs 50 digits: worst " << worst_ref << " eps\n";
}

// Several threads give the same bits as one, and the size checks stay.
TYPED_TEST(BatchAngles, ThreadsAndSizeChecks) {
    using T = TypeParam;
    const batch::parallel two(2, 64);
    const auto aa = test_axis_angles<T>(3000, 6);
    std::vector<Quat<T>> one(aa.size()), many(aa.size());
    batch::to_quat<T>(std::span<const AxisAngle<T>>(aa), std::span(one));
    batch::to_quat<T>(std::span<const AxisAngle<T>>(aa), std::span(many), two);
    for (std::size_t i = 0; i < aa.size(); ++i)
        ASSERT_TRUE(same_bits(one[i], many[i])) << i;
    const auto q = test_quats<T>(3000, 7);
    std::vector<AxisAngle<T>> a1(q.size()), a2(q.size());
    batch::to_axis_angle<T>(q, std::span(a1));
    batch::to_axis_angle<T>(q, std::span(a2), two);
    for (std::size_t i = 0; i < q.size(); ++i)
        ASSERT_TRUE(same_bits(a1[i].axis, a2[i].axis) && same_bits(a1[i].angle, a2[i].angle)) << i;
    const auto e = test_euler_angles<T>(orient::seq::ZYX, 3000, 8);
    std::vector<Quat<T>> q1(e.size()), q2(e.size());
    batch::to_quat<T>(e, orient::seq::ZYX, std::span(q1));
    batch::to_quat<T>(e, orient::seq::ZYX, std::span(q2), two);
    for (std::size_t i = 0; i < e.size(); ++i)
        ASSERT_TRUE(same_bits(q1[i], q2[i])) << i;

    std::vector<Quat<T>> short_out(aa.size() - 1);
    EXPECT_THROW(batch::to_quat<T>(std::span<const AxisAngle<T>>(aa), std::span(short_out)),
                 orient::invalid_input);
    std::vector<RotationVector<T>> rv(q.size() + 1);
    EXPECT_THROW(batch::to_rotation_vector<T>(q, std::span(rv)), orient::invalid_input);
    EXPECT_THROW(batch::to_quat<T>(e, orient::seq::ZYX, std::span(short_out)),
                 orient::invalid_input);
    EXPECT_THROW(batch::to_quat<T>(e, EulerSequence("XY"), std::span(q1)), orient::invalid_input);
}

// A hand-worked value per kernel: 90° about z is (0, 0, sin 45°, cos 45°), and back.
TYPED_TEST(BatchAngles, ByHand) {
    using T = TypeParam;
    const T h = std::sqrt(T(0.5));
    const std::vector<AxisAngle<T>> aa{{Vec3<T>::unit_z(), orient::pi<T>() / 2}};
    std::vector<Quat<T>> q(1);
    batch::to_quat<T>(std::span<const AxisAngle<T>>(aa), std::span(q));
    EXPECT_LE(quat_apart(q[0], Quat<T>::from_xyzw(T(0), T(0), h, h)), 2.0) << q[0];
    const std::vector<std::array<T, 3>> e{{orient::pi<T>() / 2, T(0), T(0)}};
    batch::to_quat<T>(e, orient::seq::ZYX, std::span(q));
    EXPECT_LE(quat_apart(q[0], Quat<T>::from_xyzw(T(0), T(0), h, h)), 2.0) << q[0];
    std::vector<AxisAngle<T>> back(1);
    batch::to_axis_angle<T>(q, std::span(back));
    EXPECT_LE(vec_apart(back[0].axis, Vec3<T>::unit_z(), T(1)), 2.0) << back[0].axis;
    EXPECT_LE(std::abs(back[0].angle - orient::pi<T>() / 2), 4 * orient::epsilon<T>());
}

// long double keeps the scalar path: bit for bit.
TEST(BatchAnglesLongDouble, ScalarPathBitForBit) {
    using T = long double;
    const auto aa = test_axis_angles<T>(100, 9);
    std::vector<Quat<T>> out(aa.size());
    batch::to_quat<T>(std::span<const AxisAngle<T>>(aa), std::span(out));
    for (std::size_t i = 0; i < aa.size(); ++i)
        EXPECT_TRUE(same_bits(out[i], orient::to_quat(aa[i]))) << i;
    const auto rv = test_rotation_vectors<T>(100, 10);
    std::vector<Quat<T>> rq(rv.size());
    batch::to_quat<T>(std::span<const RotationVector<T>>(rv), std::span(rq));
    for (std::size_t i = 0; i < rv.size(); ++i)
        EXPECT_TRUE(same_bits(rq[i], orient::to_quat(rv[i]))) << i;
    const auto q = test_quats<T>(100, 11);
    std::vector<AxisAngle<T>> a(q.size());
    std::vector<RotationVector<T>> r(q.size());
    batch::to_axis_angle<T>(q, std::span(a));
    batch::to_rotation_vector<T>(q, std::span(r));
    for (std::size_t i = 0; i < q.size(); ++i) {
        const AxisAngle<T> s = orient::to_axis_angle(q[i]);
        EXPECT_TRUE(same_bits(a[i].axis, s.axis) && same_bits(a[i].angle, s.angle)) << i;
        EXPECT_TRUE(same_bits(r[i].v, orient::to_rotation_vector(q[i]).v)) << i;
    }
    for (const EulerSequence& s : orient::seq::all) {
        const auto e = test_euler_angles<T>(s, 20, 12);
        std::vector<Quat<T>> eq(e.size());
        batch::to_quat<T>(e, s, std::span(eq));
        std::vector<T> e0(e.size()), e1(e.size()), e2(e.size()), x(e.size()), y(e.size()),
            z(e.size()), w(e.size());
        for (std::size_t i = 0; i < e.size(); ++i)
            e0[i] = e[i][0], e1[i] = e[i][1], e2[i] = e[i][2];
        batch::to_quat<T>(batch::EulerAnglesSoA<const T>(e0, e1, e2), s,
                          batch::QuatSoA<T>(x, y, z, w));
        for (std::size_t i = 0; i < e.size(); ++i) {
            const Quat<T> want = orient::to_quat(orient::EulerAngles<T>(s, e[i]));
            EXPECT_TRUE(same_bits(eq[i], want)) << s << " " << i;
            EXPECT_TRUE(same_bits(Quat<T>::from_xyzw(x[i], y[i], z[i], w[i]), want))
                << s << " " << i;
        }
    }
}

} // namespace
