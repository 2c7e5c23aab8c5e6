// orient/track/keys.hpp: what every rotation track shares: the sample it returns (rotation,
// angular velocity, angular acceleration), the checks on key times and key quaternions, the
// hemisphere alignment of keys, and the lookup of the interval holding a time.
//
// Conventions (docs/conventions.md):
// - Angular velocity ω and acceleration α are in the **world frame**: dq/dt = ½ (ω, 0) ⊗ q, in
//   radians per unit of the key times (per second when times are seconds), α = dω/dt. The body
//   frame values are ω_b = rotate(q*, ω) and α_b = dω_b/dt = rotate(q*, α) (the term ω_b × ω_b
//   of the frame change vanishes).
// - q and −q are the same rotation. A track puts each key in the hemisphere of the previous one
//   (negated when their dot product is negative, kept at exactly 0), so interpolation never takes
//   the long way round because of a key's sign.
#pragma once

#include "../error.hpp"
#include "../quaternion.hpp"

#include <algorithm>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace orient {

/// A track evaluated at one time: the rotation and its first two derivatives, in the world frame.
template<Scalar T>
struct TrackSample {
    Quat<T> rotation;             ///< unit quaternion (the track's hemisphere-aligned sign)
    Vec3<T> angular_velocity;     ///< world frame, rad per time unit: dq/dt = ½ (ω, 0) ⊗ q
    Vec3<T> angular_acceleration; ///< world frame, dω/dt, rad per time unit²

    /// ω in the body frame (the frame turned by `rotation`): rotate(q*, ω); dq/dt = ½ q ⊗ (ω_b, 0).
    Vec3<T> body_angular_velocity() const {
        return orient::rotate(conjugate(rotation), angular_velocity);
    }
    /// α in the body frame: dω_b/dt = rotate(q*, α).
    Vec3<T> body_angular_acceleration() const {
        return orient::rotate(conjugate(rotation), angular_acceleration);
    }
};

/// A sampling cursor: the interval a track found for the last time sampled through it. Passing
/// the same cursor to successive calls (`RotationTrack::evaluate(t, cursor)`, `rotation_at(t,
/// cursor)`) makes times that stay in one interval, as sorted or nearly sorted times mostly do,
/// skip the binary search; the results are exactly those of the calls without a cursor, for any
/// times in any order (a stale interval only costs a comparison). A cursor holds no reference to
/// the track: one cursor per track and per thread (it is written by every call); a default
/// cursor, or one used with another track, is merely a poor hint.
struct TrackCursor {
    std::size_t interval = 0;
};

/// What a track does at times outside [t_first, t_last].
enum class OutOfRange {
    clamp,  ///< hold the first or last key: that rotation, zero velocity and acceleration
    extend, ///< continue the first or last interval's curve (step tracks hold the end key)
};

namespace detail {

/// Checks key times for a track: at least one, each finite, strictly increasing, and the span
/// from the first to the last finite in T (the interval lengths t_{i+1} − t_i are divided by:
/// times −1e308 and 1e308 would give an infinite length). Throws invalid_input naming `who`,
/// the index and the value.
template<Scalar T>
inline void check_key_times(std::string_view who, std::span<const T> times) {
    if (times.empty())
        throw invalid_input(detail::describe(who, ": no keys (at least 1 is needed)"));
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (!is_finite(times[i]))
            throw invalid_input(detail::describe(who, ": key time ", i, " = ", times[i],
                                                 " is not a finite number"));
        if (i > 0 && !(times[i] > times[i - 1]))
            throw invalid_input(detail::describe(who, ": key time ", i, " = ", times[i],
                                                 " is not greater than key time ", i - 1, " = ",
                                                 times[i - 1], " (times must strictly increase)"));
    }
    if (!is_finite(T(times.back() - times.front())))
        throw invalid_input(detail::describe(who, ": key times from ", times.front(), " to ",
                                             times.back(),
                                             " span more than the largest finite number"));
}

/// Checks one key quaternion and returns it normalised. Throws invalid_input naming `who`, what
/// (e.g. "key", "in-tangent"), the index and the value for a NaN or infinite component or zero.
template<Scalar T>
inline Quat<T> checked_unit_key(std::string_view who, std::string_view what, std::size_t i,
                                const Quat<T>& q) {
    if (!is_finite(q))
        throw invalid_input(detail::describe(who, ": ", what, " ", i, " (x, y, z | w) = ", q,
                                             " has a NaN or infinite component"));
    if (!(max_abs(q) > T(0)))
        throw invalid_input(
            detail::describe(who, ": ", what, " ", i, " is the zero quaternion: not a rotation"));
    return normalize(q);
}

/// Normalises every key (checked) and puts each in the hemisphere of the one before it.
template<Scalar T>
inline std::vector<Quat<T>> aligned_unit_keys(std::string_view who, std::span<const Quat<T>> keys) {
    std::vector<Quat<T>> out;
    out.reserve(keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) {
        Quat<T> q = checked_unit_key(who, "key", i, keys[i]);
        if (i > 0 && dot(out.back(), q) < T(0)) q = -q;
        out.push_back(q);
    }
    return out;
}

/// Index i of the interval [t_i, t_{i+1}) holding t, by binary search, clamped to the first and
/// last interval (t < t_0 gives 0, t ≥ t_last gives the last interval): the same index as
/// std::upper_bound(times, t) − 1, clamped. Branch-free: the search halves a window of fixed
/// length (⌈log₂ n⌉ steps whatever t is), keeping the upper half when its first time is ≤ t, a
/// select the compiler makes a conditional move; so random times cost no mispredicted branch.
/// Precondition: at least 2 strictly increasing times; t not NaN (a NaN t gives 0).
template<Scalar T>
inline std::size_t interval_index(std::span<const T> times, const T& t) {
    const T* base = times.data();
    std::size_t len = times.size();
    // Invariant: the last time ≤ t (if any is) lies in [base, base + len), and base[0] ≤ t
    // unless base is still times[0].
    while (len > 1) {
        const std::size_t half = len / 2;
        base = base[half] <= t ? base + half : base;
        len -= half;
    }
    const std::size_t i = static_cast<std::size_t>(base - times.data());
    return i < times.size() - 2 ? i : times.size() - 2;
}

/// interval_index(times, t), first trying `hint` (the interval found last time): when
/// times[hint] ≤ t < times[hint + 1] that is the answer and no search is made; otherwise the
/// binary search. Either way the result is exactly interval_index(times, t) (the hint only saves
/// work, a wrong or stale one costs one comparison), and `hint` is set to it. Preconditions as
/// interval_index; any hint value is accepted.
template<Scalar T>
inline std::size_t interval_index(std::span<const T> times, const T& t, std::size_t& hint) {
    const std::size_t h = hint;
    if (h < times.size() - 1 && times[h] <= t && t < times[h + 1]) return h;
    hint = interval_index(times, t);
    return hint;
}

} // namespace detail
} // namespace orient
