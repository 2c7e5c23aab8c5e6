// rotation_between: the shortest rotation taking one direction onto another, against a 50-digit
// reference, at the snapping rules (equal, opposite), near opposite, at extreme scales, and on
// the inputs of bugs reported against peer libraries.
#include "support/toolkit_reference.hpp"

#include <cmath>
#include <limits>
#include <string>

using namespace orient;
using orient::test::Ref;

namespace {

/// The reference: in 50 digits, from the T inputs taken as exact: angle θ = atan2(|a×b|, a·b),
/// axis unit(a×b), q = (sin(θ/2)·axis, cos(θ/2)). Independent of the half-chord formula tested.
template<class T>
struct Reference {
    Vec3<Ref> a, b;
    Ref angle;
    Quat<Ref> q;
};

template<class T>
Reference<T> reference(const Vec3<T>& from, const Vec3<T>& to) {
    using std::atan2;
    using std::cos;
    using std::sin;
    Reference<T> r;
    r.a = normalized(test::vec_cast<Ref>(from));
    r.b = normalized(test::vec_cast<Ref>(to));
    const Vec3<Ref> c = cross(r.a, r.b);
    r.angle = atan2(stable_norm(c), dot(r.a, r.b));
    const Vec3<Ref> n = stable_norm(c) > Ref(0) ? normalized(c) : any_perpendicular(r.a);
    r.q = Quat<Ref>::from_scalar_vector(cos(r.angle / 2), n * sin(r.angle / 2));
    return r;
}

/// What the brief calls backward accuracy, in units of T's ε, measured in 50 digits:
/// how far q takes â from b̂, how far q's angle is from the angle between the vectors, and how far
/// q's axis is from perpendicular to â and b̂ (|n·â|, |n·b̂|).
struct Backward {
    double maps_onto, angle, axis_perpendicular;
};

template<class T>
Backward backward(const Quat<T>& q, const Reference<T>& r) {
    using std::abs;
    const Quat<Ref> e = test::exact_rotation(q);
    const Ref eps(epsilon<T>());
    Backward out{};
    out.maps_onto = static_cast<double>(stable_norm(rotate(e, r.a) - r.b) / eps);
    out.angle = static_cast<double>(abs(angle(e) - r.angle) / eps);
    const Ref s = stable_norm(e.vec());
    if (s > Ref(0)) {
        const Vec3<Ref> n = e.vec() / s;
        const Ref worst = abs(dot(n, r.a)) > abs(dot(n, r.b)) ? abs(dot(n, r.a)) : abs(dot(n, r.b));
        out.axis_perpendicular = static_cast<double>(worst / eps);
    }
    return out;
}

template<class T>
class RotationBetween : public ::testing::Test {};
TYPED_TEST_SUITE(RotationBetween, orient::test::Scalars);

TYPED_TEST(RotationBetween, RandomPairsMatchTheFiftyDigitReference) {
    using T = TypeParam;
    std::mt19937_64 gen(20240611);
    const int n = test::sweep_count(std::is_same_v<T, test::quad> ? 200 : 2000);
    double worst_map = 0, worst_angle = 0, worst_axis = 0, worst_q = 0;
    for (int i = 0; i < n; ++i) {
        const Vec3<T> from = test::random_vector<T>(gen), to = test::random_vector<T>(gen);
        const Quat<T> q = rotation_between(from, to);
        const Reference<T> r = reference(from, to);
        const Backward b = backward(q, r);
        worst_map = std::max(worst_map, b.maps_onto);
        worst_angle = std::max(worst_angle, b.angle);
        worst_axis = std::max(worst_axis, b.axis_perpendicular);
        // Forward error: the problem's condition number is 1/sin θ for the axis (large only
        // near 0 or π, rare here); scale the bound by it.
        using std::sin;
        const double cond = 1.0 / std::max(1e-3, static_cast<double>(sin(r.angle)));
        worst_q = std::max(worst_q, test::error_in_eps(q, test::quat_cast<T>(r.q)) / cond);
        EXPECT_GE(q.w, T(0));
        EXPECT_TRUE(is_unit(q));
    }
    EXPECT_LE(worst_map, 6.0);
    EXPECT_LE(worst_angle, 6.0);
    EXPECT_LE(worst_axis, 6.0);
    EXPECT_LE(worst_q, 8.0);
}

TYPED_TEST(RotationBetween, EqualDirectionsGiveTheExactIdentity) {
    using T = TypeParam;
    std::mt19937_64 gen(7);
    for (int i = 0; i < 200; ++i) {
        const Vec3<T> v = test::random_vector<T>(gen);
        // 3·v rounds each component, so normalised 3v and v differ by up to ~2ε: still "equal"
        // by the documented |â − b̂| ≤ 4ε rule.
        for (const Vec3<T>& w : {v, T(3) * v, v * T(0.1), v * T(1024), v / T(7)}) {
            EXPECT_EQ(rotation_between(v, w), Quat<T>::identity()) << v << " " << w;
            EXPECT_EQ(rotation_between(w, v), Quat<T>::identity()) << v << " " << w;
        }
    }
    for (int i = 0; i < 3; ++i)
        EXPECT_EQ(rotation_between(Vec3<T>::unit(i), T(5) * Vec3<T>::unit(i)), Quat<T>::identity());
}

TYPED_TEST(RotationBetween, OppositeBasisAxesTurnAboutTheStatedPerpendicular) {
    using T = TypeParam;
    // Hand-worked from the any_perpendicular rule (least aligned basis axis, ties x, y, z):
    // from +x about +z, +y about −z, +z about +y, and the negated axes about the negated ones.
    const Vec3<T> x = Vec3<T>::unit_x(), y = Vec3<T>::unit_y(), z = Vec3<T>::unit_z();
    const struct {
        Vec3<T> from, axis;
    } cases[] = {{x, z}, {-x, -z}, {y, -z}, {-y, z}, {z, y}, {-z, -y}};
    for (const auto& c : cases) {
        const Quat<T> q = rotation_between(c.from, -c.from);
        EXPECT_EQ(q, Quat<T>::from_scalar_vector(T(0), c.axis)) << c.from;
        EXPECT_EQ(rotate(q, c.from), -c.from) << c.from; // exact: a 180° turn of a basis axis
        // Scaled inputs land on the same rule.
        EXPECT_EQ(rotation_between(T(3) * c.from, T(-0.25) * c.from), q);
    }
}

TYPED_TEST(RotationBetween, OppositeRandomVectorsTurnAboutAnyPerpendicular) {
    using T = TypeParam;
    std::mt19937_64 gen(11);
    for (int i = 0; i < 200; ++i) {
        const Vec3<T> v = test::random_vector<T>(gen);
        const Quat<T> expected =
            Quat<T>::from_scalar_vector(T(0), any_perpendicular(normalized(v)));
        EXPECT_EQ(rotation_between(v, -v), expected) << v;
        EXPECT_EQ(rotation_between(v, T(-3) * v), expected) << v;
        const Reference<T> r = reference(v, -v);
        const Backward b = backward(rotation_between(v, -v), r);
        EXPECT_LE(b.maps_onto, 4.0);
        EXPECT_LE(b.axis_perpendicular, 4.0);
        EXPECT_LE(b.angle, 4.0);
    }
}

TYPED_TEST(RotationBetween, NearlyOppositeIsBackwardAccurate) {
    using T = TypeParam;
    using std::cos;
    using std::sin;
    std::mt19937_64 gen(99);
    // δ from opposite: 1e-3 down to 1e-15 (only those at least 8ε of T: below that the
    // documented opposite snap applies).
    int checked = 0;
    for (double delta = 1e-3; delta >= 1e-15; delta /= 10) {
        if (delta < 8 * test::eps_of<T>()) break;
        for (int i = 0; i < 40; ++i) {
            // from: random unit; to: −from turned by δ about a random perpendicular, built in 50
            // digits and rounded to T (the T values are the inputs; the reference uses them).
            const Vec3<Ref> a = normalized(test::vec_cast<Ref>(test::random_vector<T>(gen)));
            const Vec3<Ref> p =
                normalized(cross(a, test::vec_cast<Ref>(test::random_vector<T>(gen))));
            const Vec3<Ref> b = -a * cos(Ref(delta)) + p * sin(Ref(delta));
            const Vec3<T> from = test::vec_cast<T>(a), to = test::vec_cast<T>(b);
            const Quat<T> q = rotation_between(from, to);
            const Reference<T> r = reference(from, to);
            const Backward e = backward(q, r);
            EXPECT_LE(e.maps_onto, 6.0) << "delta " << delta;
            EXPECT_LE(e.angle, 6.0) << "delta " << delta;
            EXPECT_LE(e.axis_perpendicular, 6.0) << "delta " << delta;
            // Forward error is bounded by the problem's conditioning, ε/δ for the axis.
            const double pi_minus = static_cast<double>(pi<Ref>() - r.angle);
            EXPECT_LE(test::error_in_eps(q, test::quat_cast<T>(r.q)), 8.0 + 8.0 / pi_minus)
                << "delta " << delta;
            ++checked;
        }
    }
    EXPECT_GE(checked, 40 * 3);
}

TEST(RotationBetweenDouble, AngleOneTrillionthFromOpposite) {
    // The brief's case: θ = π − 1e-12, exercised with exactly representable axis inputs.
    const double d = 1e-12;
    const Vec3<double> from{1, 0, 0}, to{-std::cos(d), std::sin(d), 0};
    const Quat<double> q = rotation_between(from, to);
    const Reference<double> r = reference(from, to);
    const Backward b = backward(q, r);
    EXPECT_LE(b.maps_onto, 2.0);
    EXPECT_LE(b.angle, 2.0);
    EXPECT_LE(b.axis_perpendicular, 1.0);
    // Here the inputs are exact in the z = 0 plane, so even the axis is exact: +z.
    EXPECT_SAME_ROTATION(q, test::quat_cast<double>(r.q), 2.0);
    EXPECT_EQ(q.x, 0.0);
    EXPECT_EQ(q.y, 0.0);
}

TEST(RotationBetweenDouble, ExtremeScales) {
    std::mt19937_64 gen(5);
    for (int i = 0; i < 200; ++i) {
        const Vec3<double> v = test::random_vector<double>(gen),
                           w = test::random_vector<double>(gen);
        const Reference<double> r = reference(v, w);
        for (const double sv : {1e-300, 1.0, 1e300})
            for (const double sw : {1e-300, 1.0, 1e300}) {
                const Vec3<double> a = v * sv, b = w * sw;
                const Quat<double> q = rotation_between(a, b);
                ASSERT_TRUE(is_finite(q)) << a << " " << b;
                // Scaling rounds each component (relative ε/2), so compare backward with the
                // reference of the unscaled pair.
                const Backward e = backward(q, r);
                EXPECT_LE(e.maps_onto, 8.0);
                EXPECT_LE(e.angle, 8.0);
            }
    }
    // Subnormal-range and near-overflow exact powers of two: identical directions.
    const Vec3<double> t{std::ldexp(1.0, -1060), std::ldexp(3.0, -1060), 0};
    EXPECT_EQ(rotation_between(t, Vec3<double>{1, 3, 0}), Quat<double>::identity());
    const Vec3<double> h{std::ldexp(1.0, 1020), -std::ldexp(1.0, 1021), std::ldexp(1.0, 1023)};
    EXPECT_EQ(rotation_between(h, -h),
              Quat<double>::from_scalar_vector(0.0, any_perpendicular(normalized(h))));
}

TYPED_TEST(RotationBetween, CheckedRefusesZeroAndNonFinite) {
    using T = TypeParam;
    const Vec3<T> ok{T(1), T(2), T(3)}, zero{};
    const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
    const auto expect_refusal = [](const Vec3<T>& a, const Vec3<T>& b, const std::string& word) {
        try {
            (void)checked::rotation_between(a, b);
            ADD_FAILURE() << "accepted " << a << " -> " << b;
        } catch (const invalid_input& e) {
            EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
        }
    };
    expect_refusal(zero, ok, "from = (0, 0, 0)");
    expect_refusal(ok, zero, "to = (0, 0, 0)");
    expect_refusal(Vec3<T>{nan, T(0), T(1)}, ok, "NaN or infinite");
    expect_refusal(ok, Vec3<T>{T(0), inf, T(1)}, "NaN or infinite");
    EXPECT_EQ(checked::rotation_between(ok, ok), Quat<T>::identity());
    EXPECT_EQ(checked::rotation_between(ok, -ok), rotation_between(ok, -ok));
}

// ---- Inputs from bugs reported against peer libraries (each must map from onto to). ----

template<class T>
void expect_maps_onto(const Vec3<T>& from, const Vec3<T>& to, double eps_units) {
    const Quat<T> q = rotation_between(from, to);
    const Backward b = backward(q, reference(from, to));
    EXPECT_LE(b.maps_onto, eps_units) << from << " -> " << to << ": " << q;
    EXPECT_LE(b.angle, eps_units) << from << " -> " << to << ": " << q;
}

TEST(RotationBetweenPeerBugs, ThreeJsNearlyOppositeMissedTheEpsilonTest) {
    // https://github.com/mrdoob/three.js/issues/24932: setFromUnitVectors((0, 1.11e-16, -1),
    // (0, 0, 1)) returned w = 0.894 (a 53° turn) because 1 + dot fell just above its epsilon.
    expect_maps_onto(Vec3<double>{0, 1.1102230246251563e-16, -0.9999999999999998},
                     Vec3<double>{0, 0, 1}, 4.0);
    // https://github.com/mrdoob/three.js/issues/21477 (comment of 2025-06-19): Z onto
    // (0, 2.22e-16, -1) gave a rotation taking Z to (0, 0.8, 0.6).
    expect_maps_onto(Vec3<double>{0, 0, 1},
                     Vec3<double>{0, 2.2204460492503128e-16, -0.9999999999999996}, 4.0);
    // The same in float, where three.js's Number.EPSILON test would be meaningless.
    expect_maps_onto(Vec3<float>{0, 1e-7f, -1}, Vec3<float>{0, 0, 1}, 4.0);
}

TEST(RotationBetweenPeerBugs, GodotUpToDownWasTheIdentity) {
    // https://github.com/godotengine/godot/issues/80249: Quaternion(Up, Down) * Up == Up (its
    // opposite fallback always turned about Y). Every opposite basis pair must really flip.
    for (int i = 0; i < 3; ++i)
        for (const double s : {1.0, -1.0}) {
            const Vec3<double> v = Vec3<double>::unit(i) * s;
            EXPECT_EQ(rotate(rotation_between(v, -v), v), -v) << v;
        }
}

TEST(RotationBetweenPeerBugs, OppositeVectorsGaveIdentityOrNaN) {
    // https://github.com/g-truc/glm/issues/469: glm::quat((0,1,0), (0,-1,0)) was the identity.
    EXPECT_EQ(rotate(rotation_between(Vec3<double>{0, 1, 0}, Vec3<double>{0, -1, 0}),
                     Vec3<double>{0, 1, 0}),
              (Vec3<double>{0, -1, 0}));
    // https://github.com/libgdx/libgdx/issues/4376: setFromCross((0,0,1), (0,0,-1)) = identity.
    EXPECT_EQ(
        rotate(rotation_between(Vec3<float>{0, 0, 1}, Vec3<float>{0, 0, -1}), Vec3<float>{0, 0, 1}),
        (Vec3<float>{0, 0, -1}));
    // https://github.com/defold/defold/issues/6344: quat_from_to((1,0,0), (-1,0,0)) was NaN.
    // https://github.com/glotzerlab/rowan/issues/3: (0,0,1) -> (0,0,-1) was NaN.
    EXPECT_TRUE(is_finite(rotation_between(Vec3<double>{1, 0, 0}, Vec3<double>{-1, 0, 0})));
    EXPECT_TRUE(is_finite(rotation_between(Vec3<double>{0, 0, 1}, Vec3<double>{0, 0, -1})));
    // https://github.com/rustgd/cgmath/pull/400: its test expects (-3,0,0) -> (40,0,0) to be
    // Quaternion::new(w 0, x 0, y 0, z -1): exactly our any_perpendicular(−x) = −z rule.
    EXPECT_EQ(rotation_between(Vec3<double>{-3, 0, 0}, Vec3<double>{40, 0, 0}),
              Quat<double>::from_xyzw(0, 0, -1, 0));
}

TEST(RotationBetweenPeerBugs, EqualVectorsGaveAHalfTurn) {
    // https://github.com/godotengine/godot/issues/101789: parallel equal vectors gave 180°.
    // https://github.com/ANYbotics/kindr/pull/16: equal vectors were not the identity.
    const Vec3<double> v{0.3, -0.5, 0.8};
    EXPECT_EQ(rotation_between(v, v), Quat<double>::identity());
    EXPECT_EQ(rotation_between(v, v * 2.5), Quat<double>::identity());
    // Nearly equal: a genuine tiny turn, not a half turn.
    const Vec3<double> w{0.3, -0.5, 0.8 + 1e-9};
    EXPECT_LT(angle(rotation_between(v, w)), 1e-9);
    expect_maps_onto(v, w, 4.0);
}

TEST(RotationBetweenPeerBugs, AbsoluteThresholdNearOpposite) {
    // https://github.com/PX4/PX4-Autopilot/issues/25330: a 1e-5 threshold on |cross| sends
    // vectors 1e-6 rad from opposite to the 180° fallback, off by 1e-6. No threshold of that
    // kind here: the result is accurate to ε.
    expect_maps_onto(Vec3<double>{1, 0, 0}, Vec3<double>{-std::cos(1e-6), std::sin(1e-6), 0}, 2.0);
    expect_maps_onto(Vec3<float>{1, 0, 0}, Vec3<float>{-1, 1e-5f, 0}, 4.0);
}

} // namespace
