// orient/quaternion.hpp: Quat, the unit quaternion of a rotation, and quaternion algebra.
//
// Conventions (docs/conventions.md):
// - Hamilton algebra, i² = j² = k² = ijk = −1. `q * p` (⊗) applies p first, then q.
// - Stored as x, y, z (vector part), then w (scalar). Every factory names its order:
//   `Quat::from_xyzw(x, y, z, w)`, `Quat::from_wxyz(w, x, y, z)`; there is no 4-number
//   constructor whose order you would have to guess.
// - rotate(q, v) = q ⊗ (v, 0) ⊗ q*, for unit q.
// - q and −q are the same rotation. `canonical(q)` picks the one with w ≥ 0 (tie-break below).
//
// The algebra (+, −, ⊗, exp, log, pow, conjugate, inverse) is defined for every quaternion.
// Functions that treat q as a rotation (rotate, angle, angle_between) require a unit quaternion;
// they do not normalise. `normalize_checked` is the entry point for untrusted input.
#pragma once

#include "detail/series.hpp"
#include "error.hpp"
#include "vector.hpp"

#include <cmath>
#include <optional>
#include <ostream>
#include <type_traits>

namespace orient {

template<Scalar T>
struct Quat {
    T x{0}, y{0}, z{0}, w{1}; // vector part (x, y, z), scalar part w; default: identity

    constexpr Quat() = default;

    /// From components in x, y, z, w order (the storage order).
    static Quat from_xyzw(T x, T y, T z, T w) { return Quat(x, y, z, w); }
    /// From components in w, x, y, z order (scalar first, as Eigen's constructor, MATLAB, ROS
    /// messages print w last; check your source).
    static Quat from_wxyz(T w, T x, T y, T z) { return Quat(x, y, z, w); }
    /// From scalar part w and vector part v.
    static Quat from_scalar_vector(T w, const Vec3<T>& v) { return Quat(v.x, v.y, v.z, w); }
    /// The identity rotation (0, 0, 0, 1).
    static Quat identity() { return Quat(T(0), T(0), T(0), T(1)); }

    Vec3<T> vec() const { return {x, y, z}; }
    const T& scalar() const { return w; }

    Quat& operator+=(const Quat& o) {
        x += o.x, y += o.y, z += o.z, w += o.w;
        return *this;
    }
    Quat& operator-=(const Quat& o) {
        x -= o.x, y -= o.y, z -= o.z, w -= o.w;
        return *this;
    }
    Quat& operator*=(const T& s) {
        x *= s, y *= s, z *= s, w *= s;
        return *this;
    }
    Quat& operator/=(const T& s) {
        x /= s, y /= s, z /= s, w /= s;
        return *this;
    }
    friend Quat operator+(Quat a, const Quat& b) { return a += b; }
    friend Quat operator-(Quat a, const Quat& b) { return a -= b; }
    friend Quat operator-(const Quat& a) { return Quat(-a.x, -a.y, -a.z, -a.w); }
    friend Quat operator*(Quat a, const T& s) { return a *= s; }
    friend Quat operator*(const T& s, Quat a) { return a *= s; }
    friend Quat operator/(Quat a, const T& s) { return a /= s; }

    /// Hamilton product a ⊗ b: the rotation b, then a.
    friend Quat operator*(const Quat& a, const Quat& b) {
        return Quat(a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                    a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                    a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
                    a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z);
    }
    Quat& operator*=(const Quat& b) { return *this = *this * b; }

    /// Component-wise equality (q and −q compare unequal here; see `same_rotation`).
    friend bool operator==(const Quat& a, const Quat& b) {
        return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
    }
    /// Prints "(x, y, z | w)" so the order cannot be misread.
    friend std::ostream& operator<<(std::ostream& os, const Quat& q) {
        return os << '(' << q.x << ", " << q.y << ", " << q.z << " | " << q.w << ')';
    }

private:
    Quat(T x_, T y_, T z_, T w_) : x(x_), y(y_), z(z_), w(w_) {}
};

template<Scalar T>
inline T dot(const Quat<T>& a, const Quat<T>& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}

namespace detail {
/// a·b summed in pairs, (x·x' + z·z') + (y·y' + w·w'): the order of a four-lane SIMD sum
/// (orient/detail/quat_lanes.hpp), for functions that take their dot products that way (nlerp's
/// |n|²).
template<Scalar T>
inline T pairwise_dot(const Quat<T>& a, const Quat<T>& b) {
    return (a.x * b.x + a.z * b.z) + (a.y * b.y + a.w * b.w);
}
} // namespace detail

template<Scalar T>
inline T squared_norm(const Quat<T>& q) {
    return dot(q, q);
}

/// |q|. Precondition: components below sqrt(max of T); `stable_norm` for any scale.
template<Scalar T>
inline T norm(const Quat<T>& q) {
    using std::sqrt;
    return sqrt(dot(q, q));
}

/// Largest absolute component.
template<Scalar T>
inline T max_abs(const Quat<T>& q) {
    using std::abs;
    const T a = max_abs(q.vec()), b = abs(q.w);
    return a > b ? a : b;
}

/// |q| without overflow or underflow, for any finite scale. NaN in gives NaN out.
template<Scalar T>
inline T stable_norm(const Quat<T>& q) {
    return detail::stable_norm_of(q); // orient/vector.hpp, shared with Vec3
}

/// True when every component is finite.
template<Scalar T>
inline bool is_finite(const Quat<T>& q) {
    return is_finite(q.x) && is_finite(q.y) && is_finite(q.z) && is_finite(q.w);
}

/// Conjugate q* = (−x, −y, −z, w). For unit q it is the inverse rotation.
template<Scalar T>
inline Quat<T> conjugate(const Quat<T>& q) {
    return Quat<T>::from_xyzw(-q.x, -q.y, -q.z, q.w);
}

/// Multiplicative inverse q⁻¹ = q* / |q|² (the lecture's q*/|q| is a slip). Precondition: q ≠ 0.
template<Scalar T>
inline Quat<T> inverse(const Quat<T>& q) {
    return conjugate(q) / squared_norm(q);
}

/// q / |q|, scale-safe (no overflow for huge or tiny q). Precondition: q finite and non-zero,
/// otherwise the result has NaN components. For untrusted input use `normalize_checked` or
/// `try_normalize`.
template<Scalar T>
inline Quat<T> normalize(const Quat<T>& q) {
    return detail::normalized_of(q); // orient/vector.hpp, shared with Vec3
}

/// q / |q|, or std::nullopt when q is zero or has a NaN or infinite component.
template<Scalar T>
inline std::optional<Quat<T>> try_normalize(const Quat<T>& q) {
    if (!is_finite(q)) return std::nullopt;
    if (!(max_abs(q) > T(0))) return std::nullopt;
    return normalize(q);
}

/// q / |q| for untrusted input. Throws invalid_input naming the quaternion when it is zero or has
/// a NaN or infinite component.
template<Scalar T>
inline Quat<T> normalize_checked(const Quat<T>& q) {
    if (!is_finite(q))
        throw invalid_input(
            detail::describe("quaternion (x, y, z | w) = ", q, " has a NaN or infinite component"));
    if (!(max_abs(q) > T(0)))
        throw invalid_input("quaternion (0, 0, 0 | 0) has no direction: it is not a rotation");
    return normalize(q);
}

/// True when | |q| − 1 | ≤ tolerance.
template<Scalar T>
inline bool is_unit(const Quat<T>& q, const T& tolerance = T(16) * epsilon<T>()) {
    using std::abs;
    return is_finite(q) && abs(norm(q) - T(1)) <= tolerance;
}

/// The representative of q's rotation with w ≥ 0. Tie-break at w = 0 (180° turns): the first
/// non-zero of x, y, z is made positive. −0 components are turned into +0 only by the sign flip.
template<Scalar T>
inline Quat<T> canonical(const Quat<T>& q) {
    // The common case as a multiplication by ±1 = copysign(1, w), which compiles to bit
    // operations: no branch on the sign of w, which random rotations mispredict (GCC turns a
    // conditional here into one). q·(−1) is −q, signed zeros included.
    if (q.w != T(0)) [[likely]] {
        if constexpr (std::is_floating_point_v<T>)
            return q * std::copysign(T(1), q.w);
        else
            return q.w < T(0) ? -q : q;
    }
    bool flip;
    if (q.x != T(0))
        flip = q.x < T(0);
    else if (q.y != T(0))
        flip = q.y < T(0);
    else
        flip = q.z < T(0);
    return flip ? -q : q;
}

namespace detail {
/// ±1, the factor by which canonical(q) multiplies q: the sign of w, and for w = ±0 the
/// tie-break's (−1 when the first non-zero of x, y, z is negative, else 1). For built-in
/// floating-point T: copysign for w ≠ 0, so that random rotations cost no mispredicted branch.
template<Scalar T>
inline T canonical_factor(const Quat<T>& q) {
    static_assert(std::is_floating_point_v<T>);
    if (q.w != T(0)) [[likely]]
        return std::copysign(T(1), q.w);
    const T first = q.x != T(0) ? q.x : (q.y != T(0) ? q.y : q.z);
    return first < T(0) ? T(-1) : T(1);
}
} // namespace detail

/// rotate(q, v) = q ⊗ (v, 0) ⊗ q*, computed as v + 2w(u×v) + 2u×(u×v) with u = q's vector part.
/// Precondition: q is a unit quaternion (non-unit q scales the result by |q|²).
template<Scalar T>
inline Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& v) {
    const Vec3<T> u = q.vec();
    const Vec3<T> t = T(2) * cross(u, v);
    return v + q.w * t + cross(u, t);
}

/// The rotation of a vector by a unit quaternion, `q * v == rotate(q, v)` (glm's spelling).
template<Scalar T>
inline Vec3<T> operator*(const Quat<T>& q, const Vec3<T>& v) {
    return rotate(q, v);
}

/// Rotation angle of unit q in [0, π], as 2·atan2(|v|, |w|): accurate near 0 and π, unlike
/// 2·acos(w). Scale-invariant, so slightly non-unit q is fine; no underflow for tiny angles.
template<Scalar T>
inline T angle(const Quat<T>& q) {
    using std::abs;
    using std::atan2;
    return T(2) * atan2(stable_norm(q.vec()), abs(q.w));
}

/// Geodesic angle in [0, π] between the rotations a and b (the angle of a⁻¹ b), treating q and
/// −q as equal: 4·atan2(|a − s b|, |a + s b|) with s the sign of a·b. Precondition: unit inputs.
template<Scalar T>
inline T angle_between(const Quat<T>& a, const Quat<T>& b) {
    using std::atan2;
    const Quat<T> bs = dot(a, b) < T(0) ? -b : b;
    return T(4) * atan2(stable_norm(a - bs), stable_norm(a + bs));
}

/// True when a and b are the same rotation within `tolerance` radians (q ≡ −q).
template<Scalar T>
inline bool same_rotation(const Quat<T>& a, const Quat<T>& b,
                          const T& tolerance = T(16) * epsilon<T>()) {
    return angle_between(a, b) <= tolerance;
}

/// Quaternion exponential e^q = e^w (cos|v|, sin|v| v/|v|), defined for every finite q; exact at
/// v = 0 (series for sin|v|/|v|). For a pure quaternion (0, θ/2·axis) it is the rotation by θ.
template<Scalar T>
inline Quat<T> exp(const Quat<T>& q) {
    using std::cos;
    using std::exp;
    const Vec3<T> v = q.vec();
    const T theta = stable_norm(v);
    const T ew = exp(q.w);
    return Quat<T>::from_scalar_vector(ew * cos(theta), v * (ew * detail::sinc(theta)));
}

/// Quaternion logarithm ln q = (ln|q|, atan2(|v|, w) v/|v|), angle part in [0, π]. Exact for
/// tiny |v|. At v = 0 with w < 0 (q = −|q|), where every unit axis is a logarithm, it returns the
/// x axis: (ln|q|, π, 0, 0). Precondition: q ≠ 0 (ln 0 = −∞ otherwise).
template<Scalar T>
inline Quat<T> log(const Quat<T>& q) {
    using std::atan2;
    using std::log;
    const Vec3<T> v = q.vec();
    const T s = stable_norm(v);
    const T ln_norm = log(stable_norm(q));
    if (s > T(0)) {
        const T angle = atan2(s, q.w), k = angle / s;
        if (is_finite(k)) return Quat<T>::from_scalar_vector(ln_norm, v * k);
        // k overflows only for a subnormal |v| with w < 0 (angle near π), where |v| itself has
        // lost digits: the axis from v scaled up to a normal size first.
        const Vec3<T> u = v / max_abs(v);
        return Quat<T>::from_scalar_vector(ln_norm, u * (angle / norm(u)));
    }
    if (q.w >= T(0)) return Quat<T>::from_scalar_vector(ln_norm, v);
    return Quat<T>::from_scalar_vector(ln_norm, Vec3<T>{pi<T>(), T(0), T(0)});
}

/// q^t = exp(t ln q). For a unit q it turns by t times q's angle about q's axis (the long or
/// short way as q's sign says: pow(−q, t) ≠ pow(q, t) for non-integer t).
template<Scalar T>
inline Quat<T> pow(const Quat<T>& q, const T& t) {
    return exp(log(q) * t);
}

} // namespace orient
