// orient/track/rotation_track.hpp: RotationTrack, a rotation as a function of time through keys
// at arbitrary (strictly increasing) times.
//
// Modes (TrackInterpolation):
// - step:         the key at or before t (piecewise constant; velocity and acceleration 0).
// - linear:       slerp between neighbouring keys (C⁰: constant velocity on each interval).
// - squad:        SQUAD with time-corrected control points (track/squad.hpp): angular velocity
//                 continuous at every key for any key spacing (C¹). `SquadTangents::shoemake`
//                 gives plain Shoemake control points instead (C¹ only for equal spacing).
// - cubic_spline: the C² spline of track/spline.hpp (scipy's RotationSpline construction):
//                 angular velocity and acceleration continuous.
//
// Conventions: keys are normalised and each is put in the hemisphere of the previous key (so a
// key's sign never makes the track take the long way); `keys()` returns those aligned keys, and
// at a key time `evaluate` returns that key exactly (bit for bit). Angular velocity and
// acceleration are in the world frame (TrackSample, track/keys.hpp), per unit of the key times.
// At an interior key time the derivatives are those of the interval starting there; use
// `evaluate_on_interval(i − 1, t_i)` for the other side. Outside [t_first, t_last] the track
// clamps (holds the end key, derivatives 0) unless OutOfRange::extend is chosen.
//
// Sampling: the interval holding t is found by a branch-free binary search over the key times
// (or from a TrackCursor's last interval, for sorted times); everything of an interval that does
// not depend on t (slerp's arc and tangents, squad's inner slerps, the spline's cubic
// coefficients, linear's constant angular velocity) is computed once at construction, so a
// sample gives the same bits as the per-sample formulas (tests/track_sampling_test.cpp).
//
// Editing: a RotationTrack is immutable, built from its keys; everything it precomputes
// (control points, spline rates) belongs to that one set of keys. To change a key, build a new
// track from the edited times and keys (`times()` and `keys()` give them back): no cache can go
// stale, and there is nothing to refresh.
#pragma once

#include "../error.hpp"
#include "../interpolate.hpp"
#include "keys.hpp"
#include "spline.hpp"
#include "squad.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace orient {

/// How a RotationTrack interpolates between keys.
enum class TrackInterpolation { step, linear, squad, cubic_spline };

/// Control points of the squad mode.
enum class SquadTangents {
    time_corrected, ///< time_corrected_squad_control_point: C¹ for any key times (the default)
    shoemake,       ///< squad_control_point (Shoemake 1987): C¹ only when keys are equally spaced
};

/// What the cubic spline does when its iteration does not converge.
enum class OnNonConvergence {
    throw_error, ///< the constructor throws invalid_input (the default)
    keep,        ///< keep the unconverged spline; spline_report() says so
};

template<Scalar T>
struct TrackOptions {
    OutOfRange out_of_range = OutOfRange::clamp;
    SquadTangents squad_tangents = SquadTangents::time_corrected;
    SplineSolveOptions<T> spline{};
    OnNonConvergence on_nonconvergence = OnNonConvergence::throw_error;
};

template<Scalar T>
class RotationTrack {
public:
    /// Builds a track through `keys` at `times`. Keys are normalised (any finite non-zero scale)
    /// and hemisphere-aligned to the previous key.
    ///
    /// Throws orient::invalid_input, naming the index and value, for: no keys; a different number
    /// of times and keys; a NaN or infinite time; a time not greater than the one before; two
    /// consecutive times closer than (min/ε)^(1/3) or further apart than max^(1/3)/4 (about
    /// 4.6e-98 and 1.4e102 in double: the spline's cubic divides by the interval cubed); a key
    /// that is zero or has a NaN or infinite component; for cubic_spline, an angular-rate iteration
    /// that did not converge (unless options.on_nonconvergence is `keep`: then spline_report()
    /// says so, and rates that diverged may be NaN).
    RotationTrack(std::span<const T> times, std::span<const Quat<T>> keys, TrackInterpolation mode,
                  const TrackOptions<T>& options = {})
        : mode_(mode), options_(options) {
        if (times.size() != keys.size())
            throw invalid_input(detail::describe("RotationTrack: ", times.size(), " key times but ",
                                                 keys.size(), " key rotations"));
        detail::check_key_times("RotationTrack", times);
        // Intervals whose cube under- or overflows (the spline's cubic divides by h³), so short
        // that the rates would overflow, or long enough to overflow themselves.
        using std::pow;
        static const T shortest = pow(std::numeric_limits<T>::min() / epsilon<T>(), T(1) / T(3));
        static const T longest = pow(std::numeric_limits<T>::max(), T(1) / T(3)) / T(4);
        for (std::size_t i = 0; i + 1 < times.size(); ++i) {
            const T h = times[i + 1] - times[i];
            if (!(h >= shortest && h <= longest))
                throw invalid_input(detail::describe("RotationTrack: key times ", i, " and ", i + 1,
                                                     " (", times[i], ", ", times[i + 1], ") are ",
                                                     h, " apart: intervals must be in [", shortest,
                                                     ", ", longest, "]"));
        }
        times_.assign(times.begin(), times.end());
        keys_ = detail::aligned_unit_keys("RotationTrack", keys);
        if (keys_.size() < 2) return;
        if (mode_ == TrackInterpolation::linear) build_linear();
        if (mode_ == TrackInterpolation::squad) build_squad();
        if (mode_ == TrackInterpolation::cubic_spline) build_spline();
    }

    TrackInterpolation interpolation() const { return mode_; }
    const TrackOptions<T>& options() const { return options_; }
    std::size_t size() const { return keys_.size(); }
    /// The key times, as given.
    std::span<const T> times() const { return times_; }
    /// The keys as the track uses them: normalised, each in the hemisphere of the previous one.
    std::span<const Quat<T>> keys() const { return keys_; }
    /// The squad mode's control point of each key (empty for other modes or a single key).
    std::span<const Quat<T>> squad_control_points() const { return controls_; }
    /// How the cubic spline's iteration went (converged, iterations 0, for other modes).
    const SplineSolveReport<T>& spline_report() const { return spline_.report; }

    /// Index i of the interval [t_i, t_{i+1}) holding t (binary search), clamped to the first and
    /// last interval. Throws invalid_input for NaN t or a track of one key (no interval).
    std::size_t interval_at(const T& t) const {
        check_time(t);
        if (keys_.size() < 2)
            throw invalid_input("RotationTrack::interval_at: a track of one key has no interval");
        return detail::interval_index(std::span<const T>(times_), t);
    }

    /// The rotation, world-frame angular velocity and acceleration at time t (see the file
    /// comment for key times and times outside the keys). Throws invalid_input for NaN t, and, with
    /// OutOfRange::extend on a track that moves (two keys or more, not step), for an infinite t
    /// or a finite one so far outside the keys that the extended curve overflows.
    TrackSample<T> evaluate(const T& t) const {
        std::size_t hint = no_hint;
        return sample(t, true, hint);
    }

    /// The rotation at t, the same bits as evaluate(t).rotation without computing derivatives.
    Quat<T> rotation_at(const T& t) const {
        std::size_t hint = no_hint;
        return sample(t, false, hint).rotation;
    }

    /// evaluate(t), exactly, starting the interval lookup at the cursor's interval and leaving the
    /// interval of t there (TrackCursor, track/keys.hpp): for sorted times, in the same interval
    /// most of the time, no binary search. Same errors as evaluate(t).
    TrackSample<T> evaluate(const T& t, TrackCursor& cursor) const {
        return sample(t, true, cursor.interval);
    }

    /// rotation_at(t), exactly, with a cursor (as evaluate(t, cursor)).
    Quat<T> rotation_at(const T& t, TrackCursor& cursor) const {
        return sample(t, false, cursor.interval).rotation;
    }

    /// The curve of interval i = [t_i, t_{i+1}] evaluated at t with no clamping (t outside the
    /// interval continues that piece's formula). At t = t_{i+1} it gives the left-hand limit of
    /// the derivatives at key i + 1, at t = t_i the right-hand one. Step mode gives key i.
    /// Throws invalid_input for i ≥ size() − 1, a non-finite t, or a t so far outside the
    /// interval that the continued formula overflows.
    TrackSample<T> evaluate_on_interval(std::size_t i, const T& t) const {
        if (keys_.size() < 2 || i + 1 >= keys_.size())
            throw invalid_input(detail::describe("RotationTrack::evaluate_on_interval: interval ",
                                                 i, " does not exist (", keys_.size(), " keys)"));
        if (!is_finite(t))
            throw invalid_input(detail::describe("RotationTrack::evaluate_on_interval: time ", t,
                                                 " is not a finite number"));
        return finite_extension(on_interval(i, t, true), t, "RotationTrack::evaluate_on_interval");
    }

private:
    static void check_time(const T& t) {
        if (!(t == t)) throw invalid_input("RotationTrack: the time to evaluate at is NaN");
    }

    TrackSample<T> hold(std::size_t k) const { return {keys_[k], Vec3<T>{}, Vec3<T>{}}; }

    // A piece's formula continued far outside its interval overflows (a spline's cubic, squad's
    // weight 2u(1 − u), t − t_i itself): refused rather than returned as NaN or infinity (within
    // the intervals RotationTrack accepts, the curve and its derivatives are finite).
    static TrackSample<T> finite_extension(const TrackSample<T>& s, const T& t, const char* where) {
        if (!is_finite(s.rotation) || !is_finite(s.angular_velocity) ||
            !is_finite(s.angular_acceleration))
            throw invalid_input(detail::describe(where, ": time ", t,
                                                 " is too far outside the keys to extend the "
                                                 "curve (it overflows)"));
        return s;
    }

    // A hint no interval has: the lookup goes straight to the binary search.
    static constexpr std::size_t no_hint = std::numeric_limits<std::size_t>::max();

    // evaluate / rotation_at: with derivatives = false the velocity and acceleration are left 0.
    // `hint`: the interval to try first, set to the interval of t when t is inside the keys.
    TrackSample<T> sample(const T& t, bool derivatives, std::size_t& hint) const {
        check_time(t);
        const std::size_t n = keys_.size();
        if (n == 1) return hold(0);
        if (t <= times_.front() || t >= times_.back()) {
            const std::size_t end_key = t <= times_.front() ? 0 : n - 1;
            const bool outside = t < times_.front() || t > times_.back();
            if (outside &&
                (options_.out_of_range == OutOfRange::clamp || mode_ == TrackInterpolation::step))
                return hold(end_key);
            if (!is_finite(t))
                throw invalid_input("RotationTrack::evaluate: cannot extend the track to an "
                                    "infinite time");
            if (!outside && !derivatives) return hold(end_key);
            TrackSample<T> s = on_interval(end_key == 0 ? 0 : n - 2, t, derivatives);
            if (!outside) s.rotation = keys_[end_key]; // a key time: the key itself
            return finite_extension(s, t, "RotationTrack::evaluate");
        }
        const std::size_t i = detail::interval_index(std::span<const T>(times_), t, hint);
        if (t == times_[i]) {
            if (!derivatives) return hold(i);
            TrackSample<T> s = on_interval(i, t, true);
            s.rotation = keys_[i]; // a key time: the key itself
            return s;
        }
        return on_interval(i, t, derivatives);
    }

    // The piece of interval i at t. Preconditions: i valid, t finite.
    TrackSample<T> on_interval(std::size_t i, const T& t, bool derivatives) const {
        const Quat<T>& q0 = keys_[i];
        const T h = times_[i + 1] - times_[i];
        const T u = (t - times_[i]) / h;
        switch (mode_) {
        case TrackInterpolation::step:
            return hold(i);
        case TrackInterpolation::linear:
            // slerp(q_i, q_{i+1}, u, as_given) and slerp_angular_velocity(q_i, q_{i+1}) / h.
            return {key_pieces_[i].at(u), derivatives ? rates_[i] : Vec3<T>{}, Vec3<T>{}};
        case TrackInterpolation::squad: {
            if (!derivatives) {
                // squad(q_i, q_{i+1}, s_i, s_{i+1}, u), its inner slerps precomputed.
                const T g = T(2) * u * (T(1) - u);
                return {
                    slerp(key_pieces_[i].at(u), control_pieces_[i].at(u), g, SlerpPath::as_given),
                    {},
                    {}};
            }
            const detail::SquadPieceDerivatives<T> d =
                detail::squad_piece_derivatives(key_pieces_[i], control_pieces_[i],
                                                squad_key_turns_[i], squad_control_turns_[i], u);
            return world_sample(d.rotation, d.body_velocity / h, d.body_acceleration / (h * h));
        }
        case TrackInterpolation::cubic_spline:
        default: {
            const T tau = t - times_[i];
            if (!derivatives)
                return {q0 * detail::exp_rotation_vector(
                                 detail::spline_piece_position(spline_coefficients_[i], tau)),
                        {},
                        {}};
            const detail::SplinePiecePoint<T> p =
                detail::spline_piece_point(spline_coefficients_[i], tau);
            const Quat<T> q = q0 * detail::exp_rotation_vector(p.r);
            return world_sample(q, detail::exp_jacobian_times(p.r, p.r_d),
                                detail::exp_jacobian_times(p.r, p.r_dd) +
                                    detail::exp_jacobian_rate_term(p.r, p.r_d));
        }
        }
    }

    static TrackSample<T> world_sample(const Quat<T>& q, const Vec3<T>& body_velocity,
                                       const Vec3<T>& body_acceleration) {
        return {q, rotate(q, body_velocity), rotate(q, body_acceleration)};
    }

    // Per interval: the slerp between its keys with its constant part precomputed, and its
    // constant angular velocity, slerp_angular_velocity / h.
    void build_linear() {
        const std::size_t n = keys_.size();
        key_pieces_.reserve(n - 1);
        rates_.reserve(n - 1);
        for (std::size_t i = 0; i + 1 < n; ++i) {
            key_pieces_.emplace_back(keys_[i], keys_[i + 1]);
            rates_.push_back(slerp_angular_velocity(keys_[i], keys_[i + 1], SlerpPath::as_given) /
                             (times_[i + 1] - times_[i]));
        }
    }

    void build_squad() {
        const std::size_t n = keys_.size();
        controls_.resize(n);
        controls_.front() = keys_.front();
        controls_.back() = keys_.back();
        for (std::size_t i = 1; i + 1 < n; ++i) {
            if (options_.squad_tangents == SquadTangents::shoemake)
                controls_[i] = squad_control_point(keys_[i - 1], keys_[i], keys_[i + 1]);
            else
                controls_[i] = time_corrected_squad_control_point(
                    keys_[i - 1], keys_[i], keys_[i + 1], times_[i] - times_[i - 1],
                    times_[i + 1] - times_[i]);
        }
        // Per interval: the two inner slerps of squad and their constant rotation vectors.
        for (std::size_t i = 0; i + 1 < n; ++i) {
            key_pieces_.emplace_back(keys_[i], keys_[i + 1]);
            control_pieces_.emplace_back(controls_[i], controls_[i + 1]);
            squad_key_turns_.push_back(
                detail::geodesic_rotation_vector_between(keys_[i], keys_[i + 1]));
            squad_control_turns_.push_back(
                detail::geodesic_rotation_vector_between(controls_[i], controls_[i + 1]));
        }
    }

    void build_spline() {
        spline_ = detail::solve_spline_rates(times_, keys_, options_.spline);
        for (std::size_t i = 0; i + 1 < keys_.size(); ++i)
            spline_coefficients_.push_back(detail::spline_piece_coefficients(
                spline_.theta[i], spline_.start_rate[i], spline_.end_rate[i],
                T(times_[i + 1] - times_[i])));
        const SplineSolveReport<T>& r = spline_.report;
        if (!r.converged && options_.on_nonconvergence == OnNonConvergence::throw_error)
            throw invalid_input(detail::describe(
                "RotationTrack (cubic_spline): the angular-rate iteration did not converge after ",
                r.iterations, " iterations (last relative change ", r.last_relative_change,
                ", tolerance ", r.tolerance,
                "); the keys turn too far between key times for the fixed-point solve. Add keys, "
                "raise SplineSolveOptions::max_iterations, or pass OnNonConvergence::keep to "
                "inspect spline_report()"));
    }

    TrackInterpolation mode_;
    TrackOptions<T> options_;
    std::vector<T> times_;
    std::vector<Quat<T>> keys_;
    std::vector<Quat<T>> controls_;
    detail::SplineRates<T> spline_;
    // What sampling needs per interval i = [t_i, t_{i+1}], computed once from the keys:
    std::vector<detail::SlerpPiece<T>> key_pieces_;     // linear, squad: slerp q_i → q_{i+1}
    std::vector<Vec3<T>> rates_;                        // linear: its angular velocity
    std::vector<detail::SlerpPiece<T>> control_pieces_; // squad: slerp s_i → s_{i+1}
    std::vector<Vec3<T>> squad_key_turns_;              // squad: rotation vector q_i⁻¹ q_{i+1}
    std::vector<Vec3<T>> squad_control_turns_;          // squad: rotation vector s_i⁻¹ s_{i+1}
    std::vector<detail::SplinePieceCoefficients<T>> spline_coefficients_; // cubic_spline
};

} // namespace orient
