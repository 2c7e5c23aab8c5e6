// orient/batch/rotate.hpp: rotating arrays of vectors, by one rotation or by one rotation each.
//
// Convention: rotate(q, v) = q ⊗ (v, 0) ⊗ q*, active rotation of column vectors (orient/
// quaternion.hpp). Precondition: unit quaternions (a non-unit q scales by |q|², as the scalar
// rotate does).
// - Many vectors by one rotation: q's matrix (to_mat3, built once per call) times each vector,
//   9 multiplications and 6 additions per vector; within a few ε of the scalar rotate (another
//   formula, so not bit for bit), measured in tests/batch_test.cpp.
// - Many by many: the scalar rotate's formula v + 2w(u×v) + 2u×(u×v) element by element, equal
//   to the scalar rotate bit for bit (up to FMA contraction, see orient/batch/product.hpp).
// Every array of a call has the same length (invalid_input otherwise); `out` may be `v` exactly
// (in place), and must not overlap it otherwise. Large outputs are written with non-temporal
// stores unless the policy says otherwise (batch::stores, orient/batch/streaming_stores.hpp).
#pragma once

#include "../convert/quaternion_matrix.hpp"
#include "loop.hpp"
#include "soa.hpp"
#include "streaming_stores.hpp"

ORIENT_BATCH_DIAGNOSTICS_BEGIN

namespace orient::batch {

/// out[i] = rotate(q, v[i]) for one unit q.
template<Scalar T>
inline void rotate(const Quat<T>& q, std::type_identity_t<std::span<const Vec3<T>>> v,
                   std::span<Vec3<T>> out, const parallel& policy = parallel()) {
    detail::check_sizes("rotate", v.size(), out.size());
    const Mat3<T> m = to_mat3(q);
    const Vec3<T>* pv = v.data();
    Vec3<T>* po = out.data();
    const bool stream =
        detail::streams_output(policy, out.size_bytes(), detail::writes_in_place(po, pv));
    detail::run_writing(
        policy, v.size(), detail::cheap_elements_per_thread, stream,
        [=](std::size_t first, std::size_t count, Vec3<T>* o) {
            const Vec3<T>* fv = pv + first;
            detail::for_each_index(count,
                                   [&](std::size_t i) ORIENT_BATCH_LOOP_BODY { o[i] = m * fv[i]; });
        },
        po);
}

/// out[i] = rotate(q[i], v[i]).
template<Scalar T>
inline void rotate(std::type_identity_t<std::span<const Quat<T>>> q,
                   std::type_identity_t<std::span<const Vec3<T>>> v, std::span<Vec3<T>> out,
                   const parallel& policy = parallel()) {
    detail::check_sizes("rotate", q.size(), v.size());
    detail::check_sizes("rotate", q.size(), out.size());
    const Quat<T>* pq = q.data();
    const Vec3<T>* pv = v.data();
    Vec3<T>* po = out.data();
    const bool stream =
        detail::streams_output(policy, out.size_bytes(), detail::writes_in_place(po, pv));
    detail::run_writing(
        policy, q.size(), detail::cheap_elements_per_thread, stream,
        [=](std::size_t first, std::size_t count, Vec3<T>* o) {
            const Quat<T>* fq = pq + first;
            const Vec3<T>* fv = pv + first;
            detail::for_each_index(count, [&](std::size_t i) ORIENT_BATCH_LOOP_BODY {
                o[i] = orient::rotate(fq[i], fv[i]);
            });
        },
        po);
}

/// out[i] = rotate(q, v[i]) for one unit q, structure of arrays.
template<Scalar T>
inline void rotate(const Quat<T>& q, std::type_identity_t<Vec3SoA<const T>> v,
                   const Vec3SoA<T>& out, const parallel& policy = parallel()) {
    detail::check_sizes("rotate", v.size(), out.size());
    const Mat3<T> m = to_mat3(q);
    const T *vx = v.x.data(), *vy = v.y.data(), *vz = v.z.data();
    T *ox = out.x.data(), *oy = out.y.data(), *oz = out.z.data();
    const bool stream =
        detail::streams_output(policy, 3 * out.x.size_bytes(), detail::writes_in_place(ox, vx));
    detail::run_writing(
        policy, v.size(), detail::cheap_elements_per_thread, stream,
        [=](std::size_t f, std::size_t count, T* rx, T* ry, T* rz) {
            // Inputs from element f, so that every array of the loop takes the same index.
            const T *fvx = vx + f, *fvy = vy + f, *fvz = vz + f;
            detail::for_each_index(count, [&](std::size_t i) ORIENT_BATCH_LOOP_BODY {
                const Vec3<T> r = m * Vec3<T>{fvx[i], fvy[i], fvz[i]};
                rx[i] = r.x, ry[i] = r.y, rz[i] = r.z;
            });
        },
        ox, oy, oz);
}

/// out[i] = rotate(q[i], v[i]), structure of arrays.
template<Scalar T>
inline void rotate(std::type_identity_t<QuatSoA<const T>> q,
                   std::type_identity_t<Vec3SoA<const T>> v, const Vec3SoA<T>& out,
                   const parallel& policy = parallel()) {
    detail::check_sizes("rotate", q.size(), v.size());
    detail::check_sizes("rotate", q.size(), out.size());
    const T *qx = q.x.data(), *qy = q.y.data(), *qz = q.z.data(), *qw = q.w.data();
    const T *vx = v.x.data(), *vy = v.y.data(), *vz = v.z.data();
    T *ox = out.x.data(), *oy = out.y.data(), *oz = out.z.data();
    const bool stream =
        detail::streams_output(policy, 3 * out.x.size_bytes(), detail::writes_in_place(ox, vx));
    detail::run_writing(
        policy, q.size(), detail::cheap_elements_per_thread, stream,
        [=](std::size_t f, std::size_t count, T* rx, T* ry, T* rz) {
            const T *fqx = qx + f, *fqy = qy + f, *fqz = qz + f, *fqw = qw + f;
            const T *fvx = vx + f, *fvy = vy + f, *fvz = vz + f;
            detail::for_each_index(count, [&](std::size_t i) ORIENT_BATCH_LOOP_BODY {
                const Vec3<T> r = orient::rotate(Quat<T>::from_xyzw(fqx[i], fqy[i], fqz[i], fqw[i]),
                                                 Vec3<T>{fvx[i], fvy[i], fvz[i]});
                rx[i] = r.x, ry[i] = r.y, rz[i] = r.z;
            });
        },
        ox, oy, oz);
}

} // namespace orient::batch

ORIENT_BATCH_DIAGNOSTICS_END
