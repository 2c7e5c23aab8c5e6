// Tests of orient/interpolate.hpp: lerp, nlerp, slerp (accurate and fast), squad and its control
// points, rotate_towards, and the angular velocities, against 50-digit references, hand-worked
// values and glm as an oracle.
#include "support/orient_test.hpp"

#include <orient/interop/glm.hpp>
#include <orient/interpolate.hpp>
#include <orient/track/squad.hpp>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace orient;
using orient::test::quad;
using orient::test::quat_cast;
using orient::test::RandomQuats;
using orient::test::Ref;

/// A few ε: the bound on slerp's error for keys exact in T and t ∈ [0, 1] on the shortest path.
/// Boost's quad elementary functions are off by several ulps (see conversion_bound), hence the
/// larger bound for Boost types.
template<class T>
constexpr double slerp_bound() {
    return std::is_floating_point_v<T> ? 5.0 : 20.0;
}

/// The error per radian turned that slerp states: 2ε for built-in types (measured ≤ 1.6ε), 8ε
/// for Boost's quad.
template<class T>
constexpr double slerp_unit() {
    return std::is_floating_point_v<T> ? 2.0 : 8.0;
}

/// A measured value for RecordProperty (shown in the XML report), three significant digits.
std::string shown(double x) {
    std::ostringstream out;
    out.precision(3);
    out << x;
    return out.str();
}

template<class T>
Quat<Ref> widen(const Quat<T>& q) {
    return normalize(quat_cast<Ref>(q));
}

template<class T>
Vec3<Ref> widen(const Vec3<T>& v) {
    return Vec3<Ref>{Ref(v.x), Ref(v.y), Ref(v.z)};
}

/// The quaternion e the reference heads for, chosen in 50 digits.
Quat<Ref> ref_end(const Quat<Ref>& a, const Quat<Ref>& b, SlerpPath path) {
    const Ref d = dot(a, b);
    switch (path) {
    case SlerpPath::as_given:
        return b;
    case SlerpPath::longest:
        return d < 0 ? b : -b;
    default:
        return d < 0 ? -b : b;
    }
}

/// Reference slerp in 50 digits by another formula than orient's: a ⊗ exp(t·L'), with L the
/// logarithm of a* ⊗ e and L' = L lengthened by π·extra_turns along its own direction (the body
/// x axis when L = 0, orient's documented choice).
/// RefCurve holds a and L' (computed once: the sweeps evaluate one curve at many t); ref_slerp
/// evaluates a single point.
struct RefCurve {
    Quat<Ref> a;
    Vec3<Ref> v; // L'
    RefCurve(const Quat<Ref>& a0, const Quat<Ref>& b, SlerpPath path = SlerpPath::shortest,
             int extra_turns = 0)
        : a(a0) {
        const Quat<Ref> e = ref_end(a, b, path);
        const Quat<Ref> l = log(conjugate(a) * e);
        const Ref len = norm(l.vec());
        const Vec3<Ref> dir = len > 0 ? l.vec() / len : Vec3<Ref>::unit_x();
        v = dir * (len + pi<Ref>() * Ref(extra_turns));
    }
    Quat<Ref> at(const Ref& t) const {
        return a * exp(Quat<Ref>::from_scalar_vector(Ref(0), v * t));
    }
};

Quat<Ref> ref_slerp(const Quat<Ref>& a, const Quat<Ref>& b, const Ref& t,
                    SlerpPath path = SlerpPath::shortest, int extra_turns = 0) {
    return RefCurve(a, b, path, extra_turns).at(t);
}

/// The rotation b = a ⊗ (turn by `angle` about `axis`), built in 50 digits and rounded to T.
template<class T>
Quat<T> turned(const Quat<T>& a, const Vec3<double>& axis, const Ref& angle) {
    using std::cos;
    using std::sin;
    const Vec3<Ref> n = normalized(widen(axis));
    const Quat<Ref> r = Quat<Ref>::from_scalar_vector(cos(angle / 2), n * sin(angle / 2));
    return quat_cast<T>(widen(a) * r);
}

/// d/dt of a function of t in 50 digits by the five-point stencil with h = 1e-10: truncation
/// ~h⁴ and rounding ~1e-50/h, both near 1e-40.
template<class F>
auto ref_derivative(F f, const Ref& t) {
    const Ref h("1e-10");
    return (f(t - 2 * h) - f(t + 2 * h) + (f(t + h) - f(t - h)) * Ref(8)) / (12 * h);
}

/// World angular velocity of a curve in 50 digits by differences: ω = 2·vec(q' ⊗ q*)/|q|².
template<class F>
Vec3<Ref> ref_velocity(F curve, const Ref& t) {
    const Quat<Ref> d = ref_derivative(curve, t), q = curve(t);
    return (d * conjugate(q)).vec() * Ref(2) / squared_norm(q);
}

template<class T>
double vec_error_in_eps(const Vec3<T>& v, const Vec3<Ref>& ref) {
    const Ref scale = std::max(Ref(1), norm(ref));
    return static_cast<double>(norm(widen(v) - ref) / (scale * Ref(epsilon<T>())));
}

/// The end a path heads for, by the rule of SlerpPath (written out here, in T).
template<class T>
Quat<T> expected_end(const Quat<T>& a, const Quat<T>& b, SlerpPath path) {
    const bool negative = dot(a, b) < T(0);
    if (path == SlerpPath::as_given) return b;
    if (path == SlerpPath::shortest) return negative ? -b : b;
    return negative ? b : -b;
}

/// slerp's stated bound, in ε of T: slerp_unit·(1 + θ_near) with θ_near the rotation angle
/// (radians) between the result and the nearer key, |t| or |1 − t| times the path's whole turn.
/// The path's whole turn in radians (rotation angle, extra turns included), in 50 digits.
template<class T>
double slerp_whole_turn(const Quat<T>& a, const Quat<T>& b, SlerpPath path, int extra_turns) {
    const Quat<Ref> ea = widen(a), e = ref_end(ea, widen(b), path);
    const Ref omega = 2 * atan2(norm(ea - e), norm(ea + e));
    return 2 * static_cast<double>(omega + pi<Ref>() * extra_turns);
}

template<class T>
double slerp_tolerance_of_turn(double whole, double t) {
    return slerp_unit<T>() * (1 + std::min(std::abs(t), std::abs(1 - t)) * whole);
}

template<class T>
double slerp_tolerance(const Quat<T>& a, const Quat<T>& b, double t,
                       SlerpPath path = SlerpPath::shortest, int extra_turns = 0) {
    return slerp_tolerance_of_turn<T>(slerp_whole_turn(a, b, path, extra_turns), t);
}

template<class T>
class Interpolate : public ::testing::Test {};
TYPED_TEST_SUITE(Interpolate, orient::test::Scalars);

constexpr std::array<SlerpPath, 3> all_paths{SlerpPath::shortest, SlerpPath::as_given,
                                             SlerpPath::longest};

// ---------------------------------------------------------------------------------------------
// Exact endpoints

TYPED_TEST(Interpolate, EndpointsAreExact) {
    using T = TypeParam;
    RandomQuats rng(11);
    for (int i = 0; i < 50; ++i) {
        const Quat<T> a = rng.next<T>(), b = rng.next<T>();
        const Quat<T> shortest_end = expected_end(a, b, SlerpPath::shortest);
        for (SlerpPath path : all_paths) {
            const Quat<T> e = expected_end(a, b, path);
            for (int k = 0; k <= 2; ++k) {
                EXPECT_EQ(slerp(a, b, T(0), path, k), a);
                EXPECT_EQ(slerp(a, b, T(1), path, k), k % 2 == 0 ? e : -e);
            }
            EXPECT_EQ(nlerp(a, b, T(0), path), a);
            EXPECT_EQ(nlerp(a, b, T(1), path), e);
        }
        EXPECT_EQ(lerp(a, b, T(0)), a);
        EXPECT_EQ(lerp(a, b, T(1)), b);
        EXPECT_EQ(slerp_fast(a, b, T(0)), a);
        EXPECT_EQ(slerp_fast(a, b, T(1)), shortest_end);
        const Quat<T> s1 = rng.next<T>(), s2 = rng.next<T>();
        EXPECT_EQ(squad(a, b, s1, s2, T(0)), a);
        EXPECT_EQ(squad(a, b, s1, s2, T(1)), b);
    }
}

// ---------------------------------------------------------------------------------------------
// slerp accuracy against the 50-digit reference

constexpr std::array<double, 11> sample_ts{-1.0, -0.5, 0.1,  0.25, 1.0 / 3, 0.5,
                                           0.7,  0.9,  0.99, 1.5,  2.0};

TYPED_TEST(Interpolate, SlerpRandomPairsMatchReference) {
    using T = TypeParam;
    RandomQuats rng(12);
    double worst = 0, worst_unit = 0;
    const int pairs = orient::test::sweep_count(std::is_floating_point_v<T> ? 300 : 60);
    for (int i = 0; i < pairs; ++i) {
        const Quat<T> a = rng.next<T>(), b = rng.next<T>();
        for (SlerpPath path : all_paths)
            for (int k = 0; k <= 1; ++k) {
                const RefCurve curve(widen(a), widen(b), path, k);
                const double whole = slerp_whole_turn(a, b, path, k);
                for (double t : sample_ts) {
                    const Quat<T> q = slerp(a, b, T(t), path, k);
                    const Quat<Ref> r = curve.at(Ref(t));
                    const double err =
                        static_cast<double>(angle_between(widen(q), r) / Ref(epsilon<T>()));
                    worst = std::max(worst, err / slerp_tolerance_of_turn<T>(whole, t));
                    if (path == SlerpPath::shortest && k == 0 && t >= 0 && t <= 1)
                        worst_unit = std::max(worst_unit, err);
                }
            }
    }
    ::testing::Test::RecordProperty("worst_fraction_of_tolerance", shown(worst));
    ::testing::Test::RecordProperty("worst_eps_shortest_t_in_0_1", shown(worst_unit));
    EXPECT_LE(worst, 1.0);
    EXPECT_LE(worst_unit, slerp_bound<T>());
}

// Nearly equal keys, angles δ = 1e-1 … 1e-15 and 0: no lerp cliff, a few ε everywhere on the
// short way. The long way between nearly equal keys (longest, or as_given with b ≈ −a) is a nearly
// full turn about their tiny difference: its axis is ill-conditioned (rounding the keys by ε turns
// it by ~4ε/δ, so the result moves by up to 8ε/δ of rotation) and is checked against that, while
// the angle turned from a, which is well-conditioned, must be a few ε for every δ, 0 included.
TYPED_TEST(Interpolate, SlerpNearlyEqualKeys) {
    using T = TypeParam;
    RandomQuats rng(13);
    double worst_short = 0, worst_long_angle = 0;
    for (int i = 0; i < orient::test::sweep_count(20); ++i) {
        const Quat<T> a = rng.next<T>();
        const Quat<double> axis = rng.next<double>();
        for (int p = 1; p <= 16; ++p) {
            const Ref angle = p == 16 ? Ref(0) : pow(Ref(10), Ref(-p));
            for (int sign : {1, -1}) {
                const Quat<T> b = turned(a, axis.vec(), angle) * T(sign);
                const Ref delta = angle_between(widen(a), widen(b)); // of the rounded keys
                for (SlerpPath path : all_paths) {
                    const bool long_way = dot(a, expected_end(a, b, path)) < T(0);
                    const RefCurve curve(widen(a), widen(b), path);
                    const double whole = slerp_whole_turn(a, b, path, 0);
                    for (double t : sample_ts) {
                        const Quat<T> q = slerp(a, b, T(t), path);
                        const Quat<Ref> r = curve.at(Ref(t));
                        const double err =
                            static_cast<double>(angle_between(widen(q), r) / Ref(epsilon<T>()));
                        const double tol = slerp_tolerance_of_turn<T>(whole, t);
                        if (!long_way) {
                            worst_short = std::max(worst_short, err / tol);
                            EXPECT_LE(err, tol) << "angle " << angle << " t " << t;
                            continue;
                        }
                        const double turn_err = static_cast<double>(
                            abs(angle_between(widen(a), widen(q)) - angle_between(widen(a), r)) /
                            Ref(epsilon<T>()));
                        worst_long_angle = std::max(worst_long_angle, turn_err / tol);
                        EXPECT_LE(turn_err, tol) << "angle " << angle << " t " << t;
                        if (delta > Ref(64 * epsilon<T>())) {
                            EXPECT_LE(err, tol + static_cast<double>(8 / delta))
                                << "angle " << angle << " t " << t;
                        }
                    }
                }
            }
        }
    }
    ::testing::Test::RecordProperty("worst_short_fraction", shown(worst_short));
    ::testing::Test::RecordProperty("worst_long_turn_fraction", shown(worst_long_angle));
}

// Nearly opposite rotations, rotation angle π − δ (δ = 1e-1 … 1e-12), so a·b = sin(δ/2) ≈ δ/2.
// The shortest path turns by π − δ; the other way by π + δ. When a·b is clearly above rounding,
// slerp must take the shortest; when it is within rounding of 0, either path may come back, and
// it must be accurate for the path it took.
TYPED_TEST(Interpolate, SlerpNearlyOppositeKeys) {
    using T = TypeParam;
    RandomQuats rng(14);
    for (int i = 0; i < 8; ++i) {
        const Quat<T> a = rng.next<T>();
        const Quat<double> axis = rng.next<double>();
        for (int p = 1; p <= 12; ++p) {
            const Ref delta = pow(Ref(10), Ref(-p));
            const Quat<T> b = turned(a, axis.vec(), pi<Ref>() - delta);
            const Ref exact_dot = dot(widen(a), widen(b));
            const RefCurve short_way(widen(a), widen(b)),
                long_way(widen(a), widen(b), SlerpPath::longest);
            const double whole_short = slerp_whole_turn(a, b, SlerpPath::shortest, 0);
            const double whole_long = slerp_whole_turn(a, b, SlerpPath::longest, 0);
            for (double t : sample_ts) {
                const Quat<T> q = slerp(a, b, T(t));
                const Ref t_ref(t);
                const double err_short = static_cast<double>(
                    angle_between(widen(q), short_way.at(t_ref)) / Ref(epsilon<T>()));
                const double err_long = static_cast<double>(
                    angle_between(widen(q), long_way.at(t_ref)) / Ref(epsilon<T>()));
                const double tol_short = slerp_tolerance_of_turn<T>(whole_short, t);
                if (abs(exact_dot) > Ref(8 * epsilon<T>())) {
                    EXPECT_LE(err_short, tol_short) << "delta " << delta << " t " << t;
                } else {
                    EXPECT_LE(std::min(err_short / tol_short,
                                       err_long / slerp_tolerance_of_turn<T>(whole_long, t)),
                              1.0)
                        << "delta " << delta << " t " << t;
                }
            }
        }
    }
}

// Exactly opposite rotations (a·b = 0): shortest keeps b as given, longest takes −b.
TYPED_TEST(Interpolate, SlerpExactlyOppositeKeys) {
    using T = TypeParam;
    const Quat<T> a = Quat<T>::identity();
    const Quat<T> b = Quat<T>::from_xyzw(T(1), T(0), T(0), T(0)); // π about +x
    const T quarter = pi<T>() / T(4);
    EXPECT_SAME_ROTATION(slerp(a, b, T(0.5)), rotation_x(half_pi<T>()), 2);
    EXPECT_SAME_ROTATION(slerp(a, b, T(0.25)), rotation_x(quarter), 2);
    EXPECT_SAME_ROTATION(slerp(a, b, T(0.5), SlerpPath::longest), rotation_x(-half_pi<T>()), 2);
    EXPECT_SAME_ROTATION(slerp(a, -b, T(0.5)), rotation_x(-half_pi<T>()), 2);
}

// ---------------------------------------------------------------------------------------------
// Constant angular velocity, sign-flipped keys, extra turns, extrapolation

TYPED_TEST(Interpolate, SlerpHasConstantAngularVelocity) {
    using T = TypeParam;
    RandomQuats rng(15);
    for (int i = 0; i < 20; ++i) {
        const Quat<T> a = rng.next<T>(), b = rng.next<T>();
        for (SlerpPath path : all_paths) {
            // The whole turn, from the 50-digit reference: |ω| = 2Ω.
            const Quat<Ref> ea = widen(a), eb = ref_end(ea, widen(b), path);
            const Ref total = 4 * atan2(norm(ea - eb), norm(ea + eb));
            const int steps = 16;
            for (int j = 0; j < steps; ++j) {
                const Quat<T> q0 = slerp(a, b, T(j) / T(steps), path);
                const Quat<T> q1 = slerp(a, b, T(j + 1) / T(steps), path);
                // Each step is at most π/16 of rotation, so angle_between is the path step.
                const Ref step = angle_between(widen(q0), widen(q1));
                EXPECT_LE(static_cast<double>(abs(step - total / steps) / Ref(epsilon<T>())),
                          2 * slerp_bound<T>());
            }
            const Vec3<T> w = slerp_angular_velocity(a, b, path);
            EXPECT_LE(static_cast<double>(abs(norm(widen(w)) - total) / Ref(epsilon<T>())),
                      2 * slerp_bound<T>());
            EXPECT_EQ(slerp_angular_acceleration(a, b, path), Vec3<T>{});
        }
    }
}

TYPED_TEST(Interpolate, SlerpAngularVelocityMatchesFiniteDifferences) {
    using T = TypeParam;
    RandomQuats rng(16);
    for (int i = 0; i < 10; ++i) {
        const Quat<T> a = rng.next<T>(), b = rng.next<T>();
        for (SlerpPath path : all_paths)
            for (int k = 0; k <= 1; ++k) {
                const Vec3<T> w = slerp_angular_velocity(a, b, path, k);
                for (double t : {0.2, 0.6}) {
                    const Vec3<Ref> r = ref_velocity(
                        [&](const Ref& s) { return ref_slerp(widen(a), widen(b), s, path, k); },
                        Ref(t));
                    EXPECT_LE(vec_error_in_eps(w, r), 4 * slerp_bound<T>());
                }
            }
    }
}

TYPED_TEST(Interpolate, SignFlippedKeys) {
    using T = TypeParam;
    RandomQuats rng(17);
    for (int i = 0; i < 30; ++i) {
        const Quat<T> a = rng.next<T>(), b = rng.next<T>();
        for (double t : sample_ts) {
            // shortest does not care about b's sign, longest neither; as_given does.
            EXPECT_SAME_ROTATION(slerp(a, -b, T(t)), slerp(a, b, T(t)), 2 * slerp_bound<T>());
            EXPECT_SAME_ROTATION(slerp(a, -b, T(t), SlerpPath::longest),
                                 slerp(a, b, T(t), SlerpPath::longest), 2 * slerp_bound<T>());
            const Quat<T> shortest_end = dot(a, b) < T(0) ? -b : b;
            EXPECT_SAME_ROTATION(slerp(a, -shortest_end, T(t), SlerpPath::as_given),
                                 slerp(a, b, T(t), SlerpPath::longest), 2 * slerp_bound<T>());
        }
        // Halfway, the short way has turned by θ/2 and the long way by π − θ/2.
        const T theta = angle_between(a, b);
        EXPECT_NEAR(double(angle_between(a, slerp(a, b, T(0.5)))), double(theta / T(2)),
                    64 * double(epsilon<T>()));
        EXPECT_NEAR(double(angle_between(a, slerp(a, b, T(0.5), SlerpPath::longest))),
                    double(pi<T>() - theta / T(2)), 64 * double(epsilon<T>()));
    }
}

// About one axis, everything is hand-computable: from rotation_z(α) to rotation_z(β) (with
// |β − α| < π) slerp at t is rotation_z(α + t(β − α)); the long way is rotation_z(α + t(β − α −
// 2π)), and k extra turns add 2πk·t. t outside [0, 1] continues the same turn.
TYPED_TEST(Interpolate, SlerpAboutOneAxisTurnsExtrapolation) {
    using T = TypeParam;
    const T alpha(0.3), beta(1.7);
    const Quat<T> a = rotation_z(alpha), b = rotation_z(beta);
    for (double td : {-1.0, -0.5, 0.25, 0.5, 0.8, 1.5, 2.0}) {
        const T t(td);
        EXPECT_SAME_ROTATION(slerp(a, b, t), rotation_z(alpha + t * (beta - alpha)), 8);
        EXPECT_SAME_ROTATION(slerp(a, b, t, SlerpPath::longest),
                             rotation_z(alpha + t * (beta - alpha - two_pi<T>())), 16);
        for (int k = 1; k <= 3; ++k)
            EXPECT_SAME_ROTATION(slerp(a, b, t, SlerpPath::shortest, k),
                                 rotation_z(alpha + t * (beta - alpha + two_pi<T>() * T(k))), 32);
    }
    EXPECT_THROW(slerp(a, b, T(0.5), SlerpPath::shortest, -1), invalid_input);
    EXPECT_THROW(slerp_angular_velocity(a, b, SlerpPath::shortest, -1), invalid_input);
    // ω about +z: 1.4 rad per unit t the short way, 1.4 − 2π the long way, 1.4 + 2π with a turn.
    const Vec3<T> z = Vec3<T>::unit_z();
    const T tol = T(16) * epsilon<T>();
    EXPECT_LE(norm(slerp_angular_velocity(a, b) - z * (beta - alpha)), tol);
    EXPECT_LE(
        norm(slerp_angular_velocity(a, b, SlerpPath::longest) - z * (beta - alpha - two_pi<T>())),
        tol * T(4));
    EXPECT_LE(norm(slerp_angular_velocity(a, b, SlerpPath::shortest, 1) -
                   z * (beta - alpha + two_pi<T>())),
              tol * T(4));
}

// Extrapolation continues the rotation: with d = e ⊗ a* (the turn from a to e in the world
// frame), slerp(2) = d ⊗ d ⊗ a and slerp(−1) = d* ⊗ a, hand products in 50 digits.
TYPED_TEST(Interpolate, SlerpExtrapolationContinuesTheTurn) {
    using T = TypeParam;
    RandomQuats rng(18);
    for (int i = 0; i < 30; ++i) {
        const Quat<T> a = rng.next<T>(), b = rng.next<T>();
        const Quat<Ref> ea = widen(a), eb = ref_end(ea, widen(b), SlerpPath::shortest);
        const Quat<Ref> d = eb * conjugate(ea);
        const auto err = [&](double t, const Quat<Ref>& expected) {
            return static_cast<double>(angle_between(widen(slerp(a, b, T(t))), expected) /
                                       Ref(epsilon<T>()));
        };
        EXPECT_LE(err(2, d * d * ea), slerp_tolerance(a, b, 2));
        EXPECT_LE(err(-1, conjugate(d) * ea), slerp_tolerance(a, b, -1));
        // slerp(1.5) is halfway from b to d ⊗ b, slerp(−0.5) halfway from d* ⊗ a to a.
        EXPECT_LE(err(1.5, ref_slerp(eb, d * eb, Ref(0.5))), slerp_tolerance(a, b, 1.5));
        EXPECT_LE(err(-0.5, ref_slerp(conjugate(d) * ea, ea, Ref(0.5))),
                  slerp_tolerance(a, b, -0.5));
    }
}

// ---------------------------------------------------------------------------------------------
// lerp and nlerp

TYPED_TEST(Interpolate, LerpIsRaw) {
    using T = TypeParam;
    const Quat<T> a = rotation_x(T(0.4)), b = rotation_y(T(1.2));
    const Quat<T> m = lerp(a, b, T(0.5));
    // |a + b|/2 = cos(Ω/2), Ω the 4D angle between a and b: below 1.
    using std::acos;
    using std::cos;
    const T omega = acos(dot(a, b));
    EXPECT_NEAR(double(norm(m)), double(cos(omega / T(2))), 8 * double(epsilon<T>()));
    EXPECT_LT(norm(m), T(0.99));
    // Component by component: (1 − t) a + t b.
    const T t(0.3);
    const Quat<T> l = lerp(a, b, t);
    EXPECT_EQ(l, a * (T(1) - t) + b * t);
    // Signs as given: lerp of q and −q through the middle is zero.
    EXPECT_EQ(lerp(a, -a, T(0.5)), Quat<T>::from_xyzw(T(0), T(0), T(0), T(0)));
}

TYPED_TEST(Interpolate, NlerpAgreesWithSlerpAtTheMiddleOnly) {
    using T = TypeParam;
    RandomQuats rng(19);
    for (int i = 0; i < 50; ++i) {
        const Quat<T> a = rng.next<T>(), b = rng.next<T>();
        for (SlerpPath path : {SlerpPath::shortest, SlerpPath::longest}) {
            EXPECT_SAME_ROTATION(nlerp(a, b, T(0.5), path), slerp(a, b, T(0.5), path),
                                 2 * slerp_bound<T>());
            const Quat<T> n = nlerp(a, b, T(0.3), path);
            EXPECT_NEAR(double(norm(n)), 1.0, 4 * double(epsilon<T>()));
            EXPECT_SAME_ROTATION(n, normalize(lerp(a, expected_end(a, b, path), T(0.3))), 2);
        }
        EXPECT_SAME_ROTATION(nlerp(a, -b, T(0.3)), nlerp(a, b, T(0.3)), 2);
    }
    // Off the middle nlerp lags behind slerp in the first half (it is fastest in the middle): 90°
    // about z, at t = 1/4, nlerp has turned 2·atan((1/4)·sin45° / (3/4 + (1/4)·cos45°)) instead
    // of 22.5°.
    const Quat<T> a = Quat<T>::identity(), b = rotation_z(half_pi<T>());
    using std::atan;
    using std::sqrt;
    const T s = sqrt(T(0.5));
    const T expected = T(2) * atan((s / T(4)) / (T(0.75) + s / T(4)));
    EXPECT_NEAR(double(angle(nlerp(a, b, T(0.25)))), double(expected), 8 * double(epsilon<T>()));
    EXPECT_LT(double(angle(nlerp(a, b, T(0.25)))), double(pi<T>() / T(8)) - 1e-2);
    // The zero blend has no rotation.
    EXPECT_THROW(nlerp(a, -a, T(0.5), SlerpPath::as_given), invalid_input);
    EXPECT_THROW(nlerp(a, a, T(0.5), SlerpPath::longest), invalid_input);
}

TYPED_TEST(Interpolate, NlerpAngularVelocityAndAcceleration) {
    using T = TypeParam;
    RandomQuats rng(20);
    for (int i = 0; i < 10; ++i) {
        const Quat<T> a = rng.next<T>(), b = rng.next<T>();
        for (double t : {0.0, 0.3, 0.5, 0.9}) {
            const auto curve = [&](const Ref& s) {
                const Quat<Ref> ea = widen(a), eb = ref_end(ea, widen(b), SlerpPath::shortest);
                return normalize(ea * (1 - s) + eb * s);
            };
            EXPECT_LE(
                vec_error_in_eps(nlerp_angular_velocity(a, b, T(t)), ref_velocity(curve, Ref(t))),
                4 * slerp_bound<T>());
            // ω stays on one axis, so α = dω/dt by central differences of ω.
            const auto omega = [&](const Ref& s) {
                return (nlerp_angular_velocity(widen(a),
                                               ref_end(widen(a), widen(b), SlerpPath::shortest), s,
                                               SlerpPath::as_given));
            };
            const Vec3<Ref> alpha = ref_derivative(omega, Ref(t));
            EXPECT_LE(vec_error_in_eps(nlerp_angular_acceleration(a, b, T(t)), alpha),
                      8 * slerp_bound<T>());
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Fast slerp (Eberly): the stated bound

/// The textbook slerp (sin((1 − t)Ω)·a + sin(tΩ)·e)/sin Ω, shortest path, in long double with
/// Ω = 2·atan2(|a − e|, |a + e|): an independent formula, accurate to ~1e-18 away from Ω = 0,
/// which is far below the 1e-9 truncation of slerp_fast and the ε of float being checked.
template<class T>
Quat<long double> textbook_slerp(const Quat<T>& a0, const Quat<T>& b0, long double t) {
    const Quat<long double> a = normalize(quat_cast<long double>(a0));
    Quat<long double> e = normalize(quat_cast<long double>(b0));
    if (dot(a, e) < 0) e = -e;
    const long double omega = 2 * std::atan2(norm(a - e), norm(a + e));
    if (omega < 1e-9L) return normalize(a * (1 - t) + e * t); // error ~Ω², below 1e-18
    return (a * std::sin((1 - t) * omega) + e * std::sin(t * omega)) / std::sin(omega);
}

TEST(SlerpFast, ErrorBoundInDouble) {
    RandomQuats rng(21);
    double worst = 0, worst_angle = 0, worst_extrapolated = 0;
    const auto measure = [&](const Quat<double>& a, const Quat<double>& b) {
        for (int j = 0; j <= 32; ++j) {
            const double t = j / 32.0;
            const Quat<long double> r = textbook_slerp(a, b, t);
            const Quat<long double> q = quat_cast<long double>(slerp_fast(a, b, t));
            worst = std::max(worst, double(norm(q - r)));
            worst_angle = std::max(worst_angle, double(angle_between(normalize(q), r)));
        }
        // Not integers or halves: there the series terminates and the polynomial is exact.
        for (double t : {-0.8, -0.3, 1.2, 1.7})
            worst_extrapolated = std::max(worst_extrapolated,
                                          double(norm(quat_cast<long double>(slerp_fast(a, b, t)) -
                                                      textbook_slerp(a, b, t))));
    };
    for (int i = 0; i < orient::test::sweep_count(3000); ++i)
        measure(rng.next(), rng.next());
    // Angles where the polynomial is worst: the whole range of a·b, 0 (90° apart) included.
    for (int i = 0; i <= 200; ++i) {
        const Quat<double> a = rng.next();
        measure(a, turned(a, rng.next().vec(), Ref(i) / 200 * pi<Ref>()));
    }
    ::testing::Test::RecordProperty("max_distance4", shown(worst));
    ::testing::Test::RecordProperty("max_angle", shown(worst_angle));
    ::testing::Test::RecordProperty("max_distance4_extrapolated", shown(worst_extrapolated));
    EXPECT_LE(worst, 1.9e-9 + 8 * epsilon<double>());
    EXPECT_LE(worst_angle, 6e-10 + 16 * epsilon<double>());
    EXPECT_GT(worst, 1e-9); // the bound is tight: the measured error is the truncation's
    EXPECT_LE(worst_extrapolated, 1e-8);
}

TEST(SlerpFast, FloatIsAFewEps) {
    RandomQuats rng(22);
    double worst = 0;
    for (int i = 0; i < orient::test::sweep_count(1000); ++i) {
        const Quat<float> a = rng.next<float>(), b = rng.next<float>();
        for (int j = 0; j <= 32; ++j) {
            const float t = float(j) / 32;
            const Quat<long double> q = normalize(quat_cast<long double>(slerp_fast(a, b, t)));
            worst = std::max(worst,
                             double(angle_between(q, textbook_slerp(a, b, t)) / epsilon<float>()));
        }
    }
    ::testing::Test::RecordProperty("worst_eps", shown(worst));
    EXPECT_LE(worst, 4.0);
}

TYPED_TEST(Interpolate, SlerpFastIsShortestAndExactInTheMiddle) {
    using T = TypeParam;
    RandomQuats rng(23);
    for (int i = 0; i < 30; ++i) {
        const Quat<T> a = rng.next<T>(), b = rng.next<T>();
        const Quat<T> e = dot(a, b) < T(0) ? -b : b;
        EXPECT_EQ(slerp_fast(a, b, T(0.5)), (a + e) / norm(a + e));
        EXPECT_SAME_ROTATION(slerp_fast(a, -b, T(0.3)), slerp_fast(a, b, T(0.3)), 2);
        // The truncation (1.9e-9) is far above ε for double and wider: compare in radians.
        EXPECT_LE(double(angle_between(slerp_fast(a, b, T(0.3)), slerp(a, b, T(0.3)))),
                  4e-9 + 64 * double(epsilon<T>()));
    }
}

// ---------------------------------------------------------------------------------------------
// squad and its control points

/// The lecture's control point, with its sign slip: q ⊗ exp((−log(q⁻¹ prev) + log(q⁻¹ next))/4).
template<class T>
Quat<T> lecture_control_point(const Quat<T>& prev, const Quat<T>& q, const Quat<T>& next) {
    const Quat<T> qc = conjugate(q);
    return q * exp((log(qc * next) - log(qc * prev)) / T(4));
}

TYPED_TEST(Interpolate, SquadOnEquallySpacedKeysIsSlerp) {
    using T = TypeParam;
    RandomQuats rng(24);
    const Quat<T> base = rng.next<T>();
    const Vec3<T> axis = normalized(rng.next<T>().vec());
    const T step(0.4);
    const auto key = [&](int i) {
        using std::cos;
        using std::sin;
        const T h = step * T(i) / T(2);
        return base * Quat<T>::from_scalar_vector(cos(h), axis * sin(h));
    };
    const Quat<T> s1 = squad_control_point(key(0), key(1), key(2));
    const Quat<T> s2 = squad_control_point(key(1), key(2), key(3));
    // Shoemake's control points of equally spaced keys are the keys themselves.
    EXPECT_SAME_ROTATION(s1, key(1), 4);
    EXPECT_SAME_ROTATION(s2, key(2), 4);
    const Vec3<T> world_axis = rotate(base, axis);
    for (int j = 0; j <= 16; ++j) {
        const T t = T(j) / T(16);
        EXPECT_SAME_ROTATION(squad(key(1), key(2), s1, s2, t), slerp(key(1), key(2), t),
                             2 * slerp_bound<T>());
        // Constant angular velocity: ω = step · axis (world frame) at every t.
        const Vec3<T> w = squad_angular_velocity(key(1), key(2), s1, s2, t);
        EXPECT_LE(double(norm(w - world_axis * step)), 16 * double(epsilon<T>()));
    }
    // The lecture's control points break it: the speed changes along the segment.
    const Quat<T> l1 = lecture_control_point(key(0), key(1), key(2));
    const Quat<T> l2 = lecture_control_point(key(1), key(2), key(3));
    const T speed0 = norm(squad_angular_velocity(key(1), key(2), l1, l2, T(0)));
    const T speed_mid = norm(squad_angular_velocity(key(1), key(2), l1, l2, T(0.5)));
    EXPECT_GT(double(abs(speed0 - speed_mid)), 0.05 * double(step));
    // ... and so do the step angles of the curve itself (not only the analytic velocity).
    const auto lecture_curve = [&](double t) { return squad(key(1), key(2), l1, l2, T(t)); };
    const double first = double(angle_between(lecture_curve(0.0), lecture_curve(0.125)));
    const double middle = double(angle_between(lecture_curve(0.4375), lecture_curve(0.5625)));
    EXPECT_GT(std::abs(first - middle), 0.05 * double(step) / 8);
}

// Hand computation about one axis: keys at angles α, β, γ give the control point at angle
// β − (α + γ − 2β)/4, whatever the signs of the neighbours.
TYPED_TEST(Interpolate, SquadControlPointByHand) {
    using T = TypeParam;
    const T alpha(0.2), beta(0.5), gamma(1.4);
    const Quat<T> expected = rotation_y(beta - (alpha + gamma - T(2) * beta) / T(4));
    EXPECT_SAME_ROTATION(
        squad_control_point(rotation_y(alpha), rotation_y(beta), rotation_y(gamma)), expected, 4);
    const Quat<T> s = squad_control_point(-rotation_y(alpha), rotation_y(beta), -rotation_y(gamma));
    EXPECT_SAME_ROTATION(s, expected, 4);
    EXPECT_GT(dot(s, rotation_y(beta)), T(0)); // in q's hemisphere
    // End key: prev = q gives q ⊗ exp(−log(q⁻¹ next)/4).
    EXPECT_SAME_ROTATION(squad_control_point(rotation_y(beta), rotation_y(beta), rotation_y(gamma)),
                         rotation_y(beta - (gamma - beta) / T(4)), 4);
}

TYPED_TEST(Interpolate, SquadAngularVelocityMatchesFiniteDifferences) {
    using T = TypeParam;
    RandomQuats rng(25);
    for (int i = 0; i < 10; ++i) {
        // Keys a moderate turn apart, in one hemisphere.
        std::array<Quat<T>, 4> k;
        k[0] = rng.next<T>();
        for (int j = 1; j < 4; ++j) {
            k[j] = turned(k[j - 1], rng.next().vec(), Ref(rng.uniform(0.2, 1.2)));
        }
        const Quat<T> s1 = squad_control_point(k[0], k[1], k[2]);
        const Quat<T> s2 = squad_control_point(k[1], k[2], k[3]);
        for (double t : {0.0, 0.15, 0.5, 0.8, 1.0}) {
            const Vec3<T> w = squad_angular_velocity(k[1], k[2], s1, s2, T(t));
            const auto curve = [&](const Ref& s) {
                return squad(widen(k[1]), widen(k[2]), widen(s1), widen(s2), s);
            };
            EXPECT_LE(vec_error_in_eps(w, ref_velocity(curve, Ref(t))), 8 * slerp_bound<T>())
                << "t " << t;
        }
    }
}

// The analytic formula itself, evaluated in 50 digits, against 50-digit differences: agreement to
// 1e-38 shows the formula is right, not only close (the differences are accurate to ~1e-40).
TEST(SquadAngularVelocity, FormulaIsExact) {
    RandomQuats rng(26);
    for (int i = 0; i < 10; ++i) {
        std::array<Quat<Ref>, 4> k;
        for (auto& q : k)
            q = widen(rng.next());
        for (int j = 1; j < 4; ++j)
            if (dot(k[j], k[j - 1]) < 0) k[j] = -k[j];
        const Quat<Ref> s1 = squad_control_point(k[0], k[1], k[2]);
        const Quat<Ref> s2 = squad_control_point(k[1], k[2], k[3]);
        for (double t : {0.0, 0.3, 0.5, 0.95}) {
            const Vec3<Ref> w = squad_angular_velocity(k[1], k[2], s1, s2, Ref(t));
            const Vec3<Ref> r =
                ref_velocity([&](const Ref& s) { return squad(k[1], k[2], s1, s2, s); }, Ref(t));
            EXPECT_LT(static_cast<double>(norm(w - r)), 1e-38);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// squad's angular acceleration

/// d²/dt² of a function of t in 50 digits by the five-point stencil with h = 1e-8: truncation
/// ~h⁴ ≈ 1e-32 and rounding ~1e-50/h² ≈ 1e-34.
template<class F>
auto ref_second_derivative(F f, const Ref& t) {
    const Ref h("1e-8");
    return ((f(t + h) + f(t - h)) * Ref(16) - (f(t + 2 * h) + f(t - 2 * h)) - f(t) * Ref(30)) /
           (12 * h * h);
}

/// World angular acceleration of a unit-quaternion curve in 50 digits, from the quaternion
/// itself: ω = 2·vec(q' ⊗ q*) and, since q' ⊗ q'* is real, α = ω' = 2·vec(q'' ⊗ q*).
template<class F>
Vec3<Ref> ref_acceleration(F curve, const Ref& t) {
    const Quat<Ref> dd = ref_second_derivative(curve, t), q = curve(t);
    return (dd * conjugate(q)).vec() * Ref(2);
}

/// Four hemisphere-aligned keys, each turned from the one before by an angle drawn from
/// [lo, hi] radians about a random axis.
template<class T>
std::array<Quat<T>, 4> chain_of_keys(RandomQuats& rng, double lo, double hi) {
    std::array<Quat<T>, 4> k;
    k[0] = rng.next<T>();
    for (int j = 1; j < 4; ++j) {
        k[j] = turned(k[j - 1], rng.next().vec(), Ref(rng.uniform(lo, hi)));
        if (dot(k[j], k[j - 1]) < T(0)) k[j] = -k[j];
    }
    return k;
}

/// The worst error of squad_angular_acceleration on keys k (segment k[1] → k[2], Shoemake's
/// control points) in ε of T relative to max(1, |α|), and the worst relative error |Δα|/|α|.
/// The reference is the five-point derivative (h = 1e-10, error ~1e-40) of the 50-digit
/// squad_angular_velocity, itself pinned to 50-digit differences of squad by
/// SquadAngularVelocity.FormulaIsExact: second differences of the quaternion (see
/// SquadAngularAcceleration.FormulaIsExact) are only good to ~1e-33 times the curve's sixth
/// derivative, which is not far enough below the ε of cpp_bin_float_quad.
template<class T>
std::pair<double, double> squad_acceleration_error(const std::array<Quat<T>, 4>& k) {
    const Quat<T> s1 = squad_control_point(k[0], k[1], k[2]);
    const Quat<T> s2 = squad_control_point(k[1], k[2], k[3]);
    double worst = 0, worst_relative = 0;
    for (double t : {0.0, 0.15, 0.5, 0.8, 1.0}) {
        const Vec3<T> a = squad_angular_acceleration(k[1], k[2], s1, s2, T(t));
        const Vec3<Ref> r = ref_derivative(
            [&](const Ref& u) {
                return squad_angular_velocity(widen(k[1]), widen(k[2]), widen(s1), widen(s2), u);
            },
            Ref(t));
        worst = std::max(worst, vec_error_in_eps(a, r));
        if (norm(r) > 0)
            worst_relative =
                std::max(worst_relative, static_cast<double>(norm(widen(a) - r) / norm(r)));
    }
    return {worst, worst_relative};
}

TYPED_TEST(Interpolate, SquadAngularAccelerationRandomKeys) {
    using T = TypeParam;
    RandomQuats rng(29);
    double worst = 0;
    for (int i = 0; i < orient::test::sweep_count(16); ++i)
        worst = std::max(worst, squad_acceleration_error(chain_of_keys<T>(rng, 0.2, 1.2)).first);
    ::testing::Test::RecordProperty("worst_eps", shown(worst));
    EXPECT_LE(worst, 4 * slerp_bound<T>());
}

// Keys 1e-8 rad apart: α is of order 1e-8 and must come out without 0/0, to a few ε absolute (the
// key-to-control-point vectors are differences of unit quaternions rounded to ε, so relative to
// |α| the error is up to ~ε/1e-8). Identical keys give ω = α = 0 exactly.
TYPED_TEST(Interpolate, SquadAngularAccelerationNearlyEqualKeys) {
    using T = TypeParam;
    RandomQuats rng(30);
    double worst = 0, worst_relative = 0;
    for (int i = 0; i < orient::test::sweep_count(8); ++i) {
        const auto [abs_err, rel_err] = squad_acceleration_error(chain_of_keys<T>(rng, 5e-9, 2e-8));
        worst = std::max(worst, abs_err);
        worst_relative = std::max(worst_relative, rel_err);
    }
    ::testing::Test::RecordProperty("worst_eps", shown(worst));
    ::testing::Test::RecordProperty("worst_relative", shown(worst_relative));
    EXPECT_LE(worst, 2 * slerp_bound<T>());
    if (epsilon<T>() < T(1e-12)) {
        EXPECT_LE(worst_relative, 64 * double(epsilon<T>()) / 5e-9);
    }
    const Quat<T> q = rng.next<T>();
    for (double t : {0.0, 0.3, 1.0}) {
        EXPECT_EQ(squad_angular_acceleration(q, q, q, q, T(t)), Vec3<T>{});
        EXPECT_EQ(squad_angular_velocity(q, q, q, q, T(t)), Vec3<T>{});
    }
}

// Consecutive keys nearly half a turn apart (rotation angles 3.0 … 3.1 rad, a·b ≈ 0.02 … 0.07).
TYPED_TEST(Interpolate, SquadAngularAccelerationNearlyHalfTurnKeys) {
    using T = TypeParam;
    RandomQuats rng(31);
    double worst = 0;
    for (int i = 0; i < orient::test::sweep_count(16); ++i)
        worst = std::max(worst, squad_acceleration_error(chain_of_keys<T>(rng, 3.0, 3.1)).first);
    ::testing::Test::RecordProperty("worst_eps", shown(worst));
    EXPECT_LE(worst, 4 * slerp_bound<T>());
}

// Two derivations agree: track/squad.hpp differentiates the same squad piece in the body frame
// with the right Jacobians of the exponential map (α_world = R α_body), independently of the
// world-frame left-Jacobian formula of squad_angular_acceleration.
TYPED_TEST(Interpolate, SquadAngularAccelerationAgreesWithTrackPiece) {
    using T = TypeParam;
    RandomQuats rng(34);
    for (int i = 0; i < 4; ++i) {
        const std::array<Quat<T>, 4> k = chain_of_keys<T>(rng, 0.2, 1.2);
        const Quat<T> s1 = squad_control_point(k[0], k[1], k[2]);
        const Quat<T> s2 = squad_control_point(k[1], k[2], k[3]);
        for (double td : {0.1, 0.5, 0.9}) {
            const T t(td);
            const auto piece = detail::squad_piece_derivatives(k[1], k[2], s1, s2, t);
            const Vec3<T> track_alpha = rotate(piece.rotation, piece.body_acceleration);
            const Vec3<T> alpha = squad_angular_acceleration(k[1], k[2], s1, s2, t);
            EXPECT_LE(
                double(norm(alpha - track_alpha) / (std::max(T(1), norm(alpha)) * epsilon<T>())),
                8 * slerp_bound<T>())
                << "t " << td;
        }
    }
}

// By hand: keys equally spaced about one axis have control points equal to the keys, squad is
// slerp, and ω is constant, so α = 0. Unequal spacing about one axis is still a turn about that
// axis, with the angle φ(t) = β + (γ − β)t + h(t)·(σ(t) − p(t)) where p, σ are the angles of the
// inner slerps and h = 2t(1 − t): all linear or quadratic in t, so α = φ''·axis with
// φ'' = −4(σ − p)(t) + 2·h'(t)·(σ − p)', a polynomial evaluated here in T.
TYPED_TEST(Interpolate, SquadAngularAccelerationByHand) {
    using T = TypeParam;
    RandomQuats rng(32);
    const Quat<T> base = rng.next<T>();
    const Vec3<T> axis = normalized(rng.next<T>().vec());
    const Vec3<T> world_axis = rotate(base, axis);
    const auto key = [&](const T& angle) {
        using std::cos;
        using std::sin;
        return base * Quat<T>::from_scalar_vector(cos(angle / T(2)), axis * sin(angle / T(2)));
    };
    const T step(0.4);
    for (int j = 0; j <= 8; ++j) {
        const T t = T(j) / T(8);
        const Quat<T> s1 = squad_control_point(key(T(0)), key(step), key(T(2) * step));
        const Quat<T> s2 = squad_control_point(key(step), key(T(2) * step), key(T(3) * step));
        const Vec3<T> a = squad_angular_acceleration(key(step), key(T(2) * step), s1, s2, t);
        EXPECT_LE(double(norm(a)), 16 * double(epsilon<T>())) << "t " << t;
    }
    // Uneven keys at angles 0, 0.3, 0.9, 1.1 about the axis: control angles
    // σ1 = 0.3 − (0 + 0.9 − 0.6)/4 = 0.225, σ2 = 0.9 − (0.3 + 1.1 − 1.8)/4 = 1.0.
    const T k0(0), k1(0.3), k2(0.9), k3(1.1);
    const T c1 = k1 - (k0 + k2 - T(2) * k1) / T(4), c2 = k2 - (k1 + k3 - T(2) * k2) / T(4);
    const Quat<T> s1 = squad_control_point(key(k0), key(k1), key(k2));
    const Quat<T> s2 = squad_control_point(key(k1), key(k2), key(k3));
    EXPECT_SAME_ROTATION(s1, key(c1), 4);
    for (int j = 0; j <= 8; ++j) {
        const T t = T(j) / T(8);
        // σ − p = (c1 − k1) + ((c2 − c1) − (k2 − k1))·t, so with h = 2t − 2t²:
        // φ'' = h''·(σ − p) + 2h'·(σ − p)' = −4·(σ − p)(t) + 2(2 − 4t)·((c2 − c1) − (k2 − k1)).
        const T d0 = c1 - k1, d1 = (c2 - c1) - (k2 - k1);
        const T phi2 = T(-4) * (d0 + d1 * t) + T(2) * (T(2) - T(4) * t) * d1;
        const Vec3<T> a = squad_angular_acceleration(key(k1), key(k2), s1, s2, t);
        EXPECT_LE(double(norm(a - world_axis * phi2)), 32 * double(epsilon<T>())) << "t " << t;
    }
}

// The analytic formula evaluated in 50 digits against 50-digit second differences of the
// quaternion (accurate to ~1e-32) and first differences of the analytic velocity (~1e-38):
// agreement to 1e-28 and 1e-36 shows the formula is right, not only close.
TEST(SquadAngularAcceleration, FormulaIsExact) {
    RandomQuats rng(33);
    for (int i = 0; i < orient::test::sweep_count(8); ++i) {
        std::array<Quat<Ref>, 4> k;
        for (auto& q : k)
            q = widen(rng.next());
        for (int j = 1; j < 4; ++j)
            if (dot(k[j], k[j - 1]) < 0) k[j] = -k[j];
        const Quat<Ref> s1 = squad_control_point(k[0], k[1], k[2]);
        const Quat<Ref> s2 = squad_control_point(k[1], k[2], k[3]);
        for (double t : {0.0, 0.3, 0.5, 0.95}) {
            const Vec3<Ref> a = squad_angular_acceleration(k[1], k[2], s1, s2, Ref(t));
            const Vec3<Ref> r = ref_acceleration(
                [&](const Ref& s) { return squad(k[1], k[2], s1, s2, s); }, Ref(t));
            EXPECT_LT(static_cast<double>(norm(a - r)), 1e-28) << "t " << t;
            // And against the derivative of the analytic velocity (error ~1e-40).
            const Vec3<Ref> rw = ref_derivative(
                [&](const Ref& s) { return squad_angular_velocity(k[1], k[2], s1, s2, s); },
                Ref(t));
            EXPECT_LT(static_cast<double>(norm(a - rw)), 1e-36) << "t " << t;
        }
    }
}

// ---------------------------------------------------------------------------------------------
// rotate_towards

TYPED_TEST(Interpolate, RotateTowards) {
    using T = TypeParam;
    RandomQuats rng(27);
    for (int i = 0; i < 50; ++i) {
        const Quat<T> from = rng.next<T>(), to = rng.next<T>();
        const T theta = angle_between(from, to);
        // Within reach: `to` exactly, with its sign as given.
        EXPECT_EQ(rotate_towards(from, to, theta), to);
        EXPECT_EQ(rotate_towards(from, -to, theta + T(0.1)), -to);
        EXPECT_EQ(rotate_towards(from, to, T(INFINITY)), to);
        // Not within reach: exactly max_angle of rotation, on the shortest path.
        const T step = theta * T(0.37);
        const Quat<T> q = rotate_towards(from, to, step);
        const Ref moved = angle_between(widen(from), widen(q));
        EXPECT_LE(static_cast<double>(abs(moved - Ref(step)) / Ref(epsilon<T>())),
                  2 * slerp_bound<T>());
        const Ref left = angle_between(widen(q), widen(to));
        EXPECT_LE(static_cast<double>(abs(left - (Ref(theta) - Ref(step))) / Ref(epsilon<T>())),
                  4 * slerp_bound<T>());
        EXPECT_SAME_ROTATION(q, slerp(from, to, step / theta), 2 * slerp_bound<T>());
        // No move.
        EXPECT_EQ(rotate_towards(from, to, T(0)), from);
        EXPECT_EQ(rotate_towards(from, to, T(-1)), from);
    }
    // Opposite rotations (π apart, from·to = 0): defined, towards `to` as given.
    const Quat<T> id = Quat<T>::identity(), flip = Quat<T>::from_xyzw(T(1), T(0), T(0), T(0));
    EXPECT_SAME_ROTATION(rotate_towards(id, flip, T(0.5)), rotation_x(T(0.5)), 4);
    EXPECT_SAME_ROTATION(rotate_towards(id, -flip, T(0.5)), rotation_x(T(-0.5)), 4);
    EXPECT_EQ(rotate_towards(id, flip, pi<T>()), flip);
    // The same rotation with the other sign: already there.
    EXPECT_EQ(rotate_towards(id, -id, T(0.1)), -id);
    EXPECT_THROW(rotate_towards(id, flip, T(NAN)), invalid_input);
}

// ---------------------------------------------------------------------------------------------
// glm as oracle (float and double), away from glm's lerp fallback (cos θ > 1 − ε)

template<class T>
class InterpolateGlm : public ::testing::Test {};
using GlmScalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(InterpolateGlm, GlmScalars);

TYPED_TEST(InterpolateGlm, SlerpMixSquadIntermediate) {
    using T = TypeParam;
    RandomQuats rng(28);
    // glm's sin((1 − t)θ)/sin θ loses accuracy with acos near θ = 0: keep θ away from it.
    const double tol = std::is_same_v<T, float> ? 64 : 32;
    for (int i = 0; i < 200; ++i) {
        const Quat<T> a = rng.next<T>(), b = rng.next<T>();
        if (std::abs(double(dot(a, b))) > 0.99) continue;
        const auto ga = to_glm(a), gb = to_glm(b);
        for (double td : {0.1, 0.35, 0.5, 0.8}) {
            const T t(td);
            EXPECT_SAME_ROTATION(from_glm(glm::slerp(ga, gb, t)), slerp(a, b, t), tol);
            EXPECT_SAME_ROTATION(from_glm(glm::mix(ga, gb, t)), slerp(a, b, t, SlerpPath::as_given),
                                 tol);
            EXPECT_SAME_ROTATION(from_glm(glm::slerp(ga, gb, t, 2)),
                                 slerp(a, b, t, SlerpPath::shortest, 2), 4 * tol);
        }
        // squad and intermediate on keys in one hemisphere (glm does not flip).
        std::array<Quat<T>, 4> k{a, b, rng.next<T>(), rng.next<T>()};
        for (int j = 1; j < 4; ++j)
            if (dot(k[j], k[j - 1]) < T(0)) k[j] = -k[j];
        const Quat<T> s1 = squad_control_point(k[0], k[1], k[2]);
        const Quat<T> s2 = squad_control_point(k[1], k[2], k[3]);
        EXPECT_SAME_ROTATION(from_glm(glm::intermediate(to_glm(k[0]), to_glm(k[1]), to_glm(k[2]))),
                             s1, tol);
        if (std::abs(double(dot(s1, s2))) > 0.99 || std::abs(double(dot(k[1], k[2]))) > 0.99)
            continue;
        for (double td : {0.2, 0.5, 0.7}) {
            const T t(td);
            const Quat<T> ours = squad(k[1], k[2], s1, s2, t);
            const Quat<T> p = slerp(k[1], k[2], t, SlerpPath::as_given),
                          s = slerp(s1, s2, t, SlerpPath::as_given);
            if (std::abs(double(dot(p, s))) > 0.99) continue; // glm's inner lerp fallback
            EXPECT_SAME_ROTATION(
                from_glm(glm::squad(to_glm(k[1]), to_glm(k[2]), to_glm(s1), to_glm(s2), t)), ours,
                tol);
        }
    }
}

} // namespace
