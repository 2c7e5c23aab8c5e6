// orient/track/squad.hpp: SQUAD over keys at uneven times: the time-corrected control point, and
// the exact angular velocity and acceleration of a SQUAD piece.
//
// Why a correction. A SQUAD piece between keys q_i, q_{i+1} with control points s_i, s_{i+1},
//   p(u) = squad(q_i, q_{i+1}, s_i, s_{i+1}, u),  u = (t − t_i)/h_i,  h_i = t_{i+1} − t_i,
// leaves q_i with body-frame velocity (per unit u, in half-rotation-vector units)
//   p⁻¹p′(0) = L⁺ + 2ℓ,    and arrives at q_i on the piece before with  p⁻¹p′(1) = −(L⁻ + 2ℓ),
// where L⁺ = log(q_i⁻¹ q_{i+1}), L⁻ = log(q_i⁻¹ q_{i−1}) and ℓ = log(q_i⁻¹ s_i). Shoemake's
// ℓ = −(L⁺ + L⁻)/4 makes both (L⁺ − L⁻)/2 per unit u: equal per unit *time* only when
// h_{i−1} = h_i. With uneven times the angular velocity jumps at every key by the ratio
// h_i/h_{i−1}.
//
// The correction (the Kochanek–Bartels rule for uneven spacing: the outgoing tangent scaled by
// 2h_i/(h_{i−1} + h_i), the incoming one by 2h_{i−1}/(h_{i−1} + h_i)): the velocity at q_i, per
// unit time, is the chord velocity over both intervals, m_i = (L⁺ − L⁻)/(h_{i−1} + h_i). Solving L⁺
// + 2ℓ = h_i m_i for the outgoing side and −(L⁻ + 2ℓ) = h_{i−1} m_i for the incoming side gives the
// *same* ℓ for both, so one control point per key still suffices:
//   s_i = q_i ⊗ exp(−(h_{i−1}·L⁺ + h_i·L⁻) / (2(h_{i−1} + h_i))).
// For h_{i−1} = h_i it is Shoemake's point (squad_control_point). The angular velocity is then
// continuous at every key, for any key times (tests/track_test.cpp measures the jump). Keys
// turning at a constant rate about one fixed axis give ℓ = 0, s_i = q_i, so the track is exactly
// slerp between keys at any spacing. End keys use s = q (the curve leaves the end key with the
// velocity of the first or last chord; a two-key SQUAD track is slerp).
//
// Derivatives. p = A ⊗ Exp(g·ψ) with A(u) = slerp(q_i, q_{i+1}, u) = q_i Exp(uφ),
// B(u) = slerp(s_i, s_{i+1}, u) = s_i Exp(uσ), C = A⁻¹B = Exp(ψ), g = 2u(1 − u). Every factor's
// body-frame velocity and acceleration follows from the exponential-map Jacobians
// (../exp_map_jacobians.hpp) and the product rule for R = R_A R_E: ω = R_Eᵀ ω_A + ω_E,
// α = R_Eᵀ α_A + α_E + (R_Eᵀ ω_A) × ω_E. No finite differences anywhere.
#pragma once

#include "../exp_map_jacobians.hpp"
#include "../interpolate.hpp"
#include "slerp_piece.hpp"

namespace orient {

/// The SQUAD control point of key q for keys at uneven times, so that the angular velocity is
/// continuous at q: with L⁺ = log(q⁻¹ ⊗ next), L⁻ = log(q⁻¹ ⊗ prev) (next and prev first put in
/// q's hemisphere),
///   s = q ⊗ exp(−(dt_before·L⁺ + dt_after·L⁻) / (2(dt_before + dt_after))),
/// where dt_before = t_q − t_prev and dt_after = t_next − t_q. Equal intervals give Shoemake's
/// squad_control_point(prev, q, next). Preconditions: unit quaternions, dt_before > 0,
/// dt_after > 0 (not checked; RotationTrack checks its key times).
template<Scalar T>
inline Quat<T> time_corrected_squad_control_point(const Quat<T>& prev, const Quat<T>& q,
                                                  const Quat<T>& next, const T& dt_before,
                                                  const T& dt_after) {
    const Quat<T> p = dot(q, prev) < T(0) ? -prev : prev;
    const Quat<T> n = dot(q, next) < T(0) ? -next : next;
    const Quat<T> qc = conjugate(q);
    // A neighbour equal to q (a held pose) contributes exactly 0, not the rounding of q⁻¹q.
    const Vec3<T> l_next = n == q ? Vec3<T>{} : orient::log(qc * n).vec();
    const Vec3<T> l_prev = p == q ? Vec3<T>{} : orient::log(qc * p).vec();
    const Vec3<T> l = (dt_before * l_next + dt_after * l_prev) / (T(-2) * (dt_before + dt_after));
    return q * orient::exp(Quat<T>::from_scalar_vector(T(0), l));
}

namespace detail {

/// 2·log(q).vec(): the rotation vector of the 4D geodesic from 1 to q, sign as given (|r| ≤ 2π).
template<Scalar T>
inline Vec3<T> geodesic_rotation_vector(const Quat<T>& q) {
    return orient::log(q).vec() * T(2);
}

/// The rotation vector of the geodesic from a to b, a⁻¹b: exactly 0 when a and b are the same
/// bits (a held pose), where a* ⊗ a would leave rounding of order ε.
template<Scalar T>
inline Vec3<T> geodesic_rotation_vector_between(const Quat<T>& a, const Quat<T>& b) {
    if (a == b) return Vec3<T>{};
    return geodesic_rotation_vector(conjugate(a) * b);
}

/// Exp(r) = exp((r/2, 0)), the rotation by |r| about r, without a sign change (continuous in r).
template<Scalar T>
inline Quat<T> exp_rotation_vector(const Vec3<T>& r) {
    return orient::exp(Quat<T>::from_scalar_vector(T(0), r / T(2)));
}

/// Body-frame angular velocity and acceleration of a SQUAD piece, per unit of u (divide by h and
/// h² for time), and the rotation p(u) from interpolate.hpp's squad.
template<Scalar T>
struct SquadPieceDerivatives {
    Quat<T> rotation;
    Vec3<T> body_velocity;     // per unit u
    Vec3<T> body_acceleration; // per unit u²
};

/// The derivatives of squad_piece_derivatives from the interval's precomputed parts: the slerps
/// A(u) = key.at(u) and B(u) = control.at(u) (SlerpPiece of q1 → q2 and s1 → s2) and their
/// constant rotation vectors phi = geodesic_rotation_vector_between(q1, q2) and sigma (s1, s2).
/// The same operations as the form below, so the same bits.
template<Scalar T>
inline SquadPieceDerivatives<T>
squad_piece_derivatives(const SlerpPiece<T>& key, const SlerpPiece<T>& control, const Vec3<T>& phi,
                        const Vec3<T>& sigma, const T& u) {
    const Quat<T> a = key.at(u);
    const Quat<T> b = control.at(u);
    const Quat<T> c = conjugate(a) * b;
    const Vec3<T> psi = geodesic_rotation_vector(c);
    // C = A⁻¹B: ω_C = ω_B − R_Cᵀ ω_A, α_C = −(R_Cᵀ ω_A) × ω_C (α_A = α_B = 0).
    const Vec3<T> phi_in_c = rotate(conjugate(c), phi);
    const Vec3<T> w_c = sigma - phi_in_c;
    const Vec3<T> a_c = -cross(phi_in_c, w_c);
    // ψ = Log C: ψ′ = J⁻¹(ψ) ω_C, ψ″ = J⁻¹(ψ)(α_C − n(ψ, ψ′)).
    const Vec3<T> psi_d = exp_jacobian_inverse_times(psi, w_c);
    const Vec3<T> psi_dd =
        exp_jacobian_inverse_times(psi, a_c - exp_jacobian_rate_term(psi, psi_d));
    // E = Exp(gψ), g = 2u(1 − u).
    const T g = T(2) * u * (T(1) - u), g_d = T(2) - T(4) * u, g_dd(-4);
    const Vec3<T> e = g * psi;
    const Vec3<T> e_d = g_d * psi + g * psi_d;
    const Vec3<T> e_dd = g_dd * psi + T(2) * g_d * psi_d + g * psi_dd;
    const Vec3<T> w_e = exp_jacobian_times(e, e_d);
    const Vec3<T> a_e = exp_jacobian_times(e, e_dd) + exp_jacobian_rate_term(e, e_d);
    // p = A ⊗ E; its rotation as interpolate.hpp's squad computes it: slerp(A, B, g).
    const Vec3<T> phi_in_e = rotate(conjugate(exp_rotation_vector(e)), phi);
    return {slerp(a, b, g, SlerpPath::as_given), phi_in_e + w_e, a_e + cross(phi_in_e, w_e)};
}

/// Differentiates squad(q1, q2, s1, s2, u) exactly (see the file comment). Preconditions: unit
/// inputs, q1·q2 ≥ 0 (hemisphere-aligned keys), the control points within a quarter turn of
/// their keys (so that the geodesic from A(u) to B(u) stays short of 2π).
template<Scalar T>
inline SquadPieceDerivatives<T> squad_piece_derivatives(const Quat<T>& q1, const Quat<T>& q2,
                                                        const Quat<T>& s1, const Quat<T>& s2,
                                                        const T& u) {
    return squad_piece_derivatives(SlerpPiece<T>(q1, q2), SlerpPiece<T>(s1, s2),
                                   geodesic_rotation_vector_between(q1, q2),
                                   geodesic_rotation_vector_between(s1, s2), u);
}

} // namespace detail
} // namespace orient
