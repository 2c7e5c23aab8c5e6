// tests/batch_convert_test.cpp: orient/batch/convert.hpp, the array conversions between every
// other pair of representations (3×3 and 4×4 matrices, axis-angle, rotation vectors, Euler angles
// of all 24 sequences), against the scalar conversions element by element, compared as rotations
// (within kBound ε; Euler angles near gimbal lock are ill-conditioned, the rotation they make is
// not) and with the same gimbal-lock flags, arrays of structures and structures of arrays (and
// Euler → Euler in place); on random rotations and the hard cases (identity, half turns, tiny
// angles, gimbal lock of Tait–Bryan and proper sequences), lengths across the blocks' edges,
// several threads, float to quad; 4×4 translations ignored; by hand: a quarter turn about z in
// each representation; and bad input.
#include "support/orient_test.hpp"

#include <orient/batch.hpp>

#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace orient;

/// The bound, in ε of T, of the geodesic angle between a batch result and the scalar one: two
/// legs, each within a few ulps of its scalar leg (batch_angles_test, batch_test), and the
/// scalar conversions' own backward error (a few ε) on the way back to a quaternion.
constexpr double kBound = 24.0;

template<class T>
double apart_in_eps(const Quat<T>& a, const Quat<T>& b) {
    return double(angle_between(normalize(a), normalize(b)) / epsilon<T>());
}

/// Unit quaternions: random, then identity, half turns, tiny angles, and gimbal lock of ZYX
/// (pitch ±π/2) and of ZXZ (middle angle 0 and π).
template<class T>
std::vector<Quat<T>> test_quats(std::size_t random_count) {
    orient::test::RandomQuats rq(23);
    std::vector<Quat<T>> q;
    for (std::size_t i = 0; i < random_count; ++i)
        q.push_back(rq.next<T>());
    const T half_pi = pi<T>() / T(2);
    for (const Quat<T>& h :
         {Quat<T>::identity(), Quat<T>::from_xyzw(T(1), T(0), T(0), T(0)),
          Quat<T>::from_xyzw(T(0), T(1), T(0), T(0)), Quat<T>::from_xyzw(T(0), T(0), T(1), T(0)),
          to_quat(AxisAngle<T>{normalized(Vec3<T>{T(1), T(2), T(3)}), T(1e-6)}),
          to_quat(AxisAngle<T>{normalized(Vec3<T>{T(-1), T(1), T(2)}), pi<T>()}),
          to_quat(EulerAngles<T>(seq::ZYX, T(0.3), half_pi, T(-0.2))),
          to_quat(EulerAngles<T>(seq::ZYX, T(1.1), -half_pi, T(0.4))),
          to_quat(EulerAngles<T>(seq::ZXZ, T(0.7), T(0), T(0.5))),
          to_quat(EulerAngles<T>(seq::ZXZ, T(-0.9), pi<T>(), T(0.1)))})
        q.push_back(h);
    return q;
}

/// A 4×4 of the rotation with a translation the conversions must ignore.
template<class T>
Mat4<T> with_translation(const Quat<T>& q) {
    return Mat4<T>::from_linear(to_mat3(q), Vec3<T>{T(5), T(-7), T(11)});
}

template<class T>
Quat<T> quat_of(const Mat3<T>& m) {
    return to_quat(m);
}
template<class T>
Quat<T> quat_of(const Mat4<T>& m) {
    return to_quat(m.linear());
}
template<class T>
Quat<T> quat_of(const AxisAngle<T>& aa) {
    return to_quat(aa);
}
template<class T>
Quat<T> quat_of(const RotationVector<T>& rv) {
    return to_quat(rv);
}

/// Expects out[i] to be the rotation of want[i] within kBound; returns the worst distance in ε.
template<class T, class R>
double expect_rotations(const std::vector<R>& out, const std::vector<R>& want, const char* what) {
    double worst = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
        const double d = apart_in_eps(quat_of(out[i]), quat_of(want[i]));
        worst = std::max(worst, d);
        EXPECT_LE(d, kBound) << what << " element " << i;
    }
    return worst;
}

template<class T>
class BatchConvert : public ::testing::Test {};
TYPED_TEST_SUITE(BatchConvert, orient::test::Scalars);

/// The lengths: across the 256-element blocks' edges (fewer for the Boost types).
template<class T>
std::vector<std::size_t> test_lengths() {
    if constexpr (std::is_floating_point_v<T>)
        return {0, 1, 255, 256, 257, 1003};
    else
        return {0, 1, 257};
}

// Matrices (3×3 and 4×4), axis-angle and rotation vectors to one another and to 4×4, against
// the scalar conversions.
TYPED_TEST(BatchConvert, MatricesAxisAngleAndRotationVectorsMatchTheScalarConversions) {
    using T = TypeParam;
    using std::abs;
    const std::vector<Quat<T>> all = test_quats<T>(std::is_floating_point_v<T> ? 1200 : 250);
    for (const std::size_t n : test_lengths<T>()) {
        std::vector<Mat3<T>> m3(n);
        std::vector<Mat4<T>> m4(n);
        std::vector<AxisAngle<T>> aa(n);
        std::vector<RotationVector<T>> rv(n);
        for (std::size_t i = 0; i < n; ++i) {
            const Quat<T>& q = all[(all.size() - 1 - i) % all.size()]; // hard cases first
            m3[i] = to_mat3(q), m4[i] = with_translation(q), aa[i] = to_axis_angle(q);
            rv[i] = to_rotation_vector(q);
        }
        const auto want_of = [&](const auto& in, auto convert) {
            std::vector<decltype(convert(in[0]))> w;
            for (const auto& x : in)
                w.push_back(convert(x));
            return w;
        };
        const auto mat3 = [](const auto& x) { return to_mat3(x); };
        const auto mat4 = [](const auto& x) { return to_mat4(x); };
        const auto axis = [](const auto& x) { return to_axis_angle(x); };
        const auto rotv = [](const auto& x) { return to_rotation_vector(x); };
        const batch::parallel three(3, 1);
        {
            std::vector<Mat3<T>> o(n), o3(n);
            batch::to_mat3<T>(aa, std::span(o));
            expect_rotations<T>(o, want_of(aa, mat3), "aa → mat3");
            batch::to_mat3<T>(rv, std::span(o3), three);
            expect_rotations<T>(o3, want_of(rv, mat3), "rv → mat3");
            batch::to_mat3<T>(m4, std::span(o));
            for (std::size_t i = 0; i < n; ++i)
                EXPECT_TRUE(o[i] == m3[i]) << "mat4 → mat3 element " << i; // exactly
        }
        {
            std::vector<Mat4<T>> o(n);
            for (const auto& [name, fill] :
                 std::vector<std::pair<const char*, std::function<void()>>>{
                     {"quat → mat4",
                      [&] {
                          std::vector<Quat<T>> q(n);
                          for (std::size_t i = 0; i < n; ++i)
                              q[i] = to_quat(m3[i]);
                          batch::to_mat4<T>(q, std::span(o), three);
                      }},
                     {"aa → mat4", [&] { batch::to_mat4<T>(aa, std::span(o)); }},
                     {"rv → mat4", [&] { batch::to_mat4<T>(rv, std::span(o)); }},
                     {"mat3 → mat4", [&] { batch::to_mat4<T>(m3, std::span(o)); }}}) {
                fill();
                const std::vector<Mat4<T>> want = want_of(m3, mat4);
                expect_rotations<T>(o, want, name);
                for (std::size_t i = 0; i < n; ++i) // zero translation, last row (0, 0, 0, 1)
                    for (int c = 0; c < 4; ++c) {
                        EXPECT_EQ(o[i](3, c), T(c == 3 ? 1 : 0)) << name << " element " << i;
                        if (c < 3) {
                            EXPECT_EQ(o[i](c, 3), T(0)) << name << " element " << i;
                        }
                    }
            }
        }
        {
            std::vector<AxisAngle<T>> o(n);
            batch::to_axis_angle<T>(m3, std::span(o), three);
            expect_rotations<T>(o, want_of(m3, axis), "mat3 → aa");
            batch::to_axis_angle<T>(m4, std::span(o));
            expect_rotations<T>(o, want_of(m3, axis), "mat4 → aa");
            batch::to_axis_angle<T>(rv, std::span(o));
            expect_rotations<T>(o, want_of(rv, axis), "rv → aa");
            for (const AxisAngle<T>& x : o) { // the scalar conventions: unit axis, [0, π]
                EXPECT_LE(abs(norm(x.axis) - T(1)), T(4) * epsilon<T>());
                EXPECT_GE(x.angle, T(0));
                EXPECT_LE(x.angle, pi<T>());
            }
        }
        {
            std::vector<RotationVector<T>> o(n);
            batch::to_rotation_vector<T>(m3, std::span(o));
            expect_rotations<T>(o, want_of(m3, rotv), "mat3 → rv");
            batch::to_rotation_vector<T>(m4, std::span(o), three);
            expect_rotations<T>(o, want_of(m3, rotv), "mat4 → rv");
            batch::to_rotation_vector<T>(aa, std::span(o));
            expect_rotations<T>(o, want_of(aa, rotv), "aa → rv");
            for (const RotationVector<T>& x : o)
                EXPECT_LE(norm(x.v), pi<T>() * (T(1) + T(4) * epsilon<T>()));
        }
        {
            std::vector<Quat<T>> o(n);
            batch::to_quat<T>(m4, std::span(o));
            for (std::size_t i = 0; i < n; ++i)
                EXPECT_LE(apart_in_eps(o[i], to_quat(m3[i])), kBound) << "mat4 → quat " << i;
        }
    }
}

// Euler angles, from and to every representation and from each of the 24 sequences to others,
// against the scalar conversions (as rotations), with the scalar's gimbal-lock flags.
TYPED_TEST(BatchConvert, EulerAnglesMatchTheScalarConversionsInEverySequence) {
    using T = TypeParam;
    // The Boost types (slow, and slower under the sanitizers) take fewer rotations and every
    // fourth sequence.
    constexpr bool builtin = std::is_floating_point_v<T>;
    const std::vector<Quat<T>> qs = test_quats<T>(builtin ? 300 : 12);
    const std::size_t n = qs.size();
    std::vector<Mat3<T>> m3(n);
    std::vector<Mat4<T>> m4(n);
    std::vector<AxisAngle<T>> aa(n);
    std::vector<RotationVector<T>> rv(n);
    for (std::size_t i = 0; i < n; ++i)
        m3[i] = to_mat3(qs[i]), m4[i] = with_translation(qs[i]), aa[i] = to_axis_angle(qs[i]),
        rv[i] = to_rotation_vector(qs[i]);
    const auto& all = seq::all;
    for (std::size_t si = 0; si < all.size(); si += builtin ? 1 : 4) {
        const EulerSequence& s = all[si];
        const EulerSequence& from = all[(si * 7 + 5) % all.size()]; // each sequence as a source
        std::vector<std::array<T, 3>> in(n);
        for (std::size_t i = 0; i < n; ++i)
            in[i] = to_euler(qs[i], from).angles.angles;
        // Against the scalar conversion of the same input (`source(i)`, its quaternion: the
        // scalar pair goes through it too).
        const auto check = [&](const std::vector<std::array<T, 3>>& out,
                               const std::vector<char>& locked, const char* what,
                               const auto& source) {
            for (std::size_t i = 0; i < n; ++i) {
                const Quat<T> q = source(i);
                const EulerResult<T> want = to_euler(q, s);
                EXPECT_LE(apart_in_eps(to_quat(EulerAngles<T>(s, out[i])), q), kBound)
                    << what << " " << s << " element " << i;
                EXPECT_EQ(bool(locked[i]), want.gimbal_lock) << what << " " << s << " " << i;
            }
        };
        const auto of_m3 = [&](std::size_t i) { return quat_of(m3[i]); };
        const auto of_m4 = [&](std::size_t i) { return quat_of(m4[i]); };
        const auto of_aa = [&](std::size_t i) { return quat_of(aa[i]); };
        const auto of_rv = [&](std::size_t i) { return quat_of(rv[i]); };
        const auto of_in = [&](std::size_t i) { return to_quat(EulerAngles<T>(from, in[i])); };
        std::vector<std::array<T, 3>> out(n);
        std::unique_ptr<bool[]> lk(new bool[n]);
        const std::span<bool> locked(lk.get(), n);
        const auto flags = [&] { return std::vector<char>(lk.get(), lk.get() + n); };
        batch::to_euler<T>(m3, s, std::span(out), locked);
        check(out, flags(), "mat3 → euler", of_m3);
        batch::to_euler<T>(m4, s, std::span(out), locked, default_gimbal_lock_tolerance<T>(),
                           batch::parallel(3, 1));
        check(out, flags(), "mat4 → euler", of_m4);
        batch::to_euler<T>(aa, s, std::span(out), locked);
        check(out, flags(), "aa → euler", of_aa);
        batch::to_euler<T>(rv, s, std::span(out), locked);
        check(out, flags(), "rv → euler", of_rv);
        batch::to_euler<T>(in, from, s, std::span(out), locked);
        check(out, flags(), "euler → euler", of_in);
        batch::to_euler<T>(in, from, s, std::span(out)); // without the flags
        check(out, flags(), "euler → euler, no flags", of_in);
        // From Euler angles to the other representations.
        std::vector<Mat3<T>> om3(n);
        std::vector<Mat4<T>> om4(n);
        std::vector<AxisAngle<T>> oaa(n);
        std::vector<RotationVector<T>> orv(n);
        batch::to_mat3<T>(in, from, std::span(om3));
        batch::to_mat4<T>(in, from, std::span(om4), batch::parallel(2, 1));
        batch::to_axis_angle<T>(in, from, std::span(oaa));
        batch::to_rotation_vector<T>(in, from, std::span(orv));
        for (std::size_t i = 0; i < n; ++i) {
            const Quat<T> want = to_quat(EulerAngles<T>(from, in[i]));
            EXPECT_LE(apart_in_eps(quat_of(om3[i]), want), kBound) << from << " → mat3 " << i;
            EXPECT_LE(apart_in_eps(quat_of(om4[i]), want), kBound) << from << " → mat4 " << i;
            EXPECT_LE(apart_in_eps(quat_of(oaa[i]), want), kBound) << from << " → aa " << i;
            EXPECT_LE(apart_in_eps(quat_of(orv[i]), want), kBound) << from << " → rv " << i;
        }
    }
}

// The structure-of-arrays forms (matrix → Euler, Euler → matrix, Euler → Euler) against the
// scalar conversions, and Euler → Euler in place (array of structures and structure of arrays)
// giving the out-of-place values bit for bit.
TYPED_TEST(BatchConvert, StructuresOfArraysAndInPlaceMatchTheScalarConversions) {
    using T = TypeParam;
    const std::vector<Quat<T>> qs = test_quats<T>(std::is_floating_point_v<T> ? 500 : 30);
    const std::size_t n = qs.size();
    std::array<std::vector<T>, 9> mc;
    for (auto& c : mc)
        c.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Mat3<T> m = to_mat3(qs[i]);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                mc[static_cast<std::size_t>(3 * r + c)][i] = m(r, c);
    }
    std::array<std::span<T>, 9> ms;
    for (std::size_t k = 0; k < 9; ++k)
        ms[k] = mc[k];
    const batch::Mat3SoA<T> msoa(ms);
    const auto& all = seq::all;
    for (std::size_t si = 0; si < all.size(); si += std::is_floating_point_v<T> ? 1 : 5) {
        const EulerSequence& s = all[si];
        const EulerSequence& from = all[(si * 5 + 3) % all.size()];
        std::vector<std::array<T, 3>> in(n);
        std::vector<T> a(n), b(n), c(n);
        for (std::size_t i = 0; i < n; ++i) {
            in[i] = to_euler(qs[i], from).angles.angles;
            a[i] = in[i][0], b[i] = in[i][1], c[i] = in[i][2];
        }
        const batch::EulerAnglesSoA<const T> in_soa{std::span<const T>(a), std::span<const T>(b),
                                                    std::span<const T>(c)};
        std::vector<T> o0(n), o1(n), o2(n);
        const batch::EulerAnglesSoA<T> out(o0, o1, o2);
        std::unique_ptr<bool[]> lk(new bool[n]);
        const std::span<bool> locked(lk.get(), n);
        // Matrix → Euler.
        batch::to_euler<T>(batch::Mat3SoA<const T>(msoa), s, out, locked,
                           default_gimbal_lock_tolerance<T>(), batch::parallel(3, 1));
        for (std::size_t i = 0; i < n; ++i) {
            const Quat<T> q = to_quat(msoa[i]);
            EXPECT_LE(apart_in_eps(to_quat(EulerAngles<T>(s, {o0[i], o1[i], o2[i]})), q), kBound)
                << "mat3 soa → euler " << s << " element " << i;
            EXPECT_EQ(locked[i], to_euler(q, s).gimbal_lock) << s << " element " << i;
        }
        // Euler → Euler, out of place and in place (both layouts).
        batch::to_euler<T>(in_soa, from, s, out, locked);
        std::vector<std::array<T, 3>> aos = in, aos_out(n);
        batch::to_euler<T>(in, from, s, std::span(aos_out));
        batch::to_euler<T>(aos, from, s, std::span(aos)); // in place
        std::vector<T> pa = a, pb = b, pc = c;
        const batch::EulerAnglesSoA<T> place(pa, pb, pc);
        batch::to_euler<T>(batch::EulerAnglesSoA<const T>(place), from, s, place); // in place
        for (std::size_t i = 0; i < n; ++i) {
            const Quat<T> q = to_quat(EulerAngles<T>(from, in[i]));
            EXPECT_LE(apart_in_eps(to_quat(EulerAngles<T>(s, {o0[i], o1[i], o2[i]})), q), kBound)
                << "euler soa → euler " << from << " → " << s << " element " << i;
            EXPECT_EQ(locked[i], to_euler(q, s).gimbal_lock) << s << " element " << i;
            EXPECT_TRUE(aos[i] == aos_out[i]) << "in place, aos, element " << i;
            EXPECT_TRUE(pa[i] == o0[i] && pb[i] == o1[i] && pc[i] == o2[i])
                << "in place, soa, element " << i;
        }
        // Euler → matrix.
        std::array<std::vector<T>, 9> rc;
        std::array<std::span<T>, 9> rs;
        for (std::size_t k = 0; k < 9; ++k)
            rc[k].resize(n), rs[k] = rc[k];
        const batch::Mat3SoA<T> mout(rs);
        batch::to_mat3<T>(in_soa, from, mout);
        for (std::size_t i = 0; i < n; ++i)
            EXPECT_LE(apart_in_eps(to_quat(mout[i]), to_quat(EulerAngles<T>(from, in[i]))), kBound)
                << "euler soa → mat3 " << from << " element " << i;
    }
}

// By hand: a quarter turn about z, (0, 0, 1) by π/2, in each representation.
TYPED_TEST(BatchConvert, QuarterTurnAboutZByHand) {
    using T = TypeParam;
    using std::abs;
    const T h = pi<T>() / T(2), tol = T(8) * epsilon<T>();
    const std::vector<AxisAngle<T>> aa{{Vec3<T>{T(0), T(0), T(1)}, h}};
    std::vector<Mat3<T>> m(1);
    batch::to_mat3<T>(aa, std::span(m));
    const T want[3][3] = {{T(0), T(-1), T(0)}, {T(1), T(0), T(0)}, {T(0), T(0), T(1)}};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            EXPECT_LE(abs(m[0](r, c) - want[r][c]), tol) << r << c;
    std::vector<std::array<T, 3>> e(1);
    batch::to_euler<T>(m, seq::ZYX, std::span(e));
    EXPECT_LE(abs(e[0][0] - h), tol);
    EXPECT_LE(abs(e[0][1]), tol);
    EXPECT_LE(abs(e[0][2]), tol);
    std::vector<RotationVector<T>> rv(1);
    batch::to_rotation_vector<T>(e, seq::ZYX, std::span(rv));
    EXPECT_LE(max_abs(rv[0].v - Vec3<T>{T(0), T(0), h}), tol);
    std::vector<std::array<T, 3>> xyz(1);
    batch::to_euler<T>(e, seq::ZYX, seq::xyz, std::span(xyz)); // extrinsic xyz: (0, 0, π/2)
    EXPECT_LE(abs(xyz[0][0]), tol);
    EXPECT_LE(abs(xyz[0][1]), tol);
    EXPECT_LE(abs(xyz[0][2] - h), tol);
}

TEST(BatchConvertArguments, BadSequencesAndLengthsThrowNamingTheCall) {
    const std::vector<Mat3<double>> m(4, Mat3<double>::identity());
    std::vector<std::array<double, 3>> e(4), short_e(3);
    std::vector<AxisAngle<double>> aa(3);
    try {
        batch::to_euler<double>(m, seq::ZYX, std::span(short_e));
        ADD_FAILURE() << "no throw";
    } catch (const invalid_input& err) {
        EXPECT_NE(std::string(err.what()).find("batch::to_euler"), std::string::npos) << err.what();
    }
    EXPECT_THROW(batch::to_axis_angle<double>(m, std::span(aa)), invalid_input);
    const EulerSequence two("ZY");
    EXPECT_THROW(batch::to_euler<double>(m, two, std::span(e)), invalid_input);
    EXPECT_THROW(batch::to_euler<double>(e, two, seq::ZYX, std::span(e)), invalid_input);
    std::vector<Mat3<double>> m_out(4);
    EXPECT_THROW(batch::to_mat3<double>(e, two, std::span(m_out)), invalid_input);
    bool flags[3];
    EXPECT_THROW(batch::to_euler<double>(m, seq::ZYX, std::span(e), std::span(flags, 3)),
                 invalid_input);
}

} // namespace
