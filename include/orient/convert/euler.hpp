// orient/convert/euler.hpp: Euler angles ⇄ quaternion, for all 24 conventions and for one- and
// two-axis sequences.
//
// Conventions: see orient/euler.hpp. Intrinsic "ABC"(a, b, c) = R_A(a) R_B(b) R_C(c); extrinsic
// "abc"(a, b, c) = R_c(c) R_b(b) R_a(a). Radians.
//
// The decomposition is the direct method of Bernardes & Viollet (2022, "Quaternion to Euler
// angles conversion: a direct, general and computationally efficient method", PLoS ONE 17(11)):
// the middle angle from 2·atan2(hypot(c, d), hypot(a, b)) and the outer ones from the half sum
// and half difference atan2(b, a), atan2(d, c), with no asin/acos anywhere, so it is accurate at
// and near gimbal lock. Tait–Bryan sequences are turned into proper Euler ones by a fixed change
// of the quaternion's components.
#pragma once

#include "../detail/atan2.hpp"
#include "../detail/sincos.hpp"
#include "../euler.hpp"
#include "axis_angle.hpp"

#include <cmath>
#include <type_traits>

namespace orient {

namespace detail {

/// Whether to_quat(EulerAngles<T>) takes the half-angles' sin and cos from orient's sincos in
/// lanes (sincos_lanes) rather than the C library's: float and double where the lanes are one
/// vector evaluation (GCC, Clang); float where the compiler's own vectoriser carries the batch
/// kernels (elsewhere: measured 23 against 25 ns with the lanes one at a time, ZYX).
template<class T>
inline constexpr bool sincos_lanes_preferred =
    ((std::is_same_v<T, float> || std::is_same_v<T, double>)&&sincos_lanes_vectorised) ||
    (std::is_same_v<T, float> && batch::detail::angle_kernels_vectorise<T>);

/// The product u0 ⊗ u1 ⊗ u2 of the rotations about coordinate axes b0, b1, b2 (no two consecutive
/// equal) by angles t0, t1, t2, each (sin(t/2)·e_b, cos(t/2)) as rotation_about makes it,
/// multiplied as (u0 ⊗ u1) ⊗ u2 with the known zero components of the factors left out: in the
/// frame (e_a, e_b, e_d) of the first two axes, e_a × e_b = σ e_d, the third axis is e_d
/// (Tait–Bryan) or e_a (proper Euler).
template<Scalar T>
inline Quat<T> axis_rotation_product(Axis b0, const T& t0, Axis b1, const T& t1, Axis b2,
                                     const T& t2) {
    using std::cos;
    using std::sin;
    const T h0 = t0 / T(2), h1 = t1 / T(2), h2 = t2 / T(2);
    T c0, s0, c1, s1, c2, s2;
    if constexpr (sincos_lanes_preferred<T>) {
        // The three half-angles' sin and cos by orient's branch-free sincos in one vector
        // evaluation (sincos_lanes): the batch kernel's values, so the two agree bit for bit,
        // and faster than three calls of the C library's (measured in sincos_lanes' comment).
        // |h| beyond its range: the C library's.
        const bool r0 = sincos_reduces(h0), r1 = sincos_reduces(h1), r2 = sincos_reduces(h2);
        if (r0 & r1 & r2) [[likely]] {
            const std::array<SinCos<T>, 4> u = sincos_lanes<T>({h0, h1, h2, T(0)});
            c0 = u[0].cos, s0 = u[0].sin, c1 = u[1].cos, s1 = u[1].sin, c2 = u[2].cos,
            s2 = u[2].sin;
        } else {
            c0 = cos(h0), s0 = sin(h0), c1 = cos(h1), s1 = sin(h1), c2 = cos(h2), s2 = sin(h2);
        }
    } else {
        c0 = cos(h0), s0 = sin(h0), c1 = cos(h1), s1 = sin(h1), c2 = cos(h2), s2 = sin(h2);
    }
    const int a = index(b0), b = index(b1), d = 3 - a - b;
    const T sigma = (b - a + 3) % 3 == 1 ? T(1) : T(-1);
    // u0 ⊗ u1 = (c0 c1, s0 c1 e_a + c0 s1 e_b + s0 s1 e_a × e_b).
    const T pw = c0 * c1, p0 = s0 * c1, p1 = c0 * s1, p2 = sigma * (s0 * s1);
    T w, v0, v1, v2;
    if (index(b2) == d) { // ⊗ (c2, s2 e_d): e_a × e_d = −σ e_b, e_b × e_d = σ e_a
        w = pw * c2 - s2 * p2;
        v0 = p0 * c2 + sigma * (s2 * p1);
        v1 = p1 * c2 - sigma * (s2 * p0);
        v2 = p2 * c2 + s2 * pw;
    } else { // ⊗ (c2, s2 e_a): e_b × e_a = −σ e_d, e_d × e_a = σ e_b
        w = pw * c2 - s2 * p0;
        v0 = p0 * c2 + s2 * pw;
        v1 = p1 * c2 + sigma * (s2 * p2);
        v2 = p2 * c2 - sigma * (s2 * p1);
    }
    // Placed by conditionals on the indices (the same from call to call over one sequence, so
    // well predicted) rather than stored to v[a], v[b], v[d]: stores to computed stack slots and
    // the reloads behind them held up the loop over elements.
    const auto component = [&](int n) { return n == a ? v0 : n == b ? v1 : v2; };
    return Quat<T>::from_xyzw(component(0), component(1), component(2), w);
}

/// The quaternion of a three-axis sequence's angles, before the sign rule: R_A(e0) R_B(e1) R_C(e2)
/// for intrinsic "ABC", R_c(e2) R_b(e1) R_a(e0) for extrinsic "abc".
template<Scalar T>
inline Quat<T> three_axis_quat(const T& e0, const T& e1, const T& e2, Axis a0, Axis a1, Axis a2,
                               bool intrinsic) {
    return intrinsic ? axis_rotation_product(a0, e0, a1, e1, a2, e2)
                     : axis_rotation_product(a2, e2, a1, e1, a0, e0);
}

} // namespace detail

/// The quaternion of Euler angles, w ≥ 0. Every sequence (1 to 3 axes, either frame) is the
/// product of rotations about coordinate axes in the order the convention states (three axes:
/// detail::axis_rotation_product, the product with its zero terms left out). The half-angles'
/// sin and cos of three-axis sequences, float and double: orient's sincos
/// (orient/detail/sincos.hpp: float correctly rounded but within 2^−12 ulp of a tie, double within
/// 0.81 ulp), in one vector evaluation with GCC and Clang (detail::sincos_lanes_preferred): faster
/// than the C library's, and the batch kernel's, so the two agree. Otherwise, and for one- and
/// two-axis sequences, the C library's.
template<Scalar T>
inline Quat<T> to_quat(const EulerAngles<T>& e) {
    const EulerSequence& s = e.sequence;
    if (s.size() == 3)
        return canonical(detail::three_axis_quat(e[0], e[1], e[2], s.axis(0), s.axis(1), s.axis(2),
                                                 s.is_intrinsic()));
    Quat<T> q = rotation_about(s.axis(0), e[0]);
    for (int i = 1; i < s.size(); ++i) {
        const Quat<T> r = rotation_about(s.axis(i), e[i]);
        q = s.is_intrinsic() ? q * r : r * q;
    }
    return canonical(q);
}

/// The default gimbal-lock tolerance: the middle angle within 2ε radians of its limit. At this
/// distance setting the third angle to 0 changes the rotation by at most 4ε, within the
/// conversion's error bound; a looser tolerance τ (a UI may want 1e-6) costs up to 2τ.
template<Scalar T>
inline T default_gimbal_lock_tolerance() {
    return T(2) * epsilon<T>();
}

namespace detail {

/// A three-axis sequence seen as the extrinsic proper-Euler decomposition
/// R = R_i(t3) R_j(t2) R_i(t1) that the Bernardes–Viollet method computes: the axes, the sign of
/// the permutation, and how the sequence's own outer angles map to (t1, t3). The middle angle is
/// kept in the sequence's own terms (Tait–Bryan m = t2 − π/2) so that no rounded π/2 is added.
struct EulerLayout {
    int i, j, k;    // extrinsic axes in order of application (k: third axis of the sequence)
    bool tait;      // Tait–Bryan: the sequence's third angle is eps · t3
    int eps;        // +1 when (i, j, k) is a cyclic permutation of (0, 1, 2), −1 otherwise
    bool intrinsic; // the sequence's angles are (t3, m, t1) rather than (t1, m, t3)

    constexpr EulerLayout() : i(0), j(1), k(2), tait(true), eps(1), intrinsic(true) {}
    constexpr explicit EulerLayout(const EulerSequence& s) {
        const EulerSequence ext = s.is_intrinsic() ? s.with_other_frame() : s;
        i = index(ext.axis(0));
        j = index(ext.axis(1));
        tait = ext.is_tait_bryan();
        k = tait ? index(ext.axis(2)) : 3 - i - j;
        eps = ((j - i + 3) % 3 == 1) ? 1 : -1;
        intrinsic = s.is_intrinsic();
    }

    /// The sequence's angles (letters' order) to (t1, m, t3), and back: an involution.
    template<class T>
    constexpr std::array<T, 3> to_internal(const std::array<T, 3>& a) const {
        std::array<T, 3> t = intrinsic ? std::array<T, 3>{a[2], a[1], a[0]} : a;
        if (tait && eps < 0) t[2] = -t[2];
        return t;
    }
    template<class T>
    constexpr std::array<T, 3> from_internal(std::array<T, 3> t) const {
        if (tait && eps < 0) t[2] = -t[2];
        return intrinsic ? std::array<T, 3>{t[2], t[1], t[0]} : t;
    }
};

/// The layouts of the 24 three-axis sequences, decoded at compile time, at
/// 9·axis(0) + 3·axis(1) + axis(2) + 27·extrinsic (entries with a repeated axis are unused).
inline constexpr std::array<EulerLayout, 54> euler_layouts = [] {
    std::array<EulerLayout, 54> t{};
    for (int f = 0; f < 2; ++f)
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                for (int c = 0; c < 3; ++c)
                    if (a != b && b != c)
                        t[static_cast<std::size_t>(9 * a + 3 * b + c + 27 * f)] =
                            EulerLayout(EulerSequence(
                                static_cast<Axis>(a), static_cast<Axis>(b), static_cast<Axis>(c),
                                f ? EulerFrame::extrinsic : EulerFrame::intrinsic));
    return t;
}();

/// The layout of a three-axis sequence, from the table. Precondition: s.size() == 3.
inline const EulerLayout& euler_layout(const EulerSequence& s) {
    return euler_layouts[static_cast<std::size_t>(9 * index(s.axis(0)) + 3 * index(s.axis(1)) +
                                                  index(s.axis(2)) + (s.is_extrinsic() ? 27 : 0))];
}

/// An atan2 result mapped into (−π, π] (atan2 gives −π for y = −0, x < 0).
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE T half_open(const T& a) {
    return a <= -pi<T>() ? pi<T>() : a;
}

/// atan2_rounded(y, x) mapped into (−π, π] by half_open.
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE T atan2_half_open(const T& y, const T& x) {
    return half_open(atan2_rounded(y, x));
}

/// The Bernardes–Viollet decomposition of q (need not be unit: every quantity is a ratio).
/// With (a, b, c, d) the method's components, Σ = arg(a + ib) = (t1 + t3)/2 and
/// Δ = arg(c + id) = (t3 − t1)/2; each output angle is read off one atan2 of a product of these
/// complex numbers, so no angle is formed by adding rounded angles or a rounded 2π:
///   t1 = arg((a + ib)(c − id)),  t3 = arg((a + ib)(c + id)),
///   proper middle t2 = 2·arg(|ab| + i|cd|), Tait–Bryan middle t2 − π/2 = 2·arg((|ab| + |cd|) +
///   i(|cd| − |ab|)).
template<Scalar T>
struct EulerParts {
    T a, b, c, d; // the method's components
    T nab, ncd;   // |a + ib|, |c + id|: cos(t2/2), sin(t2/2) up to the norm of q
};

template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE EulerParts<T> euler_parts(const Quat<T>& q, const EulerLayout& L) {
    using std::sqrt;
    const T qv[3] = {q.x, q.y, q.z};
    const T qi = qv[L.i], qj = qv[L.j], qk = L.eps > 0 ? qv[L.k] : -qv[L.k];
    EulerParts<T> p;
    if (L.tait) {
        p.a = q.w - qj, p.b = qi + qk, p.c = qj + q.w, p.d = qk - qi;
    } else {
        p.a = q.w, p.b = qi, p.c = qj, p.d = qk;
    }
    p.nab = sqrt(p.a * p.a + p.b * p.b);
    p.ncd = sqrt(p.c * p.c + p.d * p.d);
    return p;
}

/// The arguments (y, x) of one atan2.
template<Scalar T>
struct Atan2Arguments {
    T y, x;
};

/// The middle angle's atan2 arguments (y, x): proper Euler (|cd|, |ab|), the angle is twice their
/// atan2; Tait–Bryan (2(w q_j − q_i q_k), |ab|·|cd|), the angle is their atan2.
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE Atan2Arguments<T>
euler_middle_arguments(const Quat<T>& q, const EulerParts<T>& p, const EulerLayout& L) {
    if (!L.tait) return {p.ncd, p.nab};
    const T qv[3] = {q.x, q.y, q.z};
    const T qk = L.eps > 0 ? qv[L.k] : -qv[L.k];
    return {T(2) * (q.w * qv[L.j] - qv[L.i] * qk), p.nab * p.ncd};
}

/// The middle angle from the atan2 of its arguments (euler_middle_arguments).
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE T euler_middle_from_atan2(const T& a, const EulerLayout& L) {
    return L.tait ? a : T(2) * a;
}

/// The middle angle in the sequence's own range. Proper Euler: t2 = 2·atan2(|cd|, |ab|).
/// Tait–Bryan: m = t2 − π/2, whose sine is (|cd|² − |ab|²)/n and cosine 2|ab||cd|/n; the
/// difference of squares is 4(w·q_j − q_i·q_k) exactly in the components (c² − a² = 4 w q_j,
/// d² − b² = −4 q_i q_k), so m = atan2(2(w q_j − q_i q_k), |ab|·|cd|) with no cancellation
/// between rounded norms near the lock.
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE T euler_middle(const Quat<T>& q, const EulerParts<T>& p,
                                          const EulerLayout& L) {
    const Atan2Arguments<T> m = euler_middle_arguments(q, p, L);
    return euler_middle_from_atan2(atan2_rounded(m.y, m.x), L);
}

/// Which limit, if any, the middle angle is within `tolerance` of: internal t2 ≤ τ (low: only
/// t1 + t3 is determined) or π − t2 ≤ τ (high: only t3 − t1 is).
enum class EulerLock { none, low, high };

/// The lock test's threshold k = tan(τ/2) for tolerance τ (t2 ≤ τ ⇔ |cd| ≤ k·|ab|). When
/// (τ/2)² < ε/2, tan(τ/2) = τ/2 (1 + (τ/2)²/3 + …) rounds to τ/2 itself, which is then returned
/// without calling tan: the default tolerance 2ε is such a case.
template<Scalar T>
inline T gimbal_lock_threshold(const T& tolerance) {
    using std::tan;
    const T h = tolerance / T(2);
    return h * h < epsilon<T>() / T(2) ? h : tan(h);
}

/// The lock test with threshold k = gimbal_lock_threshold(τ).
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE EulerLock euler_lock(const EulerParts<T>& p, const T& k) {
    if (p.ncd <= k * p.nab) return EulerLock::low;
    if (p.nab <= k * p.ncd) return EulerLock::high;
    return EulerLock::none;
}

/// x + 2πn with n chosen to bring it nearest to `ref`; 2π is applied as a two-part constant
/// (hi + lo, lo = 2 sin(π_T)), so a shift adds no more than one rounding.
template<Scalar T>
inline T unwrap_near(const T& x, const T& ref) {
    using std::round;
    using std::sin;
    static const T lo = T(2) * sin(pi<T>());
    const T n = round((ref - x) / two_pi<T>());
    if (n == T(0)) return x;
    return (x + n * two_pi<T>()) + n * lo;
}

/// Completes a one- or two-axis sequence to the three-axis Tait–Bryan sequence that begins with
/// it (same frame); for one axis A, the Tait–Bryan sequence A, A+1, A+2 (cyclic).
inline EulerSequence completed_sequence(const EulerSequence& s) {
    const int a = index(s.axis(0));
    const int b = s.size() >= 2 ? index(s.axis(1)) : (a + 1) % 3;
    return EulerSequence(static_cast<Axis>(a), static_cast<Axis>(b), static_cast<Axis>(3 - a - b),
                         s.frame());
}

/// The result of to_euler from the internal angles (t1, middle, t3): the sequence's own angles,
/// a Tait–Bryan third angle's −π turned into π.
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE EulerResult<T>
euler_result_from_internal(const std::array<T, 3>& t, const EulerSequence& s, const EulerLayout& L,
                           bool locked) {
    std::array<T, 3> a = L.from_internal(t);
    // The sign flip of a Tait–Bryan third angle can turn π into −π.
    for (std::size_t n : {std::size_t(0), std::size_t(2)})
        if (a[n] <= -pi<T>()) a[n] = pi<T>();
    return EulerResult<T>{EulerAngles<T>(s, a), locked, T(0)};
}

template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE EulerResult<T>
to_euler_three_axis(const Quat<T>& q, const EulerSequence& s, const T& lock_tolerance) {
    const EulerLayout& L = euler_layout(s);
    const EulerParts<T> p = euler_parts(q, L);
    const EulerLock lock = euler_lock(p, gimbal_lock_threshold(lock_tolerance));
    std::array<T, 3> t;
    if constexpr (batch::detail::angle_kernels_vectorise<T>) {
        // Away from the lock the three atan2 are independent: one vector evaluation
        // (atan2_rounded_lanes; the same values as the three calls below, at the cost of one).
        // Finite: the lanes skip the selects for infinite arguments. Finite q has safe squares
        // here (to_euler_any rescales the others), so every argument is finite and far below
        // 2^1023; q with an infinite component has |ab| or |cd| infinite and is locked, or one
        // of them NaN, and NaN arguments give NaN either way.
        if (lock == EulerLock::none) [[likely]] {
            const Atan2Arguments<T> m = euler_middle_arguments(q, p, L);
            const std::array<T, 4> a = atan2_rounded_lanes<T, true>(
                m.y, p.b * p.c - p.a * p.d, p.b * p.c + p.a * p.d, T(0), //
                m.x, p.a * p.c + p.b * p.d, p.a * p.c - p.b * p.d, T(1));
            t = {half_open(a[1]), euler_middle_from_atan2(a[0], L), half_open(a[2])};
            return euler_result_from_internal(t, s, L, false);
        }
    }
    t = {T(0), euler_middle(q, p, L), T(0)};
    // At lock the angle that is the sequence's third (t1 for intrinsic, t3 for extrinsic) is 0
    // and the other outer angle takes the determined sum (low) or difference (high).
    if (lock == EulerLock::low) {
        const T sum = atan2_half_open(T(2) * p.a * p.b, p.a * p.a - p.b * p.b); // t1 + t3
        (L.intrinsic ? t[2] : t[0]) = sum;
    } else if (lock == EulerLock::high) {
        const T diff = atan2_half_open(T(2) * p.c * p.d, p.c * p.c - p.d * p.d); // t3 − t1
        if (L.intrinsic)
            t[2] = diff;
        else
            t[0] = diff == pi<T>() ? diff : -diff;
    } else {
        t[0] = atan2_half_open(p.b * p.c - p.a * p.d, p.a * p.c + p.b * p.d);
        t[2] = atan2_half_open(p.b * p.c + p.a * p.d, p.a * p.c - p.b * p.d);
    }
    return euler_result_from_internal(t, s, L, lock != EulerLock::none);
}

/// to_euler for a one- or two-axis sequence (a projection; see to_euler), out of line so that
/// the three-axis path inlines into to_euler. q is in the range of safe squares.
template<Scalar T>
[[gnu::noinline]] EulerResult<T> to_euler_projection(const Quat<T>& q, const EulerSequence& s,
                                                     const T& lock_tolerance) {
    EulerResult<T> r;
    r.angles.sequence = s;
    if (s.size() == 1) {
        const T qv[3] = {q.x, q.y, q.z};
        const T u = qv[index(s.axis(0))];
        // Twist angle 2·arg(w + iu) as one atan2 of (w + iu)²: q and −q agree, no wrap needed.
        r.angles[0] = atan2_half_open(T(2) * q.w * u, q.w * q.w - u * u);
    } else {
        const EulerResult<T> full = to_euler_three_axis(q, completed_sequence(s), lock_tolerance);
        r.angles[0] = full.angles[0];
        r.angles[1] = full.angles[1];
        r.gimbal_lock = full.gimbal_lock;
    }
    r.projection_error = angle_between(normalize(q), to_quat(r.angles));
    return r;
}

/// to_euler, with the three-axis path inlined. The tolerance is taken by value: to_euler's
/// reference to a default-argument temporary, passed on into a function this large, draws a
/// false -Wmaybe-uninitialized from GCC 12 at the callers.
template<Scalar T>
inline EulerResult<T> to_euler_any(const Quat<T>& q, const EulerSequence& s, T lock_tolerance) {
    // |q|² over- or underflows (|q| beyond about 1e±150 in double): the same rotation from q
    // scaled by its largest component.
    if (!squared_norm_is_safe(squared_norm(q)) && is_finite(q) && max_abs(q) > T(0))
        return to_euler_any(q / max_abs(q), s, lock_tolerance);
    if (s.size() == 3) [[likely]]
        return to_euler_three_axis(q, s, lock_tolerance);
    return to_euler_projection(q, s, lock_tolerance);
}

} // namespace detail

/// Euler angles of the rotation q in sequence `s` (any of the 24 conventions, or a one- or
/// two-axis sequence).
///
/// Three-axis sequences: Tait–Bryan middle angle in [−π/2, π/2], proper Euler middle angle in
/// [0, π], the other two in (−π, π]. When the middle angle is within `lock_tolerance` radians of
/// a limit (gimbal lock) the result says so, its third angle is 0 and the first holds the whole
/// turn; the angles rebuild q either way: backward error ≤ 4ε, except just inside the default
/// tolerance, where the dropped part of the turn (up to 2τ = 4ε) adds to the rounding of the
/// locked angle: up to 4.75ε (double) and 4.08ε (float) measured by tests/properties_test.cpp.
///
/// One- and two-axis sequences cannot hold every rotation, so the result is a projection and its
/// `projection_error` is the angle it misses by. One axis A: the twist of q about A, the nearest
/// rotation about A. Two axes "AB": the first two angles of the Tait–Bryan sequence "ABC" (same
/// frame), third dropped; for intrinsic "AB" this keeps where q sends the missing body axis C (a
/// car's forward axis: its heading and pitch are exact), for extrinsic "ab" where q⁻¹ sends the
/// world axis c.
///
/// Precondition: q finite and non-zero; it need not be unit (the method is scale-invariant; huge
/// or tiny q is rescaled first).
/// `checked::to_euler` validates untrusted input.
template<Scalar T>
inline EulerResult<T> to_euler(const Quat<T>& q, const EulerSequence& s,
                               const T& lock_tolerance = default_gimbal_lock_tolerance<T>()) {
    return detail::to_euler_any(q, s, T(lock_tolerance));
}

/// Of all angle triples that build the rotation q in sequence `s`, the one nearest (Euclidean
/// distance in radians) to `previous`: the two aliases of a Tait–Bryan triple
/// (a + π, π − b, c + π) or of a proper Euler triple (a + π, −b, c + π), every angle shifted by
/// any multiple of 2π, and at gimbal lock the whole line of outer angles with the determined sum
/// or difference. For animation curves and gizmos that must not jump by 2π or flip at the pole;
/// the angles leave the canonical ranges to stay continuous. `previous.sequence` is ignored (its
/// angles are read in `s`'s letter order). Three-axis sequences only: for one and two axes the
/// result is `to_euler` with each angle unwrapped to the nearest 2π multiple of the previous one.
/// Precondition: q finite and non-zero, previous angles finite and at most about 1e300 in
/// magnitude (beyond, their sums overflow).
template<Scalar T>
inline EulerResult<T>
to_euler_nearest(const Quat<T>& q, const EulerSequence& s, const EulerAngles<T>& previous,
                 const T& lock_tolerance = default_gimbal_lock_tolerance<T>()) {
    using detail::unwrap_near;
    // |q|² over- or underflows (|q| beyond about 1e±150 in double): the same rotation from q
    // scaled by its largest component.
    if (!detail::squared_norm_is_safe(squared_norm(q)) && is_finite(q) && max_abs(q) > T(0))
        return to_euler_nearest(q / max_abs(q), s, previous, lock_tolerance);
    if (s.size() != 3) {
        EulerResult<T> r = to_euler(q, s, lock_tolerance);
        for (int i = 0; i < s.size(); ++i)
            r.angles[i] = unwrap_near(r.angles[i], previous[i]);
        return r;
    }
    const detail::EulerLayout& L = detail::euler_layout(s);
    const detail::EulerParts<T> parts = detail::euler_parts(q, L);
    const detail::EulerLock lock =
        detail::euler_lock(parts, detail::gimbal_lock_threshold(lock_tolerance));
    const EulerResult<T> base = detail::to_euler_three_axis(q, s, lock_tolerance);
    const std::array<T, 3> t = L.to_internal(base.angles.angles); // (t1, m, t3)
    const std::array<T, 3> p = L.to_internal(previous.angles);
    // The alias of the middle angle: π − m (Tait–Bryan), −m (proper Euler).
    const T m_alias = s.is_tait_bryan() ? pi<T>() - t[1] : -t[1];
    std::array<T, 3> best{};
    if (lock != detail::EulerLock::none) {
        using std::abs;
        const T m1 = unwrap_near(t[1], p[1]), m2 = unwrap_near(m_alias, p[1]);
        best[1] = abs(m1 - p[1]) <= abs(m2 - p[1]) ? m1 : m2;
        // Outer angles: the point of the line t1 + σ t3 ≡ t1 + σ t3 (mod 2π) nearest (p1, p3);
        // low lock fixes the sum (σ = 1), high lock the difference (σ = −1).
        const T sigma = lock == detail::EulerLock::low ? T(1) : T(-1);
        const T r = unwrap_near((p[0] - t[0]) + sigma * (p[2] - t[2]), T(0));
        best[0] = p[0] - r / T(2);
        best[2] = p[2] - sigma * r / T(2);
    } else {
        const std::array<std::array<T, 3>, 2> candidates = {
            {t, {t[0] + pi<T>(), m_alias, t[2] + pi<T>()}}};
        T best_d(-1);
        for (const auto& c : candidates) {
            std::array<T, 3> u;
            T d(0);
            for (std::size_t n = 0; n < 3; ++n) {
                u[n] = unwrap_near(c[n], p[n]);
                d += square(u[n] - p[n]);
            }
            if (best_d < T(0) || d < best_d) best = u, best_d = d;
        }
    }
    return EulerResult<T>{EulerAngles<T>(s, L.from_internal(best)), base.gimbal_lock, T(0)};
}

/// to_euler_nearest with the previous angles as a plain triple in `s`'s letter order.
template<Scalar T>
inline EulerResult<T>
to_euler_nearest(const Quat<T>& q, const EulerSequence& s, const std::array<T, 3>& previous,
                 const T& lock_tolerance = default_gimbal_lock_tolerance<T>()) {
    return to_euler_nearest(q, s, EulerAngles<T>(s, previous), lock_tolerance);
}

} // namespace orient
