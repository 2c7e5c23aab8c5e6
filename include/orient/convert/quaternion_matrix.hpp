// orient/convert/quaternion_matrix.hpp: unit quaternion ⇄ 3×3 and 4×4 rotation matrices.
//
// Column vectors (v' = R v), m(r, c) = row r, column c; the matrix of q rotates vectors exactly as
// rotate(q, v) does.
#pragma once

#include "../batch/always_inline.hpp"
#include "../batch/multiply_add.hpp"
#include "../batch/select.hpp"
#include "../detail/matrix_quat_lanes.hpp"
#include "../detail/quat_matrix_lanes.hpp"
#include "../matrix.hpp"
#include "../quaternion.hpp"

namespace orient {
namespace detail {

/// The sign (±1) that `canonical` multiplies q by: −1 when w < 0, or w = 0 and the first non-zero
/// of x, y, z is negative. Branch-free (selects only), for the branch-free to_quat(Mat3) (the
/// scalar canonical keeps its branches, which the compiler if-converts where that pays).
/// The first non-zero of w, x, y, z is taken by three selects (each replacing a zero, +0 or −0,
/// by the next component) and its sign tested once: four comparisons where testing each
/// component for < 0 and == 0 and combining the answers takes seven and six logical operations.
/// The same sign for every input: a NaN met before any non-zero component is not < 0, as it is
/// neither < 0 nor == 0 in the combined form; −0 counts as zero in both.
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE T canonical_sign(const T& x, const T& y, const T& z, const T& w) {
    using batch::detail::select;
    const T zero(0);
    T first = select(y == zero, z, y);
    first = select(x == zero, first, x);
    first = select(w == zero, first, w);
    return select(first < zero, T(-1), T(1));
}

/// The largest-component candidate of a rotation matrix given by its nine elements (row by row),
/// before the sign rule: 4·q_k·q with q_k the largest of q's components (so its k-th component,
/// 4·q_k², is the positive one). Written without branches (all four candidates are formed and
/// one is selected), so the scalar to_quat and the batch kernels share it: the choice is the one
/// of Shepperd's method, in this order: w (trace ≥ every diagonal element), x (m00 ≥ m11, m22),
/// y (m11 ≥ m22), z.
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE Quat<T>
matrix_quat_candidate_unsigned(const T& m00, const T& m01, const T& m02, const T& m10, const T& m11,
                               const T& m12, const T& m20, const T& m21, const T& m22) {
    using batch::detail::select;
    const T one(1);
    const T tr = m00 + m11 + m22;
    const bool t0 = tr >= m00, t1 = tr >= m11, t2 = tr >= m22;
    const bool a01 = m00 >= m11, a02 = m00 >= m22, a12 = m11 >= m22;
    const bool c0 = t0 & t1 & t2;
    const bool c1 = !c0 & a01 & a02;
    const bool c2 = !c0 & !c1 & a12;
    const T d21 = m21 - m12, d02 = m02 - m20, d10 = m10 - m01;
    const T s01 = m01 + m10, s02 = m02 + m20, s12 = m12 + m21;
    const T dx = one + m00 - m11 - m22, dy = one - m00 + m11 - m22, dz = one - m00 - m11 + m22;
    T x = s02, y = s12, z = dz, w = d10; // the last case
    x = select(c2, s01, x), y = select(c2, dy, y), z = select(c2, s12, z), w = select(c2, d02, w);
    x = select(c1, dx, x), y = select(c1, s01, y), z = select(c1, s02, z), w = select(c1, d21, w);
    x = select(c0, d21, x), y = select(c0, d02, y), z = select(c0, d10, z);
    w = select(c0, one + tr, w);
    return Quat<T>::from_xyzw(x, y, z, w);
}

/// to_quat(Mat3) for the candidate v when its w is 0 (a turn by π: the sign is the tie-break of
/// `canonical`) or |v|² is not safe (NaN, huge or tiny elements): the sign of canonical_sign,
/// then the reciprocal norm when |v|² is safe and the scale-safe normalize otherwise.
template<Scalar T>
ORIENT_COLD Quat<T> matrix_quat_rare(const Quat<T>& candidate) {
    using std::sqrt;
    const T sign = canonical_sign(candidate.x, candidate.y, candidate.z, candidate.w);
    const Quat<T> v = candidate * sign;
    const T n2 = dot(v, v);
    if (squared_norm_is_safe(n2)) return v * (T(1) / sqrt(n2));
    return normalize(v);
}

} // namespace detail

namespace detail {

/// Half-width of the band |n2 − 1| ≤ w in which to_mat3 takes 2/n2 as 2(2 − n2): the neglected
/// term is 2(n2 − 1)²/n2 ≈ 2·(n2 − 1)², below ε/8 relative, and 2 − n2 is exact (Sterbenz), so
/// there the factor is even closer to 2/n2 than the rounded division. w = 2^−⌊(p + 3)/2⌋ for p
/// digits: 2^−13 in float, 2^−28 in double. 0 for non-built-in types (always the division).
template<Scalar T>
inline T near_unit_half_width() {
    if constexpr (std::is_floating_point_v<T>) {
        constexpr T w = power_of_two<T>(-((std::numeric_limits<T>::digits + 3) / 2));
        return w;
    } else {
        return T(0);
    }
}

/// |q|² as the rotation matrix takes it (shared with the batch kernel, so that both round it
/// alike): squared_norm, the sum in order. (Summed in pairs it is shorter on the critical path,
/// but measured no faster, and the order changes which matrices round best: the accuracy
/// program's worst case for random quaternions in double went from 1.01 ε to 1.26 ε.)
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE T matrix_squared_norm(const Quat<T>& q) {
    return squared_norm(q);
}

/// The factor 2/|q|² taken as 2(2 − n2) near n2 = 1, written (−2)·n2 + 4: the same number
/// fused or not (2·n2 is exact, and rounding commutes with the factor 2), one operation where
/// the target has FMA.
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE T near_unit_matrix_scale(const T& n2) {
    return batch::detail::multiply_add(T(-2), n2, T(4));
}

/// The rotation matrix of q from s = 2/|q|² (the homogeneous form): the products of q's
/// components are formed first and scaled by s last (m01 = s·(xy − wz), m00 = 1 − s·(yy + zz)),
/// so that they need not wait for s. Each "a·b + c" is batch::detail::multiply_add: fused on
/// targets with FMA (x86-64 with -mfma, ARMv8), for float and double, where it is half the
/// instructions and rounds once where the plain form rounds twice; two roundings elsewhere
/// (README, "Floating-point contraction"). The scalar to_mat3, its SIMD lanes
/// (orient/detail/quat_matrix_lanes.hpp) and the batch kernel all take this form, so they give
/// the same bits on any one target.
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE Mat3<T> quat_matrix_scaled(const Quat<T>& q, const T& s) {
    constexpr auto fma = batch::detail::multiply_add<T>;
    const T x = q.x, y = q.y, z = q.z, w = q.w;
    const T wx = w * x, wy = w * y, wz = w * z;
    return Mat3<T>::from_rows(
        fma(-s, fma(y, y, z * z), T(1)), s * fma(x, y, -wz), s * fma(x, z, wy), //
        s * fma(x, y, wz), fma(-s, fma(x, x, z * z), T(1)), s * fma(y, z, -wx), //
        s * fma(x, z, -wy), s * fma(y, z, wx), fma(-s, x * x + y * y, T(1)));
}

} // namespace detail

namespace detail {
/// to_mat3 away from |q|² = 1 (beyond near_unit_half_width; every |q|² for non-built-in types):
/// s = 2/|q|², or, when |q|² over- or underflows (|q| beyond about 1e±150 in double), the same
/// rotation from q scaled by its largest component (then |q|² is in [1, 4]). NaN entries for NaN
/// or infinite q. Out of line, so that to_mat3's common path inlines.
template<Scalar T>
ORIENT_COLD Mat3<T> to_mat3_general(const Quat<T>& q);
} // namespace detail

/// The rotation matrix of q. Accurate for slightly non-unit q too: it uses the homogeneous form
/// with s = 2/|q|², so the result is the matrix of q/|q| (orthonormal to rounding), not a scaled
/// or skewed one. For |q|² within detail::near_unit_half_width of 1 (every unit quaternion to
/// rounding, and far beyond) s is 2(2 − |q|²) = 4 − 2|q|², which is 2/|q|² to below ε/8, with no
/// division; other |q|² take detail::to_mat3_general (the division, out of line).
/// Any scale: huge or tiny q (|q|² over- or underflowing) is rescaled first.
/// float (SSE) and double (AVX2) compute the common case in SIMD lanes, the same numbers
/// (detail::QuatMatrixLanes).
/// Precondition: q ≠ 0 and finite (NaN entries otherwise).
template<Scalar T>
inline Mat3<T> to_mat3(const Quat<T>& q) {
    using std::abs;
    if constexpr (detail::quat_matrix_lanes_available<T>) {
        // The same numbers in SIMD lanes (orient/detail/quat_matrix_lanes.hpp).
        const detail::QuatMatrixLanes<T> lanes(q);
        if (abs(lanes.n2 - T(1)) <= detail::near_unit_half_width<T>()) [[likely]]
            return lanes.matrix(detail::near_unit_matrix_scale(lanes.n2));
        return detail::to_mat3_general(q);
    } else {
        const T n2 = detail::matrix_squared_norm(q);
        if (abs(n2 - T(1)) <= detail::near_unit_half_width<T>()) [[likely]]
            return detail::quat_matrix_scaled(q, detail::near_unit_matrix_scale(n2));
        return detail::to_mat3_general(q);
    }
}

namespace detail {
template<Scalar T>
ORIENT_COLD Mat3<T> to_mat3_general(const Quat<T>& q) {
    const T n2 = matrix_squared_norm(q);
    if (!squared_norm_is_safe(n2) && is_finite(q) && max_abs(q) > T(0))
        return to_mat3(q / max_abs(q));
    return quat_matrix_scaled(q, T(2) / n2);
}
} // namespace detail

/// The homogeneous 4×4 matrix of q with zero translation.
template<Scalar T>
inline Mat4<T> to_mat4(const Quat<T>& q) {
    return Mat4<T>::from_linear(to_mat3(q));
}

namespace detail {
/// to_quat(Mat3) as scalar code for every type: the branch-free candidate, normalised by one
/// reciprocal 1/|v|. detail::matrix_quat_lanes (orient/detail/matrix_quat_lanes.hpp) gives the
/// same bits for float (SSE2, every x86-64 target) and double (AVX2).
template<Scalar T>
inline Quat<T> matrix_quat_scalar(const Mat3<T>& m) {
    using std::sqrt;
    const Quat<T> v = matrix_quat_candidate_unsigned(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1),
                                                     m(1, 2), m(2, 0), m(2, 1), m(2, 2));
    // |v|² is in [1, 16] for a rotation: normalised by one reciprocal 1/|v| (a common factor, so
    // the rotation is as accurate as with x/|v|, one rounding per component), its sign the one
    // that makes w > 0. w = 0 (the tie-break of `canonical`) and anything else (NaN, huge or tiny
    // elements) go through matrix_quat_rare.
    const T n2 = dot(v, v);
    if (squared_norm_is_safe(n2) && v.w != T(0)) [[likely]] {
        // A plain condition, which the compiler turns into a floating-point blend: the bit-mask
        // select would take the factor through the integer registers, on the critical path.
        const T f = T(1) / sqrt(n2);
        return v * (v.w < T(0) ? -f : f);
    }
    return matrix_quat_rare(v);
}
} // namespace detail

/// The unit quaternion (w ≥ 0, tie-break of `canonical`) of a rotation matrix, by the
/// largest-component method (Shepperd 1978) in Markley's normalised form: of w², x², y², z², the
/// largest is read from the diagonal, the other three from off-diagonal sums and differences,
/// and the 4-vector is normalised; nothing is divided by a small number, so it is accurate near
/// 180° where the lecture's `x = (m23 − m32)/4w` fails. float and double compute it in SIMD
/// registers where the target has SSE2 / AVX2 (detail::matrix_quat_lanes, the same numbers as
/// detail::matrix_quat_scalar).
/// Precondition: m is a rotation (orthonormal, det +1). For other matrices the result is the
/// quaternion of some nearby rotation, not the nearest; use `nearest_rotation`
/// (orient/toolkit/nearest_rotation.hpp) or
/// `checked::to_quat` for matrices that are not rotations to rounding.
template<Scalar T>
inline Quat<T> to_quat(const Mat3<T>& m) {
    if constexpr (detail::matrix_quat_lanes_available<T>)
        return detail::matrix_quat_lanes(m);
    else
        return detail::matrix_quat_scalar(m);
}

/// The quaternion of a 4×4 matrix's rotation block. Precondition: the upper-left 3×3 is a
/// rotation; the translation column and the bottom row are ignored.
template<Scalar T>
inline Quat<T> to_quat(const Mat4<T>& m) {
    return to_quat(m.linear());
}

} // namespace orient
