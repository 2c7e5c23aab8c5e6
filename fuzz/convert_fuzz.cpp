// fuzz/convert_fuzz.cpp: every conversion (orient/convert.hpp, orient/checked.hpp) fed
// arbitrary bit patterns, in float, double and long double.
//
// Input: the scalar type, the representation and its numbers (raw bit patterns, specials, or a
// rotation perturbed within the checked tolerance). Properties:
// - checked::to_quat refuses exactly what checked.hpp documents (non-finite, zero, not unit
//   within the tolerance, not a rotation, a 4×4 with a bad bottom row, a zero axis with a turn)
//   with orient::invalid_input, and otherwise returns a unit quaternion;
// - from any finite non-zero quaternion (the documented precondition of the quaternion
//   conversions, which need not be unit), every conversion is finite and valid: an orthonormal
//   det +1 matrix, a unit axis with angle in [0, π], a rotation vector of length ≤ π, Euler
//   angles in their ranges; and each converts back to the same rotation;
// - the fast conversions to the quaternion from valid input (unit axis with any finite angle,
//   any finite rotation vector, any finite Euler angles) give unit quaternions with w ≥ 0.
// A violation traps; any exception other than invalid_input aborts.
#include "fuzz_support.hpp"

#include <orient/checked.hpp>

namespace {

using namespace orient;
using fuzz::any_number;
using fuzz::rotation_distance;

template<class T>
T eps() {
    return std::numeric_limits<T>::epsilon();
}

/// Everything derived from a finite non-zero quaternion q (any scale).
template<class T>
void check_from_quat(const Quat<T>& q, const EulerSequence& s, const EulerAngles<T>& previous) {
    const long double tol = 64 * static_cast<long double>(eps<T>());
    const auto dump = [&] {
        std::fprintf(stderr, "  scalar of %zu bytes, sequence %s\n", sizeof(T), s.name().c_str());
        fuzz::print_quat("q", q);
        for (int i = 0; i < 3; ++i)
            fuzz::print_value("previous angle", previous[i]);
    };
    const fuzz::Context context(dump);
    const Quat<T> u = normalize(q);
    ORIENT_FUZZ_CHECK(fuzz::is_unit_within(u, T(4)), "normalize: not unit");

    const Mat3<T> m = to_mat3(q);
    ORIENT_FUZZ_CHECK(fuzz::is_rotation_within(m, T(32)), "to_mat3: not a rotation");
    const Quat<T> qm = to_quat(m);
    ORIENT_FUZZ_CHECK(fuzz::is_unit_within(qm, T(8)) && qm.w >= T(0), "to_quat(Mat3)");
    ORIENT_FUZZ_CHECK(rotation_distance(qm, u) <= tol, "to_quat(to_mat3(q)) differs from q");
    const Mat4<T> m4 = to_mat4(q);
    ORIENT_FUZZ_CHECK(is_finite(m4.linear()) && m4(3, 3) == T(1) && m4(0, 3) == T(0), "to_mat4");

    const AxisAngle<T> aa = to_axis_angle(q);
    ORIENT_FUZZ_CHECK(is_finite(aa.axis) && std::abs(norm(aa.axis) - T(1)) <= 8 * eps<T>(),
                      "to_axis_angle: axis not unit");
    ORIENT_FUZZ_CHECK(aa.angle >= T(0) && aa.angle <= pi<T>(), "to_axis_angle: angle range");
    ORIENT_FUZZ_CHECK(rotation_distance(to_quat(aa), u) <= tol, "axis/angle round trip");

    const RotationVector<T> rv = to_rotation_vector(q);
    ORIENT_FUZZ_CHECK(is_finite(rv.v) && rv.angle() <= pi<T>() * (1 + 4 * eps<T>()),
                      "to_rotation_vector: length > π or not finite");
    const Quat<T> qr = to_quat(rv);
    ORIENT_FUZZ_CHECK(fuzz::is_unit_within(qr, T(8)) && qr.w >= T(0), "to_quat(RotationVector)");
    ORIENT_FUZZ_CHECK(rotation_distance(qr, u) <= tol, "rotation vector round trip");

    const EulerResult<T> e = to_euler(q, s);
    for (int i = 0; i < 3; ++i)
        ORIENT_FUZZ_CHECK(std::isfinite(e.angles[i]), "to_euler: non-finite angle");
    ORIENT_FUZZ_CHECK(e.angles.sequence == s, "to_euler: sequence");
    if (s.size() == 3) {
        if (s.is_tait_bryan())
            ORIENT_FUZZ_CHECK(std::abs(e.angles[1]) <= half_pi<T>(), "Tait-Bryan middle range");
        else
            ORIENT_FUZZ_CHECK(e.angles[1] >= T(0) && e.angles[1] <= pi<T>(), "proper middle range");
        for (int i : {0, 2})
            ORIENT_FUZZ_CHECK(e.angles[i] > -pi<T>() && e.angles[i] <= pi<T>(), "outer range");
        ORIENT_FUZZ_CHECK(rotation_distance(to_quat(e.angles), u) <= tol, "Euler round trip");
    }

    const EulerResult<T> n = to_euler_nearest(q, s, previous);
    for (int i = 0; i < 3; ++i)
        ORIENT_FUZZ_CHECK(std::isfinite(n.angles[i]), "to_euler_nearest: non-finite angle");
    if (s.size() == 3) {
        // Far from the reference, the angles are large and their rounding grows with them.
        long double scale = 1;
        for (int i = 0; i < 3; ++i)
            scale = std::max(scale, static_cast<long double>(std::abs(n.angles[i])));
        ORIENT_FUZZ_CHECK(rotation_distance(to_quat(n.angles), u) <= tol * scale,
                          "to_euler_nearest does not rebuild the rotation");
    }
}

/// checked::to_quat(x): a unit quaternion, or invalid_input. `must_accept` / `must_refuse` say
/// what the documented rule requires of this input (neither: a borderline case).
template<class T, class R>
std::optional<Quat<T>> checked_quat(const R& x, bool must_accept, bool must_refuse) {
    try {
        const Quat<T> q = checked::to_quat(x);
        const auto dump = [&] {
            std::fprintf(stderr, "  %s\n", __PRETTY_FUNCTION__);
            fuzz::print_quat("result", q);
            if constexpr (std::is_same_v<R, AxisAngle<T>>) {
                fuzz::print_value("axis x", x.axis.x), fuzz::print_value("axis y", x.axis.y);
                fuzz::print_value("axis z", x.axis.z), fuzz::print_value("angle", x.angle);
            } else if constexpr (std::is_same_v<R, RotationVector<T>>) {
                fuzz::print_value("x", x.v.x), fuzz::print_value("y", x.v.y);
                fuzz::print_value("z", x.v.z);
            } else if constexpr (std::is_same_v<R, EulerAngles<T>>) {
                fuzz::print_value("angle 1", x[0]), fuzz::print_value("angle 2", x[1]);
                fuzz::print_value("angle 3", x[2]);
            } else if constexpr (std::is_same_v<R, Mat3<T>>) {
                for (int r = 0; r < 3; ++r)
                    for (int c = 0; c < 3; ++c)
                        fuzz::print_value("m", x(r, c));
            }
        };
        const fuzz::Context context(dump);
        ORIENT_FUZZ_CHECK(!must_refuse, "checked::to_quat accepted invalid input");
        ORIENT_FUZZ_CHECK(fuzz::is_unit_within(q, T(8)), "checked::to_quat: not unit");
        return q;
    } catch (const invalid_input& e) {
        fuzz::check_message(e);
        ORIENT_FUZZ_CHECK(!must_accept, "checked::to_quat refused valid input");
        return std::nullopt;
    }
}

template<class T>
Mat3<T> any_matrix(FuzzedDataProvider& in) {
    Mat3<T> m;
    if (in.ConsumeBool()) {
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                m(r, c) = any_number<T>(in);
        return m;
    }
    // A rotation, a few entries perturbed by up to about 1e-6 (the checked tolerance) or set to
    // any value.
    m = to_mat3(fuzz::unit_quat<T>(in));
    const int changes = in.ConsumeIntegralInRange<int>(0, 4);
    for (int k = 0; k < changes; ++k) {
        const int r = in.ConsumeIntegralInRange<int>(0, 2),
                  c = in.ConsumeIntegralInRange<int>(0, 2);
        if (in.ConsumeBool())
            m(r, c) += in.ConsumeFloatingPointInRange<T>(T(-2e-6), T(2e-6));
        else
            m(r, c) = any_number<T>(in);
    }
    if (in.ConsumeBool()) // a reflection
        for (int c = 0; c < 3; ++c)
            m(0, c) = -m(0, c);
    return m;
}

template<class T>
bool all_finite(std::initializer_list<T> values) {
    for (const T& v : values)
        if (!std::isfinite(v)) return false;
    return true;
}

template<class T>
void run(FuzzedDataProvider& in) {
    const EulerSequence sequences[] = {seq::XYZ,
                                       seq::ZYX,
                                       seq::ZXZ,
                                       seq::yzy,
                                       seq::xyz,
                                       seq::zxz,
                                       seq::YXZ,
                                       seq::xzx,
                                       EulerSequence("Y"),
                                       EulerSequence("yx"),
                                       EulerSequence("ZX"),
                                       EulerSequence("x")};
    const std::size_t pick = in.ConsumeIntegralInRange<std::size_t>(0, 24 + 3);
    const EulerSequence s = pick < 24 ? seq::all[pick] : sequences[8 + (pick - 24)];
    (void)sequences;
    EulerAngles<T> previous(s, any_number<T>(in), any_number<T>(in), any_number<T>(in));
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(previous[i]) || std::abs(previous[i]) > T(1e30)) previous[i] = T(0);

    std::optional<Quat<T>> q;
    switch (in.ConsumeIntegralInRange<int>(0, 6)) {
    case 0: { // a quaternion, any bits: checked, then the unchecked paths on any finite non-zero
        const Quat<T> x = Quat<T>::from_xyzw(any_number<T>(in), any_number<T>(in),
                                             any_number<T>(in), any_number<T>(in));
        const bool normalise = in.ConsumeBool();
        const bool finite = is_finite(x);
        const bool nonzero = finite && max_abs(x) > T(0);
        bool near_unit = false, far_from_unit = true;
        if (nonzero) {
            const long double n = norm(Quat<long double>::from_xyzw(x.x, x.y, x.z, x.w));
            // The library computes the norm in T: allow its rounding on either side.
            const long double slack = 1e-9L + 8 * static_cast<long double>(eps<T>());
            near_unit = std::abs(n - 1) <= 1e-6L - slack;
            far_from_unit = std::abs(n - 1) > 1e-6L + slack;
        }
        try {
            const Quat<T> c = checked::to_quat(x, normalise);
            ORIENT_FUZZ_CHECK(nonzero && (normalise || !far_from_unit),
                              "checked::to_quat(Quat) accepted invalid input");
            ORIENT_FUZZ_CHECK(fuzz::is_unit_within(c, T(4)), "checked::to_quat(Quat) not unit");
        } catch (const invalid_input& e) {
            fuzz::check_message(e);
            ORIENT_FUZZ_CHECK(!(nonzero && (normalise || near_unit)),
                              "checked::to_quat(Quat) refused valid input");
        }
        if (nonzero) check_from_quat(x, s, previous);
        return;
    }
    case 1: { // a 3×3 matrix
        const Mat3<T> m = any_matrix<T>(in);
        const bool finite = is_finite(m);
        bool valid = false, invalid = !finite;
        if (finite) {
            Mat3<long double> w;
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c)
                    w(r, c) = m(r, c);
            const long double err = checked::orthonormality_error(w), det = determinant(w);
            const long double slack = 1e-9L + 64 * static_cast<long double>(eps<T>());
            valid = det > 1e-3L && err <= 1e-6L - slack;
            invalid = det < 0 || err > 1e-6L + slack;
        }
        q = checked_quat<T>(m, valid, invalid);
        if (q) {
            ORIENT_FUZZ_CHECK(q->w >= T(0), "to_quat(Mat3): w < 0");
            // The quaternion of a nearby rotation: its matrix is within a few times the
            // orthonormality error of the input.
            const Mat3<T> back = to_mat3(*q);
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c)
                    ORIENT_FUZZ_CHECK(std::abs(back(r, c) - m(r, c)) <= T(1e-5),
                                      "checked::to_quat(Mat3) is not a nearby rotation");
        }
        break;
    }
    case 2: { // a 4×4 matrix
        const Mat3<T> r = any_matrix<T>(in);
        Mat4<T> m =
            Mat4<T>::from_linear(r, {any_number<T>(in), any_number<T>(in), any_number<T>(in)});
        if (in.ConsumeBool()) m(3, in.ConsumeIntegralInRange<int>(0, 3)) = any_number<T>(in);
        q = checked_quat<T>(m, false, false);
        if (q) {
            for (int c = 0; c < 4; ++c)
                ORIENT_FUZZ_CHECK(std::abs(m(3, c) - (c == 3 ? T(1) : T(0))) <= T(1e-6),
                                  "checked::to_quat(Mat4) accepted a bad bottom row");
            ORIENT_FUZZ_CHECK(all_finite<T>({m(0, 3), m(1, 3), m(2, 3)}),
                              "checked::to_quat(Mat4) accepted a non-finite translation");
        }
        break;
    }
    case 3: { // an axis/angle, any axis
        const AxisAngle<T> aa{{any_number<T>(in), any_number<T>(in), any_number<T>(in)},
                              any_number<T>(in)};
        const bool finite = is_finite(aa.axis) && std::isfinite(aa.angle);
        const bool turn_without_axis = finite && !(max_abs(aa.axis) > T(0)) && aa.angle != T(0);
        q = checked_quat<T>(aa, finite && !turn_without_axis, !finite || turn_without_axis);
        if (finite && max_abs(aa.axis) > T(0)) { // the fast path with a unit axis
            const Quat<T> f = to_quat(AxisAngle<T>{normalized(aa.axis), aa.angle});
            ORIENT_FUZZ_CHECK(fuzz::is_unit_within(f, T(8)) && f.w >= T(0), "to_quat(AxisAngle)");
            const RotationVector<T> rv =
                to_rotation_vector(AxisAngle<T>{normalized(aa.axis), aa.angle});
            const auto dump = [&] {
                std::fprintf(stderr, "  scalar of %zu bytes\n", sizeof(T));
                fuzz::print_value("axis x", aa.axis.x), fuzz::print_value("axis y", aa.axis.y);
                fuzz::print_value("axis z", aa.axis.z), fuzz::print_value("angle", aa.angle);
                fuzz::print_value("|r|", rv.angle());
            };
            const fuzz::Context context(dump);
            ORIENT_FUZZ_CHECK(is_finite(rv.v) && rv.angle() <= pi<T>() * (1 + 4 * eps<T>()),
                              "to_rotation_vector(AxisAngle): length > π");
        }
        break;
    }
    case 4: { // a rotation vector
        const RotationVector<T> rv{{any_number<T>(in), any_number<T>(in), any_number<T>(in)}};
        q = checked_quat<T>(rv, is_finite(rv.v), !is_finite(rv.v));
        if (q) {
            ORIENT_FUZZ_CHECK(q->w >= T(0), "to_quat(RotationVector): w < 0");
            if (std::isfinite(rv.angle())) { // its precondition: |r| finite
                const AxisAngle<T> aa = to_axis_angle(rv);
                ORIENT_FUZZ_CHECK(is_finite(aa.axis) && std::isfinite(aa.angle),
                                  "to_axis_angle(RotationVector) not finite");
            }
        }
        break;
    }
    case 5: { // Euler angles
        const EulerAngles<T> e(s, any_number<T>(in), any_number<T>(in), any_number<T>(in));
        bool finite = true;
        for (int i = 0; i < s.size(); ++i)
            finite = finite && std::isfinite(e[i]);
        q = checked_quat<T>(e, finite, !finite);
        if (q) ORIENT_FUZZ_CHECK(q->w >= T(0), "to_quat(EulerAngles): w < 0");
        break;
    }
    default: { // the checked targets of a quaternion
        const Quat<T> x = fuzz::nonzero_quat<T>(in);
        try {
            const Mat3<T> m = checked::to_mat3(x);
            ORIENT_FUZZ_CHECK(fuzz::is_rotation_within(m, T(32)), "checked::to_mat3");
            const AxisAngle<T> aa = checked::to_axis_angle(x);
            ORIENT_FUZZ_CHECK(aa.angle >= T(0) && aa.angle <= pi<T>(), "checked::to_axis_angle");
            const RotationVector<T> rv = checked::to_rotation_vector(x);
            ORIENT_FUZZ_CHECK(is_finite(rv.v), "checked::to_rotation_vector");
            const EulerResult<T> e = checked::to_euler(x, s);
            ORIENT_FUZZ_CHECK(is_finite(to_quat(e.angles)), "checked::to_euler");
        } catch (const invalid_input& e) {
            fuzz::check_message(e); // not unit within 1e-6: refused, as documented
        }
        return;
    }
    }
    if (q) check_from_quat(*q, s, previous);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    FuzzedDataProvider in(data, size);
    switch (in.ConsumeIntegralInRange<int>(0, 2)) {
    case 0:
        run<float>(in);
        break;
    case 1:
        run<double>(in);
        break;
    default:
        run<long double>(in);
        break;
    }
    return 0;
}
