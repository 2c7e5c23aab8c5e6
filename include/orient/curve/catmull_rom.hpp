// orient/curve/catmull_rom.hpp: Catmull-Rom position curves through 3D points, with exact arc
// length, its inverse (constant-speed motion) and the nearest point.
//
// The curve (Barry & Goldman 1988; Yuksel, Schaefer & Keyser 2011, "On the parameterization of
// Catmull-Rom curves"):
// - **Knots.** The points P_0 … P_{N−1} get knot intervals d_k = |P_{k+1} − P_k|^α:
//   α = 0 uniform (every d_k = 1, even for a repeated point), α = 0.5 centripetal (the default:
//   no cusp and no self-intersection within a segment), α = 1 chordal, any α in [0, 1] accepted.
// - **Tangents.** At an interior point P_j, with chords b = P_j − P_{j−1}, a = P_{j+1} − P_j and
//   intervals d_b, d_a, the velocity per unit of knot parameter is the interval-weighted average
//   of the two chord velocities, v_j = (d_a · b/d_b + d_b · a/d_a) / (d_b + d_a): the same value
//   as Yuksel's form b/d_b − (a + b)/(d_b + d_a) + a/d_a, written without cancellation and
//   without overflow. Segment k, from P_k to P_{k+1}, is the cubic Hermite segment
//   (hermite.hpp) whose end velocities per unit of its own parameter are
//   (1 − τ) · d_k · v_k and (1 − τ) · d_k · v_{k+1}.
// - **Tension τ ∈ [0, 1]** multiplies every Catmull-Rom tangent by (1 − τ): τ = 0 is exactly
//   the Catmull-Rom curve of parameterisation α, τ = 1 zeroes every tangent (the curve comes to
//   rest at each point). For α = 0 this is the cardinal spline, tangent (1 − τ)(P_{j+1} −
//   P_{j−1})/2.
// - **Parameter.** The global parameter u runs over [0, segment_count()], one unit per segment:
//   segment k covers [k, k + 1] and u = k is the point P_k. Derivatives are with respect to u.
//   The curve is C¹ in the knot parameter and G¹ (continuous tangent direction) in u; in u it is
//   C¹ too when α = 0. At u = k (a knot) position is continuous; derivatives are those of the
//   segment starting there (of the last segment at u = segment_count()).
// - **Open curves** (N ≥ 2 points, N − 1 segments) take an end condition at each end:
//   reflect (default: phantom point 2P_0 − P_1, which gives the end tangent (1 − τ)(P_1 − P_0)),
//   natural (zero second derivative at the end point), clamped (a given velocity dP/du, used as
//   is, not scaled by the tension) or phantom (a given outer control point, a Catmull-Rom
//   neighbour like any other point; glm's catmullRom is this with α = 0).
// - **Closed curves** (N ≥ 2 points, N segments, the last from P_{N−1} back to P_0) treat every
//   point as interior; u wraps around [0, N).
// - **Repeated points** are defined, never NaN. For α > 0 two equal consecutive points make a
//   zero-length segment: its knot interval is 0, its chord velocity is taken as 0 (its limit for
//   α < 1), so the segment stays at the point (position constant, derivatives 0) and the tangents
//   of its neighbours at that point are 0 too (the limit of the formula, for α < 1). With α = 0
//   the interval stays 1 and the segment is the small loop uniform Catmull-Rom draws there.
//   Only exact equality counts: nearly equal points are ordinary points (the formulas are
//   continuous there), so no absolute threshold enters and the curve is scale invariant.
// - **Immutable.** A curve is built once from its points; there are no mutators, so there is no
//   cache to go stale. `with_point` returns a new curve with one point moved.
#pragma once

#include "../error.hpp"
#include "../vector.hpp"
#include "gauss_legendre.hpp"
#include "hermite.hpp"
#include "polynomial_roots.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <span>
#include <utility>
#include <vector>

namespace orient {

/// How an open Catmull-Rom curve behaves at one of its two end points.
template<Scalar T>
struct EndCondition {
    enum class Kind {
        reflect, ///< phantom point mirrored through the end point: tangent (1 − τ) × end chord
        natural, ///< zero second derivative at the end point
        clamped, ///< `value` is the velocity dP/du at the end point, used as is
        phantom, ///< `value` is the outer control point beyond the end point
    };
    Kind kind = Kind::reflect;
    Vec3<T> value{};

    static EndCondition reflect() { return {Kind::reflect, {}}; }
    static EndCondition natural() { return {Kind::natural, {}}; }
    /// The velocity dP/du at the end, per unit of the global parameter u.
    static EndCondition clamped(const Vec3<T>& velocity) { return {Kind::clamped, velocity}; }
    /// The outer control point: before P_0 for the start, after P_{N−1} for the end.
    static EndCondition phantom(const Vec3<T>& point) { return {Kind::phantom, point}; }
};

/// The options of a CatmullRomCurve (see the file comment for their exact meaning).
template<Scalar T>
struct CatmullRomOptions {
    T alpha = T(0.5);        ///< knot exponent in [0, 1]: 0 uniform, 0.5 centripetal, 1 chordal
    T tension = T(0);        ///< τ ∈ [0, 1]: tangents are scaled by (1 − τ)
    bool closed = false;     ///< a closed loop through the points (then no end conditions)
    EndCondition<T> start{}; ///< open curves: condition at P_0
    EndCondition<T> end{};   ///< open curves: condition at P_{N−1}
};

/// Result of CatmullRomCurve::nearest_point: the parameter u of the nearest curve point, that
/// point, and its Euclidean distance to the query.
template<Scalar T>
struct NearestCurvePoint {
    T u;
    Vec3<T> point;
    T distance;
};

/// A Catmull-Rom curve through 3D points (see the file comment for the curve's definition).
template<Scalar T>
class CatmullRomCurve {
public:
    /// The curve through `points` with `options`. Throws orient::invalid_input (naming the value)
    /// for: fewer than 2 points; a NaN or infinite point, phantom point or clamped velocity;
    /// α or τ NaN or outside [0, 1]; an end condition other than reflect on a closed curve;
    /// points so far apart that a chord or a tangent overflows T.
    explicit CatmullRomCurve(std::vector<Vec3<T>> points, const CatmullRomOptions<T>& options = {})
        : points_(std::move(points)), options_(options) {
        build();
    }
    explicit CatmullRomCurve(std::span<const Vec3<T>> points,
                             const CatmullRomOptions<T>& options = {})
        : CatmullRomCurve(std::vector<Vec3<T>>(points.begin(), points.end()), options) {}

    /// The points the curve passes through, as given.
    std::span<const Vec3<T>> points() const { return points_; }
    const CatmullRomOptions<T>& options() const { return options_; }
    bool closed() const { return options_.closed; }
    /// N − 1 for an open curve of N points, N for a closed one. u runs over [0, segment_count()].
    std::size_t segment_count() const { return segments_.size(); }

    /// Segment k as a Hermite segment (its end velocities are per unit of u). Throws
    /// orient::invalid_input when k ≥ segment_count().
    const HermiteSegment<T>& segment(std::size_t k) const {
        check_segment_index(k, "segment");
        return segments_[k];
    }
    /// The knot interval d_k = |P_{k+1} − P_k|^α of segment k (1 for α = 0). The velocity per
    /// unit of knot parameter is derivative(u) / d_k, continuous across knots when d_k > 0.
    /// Throws orient::invalid_input when k ≥ segment_count().
    T knot_interval(std::size_t k) const {
        check_segment_index(k, "knot_interval");
        return knot_intervals_[k];
    }

    /// A copy of this curve with point i moved to p (same options). Throws orient::invalid_input
    /// for i out of range or for anything the constructor refuses.
    CatmullRomCurve with_point(std::size_t i, const Vec3<T>& p) const {
        if (i >= points_.size())
            throw invalid_input(detail::describe("CatmullRomCurve::with_point: index ", i,
                                                 " is out of range (", points_.size(), " points)"));
        std::vector<Vec3<T>> moved = points_;
        moved[i] = p;
        return CatmullRomCurve(std::move(moved), options_);
    }

    /// The curve point at u. Open curves clamp u to [0, segment_count()]; closed curves wrap it
    /// periodically into [0, segment_count()). position(k) == P_k exactly. Throws
    /// orient::invalid_input for NaN or infinite u.
    Vec3<T> position(const T& u) const {
        const Location at = locate(u, options_.closed, "position");
        return segments_[at.segment].position(at.t);
    }
    /// dP/du at u (same clamping or wrapping as position; at a knot, the segment starting there).
    Vec3<T> derivative(const T& u) const {
        const Location at = locate(u, options_.closed, "derivative");
        return segments_[at.segment].derivative(at.t);
    }
    /// position(u) and derivative(u), exactly, from one lookup of the segment.
    std::pair<Vec3<T>, Vec3<T>> position_and_derivative(const T& u) const {
        const Location at = locate(u, options_.closed, "position_and_derivative");
        const HermiteSegment<T>& s = segments_[at.segment];
        return {s.position(at.t), s.derivative(at.t)};
    }
    /// d²P/du² at u (same rules as derivative). Not continuous across knots (the curve is cubic
    /// per segment and only C¹).
    Vec3<T> second_derivative(const T& u) const {
        const Location at = locate(u, options_.closed, "second_derivative");
        return segments_[at.segment].second_derivative(at.t);
    }
    /// Curvature κ = |P′ × P″| / |P′|³ at u (units 1/length; independent of the parameter),
    /// computed after scaling, so no overflow or underflow at any scale. Where P′ = 0 exactly: 0 if
    /// P″ = 0 too (a segment resting at a repeated point), +∞ otherwise (a cusp, the limit of κ).
    T curvature(const T& u) const {
        const Location at = locate(u, options_.closed, "curvature");
        const HermiteSegment<T>& s = segments_[at.segment];
        const Vec3<T> d1 = s.derivative(at.t), d2 = s.second_derivative(at.t);
        const T m1 = max_abs(d1), m2 = max_abs(d2);
        if (m2 == T(0)) return T(0);
        if (m1 == T(0)) return std::numeric_limits<T>::infinity();
        const Vec3<T> a = d1 / m1, b = d2 / m2;
        const T na = norm(a); // in [1, √3]: no scaling needed
        return stable_norm(cross(a, b)) / (na * na * na) * (m2 / m1) / m1;
    }

    /// The whole arc length L (for a closed curve, once around).
    ///
    /// Quadrature: per segment, the speed |dP/du| is integrated by the 16-point Gauss–Legendre
    /// rule with adaptive bisection, built once at construction: an interval [a, b] is accepted
    /// when the sum over its two halves agrees with the rule over the whole to 4·ε·L_k·(b − a)
    /// (L_k the segment's length, b − a ≤ 1) or to 8·ε relative (the rounding floor), and its
    /// halves are kept. So the estimated error of each segment is below 4·ε·L_k, and partial
    /// lengths inside an interval inherit its accuracy. This is an error *estimate* (the standard
    /// one for nested rules), not a proof: the speed (√ of a quartic) is analytic except at exact
    /// cusps, where bisection isolates the kink; bisection stops at depth digits(T)/2 + 16 (only
    /// an exact cusp gets there; centripetal curves have none) or at 4098 intervals per segment.
    /// Measured (tests/curve_arc_length_test.cpp): L within 2.5·ε·L of a 50-digit reference for
    /// float, double, long double and quad; an exact cusp within 1e-16 relative in double; 1000
    /// equal steps of L/1000 equal within 5e-13 relative in double.
    T length() const { return length_; }
    /// Signed arc length from u0 to u1: distance_at_parameter(u1) − distance_at_parameter(u0),
    /// computed directly when both lie in one quadrature interval. Both parameters are clamped to
    /// [0, segment_count()] (for closed curves too: length(0, segment_count()) == length()).
    /// Throws orient::invalid_input for NaN or infinite u0, u1.
    T length(const T& u0, const T& u1) const {
        const Location a = locate(u0, false, "length"), b = locate(u1, false, "length");
        const std::size_t pa = piece_of(a), pb = piece_of(b);
        if (pa == pb) return integrate_speed(a.segment, a.t, b.t);
        return distance_at(b, pb) - distance_at(a, pa);
    }
    /// Arc length from u = 0 to u (u clamped to [0, segment_count()]). Throws
    /// orient::invalid_input for NaN or infinite u.
    T distance_at_parameter(const T& u) const {
        const Location at = locate(u, false, "distance_at_parameter");
        return distance_at(at, piece_of(at));
    }

    /// The parameter u at arc length s from u = 0: the inverse of distance_at_parameter, so that
    /// position(parameter_at_distance(s)) moves at constant speed in s. Open curves clamp s to
    /// [0, L]; closed curves wrap it into [0, L). Where the curve rests (a zero-length segment),
    /// the smallest such u. Solved within the quadrature interval holding s by Newton's method
    /// on distance(u) − s (slope = speed), bracketed, with bisection whenever a step leaves the
    /// bracket or the speed is 0; converged to ε of the interval. Throws orient::invalid_input
    /// for NaN or infinite s.
    T parameter_at_distance(const T& s) const {
        using std::floor;
        if (!is_finite(s))
            throw invalid_input(detail::describe(
                "CatmullRomCurve::parameter_at_distance: distance ", s, " is not finite"));
        T target = s;
        if (options_.closed) {
            if (!(length_ > T(0))) return T(0);
            target = s - length_ * floor(s / length_);
            if (!(target < length_) || target < T(0)) target = T(0);
        } else {
            target = target < T(0) ? T(0) : (target > length_ ? length_ : target);
        }
        auto it = std::partition_point(pieces_.begin(), pieces_.end(),
                                       [&](const Piece& p) { return p.start + p.length < target; });
        if (it == pieces_.end()) --it;
        const Piece& p = *it;
        const T local = target - p.start;
        T t;
        if (!(local > T(0)))
            t = p.a;
        else if (!(local < p.length))
            t = p.b;
        else
            t = solve_in_piece(p, local);
        return T(static_cast<unsigned long>(p.segment)) + t;
    }

    /// The curve point nearest to q (Euclidean). Global: every segment is searched; in each, the
    /// stationary points of |H(t) − q|² are all real roots in [0, 1] of the quintic
    /// (H − q)·H′, isolated by the derivative sequence and refined by bracketed Newton
    /// (polynomial_roots.hpp), and compared with the segment's two ends. Ties go to the smallest
    /// u; for closed curves u ∈ [0, segment_count()). Throws orient::invalid_input for a NaN or
    /// infinite q.
    NearestCurvePoint<T> nearest_point(const Vec3<T>& q) const {
        if (!is_finite(q))
            throw invalid_input(
                detail::describe("CatmullRomCurve::nearest_point: query ", q, " is not finite"));
        std::size_t best_segment = 0;
        T best_t(0), best_distance = stable_norm(segments_[0].p0 - q);
        for (std::size_t k = 0; k < segments_.size(); ++k) {
            const HermiteSegment<T>& s = segments_[k];
            std::vector<T> candidates = stationary_parameters(s, q);
            candidates.insert(candidates.begin(), T(0));
            candidates.push_back(T(1));
            for (const T& t : candidates) {
                const T distance = stable_norm(s.position(t) - q);
                if (distance < best_distance)
                    best_segment = k, best_t = t, best_distance = distance;
            }
        }
        // Reported through u, so that point == position(u) and distance == |point − q| exactly.
        T u = T(static_cast<unsigned long>(best_segment)) + best_t;
        if (options_.closed && !(u < T(static_cast<unsigned long>(segments_.size())))) u = T(0);
        const Vec3<T> point = position(u);
        return {u, point, stable_norm(point - q)};
    }

private:
    struct Location {
        std::size_t segment;
        T t;
    };
    /// One accepted quadrature interval [a, b] of a segment's parameter, its length, and the arc
    /// length of the curve before it.
    struct Piece {
        std::size_t segment;
        T a, b, start, length;
    };

    std::vector<Vec3<T>> points_;
    CatmullRomOptions<T> options_;
    std::vector<T> knot_intervals_;
    std::vector<HermiteSegment<T>> segments_;
    std::vector<Piece> pieces_;
    std::vector<std::size_t> first_piece_; // pieces of segment k: [first_piece_[k], [k + 1])
    T length_{0};

    void check_segment_index(std::size_t k, const char* what) const {
        if (k >= segments_.size())
            throw invalid_input(detail::describe("CatmullRomCurve::", what, ": segment ", k,
                                                 " is out of range (", segments_.size(),
                                                 " segments)"));
    }

    static void require_finite(const Vec3<T>& v, const char* what) {
        if (!is_finite(v))
            throw invalid_input(
                detail::describe("CatmullRomCurve: ", what, " ", v, " is not finite"));
    }

    /// d = |chord|^α, with d = 1 for α = 0 (even for a zero chord) and d = 0 for a zero chord.
    T knot_interval_of(const Vec3<T>& chord) const {
        using std::pow;
        using std::sqrt;
        const T& alpha = options_.alpha;
        if (alpha == T(0)) return T(1);
        const T length = stable_norm(chord);
        if (length == T(0)) return T(0);
        if (alpha == T(1)) return length;
        if (alpha == T(0.5)) return sqrt(length);
        return pow(length, alpha);
    }

    /// The Catmull-Rom velocities at a point between chord `before` (interval d_b) and chord
    /// `after` (interval d_a), per unit of segment parameter, untensed: first for the segment
    /// that starts at the point (interval d_a), second for the one that ends there (d_b).
    /// d_k · v_j expanded as weights in [0, 1] times vectors no longer than the longer chord.
    static std::pair<Vec3<T>, Vec3<T>> knot_tangents(const Vec3<T>& before, const T& d_b,
                                                     const Vec3<T>& after, const T& d_a) {
        const T sum = d_b + d_a;
        if (!(sum > T(0))) return {Vec3<T>{}, Vec3<T>{}};
        const T w_a = d_a / sum, w_b = d_b / sum;
        // (before / d_b) · d_a: the chord velocity before, per unit of the interval after.
        const Vec3<T> before_scaled = d_b > T(0) ? (before / d_b) * d_a : Vec3<T>{};
        const Vec3<T> after_scaled = d_a > T(0) ? (after / d_a) * d_b : Vec3<T>{};
        return {w_a * before_scaled + w_b * after, w_a * before + w_b * after_scaled};
    }

    void build() {
        const std::size_t n = points_.size();
        const T& alpha = options_.alpha;
        const T& tension = options_.tension;
        if (n < 2)
            throw invalid_input(detail::describe("CatmullRomCurve: ", n,
                                                 " point(s) given; a curve needs at least 2"));
        for (std::size_t i = 0; i < n; ++i)
            if (!is_finite(points_[i]))
                throw invalid_input(detail::describe("CatmullRomCurve: point ", i, " = ",
                                                     points_[i], " is not finite"));
        if (!(alpha >= T(0) && alpha <= T(1)))
            throw invalid_input(detail::describe("CatmullRomCurve: alpha = ", alpha,
                                                 " is not in [0, 1] (0 uniform, 0.5 centripetal, "
                                                 "1 chordal)"));
        if (!(tension >= T(0) && tension <= T(1)))
            throw invalid_input(
                detail::describe("CatmullRomCurve: tension = ", tension, " is not in [0, 1]"));
        using Kind = typename EndCondition<T>::Kind;
        if (options_.closed &&
            (options_.start.kind != Kind::reflect || options_.end.kind != Kind::reflect))
            throw invalid_input("CatmullRomCurve: a closed curve takes no end conditions (leave "
                                "start and end at their default, reflect)");
        for (const EndCondition<T>* e : {&options_.start, &options_.end})
            if (e->kind == Kind::clamped || e->kind == Kind::phantom)
                require_finite(e->value, e->kind == Kind::clamped ? "clamped end velocity"
                                                                  : "phantom end point");

        const std::size_t segments = options_.closed ? n : n - 1;
        std::vector<Vec3<T>> chords(segments);
        knot_intervals_.resize(segments);
        for (std::size_t k = 0; k < segments; ++k) {
            chords[k] = points_[(k + 1) % n] - points_[k];
            if (!is_finite(chords[k]))
                throw invalid_input(detail::describe("CatmullRomCurve: the chord from point ", k,
                                                     " to the next overflows: points ", points_[k],
                                                     " and ", points_[(k + 1) % n]));
            knot_intervals_[k] = knot_interval_of(chords[k]);
        }
        const T keep = T(1) - tension;
        std::vector<Vec3<T>> start_tangent(segments), end_tangent(segments);
        // Interior points: open j = 1 … N−2 (between segments j−1 and j); closed: every j.
        const std::size_t first = options_.closed ? 0 : 1;
        for (std::size_t j = first; j < (options_.closed ? n : n - 1); ++j) {
            const std::size_t before = (j + segments - 1) % segments, after = j;
            const auto [m_after, m_before] = knot_tangents(chords[before], knot_intervals_[before],
                                                           chords[after], knot_intervals_[after]);
            start_tangent[after] = keep * m_after;
            end_tangent[before] = keep * m_before;
        }
        if (!options_.closed) {
            const std::size_t last = segments - 1;
            const EndCondition<T>&start = options_.start, &end = options_.end;
            if (start.kind == Kind::reflect) start_tangent[0] = keep * chords[0];
            if (start.kind == Kind::clamped) start_tangent[0] = start.value;
            if (start.kind == Kind::phantom) {
                const Vec3<T> outer = points_[0] - start.value;
                require_finite(outer, "chord from the phantom start point");
                start_tangent[0] = keep * knot_tangents(outer, knot_interval_of(outer), chords[0],
                                                        knot_intervals_[0])
                                              .first;
            }
            if (end.kind == Kind::reflect) end_tangent[last] = keep * chords[last];
            if (end.kind == Kind::clamped) end_tangent[last] = end.value;
            if (end.kind == Kind::phantom) {
                const Vec3<T> outer = end.value - points_[n - 1];
                require_finite(outer, "chord to the phantom end point");
                end_tangent[last] = keep * knot_tangents(chords[last], knot_intervals_[last], outer,
                                                         knot_interval_of(outer))
                                               .second;
            }
            // Natural: H″ = 0 at the end, i.e. m0 = (3(p1 − p0) − m1) / 2 (and mirrored).
            if (start.kind == Kind::natural && end.kind == Kind::natural && segments == 1) {
                start_tangent[0] = end_tangent[0] = chords[0];
            } else {
                if (start.kind == Kind::natural)
                    start_tangent[0] = (T(3) * chords[0] - end_tangent[0]) / T(2);
                if (end.kind == Kind::natural)
                    end_tangent[last] = (T(3) * chords[last] - start_tangent[last]) / T(2);
            }
        }
        segments_.resize(segments);
        for (std::size_t k = 0; k < segments; ++k) {
            if (!is_finite(start_tangent[k]) || !is_finite(end_tangent[k]))
                throw invalid_input(detail::describe("CatmullRomCurve: the tangents of segment ", k,
                                                     " overflow (points too far apart)"));
            segments_[k] = {points_[k], start_tangent[k], points_[(k + 1) % n], end_tangent[k]};
        }
        build_arc_length();
    }

    T speed(std::size_t k, const T& t) const { return stable_norm(segments_[k].derivative(t)); }

    T integrate_speed(std::size_t k, const T& a, const T& b) const {
        return detail::integrate_gauss_legendre16([&](const T& t) { return speed(k, t); }, a, b);
    }

    void refine(std::size_t k, const T& a, const T& b, const T& coarse, int depth,
                const T& tolerance_per_unit, int max_depth) {
        using std::abs;
        const T m = (a + b) / T(2);
        const T left = integrate_speed(k, a, m), right = integrate_speed(k, m, b);
        const T fine = left + right, difference = abs(fine - coarse);
        // The piece budget bounds the work even if rounding noise kept every test failing.
        const bool budget_spent = pieces_.size() - first_piece_[k] >= 4096;
        if (difference <= tolerance_per_unit * (b - a) ||
            difference <= T(8) * epsilon<T>() * fine || depth >= max_depth || budget_spent ||
            !(a < m && m < b)) {
            pieces_.push_back({k, a, m, T(0), left});
            pieces_.push_back({k, m, b, T(0), right});
            return;
        }
        refine(k, a, m, left, depth + 1, tolerance_per_unit, max_depth);
        refine(k, m, b, right, depth + 1, tolerance_per_unit, max_depth);
    }

    void build_arc_length() {
        const int max_depth = std::numeric_limits<T>::digits / 2 + 16;
        pieces_.clear();
        first_piece_.assign(segments_.size() + 1, 0);
        for (std::size_t k = 0; k < segments_.size(); ++k) {
            first_piece_[k] = pieces_.size();
            const T whole = integrate_speed(k, T(0), T(1));
            refine(k, T(0), T(1), whole, 0, T(4) * epsilon<T>() * whole, max_depth);
        }
        first_piece_[segments_.size()] = pieces_.size();
        T total(0);
        for (Piece& p : pieces_) {
            p.start = total;
            total += p.length;
        }
        length_ = total;
    }

    /// Finds segment and local t for u: wrapped into [0, n) when `wrap`, else clamped to [0, n].
    Location locate(const T& u, bool wrap, const char* what) const {
        using std::floor;
        if (!is_finite(u))
            throw invalid_input(detail::describe("CatmullRomCurve::", what, ": parameter u = ", u,
                                                 " is not finite"));
        const std::size_t n = segments_.size();
        const T end = T(static_cast<unsigned long>(n));
        T v = u;
        if (wrap) {
            v = u - end * floor(u / end);
            if (!(v < end) || v < T(0)) v = T(0);
        } else {
            v = v < T(0) ? T(0) : (v > end ? end : v);
        }
        std::size_t k = static_cast<std::size_t>(static_cast<unsigned long>(floor(v)));
        if (k >= n) k = n - 1;
        return {k, v - T(static_cast<unsigned long>(k))};
    }

    /// The piece of segment at.segment holding at.t (the first whose end is ≥ t).
    std::size_t piece_of(const Location& at) const {
        const auto begin = pieces_.begin() + static_cast<std::ptrdiff_t>(first_piece_[at.segment]);
        const auto end =
            pieces_.begin() + static_cast<std::ptrdiff_t>(first_piece_[at.segment + 1]);
        auto it = std::partition_point(begin, end, [&](const Piece& p) { return p.b < at.t; });
        if (it == end) --it;
        return static_cast<std::size_t>(it - pieces_.begin());
    }

    T distance_at(const Location& at, std::size_t piece) const {
        const Piece& p = pieces_[piece];
        if (at.t == p.b) return p.start + p.length;
        return p.start + integrate_speed(at.segment, p.a, at.t);
    }

    /// t in [p.a, p.b] with ∫_{p.a}^{t} speed = local, for 0 < local < p.length.
    T solve_in_piece(const Piece& p, const T& local) const {
        using std::abs;
        T lo = p.a, hi = p.b;
        T t = p.a + (p.b - p.a) * (local / p.length);
        const T width = p.b - p.a;
        const int limit = 2 * std::numeric_limits<T>::digits + 20;
        for (int iteration = 0; iteration < limit; ++iteration) {
            const T f = integrate_speed(p.segment, p.a, t) - local;
            if (f == T(0)) break;
            if (f < T(0))
                lo = t;
            else
                hi = t;
            const T slope = speed(p.segment, t);
            T next = slope > T(0) ? t - f / slope : (lo + hi) / T(2);
            if (!(next > lo && next < hi)) next = (lo + hi) / T(2);
            const T step = abs(next - t);
            t = next;
            if (step <= epsilon<T>() * width || hi - lo <= T(2) * epsilon<T>() * abs(hi)) break;
        }
        return t;
    }

    /// All t ∈ [0, 1] where d/dt |H(t) − q|² = 0, from the quintic (H − q)·H′ in the power basis
    /// H = c0 + c1 t + c2 t² + c3 t³, scaled by the largest coefficient (roots are scale free).
    static std::vector<T> stationary_parameters(const HermiteSegment<T>& s, const Vec3<T>& q) {
        Vec3<T> c0 = s.p0 - q, c1 = s.m0;
        const Vec3<T> chord = s.p1 - s.p0;
        Vec3<T> c2 = T(3) * chord - T(2) * s.m0 - s.m1;
        Vec3<T> c3 = s.m0 + s.m1 - T(2) * chord;
        T scale = max_abs(c0);
        for (const Vec3<T>* c : {&c1, &c2, &c3})
            if (max_abs(*c) > scale) scale = max_abs(*c);
        if (!(scale > T(0)) || !is_finite(scale)) return {};
        c0 /= scale, c1 /= scale, c2 /= scale, c3 /= scale;
        std::vector<T> g{dot(c0, c1),
                         T(2) * dot(c0, c2) + dot(c1, c1),
                         T(3) * dot(c0, c3) + T(3) * dot(c1, c2),
                         T(4) * dot(c1, c3) + T(2) * dot(c2, c2),
                         T(5) * dot(c2, c3),
                         T(3) * dot(c3, c3)};
        return detail::polynomial_roots_in(std::move(g), T(0), T(1));
    }
};

} // namespace orient
