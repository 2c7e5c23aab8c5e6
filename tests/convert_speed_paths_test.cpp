// tests/convert_speed_paths_test.cpp: the scalar fast paths of the conversions are the same
// functions as the general forms they replace, bit for bit, at and beside their boundaries:
// - orient/detail/atan2.hpp: atan2_float_indexed and atan2_compensated_indexed (table lookups,
//   for scalar code) against atan2_float_selects and atan2_compensated_selects (the select form
//   the batch kernels vectorise), over random bit patterns, random Gaussian pairs, ratios at and
//   beside every switching point of both reductions, signed zeros, subnormal, top-binade,
//   infinite and NaN arguments; the first-quadrant forms atan2_nonnegative_compensated and
//   atan2_nonnegative_float_method, indexed against their select forms;
// - orient/convert/axis_angle.hpp: to_axis_angle (canonical(q)'s sign folded into the axis
//   factor, w = ±0 too) against to_axis_angle of canonical(q), and q against −q; to_quat(AxisAngle)
//   (w = |cos h|, the sign in the sine's factor) against canonical() of (axis·sin h, cos h), and
//   its float SSE form (orient/detail/axis_angle_quat_lanes.hpp) against its scalar form;
// - orient/quaternion.hpp: canonical's multiplication by copysign(1, w) against the sign flip by
//   branches it replaces, signed zeros included, and detail::canonical_sign (the batch
//   to_quat(Mat3)'s sign, by selects) against the same branches;
// - orient/interpolate.hpp: nlerp in SIMD lanes (orient/detail/quat_lanes.hpp) against its scalar
//   form; orient/convert/quaternion_matrix.hpp: to_mat3 in SIMD lanes
//   (orient/detail/quat_matrix_lanes.hpp) against quat_matrix_scaled, signed zeros included;
// - orient/convert/euler.hpp: to_euler's three atan2 in lanes (atan2_rounded_lanes) against the
//   three calls, in all 24 conventions, near and at gimbal lock too; to_quat(EulerAngles) with
//   orient's sincos in lanes against the batch kernel, which has always used it;
// - orient/interpolate.hpp: slerp's two polynomial weights in one two-lane evaluation
//   (slerp_weight_pair) against two slerp_weight_polynomial calls.
// Accuracy against 50-digit references is tested elsewhere (atan2_test.cpp, convert_test.cpp);
// here only the equality of the two forms.
#include "support/bits.hpp"
#include "support/orient_test.hpp"

#include <orient/batch.hpp>
#include <orient/detail/atan2.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace {

using orient::Quat;
using orient::Vec3;
using orient::detail::BitsOf;
using orient::test::same_bits;

/// Argument pairs (y, x) for the atan2 forms of T.
template<class T>
std::vector<std::pair<T, T>> atan2_arguments(int random_count) {
    using L = std::numeric_limits<T>;
    std::mt19937_64 rng(20261214);
    std::normal_distribution<double> gauss;
    std::vector<std::pair<T, T>> v;
    for (int i = 0; i < random_count; ++i) {
        // Any bit pattern (every exponent, subnormals, infinities, NaNs) ...
        v.emplace_back(std::bit_cast<T>(static_cast<BitsOf<T>>(rng())),
                       std::bit_cast<T>(static_cast<BitsOf<T>>(rng())));
        // ... and the arguments the conversions pass: components of random rotations.
        v.emplace_back(T(gauss(rng)), T(gauss(rng)));
        v.emplace_back(T(gauss(rng) * 1e-3), T(gauss(rng)));
    }
    // Ratios at and a few ulps beside the switching points of both reductions (atan2_float's
    // tan((2k + 1)π/32) and atan2_compensated's 0.1, 0.3, 0.535, 0.82), at the fixed points, and
    // y = ±x, in every quadrant, swapped, and at several scales.
    const double points[] = {0.1,
                             0.3,
                             0.535,
                             0.82,
                             0.09849140335716425,
                             0.30334668360734239,
                             0.53451113595079160,
                             0.82067879082866033,
                             51.0 / 256,
                             53.0 / 128,
                             171.0 / 256,
                             0.19891236737965800691,
                             0.41421356237309504880,
                             0.66817863791929891999,
                             1.0};
    const T scales[] = {
        T(1),    T(3), T(1e-30), T(1e30), L::min(), L::denorm_min() * T(1024), L::max() / T(4),
        L::max()};
    for (const double p : points)
        for (const T d : scales) {
            T n = T(p) * d;
            for (int u = 0; u < 4; ++u)
                n = std::nextafter(n, T(0));
            for (int u = 0; u < 9; ++u, n = std::nextafter(n, L::infinity()))
                for (const T sy : {T(1), T(-1)})
                    for (const T sx : {T(1), T(-1)}) {
                        v.emplace_back(sy * n, sx * d);
                        v.emplace_back(sy * d, sx * n);
                    }
        }
    // Zeros, subnormals, the top binade, infinities and NaN, with every other special value.
    const T special[] = {T(0),
                         -T(0),
                         L::denorm_min(),
                         -L::denorm_min(),
                         L::min() / T(3),
                         L::min(),
                         T(1),
                         -T(1),
                         T(0.5),
                         L::max(),
                         -L::max(),
                         std::ldexp(T(1.5), L::max_exponent - 1),
                         L::infinity(),
                         -L::infinity(),
                         L::quiet_NaN()};
    for (const T y : special)
        for (const T x : special)
            v.emplace_back(y, x);
    return v;
}

TEST(Atan2Forms, IndexedDoubleIsTheSelectForm) {
    const auto args = atan2_arguments<double>(orient::test::sweep_count(200000));
    int mismatches = 0;
    for (const auto& [y, x] : args) {
        const double got = orient::detail::atan2_compensated_indexed<double>(y, x);
        const double want = orient::detail::atan2_compensated_selects<double, false>(y, x);
        if (!same_bits(got, want) && ++mismatches <= 10)
            ADD_FAILURE() << "atan2(" << std::hexfloat << y << ", " << x << "): " << got << " vs "
                          << want;
        EXPECT_TRUE(same_bits(orient::detail::atan2_double(y, x), got));
        EXPECT_TRUE(same_bits(orient::detail::atan2_compensated<double, true>(y, x), want));
    }
    EXPECT_EQ(mismatches, 0) << "of " << args.size();
}

TEST(Atan2Forms, IndexedFloatIsTheSelectForm) {
    const auto args = atan2_arguments<float>(orient::test::sweep_count(200000));
    int mismatches = 0;
    for (const auto& [y, x] : args) {
        // atan2_float (evaluated in double): the scalar conversions' float atan2.
        const float got = orient::detail::atan2_float_indexed(y, x);
        const float want = orient::detail::atan2_float_selects<false>(y, x);
        if (!same_bits(got, want) && ++mismatches <= 10)
            ADD_FAILURE() << "atan2_float(" << std::hexfloat << y << ", " << x << "): " << got
                          << " vs " << want;
        EXPECT_TRUE(same_bits(orient::detail::atan2_float<false>(y, x), got));
        EXPECT_TRUE(same_bits(orient::detail::atan2_float<true>(y, x), want));
    }
    EXPECT_EQ(mismatches, 0) << "of " << args.size();
}

TEST(Atan2Forms, NonnegativeIndexedIsTheSelectForm) {
    // The first quadrant of atan2_arguments, in the compensated form's range, with rounded
    // squares; the float method for float arguments too (its squares exact).
    const auto args = atan2_arguments<double>(orient::test::sweep_count(200000));
    int mismatches = 0, counted = 0;
    for (const auto& [sy, sx] : args) {
        const double y = std::abs(sy), x = std::abs(sx), m = std::max(y, x);
        if (!(m >= 0x1p-459 && m <= 0x1p+509)) continue;
        ++counted;
        const double y2 = y * y, x2 = x * x;
        using orient::detail::atan2_nonnegative_compensated;
        using orient::detail::atan2_nonnegative_float_method;
        const double a = atan2_nonnegative_compensated<false>(y, x, y2, x2);
        const double b = atan2_nonnegative_compensated<true>(y, x, y2, x2);
        const double c = atan2_nonnegative_float_method<false>(y, x, y2, x2);
        const double d = atan2_nonnegative_float_method<true>(y, x, y2, x2);
        if (!(same_bits(a, b) && same_bits(c, d)) && ++mismatches <= 10)
            ADD_FAILURE() << "atan2(" << std::hexfloat << y << ", " << x << "): " << a << " vs "
                          << b << ", " << c << " vs " << d;
    }
    EXPECT_EQ(mismatches, 0) << "of " << counted;
    EXPECT_GT(counted, 1000);
}

/// a and b the same bits, or, where a·b + c may be contracted, within 4 ulp of the larger: there
/// the compiler fuses the two paths' terms differently (measured with -march=native: up to 2 ulp
/// in the axis).
template<class T>
bool same_bits_unless_contracted(T a, T b) {
    return orient::test::same_bits_unless_contracted(a, b, 4);
}

template<class T>
void expect_same_axis_angle(const orient::AxisAngle<T>& a, const orient::AxisAngle<T>& b,
                            const Quat<T>& q) {
    EXPECT_TRUE(same_bits_unless_contracted(a.angle, b.angle) &&
                same_bits_unless_contracted(a.axis.x, b.axis.x) &&
                same_bits_unless_contracted(a.axis.y, b.axis.y) &&
                same_bits_unless_contracted(a.axis.z, b.axis.z))
        << q << ": " << a.axis << ' ' << a.angle << " vs " << b.axis << ' ' << b.angle;
}

template<class T>
class AxisAngleFastPath : public ::testing::Test {};
using Builtins = ::testing::Types<float, double>;
TYPED_TEST_SUITE(AxisAngleFastPath, Builtins);

TYPED_TEST(AxisAngleFastPath, SignOfWInTheFactorIsTheCanonicalForm) {
    using T = TypeParam;
    std::mt19937_64 rng(77);
    std::normal_distribution<double> gauss;
    std::vector<Quat<T>> qs;
    for (int i = 0; i < orient::test::sweep_count(20000); ++i) {
        const double x = gauss(rng), y = gauss(rng), z = gauss(rng), w = gauss(rng);
        const double n = std::sqrt(x * x + y * y + z * z + w * w);
        qs.push_back(Quat<T>::from_xyzw(T(x / n), T(y / n), T(z / n), T(w / n)));
        // Near the identity and near 180° (w tiny, of either sign), and slightly non-unit.
        qs.push_back(Quat<T>::from_xyzw(T(x * 1e-5), T(y * 1e-5), T(z * 1e-5), T(w < 0 ? -1 : 1)));
        qs.push_back(Quat<T>::from_xyzw(T(x / n), T(y / n), T(z / n), T(w * 1e-6)));
        qs.push_back(Quat<T>::from_xyzw(T(x), T(y), T(z), T(w)));
    }
    // Signed zeros in the vector part, pure rotations about one axis, |v| subnormal (the
    // normalized() branch), and w = ±0 (the tie-break path itself).
    const T tiny = std::numeric_limits<T>::denorm_min() * T(5);
    for (const T w : {T(0.5), T(-0.5), T(1), T(-1), T(1e-30), T(-1e-30), T(0), -T(0)})
        for (const T x : {T(0), -T(0), T(0.25), T(-0.25), tiny, -tiny}) {
            qs.push_back(Quat<T>::from_xyzw(x, T(0), -T(0), w));
            qs.push_back(Quat<T>::from_xyzw(-T(0), x, T(0.5), w));
            qs.push_back(Quat<T>::from_xyzw(x, tiny, -tiny, w));
        }
    for (const Quat<T>& q : qs) {
        if (!orient::detail::squared_norm_is_safe(orient::squared_norm(q))) continue;
        if (q.w == T(0) && q.x == T(0) && q.y == T(0) && q.z == T(0)) continue;
        const orient::AxisAngle<T> got = orient::to_axis_angle(q);
        expect_same_axis_angle(got, orient::to_axis_angle(orient::canonical(q)), q);
        // q and −q are one rotation and, but for w = 0, one canonical quaternion: the same bits.
        if (q.w != T(0)) expect_same_axis_angle(orient::to_axis_angle(-q), got, q);
    }
}

/// canonical as it was written before its common case became q·copysign(1, w): the sign flip
/// decided by branches.
template<class T>
bool canonical_flips_by_branches(const Quat<T>& q) {
    if (q.w != T(0)) return q.w < T(0);
    if (q.x != T(0)) return q.x < T(0);
    if (q.y != T(0)) return q.y < T(0);
    return q.z < T(0);
}
template<class T>
Quat<T> canonical_by_branches(const Quat<T>& q) {
    return canonical_flips_by_branches(q) ? -q : q;
}

TYPED_TEST(AxisAngleFastPath, CanonicalByCopysignIsTheSignFlip) {
    using T = TypeParam;
    std::mt19937_64 rng(78);
    std::normal_distribution<double> gauss;
    std::vector<Quat<T>> qs;
    for (int i = 0; i < orient::test::sweep_count(20000); ++i) {
        const double x = gauss(rng), y = gauss(rng), z = gauss(rng), w = gauss(rng);
        qs.push_back(Quat<T>::from_xyzw(T(x), T(y), T(z), T(w)));
    }
    const T tiny = std::numeric_limits<T>::denorm_min();
    const T big = std::numeric_limits<T>::max();
    for (const T w : {T(0.5), T(-0.5), tiny, -tiny, big, -big, T(0), -T(0)})
        for (const T x : {T(0), -T(0), T(0.25), T(-0.25), tiny, -tiny})
            for (const T y : {T(0), -T(0), T(-2)}) {
                qs.push_back(Quat<T>::from_xyzw(x, y, -T(0), w));
                qs.push_back(Quat<T>::from_xyzw(x, y, T(-1), w));
                qs.push_back(Quat<T>::from_xyzw(y, x, T(0), w));
            }
    for (const Quat<T>& q : qs) {
        const Quat<T> got = orient::canonical(q), want = canonical_by_branches(q);
        EXPECT_TRUE(same_bits(got, want)) << q << ": " << got << " vs " << want;
    }
}

// detail::canonical_sign (the branch-free sign of the batch to_quat(Mat3): the first non-zero
// component found by selects) is the sign canonical_by_branches applies, for every combination of
// signed zeros, ±1, subnormals and NaN in the four components, and for random ones.
TYPED_TEST(AxisAngleFastPath, CanonicalSignIsTheBranchesSign) {
    using T = TypeParam;
    const T tiny = std::numeric_limits<T>::denorm_min();
    const T nan = std::numeric_limits<T>::quiet_NaN();
    const std::array<T, 7> values{T(0), -T(0), T(1), T(-1), tiny, -tiny, nan};
    std::vector<Quat<T>> qs;
    for (const T w : values)
        for (const T x : values)
            for (const T y : values)
                for (const T z : values)
                    qs.push_back(Quat<T>::from_xyzw(x, y, z, w));
    std::mt19937_64 rng(84);
    std::normal_distribution<double> gauss;
    for (int i = 0; i < orient::test::sweep_count(20000); ++i)
        qs.push_back(
            Quat<T>::from_xyzw(T(gauss(rng)), T(gauss(rng)), T(gauss(rng)), T(gauss(rng))));
    for (const Quat<T>& q : qs) {
        const T got = orient::detail::canonical_sign(q.x, q.y, q.z, q.w);
        EXPECT_EQ(got, canonical_flips_by_branches(q) ? T(-1) : T(1)) << q;
    }
}

TYPED_TEST(AxisAngleFastPath, AxisAngleToQuatIsTheCanonicalProduct) {
    using T = TypeParam;
    std::mt19937_64 rng(79);
    std::normal_distribution<double> gauss;
    std::uniform_real_distribution<double> uniform(-20, 20);
    std::vector<T> angles;
    for (int i = 0; i < orient::test::sweep_count(20000); ++i)
        angles.push_back(T(uniform(rng)));
    // Either side of every odd multiple of π up to 9π (where cos(θ/2) changes sign), ±0, tiny and
    // huge angles (outside any one turn).
    for (int k = -9; k <= 9; k += 2) {
        T a = T(k) * orient::pi<T>();
        for (int step = 0; step < 4; ++step) {
            angles.push_back(a), angles.push_back(-a);
            a = std::nextafter(a, std::numeric_limits<T>::infinity());
        }
    }
    for (const T a : {T(0), -T(0), T(1e-30), T(-1e-30), T(1e10), T(-3e7), T(2) * orient::pi<T>()})
        angles.push_back(a);
    for (const T angle : angles) {
        const double x = gauss(rng), y = gauss(rng), z = gauss(rng);
        const double n = std::sqrt(x * x + y * y + z * z);
        const Vec3<T> axis(T(x / n), T(y / n), T(z / n));
        const orient::AxisAngle<T> aa{axis, angle};
        const T h = angle / T(2);
        const Quat<T> want =
            orient::canonical(Quat<T>::from_scalar_vector(std::cos(h), axis * std::sin(h)));
        const Quat<T> got = orient::to_quat(aa);
        EXPECT_TRUE(same_bits(got, want)) << "angle " << angle << ": " << got << " vs " << want;
    }
}

// to_quat(AxisAngle<float>)'s SSE form (orient/detail/axis_angle_quat_lanes.hpp) gives
// detail::axis_angle_quat_scalar's bits from the same sine and cosine: random unit and non-unit
// axes, angles across many turns and at the sign changes of cos(θ/2), signed zeros, subnormal,
// huge, infinite and NaN angles, NaN and infinite axis components. Only multiplications by ±s and
// sign-bit operations: no contraction, so the bits are equal on every target.
TYPED_TEST(AxisAngleFastPath, LanesAreTheScalarForm) {
    using T = TypeParam;
    if constexpr (!orient::detail::axis_angle_quat_lanes_available<T>) {
        GTEST_SKIP() << "no SIMD form of to_quat(AxisAngle) for this type on this target";
    } else {
        constexpr T inf = std::numeric_limits<T>::infinity();
        const T nan = std::numeric_limits<T>::quiet_NaN();
        std::mt19937_64 rng(83);
        std::normal_distribution<double> gauss;
        std::uniform_real_distribution<double> uniform(-40, 40);
        std::vector<T> angles;
        for (int i = 0; i < orient::test::sweep_count(20000); ++i)
            angles.push_back(T(uniform(rng)));
        for (int k = -5; k <= 5; k += 2) {
            const T a = T(k) * orient::pi<T>();
            for (const T b : {a, std::nextafter(a, inf), std::nextafter(a, -inf)})
                angles.push_back(b);
        }
        for (const T a : {T(0), -T(0), std::numeric_limits<T>::denorm_min(), T(-1e-40), T(1e30),
                          T(-3e7), inf, -inf, nan, -nan})
            angles.push_back(a);
        std::vector<Vec3<T>> axes;
        for (int i = 0; i < 8; ++i) {
            const Vec3<T> v(T(gauss(rng)), T(gauss(rng)), T(gauss(rng)));
            axes.push_back(orient::normalized(v)), axes.push_back(v); // unit and not
        }
        for (const Vec3<T>& v : {Vec3<T>{0, 0, 0}, Vec3<T>{-T(0), T(0), -T(0)}, Vec3<T>{nan, 0, 1},
                                 Vec3<T>{0, inf, 0}, Vec3<T>{1, 0, -inf}})
            axes.push_back(v);
        int mismatches = 0, checked = 0;
        for (const T angle : angles)
            for (const Vec3<T>& axis : axes) {
                const orient::AxisAngle<T> aa{axis, angle};
                const T h = angle / T(2), s = std::sin(h), c = std::cos(h);
                const Quat<T> got = orient::detail::axis_angle_quat_lanes(aa, s, c),
                              want = orient::detail::axis_angle_quat_scalar(aa, s, c);
                ++checked;
                if (!same_bits(got, want) && ++mismatches <= 10)
                    ADD_FAILURE() << "axis " << axis << ", angle " << angle << ": " << got << " vs "
                                  << want;
            }
        EXPECT_EQ(mismatches, 0) << "of " << checked;
    }
}

/// a and b the same bits, or, where a·b + c may be contracted, within 4ε of each other: for
/// quantities of order 1 (angles in radians, unit quaternions' components) computed by two
/// paths that the compiler fuses differently, where a fused product in a cancelling difference
/// (b·c − a·d) moves a small result by many of its own ulps but not by more than that.
template<class T>
bool same_bits_unless_contracted_absolute(T a, T b) {
    if (!orient::test::fp_contraction_possible || std::isnan(a) || std::isnan(b))
        return same_bits(a, b);
    using std::abs;
    return abs(a - b) <= T(4) * std::numeric_limits<T>::epsilon();
}

template<class T>
class EulerLanes : public ::testing::Test {};
TYPED_TEST_SUITE(EulerLanes, Builtins);

/// Random unit quaternions, and quaternions at and near the gimbal lock of every convention
/// (the lanes path runs away from the lock only; the lock paths are the calls).
template<class T>
std::vector<Quat<T>> euler_lane_inputs() {
    std::mt19937_64 rng(80);
    std::normal_distribution<double> gauss;
    std::vector<Quat<T>> qs;
    for (int i = 0; i < orient::test::sweep_count(4000); ++i) {
        const double x = gauss(rng), y = gauss(rng), z = gauss(rng), w = gauss(rng);
        const double n = std::sqrt(x * x + y * y + z * z + w * w);
        qs.push_back(Quat<T>::from_xyzw(T(x / n), T(y / n), T(z / n), T(w / n)));
    }
    for (const orient::EulerSequence& s : orient::seq::all)
        for (const double middle_offset : {0.0, 1e-9, 1e-4, 0.1})
            for (const double outer : {0.3, -2.0}) {
                const double m =
                    s.is_tait_bryan() ? orient::pi<double>() / 2 - middle_offset : middle_offset;
                const Quat<double> r =
                    orient::to_quat(orient::EulerAngles<double>(s, {outer, m, 0.7 * outer}));
                qs.push_back(Quat<T>::from_xyzw(T(r.x), T(r.y), T(r.z), T(r.w)));
            }
    return qs;
}

TYPED_TEST(EulerLanes, ToEulerIsTheThreeAtan2Form) {
    using T = TypeParam;
    namespace d = orient::detail;
    if constexpr (!orient::batch::detail::angle_kernels_vectorise<T>)
        GTEST_SKIP() << "the lanes path is not compiled";
    int checked = 0;
    for (const Quat<T>& q : euler_lane_inputs<T>())
        for (const orient::EulerSequence& s : orient::seq::all) {
            const d::EulerLayout& L = d::euler_layout(s);
            const d::EulerParts<T> p = d::euler_parts(q, L);
            const T k = d::gimbal_lock_threshold(orient::default_gimbal_lock_tolerance<T>());
            const orient::EulerResult<T> got = orient::to_euler(q, s);
            if (d::euler_lock(p, k) != d::EulerLock::none) continue; // the calls themselves
            const std::array<T, 3> t{
                d::atan2_half_open(p.b * p.c - p.a * p.d, p.a * p.c + p.b * p.d),
                d::euler_middle(q, p, L),
                d::atan2_half_open(p.b * p.c + p.a * p.d, p.a * p.c - p.b * p.d)};
            const orient::EulerResult<T> want = d::euler_result_from_internal(t, s, L, false);
            ++checked;
            EXPECT_FALSE(got.gimbal_lock);
            for (int n = 0; n < 3; ++n)
                EXPECT_TRUE(same_bits_unless_contracted_absolute(got.angles[n], want.angles[n]))
                    << s << ' ' << q << " angle " << n << ": " << got.angles[n] << " vs "
                    << want.angles[n];
        }
    EXPECT_GT(checked, 1000);
}

TYPED_TEST(EulerLanes, ToQuatIsTheBatchKernel) {
    using T = TypeParam;
    if constexpr (!orient::detail::sincos_lanes_preferred<T> ||
                  !orient::batch::detail::angle_kernels_vectorise<T>)
        GTEST_SKIP() << "to_quat takes the batch kernel's sincos where both run vectorised";
    std::mt19937_64 rng(81);
    std::uniform_real_distribution<double> uniform(-7, 7);
    std::vector<std::array<T, 3>> angles;
    for (int i = 0; i < orient::test::sweep_count(4000); ++i)
        angles.push_back({T(uniform(rng)), T(uniform(rng)), T(uniform(rng))});
    // Half-turns, signed zeros and angles beyond sincos's range (the C library's there).
    const T pi = orient::pi<T>();
    for (const T a : {T(0), -T(0), pi, -pi, T(2) * pi, T(1e7), T(-5e6)})
        angles.push_back({a, T(0.5), -a}), angles.push_back({T(0.25), a, a});
    std::vector<Quat<T>> batch(angles.size());
    for (const orient::EulerSequence& s : orient::seq::all) {
        orient::batch::to_quat<T>(angles, s, std::span(batch));
        for (std::size_t i = 0; i < angles.size(); ++i) {
            const Quat<T> got = orient::to_quat(orient::EulerAngles<T>(s, angles[i]));
            EXPECT_TRUE(same_bits_unless_contracted_absolute(got.x, batch[i].x) &&
                        same_bits_unless_contracted_absolute(got.y, batch[i].y) &&
                        same_bits_unless_contracted_absolute(got.z, batch[i].z) &&
                        same_bits_unless_contracted_absolute(got.w, batch[i].w))
                << s << ' ' << angles[i][0] << ' ' << angles[i][1] << ' ' << angles[i][2] << ": "
                << got << " vs " << batch[i];
        }
    }
}

/// nlerp as its scalar code computes it (orient/interpolate.hpp, the form for types without SIMD
/// lanes): the path by orient::dot, (1 − t)·a + (±t)·b, each component divided by √|n|², |n|²
/// summed in pairs.
template<class T>
Quat<T> nlerp_scalar_form(const Quat<T>& a, const Quat<T>& b, T t, orient::SlerpPath path) {
    using orient::SlerpPath;
    if (t == T(0)) return a;
    const T d = orient::dot(a, b);
    const bool flip = path == SlerpPath::as_given  ? false
                      : path == SlerpPath::longest ? !(d < T(0))
                                                   : d < T(0);
    const T tb = flip ? -t : t;
    if (t == T(1)) return b * tb;
    const Quat<T> n = a * (T(1) - t) + b * tb;
    return n / std::sqrt(orient::detail::pairwise_dot(n, n));
}

template<class T>
class NlerpLanes : public ::testing::Test {};
TYPED_TEST_SUITE(NlerpLanes, Builtins);

// nlerp's SIMD lanes (orient/detail/quat_lanes.hpp: SSE for float, AVX or SSE2 for double) give
// the scalar form's bits: random unit and non-unit keys, nearly equal, nearly opposite and
// orthogonal ones (a·b near 0, where the order of the sum decides the path: orient::dot's, as
// slerp's), every path, t at and beside 0 and 1, inside and outside [0, 1].
TYPED_TEST(NlerpLanes, LanesAreTheScalarForm) {
    using T = TypeParam;
    if constexpr (!orient::detail::quat_lanes_available<T>)
        GTEST_SKIP() << "no SIMD lanes on this target";
    std::mt19937_64 rng(80);
    std::normal_distribution<double> gauss;
    const auto random_quat = [&] {
        return Quat<T>::from_xyzw(T(gauss(rng)), T(gauss(rng)), T(gauss(rng)), T(gauss(rng)));
    };
    std::vector<std::pair<Quat<T>, Quat<T>>> keys;
    for (int i = 0; i < orient::test::sweep_count(5000); ++i) {
        const Quat<T> a = orient::normalize(random_quat()), b = orient::normalize(random_quat());
        keys.emplace_back(a, b);
        keys.emplace_back(random_quat(), random_quat()); // not unit
        const Quat<T> small = random_quat() * T(1e-4);
        keys.emplace_back(a, orient::normalize(a + small));  // nearly equal
        keys.emplace_back(a, orient::normalize(-a + small)); // nearly opposite
        // Orthogonal to a, then tilted by an ulp-sized amount: a·b within rounding of 0.
        const Quat<T> r = random_quat();
        const Quat<T> o = orient::normalize(r - a * orient::dot(a, r));
        keys.emplace_back(a, o);
        keys.emplace_back(a, orient::normalize(o + a * orient::epsilon<T>()));
    }
    const T ts[] = {T(0),
                    T(1),
                    T(0.3),
                    T(0.5),
                    T(-0.25),
                    T(1.75),
                    T(1e-7),
                    std::nextafter(T(1), T(0)),
                    std::nextafter(T(0), T(1))};
    using orient::SlerpPath;
    int mismatches = 0;
    for (const auto& [a, b] : keys) {
        // Where the compiler may fuse a·b + c (the native copy), the sign of a rounding-level
        // a·b depends on how it fused each sum: the path is then either one.
        using std::abs;
        if (orient::test::fp_contraction_possible &&
            abs(orient::dot(a, b)) < T(64) * orient::epsilon<T>())
            continue;
        for (const T t : ts)
            for (const SlerpPath path :
                 {SlerpPath::shortest, SlerpPath::as_given, SlerpPath::longest}) {
                Quat<T> got, want;
                try {
                    want = nlerp_scalar_form(a, b, t, path);
                    got = orient::nlerp(a, b, t, path);
                } catch (const orient::invalid_input&) {
                    continue; // the zero blend (opposite keys at t = 1/2): tested elsewhere
                }
                const bool same = same_bits_unless_contracted(got.x, want.x) &&
                                  same_bits_unless_contracted(got.y, want.y) &&
                                  same_bits_unless_contracted(got.z, want.z) &&
                                  same_bits_unless_contracted(got.w, want.w);
                if (!same && ++mismatches <= 10)
                    ADD_FAILURE() << a << ' ' << b << " t = " << t << ": " << got << " vs " << want;
            }
    }
    EXPECT_EQ(mismatches, 0);
}

template<class T>
class MatrixLanes : public ::testing::Test {};
TYPED_TEST_SUITE(MatrixLanes, Builtins);

// to_mat3's SIMD lanes (orient/detail/quat_matrix_lanes.hpp: SSE for float, AVX2 for double)
// give quat_matrix_scaled's bits, the scalar form the batch kernel shares: random unit and
// slightly non-unit q, signed zeros in every component, pure rotations about one axis. (Where
// the compiler may fuse the scalar form, within 4 ε: a fused product in a cancelling sum.)
TYPED_TEST(MatrixLanes, LanesAreTheScalarForm) {
    using T = TypeParam;
    if constexpr (!orient::detail::quat_matrix_lanes_available<T>) {
        GTEST_SKIP() << "no SIMD lanes for to_mat3 on this target";
    } else {
        std::mt19937_64 rng(81);
        std::normal_distribution<double> gauss;
        std::vector<Quat<T>> qs;
        for (int i = 0; i < orient::test::sweep_count(20000); ++i) {
            const Quat<T> q = orient::normalize(
                Quat<T>::from_xyzw(T(gauss(rng)), T(gauss(rng)), T(gauss(rng)), T(gauss(rng))));
            qs.push_back(q);
            qs.push_back(q * (T(1) + T(gauss(rng)) * T(1e-5))); // non-unit, still near 1
        }
        for (const T a : {T(0), -T(0), T(1), T(-1), T(0.6), T(-0.8)})
            for (const T b : {T(0), -T(0), T(0.8), T(-0.6)}) {
                qs.push_back(Quat<T>::from_xyzw(a, b, -T(0), T(0)));
                qs.push_back(Quat<T>::from_xyzw(-T(0), a, b, T(0)));
                qs.push_back(Quat<T>::from_xyzw(b, T(0), a, -T(0)));
                qs.push_back(Quat<T>::from_xyzw(T(0), -T(0), a, b));
            }
        int mismatches = 0, counted = 0;
        for (const Quat<T>& q : qs) {
            const orient::detail::QuatMatrixLanes<T> lanes(q);
            EXPECT_TRUE(
                same_bits_unless_contracted(lanes.n2, orient::detail::matrix_squared_norm(q)));
            using std::abs;
            if (!(abs(lanes.n2 - T(1)) <= orient::detail::near_unit_half_width<T>())) continue;
            ++counted;
            const T s = orient::detail::near_unit_matrix_scale(lanes.n2);
            const orient::Mat3<T> got = lanes.matrix(s);
            const orient::Mat3<T> want = orient::detail::quat_matrix_scaled(q, s);
            bool same = true;
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c)
                    same = same && same_bits_unless_contracted_absolute(got(r, c), want(r, c));
            if (!same && ++mismatches <= 10) ADD_FAILURE() << q << ": " << got << " vs " << want;
        }
        EXPECT_EQ(mismatches, 0) << "of " << counted;
        EXPECT_GT(counted, 1000);
    }
}

template<class T>
class MatrixToQuatLanes : public ::testing::Test {};
TYPED_TEST_SUITE(MatrixToQuatLanes, Builtins);

// to_quat(Mat3)'s SIMD form (orient/detail/matrix_quat_lanes.hpp: SSE2 for float, AVX2 for
// double) gives detail::matrix_quat_scalar's bits: random rotations and slightly non-orthogonal
// matrices, half turns about every axis and diagonal (w = 0: the rare path), ties between
// diagonal elements (the candidate choice), signed zeros, NaN, huge and tiny elements. (Where
// the compiler may fuse the scalar form, within 4 ulp.)
TYPED_TEST(MatrixToQuatLanes, LanesAreTheScalarForm) {
    using T = TypeParam;
    if constexpr (!orient::detail::matrix_quat_lanes_available<T>) {
        GTEST_SKIP() << "no SIMD form of to_quat(Mat3) on this target";
    } else {
        std::mt19937_64 rng(82);
        std::normal_distribution<double> gauss;
        std::vector<orient::Mat3<T>> ms;
        for (int i = 0; i < orient::test::sweep_count(20000); ++i) {
            const Quat<T> q = orient::normalize(
                Quat<T>::from_xyzw(T(gauss(rng)), T(gauss(rng)), T(gauss(rng)), T(gauss(rng))));
            orient::Mat3<T> m = orient::to_mat3(q);
            ms.push_back(m);
            m(i % 3, (i / 3) % 3) += T(gauss(rng)) * T(1e-4); // not orthogonal
            ms.push_back(m);
        }
        for (const Vec3<T>& axis : {Vec3<T>{1, 0, 0}, Vec3<T>{0, 1, 0}, Vec3<T>{0, 0, 1},
                                    Vec3<T>{T(0.6), T(0.8), 0}, Vec3<T>{0, T(-0.6), T(0.8)}}) {
            ms.push_back(orient::to_mat3(Quat<T>::from_scalar_vector(T(0), axis))); // half turn
            ms.push_back(orient::to_mat3(Quat<T>::from_scalar_vector(T(0), -axis)));
        }
        for (const T a : {T(0), -T(0), T(1), T(-1), T(0.5)})
            for (const T b : {T(0), -T(0), T(1), T(-1)}) {
                orient::Mat3<T> m = orient::Mat3<T>::identity();
                m(0, 0) = a, m(1, 1) = b, m(2, 2) = a, m(0, 1) = -T(0), m(2, 1) = b;
                ms.push_back(m);
            }
        for (const T bad : {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                            T(1e30), T(1e-30)}) {
            orient::Mat3<T> m = orient::Mat3<T>::identity();
            m(1, 2) = bad;
            ms.push_back(m);
            m = orient::Mat3<T>::identity() * bad;
            ms.push_back(m);
        }
        int mismatches = 0;
        for (const orient::Mat3<T>& m : ms) {
            const Quat<T> got = orient::detail::matrix_quat_lanes(m),
                          want = orient::detail::matrix_quat_scalar(m);
            const bool same = same_bits_unless_contracted(got.x, want.x) &&
                              same_bits_unless_contracted(got.y, want.y) &&
                              same_bits_unless_contracted(got.z, want.z) &&
                              same_bits_unless_contracted(got.w, want.w);
            if (!same && ++mismatches <= 10) ADD_FAILURE() << m << ": " << got << " vs " << want;
        }
        EXPECT_EQ(mismatches, 0) << "of " << ms.size();
    }
}

// The two weights of Eberly's polynomial as one two-lane evaluation are the two scalar ones, over
// the y and t slerp_polynomial gives them (y in [cos(π/4) − 1, 0], t in [0, 1]), their ends, and
// t outside [0, 1] (slerp_fast extrapolates there).
TEST(SlerpWeightPair, IsTwoScalarWeights) {
    std::mt19937_64 rng(20261222);
    std::uniform_real_distribution<double> ys(std::cos(0.7853981633974483) - 1, 0), ts(-1, 2);
    std::vector<double> t_values = {0.0, 1.0, 0.5, 0.25, 0.75, -0.0, 1e-300, 1 - 1e-16};
    for (int i = 0; i < orient::test::sweep_count(20000); ++i)
        t_values.push_back(ts(rng));
    std::size_t mismatches = 0;
    for (const double t : t_values)
        for (const double y : {ys(rng), ys(rng), 0.0, std::cos(0.7853981633974483) - 1}) {
            const std::array<double, 2> pair = orient::detail::slerp_weight_pair(1.0 - t, t, y);
            const double w0 = orient::detail::slerp_weight_polynomial(1.0 - t, y),
                         w1 = orient::detail::slerp_weight_polynomial(t, y);
            if (!(same_bits_unless_contracted(pair[0], w0) &&
                  same_bits_unless_contracted(pair[1], w1)) &&
                ++mismatches <= 10)
                ADD_FAILURE() << "t = " << std::hexfloat << t << ", y = " << y << ": " << pair[0]
                              << ", " << pair[1] << " vs " << w0 << ", " << w1;
        }
    EXPECT_EQ(mismatches, 0u);
}

} // namespace
