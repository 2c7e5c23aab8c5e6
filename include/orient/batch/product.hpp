// orient/batch/product.hpp: Hamilton products of arrays of quaternions.
//
// out[i] = a[i] ⊗ b[i] (b[i] applied first, then a[i]), or one quaternion times every element.
// Each element is computed by the scalar `operator*` of orient/quaternion.hpp, so results equal
// the scalar path's bit for bit (when the compiler contracts multiply-adds into FMA, as with
// -march=native, both paths may round differently by an ulp). Any quaternions, not only unit ones.
//
// Arrays: `std::span` of Quat<T> (array of structures) or QuatSoA<T> (structure of arrays). Every
// array of a call has the same length (invalid_input otherwise). `out` may be `a` or `b` exactly
// (in place); it must not overlap them otherwise. The trailing `parallel` policy splits the work
// over threads (orient/batch/loop.hpp).
#pragma once

#include "loop.hpp"
#include "soa.hpp"

ORIENT_BATCH_DIAGNOSTICS_BEGIN

namespace orient::batch {

/// out[i] = a[i] ⊗ b[i].
template<Scalar T>
inline void multiply(std::type_identity_t<std::span<const Quat<T>>> a,
                     std::type_identity_t<std::span<const Quat<T>>> b, std::span<Quat<T>> out,
                     const parallel& policy = parallel()) {
    detail::check_sizes("multiply", a.size(), b.size());
    detail::check_sizes("multiply", a.size(), out.size());
    const Quat<T>* pa = a.data();
    const Quat<T>* pb = b.data();
    Quat<T>* po = out.data();
    detail::run(policy, a.size(), [=](std::size_t begin, std::size_t end) {
        ORIENT_BATCH_INDEPENDENT
        for (std::size_t i = begin; i < end; ++i)
            po[i] = pa[i] * pb[i];
    });
}

/// out[i] = a ⊗ b[i] (b[i] first, then the one rotation a).
template<Scalar T>
inline void multiply(const Quat<T>& a, std::type_identity_t<std::span<const Quat<T>>> b,
                     std::span<Quat<T>> out, const parallel& policy = parallel()) {
    detail::check_sizes("multiply", b.size(), out.size());
    const Quat<T> qa = a;
    const Quat<T>* pb = b.data();
    Quat<T>* po = out.data();
    detail::run(policy, b.size(), [=](std::size_t begin, std::size_t end) {
        ORIENT_BATCH_INDEPENDENT
        for (std::size_t i = begin; i < end; ++i)
            po[i] = qa * pb[i];
    });
}

/// out[i] = a[i] ⊗ b (the one rotation b first, then a[i]).
template<Scalar T>
inline void multiply(std::type_identity_t<std::span<const Quat<T>>> a, const Quat<T>& b,
                     std::span<Quat<T>> out, const parallel& policy = parallel()) {
    detail::check_sizes("multiply", a.size(), out.size());
    const Quat<T> qb = b;
    const Quat<T>* pa = a.data();
    Quat<T>* po = out.data();
    detail::run(policy, a.size(), [=](std::size_t begin, std::size_t end) {
        ORIENT_BATCH_INDEPENDENT
        for (std::size_t i = begin; i < end; ++i)
            po[i] = pa[i] * qb;
    });
}

/// out[i] = a[i] ⊗ b[i], structure of arrays.
template<Scalar T>
inline void multiply(std::type_identity_t<QuatSoA<const T>> a,
                     std::type_identity_t<QuatSoA<const T>> b, const QuatSoA<T>& out,
                     const parallel& policy = parallel()) {
    detail::check_sizes("multiply", a.size(), b.size());
    detail::check_sizes("multiply", a.size(), out.size());
    const T *ax = a.x.data(), *ay = a.y.data(), *az = a.z.data(), *aw = a.w.data();
    const T *bx = b.x.data(), *by = b.y.data(), *bz = b.z.data(), *bw = b.w.data();
    T *ox = out.x.data(), *oy = out.y.data(), *oz = out.z.data(), *ow = out.w.data();
    detail::run(policy, a.size(), [=](std::size_t begin, std::size_t end) {
        ORIENT_BATCH_INDEPENDENT
        for (std::size_t i = begin; i < end; ++i) {
            const Quat<T> p = Quat<T>::from_xyzw(ax[i], ay[i], az[i], aw[i]) *
                              Quat<T>::from_xyzw(bx[i], by[i], bz[i], bw[i]);
            ox[i] = p.x, oy[i] = p.y, oz[i] = p.z, ow[i] = p.w;
        }
    });
}

/// out[i] = a ⊗ b[i], structure of arrays.
template<Scalar T>
inline void multiply(const Quat<T>& a, std::type_identity_t<QuatSoA<const T>> b,
                     const QuatSoA<T>& out, const parallel& policy = parallel()) {
    detail::check_sizes("multiply", b.size(), out.size());
    const Quat<T> qa = a;
    const T *bx = b.x.data(), *by = b.y.data(), *bz = b.z.data(), *bw = b.w.data();
    T *ox = out.x.data(), *oy = out.y.data(), *oz = out.z.data(), *ow = out.w.data();
    detail::run(policy, b.size(), [=](std::size_t begin, std::size_t end) {
        ORIENT_BATCH_INDEPENDENT
        for (std::size_t i = begin; i < end; ++i) {
            const Quat<T> p = qa * Quat<T>::from_xyzw(bx[i], by[i], bz[i], bw[i]);
            ox[i] = p.x, oy[i] = p.y, oz[i] = p.z, ow[i] = p.w;
        }
    });
}

} // namespace orient::batch

ORIENT_BATCH_DIAGNOSTICS_END
