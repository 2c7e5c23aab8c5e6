// orient/convert/axis_angle.hpp: quaternion ⇄ axis/angle and rotation vector, and rotations about
// the coordinate axes.
//
// Right-hand rule: a positive angle turns counter-clockwise when the axis points at the viewer.
// Angles in radians.
#pragma once

#include "../axis_angle.hpp"
#include "../detail/atan2.hpp"
#include "../detail/axis_angle_quat_lanes.hpp"
#include "../euler.hpp"
#include "../quaternion.hpp"

#include <type_traits>

namespace orient {

namespace detail {

/// to_quat(aa)'s arithmetic from s = sin(aa.angle/2) and c = cos(aa.angle/2) (the form of every
/// type and target; detail::axis_angle_quat_lanes, the same bits, replaces it where it exists).
template<Scalar T>
inline Quat<T> axis_angle_quat_scalar(const AxisAngle<T>& aa, const T& s, const T& c) {
    if constexpr (std::is_floating_point_v<T>) {
        // canonical() without its test: cos(h) of a float or double h is never 0 (nor −0), so
        // the sign rule is w = |cos h| and the vector part's factor sin(h)·sign(cos h), the same
        // bits as canonical's q·(±1); no branch on the sign, which varies with the angle.
        using std::abs;
        using std::copysign;
        return Quat<T>::from_scalar_vector(abs(c), aa.axis * (s * copysign(T(1), c)));
    } else {
        return canonical(Quat<T>::from_scalar_vector(c, aa.axis * s));
    }
}

} // namespace detail

/// The quaternion ±(sin(θ/2)·axis, cos(θ/2)), sign chosen so that w ≥ 0 (a conversion's output
/// rule; `rotation_about` keeps the raw sign). Precondition: the axis is unit length (for a
/// non-unit axis the result is not unit; `checked::to_quat` normalises and validates). A NaN or
/// infinite angle gives NaN components.
template<Scalar T>
inline Quat<T> to_quat(const AxisAngle<T>& aa) {
    using std::cos;
    using std::sin;
    const T h = aa.angle / T(2);
    const T c = cos(h), s = sin(h);
    if constexpr (detail::axis_angle_quat_lanes_available<T>)
        return detail::axis_angle_quat_lanes(aa, s, c);
    else
        return detail::axis_angle_quat_scalar(aa, s, c);
}

/// The rotation by `angle` radians about the coordinate axis `a`: exactly (sin(θ/2)·e_a, cos(θ/2)),
/// with no sign change, so θ and θ + 2π give opposite quaternions (a continuous path in θ).
template<Scalar T>
inline Quat<T> rotation_about(Axis a, const T& angle) {
    using std::cos;
    using std::sin;
    const T h = angle / T(2);
    Vec3<T> v;
    v[index(a)] = sin(h);
    return Quat<T>::from_scalar_vector(cos(h), v);
}
template<Scalar T>
inline Quat<T> rotation_x(const T& angle) {
    return rotation_about(Axis::X, angle);
}
template<Scalar T>
inline Quat<T> rotation_y(const T& angle) {
    return rotation_about(Axis::Y, angle);
}
template<Scalar T>
inline Quat<T> rotation_z(const T& angle) {
    return rotation_about(Axis::Z, angle);
}

namespace detail {
template<Scalar T>
AxisAngle<T> to_axis_angle_general(const Quat<T>& q);
} // namespace detail

/// Axis and angle of q: unit axis, angle in [0, π] (q is taken with w ≥ 0), angle computed as
/// 2·atan2(|v|, |w|) and axis as v/|v| (times the sign canonical(q) applies), both accurate near
/// 0 and π and for slightly non-unit q. float: computed in double (where every finite float's
/// squares are exact and safe) and rounded once, the angle by
/// detail::atan2_nonnegative_float_method (correctly rounded but within 1.2e-6 ulp of a tie).
/// double: the angle by detail::atan2_nonnegative_compensated (within 0.6 ulp), for q with safe
/// squares; huge or tiny q are scaled by their largest component first. Other scalar types:
/// their own atan2, through ADL.
/// The identity (v = 0) returns axis (1, 0, 0), angle 0. Precondition: q finite and non-zero.
template<Scalar T>
inline AxisAngle<T> to_axis_angle(const Quat<T>& q) {
    using std::abs;
    using std::sqrt;
    if constexpr (std::is_same_v<T, float>) {
        const double x = q.x, y = q.y, z = q.z, w = q.w;
        const double s2 = x * x + y * y + z * z, c2 = w * w;
        if (detail::squared_norm_is_safe(s2 + c2)) [[likely]] { // q finite and non-zero
            if (!(s2 > 0.0)) return AxisAngle<T>{Vec3<T>::unit_x(), T(0)};
            const double s = sqrt(s2);
            const double f = double(detail::canonical_factor(q)) / s;
            const double half = detail::atan2_nonnegative_float_method(s, abs(w), s2, c2);
            return AxisAngle<T>{Vec3<T>{float(x * f), float(y * f), float(z * f)},
                                float(2.0 * half)};
        }
    } else if constexpr (std::is_same_v<T, double>) {
        if (detail::squared_norm_is_safe(squared_norm(q))) [[likely]] {
            // canonical(q)'s sign goes into the axis's factor instead of a branch on it (which
            // random rotations mispredict): the same bits, as |v| and |w| do not see it and
            // v·(±1/s) = ±(v·(1/s)).
            const Vec3<T> v = q.vec();
            const T s = stable_norm(v);
            if (!(s > T(0))) return AxisAngle<T>{Vec3<T>::unit_x(), T(0)};
            const T f = detail::canonical_factor(q);
            // Outside the range of exact squares (|v| subnormal: a turn below 1e-300 rad) s is
            // rounded coarsely and v / s is not unit; normalized() rescales v first.
            const Vec3<T> axis = detail::squares_are_safe(s) ? v * (f / s) : normalized(v) * f;
            const T half = detail::atan2_nonnegative_compensated(s, abs(q.w), dot(v, v), q.w * q.w);
            return AxisAngle<T>{axis, T(2) * half};
        }
    }
    return detail::to_axis_angle_general(q);
}

namespace detail {
/// to_axis_angle for what its fast paths leave (a separate function, so that to_axis_angle is
/// not recursive and can be inlined into a caller's loop): huge or tiny q (|v| overflowing or
/// underflowing) scaled by the largest component, other scalar types, and NaN, infinite or zero
/// q (outside the precondition).
template<Scalar T>
AxisAngle<T> to_axis_angle_general(const Quat<T>& q) {
    if (!squared_norm_is_safe(squared_norm(q)) && is_finite(q) && max_abs(q) > T(0))
        return to_axis_angle(q / max_abs(q));
    const Quat<T> c = canonical(q);
    const Vec3<T> v = c.vec();
    const T s = stable_norm(v);
    if (!(s > T(0))) return AxisAngle<T>{Vec3<T>::unit_x(), T(0)};
    const Vec3<T> axis = squares_are_safe(s) ? v * (T(1) / s) : normalized(v);
    return AxisAngle<T>{axis, T(2) * atan2_rounded(s, c.w)};
}
} // namespace detail

/// The quaternion of a rotation vector r (angle |r|, axis r/|r|), as ±(sin(θ/2)/θ · r, cos(θ/2))
/// with w ≥ 0, and a series for sin(θ/2)/θ near 0, so tiny rotation vectors are exact
/// (r = 1e-200 works). Any finite r gives a unit quaternion, even one whose length overflows.
template<Scalar T>
inline Quat<T> to_quat(const RotationVector<T>& rv) {
    using std::cos;
    const T theta = stable_norm(rv.v);
    // |r| itself may overflow (components near the largest double) while |r|/2 does not.
    const T h = is_finite(theta) ? theta / T(2) : stable_norm(rv.v / T(2));
    return canonical(Quat<T>::from_scalar_vector(cos(h), rv.v * (detail::sinc(h) / T(2))));
}

/// The rotation vector of q, |r| in [0, π] (q taken with w ≥ 0): r = v · 2·atan2(|v|, w)/|v|,
/// exact for tiny |v| (the ratio tends to 2/w). Precondition: q finite and non-zero; slightly
/// non-unit q is fine (the angle is scale-invariant, the ratio is taken of normalised parts).
/// float input is computed in double and rounded once at the end: near π the three roundings of
/// angle, ratio and product would otherwise cost more than 1 ε of float in the median.
template<Scalar T>
inline RotationVector<T> to_rotation_vector(const Quat<T>& q) {
    using std::atan2;
    if constexpr (std::is_same_v<T, float>) {
        const RotationVector<double> r =
            to_rotation_vector(Quat<double>::from_xyzw(q.x, q.y, q.z, q.w));
        return RotationVector<float>{Vec3<float>{
            static_cast<float>(r.v.x), static_cast<float>(r.v.y), static_cast<float>(r.v.z)}};
    } else {
        // Tiny q (|q|² underflows, as for subnormal components): 2·atan2(s, w)/s would overflow;
        // the same rotation from q scaled by its largest component. Huge q the same way.
        if (!detail::squared_norm_is_safe(squared_norm(q)) && is_finite(q) && max_abs(q) > T(0))
            return to_rotation_vector(q / max_abs(q));
        const Quat<T> c = canonical(q);
        const Vec3<T> v = c.vec();
        const T s = stable_norm(v);
        if (!(s > T(0))) return RotationVector<T>{Vec3<T>{}};
        return RotationVector<T>{v * (T(2) * atan2(s, c.w) / s)};
    }
}

/// The rotation vector of an axis/angle: axis · angle, with the angle first brought into
/// [−π, π] so that |r| ≤ π. Precondition: unit axis.
template<Scalar T>
inline RotationVector<T> to_rotation_vector(const AxisAngle<T>& aa) {
    return RotationVector<T>{aa.axis * wrap_angle(aa.angle)};
}

/// The axis/angle of a rotation vector: axis r/|r|, angle |r| (not reduced: a rotation vector of
/// length 4 gives angle 4). The zero vector gives axis (1, 0, 0), angle 0. Precondition: |r|
/// finite (for components near the largest double |r| overflows: NaN axis, infinite angle).
template<Scalar T>
inline AxisAngle<T> to_axis_angle(const RotationVector<T>& rv) {
    const T theta = stable_norm(rv.v);
    if (!(theta > T(0))) return AxisAngle<T>{Vec3<T>::unit_x(), T(0)};
    return AxisAngle<T>{rv.v / theta, theta};
}

} // namespace orient
