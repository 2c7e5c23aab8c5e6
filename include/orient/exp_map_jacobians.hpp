// orient/exp_map_jacobians.hpp: how a rotation written as an exponential, R(t) =
// R₀·Exp(r(t)), moves when its rotation vector r(t) moves: the body-frame angular velocity and
// acceleration in terms of r, ṙ, r̈, and back. squad's angular velocity and acceleration
// (interpolate.hpp) and the SQUAD and C² spline modes of RotationTrack (track/) differentiate
// their curves with these.
//
// With θ = |r| and [r]× the cross-product matrix (rotation vector r: angle |r| radians about
// r/|r|):
// - Right Jacobian of Exp:  J(r) = I − a(θ)[r]× + b(θ)[r]×²,  a = (1 − cos θ)/θ², b = (θ − sin
// θ)/θ³.
//   For R(t) = R₀·Exp(r(t)) the body-frame angular velocity is ω_b = J(r)·ṙ
//   (Rᵀ Ṙ = [ω_b]×). J(r)·r = r, and J is a contraction (singular values 1 and sinc(θ/2)).
// - Its inverse: J⁻¹(r) = I + ½[r]× + k(θ)[r]×²,  k = (1 − (θ/2)·cot(θ/2))/θ², defined for θ < 2π.
// - The body-frame angular acceleration: α_b = d(J ṙ)/dt = J(r)·r̈ + n(r, ṙ), with the term
//   quadratic in ṙ  n(r, ṙ) = (dJ/dt)·ṙ = (r·ṙ)·(c₁ (r × ṙ) + c₂ r × (r × ṙ)) + b · ṙ × (r × ṙ),
//   c₁ = −a′(θ)/θ = (2(1 − cos θ) − θ sin θ)/θ⁴,  c₂ = b′(θ)/θ = (3 sin θ − θ cos θ − 2θ)/θ⁵.
//   (Derived here by differentiating J along r(t); the same terms appear in scipy's
//   RotationSpline.)
//
// Accuracy: every coefficient's closed form cancels catastrophically for small θ (c₂'s numerator
// is O(θ⁵) from terms O(θ)). Below θ = 2 each is summed from its Taylor series instead, term by
// term until the terms fall under ε/4 of the sum (the series alternate and their terms shrink
// monotonically from the first for θ ≤ 2, so the error is below the first omitted term); at and
// above 2 the closed forms lose at most a factor ~10 to cancellation. So the coefficients are
// accurate to a few ε for every θ and every scalar type, where a fixed two-term series below a
// fixed cut-off (as scipy's 1e-4) leaves errors of order ε/θ² just above the cut-off. (scipy's
// two-term series for c₂ also reads −1/60 + θ²/12604, where the θ² coefficient is 4/7! = 1/1260;
// below its cut-off the slip is under 1e-11.)
#pragma once

#include "detail/series.hpp"
#include "matrix.hpp"
#include "vector.hpp"

namespace orient::detail {

/// Σ_{m≥0} (−1)^m (p₀ + p₁·m) z^m / (n₀ + 2m)!  for 0 ≤ z ≤ 4, summed until a term is below
/// ε/4 of the partial sum (at most 200 terms; for z ≤ 4 and quad precision about 20 are used).
template<Scalar T>
inline T alternating_factorial_series(const T& z, int n0, int p0, int p1) {
    using std::abs;
    T inv_factorial(1); // 1/n0!
    for (int k = 2; k <= n0; ++k)
        inv_factorial /= T(k);
    T power(1), sum(0);
    for (int m = 0; m < 200; ++m) {
        const T term = T(p0 + p1 * m) * power * inv_factorial;
        sum += (m % 2 == 0) ? term : -term;
        if (abs(term) <= abs(sum) * epsilon<T>() / T(4)) break;
        power *= z;
        const int n = n0 + 2 * m;
        inv_factorial /= T(n + 1) * T(n + 2);
    }
    return sum;
}

/// Below this angle the Jacobian coefficients come from their series (see the file comment).
template<Scalar T>
inline T exp_jacobian_series_limit() {
    return T(2);
}

/// a(θ) = (1 − cos θ)/θ² (1/2 at θ = 0).
template<Scalar T>
inline T exp_jacobian_a(const T& theta) {
    return one_minus_cos_over_x2(theta);
}

/// b(θ) = (θ − sin θ)/θ³ (1/6 at θ = 0). Series Σ (−1)^m θ^{2m}/(2m + 3)!.
template<Scalar T>
inline T exp_jacobian_b(const T& theta) {
    using std::sin;
    if (theta < exp_jacobian_series_limit<T>())
        return alternating_factorial_series(theta * theta, 3, 1, 0);
    return (theta - sin(theta)) / (theta * theta * theta);
}

/// c₁(θ) = (2(1 − cos θ) − θ sin θ)/θ⁴ (1/12 at θ = 0). Series Σ (−1)^m (2m + 2) θ^{2m}/(2m + 4)!.
template<Scalar T>
inline T exp_jacobian_c1(const T& theta) {
    using std::cos;
    using std::sin;
    if (theta < exp_jacobian_series_limit<T>())
        return alternating_factorial_series(theta * theta, 4, 2, 2);
    const T t2 = theta * theta;
    return (T(2) * (T(1) - cos(theta)) - theta * sin(theta)) / (t2 * t2);
}

/// c₂(θ) = (3 sin θ − θ cos θ − 2θ)/θ⁵ (−1/60 at θ = 0). Series −Σ (−1)^m (2m + 2) θ^{2m}/(2m +
/// 5)!.
template<Scalar T>
inline T exp_jacobian_c2(const T& theta) {
    using std::cos;
    using std::sin;
    if (theta < exp_jacobian_series_limit<T>())
        return -alternating_factorial_series(theta * theta, 5, 2, 2);
    const T t2 = theta * theta;
    return (T(3) * sin(theta) - theta * cos(theta) - T(2) * theta) / (t2 * t2 * theta);
}

/// k(θ) = (1 − (θ/2) cot(θ/2))/θ² (1/12 at θ = 0), the [r]×² coefficient of J⁻¹, written as
/// S(x)/(4·sin(x)/x) with x = θ/2 and S(x) = (sin x − x cos x)/x³ = Σ (−1)^m (2m + 2) x^{2m}/(2m +
/// 3)!. Precondition: θ < 2π (J is singular at 2π).
template<Scalar T>
inline T exp_jacobian_inverse_k(const T& theta) {
    using std::cos;
    using std::sin;
    const T x = theta / T(2);
    T s;
    if (x < T(1))
        s = alternating_factorial_series(x * x, 3, 2, 2);
    else
        s = (sin(x) - x * cos(x)) / (x * x * x);
    return s / (T(4) * sinc(x));
}

/// J(r)·v: the body-frame angular velocity of R₀·Exp(r) when r moves with velocity v.
template<Scalar T>
inline Vec3<T> exp_jacobian_times(const Vec3<T>& r, const Vec3<T>& v) {
    const T theta = stable_norm(r);
    const Vec3<T> rv = cross(r, v);
    return v - exp_jacobian_a(theta) * rv + exp_jacobian_b(theta) * cross(r, rv);
}

/// J⁻¹(r)·ω: the rate of the rotation vector r of R₀·Exp(r) for body-frame angular velocity ω.
/// Precondition: |r| < 2π.
template<Scalar T>
inline Vec3<T> exp_jacobian_inverse_times(const Vec3<T>& r, const Vec3<T>& w) {
    const T theta = stable_norm(r);
    const Vec3<T> rw = cross(r, w);
    return w + rw / T(2) + exp_jacobian_inverse_k(theta) * cross(r, rw);
}

/// n(r, ṙ) = (dJ/dt)·ṙ, the part of the body-frame angular acceleration of R₀·Exp(r(t)) that is
/// quadratic in ṙ: α_b = J(r)·r̈ + n(r, ṙ). Zero when ṙ is parallel to r (or r = 0).
template<Scalar T>
inline Vec3<T> exp_jacobian_rate_term(const Vec3<T>& r, const Vec3<T>& rdot) {
    const T theta = stable_norm(r);
    const Vec3<T> cp = cross(r, rdot);
    const Vec3<T> ccp = cross(r, cp);
    const Vec3<T> dccp = cross(rdot, cp);
    return dot(r, rdot) * (exp_jacobian_c1(theta) * cp + exp_jacobian_c2(theta) * ccp) +
           exp_jacobian_b(theta) * dccp;
}

/// ∂n(r, v)/∂v as a matrix (n is quadratic in v): the derivative of exp_jacobian_rate_term in
/// its second argument, for Newton's method on the spline's system:
///   dn = (r·dv)(c₁ r × v + c₂ r × (r × v)) + (r·v)(c₁ r × dv + c₂ r × (r × dv))
///        + b (dv × (r × v) + v × (r × dv)).
template<Scalar T>
inline Mat3<T> exp_jacobian_rate_term_slope(const Vec3<T>& r, const Vec3<T>& v) {
    const T theta = stable_norm(r);
    const T c1 = exp_jacobian_c1(theta), c2 = exp_jacobian_c2(theta), b = exp_jacobian_b(theta);
    const Vec3<T> rv = cross(r, v);
    const Vec3<T> p = c1 * rv + c2 * cross(r, rv);
    const T rdotv = dot(r, v);
    Vec3<T> col[3];
    for (int k = 0; k < 3; ++k) {
        const Vec3<T> dv = Vec3<T>::unit(k);
        const Vec3<T> rdv = cross(r, dv);
        col[k] = dot(r, dv) * p + rdotv * (c1 * rdv + c2 * cross(r, rdv)) +
                 b * (cross(dv, rv) + cross(v, rdv));
    }
    return Mat3<T>::from_columns(col[0], col[1], col[2]);
}

/// The cross-product matrix [v]×, with [v]× u = v × u.
template<Scalar T>
inline Mat3<T> cross_matrix(const Vec3<T>& v) {
    return Mat3<T>::from_rows(T(0), -v.z, v.y, v.z, T(0), -v.x, -v.y, v.x, T(0));
}

/// J(r) as a matrix.
template<Scalar T>
inline Mat3<T> exp_jacobian_matrix(const Vec3<T>& r) {
    const T theta = stable_norm(r);
    const Mat3<T> k = cross_matrix(r);
    return Mat3<T>::identity() - k * exp_jacobian_a(theta) + (k * k) * exp_jacobian_b(theta);
}

/// J⁻¹(r) as a matrix. Precondition: |r| < 2π.
template<Scalar T>
inline Mat3<T> exp_jacobian_inverse_matrix(const Vec3<T>& r) {
    const T theta = stable_norm(r);
    const Mat3<T> k = cross_matrix(r);
    return Mat3<T>::identity() + k * (T(1) / T(2)) + (k * k) * exp_jacobian_inverse_k(theta);
}

} // namespace orient::detail
