// orient/animation/playback.hpp: how wall-clock time drives a clip: play modes (once, loop,
// ping-pong), a playback rate (negative plays backwards) and easing curves.
//
// A clip has a duration D > 0. Playback maps wall time t to the clip's *phase* p ∈ [0, 1] (how
// far through one pass), then easing maps p to the eased phase e = ease(p) ∈ [0, 1], and the clip
// time is start + D·e. With c = |rate|·t / D (passes played so far):
// - once:      p = clamp(c, 0, 1): stops at the end (and holds the start for t < 0);
// - loop:      p = c − ⌊c⌋: jumps back to the start after each pass;
// - ping_pong: p goes 0 → 1 → 0 over two passes (a triangle wave, period 2D/|rate|).
// A negative rate plays the same pattern backwards from the end: p = 1 − f(c) with f the forward
// pattern above, so `once` at rate −1 starts at the end at t = 0 and reaches the start at t = D.
// Rate 0 freezes the clip at its start.
//
// Easing (cubic throughout; each maps 0 → 0 and 1 → 1):
// - linear:      e = p;
// - ease_in:     e = p³ (starts at rest, ends at 3× the mean speed);
// - ease_out:    e = 1 − (1 − p)³ (the mirror image);
// - ease_in_out: e = 3p² − 2p³ (smoothstep: at rest at both ends, 1.5× the mean speed mid-way).
// Easing applies to every pass (in ping-pong each leg eases in and out).
//
// playback_offset computes the position in clip time units, o = D·p ∈ [0, D], from |rate|·t (the
// phase is o/D), so that at rate ±1 a wall time within the first pass comes back exactly (o = t,
// where D·(t/D) can be an ulp off): PathAnimation takes its clip time from it when the easing is
// linear, so key times land on their keys.
#pragma once

#include "../error.hpp"
#include "../scalar.hpp"

namespace orient {

enum class PlayMode { once, loop, ping_pong };
enum class Easing { linear, ease_in, ease_out, ease_in_out };

/// A value of a function of time and its derivative with respect to time.
template<Scalar T>
struct ValueRate {
    T value;
    T rate;
};

/// The eased phase ease(p) and its derivative d ease/dp, for p in [0, 1] (file comment).
/// Precondition: p in [0, 1] (outside, the cubic extrapolates).
template<Scalar T>
inline ValueRate<T> ease(Easing easing, const T& p) {
    const T q = T(1) - p;
    switch (easing) {
    case Easing::ease_in:
        return {p * p * p, T(3) * p * p};
    case Easing::ease_out:
        return {T(1) - q * q * q, T(3) * q * q};
    case Easing::ease_in_out:
        return {p * p * (T(3) - T(2) * p), T(6) * p * q};
    case Easing::linear:
    default:
        return {p, T(1)};
    }
}

/// How wall time drives a clip: play mode, rate (clip seconds per wall second; negative plays
/// backwards) and easing. See the file comment.
template<Scalar T>
struct Playback {
    PlayMode mode = PlayMode::once;
    T rate = T(1);
    Easing easing = Easing::linear;
};

namespace detail {
/// The errors of playback_offset, out of line (ORIENT_COLD) so that the checks stay small enough
/// to be inlined into a sampling loop.
template<Scalar T>
[[noreturn]] ORIENT_COLD void throw_played_overflow(const T& t, const T& rate) {
    throw invalid_input(orient::detail::describe("playback: rate ", rate, " × time ", t,
                                                 " overflows the clip time"));
}
template<Scalar T>
[[noreturn]] ORIENT_COLD void throw_time_not_finite(const T& t) {
    throw invalid_input(orient::detail::describe("playback: time t = ", t, " is not finite"));
}
template<Scalar T>
[[noreturn]] ORIENT_COLD void throw_bad_duration(const T& duration) {
    throw invalid_input(
        orient::detail::describe("playback: duration = ", duration, " must be finite and > 0"));
}
template<Scalar T>
[[noreturn]] ORIENT_COLD void throw_rate_not_finite(const T& rate) {
    throw invalid_input(orient::detail::describe("playback: rate = ", rate, " is not finite"));
}

/// The clip time played, c = |rate|·t, refused when it overflows (a huge rate times a huge
/// time): its place in the pass would be NaN.
template<Scalar T>
inline T checked_played(const T& speed, const T& t, const T& rate) {
    const T c = speed * t;
    if (!is_finite(c)) throw_played_overflow(t, rate);
    return c;
}

/// playback_offset's checks (its comment).
template<Scalar T>
inline void check_playback(const Playback<T>& playback, const T& duration, const T& t) {
    if (!is_finite(duration) || !(duration > T(0))) throw_bad_duration(duration);
    if (!is_finite(t)) throw_time_not_finite(t);
    if (!is_finite(playback.rate)) throw_rate_not_finite(playback.rate);
}

/// playback_offset for PlayMode::once, for a duration and rate that passed check_playback and a
/// finite t: c = |rate|·t held at 0 and D outside [0, D] (rate 0 there), played backwards for a
/// negative rate. Throws invalid_input when rate·t overflows. For callers that checked the
/// playback once (PathAnimation, at construction), so that a sample pays for none of it again.
template<Scalar T>
inline ValueRate<T> once_offset(const T& rate, const T& duration, const T& t) {
    using std::abs;
    const T speed = abs(rate);
    const T c = checked_played(speed, t, rate);
    const ValueRate<T> f = c < T(0)       ? ValueRate<T>{T(0), T(0)}
                           : c > duration ? ValueRate<T>{duration, T(0)}
                                          : ValueRate<T>{c, speed};
    if (rate < T(0)) return {duration - f.value, -f.rate};
    return f;
}
} // namespace detail

/// The clip offset o ∈ [0, D] at wall time t (how far into the clip, before easing: D times the
/// phase of the file comment), computed in clip time units from c = |rate|·t (at rate ±1 a time
/// within the first pass comes back exactly), and do/dt (±|rate|; 0 where `once` holds an end;
/// at the turning points of ping-pong and the jumps of loop, the rate of the pass that starts
/// there). Throws invalid_input when D is not finite and > 0, t or the rate is not finite, or
/// rate·t overflows.
template<Scalar T>
inline ValueRate<T> playback_offset(const Playback<T>& playback, const T& duration, const T& t) {
    using std::abs;
    using std::floor;
    detail::check_playback(playback, duration, t);
    if (playback.mode == PlayMode::once) return detail::once_offset(playback.rate, duration, t);
    const T& d = duration;
    const T speed = abs(playback.rate);
    const T c = detail::checked_played(speed, t, playback.rate);
    ValueRate<T> f{T(0), speed};
    switch (playback.mode) {
    case PlayMode::once: // above
        break;
    case PlayMode::loop:
        // Within the first pass ⌊c/D⌋ = 0 and o = c exactly.
        f = {c - d * floor(c / d), speed};
        break;
    case PlayMode::ping_pong: {
        const T m = c - (T(2) * d) * floor(c / (T(2) * d));
        f = m <= d ? ValueRate<T>{m, speed} : ValueRate<T>{T(2) * d - m, -speed};
        break;
    }
    }
    // Rounding can put c − D⌊c/D⌋ a hair outside [0, D].
    if (f.value < T(0)) f.value = T(0);
    if (f.value > d) f.value = d;
    if (playback.rate < T(0)) return {d - f.value, -f.rate};
    return f;
}

/// The phase p = o/D ∈ [0, 1] at wall time t of a clip of duration D played by `playback`
/// (o: playback_offset), and dp/dt. Same errors as playback_offset.
template<Scalar T>
inline ValueRate<T> playback_phase(const Playback<T>& playback, const T& duration, const T& t) {
    const ValueRate<T> o = playback_offset(playback, duration, t);
    return {o.value / duration, o.rate / duration}; // o ≤ D, so p ≤ 1
}

} // namespace orient
