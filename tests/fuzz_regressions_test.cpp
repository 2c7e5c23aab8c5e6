// Inputs the fuzz targets found (fuzz/, docs/reliability.md), each fixed and pinned here. Every
// test names the target that found it and asserts the correct answer against a reference
// computed independently: by hand, or in 50 digits (orient::test::Ref) from the same rotation at
// scale 1.
#include "support/orient_test.hpp"

#include <orient/checked.hpp>
#include <orient/interpolate.hpp>
#include <orient/track.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace orient;
using orient::test::Ref;

namespace {

constexpr double big = std::numeric_limits<double>::max();

/// The matrix of a quaternion, by the textbook formula in 50 digits after normalising it there.
Mat3<double> reference_matrix(const Quat<double>& q) {
    const Quat<Ref> u = normalize(orient::test::quat_cast<Ref>(q));
    const Ref x = u.x, y = u.y, z = u.z, w = u.w;
    const Ref one(1), two(2);
    const Ref m[9] = {
        one - two * (y * y + z * z), two * (x * y - w * z),       two * (x * z + w * y),
        two * (x * y + w * z),       one - two * (x * x + z * z), two * (y * z - w * x),
        two * (x * z - w * y),       two * (y * z + w * x),       one - two * (x * x + y * y)};
    Mat3<double> r;
    for (int i = 0; i < 9; ++i)
        r(i / 3, i % 3) = static_cast<double>(m[i]);
    return r;
}

} // namespace

// convert_fuzz: to_mat3 formed s = 2/|q|²; for q of finite but huge norm |q|² overflowed (s = 0,
// the identity came back), for tiny q it underflowed (NaN). Its precondition is only q finite and
// non-zero.
TEST(FuzzRegressions, MatrixOfHugeOrTinyQuaternion) {
    const std::vector<Quat<double>> inputs = {
        Quat<double>::from_xyzw(0.562871856840793549637, -big, 0, 0), // found by the fuzzer
        Quat<double>::from_xyzw(0.3e300, -0.5e300, 0.1e300, 0.8e300),
        Quat<double>::from_xyzw(0.3e-300, -0.5e-300, 0.1e-300, 0.8e-300),
        Quat<double>::from_xyzw(0, 0, 4.9e-322, 0), // subnormal
    };
    for (const Quat<double>& q : inputs) {
        const Mat3<double> m = to_mat3(q);
        EXPECT_LE(orient::test::max_abs_diff(m, reference_matrix(q)), 4 * epsilon<double>()) << q;
    }
    // −DBL_MAX along y: the 180° turn about y, diag(−1, 1, −1) to rounding.
    const Mat3<double> m = to_mat3(inputs[0]);
    EXPECT_NEAR(m(0, 0), -1, 1e-15);
    EXPECT_NEAR(m(1, 1), 1, 1e-15);
    EXPECT_NEAR(m(2, 2), -1, 1e-15);
}

// convert_fuzz: to_euler and to_euler_nearest ("need not be unit, scale-invariant") gave NaN for
// |q| above about 1e154 and lost digits below 1e-154 (the squares of the components).
TEST(FuzzRegressions, EulerOfHugeOrTinyQuaternion) {
    const Quat<double> unit = normalize(Quat<double>::from_xyzw(0.3, -0.5, 0.1, 0.8));
    for (const double scale : {1e-300, 1e-160, 1e160, 1e300}) {
        const Quat<double> q = unit * scale;
        for (const EulerSequence& s :
             {seq::ZYX, seq::zxz, EulerSequence("YX"), EulerSequence("x")}) {
            const EulerResult<double> e = to_euler(q, s);
            for (int i = 0; i < 3; ++i)
                ASSERT_TRUE(std::isfinite(e.angles[i])) << s << " at scale " << scale;
            if (s.size() == 3) {
                EXPECT_SAME_ROTATION(to_quat(e.angles), unit, 4.0);
            }
            // The projection misses by its angle, as at scale 1: both are 50-digit measured.
            const double miss =
                orient::test::error_in_eps(to_quat(e.angles), unit) * epsilon<double>();
            EXPECT_NEAR(e.projection_error, s.size() == 3 ? 0.0 : miss, 1e-7) << s;
            const EulerResult<double> n =
                to_euler_nearest(q, s, EulerAngles<double>(s, 0.1, 0.2, 0.3));
            if (s.size() == 3) {
                EXPECT_SAME_ROTATION(to_quat(n.angles), unit, 4.0);
            }
        }
    }
}

// convert_fuzz: to_rotation_vector of a subnormal quaternion: 2·atan2(|v|, w)/|v| overflowed
// (π/5e-322), NaN came back. (0, 0, ε, 0) is the 180° turn about z: r = (0, 0, π).
TEST(FuzzRegressions, RotationVectorOfSubnormalQuaternion) {
    const RotationVector<double> r = to_rotation_vector(Quat<double>::from_xyzw(0, 0, 4.9e-322, 0));
    EXPECT_EQ(r.v.x, 0);
    EXPECT_EQ(r.v.y, 0);
    EXPECT_NEAR(r.v.z, 3.141592653589793, 4e-16);
}

// convert_fuzz: to_axis_angle of a quaternion with components near the largest double: |v|
// overflowed, the angle came back π. q ∝ (1, 1, 1, w/x): axis (1, 1, 1)/√3, angle
// 2·atan2(√3, w/x), computed here in 50 digits.
TEST(FuzzRegressions, AxisAngleOfHugeQuaternion) {
    const double x = 1.72719536486771513519e+308, w = 1.72719536455580062118e+308;
    const AxisAngle<double> aa = to_axis_angle(Quat<double>::from_xyzw(x, x, x, w));
    const double c = 1 / std::sqrt(3.0);
    EXPECT_NEAR(aa.axis.x, c, 2e-16);
    EXPECT_NEAR(aa.axis.y, c, 2e-16);
    EXPECT_NEAR(aa.axis.z, c, 2e-16);
    using boost::multiprecision::atan2;
    using boost::multiprecision::sqrt;
    const Ref angle = 2 * atan2(sqrt(Ref(3)), Ref(w) / Ref(x));
    EXPECT_NEAR(aa.angle, static_cast<double>(angle), 4e-16);
}

// convert_fuzz: checked::to_quat accepts any finite rotation vector, but one whose length
// overflows (components near the largest double) gave NaN: its half length is finite.
TEST(FuzzRegressions, RotationVectorWhoseLengthOverflows) {
    for (const Vec3<double>& v : {Vec3<double>{-big, 1.37111195383186236751e+308, -0.99999999988},
                                  Vec3<double>{big, big, big}}) {
        const Quat<double> q = checked::to_quat(RotationVector<double>{v});
        EXPECT_TRUE(is_unit(q)) << q;
        EXPECT_GE(q.w, 0);
    }
}

// convert_fuzz: wrap_angle computed a − 2π·floor(a/2π), which in float keeps no digit of the
// remainder beyond about 1e7: to_rotation_vector(AxisAngle) of angle −FLT_MAX had length 2e31.
// The reference is the remainder modulo 2π (as rounded in T) computed in long double by fmodl.
TEST(FuzzRegressions, WrapAngleOfHugeAngles) {
    const float fmax = std::numeric_limits<float>::max();
    for (const float a : {-fmax, fmax, 1e10f, -3e7f, 7.0f}) {
        const float got = wrap_angle(a);
        long double want = std::fmod(static_cast<long double>(a), 2.0L * pi<float>());
        if (want <= -pi<float>()) want += 2.0L * pi<float>();
        if (want > pi<float>()) want -= 2.0L * pi<float>();
        EXPECT_GT(got, -pi<float>()) << a;
        EXPECT_LE(got, pi<float>()) << a;
        EXPECT_NEAR(got, static_cast<float>(want), 8 * epsilon<float>()) << a;
    }
    const RotationVector<float> r =
        to_rotation_vector(AxisAngle<float>{Vec3<float>{1, 0, 0}, -fmax});
    EXPECT_LE(r.angle(), pi<float>());
    for (const double a : {1e300, -1e17, 1e16 + 1}) {
        const double got = wrap_angle(a);
        long double want = std::fmod(static_cast<long double>(a), 2.0L * pi<double>());
        if (want <= -pi<double>()) want += 2.0L * pi<double>();
        if (want > pi<double>()) want -= 2.0L * pi<double>();
        EXPECT_NEAR(got, static_cast<double>(want), 8 * epsilon<double>()) << a;
    }
}

// euler_sequence_fuzz: the message of a refused sequence held the text raw; a NUL ended what()
// there, losing the explanation. Control bytes are now shown as \xNN.
TEST(FuzzRegressions, EulerSequenceMessageWithControlBytes) {
    try {
        (void)EulerSequence(std::string_view("X\0Y\n", 4));
        FAIL() << "accepted";
    } catch (const invalid_input& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("\"X\\x00Y\\x0a\""), std::string::npos) << what;
        EXPECT_NE(what.find("expected one to three of the letters"), std::string::npos) << what;
    }
}

// track_fuzz: key times 5e-324 apart made the spline's rates angle/interval infinite and its
// rotations NaN inside the interval; times ±1.7e308 made the interval itself overflow, and an
// interval of 1.3e308 overflowed the spline's h³. All are refused now, naming the keys
// (intervals in [(min/ε)^(1/3), max^(1/3)/4] = [4.6e-98, 1.4e102]); 1e-90 still works.
TEST(FuzzRegressions, TrackKeyIntervalsTooShortOrTooLong) {
    const std::vector<Quat<double>> keys = {Quat<double>::identity(), rotation_z(1.0)};
    for (const std::vector<double>& times : {std::vector<double>{0, 4.94065645841246544177e-324},
                                             std::vector<double>{-1.7e308, 1.7e308}})
        for (const auto mode : {TrackInterpolation::linear, TrackInterpolation::squad,
                                TrackInterpolation::cubic_spline})
            EXPECT_THROW(RotationTrack<double>(times, keys, mode), invalid_input);
    const std::vector<double> close = {0, 1e-90};
    const RotationTrack<double> track(close, keys, TrackInterpolation::cubic_spline);
    // Halfway in time: by symmetry of two keys the spline is at the half angle, 0.5 rad about z.
    const TrackSample<double> s = track.evaluate(0.5e-90);
    EXPECT_SAME_ROTATION(s.rotation, rotation_z(0.5), 64.0);
    EXPECT_NEAR(s.angular_velocity.z, 1e90, 1e76); // 1 rad in 1e-90 time units
}

// track_fuzz: a cubic-spline track extended (OutOfRange::extend) to t = 1.19e308 returned a NaN
// rotation (its cubic overflows). Refused now, as documented; clamping still holds the end key.
TEST(FuzzRegressions, TrackExtendedUntilItOverflows) {
    const std::vector<double> times = {9.71290934499958780179, 949903.925362101988867,
                                       1127280.31347022484988};
    const std::vector<Quat<double>> keys = {rotation_x(0.3), rotation_y(-1.0), rotation_z(2.0)};
    TrackOptions<double> extend;
    extend.out_of_range = OutOfRange::extend;
    const RotationTrack<double> extended(times, keys, TrackInterpolation::cubic_spline, extend);
    EXPECT_THROW((void)extended.evaluate(1.19399607777996182829e+308), invalid_input);
    EXPECT_THROW((void)extended.rotation_at(-1.19399607777996182829e+308), invalid_input);
    const RotationTrack<double> clamped(times, keys, TrackInterpolation::cubic_spline);
    EXPECT_EQ(clamped.evaluate(1.19399607777996182829e+308).rotation, clamped.keys().back());
}

// track_fuzz: a one-key track (or a step track) holds its key at any time, infinite ones too,
// even with OutOfRange::extend: the documented refusal of infinite times is for tracks that move.
TEST(FuzzRegressions, TrackThatCannotMoveHoldsAtInfiniteTime) {
    const std::vector<double> one_time = {-1.78819464218425528206e+308};
    const std::vector<Quat<double>> one_key = {rotation_y(0.7)};
    TrackOptions<double> extend;
    extend.out_of_range = OutOfRange::extend;
    const RotationTrack<double> single(one_time, one_key, TrackInterpolation::linear, extend);
    EXPECT_SAME_ROTATION(single.evaluate(std::numeric_limits<double>::infinity()).rotation,
                         rotation_y(0.7), 1.0);
    const std::vector<double> times = {0, 1};
    const std::vector<Quat<double>> keys = {rotation_x(0.1), rotation_x(0.2)};
    const RotationTrack<double> step(times, keys, TrackInterpolation::step, extend);
    EXPECT_SAME_ROTATION(step.evaluate(std::numeric_limits<double>::infinity()).rotation,
                         rotation_x(0.2), 1.0);
    const RotationTrack<double> linear(times, keys, TrackInterpolation::linear, extend);
    EXPECT_THROW((void)linear.evaluate(std::numeric_limits<double>::infinity()), invalid_input);
}

// track_fuzz: with the fixed-point solve, five keys at very uneven times made the rates diverge
// to NaN, and the iteration reported "converged" (std::max skips a NaN change): NaN velocities
// came back. Now the divergence is reported and refused (or kept, as reported, with keep);
// Newton's method converges on the same keys to finite rates.
TEST(FuzzRegressions, DivergedSplineIsNotReportedConverged) {
    const std::vector<double> times = {0.585818399902390041234, 0.981436717075456988013,
                                       960785.295162207214162, 1921548.86614025942981,
                                       2882333.17986574955285};
    const Quat<double> a = Quat<double>::from_xyzw(0.5, 0.5, 0.5, 0.5);
    const std::vector<Quat<double>> keys = {
        normalize(Quat<double>::from_xyzw(-0.08, -0.08, 0.99, -0.085)), Quat<double>::identity(), a,
        a, rotation_y(1.5)};
    TrackOptions<double> fixed_point;
    fixed_point.spline.method = SplineSolveMethod::fixed_point;
    EXPECT_THROW(RotationTrack<double>(times, keys, TrackInterpolation::cubic_spline, fixed_point),
                 invalid_input);
    fixed_point.on_nonconvergence = OnNonConvergence::keep;
    const RotationTrack<double> kept(times, keys, TrackInterpolation::cubic_spline, fixed_point);
    EXPECT_FALSE(kept.spline_report().converged);
    const RotationTrack<double> newton(times, keys, TrackInterpolation::cubic_spline);
    ASSERT_TRUE(newton.spline_report().converged);
    for (const double t : times) {
        const TrackSample<double> s = newton.evaluate(t);
        EXPECT_TRUE(is_finite(s.angular_velocity) && is_finite(s.angular_acceleration)) << t;
    }
    EXPECT_EQ(newton.evaluate(times[2]).rotation, newton.keys()[2]);
}

// track_fuzz: a cubic-spline track extended (OutOfRange::extend) 1.3e60 intervals past its last
// key kept a unit rotation but returned NaN angular velocity (its cubic's derivatives overflow).
// Refused now, as documented, like the rotation's own overflow.
TEST(FuzzRegressions, TrackExtendedUntilItsDerivativesOverflow) {
    const std::vector<double> times = {-1, 0, 7.56523426936091312514e-61};
    const double k = 7.6470588235294130186;
    const std::vector<Quat<double>> keys = {
        Quat<double>::from_xyzw(k, k, k, k),
        Quat<double>::from_xyzw(k, k, k, 7.64705882352938104418),
        Quat<double>::from_xyzw(15330211299327.9980469, -832414.215686274459586, -1, -1)};
    TrackOptions<double> options;
    options.out_of_range = OutOfRange::extend;
    options.spline.method = SplineSolveMethod::fixed_point;
    const RotationTrack<double> track(times, keys, TrackInterpolation::cubic_spline, options);
    EXPECT_THROW((void)track.evaluate(0.999999919040185147878), invalid_input);
    // Inside the keys every sample is finite.
    for (const double t : {-1.0, -0.5, 0.0, 3e-61, 7.56523426936091312514e-61}) {
        const TrackSample<double> s = track.evaluate(t);
        EXPECT_TRUE(is_unit(s.rotation) && is_finite(s.angular_velocity) &&
                    is_finite(s.angular_acceleration))
            << t;
    }
}

// track_fuzz (fuzz/corpus/track/regression_squad_subnormal_control_point): log of a quaternion
// near −1 whose vector part is subnormal scaled it by atan2(|v|, w)/|v| ≈ π/|v|, which
// overflows: the log was (±∞, ±∞, NaN). By hand: ln q = (0, π·v/|v|) to within |v|.
TEST(FuzzRegressions, LogNearMinusOneWithSubnormalVectorPart) {
    const double tiny = 5.7440140759441224e-315; // subnormal
    const Quat<double> q = Quat<double>::from_xyzw(tiny, 0, tiny, -1);
    const Quat<double> l = orient::log(q);
    const double pi = orient::pi<double>(), r = 1 / std::sqrt(2.0);
    EXPECT_EQ(l.w, 0.0);
    EXPECT_NEAR(l.x, pi * r, 4e-16);
    EXPECT_EQ(l.y, 0.0);
    EXPECT_NEAR(l.z, pi * r, 4e-16);
}

// track_fuzz: a SQUAD track (time-corrected tangents) through identity, a half turn about z,
// identity, almost the half turn again (w = 6e-183) and a general key, at very uneven times.
// Two control points came out antipodal up to a subnormal component, the log above overflowed
// and the angular velocity and acceleration at every key were NaN (the rotations were right).
// Now: finite at every key, and continuous at the interior keys: the left and right limits
// (evaluate_on_interval at the shared key time) agree.
TEST(FuzzRegressions, SquadTrackThroughHalfTurnsAtUnevenTimes) {
    const std::vector<double> times = {-5.81802414687538149707, -0xa.e00981206a228p-1,
                                       0xe.a90ae04a7d17p+16, 0xe.a90de4e53e18p+17,
                                       0xe.a90e64e53e18p+17};
    const std::vector<Quat<double>> keys = {
        Quat<double>::from_xyzw(-0.0, -0.0, 0, 1), Quat<double>::from_xyzw(0, 0, 0xa.3p-1038, 0),
        Quat<double>::from_xyzw(0, 0, 0, 1),
        Quat<double>::from_xyzw(0xc.4p-1048, 0, 0.25, 0xd.0d0d0d7fffff8p-609),
        Quat<double>::from_xyzw(10, 10, -0xc.bcbcbcbcbcbdp-4, -0xc.bcbcbcbcbcbdp-4)};
    TrackOptions<double> options;
    options.squad_tangents = SquadTangents::time_corrected;
    const RotationTrack<double> track(times, keys, TrackInterpolation::squad, options);
    for (std::size_t k = 0; k < times.size(); ++k) {
        const TrackSample<double> s = track.evaluate(times[k]);
        EXPECT_EQ(s.rotation, track.keys()[k]) << "key " << k;
        EXPECT_TRUE(is_finite(s.angular_velocity)) << "key " << k;
        EXPECT_TRUE(is_finite(s.angular_acceleration)) << "key " << k;
    }
    for (std::size_t k = 1; k + 1 < times.size(); ++k) {
        const Vec3<double> left = track.evaluate_on_interval(k - 1, times[k]).angular_velocity;
        const Vec3<double> right = track.evaluate_on_interval(k, times[k]).angular_velocity;
        const double scale = std::max({1e-300, norm(left), norm(right)});
        EXPECT_LE(norm(left - right), 1e-9 * scale + 1e-14) << "key " << k;
    }
}
