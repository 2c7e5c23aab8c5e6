// orient/track/spline.hpp: the C² rotation spline (angular velocity and acceleration continuous),
// the construction of scipy's RotationSpline (N. Mayorov, "Smooth attitude interpolation"),
// reimplemented here from the equations below.
//
// The curve. On interval i (keys q_i, q_{i+1}, h_i = t_{i+1} − t_i, θ_i = rotation vector of
// q_i⁻¹ q_{i+1}, |θ_i| ≤ π for hemisphere-aligned keys):
//   q(t) = q_i ⊗ Exp(r_i(τ)),  τ = t − t_i,  r_i cubic with r_i(0) = 0, r_i(h_i) = θ_i,
//   r_i′(0) = ω_i, r_i′(h_i) = J⁻¹(θ_i) ω_{i+1},
// where ω_i is the body-frame angular velocity at key i (J is the right Jacobian of Exp, see
// ../exp_map_jacobians.hpp; at r = 0 it is I). So the body angular velocity J(r)r′ is continuous
// by construction, and q passes through every key.
//
// The system. Angular acceleration α = J(r) r″ + n(r, r′) must agree at each interior key i
// (end of interval i−1, start of interval i). With J(θ)θ = θ and J(θ)J⁻¹(θ) = I this reads
//   (2/h_{i−1}) J(θ_{i−1}) ω_{i−1} + 4(1/h_{i−1} + 1/h_i) ω_i + (2/h_i) J⁻¹(θ_i) ω_{i+1}
//       = 6(θ_{i−1}/h_{i−1}² + θ_i/h_i²) − n(θ_{i−1}, J⁻¹(θ_{i−1}) ω_i),
// for i = 1 … N−2: block tridiagonal in the unknown ω_1 … ω_{N−2} (3×3 blocks), nonlinear only
// through n. The end velocities are fixed to the chord rates (scipy's choice):
// ω_0 = θ_0/h_0, ω_{N−1} = θ_{N−2}/h_{N−2}.
//
// The solve. Write the system as M ω + n(ω) = b, M the constant block-tridiagonal matrix, n the
// nonlinear terms, each of which depends on one unknown only (row i on ω_i). Newton's method (the
// default) solves (M + G) ω_new = b − n(ω) + G ω with G = ∂n/∂ω (block diagonal, so M + G stays
// block tridiagonal); `SplineSolveMethod::fixed_point` takes G = 0 (scipy's RotationSpline
// iteration: linear convergence, which on keys nearly half a turn apart at strongly uneven times
// can take thousands of iterations or stall). Each step is one block Thomas solve (block LU
// without pivoting: the matrix is block diagonally dominant, since ‖J‖ ≤ 1 and ‖J⁻¹‖ ≤ π/2 for
// |θ| ≤ π make each off-diagonal block row sum at most 2/h_{i−1} + π/h_i < 4(1/h_{i−1} + 1/h_i),
// while G is small where the rates are moderate). The start is the chord rates ω_i = θ_i/h_i.
// It stops when the largest change of any rate component is at most `tolerance` times the largest
// rate component (a track with no motion converges at once). Measured (tests/track_test.cpp):
// on 200 random splines with turns up to 3.1 rad between keys and neighbouring intervals up to 100×
// apart, Newton converged on all in at most 13 iterations; the fixed point, given 100, failed on 8.
//
// Frames: the rates ω_i and J(r)r′ are body-frame (Rᵀ Ṙ = [ω]× for R = R_i Exp(r)); so are the
// values scipy's RotationSpline returns for `spline(t, 1)` and `spline(t, 2)` (its
// `_rotvec_dot_to_angular_rate_matrix` is this J). RotationTrack returns world-frame values and
// gives the body-frame ones through TrackSample::body_angular_velocity / _acceleration.
//
// Non-convergence is reported, never hidden: the SplineSolveReport says whether the last change
// was within the tolerance, after how many iterations, and what that change was; RotationTrack
// throws invalid_input for an unconverged spline unless told to keep it (OnNonConvergence::keep).
// (scipy stops after 10 fixed-point iterations and says nothing.)
#pragma once

#include "../exp_map_jacobians.hpp"
#include "../quaternion.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace orient {

/// How the C² spline's angular-rate iteration went (see spline.hpp).
template<Scalar T>
struct SplineSolveReport {
    bool converged = true;     ///< the last change was within the tolerance
    int iterations = 0;        ///< solves done (0 for fewer than 3 keys: nothing to solve)
    T last_relative_change{0}; ///< max |Δω| / max |ω| of the last iteration
    T tolerance{0};            ///< the tolerance it was held to
};

/// How the spline's nonlinear block-tridiagonal system is solved.
enum class SplineSolveMethod {
    newton,      ///< Newton's method (the default): quadratic convergence
    fixed_point, ///< re-solve with n at the last rates (scipy's RotationSpline): linear convergence
};

/// Parameters of the spline's iteration.
template<Scalar T>
struct SplineSolveOptions {
    SplineSolveMethod method = SplineSolveMethod::newton;
    int max_iterations = 100;
    /// Relative tolerance on the rates; 0 means the default 64·ε (about 1.4e-14 in double).
    T tolerance{0};
};

namespace detail {

/// 3×3 inverse by cofactors. Precondition: non-singular (the spline's pivots are diagonally
/// dominant, see the file comment).
template<Scalar T>
inline Mat3<T> inverse_3x3(const Mat3<T>& a) {
    const Vec3<T> c0 = a.col(0), c1 = a.col(1), c2 = a.col(2);
    const Vec3<T> r0 = cross(c1, c2), r1 = cross(c2, c0), r2 = cross(c0, c1);
    const T det = dot(c0, r0);
    return Mat3<T>::from_rows(r0.x, r0.y, r0.z, r1.x, r1.y, r1.z, r2.x, r2.y, r2.z) * (T(1) / det);
}

/// The solved C² spline: per interval, the relative rotation vector θ_i, the start rate ω_i and
/// the end rate of r, J⁻¹(θ_i) ω_{i+1}.
template<Scalar T>
struct SplineRates {
    std::vector<Vec3<T>> theta;      // N−1
    std::vector<Vec3<T>> start_rate; // N−1: r_i′(0) = ω_i
    std::vector<Vec3<T>> end_rate;   // N−1: r_i′(h_i)
    SplineSolveReport<T> report;
};

/// Solves the spline's angular rates (file comment). keys: unit, hemisphere-aligned, N ≥ 2;
/// times strictly increasing.
template<Scalar T>
inline SplineRates<T> solve_spline_rates(const std::vector<T>& times,
                                         const std::vector<Quat<T>>& keys,
                                         const SplineSolveOptions<T>& options) {
    using std::abs;
    const std::size_t n_keys = keys.size(), n_int = n_keys - 1;
    SplineRates<T> s;
    s.report.tolerance = options.tolerance > T(0) ? options.tolerance : T(64) * epsilon<T>();
    std::vector<T> h(n_int);
    std::vector<Vec3<T>> rate(n_keys); // body angular velocity at each key
    s.theta.resize(n_int);
    for (std::size_t i = 0; i < n_int; ++i) {
        h[i] = times[i + 1] - times[i];
        // Repeated keys (a held pose) turn by exactly 0, not by the rounding of q⁻¹q.
        if (!(keys[i] == keys[i + 1]))
            s.theta[i] = orient::log(conjugate(keys[i]) * keys[i + 1]).vec() * T(2);
        rate[i] = s.theta[i] / h[i];
    }
    rate[n_keys - 1] = s.theta[n_int - 1] / h[n_int - 1];
    std::vector<Mat3<T>> jinv(n_int);
    for (std::size_t i = 0; i < n_int; ++i)
        jinv[i] = exp_jacobian_inverse_matrix(s.theta[i]);

    if (n_keys >= 3) {
        // Unknowns ω_1 … ω_m, m = N − 2; row j (0-based) is key j + 1.
        const std::size_t m = n_keys - 2;
        std::vector<Mat3<T>> lower(m), upper(m), pivot_inverse(m), c_prime(m);
        std::vector<Vec3<T>> b0(m);
        for (std::size_t j = 0; j < m; ++j) {
            const std::size_t i = j + 1;
            lower[j] = exp_jacobian_matrix(s.theta[i - 1]) * (T(2) / h[i - 1]);
            upper[j] = jinv[i] * (T(2) / h[i]);
            b0[j] = T(6) * (s.theta[i - 1] / (h[i - 1] * h[i - 1]) + s.theta[i] / (h[i] * h[i]));
        }
        b0[0] -= lower[0] * rate[0];
        b0[m - 1] -= upper[m - 1] * rate[n_keys - 1];
        std::vector<Vec3<T>> y(m), nonlinear(m);
        std::vector<Mat3<T>> slope(m); // ∂n/∂ω_i of each row (Newton), 0 for the fixed point
        for (int it = 1; it <= options.max_iterations; ++it) {
            for (std::size_t j = 0; j < m; ++j) {
                const std::size_t i = j + 1;
                const Vec3<T> v = jinv[i - 1] * rate[i];
                nonlinear[j] = exp_jacobian_rate_term(s.theta[i - 1], v);
                if (options.method == SplineSolveMethod::newton)
                    slope[j] = exp_jacobian_rate_term_slope(s.theta[i - 1], v) * jinv[i - 1];
            }
            // Block Thomas: S_j = D_j + G_j − L_j C′_{j−1}, C′_j = S_j⁻¹ U_j, forward, back.
            for (std::size_t j = 0; j < m; ++j) {
                const std::size_t i = j + 1;
                Mat3<T> pivot =
                    Mat3<T>::identity() * (T(4) * (T(1) / h[i - 1] + T(1) / h[i])) + slope[j];
                Vec3<T> rhs = b0[j] - nonlinear[j] + slope[j] * rate[i];
                if (j > 0) {
                    pivot = pivot - lower[j] * c_prime[j - 1];
                    rhs -= lower[j] * y[j - 1];
                }
                pivot_inverse[j] = inverse_3x3(pivot);
                c_prime[j] = pivot_inverse[j] * upper[j];
                y[j] = pivot_inverse[j] * rhs;
            }
            for (std::size_t j = m; j-- > 0;)
                if (j + 1 < m) y[j] -= c_prime[j] * y[j + 1];
            T change(0), scale(0);
            bool rates_finite = true; // std::max below would skip a NaN
            for (std::size_t j = 0; j < m; ++j) {
                rates_finite = rates_finite && is_finite(y[j]);
                const Vec3<T> d = y[j] - rate[j + 1];
                change = std::max(change, max_abs(d));
                scale = std::max(scale, max_abs(y[j]));
                rate[j + 1] = y[j];
            }
            for (std::size_t i : {std::size_t(0), n_keys - 1})
                scale = std::max(scale, max_abs(rate[i]));
            s.report.iterations = it;
            s.report.last_relative_change = scale > T(0) ? change / scale : change;
            const bool finite = rates_finite && is_finite(change) && is_finite(scale);
            s.report.converged = finite && change <= s.report.tolerance * scale;
            if (s.report.converged || !finite) break;
        }
    }
    s.start_rate.resize(n_int);
    s.end_rate.resize(n_int);
    for (std::size_t i = 0; i < n_int; ++i) {
        s.start_rate[i] = rate[i];
        s.end_rate[i] = jinv[i] * rate[i + 1];
    }
    return s;
}

/// r(τ), r′(τ), r″(τ) of the cubic on one interval: r(0) = 0, r(h) = θ, r′(0) = v0, r′(h) = v1.
template<Scalar T>
struct SplinePiecePoint {
    Vec3<T> r, r_d, r_dd;
};

/// The cubic of one interval in the power basis, r(τ) = c1 τ + c2 τ² + c3 τ³ (c1 = v0): the part
/// of spline_piece_point that does not depend on τ, computed once per interval by RotationTrack.
template<Scalar T>
struct SplinePieceCoefficients {
    Vec3<T> c1, c2, c3;
};

template<Scalar T>
inline SplinePieceCoefficients<T> spline_piece_coefficients(const Vec3<T>& theta, const Vec3<T>& v0,
                                                            const Vec3<T>& v1, const T& h) {
    return {v0, (T(3) * theta - T(2) * h * v0 - h * v1) / (h * h),
            (T(-2) * theta + h * v0 + h * v1) / (h * h * h)};
}

/// r, r′, r″ at τ from the interval's coefficients.
template<Scalar T>
inline SplinePiecePoint<T> spline_piece_point(const SplinePieceCoefficients<T>& c, const T& tau) {
    return {((c.c3 * tau + c.c2) * tau + c.c1) * tau,
            (T(3) * c.c3 * tau + T(2) * c.c2) * tau + c.c1, T(6) * c.c3 * tau + T(2) * c.c2};
}

/// r at τ only (the rotation without its derivatives): the first member of spline_piece_point.
template<Scalar T>
inline Vec3<T> spline_piece_position(const SplinePieceCoefficients<T>& c, const T& tau) {
    return ((c.c3 * tau + c.c2) * tau + c.c1) * tau;
}

template<Scalar T>
inline SplinePiecePoint<T> spline_piece_point(const Vec3<T>& theta, const Vec3<T>& v0,
                                              const Vec3<T>& v1, const T& h, const T& tau) {
    return spline_piece_point(spline_piece_coefficients(theta, v0, v1, h), tau);
}

} // namespace detail
} // namespace orient
