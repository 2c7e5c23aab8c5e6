// Tests of orient/presets.hpp: named conventions of tools and the conversions between them.
//
// What is checked, and against what:
// - Frames and changes of basis: every one of the 48 signed permutations, C R Cᵀ on matrices
//   against the quaternion rule (det C · C v, w), exactly; handedness of the named frames; the
//   named frame changes (ENU ↔ NED, Y-up ↔ Z-up, mirroring) against their documented mappings.
// - Published values, in the tools' own terms (tests/data/preset_values.hpp): Unity.Mathematics'
//   TestQuaternion.cs / TestMatrix.cs (six orders), Godot's test_quaternion.h, Blender's
//   bl_pyapi_mathutils.py, scipy's test_rotation.py (through the presets with its semantics),
//   MATLAB's documented examples (eul2quat, quat2eul, eul2rotm, rotm2eul, angle2dcm).
// - Oracles: glm itself (yawPitchRoll, quat(vec3), eulerAngles, column-major storage) and Eigen
//   itself (eulerAngles(2, 1, 0) with its ranges; AngleAxis products stating each tool's
//   documented composition).
// - Physics, from each tool's documentation: the axes each tool calls forward / up / right land
//   on the reference's; a Unity object facing +Z faces ROS +X; positive yaw turns the way each
//   tool's documentation says; Unreal's and aerospace's pitch and roll signs; equivalences
//   between tools derived from those documents (an FRotator is an aerospace triple with the
//   heading offset by 90°, ...).
// - Round trips A → B → A for every pair of presets and every representation, all four scalars.
// - Parsing and validation (unknown names, bad orders, NaN, wrong counts, reflections).
#include "data/preset_values.hpp"
#include "support/orient_test.hpp"

#include <orient/presets.hpp>

#include <Eigen/Geometry>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace orient;
namespace pv = orient::test::preset_values;
using orient::test::Ref;

namespace {

template<class T>
std::array<T, 3> tool_args(const Preset& p, const std::array<double, 3>& a, bool degrees) {
    std::array<T, 3> r{};
    for (std::size_t i = 0; i < 3; ++i) {
        const T v = T(a[i]);
        if (degrees && p.euler.unit == AngleUnit::radians)
            r[i] = deg(v);
        else if (!degrees && p.euler.unit == AngleUnit::degrees)
            r[i] = to_degrees(v);
        else
            r[i] = v;
    }
    return r;
}

template<class T, std::size_t N>
Quat<T> read(const Preset& p, PresetRep rep, const std::array<T, N>& n) {
    return preset_to_quat<T>(p, rep, std::span<const T>(n.data(), n.size()));
}

template<std::size_t N, class T>
std::array<T, N> write(const Preset& p, PresetRep rep, const Quat<T>& q, bool* lock = nullptr) {
    std::array<T, N> out{};
    const PresetWritten w = quat_to_preset<T>(p, rep, q, std::span<T>(out.data(), out.size()));
    EXPECT_EQ(w.count, N);
    if (lock) *lock = w.gimbal_lock;
    return out;
}

/// Geodesic angle (radians, computed in 50 digits) between two quaternions, both normalised.
template<class T, class U>
double rotation_gap(const Quat<T>& a, const Quat<U>& b) {
    const Quat<Ref> ra = normalize(test::quat_cast<Ref>(a)),
                    rb = normalize(test::quat_cast<Ref>(b));
    return static_cast<double>(angle_between(ra, rb));
}

/// The tool's matrix (row, column) from its nine numbers in storage order.
template<class T>
Mat3<T> tool_matrix(const Preset& p, const std::array<T, 9>& n) {
    Mat3<T> m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            m(r, c) = n[static_cast<std::size_t>(
                p.matrix.storage == StorageOrder::row_major ? 3 * r + c : 3 * c + r)];
    return m;
}

template<class T>
double max_gap(const Mat3<T>& m, const std::array<double, 9>& rows) {
    double e = 0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            e = std::fmax(e, std::fabs(static_cast<double>(m(r, c)) - rows[3 * r + c]));
    return e;
}

template<class T>
double slack() {
    return 64 * static_cast<double>(epsilon<T>()) + 4e-16;
}

/// Angle difference modulo 2π (or 360 when degrees), in [0, half turn].
double angle_diff(double a, double b, bool degrees) {
    const double full = degrees ? 360.0 : 2 * pv::pi;
    double d = std::fmod(a - b, full);
    if (d > full / 2) d -= full;
    if (d < -full / 2) d += full;
    return std::fabs(d);
}

/// Every preset name with every order it takes, for the all-pairs round trips.
std::vector<Preset> presets_with_orders() {
    std::vector<Preset> v = presets::all_presets();
    for (const char* o : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}) {
        v.push_back(presets::blender(o));
        v.push_back(presets::threejs(o));
        v.push_back(presets::godot(o));
        v.push_back(presets::unity_mathematics(o));
    }
    for (const char* s : {"ZYZ", "XZX", "YXZ"}) {
        v.push_back(presets::matlab_eul2quat(s));
        v.push_back(presets::matlab_angle2dcm(s));
    }
    return v;
}

constexpr PresetRep all_reps[] = {PresetRep::quaternion, PresetRep::matrix, PresetRep::euler,
                                  PresetRep::axis_angle, PresetRep::rotation_vector};

template<class T>
class Presets : public ::testing::Test {};
TYPED_TEST_SUITE(Presets, orient::test::Scalars);

template<class T>
class PresetsPublished : public ::testing::Test {};
using PublishedScalars = ::testing::Types<float, double, long double>;
TYPED_TEST_SUITE(PresetsPublished, PublishedScalars);

// ---- frames and changes of basis ----------------------------------------------------------------

/// All 48 signed permutations.
std::vector<BasisChange> all_basis_changes() {
    std::vector<BasisChange> v;
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (const auto& p : perms)
        for (int s = 0; s < 8; ++s)
            v.emplace_back(SignedAxis{static_cast<Axis>(p[0]), std::int8_t(s & 1 ? -1 : 1)},
                           SignedAxis{static_cast<Axis>(p[1]), std::int8_t(s & 2 ? -1 : 1)},
                           SignedAxis{static_cast<Axis>(p[2]), std::int8_t(s & 4 ? -1 : 1)});
    return v;
}

TYPED_TEST(Presets, ChangeOfBasisMatchesCRCtOnEverySignedPermutation) {
    using T = TypeParam;
    test::RandomQuats rng(11);
    const auto changes = all_basis_changes();
    ASSERT_EQ(changes.size(), 48u);
    for (int n = 0; n < 8; ++n) {
        const Quat<T> q = rng.next<T>();
        const Mat3<T> r = to_mat3(q);
        for (const BasisChange& c : changes) {
            const Mat3<T> cm = c.template matrix<T>();
            // det C from the matrix, and C R Cᵀ computed as a plain product (exact: entries of C
            // are 0 and ±1), against the permutation of entries.
            EXPECT_EQ(determinant(cm), T(c.determinant()));
            const Mat3<T> crct = cm * r * transpose(cm);
            EXPECT_EQ(change_basis(c, r), crct);
            // A proper rotation either way, and the quaternion rule (det C · C v, w) gives the
            // same rotation, to the rounding of to_mat3 only.
            EXPECT_GT(determinant(crct), T(0));
            EXPECT_SAME_ROTATION(change_basis(c, q), to_quat(crct), 8);
            // Inverse and composition.
            EXPECT_EQ(change_basis(c.inverse(), change_basis(c, r)), r);
            EXPECT_EQ((c.inverse() * c), BasisChange::identity());
            EXPECT_EQ((c * c).template matrix<T>(), cm * cm);
        }
    }
}

TEST(PresetFrames, HandednessOfTheNamedFrames) {
    EXPECT_TRUE(frames::flu.is_right_handed());
    EXPECT_TRUE(frames::enu.is_right_handed());
    EXPECT_TRUE(frames::ned.is_right_handed());
    EXPECT_TRUE(frames::frd.is_right_handed());
    EXPECT_TRUE(frames::y_up_rh.is_right_handed());
    EXPECT_TRUE(frames::z_up_rh.is_right_handed());
    EXPECT_FALSE(frames::y_up_lh.is_right_handed()); // Unity, DirectX
    EXPECT_FALSE(frames::z_up_lh.is_right_handed()); // Unreal
    // Unity's manual: "the direction of rotation from the positive x-axis to the positive y-axis
    // is counterclockwise when looking along the positive z-axis", i.e. x × y = −z read in a
    // right-handed reference: the Unity axes right, up, forward have (right × up) · forward < 0.
    const Vec3<double> r = frames::y_up_lh.to_reference.apply(Vec3<double>::unit_x());
    const Vec3<double> u = frames::y_up_lh.to_reference.apply(Vec3<double>::unit_y());
    const Vec3<double> f = frames::y_up_lh.to_reference.apply(Vec3<double>::unit_z());
    EXPECT_LT(dot(cross(r, u), f), 0.0);
}

TEST(PresetFrames, NamedFrameChanges) {
    const Vec3<double> v{1, 2, 3};
    // ENU (e, n, u) → NED (n, e, −u), and back (REP 103 "_ned" frames).
    EXPECT_EQ(enu_to_ned().apply(v), (Vec3<double>{2, 1, -3}));
    EXPECT_EQ(ned_to_enu().apply(enu_to_ned().apply(v)), v);
    EXPECT_TRUE(enu_to_ned().is_proper());
    // Y-up (x right, y up, z back) → Z-up (x right, y forward, z up): (x, y, z) ↦ (x, −z, y),
    // the inverse of Blender's glTF exporter's (x, y, z) ↦ (x, z, −y).
    EXPECT_EQ(y_up_to_z_up().apply(v), (Vec3<double>{1, -3, 2}));
    EXPECT_EQ(z_up_to_y_up().apply(v), (Vec3<double>{1, 3, -2}));
    // Mirroring Z takes Unity / DirectX axes to OpenGL / Godot ones; on a quaternion it negates
    // x and y.
    EXPECT_EQ(frame_change(frames::y_up_lh, frames::y_up_rh), mirror_axis(Axis::Z));
    EXPECT_FALSE(mirror_axis(Axis::Z).is_proper());
    const Quat<double> q = Quat<double>::from_xyzw(0.1, 0.2, 0.3, std::sqrt(1 - 0.14));
    const Quat<double> m = change_basis(mirror_axis(Axis::Z), q);
    EXPECT_EQ(m.x, -0.1);
    EXPECT_EQ(m.y, -0.2);
    EXPECT_EQ(m.z, 0.3);
    EXPECT_EQ(m.w, q.w);
    // Unreal ↔ ROS flips Y (x forward, y right, z up vs x forward, y left, z up).
    EXPECT_EQ(frame_change(frames::z_up_lh, frames::flu), mirror_axis(Axis::Y));
    // A mirrored turn turns the other way: 30° about Unity's up is −30° about the reference up.
    const Quat<double> unity_yaw = to_quat(AxisAngle<double>{{0, 1, 0}, deg(30.0)});
    EXPECT_SAME_ROTATION(change_basis(frames::y_up_lh.to_reference, unity_yaw),
                         to_quat(AxisAngle<double>{{0, 0, 1}, deg(-30.0)}), 2);
}

// ---- parsing ------------------------------------------------------------------------------------

TEST(PresetParse, EveryNameAndOrder) {
    for (const Preset& p : presets::all_presets()) {
        const Preset q = presets::parse_preset(p.name);
        EXPECT_EQ(q.name, p.name);
        EXPECT_EQ(q.euler.sequence, p.euler.sequence) << p.name;
    }
    EXPECT_EQ(presets::parse_preset("UNITY").name, "unity");
    EXPECT_EQ(presets::parse_preset("ros-setEuler").euler.sequence, seq::YXZ);
    EXPECT_EQ(presets::parse_preset("ROS-SETEULER").name, "ros-setEuler");
    // Blender letters: order of application (extrinsic); three.js and Godot: product order
    // (intrinsic); Godot's default is YXZ.
    EXPECT_EQ(presets::parse_preset("blender:ZXY").euler.sequence, seq::zxy);
    EXPECT_EQ(presets::parse_preset("blender:zxy").euler.sequence, seq::zxy);
    EXPECT_EQ(presets::parse_preset("blender").euler.sequence, seq::xyz);
    EXPECT_EQ(presets::parse_preset("threejs:ZXY").euler.sequence, seq::ZXY);
    EXPECT_EQ(presets::parse_preset("threejs").euler.sequence, seq::XYZ);
    EXPECT_EQ(presets::parse_preset("godot").euler.sequence, seq::YXZ);
    EXPECT_EQ(presets::parse_preset("godot:XYZ").euler.sequence, seq::XYZ);
    EXPECT_EQ(presets::parse_preset("godot:YXZ").name, "godot");
    EXPECT_EQ(presets::parse_preset("unity-mathematics:XYZ").euler.sequence, seq::xyz);
    EXPECT_EQ(presets::parse_preset("matlab-eul2quat:ZYZ").euler.sequence, seq::ZYZ);
    EXPECT_EQ(presets::parse_preset("matlab-angle2dcm:YXZ").euler.sequence, seq::YXZ);
    EXPECT_TRUE(presets::parse_preset("matlab-angle2dcm").matrix.passive);
}

TEST(PresetParse, BadNamesThrowListingTheValidOnes) {
    try {
        (void)presets::parse_preset("maya");
        FAIL() << "no throw";
    } catch (const invalid_input& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("\"maya\""), std::string::npos) << m;
        for (const std::string& n : presets::preset_names())
            EXPECT_NE(m.find(n), std::string::npos) << n << " not listed in: " << m;
    }
    EXPECT_THROW((void)presets::parse_preset(""), invalid_input);
    EXPECT_THROW((void)presets::parse_preset("blender:XYX"), invalid_input); // not Blender's
    EXPECT_THROW((void)presets::parse_preset("threejs:XY"), invalid_input);
    EXPECT_THROW((void)presets::parse_preset("godot:"), invalid_input);
    EXPECT_THROW((void)presets::parse_preset("unity:XYZ"), invalid_input); // takes no order
    EXPECT_THROW((void)presets::parse_preset("matlab-eul2quat:ZZY"), invalid_input);
    try {
        (void)presets::parse_preset("blender:QRS");
        FAIL() << "no throw";
    } catch (const invalid_input& e) {
        EXPECT_NE(std::string(e.what()).find("QRS"), std::string::npos);
    }
}

// ---- published values ---------------------------------------------------------------------------

template<class T, std::size_t N>
void check_euler_quat(const pv::EulerQuatRow (&rows)[N]) {
    for (const auto& row : rows) {
        const Preset p = presets::parse_preset(row.preset);
        const Quat<T> ref = read(p, PresetRep::euler, tool_args<T>(p, row.args, row.degrees));
        const std::array<T, 4> q = write<4>(p, PresetRep::quaternion, ref);
        const Quat<T> got = quat_from_tool(p.quat_order, q);
        const Quat<double> want =
            quat_from_tool(p.quat_order, std::array<double, 4>{row.quat[0], row.quat[1],
                                                               row.quat[2], row.quat[3]});
        EXPECT_LE(rotation_gap(got, want), row.tolerance + slack<T>())
            << row.source << "\n"
            << row.preset << " gives " << got;
    }
}

template<class T, std::size_t N>
void check_euler_matrix(const pv::EulerMatrixRow (&rows)[N]) {
    for (const auto& row : rows) {
        const Preset p = presets::parse_preset(row.preset);
        const Quat<T> ref = read(p, PresetRep::euler, tool_args<T>(p, row.args, row.degrees));
        const Mat3<T> m = tool_matrix(p, write<9>(p, PresetRep::matrix, ref));
        EXPECT_LE(max_gap(m, row.rows), row.tolerance + slack<T>()) << row.source << "\n"
                                                                    << row.preset << " gives\n"
                                                                    << m;
    }
}

TYPED_TEST(PresetsPublished, UnityMathematicsAllSixOrders) {
    check_euler_quat<TypeParam>(pv::unity_mathematics_quat);
    check_euler_matrix<TypeParam>(pv::unity_mathematics_matrix);
}

TYPED_TEST(PresetsPublished, GodotQuaternionFromEuler) {
    check_euler_quat<TypeParam>(pv::godot_quat);
}

TYPED_TEST(PresetsPublished, BlenderLocRotScale) {
    check_euler_matrix<TypeParam>(pv::blender_matrix);
}

TYPED_TEST(PresetsPublished, ScipyThroughPresetsWithItsSemantics) {
    check_euler_matrix<TypeParam>(pv::scipy_matrix);
}

TYPED_TEST(PresetsPublished, MatlabDocumentedExamples) {
    using T = TypeParam;
    check_euler_quat<T>(pv::matlab_quat);
    check_euler_matrix<T>(pv::matlab_matrix);
    for (const auto& row : pv::matlab_quat_euler) {
        const Preset p = presets::parse_preset(row.preset);
        const std::array<T, 4> q{T(row.quat[0]), T(row.quat[1]), T(row.quat[2]), T(row.quat[3])};
        const Quat<T> ref =
            preset_to_quat<T>(p, PresetRep::quaternion, std::span<const T>(q), {true, T(1e-6)});
        const std::array<T, 3> e = write<3>(p, PresetRep::euler, ref);
        for (std::size_t i = 0; i < 3; ++i)
            EXPECT_LE(angle_diff(static_cast<double>(e[i]), row.args[i], false), row.tolerance)
                << row.source << " angle " << i;
    }
    for (const auto& row : pv::matlab_matrix_euler) {
        const Preset p = presets::parse_preset(row.preset);
        std::array<T, 9> m{};
        for (std::size_t i = 0; i < 9; ++i)
            m[i] = T(row.rows[i]);
        const std::array<T, 3> e = write<3>(p, PresetRep::euler, read(p, PresetRep::matrix, m));
        for (std::size_t i = 0; i < 3; ++i)
            EXPECT_LE(angle_diff(static_cast<double>(e[i]), row.args[i], false), row.tolerance)
                << row.source << " angle " << i;
    }
}

// MATLAB's own statement that angle2dcm is eul2rotm transposed for the same sequence and angles
// (the passive matrix of the same attitude): rotm = dcm'.
TEST(PresetsOracle, MatlabAngle2dcmIsTheTransposeOfEul2rotm) {
    const Preset dcm = presets::matlab_angle2dcm(), rotm = presets::matlab_eul2quat();
    const std::array<double, 3> a{0.7, -0.4, 1.1};
    const Mat3<double> d =
        tool_matrix(dcm, write<9>(dcm, PresetRep::matrix, read(dcm, PresetRep::euler, a)));
    const Mat3<double> r =
        tool_matrix(rotm, write<9>(rotm, PresetRep::matrix, read(rotm, PresetRep::euler, a)));
    EXPECT_LE(frobenius_norm(d - transpose(r)), 1e-15);
}

// ---- oracles: glm and Eigen themselves
// ------------------------------------------------------------

TEST(PresetsOracle, GlmYawPitchRollQuatVec3AndEulerAngles) {
    const Preset ypr = presets::glm_ypr(), eul = presets::glm_euler();
    test::RandomQuats rng(5);
    for (int n = 0; n < 200; ++n) {
        const double a = rng.uniform(-3, 3), b = rng.uniform(-1.5, 1.5), c = rng.uniform(-3, 3);
        // yawPitchRoll(yaw, pitch, roll), stored column-major as glm stores it: m[col][row].
        const glm::dmat4 g = glm::yawPitchRoll(a, b, c);
        const std::array<double, 9> m = write<9>(
            ypr, PresetRep::matrix, read(ypr, PresetRep::euler, std::array<double, 3>{a, b, c}));
        for (int col = 0; col < 3; ++col)
            for (int row = 0; row < 3; ++row)
                EXPECT_NEAR(m[static_cast<std::size_t>(3 * col + row)], g[col][row], 1e-15);
        // glm::quat(vec3(x, y, z)) = (w, x, y, z) by its constructor order.
        const glm::dquat gq(glm::dvec3(a, b, c));
        const std::array<double, 4> q =
            write<4>(eul, PresetRep::quaternion,
                     read(eul, PresetRep::euler, std::array<double, 3>{a, b, c}));
        const double s = (q[0] * gq.w < 0) ? -1 : 1;
        EXPECT_NEAR(q[0], s * gq.w, 1e-15);
        EXPECT_NEAR(q[1], s * gq.x, 1e-15);
        EXPECT_NEAR(q[2], s * gq.y, 1e-15);
        EXPECT_NEAR(q[3], s * gq.z, 1e-15);
        // glm::eulerAngles(q) away from its gimbal lock (|y| near π/2), where glm is accurate.
        const glm::dvec3 ge = glm::eulerAngles(gq);
        if (std::fabs(ge.y) < 1.4) {
            const std::array<double, 3> e =
                write<3>(eul, PresetRep::euler, read(eul, PresetRep::quaternion, q));
            EXPECT_NEAR(angle_diff(e[0], ge.x, false), 0, 1e-12);
            EXPECT_NEAR(angle_diff(e[1], ge.y, false), 0, 1e-12);
            EXPECT_NEAR(angle_diff(e[2], ge.z, false), 0, 1e-12);
        }
    }
}

TEST(PresetsOracle, EigenEulerAngles210WithItsRanges) {
    const Preset p = presets::eigen();
    test::RandomQuats rng(7);
    for (int n = 0; n < 500; ++n) {
        const Quat<double> q = rng.next<double>();
        // Eigen's constructor is Quaternion(w, x, y, z), the preset's order.
        const Eigen::Quaterniond eq(q.w, q.x, q.y, q.z);
        const Eigen::Vector3d ea = eq.toRotationMatrix().eulerAngles(2, 1, 0);
        const std::array<double, 4> qn{q.w, q.x, q.y, q.z};
        const std::array<double, 3> e =
            write<3>(p, PresetRep::euler, read(p, PresetRep::quaternion, qn));
        EXPECT_GE(e[0], 0.0);
        EXPECT_LE(e[0], pv::pi);
        // Away from gimbal lock and from the first angle's ends (0, π), where the alias choice is
        // a coin toss in rounding, the triples agree.
        if (std::fabs(std::cos(ea[1])) > 1e-3 && ea[0] > 1e-9 && ea[0] < pv::pi - 1e-9) {
            for (int i = 0; i < 3; ++i) {
                EXPECT_NEAR(angle_diff(e[static_cast<std::size_t>(i)], ea[i], false), 0, 1e-11)
                    << "angle " << i << " of " << q;
            }
        }
        // And the triple is Eigen's documented product Z(ea0)·Y(ea1)·X(ea2).
        const Eigen::Matrix3d r = (Eigen::AngleAxisd(e[0], Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(e[1], Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(e[2], Eigen::Vector3d::UnitX()))
                                      .toRotationMatrix();
        EXPECT_LE((r - eq.toRotationMatrix()).norm(), 1e-14);
    }
}

/// Each tool's documented Euler composition stated with Eigen, in the tool's own coordinates,
/// against the preset's reading of its arguments.
TEST(PresetsOracle, EachToolsDocumentedCompositionInItsCoordinates) {
    using Eigen::AngleAxisd;
    using Eigen::Vector3d;
    const auto X = [](double a) { return AngleAxisd(a, Vector3d::UnitX()); };
    const auto Y = [](double a) { return AngleAxisd(a, Vector3d::UnitY()); };
    const auto Z = [](double a) { return AngleAxisd(a, Vector3d::UnitZ()); };
    const double a = 0.3, b = -0.7, c = 1.1; // the tool's three arguments, in its order
    const double d = 180 / pv::pi;           // degrees per radian for degree tools
    struct Case {
        Preset preset;
        std::array<double, 3> args;
        Eigen::Quaterniond want;
        const char* statement;
    };
    const Case cases[] = {
        {presets::unity(),
         {a * d, b * d, c * d},
         Eigen::Quaterniond(Y(b) * X(a) * Z(c)),
         "Quaternion.Euler(x, y, z): z, then x, then y about fixed axes"},
        {presets::unreal(),
         {a * d, b * d, c * d},
         Eigen::Quaterniond(Z(b) * Y(-a) * X(-c)),
         "FRotator(P, Y, R): yaw, pitch, roll intrinsic; pitch and roll right-handed"},
        {presets::ros(),
         {a, b, c},
         Eigen::Quaterniond(Z(c) * Y(b) * X(a)),
         "setRPY(r, p, y): fixed axes X, Y, Z"},
        {presets::ros_set_euler(),
         {a, b, c},
         Eigen::Quaterniond(Y(a) * X(b) * Z(c)),
         "setEuler(yaw, pitch, roll): yaw about Y, pitch about X, roll about Z"},
        {presets::aerospace(),
         {a, b, c},
         Eigen::Quaterniond(Z(a) * Y(b) * X(c)),
         "3-2-1: yaw about z, pitch about new y, roll about new x"},
        {presets::blender("XYZ"),
         {a, b, c},
         Eigen::Quaterniond(Z(c) * Y(b) * X(a)),
         "rotation_mode XYZ: X first, about fixed axes"},
        {presets::blender("ZYX"),
         {a, b, c},
         Eigen::Quaterniond(X(a) * Y(b) * Z(c)),
         "rotation_mode ZYX: Z first, about fixed axes"},
        {presets::threejs("XYZ"),
         {a, b, c},
         Eigen::Quaterniond(X(a) * Y(b) * Z(c)),
         "Euler XYZ: local X, then local Y, then local Z"},
        {presets::threejs("ZXY"),
         {a, b, c},
         Eigen::Quaterniond(Z(c) * X(a) * Y(b)),
         "Euler ZXY: product Z·X·Y"},
        {presets::godot(),
         {a, b, c},
         Eigen::Quaterniond(Y(b) * X(a) * Z(c)),
         "EULER_ORDER_YXZ: ymat * xmat * zmat"},
        {presets::godot("ZYX"),
         {a, b, c},
         Eigen::Quaterniond(Z(c) * Y(b) * X(a)),
         "EULER_ORDER_ZYX: zmat * ymat * xmat"},
        {presets::glm_ypr(),
         {a, b, c},
         Eigen::Quaterniond(Y(a) * X(b) * Z(c)),
         "yawPitchRoll(yaw, pitch, roll)"},
        {presets::glm_euler(),
         {a, b, c},
         Eigen::Quaterniond(Z(c) * Y(b) * X(a)),
         "quat(vec3(x, y, z))"},
        {presets::directx(),
         {a, b, c},
         Eigen::Quaterniond(Y(b) * X(a) * Z(c)),
         "RollPitchYaw(P, Y, R): roll, then pitch, then yaw, global frame"},
        {presets::eigen(),
         {a, b, c},
         Eigen::Quaterniond(Z(a) * Y(b) * X(c)),
         "eulerAngles(2, 1, 0)"},
        {presets::matlab_eul2quat("ZYZ"),
         {a, b, c},
         Eigen::Quaterniond(Z(a) * Y(b) * Z(c)),
         "eul2quat(eul, 'ZYZ'): intrinsic"},
        {presets::unity_mathematics("XYZ"),
         {a, b, c},
         Eigen::Quaterniond(Z(c) * Y(b) * X(a)),
         "EulerXYZ: x, then y, then z"},
    };
    for (const Case& k : cases) {
        const Quat<double> got = to_quat(euler_from_tool(k.preset.euler, k.args));
        const Quat<double> want =
            Quat<double>::from_wxyz(k.want.w(), k.want.x(), k.want.y(), k.want.z());
        EXPECT_LE(rotation_gap(got, want), 1e-15) << k.preset.name << ": " << k.statement;
    }
}

// ---- physics from the documentation
// ---------------------------------------------------------------

/// The body axes each tool calls forward, up and right, in its own coordinates, with the source.
struct NamedAxes {
    const char* preset;
    Vec3<double> forward, up, right;
    const char* source;
};

const NamedAxes named_axes[] = {
    {"unity", {0, 0, 1}, {0, 1, 0}, {1, 0, 0}, "Unity manual: +X right, +Y up, +Z forward"},
    {"unreal", {1, 0, 0}, {0, 0, 1}, {0, 1, 0}, "Unreal: X forward, Y right, Z up"},
    {"ros", {1, 0, 0}, {0, 0, 1}, {0, -1, 0}, "REP 103: x forward, y left, z up"},
    {"aerospace", {1, 0, 0}, {0, 0, -1}, {0, 1, 0}, "FRD body: x forward, y right, z down"},
    {"blender", {0, 1, 0}, {0, 0, 1}, {1, 0, 0}, "Blender: Z up, front view looks along +Y"},
    {"threejs", {0, 0, -1}, {0, 1, 0}, {1, 0, 0}, "three.js cameras look down -Z, Y up"},
    {"godot", {0, 0, -1}, {0, 1, 0}, {1, 0, 0}, "Godot Vector3.FORWARD (0,0,-1), UP, RIGHT"},
    {"glm-ypr", {0, 0, -1}, {0, 1, 0}, {1, 0, 0}, "OpenGL / glm::lookAtRH: -Z forward"},
    {"directx", {0, 0, 1}, {0, 1, 0}, {1, 0, 0}, "DirectX LH: +Z forward (XMMatrixLookAtLH)"},
    {"eigen", {1, 0, 0}, {0, 0, 1}, {0, -1, 0}, "reference axes"},
    {"matlab-angle2dcm", {1, 0, 0}, {0, 0, -1}, {0, 1, 0}, "Aerospace Toolbox body FRD"},
};

TEST(PresetsPhysics, NamedAxesLandOnTheReferences) {
    for (const NamedAxes& n : named_axes) {
        const Preset p = presets::parse_preset(n.preset);
        const BasisChange& b = p.body.to_reference;
        EXPECT_EQ(b.apply(n.forward), direction::forward.vector<double>()) << n.source;
        EXPECT_EQ(b.apply(n.up), direction::up.vector<double>()) << n.source;
        EXPECT_EQ(b.apply(n.right), direction::right.vector<double>()) << n.source;
    }
    // Aerospace world: NED's x is north, y east, z down (ENU's y, x, −z).
    const BasisChange w = presets::aerospace().world.to_reference;
    EXPECT_EQ(w.apply(Vec3<double>{1, 0, 0}), direction::north.vector<double>());
    EXPECT_EQ(w.apply(Vec3<double>{0, 1, 0}), direction::east.vector<double>());
    EXPECT_EQ(w.apply(Vec3<double>{0, 0, 1}), direction::down.vector<double>());
}

TEST(PresetsPhysics, AUnityObjectFacingPlusZFacesRosPlusX) {
    const Preset unity = presets::unity(), ros = presets::ros();
    // The identity attitude: Unity's forward (+Z) is ROS's forward (+X).
    const Quat<double> id = convert_between(unity, Quat<double>::identity(), ros);
    EXPECT_SAME_ROTATION(id, Quat<double>::identity(), 0);
    EXPECT_EQ(frame_change(frames::y_up_lh, frames::flu).apply(Vec3<double>{0, 0, 1}),
              (Vec3<double>{1, 0, 0}));
    // Turned to face Unity +X (yaw 90°, to the right): ROS −Y (to the right).
    const std::array<double, 3> turn{0, 90, 0};
    const Quat<double> q = read(unity, PresetRep::euler, turn);
    EXPECT_LE(norm(rotate(q, Vec3<double>{1, 0, 0}) - Vec3<double>{0, -1, 0}), 1e-15);
}

/// For every pair of presets, the world direction of A's body forward / up / right under an
/// attitude equals B's after conversion: the same physical attitude.
TEST(PresetsPhysics, EveryPairKeepsForwardUpRightInTheWorld) {
    test::RandomQuats rng(3);
    for (const NamedAxes& na : named_axes)
        for (const NamedAxes& nb : named_axes) {
            const Preset a = presets::parse_preset(na.preset), b = presets::parse_preset(nb.preset);
            for (int n = 0; n < 4; ++n) {
                const Quat<double> qa = rng.next<double>(); // tool a's coordinates
                const Quat<double> qb = convert_between(a, qa, b);
                const auto world_a = [&](const Vec3<double>& v) {
                    return a.world.to_reference.apply(rotate(qa, v));
                };
                const auto world_b = [&](const Vec3<double>& v) {
                    return b.world.to_reference.apply(rotate(qb, v));
                };
                // rotate() rounds to a few ε; the aerospace presets add one quaternion product.
                const double tol = 16 * epsilon<double>();
                EXPECT_LE(norm(world_a(na.forward) - world_b(nb.forward)), tol)
                    << na.preset << " -> " << nb.preset;
                EXPECT_LE(norm(world_a(na.up) - world_b(nb.up)), tol);
                EXPECT_LE(norm(world_a(na.right) - world_b(nb.right)), tol);
            }
        }
}

/// Positive yaw: which way the forward axis turns, per each tool's documentation.
TEST(PresetsPhysics, PositiveYawTurnsTheDocumentedWay) {
    struct Yaw {
        const char* preset;
        std::array<double, 3> args; // +90° of yaw, in the tool's argument order and unit
        int turns; // +1: toward the body's right (clockwise from above), −1: left
        const char* source;
    };
    const double q = pv::pi / 2;
    const Yaw cases[] = {
        {"unity", {0, 90, 0}, +1, "left-handed, Y up: clockwise seen from above"},
        {"unreal", {0, 90, 0}, +1, "TRotator: yaw clockwise viewed from above; +Right"},
        {"ros", {0, 0, q}, -1, "REP 103: yaw increases counter-clockwise"},
        {"aerospace", {q, 0, 0}, +1, "NED: positive yaw is nose right (compass heading)"},
        {"blender", {0, 0, q}, -1, "right-handed, Z up: counter-clockwise about Z"},
        {"threejs", {0, q, 0}, -1, "right-handed, Y up"},
        {"godot", {0, q, 0}, -1, "right-handed, Y up"},
        {"glm-ypr", {q, 0, 0}, -1, "right-handed, Y up"},
        {"glm-euler", {0, q, 0}, -1, "right-handed, Y up"},
        {"directx", {0, q, 0}, +1, "clockwise looking along the axis toward the origin (LH)"},
        {"eigen", {q, 0, 0}, -1, "right-handed, Z up (reference)"},
        {"matlab-eul2quat", {q, 0, 0}, -1, "right-handed, Z up (reference)"},
        {"matlab-angle2dcm", {q, 0, 0}, +1, "NED: positive yaw is nose right"},
    };
    for (const Yaw& y : cases) {
        const Preset p = presets::parse_preset(y.preset);
        const Quat<double> ref = read(p, PresetRep::euler, y.args);
        const Quat<double> id = read(p, PresetRep::euler, std::array<double, 3>{0, 0, 0});
        const Vec3<double> fwd = rotate(ref, direction::forward.vector<double>());
        const Vec3<double> right0 = rotate(id, direction::right.vector<double>());
        EXPECT_LE(norm(fwd - double(y.turns) * right0), 1e-15) << y.preset << ": " << y.source;
    }
}

TEST(PresetsPhysics, PitchAndRollSignsOfUnrealAndAerospace) {
    for (const char* name : {"unreal", "aerospace", "matlab-angle2dcm"}) {
        const Preset p = presets::parse_preset(name);
        const bool unreal = std::string(name) == "unreal";
        const double t = unreal ? 30 : pv::pi / 6;
        // Unreal (Pitch, Yaw, Roll); aerospace (yaw, pitch, roll).
        const std::array<double, 3> pitch =
            unreal ? std::array<double, 3>{t, 0, 0} : std::array<double, 3>{0, t, 0};
        const std::array<double, 3> roll{0, 0, t};
        const Quat<double> id = read(p, PresetRep::euler, std::array<double, 3>{0, 0, 0});
        const Vec3<double> up0 = rotate(id, direction::up.vector<double>());
        // Positive pitch: nose up ("0=Straight Ahead, +Up"; aerospace θ > 0 climbs).
        const Vec3<double> fwd =
            rotate(read(p, PresetRep::euler, pitch), direction::forward.vector<double>());
        EXPECT_NEAR(dot(fwd, up0), 0.5, 1e-15) << name;
        // Positive roll: right wing down (Unreal "+Clockwise" viewed along +X; aerospace φ > 0).
        const Vec3<double> rgt =
            rotate(read(p, PresetRep::euler, roll), direction::right.vector<double>());
        EXPECT_NEAR(dot(rgt, up0), -0.5, 1e-15) << name;
    }
}

TEST(PresetsPhysics, TheTf2SetEulerTrap) {
    const Preset rpy = presets::ros(), ypr = presets::ros_set_euler();
    const double r = 0.2, p = 0.5, y = 1.3;
    // setEuler(yaw, pitch, roll) is not setRPY(roll, pitch, yaw).
    const Quat<double> a = read(rpy, PresetRep::euler, std::array<double, 3>{r, p, y});
    const Quat<double> b = read(ypr, PresetRep::euler, std::array<double, 3>{y, p, r});
    EXPECT_GT(angle_between(a, b), 0.5);
    // setEuler's "yaw" turns about ROS's y (left) axis: a yaw of +90° points the nose down.
    const Quat<double> c = read(ypr, PresetRep::euler, std::array<double, 3>{pv::pi / 2, 0, 0});
    EXPECT_LE(norm(rotate(c, Vec3<double>{1, 0, 0}) - Vec3<double>{0, 0, -1}), 1e-15);
}

/// Equivalences between tools that follow from their documents.
TEST(PresetsPhysics, CrossToolEquivalences) {
    const Preset unreal = presets::unreal(), aero = presets::aerospace(), ros = presets::ros(),
                 unity = presets::unity(), dx = presets::directx(), godot = presets::godot(),
                 glm = presets::glm_ypr(), three = presets::threejs("YXZ"),
                 eigen = presets::eigen(), mat = presets::matlab_eul2quat();
    test::RandomQuats rng(9);
    const double r = 180 / pv::pi;
    for (int n = 0; n < 50; ++n) {
        const double a = rng.uniform(-3, 3), b = rng.uniform(-1.5, 1.5), c = rng.uniform(-3, 3);
        const auto q = [](const Preset& p, std::array<double, 3> e) {
            return read(p, PresetRep::euler, e);
        };
        // FRotator(P, Y, R) (degrees, forward = east) is aerospace (Y + 90°, P, R): same turn
        // senses, heading measured from north instead of east.
        EXPECT_LE(angle_between(q(unreal, {b * r, a * r, c * r}), q(aero, {a + pv::pi / 2, b, c})),
                  1e-14);
        // setRPY(φ, θ, ψ) is aerospace (90° − ψ, −θ, φ): yaw counter-clockwise from east, pitch
        // positive nose down (about the left axis) — MAVROS's ENU/NED relation.
        EXPECT_LE(angle_between(q(ros, {c, b, a}), q(aero, {pv::pi / 2 - a, -b, c})), 1e-14);
        // Unity Euler(x, y, z): yaw y to the right, x nose down, z rolls left: aerospace
        // (y + 90°, −x, −z).
        EXPECT_LE(angle_between(q(unity, {b * r, a * r, c * r}), q(aero, {a + pv::pi / 2, -b, -c})),
                  1e-14);
        // DirectX RollPitchYaw(P, Y, R) is Unity's Quaternion.Euler(P, Y, R) in radians.
        EXPECT_LE(angle_between(q(dx, {b, a, c}), q(unity, {b * r, a * r, c * r})), 1e-14);
        // Godot (YXZ), glm::yawPitchRoll and three.js 'YXZ' are one convention in one frame.
        EXPECT_LE(angle_between(q(godot, {b, a, c}), q(glm, {a, b, c})), 1e-15);
        EXPECT_LE(angle_between(q(godot, {b, a, c}), q(three, {b, a, c})), 1e-15);
        // Eigen eulerAngles(2, 1, 0) and MATLAB eul2quat "ZYX" take the same numbers.
        EXPECT_LE(angle_between(q(eigen, {a, b, c}), q(mat, {a, b, c})), 1e-15);
    }
}

// ---- round trips, ranges, exactness, validation
// ---------------------------------------------------

template<class T>
double round_trip_bound() {
    return std::is_floating_point_v<T> ? 64.0 : 256.0;
}

TYPED_TEST(Presets, RoundTripEveryPairEveryRepresentation) {
    using T = TypeParam;
    const std::vector<Preset> ps = presets_with_orders();
    test::RandomQuats rng(1);
    // Under the sanitizers one sample, and only the pairs whose index sum is a multiple of 4
    // (every preset still on both sides).
    const int samples = std::is_floating_point_v<T> && !test::sanitized ? 3 : 1;
    for (std::size_t ia = 0; ia < ps.size(); ++ia)
        for (std::size_t ib = 0; ib < ps.size(); ++ib) {
            if (test::sanitized && (ia + ib) % 4 != 0) continue;
            const Preset &a = ps[ia], &b = ps[ib];
            for (PresetRep rb : all_reps)
                for (int n = 0; n < samples; ++n) {
                    const Quat<T> q0 = rng.next<T>(); // a reference attitude
                    const std::array<T, 4> qa = write<4>(a, PresetRep::quaternion, q0);
                    std::array<T, 9> mid{};
                    convert_between<T>(a, PresetRep::quaternion, std::span<const T>(qa), b, rb,
                                       std::span<T>(mid));
                    std::array<T, 4> back{};
                    convert_between<T>(b, rb, std::span<const T>(mid.data(), count(rb)), a,
                                       PresetRep::quaternion, std::span<T>(back));
                    EXPECT_LE(test::error_in_eps(quat_from_tool(a.quat_order, qa),
                                                 quat_from_tool(a.quat_order, back)),
                              round_trip_bound<T>())
                        << a.name << " -> " << b.name << " " << name(rb) << " -> " << a.name;
                }
        }
}

TYPED_TEST(Presets, MatricesConvertExactly) {
    using T = TypeParam;
    test::RandomQuats rng(2);
    const std::vector<Preset> ps = presets::all_presets();
    for (const Preset& a : ps)
        for (const Preset& b : ps) {
            const Mat3<T> m = to_mat3(rng.next<T>());
            const Mat3<T> there = convert_between(a, m, b);
            EXPECT_EQ(convert_between(b, there, a), m) << a.name << " <-> " << b.name;
            // Tool numbers: layout conversions are exact permutations.
            EXPECT_EQ(matrix_from_tool(a.matrix, matrix_to_tool(a.matrix, m)), m) << a.name;
        }
}

TYPED_TEST(Presets, EulerOutputRanges) {
    using T = TypeParam;
    test::RandomQuats rng(4);
    for (const Preset& p : presets_with_orders())
        for (int n = 0; n < 20; ++n) {
            const std::array<T, 3> e = write<3>(p, PresetRep::euler, rng.next<T>());
            const T half = p.euler.unit == AngleUnit::degrees ? T(180) : pi<T>();
            for (std::size_t i = 0; i < 3; ++i) {
                if (p.euler.range == AngleRange::full_turn) {
                    EXPECT_GE(e[i], T(0)) << p.name;
                    EXPECT_LT(e[i], 2 * half) << p.name;
                } else if (p.euler.range == AngleRange::half_turn) {
                    EXPECT_GT(e[i], -half) << p.name;
                    EXPECT_LE(e[i], half) << p.name;
                } else {
                    EXPECT_GE(e[i], i == 0 ? T(0) : -half) << p.name;
                    EXPECT_LE(e[i], half) << p.name;
                }
            }
            // Tait–Bryan middle angle within a quarter turn of 0 (or 360 for Unity), except
            // Eigen's aliases.
            if (p.euler.sequence.is_tait_bryan() && p.euler.range != AngleRange::eigen) {
                const std::size_t mid = static_cast<std::size_t>(
                    std::find(p.euler.slot.begin(), p.euler.slot.end(), 1) - p.euler.slot.begin());
                using std::abs;
                T m = e[mid];
                if (p.euler.range == AngleRange::full_turn && m > half) m -= 2 * half;
                EXPECT_LE(abs(m), half / 2 * (1 + 4 * epsilon<T>())) << p.name;
            }
        }
}

TEST(PresetsRanges, UnityReportsZeroTo360AndGimbalLock) {
    const Preset u = presets::unity();
    // Quaternion.Euler(-10, -20, -30) reads back as (350, 340, 330).
    const std::array<double, 3> e = write<3>(
        u, PresetRep::euler, read(u, PresetRep::euler, std::array<double, 3>{-10, -20, -30}));
    EXPECT_NEAR(e[0], 350, 1e-12);
    EXPECT_NEAR(e[1], 340, 1e-12);
    EXPECT_NEAR(e[2], 330, 1e-12);
    // x = 90° locks Unity's zxy: the angle orient lists third (y) is 0, the whole turn about the
    // vertical goes to z, and the triple rebuilds the rotation.
    bool lock = false;
    const Quat<double> locked = read(u, PresetRep::euler, std::array<double, 3>{90, 10, 20});
    const std::array<double, 3> l = write<3>(u, PresetRep::euler, locked, &lock);
    EXPECT_TRUE(lock);
    EXPECT_NEAR(l[0], 90, 1e-6);
    EXPECT_EQ(l[1], 0.0);
    EXPECT_LE(angle_between(read(u, PresetRep::euler, l), locked), 1e-7);
    // Unreal: pitch in [-90, 90], the sign flip of roll keeps it in (-180, 180].
    const Preset ue = presets::unreal();
    const std::array<double, 3> r = write<3>(
        ue, PresetRep::euler, read(ue, PresetRep::euler, std::array<double, 3>{-20, 170, 180}));
    EXPECT_NEAR(r[0], -20, 1e-12);
    EXPECT_NEAR(r[1], 170, 1e-12);
    EXPECT_NEAR(r[2], 180, 1e-12);
}

TEST(PresetsValidation, BadInputThrows) {
    const Preset p = presets::unity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(read(p, PresetRep::quaternion, std::array<double, 4>{0, 0, 0, 0}), invalid_input);
    EXPECT_THROW(read(p, PresetRep::quaternion, std::array<double, 4>{0, 0, 0, 2}), invalid_input);
    EXPECT_NO_THROW((void)preset_to_quat<double>(p, PresetRep::quaternion,
                                                 std::array<double, 4>{0, 0, 0, 2}, {true, 1e-6}));
    EXPECT_THROW(read(p, PresetRep::euler, std::array<double, 3>{1, nan, 0}), invalid_input);
    EXPECT_THROW(read(p, PresetRep::matrix, std::array<double, 9>{-1, 0, 0, 0, 1, 0, 0, 0, 1}),
                 invalid_input); // a reflection
    EXPECT_THROW(read(p, PresetRep::axis_angle, std::array<double, 4>{0, 0, 0, 30}), invalid_input);
    EXPECT_THROW(read(p, PresetRep::euler, std::array<double, 2>{1, 2}), invalid_input);
    std::array<double, 2> small{};
    EXPECT_THROW((void)quat_to_preset<double>(p, PresetRep::euler, Quat<double>::identity(),
                                              std::span<double>(small)),
                 invalid_input);
    try {
        (void)read(p, PresetRep::euler, std::array<double, 3>{1, nan, 0});
    } catch (const invalid_input& e) {
        EXPECT_NE(std::string(e.what()).find("number 2"), std::string::npos) << e.what();
    }
}

TEST(PresetsAxisAngle, UnitsAndLeftHandedSense) {
    // Unity's Quaternion.AngleAxis(90, Vector3.up) takes degrees and, in Unity's coordinates, is
    // the same numbers as orient's turn about +Y; in the reference it is a turn to the right.
    const Preset u = presets::unity(), ros = presets::ros();
    std::array<double, 4> out{};
    convert_between<double>(u, PresetRep::axis_angle, std::array<double, 4>{0, 1, 0, 90}, ros,
                            PresetRep::axis_angle, std::span<double>(out));
    EXPECT_NEAR(out[0], 0, 1e-15);
    EXPECT_NEAR(out[1], 0, 1e-15);
    EXPECT_NEAR(out[2], -1, 1e-15);
    EXPECT_NEAR(out[3], pv::pi / 2, 1e-15);
    std::array<double, 4> q{};
    convert_between<double>(u, PresetRep::axis_angle, std::array<double, 4>{0, 1, 0, 90}, u,
                            PresetRep::quaternion, std::span<double>(q));
    EXPECT_NEAR(q[1], std::sqrt(0.5), 1e-15); // (0, sin 45°, 0, cos 45°)
    EXPECT_NEAR(q[3], std::sqrt(0.5), 1e-15);
}

} // namespace
