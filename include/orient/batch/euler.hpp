// orient/batch/euler.hpp: arrays of unit quaternions ⇄ arrays of Euler angles, for a sequence
// chosen at run time.
//
// Conventions as orient/euler.hpp and orient/convert/euler.hpp: uppercase letters intrinsic,
// lowercase extrinsic, angles in the order of the letters, radians; quaternions out have w ≥ 0;
// angles out in the canonical ranges, and at gimbal lock the third angle is 0 (the element's lock
// flag is set when a `locked` span is given).
// The sequence is decoded once per call (its axes, frame, permutation sign and the lock
// threshold tan(τ/2), orient::detail::gimbal_lock_threshold).
// - to_euler, float and double: a vectorised kernel (no branch in its loop; orient's branch-free
//   atan2, orient/detail/atan2.hpp) computing the core's Bernardes–Viollet formulas: the outer
//   angles from the same atan2 arguments as the scalar to_euler, the middle angle from
//   √(|a+ib|²·|c+id|²) (one square root, by the batch inverse square root) instead of the two
//   norms, and the lock test on the squared norms (|c+id|² ≤ k²·|a+ib|²). So an element equals
//   the scalar to_euler within a few ulps (tests/batch_test.cpp measures it), except within
//   rounding of the lock threshold, where the two may decide the lock differently (both results
//   are then the same rotation within the lock tolerance). Quaternions whose squared norm lies
//   outside [2^−500, 2^500] (double) or [2^−60, 2^60] (float), or that are not finite, are
//   recomputed by the scalar to_euler after the vector loop.
// - to_euler, other scalar types, and to_quat: the scalar functions element by element, equal
//   to them bit for bit (sin and cos per element are not vectorised).
// Three-axis sequences only (invalid_input for one- and two-axis ones: use the scalar to_euler,
// whose result is a projection). Every array of a call has the same length (invalid_input
// otherwise).
#pragma once

#include "../convert/euler.hpp"
#include "../detail/atan2.hpp"
#include "inverse_sqrt.hpp"
#include "loop.hpp"
#include "select.hpp"
#include "soa.hpp"

namespace orient::batch {

/// Euler angles as three spans: first[i], second[i], third[i] are element i's angles in the order
/// of the sequence's letters. T may be const.
template<class T>
requires Scalar<std::remove_const_t<T>>
struct EulerAnglesSoA {
    std::span<T> first, second, third;

    EulerAnglesSoA() = default;
    /// Throws invalid_input when the three spans differ in length.
    EulerAnglesSoA(std::span<T> a, std::span<T> b, std::span<T> c) : first(a), second(b), third(c) {
        if (b.size() != a.size() || c.size() != a.size())
            throw invalid_input(orient::detail::describe("EulerAnglesSoA: spans of lengths ",
                                                         a.size(), ", ", b.size(), ", ", c.size(),
                                                         " differ"));
    }
    template<class U>
    requires(std::is_const_v<T>&& std::is_same_v<const U, T>)
        EulerAnglesSoA(const EulerAnglesSoA<U>& o)
        : first(o.first), second(o.second), third(o.third) {}

    std::size_t size() const { return first.size(); }
};

namespace detail {

inline void check_three_axis(std::string_view call, const EulerSequence& s) {
    if (s.size() != 3)
        throw invalid_input(orient::detail::describe(
            "batch::", call, ": sequence \"", s.name(),
            "\" has fewer than three axes; the batch conversions take the 24 three-axis "
            "conventions (use the scalar to_euler for projections onto one or two axes)"));
}

/// The scalar to_euler_three_axis for one element, with the layout and the lock threshold
/// k = tan(τ/2) decoded once per batch.
template<Scalar T>
inline std::array<T, 3> euler_of(const Quat<T>& q, const orient::detail::EulerLayout& L, const T& k,
                                 bool& locked) {
    using orient::detail::atan2_half_open;
    // As the scalar to_euler: q of over- or underflowing |q|² scaled by its largest component.
    if (!orient::detail::squared_norm_is_safe(squared_norm(q)) && is_finite(q) && max_abs(q) > T(0))
        return euler_of(q / max_abs(q), L, k, locked);
    const orient::detail::EulerParts<T> p = orient::detail::euler_parts(q, L);
    const bool low = p.ncd <= k * p.nab;
    const bool high = !low && p.nab <= k * p.ncd;
    std::array<T, 3> t{T(0), orient::detail::euler_middle(q, p, L), T(0)};
    if (low) {
        const T sum = atan2_half_open(T(2) * p.a * p.b, p.a * p.a - p.b * p.b);
        (L.intrinsic ? t[2] : t[0]) = sum;
    } else if (high) {
        const T diff = atan2_half_open(T(2) * p.c * p.d, p.c * p.c - p.d * p.d);
        if (L.intrinsic)
            t[2] = diff;
        else
            t[0] = diff == pi<T>() ? diff : -diff;
    } else {
        t[0] = atan2_half_open(p.b * p.c - p.a * p.d, p.a * p.c + p.b * p.d);
        t[2] = atan2_half_open(p.b * p.c + p.a * p.d, p.a * p.c - p.b * p.d);
    }
    std::array<T, 3> a = L.from_internal(t);
    if (a[0] <= -pi<T>()) a[0] = pi<T>();
    if (a[2] <= -pi<T>()) a[2] = pi<T>();
    locked = low || high;
    return a;
}

/// The quaternion of three angles about axes a0, a1, a2, composed as the scalar to_quat does.
template<Scalar T>
inline Quat<T> quat_of(const T& e0, const T& e1, const T& e2, Axis a0, Axis a1, Axis a2,
                       bool intrinsic) {
    return canonical(orient::detail::three_axis_quat(e0, e1, e2, a0, a1, a2, intrinsic));
}

/// √x for x ≥ 0 (NaN for NaN), without a branch or a library call: x·(1/√x) with the batch
/// inverse square root (within about 1 ulp), x scaled by 2^2m first when it is below 2^−2m
/// (m = 50 in float, 500 in double: inverse_sqrt wants a normal argument). √0 = 0.
template<class T>
ORIENT_BATCH_ALWAYS_INLINE T sqrt_nonnegative(T x) {
    constexpr bool is_float = std::is_same_v<T, float>;
    constexpr T tiny = is_float ? T(0x1p-100) : T(0x1p-1000);
    constexpr T up = is_float ? T(0x1p+100) : T(0x1p+1000);
    constexpr T down = is_float ? T(0x1p-50) : T(0x1p-500);
    const bool small = x < tiny;
    const T xs = select(small, x * up, x);
    return xs * inverse_sqrt(xs) * select(small, down, T(1));
}

/// The squared-norm range of q in which the vectorised Euler kernel is exact to rounding: every
/// square and product it forms (up to |q|⁴) stays finite, and normal wherever it matters.
template<class T>
struct EulerKernelRange {
    static constexpr T lo = std::is_same_v<T, float> ? T(0x1p-60) : T(0x1p-500);
    static constexpr T hi = std::is_same_v<T, float> ? T(0x1p+60) : T(0x1p+500);
};

/// The Bernardes–Viollet components (a, b, c, d) of orient::detail::euler_parts, from the
/// components in the layout's roles (q_k with the permutation sign applied).
template<class T, bool Tait>
ORIENT_BATCH_ALWAYS_INLINE std::array<T, 4> euler_components(T qi, T qj, T qk, T w) {
    if constexpr (Tait)
        return {w - qj, qi + qk, qj + w, qk - qi};
    else
        return {w, qi, qj, qk};
}

/// One element of the vectorised to_euler: the components in the layout's roles (q_i, q_j, q_k
/// with the permutation sign eps applied to q_k, and w), k2 = k² for the lock threshold k, flip =
/// −1 when the layout negates the third Tait–Bryan angle. Writes the sequence's three angles
/// and returns whether q was outside EulerKernelRange (then the outputs are to be recomputed).
template<class T, bool Tait, bool Intrinsic>
ORIENT_BATCH_ALWAYS_INLINE bool euler_element(T qi, T qj, T qk, T w, T k2, T flip, T& out0, T& out1,
                                              T& out2) {
    // The compensated atan2 in T itself (for double it is the scalar path's atan2_rounded; for
    // float it runs at twice the vector width of atan2_float, within 0.52 ulp instead of 0.5).
    constexpr auto atan2_rounded = orient::detail::atan2_compensated<T, true>;
    const auto [a, b, c, d] = euler_components<T, Tait>(qi, qj, qk, w);
    const T A = a * a + b * b, C = c * c + d * d;
    const T S = A + C;
    const bool outside = !(S >= EulerKernelRange<T>::lo) | !(S <= EulerKernelRange<T>::hi);
    const bool low = C <= k2 * A;
    const bool high = !low & (A <= k2 * C);
    const bool locked = low | high;
    // √(A·C) = |a+ib|·|c+id| (A·C ≤ 2^122 in float, 2^1002 in double within the range).
    const T root = sqrt_nonnegative(A * C);
    // Middle angle: proper t2 = 2·atan2(|cd|, |ab|) = atan2(2|ab||cd|, A − C) (in [0, π]);
    // Tait–Bryan m = atan2(2(w q_j − q_i q_k), |ab||cd|) as the scalar euler_middle.
    T middle;
    if constexpr (Tait)
        middle = atan2_rounded(T(2) * (w * qj - qi * qk), root);
    else
        middle = atan2_rounded(T(2) * root, A - C);
    // The outer angles from the scalar to_euler's atan2 arguments, chosen per element: at low lock
    // the determined slot takes t1 + t3 = arg((a + ib)²), at high lock t3 − t1 = arg((c + id)²)
    // (extrinsic: its negative, −atan2(y, x) = atan2(−y, x)), and the other slot atan2(0, 1) = 0.
    const T ab2 = T(2) * a * b, abd = a * a - b * b;
    const T cd2 = T(2) * c * d, cdd = c * c - d * d;
    const T y0n = b * c - a * d, x0n = a * c + b * d;
    const T y2n = b * c + a * d, x2n = a * c - b * d;
    T y0, x0, y2, x2;
    if constexpr (Intrinsic) {
        y0 = select(locked, T(0), y0n), x0 = select(locked, T(1), x0n);
        y2 = select(low, ab2, select(high, cd2, y2n));
        x2 = select(low, abd, select(high, cdd, x2n));
    } else {
        y0 = select(low, ab2, select(high, -cd2, y0n));
        x0 = select(low, abd, select(high, cdd, x0n));
        y2 = select(locked, T(0), y2n), x2 = select(locked, T(1), x2n);
    }
    const T p = pi<T>();
    T t0 = atan2_rounded(y0, x0), t2 = atan2_rounded(y2, x2);
    t0 = select(t0 <= -p, p, t0);
    t2 = select(t2 <= -p, p, t2) * flip;
    T first = Intrinsic ? t2 : t0, third = Intrinsic ? t0 : t2;
    out0 = select(first <= -p, p, first);
    out1 = middle;
    out2 = select(third <= -p, p, third);
    return outside;
}

/// The squares A = |a + ib|², C = |c + id|² euler_element forms, by the same expressions.
template<class T, bool Tait>
ORIENT_BATCH_ALWAYS_INLINE std::array<T, 2> euler_squares(T qi, T qj, T qk, T w) {
    const auto [a, b, c, d] = euler_components<T, Tait>(qi, qj, qk, w);
    return {a * a + b * b, c * c + d * d};
}

/// The lock flag euler_element decides, from the same squares.
template<class T, bool Tait>
ORIENT_BATCH_ALWAYS_INLINE bool euler_element_locked(T qi, T qj, T qk, T w, T k2) {
    const auto [A, C] = euler_squares<T, Tait>(qi, qj, qk, w);
    return (C <= k2 * A) | (A <= k2 * C);
}

/// to_euler of elements [0, n) given as component arrays in the layout's roles (qk not yet
/// multiplied by eps), into three angle arrays and optional lock flags; elements outside
/// EulerKernelRange are recomputed by the scalar path.
template<class T, bool Tait, bool Intrinsic>
inline void euler_kernel(const T* qi, const T* qj, const T* qk, const T* qw, std::size_t n,
                         const orient::detail::EulerLayout& L, T k, T* o0, T* o1, T* o2,
                         bool* locked) {
    const T eps = T(L.eps), flip = (Tait && L.eps < 0) ? T(-1) : T(1), k2 = k * k;
    int outside = 0;
    ORIENT_BATCH_INDEPENDENT
    for (std::size_t e = 0; e < n; ++e)
        outside |= int(euler_element<T, Tait, Intrinsic>(qi[e], qj[e], qk[e] * eps, qw[e], k2, flip,
                                                         o0[e], o1[e], o2[e]));
    if (locked)
        for (std::size_t e = 0; e < n; ++e)
            locked[e] = euler_element_locked<T, Tait>(qi[e], qj[e], qk[e] * eps, qw[e], k2);
    if (!outside) return;
    // The elements euler_element found outside its range, by the same test on the same squares
    // (not the whole element again).
    for (std::size_t e = 0; e < n; ++e) {
        const auto [A, C] = euler_squares<T, Tait>(qi[e], qj[e], qk[e] * eps, qw[e]);
        const T S = A + C;
        if ((S >= EulerKernelRange<T>::lo) & (S <= EulerKernelRange<T>::hi)) continue;
        // Back to (x, y, z, w) for the scalar path.
        T v[3];
        v[L.i] = qi[e], v[L.j] = qj[e], v[L.k] = qk[e];
        bool lk;
        const std::array<T, 3> r = euler_of(Quat<T>::from_xyzw(v[0], v[1], v[2], qw[e]), L, k, lk);
        o0[e] = r[0], o1[e] = r[1], o2[e] = r[2];
        if (locked) locked[e] = lk;
    }
}

/// euler_kernel with the layout's two compile-time choices made.
template<class T>
inline void euler_kernel(const T* qi, const T* qj, const T* qk, const T* qw, std::size_t n,
                         const orient::detail::EulerLayout& L, T k, T* o0, T* o1, T* o2,
                         bool* locked) {
    if (L.tait) {
        if (L.intrinsic)
            euler_kernel<T, true, true>(qi, qj, qk, qw, n, L, k, o0, o1, o2, locked);
        else
            euler_kernel<T, true, false>(qi, qj, qk, qw, n, L, k, o0, o1, o2, locked);
    } else {
        if (L.intrinsic)
            euler_kernel<T, false, true>(qi, qj, qk, qw, n, L, k, o0, o1, o2, locked);
        else
            euler_kernel<T, false, false>(qi, qj, qk, qw, n, L, k, o0, o1, o2, locked);
    }
}

/// Block size of the array-of-structures path: the quaternions are copied into component
/// arrays of this many elements (in the layout's roles), converted, and copied out.
inline constexpr std::size_t euler_block = 256;

template<class T>
inline constexpr bool euler_vectorised = std::is_same_v<T, float> || std::is_same_v<T, double>;

} // namespace detail

/// out[i] = to_euler(q[i], s, lock_tolerance).angles and locked[i] (when `locked` is not empty)
/// its gimbal_lock flag: for float and double by the vectorised kernel (within a few ulps of the
/// scalar result, the lock decided on squared norms: see the file comment), for other types bit
/// for bit. Precondition: q[i] finite and non-zero (need not be unit; any scale). Throws
/// invalid_input for a sequence of fewer than three axes.
template<Scalar T>
inline void to_euler(std::type_identity_t<std::span<const Quat<T>>> q, const EulerSequence& s,
                     std::span<std::array<T, 3>> out, std::span<bool> locked = {},
                     std::type_identity_t<T> lock_tolerance = default_gimbal_lock_tolerance<T>(),
                     const parallel& policy = parallel()) {
    detail::check_three_axis("to_euler", s);
    detail::check_sizes("to_euler", q.size(), out.size());
    if (!locked.empty()) detail::check_sizes("to_euler", q.size(), locked.size());
    const orient::detail::EulerLayout& L = orient::detail::euler_layout(s);
    const T k = orient::detail::gimbal_lock_threshold(lock_tolerance);
    const Quat<T>* pq = q.data();
    std::array<T, 3>* po = out.data();
    bool* pl = locked.empty() ? nullptr : locked.data();
    detail::run(
        policy, q.size(),
        [=, &L](std::size_t begin, std::size_t end) {
            if constexpr (detail::euler_vectorised<T>) {
                constexpr std::size_t B = detail::euler_block;
                alignas(64) T c[4][B], o[3][B];
                for (std::size_t b = begin; b < end; b += B) {
                    const std::size_t m = std::min(B, end - b);
                    for (std::size_t e = 0; e < m; ++e) {
                        const Quat<T>& qe = pq[b + e];
                        const T v[3] = {qe.x, qe.y, qe.z};
                        c[0][e] = v[L.i], c[1][e] = v[L.j], c[2][e] = v[L.k], c[3][e] = qe.w;
                    }
                    detail::euler_kernel<T>(c[0], c[1], c[2], c[3], m, L, k, o[0], o[1], o[2],
                                            pl ? pl + b : nullptr);
                    for (std::size_t e = 0; e < m; ++e)
                        po[b + e] = {o[0][e], o[1][e], o[2][e]};
                }
            } else {
                for (std::size_t i = begin; i < end; ++i) {
                    bool lk;
                    po[i] = detail::euler_of(pq[i], L, k, lk);
                    if (pl) pl[i] = lk;
                }
            }
        },
        detail::costly_elements_per_thread);
}

/// The same, structure of arrays.
template<Scalar T>
inline void to_euler(std::type_identity_t<QuatSoA<const T>> q, const EulerSequence& s,
                     const EulerAnglesSoA<T>& out, std::span<bool> locked = {},
                     std::type_identity_t<T> lock_tolerance = default_gimbal_lock_tolerance<T>(),
                     const parallel& policy = parallel()) {
    detail::check_three_axis("to_euler", s);
    detail::check_sizes("to_euler", q.size(), out.size());
    if (!locked.empty()) detail::check_sizes("to_euler", q.size(), locked.size());
    const orient::detail::EulerLayout& L = orient::detail::euler_layout(s);
    const T k = orient::detail::gimbal_lock_threshold(lock_tolerance);
    const T *qx = q.x.data(), *qy = q.y.data(), *qz = q.z.data(), *qw = q.w.data();
    T *o0 = out.first.data(), *o1 = out.second.data(), *o2 = out.third.data();
    bool* pl = locked.empty() ? nullptr : locked.data();
    detail::run(
        policy, q.size(),
        [=, &L](std::size_t begin, std::size_t end) {
            if constexpr (detail::euler_vectorised<T>) {
                const T* v[3] = {qx + begin, qy + begin, qz + begin};
                detail::euler_kernel<T>(v[L.i], v[L.j], v[L.k], qw + begin, end - begin, L, k,
                                        o0 + begin, o1 + begin, o2 + begin,
                                        pl ? pl + begin : nullptr);
            } else {
                for (std::size_t i = begin; i < end; ++i) {
                    bool lk;
                    const std::array<T, 3> a =
                        detail::euler_of(Quat<T>::from_xyzw(qx[i], qy[i], qz[i], qw[i]), L, k, lk);
                    o0[i] = a[0], o1[i] = a[1], o2[i] = a[2];
                    if (pl) pl[i] = lk;
                }
            }
        },
        detail::costly_elements_per_thread);
}

/// out[i] = to_quat(EulerAngles(s, angles[i])) (w ≥ 0). Throws invalid_input for a sequence of
/// fewer than three axes.
template<Scalar T>
inline void to_quat(std::type_identity_t<std::span<const std::array<T, 3>>> angles,
                    const EulerSequence& s, std::span<Quat<T>> out,
                    const parallel& policy = parallel()) {
    detail::check_three_axis("to_quat", s);
    detail::check_sizes("to_quat", angles.size(), out.size());
    const Axis a0 = s.axis(0), a1 = s.axis(1), a2 = s.axis(2);
    const bool intrinsic = s.is_intrinsic();
    const std::array<T, 3>* pa = angles.data();
    Quat<T>* po = out.data();
    detail::run(
        policy, angles.size(),
        [=](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i)
                po[i] = detail::quat_of(pa[i][0], pa[i][1], pa[i][2], a0, a1, a2, intrinsic);
        },
        detail::costly_elements_per_thread);
}

/// The same, structure of arrays.
template<Scalar T>
inline void to_quat(std::type_identity_t<EulerAnglesSoA<const T>> angles, const EulerSequence& s,
                    const QuatSoA<T>& out, const parallel& policy = parallel()) {
    detail::check_three_axis("to_quat", s);
    detail::check_sizes("to_quat", angles.size(), out.size());
    const Axis a0 = s.axis(0), a1 = s.axis(1), a2 = s.axis(2);
    const bool intrinsic = s.is_intrinsic();
    const T *e0 = angles.first.data(), *e1 = angles.second.data(), *e2 = angles.third.data();
    T *ox = out.x.data(), *oy = out.y.data(), *oz = out.z.data(), *ow = out.w.data();
    detail::run(
        policy, angles.size(),
        [=](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) {
                const Quat<T> q = detail::quat_of(e0[i], e1[i], e2[i], a0, a1, a2, intrinsic);
                ox[i] = q.x, oy[i] = q.y, oz[i] = q.z, ow[i] = q.w;
            }
        },
        detail::costly_elements_per_thread);
}

} // namespace orient::batch
