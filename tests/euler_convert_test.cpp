// Euler angles ⇄ quaternion for all 24 conventions, both ways: hand-worked matrices, the
// frame rule, ranges, gimbal lock, aliases, the nearest-triple variant, one- and two-axis
// sequences. Backward errors are measured in 50-digit arithmetic.
#include "support/orient_test.hpp"

using namespace orient;
using orient::test::Ref;

namespace {

template<class To, class From>
EulerAngles<To> widen(const EulerAngles<From>& e) {
    return EulerAngles<To>(e.sequence, To(e[0]), To(e[1]), To(e[2]));
}

/// Backward error of a decomposition in units of T's ε: the angle between the input rotation and
/// the rotation of the returned angles, both evaluated in 50 digits.
template<class T>
double backward_error(const Quat<T>& q, const EulerAngles<T>& e) {
    const Quat<Ref> in = normalize(orient::test::quat_cast<Ref>(q));
    const Quat<Ref> out = to_quat(widen<Ref>(e));
    return static_cast<double>(angle_between(in, out) / Ref(epsilon<T>()));
}

/// The elementary rotation matrices written out by hand (column vectors, counter-clockwise).
template<class T>
Mat3<T> hand_matrix(Axis a, T t) {
    using std::cos;
    using std::sin;
    const T c = cos(t), s = sin(t);
    switch (a) {
    case Axis::X:
        return Mat3<T>::from_rows(1, 0, 0, 0, c, -s, 0, s, c);
    case Axis::Y:
        return Mat3<T>::from_rows(c, 0, s, 0, 1, 0, -s, 0, c);
    default:
        return Mat3<T>::from_rows(c, -s, 0, s, c, 0, 0, 0, 1);
    }
}

} // namespace

template<class T>
class EulerConvertTest : public ::testing::Test {};
TYPED_TEST_SUITE(EulerConvertTest, orient::test::Scalars);

TYPED_TEST(EulerConvertTest, MatchesHandWrittenMatrixProductsInEveryConvention) {
    using T = TypeParam;
    const T a(0.3), b(-1.1), c(2.4);
    for (const EulerSequence& s : seq::all) {
        const Mat3<T> A = hand_matrix(s.axis(0), a), B = hand_matrix(s.axis(1), b),
                      C = hand_matrix(s.axis(2), c);
        // Intrinsic "ABC"(a, b, c) = R_A(a) R_B(b) R_C(c); extrinsic = R_c(c) R_b(b) R_a(a).
        const Mat3<T> expected = s.is_intrinsic() ? A * B * C : C * B * A;
        EXPECT_LE(orient::test::max_abs_diff(to_mat3(EulerAngles<T>(s, a, b, c)), expected),
                  T(8) * epsilon<T>())
            << s;
    }
}

TYPED_TEST(EulerConvertTest, IntrinsicEqualsReversedExtrinsic) {
    using T = TypeParam;
    for (const EulerSequence& s : seq::all) {
        const Quat<T> p = to_quat(EulerAngles<T>(s, T(0.5), T(0.25), T(-2)));
        const Quat<T> q = to_quat(EulerAngles<T>(s.with_other_frame(), T(-2), T(0.25), T(0.5)));
        EXPECT_SAME_ROTATION(p, q, 4) << s;
    }
}

TYPED_TEST(EulerConvertTest, RoundTripReturnsTheSameAnglesAwayFromLock) {
    using T = TypeParam;
    orient::test::RandomQuats rng(24);
    for (const EulerSequence& s : seq::all) {
        for (int n = 0; n < orient::test::sweep_count(200); ++n) {
            const double lo = s.is_tait_bryan() ? -1.4 : 0.15, hi = s.is_tait_bryan() ? 1.4 : 3.0;
            const T a(rng.uniform(-3.1, 3.1)), b(rng.uniform(lo, hi)), c(rng.uniform(-3.1, 3.1));
            const EulerResult<T> r = to_euler(to_quat(EulerAngles<T>(s, a, b, c)), s);
            using std::abs;
            // Away from lock the angles are well conditioned: forward error ~ 1/cos(b) ε.
            const T tol = T(64) * epsilon<T>();
            EXPECT_LE(abs(r.angles[0] - a), tol) << s << " " << a << " " << b << " " << c;
            EXPECT_LE(abs(r.angles[1] - b), tol) << s << " " << a << " " << b << " " << c;
            EXPECT_LE(abs(r.angles[2] - c), tol) << s << " " << a << " " << b << " " << c;
            EXPECT_FALSE(r.gimbal_lock);
            EXPECT_EQ(r.projection_error, T(0));
        }
    }
}

TYPED_TEST(EulerConvertTest, BackwardErrorWithinFourEpsForRandomRotations) {
    using T = TypeParam;
    orient::test::RandomQuats rng(5);
    const int count = orient::test::sweep_count(std::is_floating_point_v<T> ? 300 : 20);
    for (const EulerSequence& s : seq::all) {
        for (int n = 0; n < count; ++n) {
            const Quat<T> q = rng.next<T>();
            for (const Quat<T>& qs : {q, Quat<T>(-q)}) {
                const EulerResult<T> r = to_euler(qs, s);
                EXPECT_LE(backward_error(qs, r.angles), orient::test::conversion_bound<T>())
                    << s << " " << qs;
            }
        }
    }
}

TYPED_TEST(EulerConvertTest, RangesAndSignInvariance) {
    using T = TypeParam;
    orient::test::RandomQuats rng(9);
    for (const EulerSequence& s : seq::all) {
        for (int n = 0; n < 50; ++n) {
            const Quat<T> q = rng.next<T>();
            const EulerResult<T> r = to_euler(q, s), m = to_euler(-q, s);
            EXPECT_EQ(r.angles, m.angles) << s << " " << q; // q and −q: identical angles
            const T p = pi<T>();
            EXPECT_GT(r.angles[0], -p);
            EXPECT_LE(r.angles[0], p);
            EXPECT_GT(r.angles[2], -p);
            EXPECT_LE(r.angles[2], p);
            if (s.is_tait_bryan()) {
                EXPECT_GE(r.angles[1], -half_pi<T>());
                EXPECT_LE(r.angles[1], half_pi<T>());
            } else {
                EXPECT_GE(r.angles[1], T(0));
                EXPECT_LE(r.angles[1], p);
            }
        }
    }
}

TYPED_TEST(EulerConvertTest, ExactGimbalLockSetsThirdAngleToZero) {
    using T = TypeParam;
    orient::test::RandomQuats rng(13);
    for (const EulerSequence& s : seq::all) {
        const std::array<T, 2> limits = s.is_tait_bryan()
                                            ? std::array<T, 2>{half_pi<T>(), -half_pi<T>()}
                                            : std::array<T, 2>{T(0), pi<T>()};
        for (const T& b : limits) {
            for (int n = 0; n < 40; ++n) {
                const T a(rng.uniform(-3, 3)), c(rng.uniform(-3, 3));
                const Quat<T> q = to_quat(EulerAngles<T>(s, a, b, c));
                const EulerResult<T> r = to_euler(q, s);
                EXPECT_TRUE(r.gimbal_lock) << s << " b=" << b;
                EXPECT_EQ(r.angles[2], T(0)) << s;
                EXPECT_LE(backward_error(q, r.angles), orient::test::conversion_bound<T>())
                    << s << " " << a << " " << b << " " << c;
                using std::abs;
                EXPECT_LE(abs(r.angles[1] - b), T(4) * epsilon<T>()) << s;
            }
        }
    }
}

TYPED_TEST(EulerConvertTest, NearGimbalLockIsNotLockedAndStaysAccurate) {
    using T = TypeParam;
    orient::test::RandomQuats rng(17);
    for (const EulerSequence& s : seq::all) {
        for (int k = 3; k <= 12; ++k) {
            using std::pow;
            const T delta = pow(T(10), T(-k));
            if (delta < T(64) * epsilon<T>()) continue; // not representable as "near" in float
            for (int n = 0; n < 10; ++n) {
                const T limit = s.is_tait_bryan() ? half_pi<T>() : (n % 2 ? pi<T>() : T(0));
                const T b = limit == T(0) ? delta : limit - delta;
                const T a(rng.uniform(-3, 3)), c(rng.uniform(-3, 3));
                const Quat<T> q = to_quat(EulerAngles<T>(s, a, n % 3 ? b : T(-b), c));
                const EulerResult<T> r = to_euler(q, s);
                EXPECT_FALSE(r.gimbal_lock) << s << " delta=" << delta;
                EXPECT_LE(backward_error(q, r.angles), orient::test::conversion_bound<T>())
                    << s << " delta=" << delta;
            }
        }
    }
}

TYPED_TEST(EulerConvertTest, AliasesBuildTheSameRotation) {
    using T = TypeParam;
    // Tait–Bryan (a + π, π − b, c + π); proper Euler (a + π, −b, c + π).
    const T a(0.4), b(0.7), c(-1.9), p = pi<T>();
    for (const EulerSequence& s : seq::all) {
        const Quat<T> q = to_quat(EulerAngles<T>(s, a, b, c));
        const EulerAngles<T> alias(s, a + p, s.is_tait_bryan() ? p - b : -b, c + p);
        EXPECT_SAME_ROTATION(q, to_quat(alias), 8) << s;
        // to_euler gives the canonical one, not the alias.
        EXPECT_NEAR(double(to_euler(to_quat(alias), s).angles[1]), double(b), 1e-6) << s;
    }
}

TYPED_TEST(EulerConvertTest, ConvertsBetweenConventions) {
    using T = TypeParam;
    for (const EulerSequence& from : seq::all) {
        const EulerAngles<T> e(from, T(0.2), T(0.9), T(-0.6));
        for (const EulerSequence& to : seq::all) {
            const EulerResult<T> r = to_euler(e, to);
            EXPECT_EQ(r.angles.sequence, to);
            EXPECT_SAME_ROTATION(to_quat(r.angles), to_quat(e), 8) << from << " -> " << to;
        }
    }
}

TEST(EulerNearest, PicksTheAliasAndTurnsThatStayContinuousThroughThePole) {
    // Pitch sweeps 80° → 100° about Y in intrinsic XYZ: the canonical decomposition flips to the
    // alias past 90°; the nearest variant continues smoothly.
    const EulerSequence s = seq::XYZ;
    std::array<double, 3> prev{0.3, deg(80.0), -0.2};
    for (int n = 0; n <= 200; ++n) {
        const double pitch = deg(80.0 + 0.1 * n);
        const Quat<double> q = to_quat(EulerAngles<double>(s, 0.3, pitch, -0.2));
        const EulerResult<double> r = to_euler_nearest(q, s, prev);
        EXPECT_SAME_ROTATION(to_quat(r.angles), q, 8);
        for (int i = 0; i < 3; ++i)
            EXPECT_LT(std::abs(r.angles[i] - prev[i]), 0.01) << n;
        prev = r.angles.angles;
    }
    EXPECT_NEAR(prev[1], deg(100.0), 1e-12);
    EXPECT_NEAR(prev[0], 0.3, 1e-12);
    // The canonical decomposition at 100° is the alias (a + π, π − b, c + π) wrapped.
    const EulerResult<double> canon =
        to_euler(to_quat(EulerAngles<double>(s, 0.3, deg(100.0), -0.2)), s);
    EXPECT_NEAR(canon.angles[1], deg(80.0), 1e-12);
    EXPECT_NEAR(canon.angles[0], 0.3 - pi<double>(), 1e-12);
}

TEST(EulerNearest, UnwrapsMultiplesOfTwoPi) {
    const Quat<double> q = to_quat(EulerAngles<double>(seq::ZYX, 3.1, 0.2, -3.1));
    const EulerResult<double> r = to_euler_nearest(q, seq::ZYX, {3.1 + 4 * pi<double>(), 0.2, 3.2});
    EXPECT_NEAR(r.angles[0], 3.1 + 4 * pi<double>(), 1e-12);
    EXPECT_NEAR(r.angles[2], -3.1 + 2 * pi<double>(), 1e-12);
    EXPECT_SAME_ROTATION(to_quat(r.angles), q, 8);
}

TEST(EulerNearest, AtGimbalLockSplitsTheTurnNearestThePrevious) {
    // At exact lock only a + c (XYZ, pitch +90°: R = R_X(a) R_Y(π/2) R_Z(c) depends on a + c) is
    // determined; the nearest split to (p_a, p_c) moves both by the same amount.
    for (const EulerSequence& s : seq::all) {
        const double limit = s.is_tait_bryan() ? half_pi<double>() : 0.0;
        const Quat<double> q = to_quat(EulerAngles<double>(s, 1.0, limit, 0.5));
        const std::array<double, 3> prev{0.9, limit, 0.4};
        const EulerResult<double> r = to_euler_nearest(q, s, prev);
        EXPECT_TRUE(r.gimbal_lock) << s;
        EXPECT_SAME_ROTATION(to_quat(r.angles), q, 8) << s;
        // The point of the lock line nearest prev. Where the sum a + c is determined (1.5 vs
        // prev's 1.3), each outer angle moves by 0.1; where the difference is (0.5, as prev's),
        // prev is on the line and nothing moves.
        const double d0 = r.angles[0] - prev[0], d2 = r.angles[2] - prev[2];
        EXPECT_NEAR(std::abs(d0), std::abs(d2), 1e-12) << s << " " << r.angles;
        EXPECT_TRUE(std::abs(std::abs(d0) - 0.1) < 1e-12 || std::abs(d0) < 1e-12)
            << s << " " << r.angles;
    }
}

TEST(EulerPartial, OneAxisIsTheTwist) {
    // "Y" of a pure yaw: exact, no projection error.
    for (const double t : {0.0, 0.5, -2.0, 3.0}) {
        const EulerResult<double> r = to_euler(rotation_y(t), EulerSequence("Y"));
        EXPECT_NEAR(r.angles[0], t, 1e-15);
        EXPECT_LT(r.projection_error, 1e-15);
    }
    // Yaw 0.7 followed by a pitch of 0.3 about the body x axis: the nearest yaw is not 0.7 in
    // general, but the twist about Y; its error is the swing angle, here computed by hand:
    // q = q_y(0.7) q_x(0.3) has twist about y of 0.7 and a swing of 0.3.
    const Quat<double> q = rotation_y(0.7) * rotation_x(0.3);
    const EulerResult<double> r = to_euler(q, EulerSequence("Y"));
    EXPECT_NEAR(r.angles[0], 0.7, 1e-15);
    EXPECT_NEAR(r.projection_error, 0.3, 1e-15);
}

TEST(EulerPartial, TwoAxisKeepsTheMissingBodyAxis) {
    // The lecture's car: yaw (Y) then pitch (X), intrinsic "YX". A roll c is dropped: the result
    // is R_Y(a) R_X(b), which sends the body z axis where the input did, and misses by |c|.
    const EulerSequence yx("YX");
    for (const double c : {0.0, 0.2, -1.0}) {
        const Quat<double> q = to_quat(EulerAngles<double>(seq::YXZ, 0.8, -0.4, c));
        const EulerResult<double> r = to_euler(q, yx);
        EXPECT_NEAR(r.angles[0], 0.8, 1e-14);
        EXPECT_NEAR(r.angles[1], -0.4, 1e-14);
        EXPECT_EQ(r.angles[2], 0.0);
        EXPECT_NEAR(r.projection_error, std::abs(c), 1e-14);
        const Vec3<double> fwd = rotate(q, Vec3<double>::unit_z());
        EXPECT_LT(max_abs(rotate(to_quat(r.angles), Vec3<double>::unit_z()) - fwd), 1e-15);
    }
    // Extrinsic "yx": keeps where q⁻¹ sends the world z axis.
    const Quat<double> q = to_quat(EulerAngles<double>(seq::yxz, 0.8, -0.4, 0.3));
    const EulerResult<double> r = to_euler(q, EulerSequence("yx"));
    EXPECT_NEAR(r.projection_error, 0.3, 1e-14);
    EXPECT_LT(max_abs(rotate(conjugate(to_quat(r.angles)), Vec3<double>::unit_z()) -
                      rotate(conjugate(q), Vec3<double>::unit_z())),
              1e-15);
}

TEST(EulerPartial, BuildsRotationsLikeThreeAxisOnes) {
    const Quat<double> car = to_quat(EulerAngles<double>(EulerSequence("YX"), 0.5, 0.2));
    EXPECT_SAME_ROTATION(car, rotation_y(0.5) * rotation_x(0.2), 2);
    const Quat<double> ext = to_quat(EulerAngles<double>(EulerSequence("yx"), 0.5, 0.2));
    EXPECT_SAME_ROTATION(ext, rotation_x(0.2) * rotation_y(0.5), 2);
}

TEST(EulerLockTolerance, LooserToleranceLocksEarlierAndCostsAtMostTwiceIt) {
    const Quat<double> q =
        to_quat(EulerAngles<double>(seq::ZYX, 0.4, half_pi<double>() - 1e-7, 0.9));
    EXPECT_FALSE(to_euler(q, seq::ZYX).gimbal_lock);
    const EulerResult<double> r = to_euler(q, seq::ZYX, 1e-6);
    EXPECT_TRUE(r.gimbal_lock);
    EXPECT_EQ(r.angles[2], 0.0);
    EXPECT_LE(angle_between(q, to_quat(r.angles)), 2e-7 + 1e-15);
}
