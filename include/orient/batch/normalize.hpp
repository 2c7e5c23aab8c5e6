// orient/batch/normalize.hpp: normalising arrays of quaternions.
//
// out[i] = q[i] / |q[i]|, computed as q[i] · (1/√(q[i]·q[i])) with the branch-free 1/√ of
// orient/batch/inverse_sqrt.hpp (within about 1.25 ulp) instead of the scalar normalize's sqrt and
// four divisions, so that the loop vectorises: each component may differ from the scalar
// `normalize` by up to 2 ulp (bound tested in tests/batch_test.cpp).
// Elements too large or too small to square safely (and zero, NaN or infinite ones) are handled
// by the scalar `normalize` itself in a second pass that runs only when the first saw one: the
// result for them is exactly the scalar one (a NaN quaternion for zero or non-finite input).
// Every array of a call has the same length (invalid_input otherwise); `out` may be `q` exactly
// (in place), and must not overlap it otherwise. Large outputs, when not in place, are written
// with non-temporal stores unless the policy says otherwise (batch::stores,
// orient/batch/streaming_stores.hpp).
#pragma once

#include "always_inline.hpp"
#include "blocks.hpp"
#include "inverse_sqrt.hpp"
#include "loop.hpp"
#include "select.hpp"
#include "soa.hpp"
#include "streaming_stores.hpp"

#include <cstdint>
#include <limits>
#include <type_traits>

ORIENT_BATCH_DIAGNOSTICS_BEGIN

namespace orient::batch {
namespace detail {

/// The squared norms the fast path takes: [4·lo², hi²] with lo, hi the bounds of
/// orient::detail::SafeSquares, so that every such quaternion's largest component is in
/// [lo, hi] (m² ≤ |q|² ≤ 4m²) and the direct formula neither overflows nor underflows: the range
/// of orient::detail::squared_norm_is_safe, which the scalar normalize checks.
template<Scalar T>
struct SafeSquaredNorm {
    T lo, hi;
    SafeSquaredNorm() {
        const T l = orient::detail::SafeSquares<T>::lo(), h = orient::detail::SafeSquares<T>::hi();
        lo = T(4) * (l * l);
        hi = h * h;
    }
    /// False for NaN too.
    bool contains(const T& n2) const {
        const bool above = n2 >= lo, below = n2 <= hi;
        return above & below;
    }
};

/// An integer as wide as T, so that an or-reduction of per-element flags vectorises alongside T.
template<class T>
using FlagOf = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;

/// One element of the fast path: q scaled by 1/|q| where |q|² is in [lo, hi] (the safe range), q
/// itself (left for the second pass) elsewhere. `unsafe` is or-ed with 1 when it was elsewhere.
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE Quat<T> normalize_fast(const Quat<T>& q, const T& lo, const T& hi,
                                                  FlagOf<T>& unsafe) {
    const T n2 = dot(q, q);
    const bool above = n2 >= lo, below = n2 <= hi;
    const bool ok = above & below;
    unsafe |= ok ? FlagOf<T>(0) : FlagOf<T>(1);
    const T r = select(ok, inverse_sqrt(n2), T(1)); // 1/|q| computed for every element
    return Quat<T>::from_xyzw(q.x * r, q.y * r, q.z * r, q.w * r);
}

/// normalize_fast over [0, n) of component arrays: the loop of both layouts. Returns whether any
/// element was outside [lo, hi] (left as it was, for the second pass).
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE bool normalize_components(const T* qx, const T* qy, const T* qz,
                                                     const T* qw, std::size_t n, const T lo,
                                                     const T hi, T* ox, T* oy, T* oz, T* ow) {
    return detail::any_index<FlagOf<T>>(n, [&](std::size_t i) ORIENT_BATCH_LOOP_BODY {
        FlagOf<T> unsafe = 0;
        const Quat<T> r =
            normalize_fast(Quat<T>::from_xyzw(qx[i], qy[i], qz[i], qw[i]), lo, hi, unsafe);
        ox[i] = r.x, oy[i] = r.y, oz[i] = r.z, ow[i] = r.w;
        return unsafe;
    });
}

} // namespace detail

/// out[i] = q[i] / |q[i]| (see the file comment for accuracy and for zero, huge, tiny, NaN).
template<Scalar T>
inline void normalize(std::type_identity_t<std::span<const Quat<T>>> q, std::span<Quat<T>> out,
                      const parallel& policy = parallel()) {
    detail::check_sizes("normalize", q.size(), out.size());
    const detail::SafeSquaredNorm<T> range;
    const Quat<T>* pq = q.data();
    Quat<T>* po = out.data();
    const bool stream =
        detail::streams_output(policy, out.size_bytes(), detail::writes_in_place(po, pq));
    detail::run_writing(
        policy, q.size(), detail::cheap_elements_per_thread, stream,
        [=](std::size_t first, std::size_t n, Quat<T>* o) {
            const T lo = range.lo, hi = range.hi;
            const Quat<T>* fq = pq + first;
            bool unsafe = false;
            if constexpr (detail::blocked_aos<T>) {
                detail::QuatBlock<T> in, r;
                detail::for_each_block(0, n, [&](std::size_t b, std::size_t m) {
                    in.load(fq + b, m);
                    unsafe |= detail::normalize_components<T>(in.x, in.y, in.z, in.w, m, lo, hi,
                                                              r.x, r.y, r.z, r.w);
                    r.store(o + b, m);
                });
            } else {
                detail::FlagOf<T> flag = 0;
                for (std::size_t i = 0; i < n; ++i)
                    o[i] = detail::normalize_fast(fq[i], lo, hi, flag);
                unsafe = flag != 0;
            }
            if (!unsafe) return;
            // o[i] still holds q[first + i] wherever the fast path declined it.
            for (std::size_t i = 0; i < n; ++i)
                if (!range.contains(dot(o[i], o[i]))) o[i] = orient::normalize(o[i]);
        },
        po);
}

/// out[i] = q[i] / |q[i]|, structure of arrays.
template<Scalar T>
inline void normalize(std::type_identity_t<QuatSoA<const T>> q, const QuatSoA<T>& out,
                      const parallel& policy = parallel()) {
    detail::check_sizes("normalize", q.size(), out.size());
    const detail::SafeSquaredNorm<T> range;
    const T *qx = q.x.data(), *qy = q.y.data(), *qz = q.z.data(), *qw = q.w.data();
    T *ox = out.x.data(), *oy = out.y.data(), *oz = out.z.data(), *ow = out.w.data();
    const bool stream =
        detail::streams_output(policy, 4 * out.x.size_bytes(), detail::writes_in_place(ox, qx));
    detail::run_writing(
        policy, q.size(), detail::cheap_elements_per_thread, stream,
        [=](std::size_t f, std::size_t n, T* rx, T* ry, T* rz, T* rw) {
            const bool unsafe = detail::normalize_components<T>(qx + f, qy + f, qz + f, qw + f, n,
                                                                range.lo, range.hi, rx, ry, rz, rw);
            if (!unsafe) return;
            for (std::size_t i = 0; i < n; ++i) {
                const Quat<T> r = Quat<T>::from_xyzw(rx[i], ry[i], rz[i], rw[i]);
                if (range.contains(dot(r, r))) continue;
                const Quat<T> u = orient::normalize(r);
                rx[i] = u.x, ry[i] = u.y, rz[i] = u.z, rw[i] = u.w;
            }
        },
        ox, oy, oz, ow);
}

} // namespace orient::batch

ORIENT_BATCH_DIAGNOSTICS_END
