// orient/batch/euler.hpp: arrays of unit quaternions ⇄ arrays of Euler angles, for a sequence
// chosen at run time.
//
// Conventions as orient/euler.hpp and orient/convert/euler.hpp: uppercase letters intrinsic,
// lowercase extrinsic, angles in the order of the letters, radians; quaternions out have w ≥ 0;
// angles out in the canonical ranges, and at gimbal lock the third angle is 0 (the element's lock
// flag is set when a `locked` span is given).
// The sequence is decoded once per call (its axes, frame, permutation sign and the lock
// threshold tan(τ/2), orient::detail::gimbal_lock_threshold).
// - to_euler, float and double: a vectorised kernel (no branch in its loops; orient's branch-free
//   atan2, orient/detail/atan2.hpp; per block of 64 elements a loop forming the atan2 arguments,
//   then loops evaluating them: shorter dependency chains, more elements in flight) computing the
//   core's Bernardes–Viollet formulas: the outer angles from the same atan2 arguments as the scalar
//   to_euler, the middle angle from √(|a+ib|²·|c+id|²) (one square root, in a pass over the
//   block: the vector square root instruction on x86, orient/batch/square_root.hpp) instead of
//   the two norms, and the lock test on the squared norms (|c+id|² ≤ k²·|a+ib|²). So an element
//   equals the scalar to_euler within a few ulps (tests/batch_test.cpp measures it), except within
//   rounding of the lock threshold, where the two may decide the lock differently (both results are
//   then the same rotation within the lock tolerance). Its atan2 is the scalar path's for double
//   (atan2_compensated, 0.53 ulp) and atan2_float_two_point for float (in float, within 0.85 ulp,
//   where the scalar path's evaluates in double and rounds once: 0.5 ulp). Quaternions whose
//   squared norm lies outside [2^−500, 2^500] (double) or [2^−60, 2^60] (float), or that are not
//   finite, are recomputed by the scalar to_euler after the vector loops.
// - to_quat, float and double: a vectorised kernel (no branch in its loop) computing the scalar
//   to_quat's product (orient::detail::axis_rotation_product: the same products and sums in the
//   same order) from the half-angles' sin and cos by orient's branch-free sincos
//   (orient/detail/sincos.hpp), made canonical (w ≥ 0); so an element equals the scalar to_quat
//   bit for bit where that takes the same sincos (detail::sincos_lanes_preferred: float and
//   double with GCC and Clang), except where the compiler contracts the two differently
//   (tests/convert_speed_paths_test.cpp); elsewhere within a few ulps (tests/batch_angles_test.cpp
//   measures it). Angles whose half lies outside sincos's range (|angle| > 2^22) or is not
//   finite, and results with w = 0 exactly (the tie-break of canonical()), are recomputed by the
//   scalar to_quat after the vector loop.
// - to_euler and to_quat, other scalar types, and float and double on baseline x86-64
//   processors without AVX2 (a build without -march runs the kernels compiled for AVX2 where the
//   processor has it: orient/batch/vector_target.hpp): the scalar functions element by element,
//   equal to them bit for bit.
// Three-axis sequences only (invalid_input for one- and two-axis ones: use the scalar to_euler,
// whose result is a projection). Every array of a call has the same length (invalid_input
// otherwise).
#pragma once

#include "../convert/euler.hpp"
#include "../detail/atan2.hpp"
#include "../detail/sincos.hpp"
#include "axis_angle.hpp"
#include "loop.hpp"
#include "select.hpp"
#include "soa.hpp"
#include "square_root.hpp"

#include <algorithm>
#include <cstdint>

ORIENT_BATCH_DIAGNOSTICS_BEGIN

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

/// The vectorised to_euler's atan2: for double the scalar path's atan2_rounded
/// (atan2_compensated<double>, within 0.53 ulp); for float atan2_float_two_point, in float itself
/// (within 0.85 ulp for results above 2^−100: at twice the vector width of the scalar path's
/// atan2_float, which evaluates in double; the kernel took 1.7 times as long with the
/// compensated method of atan2_compensated in float, five fixed points, 0.52 ulp).
template<class T>
ORIENT_BATCH_ALWAYS_INLINE T euler_atan2(T y, T x) {
    if constexpr (std::is_same_v<T, float>)
        return orient::detail::atan2_float_two_point(y, x);
    else
        return orient::detail::atan2_compensated<T, true>(y, x);
}

/// Whether the vectorised to_euler leaves an element to the scalar path, from its squares A, C:
/// |q|² = A + C outside EulerKernelRange, or NaN.
template<class T>
ORIENT_BATCH_ALWAYS_INLINE bool euler_element_rejected(T A, T C) {
    const T S = A + C;
    return !(S >= EulerKernelRange<T>::lo) | !(S <= EulerKernelRange<T>::hi);
}

/// The atan2 arguments of one element of the vectorised to_euler, from the components in the
/// layout's roles (q_i, q_j, q_k with the permutation sign eps applied to q_k, and w), k2 = k²
/// for the lock threshold k and flip = −1 when the layout negates the third Tait–Bryan angle:
/// the middle angle is atan2(ym, xm), the outer angles t0 = atan2(y0, x0) and t2 = atan2(y2, x2)
/// (flip applied to y2: atan2(−y, x) = −atan2(y, x) for orient's atan2, apart from the sign of
/// ±π, which euler_angles makes π), t2 the first angle of intrinsic sequences and t0 the third,
/// the other way round for extrinsic ones. The middle angle's square root is left to the caller
/// (a pass of square_roots_in_place over the block): xm (Tait–Bryan) or ym (proper Euler) comes
/// back as the square of its value. Returns euler_element_rejected (then the element is to be
/// recomputed).
template<class T, bool Tait, bool Intrinsic>
ORIENT_BATCH_ALWAYS_INLINE bool euler_arguments(T qi, T qj, T qk, T w, T k2, T flip, T& ym, T& xm,
                                                T& y0, T& x0, T& y2, T& x2) {
    const auto [a, b, c, d] = euler_components<T, Tait>(qi, qj, qk, w);
    const T A = a * a + b * b, C = c * c + d * d;
    const bool rejected = euler_element_rejected(A, C);
    const bool low = C <= k2 * A;
    const bool high = !low & (A <= k2 * C);
    const bool locked = low | high;
    // Middle angle: proper t2 = 2·atan2(|cd|, |ab|) = atan2(2|ab||cd|, A − C) (in [0, π]);
    // Tait–Bryan m = atan2(2(w q_j − q_i q_k), |ab||cd|) as the scalar euler_middle; |ab||cd| =
    // √(A·C), here its square (A·C ≤ 2^122 in float, 2^1002 in double within the range), and
    // 2|ab||cd| as √(4·A·C) (the factor 4 is exact, so the root is exactly twice √(A·C)).
    if constexpr (Tait)
        ym = T(2) * (w * qj - qi * qk), xm = A * C;
    else
        ym = T(4) * (A * C), xm = A - C;
    // The outer angles from the scalar to_euler's atan2 arguments, chosen per element: at low lock
    // the determined slot takes t1 + t3 = arg((a + ib)²), at high lock t3 − t1 = arg((c + id)²)
    // (extrinsic: its negative, −atan2(y, x) = atan2(−y, x)), and the other slot atan2(0, 1) = 0.
    const T ab2 = T(2) * a * b, abd = a * a - b * b;
    const T cd2 = T(2) * c * d, cdd = c * c - d * d;
    const T y0n = b * c - a * d, x0n = a * c + b * d;
    const T y2n = b * c + a * d, x2n = a * c - b * d;
    if constexpr (Intrinsic) {
        y0 = select(locked, T(0), y0n), x0 = select(locked, T(1), x0n);
        y2 = flip * select(low, ab2, select(high, cd2, y2n));
        x2 = select(low, abd, select(high, cdd, x2n));
    } else {
        y0 = select(low, ab2, select(high, -cd2, y0n));
        x0 = select(low, abd, select(high, cdd, x0n));
        y2 = flip * select(locked, T(0), y2n), x2 = select(locked, T(1), x2n);
    }
    return rejected;
}

/// The block of elements the vectorised to_euler takes through euler_arguments and then
/// euler_angles: two loops (float: three) over the block instead of one over the array, each with
/// a shorter dependency chain per element, so that the processor overlaps more elements (one
/// loop over the array took 1.4 times as long in float, 1.1 times in double: AVX2 on Zen 5,
/// docs/speed.md). The block's intermediate arrays stay in L1.
inline constexpr std::size_t euler_kernel_block = 64;

/// atan2(y, x) made canonical: −π (y = −0 or a negative y that rounds it there, x < 0) is π.
template<class T>
ORIENT_BATCH_ALWAYS_INLINE T canonical_angle(T t) {
    const T p = pi<T>();
    return select(t <= -p, p, t);
}

/// The angles of m ≤ euler_kernel_block elements from euler_arguments' arguments: middle[e] =
/// atan2(ym[e], xm[e]), t0[e] and t2[e] the outer angles, canonical (in (−π, π]). float: by
/// atan2_float_two_point in its two stages, each a loop over the block; double: by
/// atan2_compensated, one loop.
template<class T, bool Tait>
inline void euler_angles(const T* ym, const T* xm, const T* y0, const T* x0, const T* y2,
                         const T* x2, std::size_t m, T* middle, T* t0, T* t2) {
    if constexpr (std::is_same_v<T, float>) {
        namespace od = orient::detail;
        constexpr std::size_t B = euler_kernel_block;
        alignas(64) float r[3][B], r_lo[3][B], k[3][B];
        alignas(64) std::uint32_t signs[3][B];
        // Tait–Bryan: xm = |ab||cd| ≥ +0; proper: ym = 2|ab||cd| ≥ +0.
        detail::for_each_index(m, [&](std::size_t e) ORIENT_BATCH_LOOP_BODY {
            od::atan2_float_two_point_reduce<Tait, !Tait>(ym[e], xm[e], r[0][e], r_lo[0][e],
                                                          k[0][e], signs[0][e]);
            od::atan2_float_two_point_reduce(y0[e], x0[e], r[1][e], r_lo[1][e], k[1][e],
                                             signs[1][e]);
            od::atan2_float_two_point_reduce(y2[e], x2[e], r[2][e], r_lo[2][e], k[2][e],
                                             signs[2][e]);
        });
        detail::for_each_index(m, [&](std::size_t e) ORIENT_BATCH_LOOP_BODY {
            middle[e] = od::atan2_float_two_point_finish(r[0][e], r_lo[0][e], k[0][e], signs[0][e]);
            t0[e] = canonical_angle(
                od::atan2_float_two_point_finish(r[1][e], r_lo[1][e], k[1][e], signs[1][e]));
            t2[e] = canonical_angle(
                od::atan2_float_two_point_finish(r[2][e], r_lo[2][e], k[2][e], signs[2][e]));
        });
    } else {
        constexpr auto atan2_rounded = euler_atan2<T>;
        detail::for_each_index(m, [&](std::size_t e) ORIENT_BATCH_LOOP_BODY {
            middle[e] = atan2_rounded(ym[e], xm[e]);
            t0[e] = canonical_angle(atan2_rounded(y0[e], x0[e]));
            t2[e] = canonical_angle(atan2_rounded(y2[e], x2[e]));
        });
    }
}

/// The squares A = |a + ib|², C = |c + id|² euler_arguments forms, by the same expressions.
template<class T, bool Tait>
ORIENT_BATCH_ALWAYS_INLINE std::array<T, 2> euler_squares(T qi, T qj, T qk, T w) {
    const auto [a, b, c, d] = euler_components<T, Tait>(qi, qj, qk, w);
    return {a * a + b * b, c * c + d * d};
}

/// The lock flag euler_arguments decides, from the same squares.
template<class T, bool Tait>
ORIENT_BATCH_ALWAYS_INLINE bool euler_element_locked(T qi, T qj, T qk, T w, T k2) {
    const auto [A, C] = euler_squares<T, Tait>(qi, qj, qk, w);
    return (C <= k2 * A) | (A <= k2 * C);
}

/// to_euler of elements [0, n) given as component arrays in the layout's roles (qk not yet
/// multiplied by eps), into three angle arrays and optional lock flags; the elements
/// euler_element_rejected names are recomputed by the scalar path.
template<class T, bool Tait, bool Intrinsic>
inline void euler_kernel(const T* qi, const T* qj, const T* qk, const T* qw, std::size_t n,
                         const orient::detail::EulerLayout& L, T k, T* o0, T* o1, T* o2,
                         bool* locked) {
    const T eps = T(L.eps), flip = (Tait && L.eps < 0) ? T(-1) : T(1), k2 = k * k;
    int rejected = 0;
    constexpr std::size_t B = euler_kernel_block;
    alignas(64) T ym[B], xm[B], y0[B], x0[B], y2[B], x2[B];
    for (std::size_t begin = 0; begin < n; begin += B) {
        const std::size_t m = std::min(B, n - begin);
        const T *bi = qi + begin, *bj = qj + begin, *bk = qk + begin, *bw = qw + begin;
        rejected |= int(detail::any_index<int>(m, [&](std::size_t e) ORIENT_BATCH_LOOP_BODY {
            return euler_arguments<T, Tait, Intrinsic>(bi[e], bj[e], bk[e] * eps, bw[e], k2, flip,
                                                       ym[e], xm[e], y0[e], x0[e], y2[e], x2[e]);
        }));
        // The middle angle's √(A·C) (or √(4·A·C)), in a pass of its own: on x86 the vector
        // square root instruction, which runs in the divider beside the other loops' arithmetic
        // (orient/batch/square_root.hpp: ZYX float, AVX2, 10.7 → 9.7 cycles per element).
        square_roots_in_place(Tait ? xm : ym, m);
        // Intrinsic: t2 is the first angle, t0 the third; extrinsic the other way round.
        euler_angles<T, Tait>(ym, xm, y0, x0, y2, x2, m, o1 + begin, (Intrinsic ? o2 : o0) + begin,
                              (Intrinsic ? o0 : o2) + begin);
    }
    if (locked)
        for (std::size_t e = 0; e < n; ++e)
            locked[e] = euler_element_locked<T, Tait>(qi[e], qj[e], qk[e] * eps, qw[e], k2);
    if (!rejected) return;
    // The elements euler_arguments rejected, by the same test on the same squares (not the whole
    // element again).
    for (std::size_t e = 0; e < n; ++e) {
        const auto [A, C] = euler_squares<T, Tait>(qi[e], qj[e], qk[e] * eps, qw[e]);
        if (!euler_element_rejected(A, C)) continue;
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

/// euler_kernel with the layout and lock threshold bound, for call_kernel.
template<class T>
struct EulerKernel {
    const orient::detail::EulerLayout& L;
    T k;
    void operator()(const T* qi, const T* qj, const T* qk, const T* qw, std::size_t n, T* o0, T* o1,
                    T* o2, bool* locked) const {
        euler_kernel<T>(qi, qj, qk, qw, n, L, k, o0, o1, o2, locked);
    }
};

/// A three-axis sequence decoded for to_quat, as orient::detail::axis_rotation_product and
/// three_axis_quat compose it: the factors u0 ⊗ u1 ⊗ u2 about axes b0, b1, b2 with angles the
/// sequence's (first, second, third) for intrinsic sequences and (third, second, first) for
/// extrinsic ones; (a, b, d) the indices of b0, b1 and the remaining axis, σ = ±1 with
/// e_a × e_b = σ e_d, and whether b2 = e_d (Tait–Bryan) or e_a (proper Euler).
struct EulerQuatLayout {
    bool intrinsic, tait;
    int a, b, d;
    int sigma;
    explicit EulerQuatLayout(const EulerSequence& s) : intrinsic(s.is_intrinsic()) {
        const Axis b0 = intrinsic ? s.axis(0) : s.axis(2), b1 = s.axis(1),
                   b2 = intrinsic ? s.axis(2) : s.axis(0);
        a = index(b0), b = index(b1), d = 3 - a - b;
        sigma = (b - a + 3) % 3 == 1 ? 1 : -1;
        tait = index(b2) == d;
    }
};

/// Whether the Euler to_quat kernel leaves the element to the scalar pass: a half-angle outside
/// sincos's range (or not finite), or w = 0 (canonical()'s tie-break).
template<class T>
ORIENT_BATCH_ALWAYS_INLINE bool euler_quat_rejected(T e0, T e1, T e2, T w) {
    using orient::detail::sincos_reduces;
    const bool r0 = sincos_reduces(e0 / T(2)), r1 = sincos_reduces(e1 / T(2)),
               r2 = sincos_reduces(e2 / T(2));
    return (!r0) | (!r1) | (!r2) | (w == T(0));
}

/// One element of the Euler to_quat kernel: the product of orient::detail::axis_rotation_product
/// (the same products and sums, in the same order) of the factors' angles t0, t1, t2, with
/// sin and cos by orient's sincos, made canonical (w ≥ 0); v0, v1, v2 are the components at
/// indices a, b, d.
template<class T, bool Tait>
ORIENT_BATCH_ALWAYS_INLINE void euler_quat_element(T t0, T t1, T t2, T sigma, T& v0, T& v1, T& v2,
                                                   T& w) {
    const auto u0 = orient::detail::sincos<T, true>(t0 / T(2));
    const auto u1 = orient::detail::sincos<T, true>(t1 / T(2));
    const auto u2 = orient::detail::sincos<T, true>(t2 / T(2));
    const T c0 = u0.cos, s0 = u0.sin, c1 = u1.cos, s1 = u1.sin, c2 = u2.cos, s2 = u2.sin;
    const T pw = c0 * c1, p0 = s0 * c1, p1 = c0 * s1, p2 = sigma * (s0 * s1);
    T qw, q0, q1, q2;
    if constexpr (Tait) {
        qw = pw * c2 - s2 * p2;
        q0 = p0 * c2 + sigma * (s2 * p1);
        q1 = p1 * c2 - sigma * (s2 * p0);
        q2 = p2 * c2 + s2 * pw;
    } else {
        qw = pw * c2 - s2 * p0;
        q0 = p0 * c2 + s2 * pw;
        q1 = p1 * c2 + sigma * (s2 * p2);
        q2 = p2 * c2 - sigma * (s2 * p1);
    }
    const T sg = canonical_sign(qw);
    v0 = q0 * sg, v1 = q1 * sg, v2 = q2 * sg, w = qw * sg;
}

/// The Euler to_quat kernel over elements [0, n): the sequence's angles in three arrays, the
/// quaternions into four (x, y, z, w). Returns whether any element is to be recomputed by the
/// scalar pass (euler_quat_rejected); those have w marked (NaN, mark_rejected).
template<class T, bool Tait>
inline bool euler_quat_kernel(const EulerQuatLayout& L, const T* e0, const T* e1, const T* e2,
                              std::size_t n, T* ox, T* oy, T* oz, T* ow) {
    const T* t0 = L.intrinsic ? e0 : e2;
    const T* t2 = L.intrinsic ? e2 : e0;
    T* o[3] = {ox, oy, oz};
    T *v0 = o[L.a], *v1 = o[L.b], *v2 = o[L.d];
    const T sigma = T(L.sigma);
    return detail::any_index<int>(n, [&](std::size_t e) ORIENT_BATCH_LOOP_BODY {
        euler_quat_element<T, Tait>(t0[e], e1[e], t2[e], sigma, v0[e], v1[e], v2[e], ow[e]);
        const bool r = euler_quat_rejected(e0[e], e1[e], e2[e], ow[e]);
        ow[e] = mark_rejected(r, ow[e]);
        return r;
    });
}

template<class T>
inline bool euler_quat_kernel(const EulerQuatLayout& L, const T* e0, const T* e1, const T* e2,
                              std::size_t n, T* ox, T* oy, T* oz, T* ow) {
    return L.tait ? euler_quat_kernel<T, true>(L, e0, e1, e2, n, ox, oy, oz, ow)
                  : euler_quat_kernel<T, false>(L, e0, e1, e2, n, ox, oy, oz, ow);
}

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
            if constexpr (detail::angle_kernels_compiled<T>) {
                if (detail::angle_kernels_run<T>()) {
                    constexpr std::size_t B = detail::euler_block;
                    alignas(64) T c[4][B], o[3][B];
                    for (std::size_t b = begin; b < end; b += B) {
                        const std::size_t m = std::min(B, end - b);
                        for (std::size_t e = 0; e < m; ++e) {
                            const Quat<T>& qe = pq[b + e];
                            const T v[3] = {qe.x, qe.y, qe.z};
                            c[0][e] = v[L.i], c[1][e] = v[L.j], c[2][e] = v[L.k], c[3][e] = qe.w;
                        }
                        detail::call_kernel<T>(detail::EulerKernel<T>{L, k}, c[0], c[1], c[2], c[3],
                                               m, o[0], o[1], o[2], pl ? pl + b : nullptr);
                        detail::for_each_index(m, [&](std::size_t e) ORIENT_BATCH_LOOP_BODY {
                            po[b + e] = {o[0][e], o[1][e], o[2][e]};
                        });
                    }
                    return;
                }
            }
            for (std::size_t i = begin; i < end; ++i) {
                bool lk;
                po[i] = detail::euler_of(pq[i], L, k, lk);
                if (pl) pl[i] = lk;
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
            if constexpr (detail::angle_kernels_compiled<T>) {
                if (detail::angle_kernels_run<T>()) {
                    const T* v[3] = {qx + begin, qy + begin, qz + begin};
                    detail::call_kernel<T>(detail::EulerKernel<T>{L, k}, v[L.i], v[L.j], v[L.k],
                                           qw + begin, end - begin, o0 + begin, o1 + begin,
                                           o2 + begin, pl ? pl + begin : nullptr);
                    return;
                }
            }
            for (std::size_t i = begin; i < end; ++i) {
                bool lk;
                const std::array<T, 3> a =
                    detail::euler_of(Quat<T>::from_xyzw(qx[i], qy[i], qz[i], qw[i]), L, k, lk);
                o0[i] = a[0], o1[i] = a[1], o2[i] = a[2];
                if (pl) pl[i] = lk;
            }
        },
        detail::costly_elements_per_thread);
}

/// out[i] = to_quat(EulerAngles(s, angles[i])) (w ≥ 0): for float and double by the vectorised
/// kernel (within a few ulps of the scalar result; see the file comment), for other types bit
/// for bit. Any angles (those beyond 2^22 and non-finite ones get the scalar's result). Throws
/// invalid_input for a sequence of fewer than three axes.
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
    if constexpr (detail::angle_kernels_compiled<T>) {
        if (detail::angle_kernels_run<T>()) {
            const detail::EulerQuatLayout L(s);
            using Block = T[detail::angle_block];
            detail::run(
                policy, angles.size(),
                [=](std::size_t begin, std::size_t end) {
                    detail::angle_blocks<T, 3, 4>(
                        begin, end,
                        [pa](Block* c, std::size_t e, std::size_t i) {
                            c[0][e] = pa[i][0], c[1][e] = pa[i][1], c[2][e] = pa[i][2];
                        },
                        [L](Block* c, Block* o, std::size_t m) {
                            return detail::euler_quat_kernel<T>(L, c[0], c[1], c[2], m, o[0], o[1],
                                                                o[2], o[3]);
                        },
                        [po](Block* o, std::size_t e, std::size_t i) {
                            po[i] = Quat<T>::from_xyzw(o[0][e], o[1][e], o[2][e], o[3][e]);
                        },
                        [=](Block* o, std::size_t e, std::size_t i) {
                            if (detail::is_marked(o[3][e]))
                                po[i] = detail::quat_of(pa[i][0], pa[i][1], pa[i][2], a0, a1, a2,
                                                        intrinsic);
                        });
                },
                detail::costly_elements_per_thread);
            return;
        }
    }
    detail::run(
        policy, angles.size(),
        [=](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i)
                po[i] = detail::quat_of(pa[i][0], pa[i][1], pa[i][2], a0, a1, a2, intrinsic);
        },
        detail::costly_elements_per_thread);
}

/// The same, structure of arrays. `out` may be the very arrays of `angles` (in place: first,
/// second, third as three of x, y, z, w, each element's angles read before it is written).
template<Scalar T>
inline void to_quat(std::type_identity_t<EulerAnglesSoA<const T>> angles, const EulerSequence& s,
                    const QuatSoA<T>& out, const parallel& policy = parallel()) {
    detail::check_three_axis("to_quat", s);
    detail::check_sizes("to_quat", angles.size(), out.size());
    const Axis a0 = s.axis(0), a1 = s.axis(1), a2 = s.axis(2);
    const bool intrinsic = s.is_intrinsic();
    const T *e0 = angles.first.data(), *e1 = angles.second.data(), *e2 = angles.third.data();
    T *ox = out.x.data(), *oy = out.y.data(), *oz = out.z.data(), *ow = out.w.data();
    if constexpr (detail::angle_kernels_compiled<T>) {
        if (detail::angle_kernels_run<T>()) {
            const detail::EulerQuatLayout L(s);
            detail::run(
                policy, angles.size(),
                [=](std::size_t begin, std::size_t end) {
                    // The angles of each block are copied first (the output may be the input),
                    // and the kernel writes straight into the output.
                    constexpr std::size_t B = detail::angle_block;
                    alignas(64) T c[3][B];
                    for (std::size_t b = begin; b < end; b += B) {
                        const std::size_t m = std::min(B, end - b);
                        std::copy(e0 + b, e0 + b + m, c[0]);
                        std::copy(e1 + b, e1 + b + m, c[1]);
                        std::copy(e2 + b, e2 + b + m, c[2]);
                        const bool rejected = detail::call_kernel<T>(
                            [&L](const T* t0, const T* t1, const T* t2, std::size_t n, T* x, T* y,
                                 T* z, T* w) {
                                return detail::euler_quat_kernel<T>(L, t0, t1, t2, n, x, y, z, w);
                            },
                            c[0], c[1], c[2], m, ox + b, oy + b, oz + b, ow + b);
                        if (!rejected) continue;
                        for (std::size_t e = 0; e < m; ++e)
                            if (detail::is_marked(ow[b + e])) {
                                const Quat<T> q = detail::quat_of(c[0][e], c[1][e], c[2][e], a0, a1,
                                                                  a2, intrinsic);
                                ox[b + e] = q.x, oy[b + e] = q.y, oz[b + e] = q.z, ow[b + e] = q.w;
                            }
                    }
                },
                detail::costly_elements_per_thread);
            return;
        }
    }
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

ORIENT_BATCH_DIAGNOSTICS_END
