// orient/interpolate.hpp: interpolation between two rotations: lerp, nlerp, slerp (accurate and
// fast), squad and its control points, rotate_towards, and the angular velocity and acceleration
// of each curve.
//
// Conventions (docs/conventions.md, "Interpolation"):
// - Quaternions are unit (a precondition, not checked) and q ≡ −q as rotations. Which of b and −b
//   a curve heads for is the `SlerpPath`: `shortest` (the default) takes −b when a·b < 0, so the
//   rotation turns by at most π; `as_given` uses b's sign as given (the lecture's raw slerp);
//   `longest` the other sign of `shortest`, so the rotation turns by at least π. At a·b = 0 exactly
//   (the two rotations differ by exactly π) `shortest` keeps b.
// - Angular velocity ω is in the **world frame**, in radians per unit of t: dq/dt = ½ (ω, 0) ⊗ q.
//   The body-frame velocity is rotate(conjugate(q), ω). Angular acceleration α = dω/dt, same
//   frame, radians per unit of t squared (body frame: rotate(conjugate(q), α)).
// - t outside [0, 1] extrapolates (the curve continued); no function clamps t.
#pragma once

#include "batch/always_inline.hpp"
#include "batch/multiply_add.hpp"
#include "batch/select.hpp"
#include "detail/quat_lanes.hpp"
#include "error.hpp"
#include "exp_map_jacobians.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace orient {

/// Which of the two quaternions ±b of the end rotation a curve from a heads for.
enum class SlerpPath {
    shortest, ///< b when a·b ≥ 0, else −b: turns by at most π (the default)
    as_given, ///< b as given (the lecture's raw slerp: may turn the long way)
    longest,  ///< the other sign than `shortest`: turns by at least π
};

namespace detail {

/// b or −b, as `path` says for a curve starting at a.
template<Scalar T>
inline Quat<T> path_end(const Quat<T>& a, const Quat<T>& b, SlerpPath path) {
    switch (path) {
    case SlerpPath::as_given:
        return b;
    case SlerpPath::longest:
        return dot(a, b) < T(0) ? b : -b;
    case SlerpPath::shortest:
    default:
        return dot(a, b) < T(0) ? -b : b;
    }
}

/// The great circle through a and e on the unit 3-sphere, seen from both ends: from a it is
/// cos(σ)·a + sin(σ)·u, from e it is cos(σ)·e + sin(σ)·v (σ measured from that end, onwards from
/// a through e), with u, v the unit tangents at a and e (v = −sin Ω·a + cos Ω·u) and `arc` = Ω ∈
/// [0, π] the angle between a and e (half the rotation angle between them).
///
/// Accuracy: Ω = 2·atan2(|a − e|, |a + e|) has no cancellation at any angle. The tangents are the
/// parts orthogonal to a (to e) of the *smaller* of e − a and e + a; that difference is computed
/// nearly exactly (its components are close), so u and v are accurate to a few ε whenever they are
/// well defined. When e = ±a (the same rotation: no direction), u = a ⊗ (1, 0, 0 | 0) and
/// v = e ⊗ (1, 0, 0 | 0), the turn about the body x axis, orient::log's choice of axis for −1.
template<Scalar T>
struct GreatCircle {
    Quat<T> u, v;
    T arc;
};

/// The part of x orthogonal to p, x − (x·p / p·p)·p, projected twice ("twice is enough"): when x
/// is nearly parallel to p the first pass leaves a remainder whose own component along p is as
/// large as its rounding; the second pass makes it orthogonal to p within a few ε of its length.
template<Scalar T>
inline Quat<T> orthogonal_part(const Quat<T>& x, const Quat<T>& p) {
    const T pp = dot(p, p);
    const Quat<T> once = x - p * (dot(p, x) / pp);
    return once - p * (dot(p, once) / pp);
}

template<Scalar T>
inline GreatCircle<T> great_circle(const Quat<T>& a, const Quat<T>& e) {
    using std::atan2;
    const Quat<T> diff = e - a, sum = e + a;
    const T s = stable_norm(diff), c = stable_norm(sum);
    const T arc = T(2) * atan2(s, c);
    // Tangent at a: ∝ the part of e (so of e ∓ a) orthogonal to a. Tangent at e, away from a:
    // ∝ minus the part of a orthogonal to e, i.e. the part of e − a or of −(e + a).
    const Quat<T> pa = orthogonal_part(s <= c ? diff : sum, a);
    const Quat<T> pe = s <= c ? orthogonal_part(diff, e) : -orthogonal_part(sum, e);
    const T na = stable_norm(pa), ne = stable_norm(pe);
    const Quat<T> x_turn = Quat<T>::from_xyzw(T(1), T(0), T(0), T(0));
    if (na > T(0) && ne > T(0)) return GreatCircle<T>{pa / na, pe / ne, arc};
    return GreatCircle<T>{a * x_turn, e * x_turn, arc};
}

/// Throws invalid_input unless extra_turns ≥ 0.
inline void check_extra_turns(int extra_turns) {
    if (extra_turns < 0)
        throw invalid_input(detail::describe(
            "extra_turns = ", extra_turns,
            " is negative: pass a number of additional full turns, 0 or more (for the other "
            "direction use SlerpPath::longest)"));
}

/// The vector part of log(q) for unit q: atan2(|v|, w)·v/|v|, half the rotation vector, angle in
/// [0, π] (q's sign as given). Exact for tiny |v| (the ratio tends to 1/w). At v = 0 with w < 0 it
/// returns (π, 0, 0), as orient::log.
template<Scalar T>
inline Vec3<T> log_vector(const Quat<T>& q) {
    using std::atan2;
    const Vec3<T> v = q.vec();
    const T s = stable_norm(v);
    if (s > T(0)) return v * (atan2(s, q.w) / s);
    if (q.w >= T(0)) return v;
    return Vec3<T>{pi<T>(), T(0), T(0)};
}

/// exp of the pure quaternion (v, 0): (sin|v|·v/|v|, cos|v|), unit, exact at v = 0.
template<Scalar T>
inline Quat<T> exp_vector(const Vec3<T>& v) {
    using std::cos;
    const T theta = stable_norm(v);
    return Quat<T>::from_scalar_vector(cos(theta), v * sinc(theta));
}

} // namespace detail

/// The lecture's LERP: the raw (1 − t)·a + t·b, **not normalised** (in the middle of two distinct
/// unit quaternions its norm is below 1), b's sign as given. Exact at t = 0 (a) and t = 1 (b);
/// extrapolates outside [0, 1]. Use nlerp or slerp for a rotation.
template<Scalar T>
inline Quat<T> lerp(const Quat<T>& a, const Quat<T>& b, const T& t) {
    return a * (T(1) - t) + b * t;
}

namespace detail {
/// nlerp's rare case, out of line so that nlerp's common path inlines (and vectorises its
/// division): the blend n = (1 − t)·a + t·e, e = detail::path_end(a, b, path), has a squared
/// norm that is not safe (n is zero, NaN, or so huge or tiny that |n|² over- or underflows).
/// Throws for the zero quaternion; otherwise returns the scale-safe normalize(n).
template<Scalar T>
ORIENT_COLD Quat<T> nlerp_rare(const Quat<T>& a, const Quat<T>& b, const T& t, SlerpPath path) {
    const Quat<T> e = path_end(a, b, path);
    const Quat<T> n = a * (T(1) - t) + e * t;
    if (!(max_abs(n) > T(0)))
        throw invalid_input(detail::describe("nlerp of ", a, " and ", e, " at t = ", t,
                                             " is the zero quaternion: the keys are opposite "
                                             "quaternions (use SlerpPath::shortest or slerp)"));
    return normalize(n);
}
} // namespace detail

/// Normalised lerp: normalise((1 − t)·a + t·e), e = b or −b as `path` says. A rotation for every
/// t, on the same great circle as slerp but not at constant angular velocity (it agrees with slerp
/// at t = 0, ½ and 1). Exact at t = 0 (returns a) and t = 1 (returns e). Precondition: unit a, b,
/// |t| ≤ 1e300 or so (beyond, (1 − t)·a + t·e overflows to NaN).
/// Throws invalid_input when the blend is the zero quaternion (a = −e at t = ½, possible only for
/// `as_given` or `longest`; or |t| beyond about 1e16, where 1 − t rounds to −t and equal keys
/// cancel): no rotation is defined there.
/// Computed as n = (1 − t)·a + (±t)·b, the sign of e folded into the weight of b (the same numbers
/// as with e itself: negation is exact), then n/|n|, each component divided by the plain square
/// root of |n|² when that is safe; otherwise (zero, NaN, huge or tiny n) the scale-safe
/// normalize, or the throw, of detail::nlerp_rare. The path's a·b is orient::dot (the order
/// every interpolation's path choice takes, detail::path_end: for keys at right angles to
/// rounding they all take the same end); |n|² is summed in pairs (detail::pairwise_dot), so that
/// float and double compute in four SIMD lanes (orient/detail/quat_lanes.hpp) with the same bits
/// as this scalar code.
template<Scalar T>
inline Quat<T> nlerp(const Quat<T>& a, const Quat<T>& b, const T& t,
                     SlerpPath path = SlerpPath::shortest) {
    using std::sqrt;
    // e = −b where detail::path_end takes −b. Only the weight of b depends on it (a select the
    // compiler makes branch-free): were b itself chosen, the code after the choice would be
    // duplicated for each sign, a branch on the sign of a·b that random keys mispredict half
    // of the time.
    const auto weight_of_b = [&](const T& d) {
        const bool flip = path == SlerpPath::as_given  ? false
                          : path == SlerpPath::longest ? !(d < T(0))
                                                       : d < T(0);
        return flip ? -t : t;
    };
    if constexpr (detail::quat_lanes_available<T>) {
        // Every return is a store of lanes (a, ±b, the blend normalised): returned from lanes
        // and from scalars, the result would be taken apart into components and put together
        // again.
        //
        // The ends are tested together, after everything that does not depend on them, and on
        // t's bits (t = ±0: no bit but the sign; t = 1: the bits of 1), and |n|² is checked on
        // its bits too (squared_norm_is_safe_for_branch): the floating-point unit bounds this
        // code, and the tests then run in the integer unit. Where t is loop-invariant the
        // compiler also takes the end tests and 1 − t out of the loop. Measured, 65536 pairs at
        // one t: float 3.16 → 2.73 ns per element, double 3.76 → 3.39–3.45.
        using L = detail::QuatLanes<T>;
        using Bits = detail::BitsOf<T>;
        const L la = L::load(a), lb = L::load(b);
        const L wa = L::broadcast(T(1) - t);
        const L lbt = lb * L::broadcast(weight_of_b((la * lb).ordered_sum())); // ±t·b
        const Bits tbits = std::bit_cast<Bits>(t);
        const bool at_a = Bits(tbits << 1) == 0, at_b = tbits == std::bit_cast<Bits>(T(1));
        if (at_a | at_b) [[unlikely]]
            return (at_a ? la : lbt).store(); // a, or ±b exactly
        const L n = la * wa + lbt;
        const T n2 = (n * n).pairwise_sum();
        if (!detail::squared_norm_is_safe_for_branch(n2)) [[unlikely]]
            return detail::nlerp_rare(a, b, t, path);
        return (n / L::broadcast_sqrt(n2)).store();
    } else {
        if (t == T(0)) return a;
        const T tb = weight_of_b(dot(a, b));
        if (t == T(1)) return b * tb; // ±b exactly
        const Quat<T> n = a * (T(1) - t) + b * tb;
        const T n2 = detail::pairwise_dot(n, n);
        if (detail::squared_norm_is_safe(n2)) return n / sqrt(n2);
        return detail::nlerp_rare(a, b, t, path);
    }
}

namespace detail {
/// Eberly's polynomial for sin(tθ)/sin θ in x = cos θ: the power series of the solution of
/// (1 − x²) f'' − 3x f' + (t² − 1) f = 0 about x = 1, f = Σ a_i(t) (x − 1)^i with a_0 = t and
/// a_i = a_{i−1} (t² − i²) / (i (2i + 1)), cut after 8 terms (i = 0…7), the last one scaled by
/// 1 + μ to balance the truncation error over x ∈ [cos(π/4), 1], t ∈ [0, 1]. μ was found here by a
/// ternary search minimising the maximum error of the slerp built from it (on a 300 × 300 grid in
/// long double, checked on 2000 × 2000): μ = 0.152707256669273575, maximum error 1.86e-9.
/// Evaluated in y = x − 1 as w = Σ_{k=0}^{7} e_k y^k, e_k = a_k (the last times 1 + μ): the
/// coefficients depend on t only, so they are formed once per t (once per batch in the batch
/// kernels, orient/batch/interpolate.hpp) and each y costs seven multiply-adds (Horner's rule in
/// the batch kernels, Estrin's scheme with two more multiplications in scalar code: see
/// operator()), half the multiplications of the nested form t·(1 + c₁y(1 + c₂y(…))). For
/// t ∈ [0, 1] and y ≤ 0 every term a_k y^k is ≥ 0, so either order adds without cancellation (the
/// two differ by at most 1.6 ε relative in double, measured over 10^6 pairs (t, y), with the same
/// signed zeros). Exact where the series terminates: t = 0 gives 0 and t = 1 gives 1 (a_1 = 0),
/// for every y.
/// V: T, or (slerp_weight_pair) two lanes of T evaluated as one vector, each lane rounding as T
/// does.
template<Scalar T, class V = T>
struct SlerpWeight {
    std::array<V, 8> e;
    ORIENT_BATCH_ALWAYS_INLINE explicit SlerpWeight(const V& t) {
        // 1 + μ, as described above.
        const T one_plus_mu = T(1) + T(0.152707256669273575L);
        const V t2 = t * t;
        e[0] = t;
        for (std::size_t k = 1; k <= 7; ++k) {
            const int i = static_cast<int>(k);
            // The reciprocal of the constant i(2i + 1): a constant itself for float and double.
            const V c = (t2 - T(i * i)) * (T(1) / T(i * (2 * i + 1)));
            e[k] = e[k - 1] * (k == 7 ? c * one_plus_mu : c);
        }
    }
    /// The weight at y, every operation rounded on its own (as in every scalar function), by
    /// Estrin's scheme: (e0 + e1·y) + (e2 + e3·y)·y² + ((e4 + e5·y) + (e6 + e7·y)·y²)·y⁴, three
    /// dependent multiply-adds where Horner's rule chains seven, for scalar code whose speed is the
    /// chain's latency (measured, 65536 samples: a 100-key path at sorted times, float, 45.3–45.8
    /// → 39.8–41.1 ns per pose; slerp_fast double 14.2 → 13.0 ns; the slerp and track loops
    /// within ±2 %). Every term is ≥ 0 here too.
    ORIENT_BATCH_ALWAYS_INLINE V operator()(const T& y) const {
        const T y2 = y * y, y4 = y2 * y2;
        const V p01 = e[1] * y + e[0], p23 = e[3] * y + e[2];
        const V p45 = e[5] * y + e[4], p67 = e[7] * y + e[6];
        return (p67 * y2 + p45) * y4 + (p23 * y2 + p01);
    }
    /// The weight at y by Horner's rule, each step one batch::detail::multiply_add (fused where
    /// the target has FMA): for the batch kernels (V = T only), whose speed is their operation
    /// count (Estrin's two extra multiplications measured 1–4 % slower there).
    ORIENT_BATCH_ALWAYS_INLINE V fused(const T& y) const {
        constexpr auto fma = batch::detail::multiply_add<T>;
        // Written out: as a loop, GCC 12 does not unroll it (with std::fma inside), and the batch
        // kernels' loops then do not vectorise.
        V r = fma(e[7], y, e[6]);
        r = fma(r, y, e[5]);
        r = fma(r, y, e[4]);
        r = fma(r, y, e[3]);
        r = fma(r, y, e[2]);
        r = fma(r, y, e[1]);
        return fma(r, y, e[0]);
    }
};

/// SlerpWeight<T>(t)(y): the weight of one end for one y.
template<Scalar T>
inline T slerp_weight_polynomial(const T& t, const T& y) {
    return SlerpWeight<T>(t)(y);
}

/// Two lanes of T for slerp_weight_pair: GCC and Clang vector extensions, for double (the type
/// every caller evaluates the polynomial in: float slerp, slerp_fast<double>, float track pieces).
template<class T>
struct WeightPairLanes {
    static constexpr bool available = false;
};
#if defined(__GNUC__)
template<>
struct WeightPairLanes<double> {
    static constexpr bool available = true;
    using type = double __attribute__((vector_size(16)));
};
#endif

/// {slerp_weight_polynomial(t0, y), slerp_weight_polynomial(t1, y)}, the same bits: with GCC and
/// Clang for double, the two weights as one two-lane evaluation (their recurrences and Horner
/// chains are long and independent, so one vector evaluation costs about what one does: measured,
/// 65536 elements, AVX2, slerp float 20.8 → 15.4 ns, slerp_fast double 16.0 → 12.9, a 100-key
/// linear float track 47.3 → 39.9); two evaluations otherwise.
template<Scalar T>
ORIENT_BATCH_ALWAYS_INLINE std::array<T, 2> slerp_weight_pair(const T& t0, const T& t1,
                                                              const T& y) {
    if constexpr (WeightPairLanes<T>::available) {
        using V = typename WeightPairLanes<T>::type;
        const V w = SlerpWeight<T, V>(V{t0, t1})(y);
        return {w[0], w[1]};
    } else {
        return {slerp_weight_polynomial(t0, y), slerp_weight_polynomial(t1, y)};
    }
}

/// Eberly's slerp from a to e (a·e ≥ 0, e already chosen) at t: the arc halved at the midpoint
/// m = (a + e)/|a + e|, then the polynomial weights on a → m or m → e (see slerp_fast).
template<Scalar T>
inline Quat<T> slerp_polynomial(const Quat<T>& a, const Quat<T>& e, const T& t) {
    using std::sqrt;
    const Quat<T> sum = a + e;
    const T len = sqrt(dot(sum, sum)); // in [√2, 2]: no overflow, no cancellation
    const Quat<T> m = sum / len;
    const T y = len / T(2) - T(1); // cos of the half arc, minus 1: in [cos(π/4) − 1, 0]
    if (t <= T(0.5)) {
        const T s = T(2) * t;
        const std::array<T, 2> w = slerp_weight_pair(T(1) - s, s, y);
        return a * w[0] + m * w[1];
    }
    const T s = T(2) * t - T(1);
    const std::array<T, 2> w = slerp_weight_pair(T(1) - s, s, y);
    return m * w[0] + e * w[1];
}

/// The part of x orthogonal to the unit p, projected twice (see orthogonal_part; p·p = 1 is
/// taken as exact: the second pass removes what the first leaves along p, including p's own
/// rounding from unit).
template<Scalar T>
inline Quat<T> orthogonal_part_unit(const Quat<T>& x, const Quat<T>& p) {
    const Quat<T> once = x - p * dot(p, x);
    return once - p * dot(p, once);
}

/// slerp_to_end through great_circle's scaled norms: e = ±a, or differences whose squares would
/// underflow. Kept out of line: it is rare, and slerp_to_end stays small enough to inline.
template<Scalar T>
#if defined(__GNUC__) || defined(__clang__)
[[gnu::noinline]]
#endif
Quat<T>
slerp_to_end_scaled(const Quat<T>& a, const Quat<T>& e, const T& t, int extra_turns) {
    using std::cos;
    using std::sin;
    const GreatCircle<T> g = great_circle(a, e);
    const T arc = g.arc + pi<T>() * T(extra_turns);
    if (t <= T(0.5)) return a * cos(t * arc) + g.u * sin(t * arc);
    const T phi = (t - T(1)) * arc;
    const Quat<T> q = e * cos(phi) + g.v * sin(phi);
    return extra_turns % 2 != 0 ? -q : q;
}

/// slerp from a to e (e already chosen by the path; t ≠ 0, 1; extra_turns ≥ 0), evaluated from
/// the nearer end: the accurate formula of slerp (its comment). The common case (e ≠ ±a within
/// the range of plain squares) takes plain square roots of the sums of squares and builds only
/// the one tangent it needs; e = ±a, or differences so small that their squares would underflow,
/// go through detail::great_circle's scaled norms and its choice of axis.
template<Scalar T>
inline Quat<T> slerp_to_end(const Quat<T>& a, const Quat<T>& e, const T& t, int extra_turns) {
    using std::atan;
    using std::cos;
    using std::sin;
    using std::sqrt;
    const bool odd = extra_turns % 2 != 0;
    const Quat<T> diff = e - a, sum = e + a;
    const T d2 = dot(diff, diff), s2 = dot(sum, sum);
    if (squared_norm_is_safe(d2) && squared_norm_is_safe(s2)) {
        // |e − a| = 2 sin(Ω/2) and |e + a| = 2 cos(Ω/2): the half arc is atan of their ratio,
        // the smaller over the larger (in [0, 1], where atan damps relative errors), or π/2
        // minus that.
        const bool use_diff = d2 <= s2;
        const T small_half = atan(sqrt(use_diff ? d2 / s2 : s2 / d2));
        const T half = use_diff ? small_half : half_pi<T>() - small_half;
        const T arc = T(2) * half + pi<T>() * T(extra_turns);
        // The tangent at a is ∝ e − (a·e)·a, the part of e ∓ a orthogonal to a; the tangent at e
        // onwards is ∝ (a·e)·e − a, the part of e − a (of −(e + a)) orthogonal to e. From the
        // smaller of e ∓ a, whose components are computed nearly exactly.
        const Quat<T>& x = use_diff ? diff : sum;
        if (t <= T(0.5)) {
            const Quat<T> u = orthogonal_part_unit(x, a);
            const T n2 = dot(u, u);
            if (squared_norm_is_safe(n2)) {
                const T phi = t * arc;
                return a * cos(phi) + u * (sin(phi) / sqrt(n2));
            }
        } else {
            const Quat<T> v = use_diff ? orthogonal_part_unit(x, e) : -orthogonal_part_unit(x, e);
            const T n2 = dot(v, v);
            if (squared_norm_is_safe(n2)) {
                const T phi = (t - T(1)) * arc;
                const Quat<T> q = e * cos(phi) + v * (sin(phi) / sqrt(n2));
                return odd ? -q : q;
            }
        }
    }
    return slerp_to_end_scaled(a, e, t, extra_turns);
}
} // namespace detail

/// Spherical linear interpolation: the rotation a, turned at constant angular velocity towards b
/// about a fixed axis, reaching it at t = 1. With e = b or −b as `path` says and Ω ∈ [0, π] the
/// angle between a and e on the unit sphere (half the rotation angle),
///   slerp(t) = a ⊗ (a* ⊗ e)^t = cos(tΩ')·a + sin(tΩ')·u,  Ω' = Ω + π·extra_turns,
/// with u the unit quaternion orthogonal to a towards e. `extra_turns` adds that many full 2π turns
/// about the same axis (the curve ends at (−1)^extra_turns·e, the same rotation as b).
///
/// Exactness: t = 0 returns a and t = 1 returns (−1)^extra_turns·e, bit for bit.
/// Accuracy, with no switch to lerp for close keys (no `dot > 0.9995` cliff): the half arc Ω/2 is
/// atan of the ratio of |a − e| = 2 sin(Ω/2) and |a + e| = 2 cos(Ω/2), the smaller over the
/// larger (an argument in [0, 1], where atan damps relative errors; π/2 minus it when |a − e| is
/// the larger, as for atan2, whose extra cost is avoided), the tangent is built
/// from the small one of e ∓ a (its components are computed nearly exactly), and the curve is
/// evaluated from the nearer key (a for t ≤ ½, e beyond), so the error is 2ε·(1 + θ_near) at
/// most, θ_near the rotation angle in radians between the result and the nearer key (measured
/// ≤ 1.6ε·(1 + θ_near) for float, double and long double, against a 50-digit reference in
/// tests/interpolate_test.cpp; ≤ 2.3ε for t ∈ [0, 1] on the shortest path), so it grows only
/// with the angle turned when extrapolating or with extra turns. cpp_bin_float_quad: about 4×
/// that (Boost's sin). float is computed in double and rounded once (≤ 1.4ε measured): on a path
/// of at most a half turn with t in (0, 1) and no extra turns by Eberly's polynomial (the weights
/// of slerp_fast, error ≤ 6e-10 rad, below ε/200 of float), otherwise as above.
/// Speed: one atan, one sin/cos pair, two square roots (double); no trigonometric function for
/// float in the common case (bench/speed: `slerp/<library>/<scalar>/<N>`).
/// Nearly equal keys (angles down to 0) are as accurate as any others. The long way between
/// nearly equal keys (e ≈ −a) is a nearly full turn about their tiny difference: that axis is
/// ill-conditioned in the keys (rounding them by ε turns it by ~4ε/δ for keys δ apart); slerp
/// follows the keys as given, and the angle turned stays accurate to a few ε.
/// Nearly opposite rotations (a·b ≈ 0, rotation angle ≈ π): `shortest` picks its end by the sign
/// of the computed a·b; when |a·b| is within rounding of 0 either turn (by π − δ or π + δ) may
/// come back, and each is accurate. When e = ±a exactly (the same rotation) the axis of the turn is
/// undefined: the curve stays at a (extra_turns = 0, `shortest`); otherwise it turns about a's
/// body x axis (orient::log's choice).
/// Precondition: unit a, b, finite t with t·Ω' finite (|t| ≤ 1e300 or so; a NaN t, or t·Ω'
/// overflowing, gives NaN components). Throws invalid_input when extra_turns < 0.
template<Scalar T>
inline Quat<T> slerp(const Quat<T>& a, const Quat<T>& b, const T& t,
                     SlerpPath path = SlerpPath::shortest, int extra_turns = 0) {
    detail::check_extra_turns(extra_turns);
    const Quat<T> e = detail::path_end(a, b, path);
    if (t == T(0)) return a;
    if (t == T(1)) return extra_turns % 2 != 0 ? -e : e;
    if constexpr (std::is_same_v<T, float>) {
        // float is computed in double and rounded once: the rounding of the angle, its sine and
        // cosine would otherwise cost several ε of float. Within [0, 1] on a path of at most a
        // half turn, Eberly's polynomial in double (error ≤ 6e-10 rad, ε/200 of float) replaces
        // the trigonometric functions.
        const Quat<double> wa = Quat<double>::from_xyzw(a.x, a.y, a.z, a.w);
        const Quat<double> we = Quat<double>::from_xyzw(e.x, e.y, e.z, e.w);
        const double td = t;
        const Quat<double> r = extra_turns == 0 && td > 0 && td < 1 && dot(wa, we) >= 0
                                   ? detail::slerp_polynomial(wa, we, td)
                                   : detail::slerp_to_end(wa, we, td, extra_turns);
        return Quat<float>::from_xyzw(float(r.x), float(r.y), float(r.z), float(r.w));
    } else {
        return detail::slerp_to_end(a, e, t, extra_turns);
    }
}

/// Fast slerp, shortest path, with no trigonometric function: Eberly's polynomial estimate of the
/// slerp weights ("A Fast and Accurate Algorithm for Computing SLERP", 2011, and its 2018 revision
/// "A Fast and Accurate Estimate for SLERP"), with his domain reduction: the arc is halved at the
/// midpoint m = (a + e)/|a + e| (one square root), so the polynomial only sees cos θ ≥ cos(π/4);
/// t ≤ ½ interpolates a → m at 2t, t > ½ interpolates m → e at 2t − 1. Derived here from the
/// differential equation of sin(tθ)/sin θ (see detail::slerp_weight_polynomial), no copied code.
///
/// Maximum error, for t ∈ [0, 1] and every pair of unit keys: |slerp_fast − slerp| ≤ 1.9e-9 in
/// the 4D norm (the truncation; measured 1.86e-9, at t = ¼ and ¾) plus a few ε of rounding. Most
/// of it is in the norm (within 1.9e-9 of 1): the rotation itself is off by at most 6e-10 rad
/// (measured 5.8e-10). In float that is below ε/2, so float results are a few ε (measured 1.9ε).
/// tests/interpolate_test.cpp asserts these bounds against a 50-digit slerp. Outside [0, 1] the
/// polynomial extrapolates: measured ≤ 6e-9 (4D) for t ∈ [−1, 2]. Exact at t = 0 (returns a),
/// t = ½ (returns m) and t = 1 (returns e = ±b), and wherever 2t or 2t − 1 is an integer (the
/// series terminates there).
/// Precondition: unit a, b.
template<Scalar T>
inline Quat<T> slerp_fast(const Quat<T>& a, const Quat<T>& b, const T& t) {
    return detail::slerp_polynomial(a, detail::path_end(a, b, SlerpPath::shortest), t);
}

/// World-frame angular velocity of slerp(a, b, ·, path, extra_turns), in radians per unit of t,
/// the same for every t: ω = 2Ω'·(u ⊗ a*), the rotation vector of e ⊗ a* (plus extra_turns full
/// turns), so |ω| is the whole angle turned from t = 0 to 1 (up to π for `shortest`).
/// dq/dt = ½ (ω, 0) ⊗ q. Precondition: unit a, b; throws invalid_input when extra_turns < 0.
template<Scalar T>
inline Vec3<T> slerp_angular_velocity(const Quat<T>& a, const Quat<T>& b,
                                      SlerpPath path = SlerpPath::shortest, int extra_turns = 0) {
    detail::check_extra_turns(extra_turns);
    const detail::GreatCircle<T> g = detail::great_circle(a, detail::path_end(a, b, path));
    const T arc = g.arc + pi<T>() * T(extra_turns);
    return (g.u * conjugate(a)).vec() * (T(2) * arc);
}

/// Angular acceleration of slerp: zero (the velocity is constant), for API symmetry.
template<Scalar T>
inline Vec3<T> slerp_angular_acceleration(const Quat<T>&, const Quat<T>&,
                                          SlerpPath = SlerpPath::shortest, int = 0) {
    return Vec3<T>{};
}

/// World-frame angular velocity of nlerp(a, b, t, path) at t: with n = (1 − t)·a + t·e and
/// d = e − a, ω = 2·vec(d ⊗ n*)/|n|². Precondition: unit a, b and n ≠ 0 (see nlerp).
template<Scalar T>
inline Vec3<T> nlerp_angular_velocity(const Quat<T>& a, const Quat<T>& b, const T& t,
                                      SlerpPath path = SlerpPath::shortest) {
    const Quat<T> e = detail::path_end(a, b, path);
    const Quat<T> n = a * (T(1) - t) + e * t, d = e - a;
    return (d * conjugate(n)).vec() * (T(2) / squared_norm(n));
}

/// World-frame angular acceleration of nlerp at t: dω/dt = −2 (n·d)/|n|² · ω (ω stays on one axis,
/// fastest at the middle). Same preconditions as nlerp_angular_velocity.
template<Scalar T>
inline Vec3<T> nlerp_angular_acceleration(const Quat<T>& a, const Quat<T>& b, const T& t,
                                          SlerpPath path = SlerpPath::shortest) {
    const Quat<T> e = detail::path_end(a, b, path);
    const Quat<T> n = a * (T(1) - t) + e * t, d = e - a;
    const T n2 = squared_norm(n);
    return (d * conjugate(n)).vec() * (T(-4) * dot(n, d) / (n2 * n2));
}

/// Shoemake's SQUAD: slerp(slerp(q1, q2, t), slerp(s1, s2, t), 2t(1 − t)), every slerp with the
/// signs as given (SlerpPath::as_given): put consecutive keys in one hemisphere first, and take
/// s1, s2 from squad_control_point. Exact at t = 0 (q1) and t = 1 (q2). Precondition: unit inputs,
/// |t| ≤ 1e150 or so (beyond, the weight 2t(1 − t) overflows to NaN).
template<Scalar T>
inline Quat<T> squad(const Quat<T>& q1, const Quat<T>& q2, const Quat<T>& s1, const Quat<T>& s2,
                     const T& t) {
    const Quat<T> p = slerp(q1, q2, t, SlerpPath::as_given);
    const Quat<T> s = slerp(s1, s2, t, SlerpPath::as_given);
    return slerp(p, s, T(2) * t * (T(1) - t), SlerpPath::as_given);
}

/// Shoemake's SQUAD control point of key q between its neighbours prev and next:
///   a = q ⊗ exp(−(log(q⁻¹ ⊗ next) + log(q⁻¹ ⊗ prev)) / 4),
/// with prev and next first put in q's hemisphere (negated when their dot with q is negative).
/// (The lecture's version has a sign slip; docs/conventions.md.) With these control points, keys
/// equally spaced about one axis give constant angular velocity. For an end key, pass prev = q (or
/// next = q). Precondition: unit inputs (q⁻¹ is taken as q*). The result is unit and in q's
/// hemisphere.
template<Scalar T>
inline Quat<T> squad_control_point(const Quat<T>& prev, const Quat<T>& q, const Quat<T>& next) {
    const Quat<T> p = dot(q, prev) < T(0) ? -prev : prev;
    const Quat<T> n = dot(q, next) < T(0) ? -next : next;
    const Quat<T> qc = conjugate(q);
    const Vec3<T> sum = detail::log_vector(qc * n) + detail::log_vector(qc * p);
    return q * detail::exp_vector(sum / T(-4));
}

namespace detail {
/// (x − sin x)/x³, the second coefficient of SO(3)'s left Jacobian; series
/// Σ (−1)^k x^{2k}/(2k + 3)! for |x| < 1 (summed until the terms drop below ε), closed form above.
template<Scalar T>
inline T x_minus_sin_over_x3(const T& x) {
    using std::abs;
    using std::sin;
    if (abs(x) < T(1)) {
        const T x2 = x * x;
        T term = T(1) / T(6), sum = term;
        for (int k = 0; k < 40 && abs(term) > epsilon<T>() * sum / T(8); ++k) {
            term *= -x2 / T((2 * k + 4) * (2 * k + 5));
            sum += term;
        }
        return sum;
    }
    return (x - sin(x)) / (x * x * x);
}

/// (1 − (x/2)·cot(x/2))/x², the coefficient of the inverse left Jacobian (1/12 at 0, singular at
/// |x| = 2π). With y = x/2 it is S(y)/(4·sinc(y)), S(y) = (sin y − y cos y)/y³ =
/// Σ_{k≥1} (−1)^{k+1} 2k·y^{2k−2}/(2k + 1)! summed for |y| < 1; closed form above.
template<Scalar T>
inline T inverse_jacobian_coefficient(const T& x) {
    using std::abs;
    using std::cos;
    using std::sin;
    const T y = x / T(2);
    if (abs(y) < T(1)) {
        const T y2 = y * y;
        T term = T(1) / T(3), sum = term;
        for (int k = 1; k < 40 && abs(term) > epsilon<T>() * sum / T(8); ++k) {
            term *= -y2 / T(2 * k * (2 * k + 3));
            sum += term;
        }
        return sum / (T(4) * sinc(y));
    }
    return (T(1) - y * cos(y) / sin(y)) / (x * x);
}

/// J(r)·v, the left Jacobian of the rotation vector r: the world angular velocity of the rotation
/// exp(r) when r changes at rate v. J(r) = I + (1 − cos θ)/θ² [r]× + (θ − sin θ)/θ³ [r]×², θ = |r|.
template<Scalar T>
inline Vec3<T> left_jacobian_times(const Vec3<T>& r, const Vec3<T>& v) {
    const T theta = stable_norm(r);
    const Vec3<T> rv = cross(r, v);
    return v + rv * one_minus_cos_over_x2(theta) + cross(r, rv) * x_minus_sin_over_x3(theta);
}

/// J(r)⁻¹·ω: the rate of change of the rotation vector r whose rotation turns at world angular
/// velocity ω. J⁻¹ = I − ½[r]× + (1 − (θ/2) cot(θ/2))/θ² [r]×²; singular at |r| = 2π.
template<Scalar T>
inline Vec3<T> inverse_left_jacobian_times(const Vec3<T>& r, const Vec3<T>& w) {
    const T theta = stable_norm(r);
    const Vec3<T> rw = cross(r, w);
    return w - rw / T(2) + cross(r, rw) * inverse_jacobian_coefficient(theta);
}
} // namespace detail

/// World-frame angular velocity of squad(q1, q2, s1, s2, ·) at t, in radians per unit of t,
/// analytic. With p(t) = slerp(q1, q2, t), s(t) = slerp(s1, s2, t) (as given), h = 2t(1 − t) and
/// c the rotation vector of p* ⊗ s, squad = p ⊗ exp(h·c/2), so
///   ω = ω_p + rotate(p, J(h c)·(h' c + h ċ)),  ċ = J(c)⁻¹ · rotate(p*, ω_s − ω_p),
/// where ω_p, ω_s are the (constant) slerp velocities and J the left Jacobian of SO(3)
/// (detail::left_jacobian_times). Verified against 50-digit central differences in
/// tests/interpolate_test.cpp. Precondition: unit inputs, and p(t), s(t) not opposite rotations
/// turned by nearly 2π (p·s ≈ −1: there the inner slerp's axis, hence ω, is undefined).
template<Scalar T>
inline Vec3<T> squad_angular_velocity(const Quat<T>& q1, const Quat<T>& q2, const Quat<T>& s1,
                                      const Quat<T>& s2, const T& t) {
    const Vec3<T> wp = slerp_angular_velocity(q1, q2, SlerpPath::as_given);
    const Vec3<T> ws = slerp_angular_velocity(s1, s2, SlerpPath::as_given);
    const Quat<T> p = slerp(q1, q2, t, SlerpPath::as_given);
    const Quat<T> s = slerp(s1, s2, t, SlerpPath::as_given);
    const T h = T(2) * t * (T(1) - t), dh = T(2) - T(4) * t;
    // Equal inner points (a held pose) give exactly c = 0, not the rounding of p* ⊗ p.
    const Vec3<T> c = p == s ? Vec3<T>{} : detail::log_vector(conjugate(p) * s) * T(2);
    const Vec3<T> dc = detail::inverse_left_jacobian_times(c, rotate(conjugate(p), ws - wp));
    return wp + rotate(p, detail::left_jacobian_times(c * h, c * dh + dc * h));
}

namespace detail {
/// (dJ(r)/dt)·v along r(t) with ṙ = v, J the left Jacobian (left_jacobian_times): the part of
/// the world angular acceleration of exp(r(t)) quadratic in ṙ, d(J ṙ)/dt = J r̈ + n(r, ṙ):
///   n(r, v) = (r·v)·(c₂(θ) r × (r × v) − c₁(θ) r × v) + b(θ) v × (r × v),
/// θ = |r|, b = (θ − sin θ)/θ³, c₁ = (2(1 − cos θ) − θ sin θ)/θ⁴, c₂ = (3 sin θ − θ cos θ − 2θ)/θ⁵
/// (exp_map_jacobians.hpp; summed from their series below θ = 2, so no cancellation at
/// small θ). It is that file's right-Jacobian term at −r, negated (J_left(r) = J_right(−r)).
template<Scalar T>
inline Vec3<T> left_jacobian_rate_term(const Vec3<T>& r, const Vec3<T>& v) {
    const T theta = stable_norm(r);
    const Vec3<T> rv = cross(r, v);
    return (cross(r, rv) * exp_jacobian_c2(theta) - rv * exp_jacobian_c1(theta)) * dot(r, v) +
           cross(v, rv) * x_minus_sin_over_x3(theta);
}
} // namespace detail

/// World-frame angular acceleration α = dω/dt of squad(q1, q2, s1, s2, ·) at t, in radians per
/// unit of t squared (ω as squad_angular_velocity: dq/dt = ½ (ω, 0) ⊗ q, so α = 2·vec(q̈ ⊗ q*)).
/// Analytic: with p, s, h = 2t(1 − t), c = rotation vector of C = p* ⊗ s and r = h·c as in
/// squad_angular_velocity, ω = ω_p + R_p ω_E with ω_E = J(r)·ṙ the world velocity of exp(r), so
///   α = ω_p × (R_p ω_E) + R_p (J(r)·r̈ + n(r, ṙ)),   r̈ = h″c + 2h′ċ + h c̈,  h″ = −4,
///   ċ = J(c)⁻¹ ω_C,  c̈ = J(c)⁻¹ (ω̇_C − n(c, ċ)),  ω_C = R_pᵀ(ω_s − ω_p),  ω̇_C = −(R_pᵀ ω_p) × ω_C,
/// (ω_p, ω_s constant, J the left Jacobian, n its rate term detail::left_jacobian_rate_term).
/// Every coefficient is summed from its series at small angles, so nearly equal keys (down to
/// identical ones: α = 0 exactly) are computed without 0/0. Error: a few ε of max(1, |α|) (measured
/// ≤ 8ε for float, double and long double, 14ε for cpp_bin_float_quad, against 50-digit differences
/// in tests/interpolate_test.cpp, for random keys, keys 1e-8 rad apart and keys nearly half a turn
/// apart); for tiny |α| that is absolute, not relative (the control points' offsets from the keys
/// are differences of unit quaternions rounded to ε). Keys equally spaced
/// about one axis with Shoemake's control points give α = 0. t outside [0, 1] extrapolates.
/// Precondition: unit inputs, and p(t), s(t) not nearly opposite (p·s ≈ −1, where the inner
/// slerp's axis and so α are undefined; as squad_angular_velocity).
template<Scalar T>
inline Vec3<T> squad_angular_acceleration(const Quat<T>& q1, const Quat<T>& q2, const Quat<T>& s1,
                                          const Quat<T>& s2, const T& t) {
    const Vec3<T> wp = slerp_angular_velocity(q1, q2, SlerpPath::as_given);
    const Vec3<T> ws = slerp_angular_velocity(s1, s2, SlerpPath::as_given);
    const Quat<T> p = slerp(q1, q2, t, SlerpPath::as_given);
    const Quat<T> s = slerp(s1, s2, t, SlerpPath::as_given);
    const Quat<T> pc = conjugate(p);
    const T h = T(2) * t * (T(1) - t), dh = T(2) - T(4) * t, ddh(-4);
    // Equal inner points (a held pose) give exactly c = 0, not the rounding of p* ⊗ p.
    const Vec3<T> c = p == s ? Vec3<T>{} : detail::log_vector(pc * s) * T(2);
    const Vec3<T> wc = rotate(pc, ws - wp);
    const Vec3<T> dwc = -cross(rotate(pc, wp), wc);
    const Vec3<T> dc = detail::inverse_left_jacobian_times(c, wc);
    const Vec3<T> ddc =
        detail::inverse_left_jacobian_times(c, dwc - detail::left_jacobian_rate_term(c, dc));
    const Vec3<T> r = c * h, dr = c * dh + dc * h, ddr = c * ddh + dc * (T(2) * dh) + ddc * h;
    const Vec3<T> we = rotate(p, detail::left_jacobian_times(r, dr));
    const Vec3<T> dwe =
        detail::left_jacobian_times(r, ddr) + detail::left_jacobian_rate_term(r, dr);
    return cross(wp, we) + rotate(p, dwe);
}

/// Turns `from` towards `to` by at most `max_angle` radians (rotation angle, not the angle on the
/// 4D sphere), along the shortest path: returns `to` exactly (its sign as given) when the angle
/// between them, angle_between(from, to), is at most max_angle; otherwise the rotation
/// slerp(from, to, max_angle / angle) moved by exactly max_angle. max_angle ≤ 0 returns `from`.
/// Opposite rotations (angle π, from·to = 0) turn towards `to` as given. Precondition: unit inputs.
/// Throws invalid_input when max_angle is NaN.
template<Scalar T>
inline Quat<T> rotate_towards(const Quat<T>& from, const Quat<T>& to, const T& max_angle) {
    using std::cos;
    using std::sin;
    if (!(max_angle == max_angle)) throw invalid_input("rotate_towards: max_angle is NaN");
    if (max_angle <= T(0)) return from;
    const Quat<T> e = detail::path_end(from, to, SlerpPath::shortest);
    const detail::GreatCircle<T> g = detail::great_circle(from, e);
    if (T(2) * g.arc <= max_angle) return to;
    const T h = max_angle / T(2);
    return from * cos(h) + g.u * sin(h);
}

} // namespace orient
