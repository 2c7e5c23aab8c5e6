// orient/animation/path_animation.hpp: PathAnimation, a pose over time: a position moving along a
// Catmull-Rom curve and an orientation from a rotation track or derived from the path.
//
// Sampling. sample(t) gives the whole Pose (position, rotation, velocity, angular velocity);
// placement(t) gives the same position and rotation, bit for bit, without the rates (for
// drawing: a derived orientation then costs one frame, not the three of a central difference).
// Both take an optional PathCursor that spares sorted times the interval searches.
//
// Clock. Wall time t → (Playback: mode, rate, easing; animation/playback.hpp) → clip time τ in
// [τ_start, τ_end], duration D = τ_end − τ_start. Position and a keyframed orientation are both
// functions of τ, so easing, loop, ping-pong and negative rates act on them together. With linear
// easing τ is τ_start plus the playback offset in clip time (playback_offset): at rate 1 the
// wall time t = times[k] − times[0] gives τ = times[k] exactly where that difference is exact
// (always for times[0] = 0), so the body is at point k and the track at key k, bit for bit.
//
// Position (PathTiming):
// - key_times: the curve's point k is reached at clip time times[k] (for a closed curve of N
//   points, N + 1 times: the last is the return to point 0); between them u moves linearly in τ
//   (u = k + (τ − t_k)/(t_{k+1} − t_k), the curve's own parameter), so the speed varies as the
//   curve's parameter speed does.
// - constant_speed: the whole arc length L in clip duration D at constant speed L/D, through
//   CatmullRomCurve::parameter_at_distance (τ_start = 0).
//
// Orientation (PathOrientation). Frames follow orient/frames (R maps the LookFrame's body axes to
// the world; default look_frames::opengl, −Z forward, +Y up, +X right):
// - keyframed(track): track.evaluate(τ).rotation, exactly the track's value;
// - follow_path(initial_up): the rotation-minimising frame along the curve (double reflection,
//   orient/frames/rotation_minimizing.hpp) starting with the body up as close to initial_up as
//   possible; on a closed curve, rotation_minimizing_loop (the seam closes: the twist is spread
//   along arc length);
// - yaw_only(world_up), yaw_pitch(world_up), fixed_up(up): as yaw_frames, yaw_pitch_frames and
//   fixed_up_frames (orient/frames/upright.hpp) with the curve's tangent as forward;
// - look_at(target, up): as look_at_frames, body forward at the target.
// Derived modes are precomputed on `samples_per_segment` samples per curve segment (the
// sequence functions: continuity, held headings at vertical tangents, the RMF). At a time
// between samples the frame is computed exactly from the curve's tangent where the up vector
// defines it (yaw, yaw+pitch (right axis on the precomputed side), fixed up, look-at); otherwise
// (the RMF; vertical tangents; the target on the path) the two neighbouring samples are slerped
// and the result turned by the least rotation that puts its body forward on the exact tangent (or
// line of sight). So the body forward is the unit tangent to rounding at every time, and the RMF
// is within O(h⁴) of the exact frame at the samples (h the sample spacing), O(h²) between.
// Tangent where the curve's velocity is zero (tension 1 at knots, repeated points): the direction
// of the second derivative (the limit of the tangent), else the neighbouring sample's.
// Optional banking (coordinated turn, orient/frames/banking.hpp) rolls a derived frame about its
// forward axis by bank_angle(curvature vector, right axis, speed along the path, g, max angle).
#pragma once

#include "../convert/axis_angle.hpp"
#include "../curve.hpp"
#include "../frames.hpp"
#include "../interpolate.hpp"
#include "../track.hpp"
#include "playback.hpp"

#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace orient {

/// How a PathAnimation's position moves along its curve in clip time (file comment).
template<Scalar T>
class PathTiming {
public:
    enum class Kind { key_times, constant_speed };

    /// Point k of the curve at clip time times[k] (closed curves: one more time, the return to
    /// point 0). Checked by PathAnimation: count, finite, strictly increasing.
    static PathTiming key_times(std::vector<T> times) {
        PathTiming p;
        p.kind_ = Kind::key_times;
        p.times_ = std::move(times);
        return p;
    }
    /// The whole curve at constant speed in `duration` (clip time from 0). Checked by
    /// PathAnimation: finite, > 0.
    static PathTiming constant_speed(const T& duration) {
        PathTiming p;
        p.kind_ = Kind::constant_speed;
        p.duration_ = duration;
        return p;
    }

    Kind kind() const { return kind_; }
    const std::vector<T>& times() const { return times_; }
    const T& duration() const { return duration_; }

private:
    Kind kind_ = Kind::constant_speed;
    std::vector<T> times_;
    T duration_{1};
};

/// How a PathAnimation orients its body (file comment).
template<Scalar T>
class PathOrientation {
public:
    enum class Kind { keyframed, follow_path, yaw_only, yaw_pitch, fixed_up, look_at };

    static PathOrientation keyframed(RotationTrack<T> track) {
        PathOrientation o(Kind::keyframed);
        o.track_.emplace(std::move(track));
        return o;
    }
    static PathOrientation follow_path(const Vec3<T>& initial_up) {
        PathOrientation o(Kind::follow_path);
        o.up_ = initial_up;
        return o;
    }
    static PathOrientation yaw_only(const Vec3<T>& world_up) {
        PathOrientation o(Kind::yaw_only);
        o.up_ = world_up;
        return o;
    }
    static PathOrientation yaw_pitch(const Vec3<T>& world_up) {
        PathOrientation o(Kind::yaw_pitch);
        o.up_ = world_up;
        return o;
    }
    static PathOrientation fixed_up(const Vec3<T>& up) {
        PathOrientation o(Kind::fixed_up);
        o.up_ = up;
        return o;
    }
    static PathOrientation look_at(const Vec3<T>& target, const Vec3<T>& up) {
        PathOrientation o(Kind::look_at);
        o.up_ = up;
        o.target_ = target;
        return o;
    }

    Kind kind() const { return kind_; }
    /// The up vector (initial up for follow_path); unused for keyframed.
    const Vec3<T>& up() const { return up_; }
    const Vec3<T>& target() const { return target_; }
    /// The track of a keyframed orientation (nullptr for the other kinds).
    const RotationTrack<T>* track() const { return track_ ? &*track_ : nullptr; }

private:
    explicit PathOrientation(Kind k) : kind_(k) {}
    Kind kind_;
    Vec3<T> up_{T(0), T(1), T(0)}, target_{};
    std::optional<RotationTrack<T>> track_;
};

/// Banking of a derived orientation: off by default. See orient/frames/banking.hpp.
template<Scalar T>
struct BankingOptions {
    bool enabled = false;
    T gravity = T(9.80665);       ///< length units per time unit² (m/s² by default)
    T max_angle = pi<T>() / T(3); ///< clamp, radians, in [0, π/2]
};

template<Scalar T>
struct PathAnimationOptions {
    Playback<T> playback{};
    BankingOptions<T> banking{};
    LookFrame frame = look_frames::opengl;
    int samples_per_segment = 64; ///< precomputed frames per curve segment (derived modes), ≥ 1
};

/// The animation at one wall time.
template<Scalar T>
struct Pose {
    T time{0};          ///< wall time t
    Vec3<T> position{}; ///< world position on the curve
    Quat<T> rotation{}; ///< body → world, unit
    Vec3<T> velocity{}; ///< dposition/dt, world frame, length per wall time unit
    /// World-frame angular velocity (dq/dt = ½ (ω, 0) ⊗ q), rad per wall time unit: exact for
    /// keyframed orientation (the track's, times dτ/dt); for derived orientations a central
    /// difference of the rotation over ±D·ε^(1/3) of clip time (one-sided at the clip's ends),
    /// relative error about ε^(2/3) where the frame is smooth (it is only C⁰ in ω at curve knots).
    Vec3<T> angular_velocity{};
    T clip_time{0}; ///< τ
    T parameter{0}; ///< the curve parameter u at τ
};

/// Where the body is at one wall time, without the rates: Pose's position, rotation and times
/// (PathAnimation::placement, for callers that draw or transform a body and need no velocity).
template<Scalar T>
struct Placement {
    T time{0};          ///< wall time t
    Vec3<T> position{}; ///< world position on the curve
    Quat<T> rotation{}; ///< body → world, unit
    T clip_time{0};     ///< τ
    T parameter{0};     ///< the curve parameter u at τ
};

/// A sampling cursor for PathAnimation::sample(t, cursor) and placement(t, cursor): the key-time
/// interval and the track interval found for the last time sampled through it (see TrackCursor,
/// track/keys.hpp). The results are exactly those without a cursor; times that stay in one
/// interval (sorted times) skip the binary searches. One cursor per animation and per thread;
/// any cursor value is accepted.
struct PathCursor {
    std::size_t timing_interval = 0;
    TrackCursor track{};
};

/// The homogeneous 4×4 matrix of a pose: rotation in the upper-left 3×3, position in column 3,
/// so `to_mat4(pose).transform_point(body_point)` is the body point in the world.
template<Scalar T>
inline Mat4<T> to_mat4(const Pose<T>& pose) {
    return Mat4<T>::from_linear(to_mat3(pose.rotation), pose.position);
}

/// The homogeneous 4×4 matrix of a placement, as to_mat4(Pose).
template<Scalar T>
inline Mat4<T> to_mat4(const Placement<T>& placement) {
    return Mat4<T>::from_linear(to_mat3(placement.rotation), placement.position);
}

/// A pose over time along a Catmull-Rom curve (file comment).
template<Scalar T>
class PathAnimation {
public:
    /// Throws invalid_input for: key_times of the wrong count (N points open: N; closed: N + 1),
    /// a non-finite or non-increasing key time; a constant-speed duration not finite and > 0; a
    /// curve of zero length with constant speed; an up vector that is zero or not finite; a
    /// non-finite target; samples_per_segment < 1; a non-finite playback rate; banking with a
    /// keyframed orientation, or banking gravity / max_angle out of range (see bank_angle); a
    /// derived orientation on a curve that never moves (no tangent anywhere).
    PathAnimation(CatmullRomCurve<T> curve, PathTiming<T> timing, PathOrientation<T> orientation,
                  const PathAnimationOptions<T>& options = {})
        : curve_(std::move(curve)), timing_(std::move(timing)),
          orientation_(std::move(orientation)), options_(options) {
        validate();
        if (orientation_.kind() != PathOrientation<T>::Kind::keyframed) precompute_frames();
    }

    const CatmullRomCurve<T>& curve() const { return curve_; }
    const PathTiming<T>& timing() const { return timing_; }
    const PathOrientation<T>& orientation() const { return orientation_; }
    const PathAnimationOptions<T>& options() const { return options_; }

    /// Clip time range [τ_start, τ_end] and duration D.
    T clip_start() const { return start_; }
    T clip_end() const { return start_ + duration_; }
    T clip_duration() const { return duration_; }
    /// Wall time of one full play: D/|rate| (once, loop), 2D/|rate| (ping-pong); +∞ at rate 0.
    T period() const {
        using std::abs;
        const T r = abs(options_.playback.rate);
        if (!(r > T(0))) return std::numeric_limits<T>::infinity();
        return (options_.playback.mode == PlayMode::ping_pong ? T(2) : T(1)) * duration_ / r;
    }

    /// Clip time τ at wall time t and dτ/dt. With linear easing τ = τ_start + playback_offset
    /// (so at rate ±1 a wall time t within the first pass gives τ_start + t exactly, and key time
    /// k lands on key k); with another easing τ = τ_start + D·ease(phase). Throws invalid_input
    /// for non-finite t.
    ValueRate<T> clip_time_at(const T& t) const {
        if (options_.playback.easing == Easing::linear) {
            // The duration and the rate were checked at construction: a `once` play (the
            // default) takes its offset without checking them again, inline (sorted placements
            // of a 100-point path: 28.5 → 25.1–25.8 ns, float), the same value as playback_offset.
            ValueRate<T> o;
            if (options_.playback.mode == PlayMode::once) {
                if (!is_finite(t)) detail::throw_time_not_finite(t);
                o = detail::once_offset(options_.playback.rate, duration_, t);
            } else {
                o = playback_offset(options_.playback, duration_, t);
            }
            T tau = start_ + o.value;
            if (tau > clip_end()) tau = clip_end();
            return {tau, o.rate};
        }
        const ValueRate<T> p = playback_phase(options_.playback, duration_, t);
        const ValueRate<T> e = ease(options_.playback.easing, p.value);
        T tau = start_ + duration_ * e.value;
        if (tau > clip_end()) tau = clip_end();
        return {tau, duration_ * e.rate * p.rate};
    }

    /// Curve parameter u at clip time τ (clamped to the clip) and du/dτ.
    ValueRate<T> parameter_at_clip_time(const T& clip_time) const {
        std::size_t hint = no_hint;
        return parameter_at(clip_time, hint);
    }

    /// The pose at wall time t (see Pose). Throws invalid_input for non-finite t.
    Pose<T> sample(const T& t) const {
        PathCursor cursor{no_hint, TrackCursor{no_hint}};
        return sample(t, cursor);
    }

    /// sample(t), exactly, with a cursor (PathCursor) that spares sorted times the interval
    /// searches. Throws invalid_input for non-finite t.
    Pose<T> sample(const T& t, PathCursor& cursor) const {
        const ValueRate<T> tau = clip_time_at(t);
        Pose<T> pose;
        pose.time = t;
        pose.clip_time = tau.value;
        const ValueRate<T> u = parameter_at(tau.value, cursor.timing_interval);
        pose.parameter = u.value;
        if (timing_.kind() == PathTiming<T>::Kind::key_times) {
            // velocity_per_clip_time's key-times case, from the same lookup as the position.
            const auto [position, derivative] = curve_.position_and_derivative(u.value);
            pose.position = position;
            pose.velocity = derivative * u.rate * tau.rate;
        } else {
            pose.position = curve_.position(u.value);
            pose.velocity = velocity_per_clip_time(u) * tau.rate;
        }
        if (const RotationTrack<T>* track = orientation_.track()) {
            // The track's key times are often the timing's: its interval is then the one just
            // found (a hint only: the track checks it).
            if (timing_.kind() == PathTiming<T>::Kind::key_times)
                cursor.track.interval = cursor.timing_interval;
            const TrackSample<T> s = track->evaluate(tau.value, cursor.track);
            pose.rotation = s.rotation;
            pose.angular_velocity = s.angular_velocity * tau.rate;
            return pose;
        }
        using std::cbrt;
        pose.rotation = rotation_at_parameter(u);
        const T h = duration_ * cbrt(epsilon<T>());
        const T a = clamp_clip(tau.value - h), b = clamp_clip(tau.value + h);
        // a and b are near τ: their key-time intervals are looked up from τ's.
        std::size_t hint_a = cursor.timing_interval, hint_b = cursor.timing_interval;
        const Quat<T> qa = rotation_at_parameter(parameter_at(a, hint_a));
        const Quat<T> qb = rotation_at_parameter(parameter_at(b, hint_b));
        Quat<T> d = qb * conjugate(qa);
        if (d.w < T(0)) d = -d;
        const RotationVector<T> rv = to_rotation_vector(d);
        pose.angular_velocity = b > a ? rv.v * (tau.rate / (b - a)) : Vec3<T>{};
        return pose;
    }

    /// The position and rotation at wall time t: exactly sample(t)'s position, rotation, clip
    /// time and parameter, without computing the velocity and angular velocity (for a derived
    /// orientation, a third of sample's work: no central difference). Throws invalid_input for
    /// non-finite t.
    Placement<T> placement(const T& t) const {
        PathCursor cursor{no_hint, TrackCursor{no_hint}};
        return placement(t, cursor);
    }

    /// placement(t), exactly, with a cursor (PathCursor) that spares sorted times the interval
    /// searches. Throws invalid_input for non-finite t.
    Placement<T> placement(const T& t, PathCursor& cursor) const {
        const ValueRate<T> tau = clip_time_at(t);
        Placement<T> p;
        p.time = t;
        p.clip_time = tau.value;
        const ValueRate<T> u = parameter_at(tau.value, cursor.timing_interval);
        p.parameter = u.value;
        p.position = curve_.position(u.value);
        if (const RotationTrack<T>* track = orientation_.track()) {
            // As in sample: the timing's interval is the track's first guess.
            if (timing_.kind() == PathTiming<T>::Kind::key_times)
                cursor.track.interval = cursor.timing_interval;
            p.rotation = track->rotation_at(tau.value, cursor.track);
        } else {
            p.rotation = rotation_at_parameter(u);
        }
        return p;
    }

    /// The orientation at clip time τ (clamped to the clip). Keyframed: the track's rotation.
    /// Banking uses the path's speed per unit of clip time (|dP/dτ|: L/D for constant speed), not
    /// the wall-clock speed, so the frame is a function of τ alone, the same whatever the playback
    /// rate, mode or easing.
    Quat<T> rotation_at_clip_time(const T& clip_time) const {
        const T tau = clamp_clip(clip_time);
        if (const RotationTrack<T>* track = orientation_.track()) return track->rotation_at(tau);
        return rotation_at_parameter(parameter_at_clip_time(tau));
    }

    /// n poses at wall times t_i = i·period()/(n − 1), i = 0..n−1 (one full play; for rate 0 only
    /// t = 0 repeated), quaternion signs made continuous. Throws invalid_input for n < 2.
    std::vector<Pose<T>> sample_uniform(std::size_t n) const {
        if (n < 2)
            throw invalid_input(orient::detail::describe("PathAnimation::sample_uniform: n = ", n,
                                                         " (at least 2 samples: both ends)"));
        const T p = period();
        const T step = is_finite(p) ? p / T(static_cast<unsigned long>(n - 1)) : T(0);
        std::vector<Pose<T>> out(n);
        for (std::size_t i = 0; i < n; ++i) {
            const T t =
                !is_finite(p) ? T(0) : (i + 1 == n ? p : step * T(static_cast<unsigned long>(i)));
            out[i] = sample(t);
            if (i > 0 && dot(out[i].rotation, out[i - 1].rotation) < T(0))
                out[i].rotation = -out[i].rotation;
        }
        return out;
    }

private:
    using OKind = typename PathOrientation<T>::Kind;
    // A hint no interval has (see detail::interval_index with a hint).
    static constexpr std::size_t no_hint = std::numeric_limits<std::size_t>::max();

    // parameter_at_clip_time, the key-time interval looked up from `hint` (set to it).
    ValueRate<T> parameter_at(const T& clip_time, std::size_t& hint) const {
        const T tau = clamp_clip(clip_time);
        if (timing_.kind() == PathTiming<T>::Kind::key_times) {
            const std::vector<T>& times = timing_.times();
            const std::size_t k = detail::interval_index(std::span<const T>(times), tau, hint);
            const T h = times[k + 1] - times[k];
            T frac = (tau - times[k]) / h;
            if (frac > T(1)) frac = T(1);
            return {T(static_cast<unsigned long>(k)) + frac, T(1) / h};
        }
        const T length = curve_.length();
        T s = length * ((tau - start_) / duration_);
        if (s > length) s = length;
        const T u = curve_.parameter_at_distance(s);
        const T speed = stable_norm(curve_.derivative(u));
        const T rate = speed > T(0) ? (length / duration_) / speed : T(0);
        return {u, rate};
    }

    // A derived orientation at curve parameter u (u.rate: du/dτ, for banking's speed).
    Quat<T> rotation_at_parameter(const ValueRate<T>& u) const {
        Quat<T> q = derived_rotation(u.value);
        if (options_.banking.enabled) {
            const Vec3<T> d1 = curve_.derivative(u.value);
            const Vec3<T> kappa = max_abs(d1) > T(0)
                                      ? curvature_vector(d1, curve_.second_derivative(u.value))
                                      : Vec3<T>{};
            const T speed = stable_norm(velocity_per_clip_time(u));
            const Vec3<T> right = rotate(
                q, cross(options_.frame.template forward<T>(), options_.frame.template up<T>()));
            q = banked(q,
                       bank_angle(kappa, right, speed, options_.banking.gravity,
                                  options_.banking.max_angle),
                       options_.frame);
        }
        return q;
    }

    CatmullRomCurve<T> curve_;
    PathTiming<T> timing_;
    PathOrientation<T> orientation_;
    PathAnimationOptions<T> options_;
    T start_{0}, duration_{1};
    T samples_per_unit_{1};
    std::vector<Quat<T>> frames_; // derived modes: frame at u_j = j / samples_per_unit_

    T clamp_clip(const T& tau) const {
        return tau < start_ ? start_ : (tau > clip_end() ? clip_end() : tau);
    }

    Vec3<T> velocity_per_clip_time(const ValueRate<T>& u) const {
        if (timing_.kind() == PathTiming<T>::Kind::constant_speed) {
            const std::optional<Vec3<T>> t = unit_tangent_at(u.value);
            return t ? *t * (curve_.length() / duration_) : Vec3<T>{};
        }
        return curve_.derivative(u.value) * u.rate;
    }

    /// Unit tangent at u; where the velocity is zero, the second derivative's direction (negated
    /// at the end of an open curve: the left-hand limit); std::nullopt when both are zero.
    std::optional<Vec3<T>> unit_tangent_at(const T& u) const {
        const Vec3<T> d1 = curve_.derivative(u);
        if (max_abs(d1) > T(0)) return normalized(d1);
        const Vec3<T> d2 = curve_.second_derivative(u);
        if (!(max_abs(d2) > T(0))) return std::nullopt;
        const bool at_end =
            !curve_.closed() && !(u < T(static_cast<unsigned long>(curve_.segment_count())));
        return at_end ? -normalized(d2) : normalized(d2);
    }

    void validate() {
        const std::size_t n_points = curve_.points().size();
        if (timing_.kind() == PathTiming<T>::Kind::key_times) {
            const std::vector<T>& times = timing_.times();
            const std::size_t want = curve_.closed() ? n_points + 1 : n_points;
            if (times.size() != want)
                throw invalid_input(orient::detail::describe(
                    "PathAnimation: ", times.size(), " key times for a ",
                    curve_.closed() ? "closed" : "open", " curve of ", n_points, " points (need ",
                    want, curve_.closed() ? ": the last is the return to point 0)" : ")"));
            detail::check_key_times("PathAnimation", std::span<const T>(times));
            start_ = times.front();
            duration_ = times.back() - times.front();
            if (!is_finite(duration_))
                throw invalid_input(
                    "PathAnimation: the key times span more than the scalar type holds");
        } else {
            duration_ = timing_.duration();
            start_ = T(0);
            if (!is_finite(duration_) || !(duration_ > T(0)))
                throw invalid_input(
                    orient::detail::describe("PathAnimation: constant-speed duration = ", duration_,
                                             " must be finite and > 0"));
            if (!(curve_.length() > T(0)))
                throw invalid_input("PathAnimation: constant speed along a curve of zero length");
        }
        playback_phase(options_.playback, duration_, T(0)); // validates the rate
        const OKind kind = orientation_.kind();
        if (kind != OKind::keyframed) {
            detail::require_direction(orientation_.up(), "PathAnimation", "up vector");
            detail::require_finite_vector(orientation_.target(), "PathAnimation", "target");
        }
        if (options_.samples_per_segment < 1)
            throw invalid_input(orient::detail::describe(
                "PathAnimation: samples_per_segment = ", options_.samples_per_segment,
                " must be at least 1"));
        if (options_.banking.enabled) {
            if (kind == OKind::keyframed)
                throw invalid_input("PathAnimation: banking applies to derived orientations; a "
                                    "keyframed orientation is the track's rotation as given");
            bank_angle(Vec3<T>{}, Vec3<T>{}, T(0), options_.banking.gravity,
                       options_.banking.max_angle); // validates gravity and max_angle
        }
    }

    void precompute_frames() {
        const std::size_t segments = curve_.segment_count();
        const std::size_t per = static_cast<std::size_t>(options_.samples_per_segment);
        samples_per_unit_ = T(static_cast<unsigned long>(per));
        const std::size_t m = segments * per + (curve_.closed() ? 0 : 1);
        std::vector<Vec3<T>> points(m), tangents(m);
        std::vector<bool> defined(m, false);
        std::optional<std::size_t> first;
        for (std::size_t j = 0; j < m; ++j) {
            const T u = T(static_cast<unsigned long>(j)) / samples_per_unit_;
            points[j] = curve_.position(u);
            if (const std::optional<Vec3<T>> t = unit_tangent_at(u)) {
                tangents[j] = *t;
                defined[j] = true;
                if (!first) first = j;
            } else if (first) {
                tangents[j] = tangents[j - 1];
            }
        }
        const OKind kind = orientation_.kind();
        if (!first && kind != OKind::look_at)
            throw invalid_input("PathAnimation: the curve never moves (all its points are equal), "
                                "so it has no tangent to orient along");
        if (first)
            for (std::size_t j = 0; j < *first; ++j)
                tangents[j] = tangents[*first];
        const LookFrame& frame = options_.frame;
        const Vec3<T>& up = orientation_.up();
        switch (kind) {
        case OKind::follow_path:
            frames_ = curve_.closed()
                          ? rotation_minimizing_loop(PathSamples<T>(points),
                                                     PathSamples<T>(tangents), up, frame)
                                .rotations
                          : rotation_minimizing_frames(PathSamples<T>(points),
                                                       PathSamples<T>(tangents), up, frame);
            break;
        case OKind::yaw_only:
            frames_ = yaw_frames(PathSamples<T>(tangents), up, frame);
            break;
        case OKind::yaw_pitch:
            frames_ = yaw_pitch_frames(PathSamples<T>(tangents), up, frame);
            break;
        case OKind::fixed_up:
            frames_ = fixed_up_frames(PathSamples<T>(tangents), up, frame);
            break;
        case OKind::look_at:
        default:
            frames_ = look_at_frames(PathSamples<T>(points), orientation_.target(), up, frame);
            break;
        }
    }

    /// The precomputed frames slerped at u (wrapped for closed curves, clamped for open).
    Quat<T> interpolated_frame(const T& u) const {
        using std::floor;
        const std::size_t m = frames_.size();
        if (m == 1) return frames_[0];
        T x = u * samples_per_unit_;
        std::size_t j, next;
        if (curve_.closed()) {
            const T total = T(static_cast<unsigned long>(m));
            x = x - total * floor(x / total);
            j = static_cast<std::size_t>(static_cast<unsigned long>(floor(x)));
            if (j >= m) j = m - 1;
            next = (j + 1) % m;
        } else {
            if (x < T(0)) x = T(0);
            j = static_cast<std::size_t>(static_cast<unsigned long>(floor(x)));
            if (j >= m - 1) j = m - 2;
            next = j + 1;
        }
        T f = x - T(static_cast<unsigned long>(j));
        f = f < T(0) ? T(0) : (f > T(1) ? T(1) : f);
        return slerp(frames_[j], frames_[next], f);
    }

    /// q turned by the least rotation putting its body forward along `direction` (unit: a unit
    /// tangent, or a normalised line of sight; q's rotated forward is unit too, so neither is
    /// normalised again).
    Quat<T> with_forward(const Quat<T>& q, const Vec3<T>& direction) const {
        const Vec3<T> f = rotate(q, options_.frame.template forward<T>());
        return normalize(detail::rotation_between_units(f, direction) * q);
    }

    Quat<T> derived_rotation(const T& u) const {
        const LookFrame& frame = options_.frame;
        const Vec3<T>& up = orientation_.up();
        const Quat<T> q = interpolated_frame(u);
        const OKind kind = orientation_.kind();
        if (kind == OKind::look_at) {
            const Vec3<T> sight = orientation_.target() - curve_.position(u);
            if (!(max_abs(sight) > T(0))) return q;
            if (detail::nearly_parallel(sight, up)) return with_forward(q, normalized(sight));
            return look_rotation(sight, up, frame);
        }
        const std::optional<Vec3<T>> tangent = unit_tangent_at(u);
        const Vec3<T> t = tangent ? *tangent : rotate(q, frame.template forward<T>());
        // Only the up-vector modes ask whether the tangent is vertical (follow_path need not pay).
        const auto vertical = [&] { return detail::nearly_parallel(t, up); };
        switch (kind) {
        case OKind::yaw_only: {
            if (vertical()) return q;
            return *yaw_frame(t, up, frame);
        }
        case OKind::yaw_pitch: {
            if (vertical()) return with_forward(q, t);
            const Vec3<T> body_right = cross(frame.template forward<T>(), frame.template up<T>());
            Vec3<T> s = normalized(cross(t, normalized(up)));
            if (dot(s, rotate(q, body_right)) < T(0)) s = -s;
            s = normalized(s - dot(s, t) * t);
            return frame_rotation(t, cross(s, t), frame);
        }
        case OKind::fixed_up:
            if (vertical()) return with_forward(q, t);
            return look_rotation(t, up, frame);
        case OKind::follow_path:
        default:
            return with_forward(q, t);
        }
    }
};

} // namespace orient
