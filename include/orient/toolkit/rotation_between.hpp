// orient/toolkit/rotation_between.hpp: the shortest rotation taking one direction onto another.
//
// Convention: active rotation, `rotate(rotation_between(from, to), from)` points along `to`. The
// rotation turns in the plane of the two vectors, about the axis from × to (right-hand rule), by
// the angle between them, in [0, π]. The quaternion is returned with w ≥ 0.
#pragma once

#include "../error.hpp"
#include "../quaternion.hpp"
#include "../vector.hpp"

namespace orient {

namespace detail {
/// rotation_between's formula for directions a and b that are already unit to a few ε (a
/// rotated unit vector, a normalised tangent): the same steps after its normalisation of the
/// inputs, so rotation_between(from, to) is rotation_between_units(normalized(from),
/// normalized(to)), bit for bit. Precondition: |a|, |b| within a few ε of 1 (the snaps and the
/// final normalisation assume it).
template<Scalar T>
inline Quat<T> rotation_between_units(const Vec3<T>& a, const Vec3<T>& b) {
    const Vec3<T> sum = a + b, diff = b - a;
    const T cos_chord = stable_norm(sum);  // 2 cos(θ/2)
    const T sin_chord = stable_norm(diff); // 2 sin(θ/2)
    const T snap = T(4) * epsilon<T>();
    if (sin_chord <= snap) return Quat<T>::identity();
    if (cos_chord <= snap) return Quat<T>::from_scalar_vector(T(0), any_perpendicular(a));
    const Vec3<T> c = cos_chord < sin_chord ? cross(a, sum) : cross(a, diff);
    // c is a × b computed from the small difference vector; it is non-zero here (a zero c would
    // need b̂ = ±â exactly, which the snaps above catch), but a NaN-free fallback costs nothing.
    const Vec3<T> n = max_abs(c) > T(0) ? normalized(c) : any_perpendicular(a);
    return normalize(Quat<T>::from_scalar_vector(cos_chord, n * sin_chord));
}
} // namespace detail

/// The shortest rotation taking the direction of `from` onto the direction of `to`.
///
/// Inputs need not be unit: both are normalised scale-safely first (any finite non-zero scale
/// works, 1e-300 and 1e300 included). With â, b̂ the unit directions:
/// - **Equal directions**: when |â − b̂| ≤ 4ε (the two agree to within the rounding of their
///   normalisation: `from` = 3·`to` lands here), the result is exactly the identity (0, 0, 0 | 1).
/// - **Opposite directions**: when |â + b̂| ≤ 4ε, the result is exactly the 180° turn about
///   `any_perpendicular(â)`: (n, 0) with n = orient::any_perpendicular(â), the unit vector
///   unit(â × e_i) for the basis axis e_i least aligned with â (ties: x before y before z). It
///   depends on â only: from +x the turn is about +z, from +y about −z, from +z about +y (and
///   from −x, −y, −z about −z, +z, −y).
/// - **Everything else**, nearly opposite included: the half-angle form
///   q = normalise(|â − b̂| · n, |â + b̂|), n = unit(â × (â + b̂)) when |â + b̂| < |â − b̂| and
///   unit(â × (b̂ − â)) otherwise. |â ∓ b̂| = 2·sin(θ/2), 2·cos(θ/2) are the accurate chord
///   lengths (no 1 + cos θ cancellation), and the cross product is taken with the *small*
///   difference vector, which is computed nearly exactly, so the axis is as accurate as the data
///   allow. Backward error a few ε at every angle up to π − 4ε: q maps â to b̂ within a few ε, its
///   axis is perpendicular to both within a few ε, and its angle is the angle between the vectors
///   within a few ε. (Near π the axis itself is ill-conditioned: perturbing the inputs by ε turns
///   it by ε/(π − θ); no method does better from rounded inputs.)
///
/// Precondition: `from` and `to` finite and non-zero (NaN components otherwise). For untrusted
/// input use checked::rotation_between, which throws orient::invalid_input.

template<Scalar T>
inline Quat<T> rotation_between(const Vec3<T>& from, const Vec3<T>& to) {
    return detail::rotation_between_units(normalized(from), normalized(to));
}

namespace checked {

/// rotation_between for untrusted input: throws orient::invalid_input naming the vector when
/// `from` or `to` has a NaN or infinite component or is the zero vector (which has no
/// direction). Otherwise exactly orient::rotation_between(from, to).
template<Scalar T>
inline Quat<T> rotation_between(const Vec3<T>& from, const Vec3<T>& to) {
    const auto require_direction = [](const Vec3<T>& v, const char* name) {
        if (!is_finite(v))
            throw invalid_input(orient::detail::describe("rotation_between: ", name, " = ", v,
                                                         " has a NaN or infinite component"));
        if (!(max_abs(v) > T(0)))
            throw invalid_input(
                orient::detail::describe("rotation_between: ", name,
                                         " = (0, 0, 0) is the zero vector: it has no direction"));
    };
    require_direction(from, "from");
    require_direction(to, "to");
    return orient::rotation_between(from, to);
}

} // namespace checked
} // namespace orient
