// orient/vector.hpp: Vec3, the small 3-vector rotations act on.
//
// Plain aggregate {x, y, z}; no SIMD alignment, no hidden state. Only the operations rotations
// need: arithmetic, dot, cross, norm, normalisation.
#pragma once

#include "scalar.hpp"

#include <ostream>

namespace orient {

template<Scalar T>
struct Vec3 {
    T x{0}, y{0}, z{0};

    constexpr Vec3() = default;
    constexpr Vec3(T x_, T y_, T z_) : x(x_), y(y_), z(z_) {}

    /// Component i (0 = x, 1 = y, 2 = z). Precondition: i < 3.
    constexpr T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
    constexpr const T& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }

    static Vec3 unit_x() { return {T(1), T(0), T(0)}; }
    static Vec3 unit_y() { return {T(0), T(1), T(0)}; }
    static Vec3 unit_z() { return {T(0), T(0), T(1)}; }
    /// Basis vector e_i, i in {0, 1, 2}.
    static Vec3 unit(int i) {
        Vec3 v;
        v[i] = T(1);
        return v;
    }

    Vec3& operator+=(const Vec3& o) {
        x += o.x, y += o.y, z += o.z;
        return *this;
    }
    Vec3& operator-=(const Vec3& o) {
        x -= o.x, y -= o.y, z -= o.z;
        return *this;
    }
    Vec3& operator*=(const T& s) {
        x *= s, y *= s, z *= s;
        return *this;
    }
    Vec3& operator/=(const T& s) {
        x /= s, y /= s, z /= s;
        return *this;
    }

    friend Vec3 operator+(Vec3 a, const Vec3& b) { return a += b; }
    friend Vec3 operator-(Vec3 a, const Vec3& b) { return a -= b; }
    friend Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
    friend Vec3 operator*(Vec3 a, const T& s) { return a *= s; }
    friend Vec3 operator*(const T& s, Vec3 a) { return a *= s; }
    friend Vec3 operator/(Vec3 a, const T& s) { return a /= s; }
    friend bool operator==(const Vec3& a, const Vec3& b) {
        return a.x == b.x && a.y == b.y && a.z == b.z;
    }
    friend std::ostream& operator<<(std::ostream& os, const Vec3& v) {
        return os << '(' << v.x << ", " << v.y << ", " << v.z << ')';
    }
};

template<Scalar T>
inline T dot(const Vec3<T>& a, const Vec3<T>& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

/// Right-handed cross product a × b.
template<Scalar T>
inline Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

template<Scalar T>
inline T squared_norm(const Vec3<T>& v) {
    return dot(v, v);
}

/// Euclidean length. Precondition: components well inside the range of T (|c| < sqrt(max));
/// use `stable_norm` for vectors of arbitrary scale.
template<Scalar T>
inline T norm(const Vec3<T>& v) {
    using std::sqrt;
    return sqrt(dot(v, v));
}

/// Largest absolute component (the ∞-norm).
template<Scalar T>
inline T max_abs(const Vec3<T>& v) {
    using std::abs;
    const T ax = abs(v.x), ay = abs(v.y), az = abs(v.z);
    return ax > ay ? (ax > az ? ax : az) : (ay > az ? ay : az);
}

namespace detail {
/// |v| of a Vec3 or Quat (the one scaling logic both use): sqrt of the directly summed squares
/// when they are safe (no extra rounding, no max_abs), otherwise the largest component m times the
/// norm of v/m. 0 for the zero vector, NaN when a component is NaN, +∞ for an infinite one.
template<class V>
inline auto stable_norm_of(const V& v) {
    using std::sqrt;
    using T = decltype(dot(v, v));
    const T n2 = dot(v, v);
    if (squared_norm_is_safe(n2)) return sqrt(n2);
    if (!(n2 == n2)) return n2; // a NaN component
    const T m = max_abs(v);
    if (!(m > T(0))) return T(0);
    if (!is_finite(m)) return m;
    const V s = v / m;
    return m * sqrt(dot(s, s));
}

/// v / |v| of a Vec3 or Quat, each component divided by the norm (one rounding each), rescaled
/// first when the squares are not safe. Precondition: v finite and non-zero (NaN components
/// otherwise).
template<class V>
inline V normalized_of(const V& v) {
    using std::sqrt;
    using T = decltype(dot(v, v));
    const T n2 = dot(v, v);
    if (squared_norm_is_safe(n2)) return v / sqrt(n2);
    const V s = v / max_abs(v);
    return s / sqrt(dot(s, s));
}
} // namespace detail

/// Euclidean length without overflow or underflow: computed directly when the squares are safe
/// (no extra rounding), otherwise after scaling by the largest component. Returns 0 for the
/// zero vector; NaN in gives NaN out.
template<Scalar T>
inline T stable_norm(const Vec3<T>& v) {
    return detail::stable_norm_of(v);
}

/// v / |v|. Precondition: v is non-zero and finite (the result is NaN otherwise); scale-safe.
template<Scalar T>
inline Vec3<T> normalized(const Vec3<T>& v) {
    return detail::normalized_of(v);
}

/// True when every component is finite.
template<Scalar T>
inline bool is_finite(const Vec3<T>& v) {
    return is_finite(v.x) && is_finite(v.y) && is_finite(v.z);
}

/// A unit vector perpendicular to v (v non-zero): crosses v with the basis axis it is least
/// aligned with, so the result is well conditioned for every direction.
template<Scalar T>
inline Vec3<T> any_perpendicular(const Vec3<T>& v) {
    using std::abs;
    const T ax = abs(v.x), ay = abs(v.y), az = abs(v.z);
    const int i = (ax <= ay && ax <= az) ? 0 : (ay <= az ? 1 : 2);
    return normalized(cross(v, Vec3<T>::unit(i)));
}

} // namespace orient
