// orient/batch/quaternion_matrix.hpp: arrays of unit quaternions ⇄ arrays of 3×3 rotation
// matrices.
//
// Conventions as orient/convert/quaternion_matrix.hpp: column vectors, m(r, c) = row r, column c;
// quaternions out have w ≥ 0 (the tie-break of `canonical` at w = 0).
// - to_mat3: the scalar to_mat3's formula element by element (homogeneous, s = 2/|q|², taken as
//   2(2 − |q|²) near |q| = 1), its branch replaced by a select: equal to it bit for bit (up to FMA
//   contraction, see orient/batch/product.hpp).
// - to_quat: the scalar to_quat's own branch-free candidate (the largest component chosen by
//   selects, a branchless canonical sign), normalised by the branch-free 1/√ of
//   orient/batch/inverse_sqrt.hpp instead of 1/sqrt: the same quaternion up to that factor's
//   rounding, within about 1.5 ulp per component of the scalar to_quat. Precondition: rotation
//   matrices (for others, as the scalar: the quaternion of some nearby rotation; NaN in gives NaN
//   out).
// Arrays of structures go through blocks of component arrays (orient/batch/blocks.hpp), so both
// layouts run the same vectorised loop. Every array of a call has the same length (invalid_input
// otherwise). Large outputs are written with non-temporal stores unless the policy says otherwise
// (batch::stores, orient/batch/streaming_stores.hpp).
#pragma once

#include "../convert/quaternion_matrix.hpp"
#include "always_inline.hpp"
#include "blocks.hpp"
#include "inverse_sqrt.hpp"
#include "loop.hpp"
#include "select.hpp"
#include "soa.hpp"
#include "streaming_stores.hpp"

#include <tuple>

ORIENT_BATCH_DIAGNOSTICS_BEGIN

namespace orient::batch {
namespace detail {

/// The scalar to_mat3 without its branch: both factors 2(2 − |q|²) and 2/|q|² are computed and
/// the one to_mat3 takes is selected, so the loop vectorises and the result is the same.
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE Mat3<T> quat_to_matrix(const Quat<T>& q) {
    using std::abs;
    const T n2 = orient::detail::matrix_squared_norm(q);
    const bool near_unit = abs(n2 - T(1)) <= orient::detail::near_unit_half_width<T>();
    const T s = select(near_unit, orient::detail::near_unit_matrix_scale(n2), T(2) / n2);
    return orient::detail::quat_matrix_scaled(q, s);
}

/// The unit quaternion of a rotation matrix from its nine elements (row by row): the scalar
/// to_quat's branch-free candidate (orient/convert/quaternion_matrix.hpp), normalised by the
/// branch-free 1/√, with no fallback for elements outside the safe range, and made canonical by
/// the sign of `canonical` (branch-free) folded into that factor: v·(±f) is (±v)·f exactly, and
/// |v|² is that of ±v, so one multiplication per component does both.
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE Quat<T> matrix_to_quat(const T& m00, const T& m01, const T& m02,
                                                  const T& m10, const T& m11, const T& m12,
                                                  const T& m20, const T& m21, const T& m22) {
    const Quat<T> v =
        orient::detail::matrix_quat_candidate_unsigned(m00, m01, m02, m10, m11, m12, m20, m21, m22);
    const T f = inverse_sqrt(dot(v, v)) * orient::detail::canonical_sign(v.x, v.y, v.z, v.w);
    return v * f;
}

/// to_mat3 of the quaternions (qx[i], qy[i], qz[i] | qw[i]), i in [0, n), into the nine element
/// arrays o[3r + c] (the loop of both layouts).
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE void to_mat3_components(const T* qx, const T* qy, const T* qz,
                                                   const T* qw, std::size_t n,
                                                   const std::array<T*, 9>& o) {
    T *o0 = o[0], *o1 = o[1], *o2 = o[2], *o3 = o[3], *o4 = o[4], *o5 = o[5], *o6 = o[6],
      *o7 = o[7], *o8 = o[8];
    detail::for_each_index(n, [&](std::size_t i) ORIENT_BATCH_LOOP_BODY {
        const Mat3<T> m = quat_to_matrix(Quat<T>::from_xyzw(qx[i], qy[i], qz[i], qw[i]));
        o0[i] = m(0, 0), o1[i] = m(0, 1), o2[i] = m(0, 2);
        o3[i] = m(1, 0), o4[i] = m(1, 1), o5[i] = m(1, 2);
        o6[i] = m(2, 0), o7[i] = m(2, 1), o8[i] = m(2, 2);
    });
}

/// to_quat of the matrices with elements a[3r + c][i], i in [0, n), into (ox, oy, oz | ow).
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE void to_quat_components(const std::array<const T*, 9>& a, std::size_t n,
                                                   T* ox, T* oy, T* oz, T* ow) {
    const T *a0 = a[0], *a1 = a[1], *a2 = a[2], *a3 = a[3], *a4 = a[4], *a5 = a[5], *a6 = a[6],
            *a7 = a[7], *a8 = a[8];
    detail::for_each_index(n, [&](std::size_t i) ORIENT_BATCH_LOOP_BODY {
        const Quat<T> q =
            matrix_to_quat(a0[i], a1[i], a2[i], a3[i], a4[i], a5[i], a6[i], a7[i], a8[i]);
        ox[i] = q.x, oy[i] = q.y, oz[i] = q.z, ow[i] = q.w;
    });
}

} // namespace detail

/// out[i] = to_mat3(q[i]). Precondition: q[i] non-zero and finite (NaN entries otherwise).
template<Scalar T>
inline void to_mat3(std::type_identity_t<std::span<const Quat<T>>> q, std::span<Mat3<T>> out,
                    const parallel& policy = parallel()) {
    detail::check_sizes("to_mat3", q.size(), out.size());
    const Quat<T>* pq = q.data();
    Mat3<T>* po = out.data();
    // Never in place (matrices from quaternions). Streamed by default since the matrices are
    // stored from SIMD registers (orient/batch/matrix_elements.hpp): N = 4,000,000, interleaved
    // runs, ms per call, ordinary stores → streamed: float 8.7 → 6.6, double 15.4 → 11.6 (with
    // the element-by-element stores it had been slower streamed: 2.46 → 3.06 ns per element).
    const bool stream = detail::streams_output(policy, out.size_bytes(), false);
    detail::run_writing(
        policy, q.size(), detail::cheap_elements_per_thread, stream,
        [=](std::size_t first, std::size_t n, Mat3<T>* r) {
            if constexpr (detail::blocked_aos<T>) {
                detail::QuatBlock<T> in;
                detail::Mat3Block<T> m;
                std::array<T*, 9> o;
                for (std::size_t k = 0; k < 9; ++k)
                    o[k] = m.m[k];
                detail::for_each_block(0, n, [&](std::size_t b, std::size_t count) {
                    in.load(pq + first + b, count);
                    detail::to_mat3_components<T>(in.x, in.y, in.z, in.w, count, o);
                    m.store(r + b, count);
                });
            } else {
                for (std::size_t i = 0; i < n; ++i)
                    r[i] = detail::quat_to_matrix(pq[first + i]);
            }
        },
        po);
}

/// out[i] = to_mat3(q[i]), structure of arrays.
template<Scalar T>
inline void to_mat3(std::type_identity_t<QuatSoA<const T>> q, const Mat3SoA<T>& out,
                    const parallel& policy = parallel()) {
    detail::check_sizes("to_mat3", q.size(), out.size());
    const T *qx = q.x.data(), *qy = q.y.data(), *qz = q.z.data(), *qw = q.w.data();
    std::array<T*, 9> o;
    for (std::size_t k = 0; k < 9; ++k)
        o[k] = out.m[k].data();
    // Not streamed by default: its nine output arrays measured slower streamed (N = 4,000,000
    // float: 1.36 → 1.47 ns per element).
    const bool stream = detail::streams_output(policy, 9 * out.m[0].size_bytes(), false, false);
    const auto kernel = [=](std::size_t f, std::size_t n, auto*... r) {
        detail::to_mat3_components<T>(qx + f, qy + f, qz + f, qw + f, n, std::array<T*, 9>{r...});
    };
    std::apply(
        [&](auto*... oc) {
            detail::run_writing(policy, q.size(), detail::cheap_elements_per_thread, stream, kernel,
                                oc...);
        },
        o);
}

/// out[i] = to_quat(m[i]) within about 1.5 ulp (w ≥ 0). Precondition: rotation matrices.
template<Scalar T>
inline void to_quat(std::type_identity_t<std::span<const Mat3<T>>> m, std::span<Quat<T>> out,
                    const parallel& policy = parallel()) {
    detail::check_sizes("to_quat", m.size(), out.size());
    const Mat3<T>* pm = m.data();
    Quat<T>* po = out.data();
    // The output is never in place (quaternions from matrices).
    const bool stream = detail::streams_output(policy, out.size_bytes(), false);
    detail::run_writing(
        policy, m.size(), detail::cheap_elements_per_thread, stream,
        [=](std::size_t first, std::size_t n, Quat<T>* r) {
            if constexpr (detail::blocked_aos<T>) {
                detail::Mat3Block<T> in;
                detail::QuatBlock<T> q;
                std::array<const T*, 9> a;
                for (std::size_t k = 0; k < 9; ++k)
                    a[k] = in.m[k];
                detail::for_each_block(0, n, [&](std::size_t b, std::size_t count) {
                    in.load(pm + first + b, count);
                    detail::to_quat_components<T>(a, count, q.x, q.y, q.z, q.w);
                    q.store(r + b, count);
                });
            } else {
                for (std::size_t i = 0; i < n; ++i) {
                    const Mat3<T>& a = pm[first + i];
                    r[i] = detail::matrix_to_quat(a(0, 0), a(0, 1), a(0, 2), a(1, 0), a(1, 1),
                                                  a(1, 2), a(2, 0), a(2, 1), a(2, 2));
                }
            }
        },
        po);
}

/// out[i] = to_quat(m[i]) within about 1.5 ulp (w ≥ 0), structure of arrays.
template<Scalar T>
inline void to_quat(std::type_identity_t<Mat3SoA<const T>> m, const QuatSoA<T>& out,
                    const parallel& policy = parallel()) {
    detail::check_sizes("to_quat", m.size(), out.size());
    std::array<const T*, 9> a;
    for (std::size_t k = 0; k < 9; ++k)
        a[k] = m.m[k].data();
    T *ox = out.x.data(), *oy = out.y.data(), *oz = out.z.data(), *ow = out.w.data();
    // Streamed by default in float only: in double it measured slower (N = 4,000,000, interleaved
    // runs, ns per element: 3.24 → 4.01; float 2.72 → 1.75; the array-of-structures form gains in
    // both, double 6.83 → 6.29), nearly compute-bound.
    const bool stream =
        detail::streams_output(policy, 4 * out.x.size_bytes(), false, !std::is_same_v<T, double>);
    detail::run_writing(
        policy, m.size(), detail::cheap_elements_per_thread, stream,
        [=](std::size_t f, std::size_t n, T* rx, T* ry, T* rz, T* rw) {
            std::array<const T*, 9> ab;
            for (std::size_t k = 0; k < 9; ++k)
                ab[k] = a[k] + f;
            detail::to_quat_components<T>(ab, n, rx, ry, rz, rw);
        },
        ox, oy, oz, ow);
}

} // namespace orient::batch

ORIENT_BATCH_DIAGNOSTICS_END
