// orient/batch/interpolate.hpp: nlerp and slerp of arrays of unit-quaternion pairs.
//
// out[i] = nlerp(a[i], b[i], t) or slerp(a[i], b[i], t), shortest path (SlerpPath::shortest:
// −b[i] when a[i]·b[i] < 0), with one t for all pairs or one t per pair. Conventions as
// orient/interpolate.hpp: t outside [0, 1] extrapolates; t = 0 gives a[i] and t = 1 the chosen
// end ±b[i] exactly.
// - nlerp: the scalar nlerp's blend (1 − t)·a + t·e, normalised as orient/batch/normalize.hpp does
//   (branch-free 1/√, within 2 ulp per component of the scalar nlerp), branch-free so it
//   vectorises; float with one t on AVX targets without AVX-512 in SIMD registers instead, each
//   component divided by the vector square root of |n|² (orient/batch/nlerp_lanes.hpp). With the
//   shortest path and unit inputs the blend's norm is at least 1/√2, so it never fails.
// - slerp_fast: Eberly's polynomial slerp (orient::slerp_fast), branch-free and vectorised.
// - slerp: the scalar slerp element by element (atan2, sin, cos per element: not vectorised),
//   equal to it bit for bit.
// Precondition: unit a[i], b[i]. Every array of a call has the same length (invalid_input
// otherwise); `out` may be `a` or `b` exactly, and must not overlap them otherwise. Large outputs,
// when not in place, are written with non-temporal stores unless the policy says otherwise
// (batch::stores, orient/batch/streaming_stores.hpp).
#pragma once

#include "../interpolate.hpp"
#include "always_inline.hpp"
#include "blocks.hpp"
#include "inverse_sqrt.hpp"
#include "loop.hpp"
#include "multiply_add.hpp"
#include "nlerp_lanes.hpp"
#include "select.hpp"
#include "soa.hpp"
#include "streaming_stores.hpp"

ORIENT_BATCH_DIAGNOSTICS_BEGIN

namespace orient::batch {
namespace detail {

/// (1 − t)·a + u·b normalised (u = ±t, the path's sign folded into the weight of b, as the scalar
/// nlerp does), branch-free: the blend and its squared norm by multiply_add, 1/√ by inverse_sqrt.
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE Quat<T> nlerp_normalized_blend(const Quat<T>& a, const Quat<T>& b, T t,
                                                          T u) {
    const T s = T(1) - t;
    const T nx = multiply_add(b.x, u, a.x * s), ny = multiply_add(b.y, u, a.y * s),
            nz = multiply_add(b.z, u, a.z * s), nw = multiply_add(b.w, u, a.w * s);
    const Quat<T> n = Quat<T>::from_xyzw(nx, ny, nz, nw);
    return n * inverse_sqrt(fused_squared_norm(n));
}

/// nlerp(a, b, t, SlerpPath::shortest) for unit a, b without branches. The path is chosen by the
/// sign of dot(a, b) rounded as the scalar nlerp rounds it (never fused), so both take the same
/// end.
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE Quat<T> nlerp_shortest(const Quat<T>& a, const Quat<T>& b, T t) {
    const bool flip = dot(a, b) < T(0);
    const Quat<T> n = nlerp_normalized_blend(a, b, t, select(flip, -t, t));
    const T ex = select(flip, -b.x, b.x), ey = select(flip, -b.y, b.y),
            ez = select(flip, -b.z, b.z), ew = select(flip, -b.w, b.w);
    const bool at0 = t == T(0), at1 = t == T(1);
    return Quat<T>::from_xyzw(
        select(at0, a.x, select(at1, ex, n.x)), select(at0, a.y, select(at1, ey, n.y)),
        select(at0, a.z, select(at1, ez, n.z)), select(at0, a.w, select(at1, ew, n.w)));
}

/// Element i of t: one value for every pair, or one per pair.
template<Scalar T>
struct Parameter {
    const T* values; // per pair, or nullptr
    T constant;
    T operator[](std::size_t i) const { return values ? values[i] : constant; }
};

/// The automatic minimum chunk per thread of an element type (orient/batch/loop.hpp): the cheap
/// one but for the accurate slerp (specialised below).
template<template<class> class Element>
inline constexpr std::size_t elements_per_thread = cheap_elements_per_thread;

template<Scalar T>
struct NlerpInteriorElement;

/// How the kernels below call an element type E<T>: `E<T>::at(a, b, t)` with one t per pair, or
/// `E<T>(t)` once per batch (precomputing what depends on t only) then `e(a, b)` for each pair.
/// out = element(a, b) over [0, n) of component arrays, with t per pair (t.values) or one t: the
/// loop both layouts run.
template<Scalar T, template<class> class Element>
ORIENT_BATCH_ALWAYS_INLINE void
interpolate_components(const T* ax, const T* ay, const T* az, const T* aw, const T* bx, const T* by,
                       const T* bz, const T* bw, const T* pt, const Element<T>& element,
                       std::size_t n, T* ox, T* oy, T* oz, T* ow) {
    if (pt) {
        detail::for_each_index(n, [&](std::size_t i) ORIENT_BATCH_LOOP_BODY {
            const Quat<T> q = Element<T>::at(Quat<T>::from_xyzw(ax[i], ay[i], az[i], aw[i]),
                                             Quat<T>::from_xyzw(bx[i], by[i], bz[i], bw[i]), pt[i]);
            ox[i] = q.x, oy[i] = q.y, oz[i] = q.z, ow[i] = q.w;
        });
    } else {
        // The nlerp with one t in float: in AVX registers on AVX targets without AVX-512
        // (orient/batch/nlerp_lanes.hpp: its 1/√ by the vector square root and division).
        if constexpr (std::is_same_v<T, float> && nlerp_lanes_available &&
                      std::is_same_v<Element<T>, NlerpInteriorElement<T>>) {
            nlerp_interior_lanes(ax, ay, az, aw, bx, by, bz, bw, element.t, n, ox, oy, oz, ow);
            return;
        }
        // The fast slerp with one t: in two loops per block
        // (SlerpFastKernel::components_in_stages).
        if constexpr (requires { requires Element<T>::in_stages; }) {
            element.components_in_stages(ax, ay, az, aw, bx, by, bz, bw, n, ox, oy, oz, ow);
            return;
        } else {
            detail::for_each_index(n, [&](std::size_t i) ORIENT_BATCH_LOOP_BODY {
                const Quat<T> q = element(Quat<T>::from_xyzw(ax[i], ay[i], az[i], aw[i]),
                                          Quat<T>::from_xyzw(bx[i], by[i], bz[i], bw[i]));
                ox[i] = q.x, oy[i] = q.y, oz[i] = q.z, ow[i] = q.w;
            });
        }
    }
}

#if defined(__GNUC__)
#define ORIENT_BATCH_FLATTEN [[gnu::flatten]]
#else
#define ORIENT_BATCH_FLATTEN
#endif

/// The scalar types for which interpolate_each and interpolate_components_each flatten: float and
/// double (flattening a multiprecision type's slerp inlines its whole arithmetic: minutes of
/// compilation).
template<class T>
inline constexpr bool flatten_each = std::is_same_v<T, float> || std::is_same_v<T, double>;

/// o[i] = element(a[i], b[i]) (t[i] per pair where t is not null) over [0, n), element by element,
/// for the element types that are not vectorised (the accurate slerp). Flattened, every call in
/// it inlined: GCC left orient::slerp and its polynomial out of line in the kernels' loops (float
/// 21.1 ns per element against a caller's own loop's 15.5; flattened 15.5, structure of arrays
/// 23.9 → 19.8, N = 65536, AVX2). SlerpElement's functions are plain inline for this: always_inline
/// ones made GCC take orient::slerp as "not inlinable" into them.
template<Scalar T, template<class> class Element>
ORIENT_BATCH_FLATTEN void interpolate_each(const Quat<T>* a, const Quat<T>* b, const T* t,
                                           const Element<T>& element, std::size_t n, Quat<T>* o) {
    if (t) {
        for (std::size_t i = 0; i < n; ++i)
            o[i] = Element<T>::at(a[i], b[i], t[i]);
    } else {
        for (std::size_t i = 0; i < n; ++i)
            o[i] = element(a[i], b[i]);
    }
}

/// interpolate_components, flattened as interpolate_each (for the structure-of-arrays form).
template<Scalar T, template<class> class Element>
ORIENT_BATCH_FLATTEN void
interpolate_components_each(const T* ax, const T* ay, const T* az, const T* aw, const T* bx,
                            const T* by, const T* bz, const T* bw, const T* pt,
                            const Element<T>& element, std::size_t n, T* ox, T* oy, T* oz, T* ow) {
    interpolate_components<T, Element>(ax, ay, az, aw, bx, by, bz, bw, pt, element, n, ox, oy, oz,
                                       ow);
}

#undef ORIENT_BATCH_FLATTEN

/// Whether an element type's array-of-structures form goes through blocks (orient/batch/
/// blocks.hpp): the vectorised ones (not the accurate slerp, which is scalar per element anyway).
template<template<class> class Element>
inline constexpr bool interpolate_in_blocks = true;

/// Whether the structure-of-arrays form of an element type streams a large output by default
/// (stores::automatic, orient/batch/streaming_stores.hpp): all but the fast slerp in double
/// (specialised below).
template<template<class> class Element, class T>
inline constexpr bool soa_streams_by_default = true;

/// Whether the kernel of an element type runs in its AVX2 form where the build lacks AVX2 and
/// the processor has it (orient/batch/dispatch.hpp): all but the accurate slerp in double, the
/// scalar slerp per element, which measured slower so (N = 65,536, array of structures: 40 → 52
/// ns per element; float 18 → 16).
template<template<class> class Element, class T>
inline constexpr bool dispatches = interpolate_in_blocks<Element> || !std::is_same_v<T, double>;

template<Scalar T, template<class> class Element>
inline void interpolate_aos(std::string_view call, std::span<const Quat<T>> a,
                            std::span<const Quat<T>> b, std::span<Quat<T>> out,
                            const Parameter<T>& t, std::size_t t_size, const parallel& policy) {
    check_sizes(call, a.size(), b.size());
    check_sizes(call, a.size(), out.size());
    if (t.values) check_sizes(call, a.size(), t_size);
    const Quat<T>* pa = a.data();
    const Quat<T>* pb = b.data();
    Quat<T>* po = out.data();
    const bool stream = streams_output(policy, out.size_bytes(), writes_in_place(po, pa, pb));
    const Element<T> element(t.values ? T(0) : t.constant); // once per call
    run_writing(
        policy, a.size(), elements_per_thread<Element>, stream,
        dispatched_if<dispatches<Element, T>>([=](std::size_t first, std::size_t n, Quat<T>* o) {
            const Quat<T>* fa = pa + first;
            const Quat<T>* fb = pb + first;
            const T* ft = t.values ? t.values + first : nullptr;
            if constexpr (blocked_aos<T> && interpolate_in_blocks<Element>) {
                QuatBlock<T> qa, qb, qo;
                for_each_block(0, n, [&](std::size_t b, std::size_t m) {
                    qa.load(fa + b, m);
                    qb.load(fb + b, m);
                    interpolate_components<T, Element>(qa.x, qa.y, qa.z, qa.w, qb.x, qb.y, qb.z,
                                                       qb.w, ft ? ft + b : nullptr, element, m,
                                                       qo.x, qo.y, qo.z, qo.w);
                    qo.store(o + b, m);
                });
            } else if constexpr (!interpolate_in_blocks<Element> && flatten_each<T>) {
                interpolate_each<T, Element>(fa, fb, ft, element, n, o);
            } else if (ft) {
                detail::for_each_index(n, [&](std::size_t i) ORIENT_BATCH_LOOP_BODY {
                    o[i] = Element<T>::at(fa[i], fb[i], ft[i]);
                });
            } else {
                detail::for_each_index(
                    n, [&](std::size_t i) ORIENT_BATCH_LOOP_BODY { o[i] = element(fa[i], fb[i]); });
            }
        }),
        po);
}

template<Scalar T, template<class> class Element>
inline void interpolate_soa(std::string_view call, const QuatSoA<const T>& a,
                            const QuatSoA<const T>& b, const QuatSoA<T>& out, const Parameter<T>& t,
                            std::size_t t_size, const parallel& policy) {
    check_sizes(call, a.size(), b.size());
    check_sizes(call, a.size(), out.size());
    if (t.values) check_sizes(call, a.size(), t_size);
    const T *ax = a.x.data(), *ay = a.y.data(), *az = a.z.data(), *aw = a.w.data();
    const T *bx = b.x.data(), *by = b.y.data(), *bz = b.z.data(), *bw = b.w.data();
    T *ox = out.x.data(), *oy = out.y.data(), *oz = out.z.data(), *ow = out.w.data();
    const bool stream = streams_output(policy, 4 * out.x.size_bytes(), writes_in_place(ox, ax, bx),
                                       soa_streams_by_default<Element, T>);
    const Element<T> element(t.values ? T(0) : t.constant); // once per call
    run_writing(policy, a.size(), elements_per_thread<Element>, stream,
                dispatched_if<dispatches<Element, T>>(
                    [=](std::size_t i, std::size_t n, T* rx, T* ry, T* rz, T* rw) {
                        const T* pt = t.values ? t.values + i : nullptr;
                        if constexpr (interpolate_in_blocks<Element> || !flatten_each<T>)
                            interpolate_components<T, Element>(ax + i, ay + i, az + i, aw + i,
                                                               bx + i, by + i, bz + i, bw + i, pt,
                                                               element, n, rx, ry, rz, rw);
                        else
                            interpolate_components_each<T, Element>(ax + i, ay + i, az + i, aw + i,
                                                                    bx + i, by + i, bz + i, bw + i,
                                                                    pt, element, n, rx, ry, rz, rw);
                    }),
                ox, oy, oz, ow);
}

template<Scalar T>
struct NlerpElement {
    T t;
    explicit NlerpElement(T t_) : t(t_) {}
    ORIENT_BATCH_ALWAYS_INLINE static Quat<T> at(const Quat<T>& a, const Quat<T>& b, T t) {
        return nlerp_shortest(a, b, t);
    }
    ORIENT_BATCH_ALWAYS_INLINE Quat<T> operator()(const Quat<T>& a, const Quat<T>& b) const {
        return at(a, b, t);
    }
};
/// nlerp_shortest for a t known to be neither 0 nor 1: without the end-point selects, which (for
/// one t for all pairs) GCC turns into masked arithmetic it cannot vectorise.
template<Scalar T>
struct NlerpInteriorElement {
    T t;
    explicit NlerpInteriorElement(T t_) : t(t_) {}
    ORIENT_BATCH_ALWAYS_INLINE static Quat<T> at(const Quat<T>& a, const Quat<T>& b, T t) {
        return nlerp_normalized_blend(a, b, t, select(dot(a, b) < T(0), -t, t));
    }
    ORIENT_BATCH_ALWAYS_INLINE Quat<T> operator()(const Quat<T>& a, const Quat<T>& b) const {
        return at(a, b, t);
    }
};

/// Which half of the arc a fast slerp evaluates on: the first (a → midpoint, t ≤ ½) or the
/// second (midpoint → e), known for the whole batch (one t) or chosen per element.
enum class HalfArc { per_element, first, second };

/// The half of the arc a t falls on (t ≤ ½: the first), and its parameter on that half.
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE bool on_first_half(T t) {
    return t <= T(0.5);
}
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE T half_arc_parameter(T t) {
    return select(on_first_half(t), T(2) * t, T(2) * t - T(1));
}

/// slerp_fast(a, b, t) for unit a, b without branches or calls: Eberly's weights after the same
/// midpoint reduction as orient::slerp_fast, the midpoint normalised by the branch-free 1/√
/// instead of sqrt and division. With Half known for the batch (HalfArc::first or second: one t
/// for every pair, which the calls below dispatch on once) the ends of the half arc are fixed,
/// and the eight selects that pick them per element are not there (measured, structure of
/// arrays: float N = 64 → 256, 4.1 → 3.5 cycles per element; double N = 65,536, 2.57 → 2.21 ns);
/// with HalfArc::per_element (one t per pair) they are. The same values either way.
template<Scalar T, HalfArc Half>
struct SlerpFastKernel {
    bool first_half; // read by HalfArc::per_element only (the others know their half)
    // The weights of the start and the end of the half arc: orient::slerp_fast's polynomials,
    // their coefficients formed here (once per batch for one t).
    orient::detail::SlerpWeight<T> wp, wq;

    explicit SlerpFastKernel(T t)
        : first_half(on_first_half(t)), wp(T(1) - half_arc_parameter(t)),
          wq(half_arc_parameter(t)) {}

    /// p where the element is on the first half, q on the second.
    ORIENT_BATCH_ALWAYS_INLINE T on_half(T p, T q) const {
        if constexpr (Half == HalfArc::first)
            return p;
        else if constexpr (Half == HalfArc::second)
            return q;
        else
            return select(first_half, p, q);
    }

    /// The far end e = ±b (the path's sign from dot(a, b) rounded as the scalar slerp_fast rounds
    /// it, never fused), the normalised midpoint m of a and e, and y = |a + e|/2 − 1.
    struct Midpoint {
        bool flip;
        Quat<T> e, m;
        T y;
    };
    ORIENT_BATCH_ALWAYS_INLINE static Midpoint midpoint(const Quat<T>& a, const Quat<T>& b) {
        const bool flip = dot(a, b) < T(0);
        const Quat<T> e = Quat<T>::from_xyzw(select(flip, -b.x, b.x), select(flip, -b.y, b.y),
                                             select(flip, -b.z, b.z), select(flip, -b.w, b.w));
        const Quat<T> sum = a + e;
        const T n2 = fused_squared_norm(sum); // in [2, 4]
        const T inv = inverse_sqrt(n2);
        return {flip, e, sum * inv, multiply_add(n2 * inv, T(0.5), T(-1))};
    }

    ORIENT_BATCH_ALWAYS_INLINE Quat<T> operator()(const Quat<T>& a, const Quat<T>& b) const {
        const auto [flip, e, m, y] = midpoint(a, b);
        const T p = wp.fused(y), q = wq.fused(y);
        const T px = on_half(a.x, m.x), py = on_half(a.y, m.y), pz = on_half(a.z, m.z),
                pw = on_half(a.w, m.w);
        const T qx = on_half(m.x, e.x), qy = on_half(m.y, e.y), qz = on_half(m.z, e.z),
                qw = on_half(m.w, e.w);
        return Quat<T>::from_xyzw(multiply_add(px, p, qx * q), multiply_add(py, p, qy * q),
                                  multiply_add(pz, p, qz * q), multiply_add(pw, p, qw * q));
    }
    /// One element with its own t (the kernels' per-pair form, every Half alike).
    ORIENT_BATCH_ALWAYS_INLINE static Quat<T> at(const Quat<T>& a, const Quat<T>& b, T t) {
        return SlerpFastKernel<T, HalfArc::per_element>(t)(a, b);
    }

    /// The block of pairs components_in_stages takes through each of its two loops.
    static constexpr std::size_t stage_block = 64;
    /// Whether the kernels take components_in_stages (one t): not where the target has AVX-512,
    /// whose 16-lane loop measured as fast in L1 and slower beyond in stages (float, N = 65,536:
    /// 63 → 74–79 µs; N = 4,000,000: float 7–12 %, double 4–44 % slower; docs/speed.md).
#if defined(__AVX512F__)
    static constexpr bool in_stages = false;
#else
    static constexpr bool in_stages = Half != HalfArc::per_element;
#endif

    /// out = (*this)(a, b) over [0, n) of component arrays (one t: Half is first or second),
    /// the same values in two loops per block of stage_block pairs: the midpoint m, y and the
    /// path's sign, then the weights and the blend. Each loop's dependency chain is then about
    /// half the element's (the 1/√ and the weights' polynomials were one chain), and the
    /// processor overlaps more elements: float, AVX2 on Zen 5, 6.1 → 4.6 cycles per element
    /// (docs/speed.md).
    ORIENT_BATCH_ALWAYS_INLINE void components_in_stages(const T* ax, const T* ay, const T* az,
                                                         const T* aw, const T* bx, const T* by,
                                                         const T* bz, const T* bw, std::size_t n,
                                                         T* ox, T* oy, T* oz, T* ow) const
        requires(Half != HalfArc::per_element) {
        constexpr std::size_t B = stage_block;
        alignas(64) T mx[B], my[B], mz[B], mw[B], ys[B], signs[B];
        for (std::size_t begin = 0; begin < n; begin += B) {
            const std::size_t m = n - begin < B ? n - begin : B;
            const T *pax = ax + begin, *pay = ay + begin, *paz = az + begin, *paw = aw + begin;
            const T *pbx = bx + begin, *pby = by + begin, *pbz = bz + begin, *pbw = bw + begin;
            detail::for_each_index(m, [&](std::size_t i) ORIENT_BATCH_LOOP_BODY {
                const Quat<T> a = Quat<T>::from_xyzw(pax[i], pay[i], paz[i], paw[i]);
                const Quat<T> b = Quat<T>::from_xyzw(pbx[i], pby[i], pbz[i], pbw[i]);
                const Midpoint mid = midpoint(a, b);
                mx[i] = mid.m.x, my[i] = mid.m.y, mz[i] = mid.m.z, mw[i] = mid.m.w;
                ys[i] = mid.y;
                signs[i] = select(mid.flip, T(-1), T(1));
            });
            T *rx = ox + begin, *ry = oy + begin, *rz = oz + begin, *rw = ow + begin;
            detail::for_each_index(m, [&](std::size_t i) ORIENT_BATCH_LOOP_BODY {
                const T p = wp.fused(ys[i]), q = wq.fused(ys[i]);
                if constexpr (Half == HalfArc::first) {
                    rx[i] = multiply_add(pax[i], p, mx[i] * q);
                    ry[i] = multiply_add(pay[i], p, my[i] * q);
                    rz[i] = multiply_add(paz[i], p, mz[i] * q);
                    rw[i] = multiply_add(paw[i], p, mw[i] * q);
                } else {
                    // e = ±b; ±1 times b is exact, so (±b)·q = b·(±q) bit for bit.
                    const T sq = signs[i] * q;
                    rx[i] = multiply_add(mx[i], p, pbx[i] * sq);
                    ry[i] = multiply_add(my[i], p, pby[i] * sq);
                    rz[i] = multiply_add(mz[i], p, pbz[i] * sq);
                    rw[i] = multiply_add(mw[i], p, pbw[i] * sq);
                }
            });
        }
    }
};

/// The element types of the fast slerp (class templates of T, as the kernels take them): t per
/// pair; one t on the first half of the arc; one t on the second.
template<Scalar T>
struct SlerpFastElement : SlerpFastKernel<T, HalfArc::per_element> {
    using SlerpFastKernel<T, HalfArc::per_element>::SlerpFastKernel;
};
template<Scalar T>
struct SlerpFastFirstHalfElement : SlerpFastKernel<T, HalfArc::first> {
    using SlerpFastKernel<T, HalfArc::first>::SlerpFastKernel;
};
template<Scalar T>
struct SlerpFastSecondHalfElement : SlerpFastKernel<T, HalfArc::second> {
    using SlerpFastKernel<T, HalfArc::second>::SlerpFastKernel;
};

template<Scalar T>
struct SlerpElement {
    T t;
    explicit SlerpElement(T t_) : t(t_) {}
    static Quat<T> at(const Quat<T>& a, const Quat<T>& b, T t) { return orient::slerp(a, b, t); }
    Quat<T> operator()(const Quat<T>& a, const Quat<T>& b) const { return at(a, b, t); }
};
template<>
inline constexpr std::size_t elements_per_thread<SlerpElement> = costly_elements_per_thread;
template<>
inline constexpr bool interpolate_in_blocks<SlerpElement> = false;
/// Measured slower streamed (N = 4,000,000, interleaved runs, ns per element: 3.12 → 3.64; float
/// 2.13 → 1.61 and the array-of-structures form 6.69 → 5.36 gain): the double kernel is nearly
/// compute-bound there.
template<class T>
inline constexpr bool soa_streams_by_default<SlerpFastElement, T> = !std::is_same_v<T, double>;
template<class T>
inline constexpr bool soa_streams_by_default<SlerpFastFirstHalfElement, T> =
    !std::is_same_v<T, double>;
template<class T>
inline constexpr bool soa_streams_by_default<SlerpFastSecondHalfElement, T> =
    !std::is_same_v<T, double>;

} // namespace detail

/// out[i] = nlerp(a[i], b[i], t), shortest path, one t for every pair.
template<Scalar T>
inline void nlerp(std::type_identity_t<std::span<const Quat<T>>> a,
                  std::type_identity_t<std::span<const Quat<T>>> b, std::type_identity_t<T> t,
                  std::span<Quat<T>> out, const parallel& policy = parallel()) {
    if (t == T(0) || t == T(1))
        detail::interpolate_aos<T, detail::NlerpElement>("nlerp", a, b, out, {nullptr, t}, 0,
                                                         policy);
    else
        detail::interpolate_aos<T, detail::NlerpInteriorElement>("nlerp", a, b, out, {nullptr, t},
                                                                 0, policy);
}
/// out[i] = nlerp(a[i], b[i], t[i]), shortest path.
template<Scalar T>
inline void nlerp(std::type_identity_t<std::span<const Quat<T>>> a,
                  std::type_identity_t<std::span<const Quat<T>>> b,
                  std::type_identity_t<std::span<const T>> t, std::span<Quat<T>> out,
                  const parallel& policy = parallel()) {
    detail::interpolate_aos<T, detail::NlerpElement>("nlerp", a, b, out, {t.data(), T(0)}, t.size(),
                                                     policy);
}
/// out[i] = nlerp(a[i], b[i], t), shortest path, structure of arrays.
template<Scalar T>
inline void nlerp(std::type_identity_t<QuatSoA<const T>> a,
                  std::type_identity_t<QuatSoA<const T>> b, std::type_identity_t<T> t,
                  const QuatSoA<T>& out, const parallel& policy = parallel()) {
    if (t == T(0) || t == T(1))
        detail::interpolate_soa<T, detail::NlerpElement>("nlerp", a, b, out, {nullptr, t}, 0,
                                                         policy);
    else
        detail::interpolate_soa<T, detail::NlerpInteriorElement>("nlerp", a, b, out, {nullptr, t},
                                                                 0, policy);
}
/// out[i] = nlerp(a[i], b[i], t[i]), shortest path, structure of arrays.
template<Scalar T>
inline void nlerp(std::type_identity_t<QuatSoA<const T>> a,
                  std::type_identity_t<QuatSoA<const T>> b,
                  std::type_identity_t<std::span<const T>> t, const QuatSoA<T>& out,
                  const parallel& policy = parallel()) {
    detail::interpolate_soa<T, detail::NlerpElement>("nlerp", a, b, out, {t.data(), T(0)}, t.size(),
                                                     policy);
}

/// out[i] = slerp(a[i], b[i], t), shortest path, one t for every pair.
template<Scalar T>
inline void slerp(std::type_identity_t<std::span<const Quat<T>>> a,
                  std::type_identity_t<std::span<const Quat<T>>> b, std::type_identity_t<T> t,
                  std::span<Quat<T>> out, const parallel& policy = parallel()) {
    detail::interpolate_aos<T, detail::SlerpElement>("slerp", a, b, out, {nullptr, t}, 0, policy);
}
/// out[i] = slerp(a[i], b[i], t[i]), shortest path.
template<Scalar T>
inline void slerp(std::type_identity_t<std::span<const Quat<T>>> a,
                  std::type_identity_t<std::span<const Quat<T>>> b,
                  std::type_identity_t<std::span<const T>> t, std::span<Quat<T>> out,
                  const parallel& policy = parallel()) {
    detail::interpolate_aos<T, detail::SlerpElement>("slerp", a, b, out, {t.data(), T(0)}, t.size(),
                                                     policy);
}
/// out[i] = slerp(a[i], b[i], t), shortest path, structure of arrays.
template<Scalar T>
inline void slerp(std::type_identity_t<QuatSoA<const T>> a,
                  std::type_identity_t<QuatSoA<const T>> b, std::type_identity_t<T> t,
                  const QuatSoA<T>& out, const parallel& policy = parallel()) {
    detail::interpolate_soa<T, detail::SlerpElement>("slerp", a, b, out, {nullptr, t}, 0, policy);
}
/// out[i] = slerp(a[i], b[i], t[i]), shortest path, structure of arrays.
template<Scalar T>
inline void slerp(std::type_identity_t<QuatSoA<const T>> a,
                  std::type_identity_t<QuatSoA<const T>> b,
                  std::type_identity_t<std::span<const T>> t, const QuatSoA<T>& out,
                  const parallel& policy = parallel()) {
    detail::interpolate_soa<T, detail::SlerpElement>("slerp", a, b, out, {t.data(), T(0)}, t.size(),
                                                     policy);
}

/// out[i] = slerp_fast(a[i], b[i], t): Eberly's trigonometry-free slerp (error bound stated at
/// orient::slerp_fast), vectorised; within a few ε of the scalar slerp_fast (its midpoint is
/// normalised by 1/√), exact a[i] at t = 0 and ±b[i] at t = 1.
template<Scalar T>
inline void slerp_fast(std::type_identity_t<std::span<const Quat<T>>> a,
                       std::type_identity_t<std::span<const Quat<T>>> b, std::type_identity_t<T> t,
                       std::span<Quat<T>> out, const parallel& policy = parallel()) {
    if (detail::on_first_half(t))
        detail::interpolate_aos<T, detail::SlerpFastFirstHalfElement>("slerp_fast", a, b, out,
                                                                      {nullptr, t}, 0, policy);
    else
        detail::interpolate_aos<T, detail::SlerpFastSecondHalfElement>("slerp_fast", a, b, out,
                                                                       {nullptr, t}, 0, policy);
}
/// out[i] = slerp_fast(a[i], b[i], t[i]).
template<Scalar T>
inline void slerp_fast(std::type_identity_t<std::span<const Quat<T>>> a,
                       std::type_identity_t<std::span<const Quat<T>>> b,
                       std::type_identity_t<std::span<const T>> t, std::span<Quat<T>> out,
                       const parallel& policy = parallel()) {
    detail::interpolate_aos<T, detail::SlerpFastElement>("slerp_fast", a, b, out, {t.data(), T(0)},
                                                         t.size(), policy);
}
/// out[i] = slerp_fast(a[i], b[i], t), structure of arrays.
template<Scalar T>
inline void slerp_fast(std::type_identity_t<QuatSoA<const T>> a,
                       std::type_identity_t<QuatSoA<const T>> b, std::type_identity_t<T> t,
                       const QuatSoA<T>& out, const parallel& policy = parallel()) {
    if (detail::on_first_half(t))
        detail::interpolate_soa<T, detail::SlerpFastFirstHalfElement>("slerp_fast", a, b, out,
                                                                      {nullptr, t}, 0, policy);
    else
        detail::interpolate_soa<T, detail::SlerpFastSecondHalfElement>("slerp_fast", a, b, out,
                                                                       {nullptr, t}, 0, policy);
}
/// out[i] = slerp_fast(a[i], b[i], t[i]), structure of arrays.
template<Scalar T>
inline void slerp_fast(std::type_identity_t<QuatSoA<const T>> a,
                       std::type_identity_t<QuatSoA<const T>> b,
                       std::type_identity_t<std::span<const T>> t, const QuatSoA<T>& out,
                       const parallel& policy = parallel()) {
    detail::interpolate_soa<T, detail::SlerpFastElement>("slerp_fast", a, b, out, {t.data(), T(0)},
                                                         t.size(), policy);
}

} // namespace orient::batch

ORIENT_BATCH_DIAGNOSTICS_END
