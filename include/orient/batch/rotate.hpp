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
// (in place), and must not overlap it otherwise.
#pragma once

#include "../convert/quaternion_matrix.hpp"
#include "loop.hpp"
#include "soa.hpp"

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
    detail::run(policy, v.size(), [=](std::size_t begin, std::size_t end) {
        ORIENT_BATCH_INDEPENDENT
        for (std::size_t i = begin; i < end; ++i)
            po[i] = m * pv[i];
    });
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
    detail::run(policy, q.size(), [=](std::size_t begin, std::size_t end) {
        ORIENT_BATCH_INDEPENDENT
        for (std::size_t i = begin; i < end; ++i)
            po[i] = orient::rotate(pq[i], pv[i]);
    });
}

/// out[i] = rotate(q, v[i]) for one unit q, structure of arrays.
template<Scalar T>
inline void rotate(const Quat<T>& q, std::type_identity_t<Vec3SoA<const T>> v,
                   const Vec3SoA<T>& out, const parallel& policy = parallel()) {
    detail::check_sizes("rotate", v.size(), out.size());
    const Mat3<T> m = to_mat3(q);
    const T *vx = v.x.data(), *vy = v.y.data(), *vz = v.z.data();
    T *ox = out.x.data(), *oy = out.y.data(), *oz = out.z.data();
    detail::run(policy, v.size(), [=](std::size_t begin, std::size_t end) {
        ORIENT_BATCH_INDEPENDENT
        for (std::size_t i = begin; i < end; ++i) {
            const Vec3<T> r = m * Vec3<T>{vx[i], vy[i], vz[i]};
            ox[i] = r.x, oy[i] = r.y, oz[i] = r.z;
        }
    });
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
    detail::run(policy, q.size(), [=](std::size_t begin, std::size_t end) {
        ORIENT_BATCH_INDEPENDENT
        for (std::size_t i = begin; i < end; ++i) {
            const Vec3<T> r = orient::rotate(Quat<T>::from_xyzw(qx[i], qy[i], qz[i], qw[i]),
                                             Vec3<T>{vx[i], vy[i], vz[i]});
            ox[i] = r.x, oy[i] = r.y, oz[i] = r.z;
        }
    });
}

} // namespace orient::batch

ORIENT_BATCH_DIAGNOSTICS_END
