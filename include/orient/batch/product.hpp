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
// over threads (orient/batch/loop.hpp) and says how large outputs are written (batch::stores,
// orient/batch/streaming_stores.hpp).
#pragma once

#include "loop.hpp"
#include "soa.hpp"
#include "streaming_stores.hpp"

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
    const bool stream =
        detail::streams_output(policy, out.size_bytes(), detail::writes_in_place(po, pa, pb));
    detail::run_writing(
        policy, a.size(), detail::cheap_elements_per_thread, stream,
        [=](std::size_t first, std::size_t m, Quat<T>* o) {
            const Quat<T>* fa = pa + first;
            const Quat<T>* fb = pb + first;
            detail::for_each_index(m, [&](std::size_t i)
                                          ORIENT_BATCH_LOOP_BODY { o[i] = fa[i] * fb[i]; });
        },
        po);
}

/// out[i] = a ⊗ b[i] (b[i] first, then the one rotation a).
template<Scalar T>
inline void multiply(const Quat<T>& a, std::type_identity_t<std::span<const Quat<T>>> b,
                     std::span<Quat<T>> out, const parallel& policy = parallel()) {
    detail::check_sizes("multiply", b.size(), out.size());
    const Quat<T> qa = a;
    const Quat<T>* pb = b.data();
    Quat<T>* po = out.data();
    const bool stream =
        detail::streams_output(policy, out.size_bytes(), detail::writes_in_place(po, pb));
    detail::run_writing(
        policy, b.size(), detail::cheap_elements_per_thread, stream,
        [=](std::size_t first, std::size_t m, Quat<T>* o) {
            const Quat<T>* fb = pb + first;
            detail::for_each_index(m, [&](std::size_t i)
                                          ORIENT_BATCH_LOOP_BODY { o[i] = qa * fb[i]; });
        },
        po);
}

/// out[i] = a[i] ⊗ b (the one rotation b first, then a[i]).
template<Scalar T>
inline void multiply(std::type_identity_t<std::span<const Quat<T>>> a, const Quat<T>& b,
                     std::span<Quat<T>> out, const parallel& policy = parallel()) {
    detail::check_sizes("multiply", a.size(), out.size());
    const Quat<T> qb = b;
    const Quat<T>* pa = a.data();
    Quat<T>* po = out.data();
    const bool stream =
        detail::streams_output(policy, out.size_bytes(), detail::writes_in_place(po, pa));
    detail::run_writing(
        policy, a.size(), detail::cheap_elements_per_thread, stream,
        [=](std::size_t first, std::size_t m, Quat<T>* o) {
            const Quat<T>* fa = pa + first;
            detail::for_each_index(m, [&](std::size_t i)
                                          ORIENT_BATCH_LOOP_BODY { o[i] = fa[i] * qb; });
        },
        po);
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
    const bool stream =
        detail::streams_output(policy, 4 * out.x.size_bytes(), detail::writes_in_place(ox, ax, bx));
    detail::run_writing(
        policy, a.size(), detail::cheap_elements_per_thread, stream,
        [=](std::size_t f, std::size_t m, T* rx, T* ry, T* rz, T* rw) {
            // Inputs from element f, so that every array of the loop takes the same index.
            const T *fax = ax + f, *fay = ay + f, *faz = az + f, *faw = aw + f;
            const T *fbx = bx + f, *fby = by + f, *fbz = bz + f, *fbw = bw + f;
            detail::for_each_index(m, [&](std::size_t i) ORIENT_BATCH_LOOP_BODY {
                const Quat<T> p = Quat<T>::from_xyzw(fax[i], fay[i], faz[i], faw[i]) *
                                  Quat<T>::from_xyzw(fbx[i], fby[i], fbz[i], fbw[i]);
                rx[i] = p.x, ry[i] = p.y, rz[i] = p.z, rw[i] = p.w;
            });
        },
        ox, oy, oz, ow);
}

/// out[i] = a ⊗ b[i], structure of arrays.
template<Scalar T>
inline void multiply(const Quat<T>& a, std::type_identity_t<QuatSoA<const T>> b,
                     const QuatSoA<T>& out, const parallel& policy = parallel()) {
    detail::check_sizes("multiply", b.size(), out.size());
    const Quat<T> qa = a;
    const T *bx = b.x.data(), *by = b.y.data(), *bz = b.z.data(), *bw = b.w.data();
    T *ox = out.x.data(), *oy = out.y.data(), *oz = out.z.data(), *ow = out.w.data();
    const bool stream =
        detail::streams_output(policy, 4 * out.x.size_bytes(), detail::writes_in_place(ox, bx));
    detail::run_writing(
        policy, b.size(), detail::cheap_elements_per_thread, stream,
        [=](std::size_t f, std::size_t m, T* rx, T* ry, T* rz, T* rw) {
            const T *fbx = bx + f, *fby = by + f, *fbz = bz + f, *fbw = bw + f;
            detail::for_each_index(m, [&](std::size_t i) ORIENT_BATCH_LOOP_BODY {
                const Quat<T> p = qa * Quat<T>::from_xyzw(fbx[i], fby[i], fbz[i], fbw[i]);
                rx[i] = p.x, ry[i] = p.y, rz[i] = p.z, rw[i] = p.w;
            });
        },
        ox, oy, oz, ow);
}

} // namespace orient::batch

ORIENT_BATCH_DIAGNOSTICS_END
