// PathAnimation: constant-speed motion against an independent arc length, play modes, easing,
// keyframed orientation against the track, derived orientations against the frame functions and
// the curve's tangent, matrices against (position, quaternion).
#include "support/orient_test.hpp"

#include <orient/animation.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace orient;

namespace {

using V = Vec3<double>;

CatmullRomCurve<double> wiggly_curve() {
    return CatmullRomCurve<double>(
        std::vector<V>{{0, 0, 0}, {2, 0.5, 0}, {3, 2, 1}, {1, 4, 1.5}, {-1, 3, 0}, {-2, 5, -1}});
}

/// A closed loop around the y axis, climbing and diving (up +y).
CatmullRomCurve<double> closed_loop() {
    std::vector<V> p;
    for (int i = 0; i < 8; ++i) {
        const double a = 2 * pi<double>() * i / 8;
        p.push_back({4 * std::cos(a), 0.8 * std::sin(2 * a), -4 * std::sin(a)});
    }
    CatmullRomOptions<double> o;
    o.closed = true;
    return CatmullRomCurve<double>(p, o);
}

/// Arc length of the curve between u0 and u1 as a polyline of 20000 chords (independent of the
/// curve's quadrature): relative error ≈ κ²h²/24, below 1e-10 here.
double polyline_length(const CatmullRomCurve<double>& c, double u0, double u1) {
    const int n = 20000;
    double s = 0;
    V prev = c.position(u0);
    for (int i = 1; i <= n; ++i) {
        const V p = c.position(u0 + (u1 - u0) * i / n);
        s += norm(p - prev);
        prev = p;
    }
    return s;
}

V forward_of(const Quat<double>& q) {
    return rotate(q, V{0, 0, -1});
}

TEST(PathAnimation, ConstantSpeedMovesAtConstantSpeed) {
    const CatmullRomCurve<double> c = wiggly_curve();
    const double D = 4;
    const PathAnimation<double> anim(c, PathTiming<double>::constant_speed(D),
                                     PathOrientation<double>::follow_path({0, 1, 0}));
    const double L = c.length(), v = L / D;
    for (int i = 0; i <= 400; ++i) {
        const double t = D * i / 400;
        const Pose<double> p = anim.sample(t);
        EXPECT_NEAR(c.distance_at_parameter(p.parameter), L * t / D, 1e-12 * L);
        EXPECT_NEAR(norm(p.velocity), v, 1e-12 * v) << t;
        EXPECT_LE(max_abs(p.position - c.position(p.parameter)), 0.0);
    }
    // Independent check: equal times cover equal polyline lengths.
    for (int i = 0; i < 8; ++i) {
        const double t0 = D * i / 8, t1 = D * (i + 1) / 8;
        const double s = polyline_length(c, anim.sample(t0).parameter, anim.sample(t1).parameter);
        EXPECT_NEAR(s, L / 8, 1e-9 * L / 8) << i;
    }
    // The velocity is the time derivative of the position (central difference).
    const double h = 1e-5;
    for (double t : {0.3, 1.7, 3.1}) {
        const V fd = (anim.sample(t + h).position - anim.sample(t - h).position) / (2 * h);
        EXPECT_LE(max_abs(fd - anim.sample(t).velocity), 1e-7 * v);
    }
}

TEST(PathAnimation, KeyTimesReachEachPointOnTime) {
    const CatmullRomCurve<double> c = wiggly_curve();
    const std::vector<double> times{1, 1.5, 3, 3.2, 5, 6};
    const PathAnimation<double> anim(c, PathTiming<double>::key_times(times),
                                     PathOrientation<double>::yaw_only({0, 1, 0}));
    EXPECT_EQ(anim.clip_start(), 1.0);
    EXPECT_EQ(anim.clip_duration(), 5.0);
    for (std::size_t k = 0; k < times.size(); ++k) {
        const Pose<double> p = anim.sample(times[k] - 1); // wall time 0 is clip time 1
        EXPECT_EQ(p.parameter, static_cast<double>(k));
        EXPECT_LE(max_abs(p.position - c.points()[k]), 1e-15);
    }
    // Between keys u is linear in τ; velocity = dP/du / (t_{k+1} − t_k).
    const Pose<double> mid = anim.sample(1.25 - 1);
    EXPECT_NEAR(mid.parameter, 0.5, 1e-15);
    EXPECT_LE(max_abs(mid.velocity - c.derivative(0.5) / 0.5), 1e-14);
    // A closed curve takes N + 1 times.
    EXPECT_THROW(PathAnimation<double>(closed_loop(), PathTiming<double>::key_times({0, 1, 2}),
                                       PathOrientation<double>::yaw_only({0, 1, 0})),
                 invalid_input);
    EXPECT_THROW(PathAnimation<double>(c, PathTiming<double>::key_times({0, 1, 1, 2, 3, 4}),
                                       PathOrientation<double>::yaw_only({0, 1, 0})),
                 invalid_input);
}

TEST(Playback, OnceLoopPingPongAndReverse) {
    using P = Playback<double>;
    const double D = 2;
    // once: clamps; rate 2 doubles the speed.
    EXPECT_EQ(playback_phase(P{PlayMode::once, 1, Easing::linear}, D, -1.0).value, 0.0);
    EXPECT_EQ(playback_phase(P{PlayMode::once, 1, Easing::linear}, D, 0.5).value, 0.25);
    EXPECT_EQ(playback_phase(P{PlayMode::once, 1, Easing::linear}, D, 3.0).value, 1.0);
    EXPECT_EQ(playback_phase(P{PlayMode::once, 1, Easing::linear}, D, 3.0).rate, 0.0);
    EXPECT_EQ(playback_phase(P{PlayMode::once, 2, Easing::linear}, D, 0.5).value, 0.5);
    // loop: wraps, also for negative times.
    EXPECT_EQ(playback_phase(P{PlayMode::loop, 1, Easing::linear}, D, 4.5).value, 0.25);
    EXPECT_EQ(playback_phase(P{PlayMode::loop, 1, Easing::linear}, D, -0.5).value, 0.75);
    // ping-pong: 0 → 1 → 0 over 2D, rate negative on the way back.
    EXPECT_EQ(playback_phase(P{PlayMode::ping_pong, 1, Easing::linear}, D, 3.0).value, 0.5);
    EXPECT_EQ(playback_phase(P{PlayMode::ping_pong, 1, Easing::linear}, D, 3.0).rate, -0.5);
    EXPECT_EQ(playback_phase(P{PlayMode::ping_pong, 1, Easing::linear}, D, 5.0).value, 0.5);
    EXPECT_EQ(playback_phase(P{PlayMode::ping_pong, 1, Easing::linear}, D, 5.0).rate, 0.5);
    // negative rate: once starts at the end.
    EXPECT_EQ(playback_phase(P{PlayMode::once, -1, Easing::linear}, D, 0.0).value, 1.0);
    EXPECT_EQ(playback_phase(P{PlayMode::once, -1, Easing::linear}, D, 0.5).value, 0.75);
    EXPECT_EQ(playback_phase(P{PlayMode::once, -1, Easing::linear}, D, 0.5).rate, -0.5);
    EXPECT_EQ(playback_phase(P{PlayMode::once, -1, Easing::linear}, D, 9.0).value, 0.0);
    EXPECT_THROW(playback_phase(P{PlayMode::once, 1, Easing::linear}, 0.0, 1.0), invalid_input);
    EXPECT_THROW(playback_phase(P{PlayMode::once, std::nan(""), Easing::linear}, D, 1.0),
                 invalid_input);

    // On an animation: loop repeats with the period, ping-pong mirrors, reverse mirrors once.
    const CatmullRomCurve<double> c = wiggly_curve();
    const auto make = [&](PlayMode mode, double rate) {
        PathAnimationOptions<double> o;
        o.playback = {mode, rate, Easing::linear};
        return PathAnimation<double>(c, PathTiming<double>::constant_speed(D),
                                     PathOrientation<double>::follow_path({0, 1, 0}), o);
    };
    const auto once = make(PlayMode::once, 1), loop = make(PlayMode::loop, 1),
               ping = make(PlayMode::ping_pong, 1), back = make(PlayMode::once, -1);
    EXPECT_EQ(loop.period(), D);
    EXPECT_EQ(ping.period(), 2 * D);
    for (double t : {0.1, 0.7, 1.3, 1.9}) {
        const Pose<double> a = once.sample(t);
        EXPECT_LE(max_abs(loop.sample(t + 3 * D).position - a.position), 1e-12);
        EXPECT_LE(max_abs(ping.sample(2 * D - t).position - a.position), 1e-12);
        EXPECT_LE(max_abs(ping.sample(2 * D - t).velocity + a.velocity), 1e-12);
        EXPECT_LE(max_abs(back.sample(D - t).position - a.position), 1e-12);
        EXPECT_LE(max_abs(back.sample(D - t).velocity + a.velocity), 1e-12);
        EXPECT_LE(static_cast<double>(angle_between(back.sample(D - t).rotation, a.rotation)),
                  1e-12);
    }
    EXPECT_LE(max_abs(once.sample(10 * D).position - c.points().back()), 1e-12);
}

// playback_offset is D times playback_phase (within rounding) in every mode, for both signs of
// the rate, and exact where the phase is not: at rate ±1 within the first pass, o = t (once,
// loop, ping-pong) and o = D − t (backwards).
TEST(Playback, OffsetIsTheClipTimeOfThePhase) {
    using P = Playback<double>;
    const double D = 40; // t/D·D is not t for the odd times below
    for (const PlayMode mode : {PlayMode::once, PlayMode::loop, PlayMode::ping_pong})
        for (const double rate : {1.0, -1.0, 1.7, -0.3, 0.0})
            for (const double t : {-7.3, -0.1, 0.0, 1.5, 4.1, 12.3, 39.9, 40.0, 53.7, 131.1}) {
                const P pb{mode, rate, Easing::linear};
                const ValueRate<double> o = playback_offset(pb, D, t);
                const ValueRate<double> p = playback_phase(pb, D, t);
                EXPECT_NEAR(o.value, D * p.value, 1e-12) << t;
                EXPECT_NEAR(o.rate, D * p.rate, 1e-13) << t;
                EXPECT_GE(o.value, 0.0);
                EXPECT_LE(o.value, D);
            }
    int inexact_phases = 0;
    for (int i = 1; i < 400; ++i) {
        const double t = 0.1 * i; // in (0, D)
        for (const PlayMode mode : {PlayMode::once, PlayMode::loop, PlayMode::ping_pong}) {
            EXPECT_EQ(playback_offset(P{mode, 1, Easing::linear}, D, t).value, t);
            EXPECT_EQ(playback_offset(P{mode, -1, Easing::linear}, D, t).value, D - t);
        }
        inexact_phases += D * playback_phase(P{PlayMode::once, 1, Easing::linear}, D, t).value != t;
    }
    EXPECT_GT(inexact_phases, 0); // what the offset is for
    EXPECT_THROW(playback_offset(P{PlayMode::loop, 1, Easing::linear}, 0.0, 1.0), invalid_input);
    EXPECT_THROW(playback_offset(P{PlayMode::loop, 1, Easing::linear}, D, std::nan("")),
                 invalid_input);
    EXPECT_THROW(playback_offset(P{PlayMode::once, std::nan(""), Easing::linear}, D, 1.0),
                 invalid_input);
    // A huge rate times a huge time overflows: refused, not a NaN clip time (both functions, and
    // so PathAnimation::sample with any easing).
    for (const Easing e : {Easing::linear, Easing::ease_in}) {
        const P huge{PlayMode::loop, 1e300, e};
        EXPECT_THROW(playback_offset(huge, D, 1e10), invalid_input);
        EXPECT_THROW(playback_phase(huge, D, 1e10), invalid_input);
        PathAnimationOptions<double> o;
        o.playback = huge;
        const PathAnimation<double> anim(wiggly_curve(), PathTiming<double>::constant_speed(D),
                                         PathOrientation<double>::yaw_only({0, 1, 0}), o);
        EXPECT_THROW(anim.sample(1e10), invalid_input);
        EXPECT_THROW(anim.placement(-1e10), invalid_input);
        EXPECT_TRUE(is_finite(anim.sample(1e-300).position)); // a large but finite c is fine
    }
}

// Key times land on their keys bit for bit: wall time times[k] − times[0] at rate 1 (linear
// easing, once or loop's first pass) puts the body exactly at point k with the track's key k,
// for uneven times where τ₀ + D·(t/D) can miss by an ulp (it did for k = 1 with times[0] = 0
// here, before playback_offset).
TEST(PathAnimation, KeyTimesLandOnTheKeysExactly) {
    const CatmullRomCurve<double> c = wiggly_curve();
    const std::size_t n = c.points().size();
    const std::vector<Quat<double>> keys{Quat<double>::identity(),
                                         to_quat(AxisAngle<double>{{0, 1, 0}, 0.7}),
                                         to_quat(AxisAngle<double>{{1, 0, 0}, 1.1}),
                                         to_quat(AxisAngle<double>{{0, 0, 1}, -0.4}),
                                         to_quat(AxisAngle<double>{{0.6, 0.8, 0}, 2.0}),
                                         to_quat(AxisAngle<double>{{0, 1, 0}, 3.0})};
    for (const double start : {0.0, 2.5}) {
        std::vector<double> times;
        for (std::size_t k = 0; k < n; ++k)
            times.push_back(start + 0.1 * double(k * k) + 1.3 * double(k));
        for (const PlayMode mode : {PlayMode::once, PlayMode::loop}) {
            PathAnimationOptions<double> o;
            o.playback.mode = mode;
            const RotationTrack<double> track(times, keys, TrackInterpolation::cubic_spline);
            const PathAnimation<double> anim(c, PathTiming<double>::key_times(times),
                                             PathOrientation<double>::keyframed(track), o);
            // (loop: the last key time is the next pass's start, wall time D gives point 0)
            for (std::size_t k = 0; k < (mode == PlayMode::loop ? n - 1 : n); ++k) {
                const double t = times[k] - start;
                if (t + start != times[k]) continue; // the difference itself rounded
                const Pose<double> p = anim.sample(t);
                EXPECT_EQ(p.clip_time, times[k]) << k;
                EXPECT_EQ(p.parameter, static_cast<double>(k)) << k;
                EXPECT_EQ(p.position, c.points()[k]) << k;
                EXPECT_EQ(p.rotation, track.keys()[k]) << k;
                EXPECT_EQ(anim.placement(t).position, c.points()[k]) << k;
            }
        }
    }
}

TEST(Easing, EndpointsAndRates) {
    for (Easing e : {Easing::linear, Easing::ease_in, Easing::ease_out, Easing::ease_in_out}) {
        EXPECT_EQ(ease(e, 0.0).value, 0.0);
        EXPECT_EQ(ease(e, 1.0).value, 1.0);
        for (double p : {0.1, 0.5, 0.8}) { // rate is the derivative
            const double h = 1e-6;
            EXPECT_NEAR(ease(e, p).rate, (ease(e, p + h).value - ease(e, p - h).value) / (2 * h),
                        1e-8);
        }
    }
    EXPECT_EQ(ease(Easing::ease_in, 0.0).rate, 0.0);
    EXPECT_EQ(ease(Easing::ease_in, 1.0).rate, 3.0);
    EXPECT_EQ(ease(Easing::ease_out, 1.0).rate, 0.0);
    EXPECT_EQ(ease(Easing::ease_in_out, 0.0).rate, 0.0);
    EXPECT_EQ(ease(Easing::ease_in_out, 1.0).rate, 0.0);
    EXPECT_EQ(ease(Easing::ease_in_out, 0.5).value, 0.5);
    EXPECT_EQ(ease(Easing::ease_in_out, 0.5).rate, 1.5);
    // An eased animation starts and ends at rest at the curve's ends; mid-way it is at half the
    // length (smoothstep is symmetric) moving at 1.5 L/D.
    const CatmullRomCurve<double> c = wiggly_curve();
    PathAnimationOptions<double> o;
    o.playback.easing = Easing::ease_in_out;
    const PathAnimation<double> anim(c, PathTiming<double>::constant_speed(3.0),
                                     PathOrientation<double>::yaw_pitch({0, 1, 0}), o);
    EXPECT_EQ(norm(anim.sample(0.0).velocity), 0.0);
    EXPECT_EQ(norm(anim.sample(3.0).velocity), 0.0);
    EXPECT_LE(max_abs(anim.sample(0.0).position - c.points().front()), 1e-15);
    EXPECT_LE(max_abs(anim.sample(3.0).position - c.points().back()), 1e-12);
    EXPECT_NEAR(c.distance_at_parameter(anim.sample(1.5).parameter), c.length() / 2,
                1e-12 * c.length());
    EXPECT_NEAR(norm(anim.sample(1.5).velocity), 1.5 * c.length() / 3.0, 1e-12 * c.length());
}

TEST(PathAnimation, KeyframedOrientationIsTheTrack) {
    const CatmullRomCurve<double> c = wiggly_curve();
    const std::vector<double> times{0, 1, 2, 3, 4, 5};
    orient::test::RandomQuats rq(11);
    std::vector<Quat<double>> keys;
    for (int i = 0; i < 6; ++i)
        keys.push_back(rq.next());
    for (TrackInterpolation mode : {TrackInterpolation::linear, TrackInterpolation::squad,
                                    TrackInterpolation::cubic_spline}) {
        const RotationTrack<double> track(times, keys, mode);
        const PathAnimation<double> anim(c, PathTiming<double>::key_times(times),
                                         PathOrientation<double>::keyframed(track));
        for (int i = 0; i <= 50; ++i) {
            const double t = 5.0 * i / 50;
            const Pose<double> p = anim.sample(t);
            EXPECT_NEAR(p.clip_time, t, 4e-16 * 5); // rate 1, linear: clip time = wall time
            const TrackSample<double> s = track.evaluate(p.clip_time);
            EXPECT_EQ(p.rotation, s.rotation) << t; // bit for bit at the same clip time
            EXPECT_SAME_ROTATION(p.rotation, track.rotation_at(t), 16.0); // τ within an ulp of t
            EXPECT_LE(max_abs(p.angular_velocity - s.angular_velocity), 1e-15);
        }
        // Played at rate −2: clip time 5 − 2t, angular velocity reversed and doubled.
        PathAnimationOptions<double> o;
        o.playback.rate = -2;
        const PathAnimation<double> fast(c, PathTiming<double>::key_times(times),
                                         PathOrientation<double>::keyframed(track), o);
        const Pose<double> p = fast.sample(0.7);
        EXPECT_NEAR(p.clip_time, 5 - 1.4, 1e-15);
        EXPECT_SAME_ROTATION(p.rotation, track.rotation_at(p.clip_time), 0.0);
        EXPECT_LE(max_abs(p.angular_velocity + 2.0 * track.evaluate(p.clip_time).angular_velocity),
                  1e-14);
    }
    // Banking a keyframed orientation is refused.
    PathAnimationOptions<double> banked;
    banked.banking.enabled = true;
    EXPECT_THROW(PathAnimation<double>(c, PathTiming<double>::key_times(times),
                                       PathOrientation<double>::keyframed(RotationTrack<double>(
                                           times, keys, TrackInterpolation::linear)),
                                       banked),
                 invalid_input);
}

// Every path-following mode puts the body forward on the unit tangent at every time (1e-12);
// the RMF mode equals rotation_minimizing_frames at the precomputed samples; look-at points at
// the target.
TEST(PathAnimation, DerivedModesFollowTheTangent) {
    const CatmullRomCurve<double> c = wiggly_curve();
    const V up{0, 1, 0};
    for (auto orientation :
         {PathOrientation<double>::follow_path(up), PathOrientation<double>::yaw_pitch(up),
          PathOrientation<double>::fixed_up(up)}) {
        const PathAnimation<double> anim(c, PathTiming<double>::constant_speed(5.0), orientation);
        std::vector<Pose<double>> poses = anim.sample_uniform(501);
        for (const Pose<double>& p : poses) {
            EXPECT_LE(std::abs(norm(p.rotation) - 1), 1e-15);
            const V t = normalized(c.derivative(p.parameter));
            EXPECT_LE(max_abs(forward_of(p.rotation) - t), 1e-12) << p.time;
        }
        for (std::size_t i = 1; i < poses.size(); ++i) // continuous: no flips
            EXPECT_LT(static_cast<double>(angle_between(poses[i].rotation, poses[i - 1].rotation)),
                      0.1);
    }
    // RMF at the samples u_j = j/64 equals the frame function on the same samples.
    const PathAnimation<double> rmf(c, PathTiming<double>::key_times({0, 1, 2, 3, 4, 5}),
                                    PathOrientation<double>::follow_path(up));
    std::vector<V> points, tangents;
    for (int j = 0; j <= 5 * 64; ++j) {
        points.push_back(c.position(j / 64.0));
        tangents.push_back(c.derivative(j / 64.0));
    }
    const std::vector<Quat<double>> frames = rotation_minimizing_frames(points, tangents, up);
    for (int j = 0; j <= 5 * 64; j += 7)
        EXPECT_LE(static_cast<double>(angle_between(rmf.sample(j / 64.0).rotation,
                                                    frames[static_cast<std::size_t>(j)])),
                  1e-13)
            << j;
    // Yaw only: forward is the horizontal tangent, up is +y.
    const PathAnimation<double> yaw(c, PathTiming<double>::constant_speed(5.0),
                                    PathOrientation<double>::yaw_only(up));
    for (const Pose<double>& p : yaw.sample_uniform(101)) {
        V t = c.derivative(p.parameter);
        t.y = 0;
        EXPECT_LE(max_abs(forward_of(p.rotation) - normalized(t)), 1e-12);
        EXPECT_LE(max_abs(rotate(p.rotation, V{0, 1, 0}) - up), 1e-12);
    }
    // Look at a target: forward along the line of sight, as look_at_frame.
    const V target{0, 10, 3};
    const PathAnimation<double> look(c, PathTiming<double>::constant_speed(5.0),
                                     PathOrientation<double>::look_at(target, up));
    for (const Pose<double>& p : look.sample_uniform(101))
        EXPECT_SAME_ROTATION(p.rotation, look_at_frame(p.position, target, up), 8.0);
}

// Look-at straight up: where the path passes under the target the line of sight is along the up
// vector, which cannot define the frame; the body then keeps the precomputed frame of the
// approach (look_at_frames holds the previous right axis) turned by the least rotation onto the
// (non-unit, length 5) sight, so forward still points at the target and the rotation continues
// the approach's. Past that time the up vector defines the frame again: the body up, which
// leaned back towards the start, now leans towards the end, a half turn about the sight (as any
// look-at with a fixed up vector turns passing under its target).
TEST(PathAnimation, LookAtStraightUpFacesTheTarget) {
    const CatmullRomCurve<double> line(std::vector<V>{{-2, 0, 0}, {0, 0, 0}, {2, 0, 0}});
    const V target{0, 5, 0}, up{0, 1, 0};
    const PathAnimation<double> anim(line, PathTiming<double>::key_times({0, 1, 2}),
                                     PathOrientation<double>::look_at(target, up));
    const Placement<double> under = anim.placement(1.0);
    ASSERT_EQ(under.position, (V{0, 0, 0}));
    EXPECT_LE(std::abs(norm(under.rotation) - 1), 2e-16);
    EXPECT_LE(max_abs(forward_of(under.rotation) - V{0, 1, 0}), 4e-16);
    for (const double dt : {-1e-3, 1e-3}) {
        const Placement<double> near = anim.placement(1.0 + dt);
        EXPECT_LE(max_abs(forward_of(near.rotation) - normalized(target - near.position)), 1e-14);
        const double turn = static_cast<double>(angle_between(near.rotation, under.rotation));
        if (dt < 0)
            EXPECT_LT(turn, 1e-3);
        else
            EXPECT_GT(turn, pi<double>() - 1e-3);
    }
}

// A closed loop followed with the RMF: the seam closes, so the orientation at the end of one lap
// equals the start, and the motion is continuous across the seam.
TEST(PathAnimation, ClosedLoopFollowsWithoutASeam) {
    const CatmullRomCurve<double> c = closed_loop();
    PathAnimationOptions<double> o;
    o.playback.mode = PlayMode::loop;
    const PathAnimation<double> anim(c, PathTiming<double>::constant_speed(8.0),
                                     PathOrientation<double>::follow_path({0, 1, 0}), o);
    const Pose<double> start = anim.sample(0.0), lap = anim.sample(8.0 - 1e-9),
                       after = anim.sample(8.0 + 1e-9);
    EXPECT_LE(static_cast<double>(angle_between(start.rotation, lap.rotation)), 1e-8);
    EXPECT_LE(static_cast<double>(angle_between(start.rotation, after.rotation)), 1e-8);
    const auto poses = anim.sample_uniform(801);
    for (std::size_t i = 1; i < poses.size(); ++i)
        EXPECT_LT(static_cast<double>(angle_between(poses[i].rotation, poses[i - 1].rotation)),
                  0.05);
}

// Angular velocity of derived modes: on a yaw-only lap of the closed loop, ω is along +y or −y
// with the heading's rate; it matches a coarser central difference.
TEST(PathAnimation, DerivedAngularVelocity) {
    const CatmullRomCurve<double> c = closed_loop();
    const PathAnimation<double> anim(c, PathTiming<double>::constant_speed(8.0),
                                     PathOrientation<double>::yaw_only({0, 1, 0}));
    for (double t : {0.3, 2.2, 5.9}) {
        const Pose<double> p = anim.sample(t);
        EXPECT_LE(std::abs(p.angular_velocity.x) + std::abs(p.angular_velocity.z), 1e-8);
        const double h = 1e-4;
        Quat<double> d = anim.sample(t + h).rotation * conjugate(anim.sample(t - h).rotation);
        if (d.w < 0) d = -d;
        const V fd = to_rotation_vector(d).v / (2 * h);
        EXPECT_LE(max_abs(fd - p.angular_velocity), 1e-6 * norm(p.angular_velocity)) << t;
        // The heading turns counter-clockwise seen from +y: ω along +y.
        EXPECT_GT(p.angular_velocity.y, 0.0);
    }
}

// Banking on the closed loop: the body rolls into the turn (up leans to the centre), forward
// stays on the tangent, the angle is atan(v²κ·right / g).
TEST(PathAnimation, BankingLeansIntoTheTurn) {
    const CatmullRomCurve<double> c = closed_loop();
    PathAnimationOptions<double> o;
    o.banking.enabled = true;
    o.banking.gravity = 9.81;
    const double D = 4;
    const PathAnimation<double> anim(c, PathTiming<double>::constant_speed(D),
                                     PathOrientation<double>::yaw_only({0, 1, 0}), o);
    const PathAnimation<double> flat(c, PathTiming<double>::constant_speed(D),
                                     PathOrientation<double>::yaw_only({0, 1, 0}));
    for (double t : {0.4, 1.5, 3.3}) {
        const Pose<double> p = anim.sample(t), q = flat.sample(t);
        const V tangent = normalized(c.derivative(p.parameter));
        EXPECT_LE(max_abs(forward_of(p.rotation) - forward_of(q.rotation)), 1e-12);
        const V kappa =
            curvature_vector(c.derivative(p.parameter), c.second_derivative(p.parameter));
        const V right = rotate(q.rotation, V{1, 0, 0});
        const double v = c.length() / D;
        const double expected = std::atan(v * v * dot(kappa, right) / 9.81);
        const V up = rotate(p.rotation, V{0, 1, 0});
        // rolled about the forward axis by `expected`: up = cos·up_flat + sin·right_flat
        const V up_flat = rotate(q.rotation, V{0, 1, 0});
        EXPECT_LE(max_abs(up - (std::cos(expected) * up_flat + std::sin(expected) * right)), 1e-12);
        EXPECT_GT(dot(up, kappa), 0.0); // leans towards the centre of curvature
        (void)tangent;
    }
}

TEST(PathAnimation, MatricesMatchPositionAndQuaternion) {
    const CatmullRomCurve<double> c = wiggly_curve();
    const PathAnimation<double> anim(c, PathTiming<double>::constant_speed(2.0),
                                     PathOrientation<double>::follow_path({0, 1, 0}));
    for (const Pose<double>& p : anim.sample_uniform(21)) {
        const Mat4<double> m = to_mat4(p);
        const Mat3<double> r = to_mat3(p.rotation);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                EXPECT_EQ(m(i, j), r(i, j));
        EXPECT_EQ(m.translation(), p.position);
        EXPECT_EQ(m(3, 0), 0.0);
        EXPECT_EQ(m(3, 3), 1.0);
        const V body{0.5, -1, 2};
        EXPECT_LE(max_abs(m.transform_point(body) - (p.position + rotate(p.rotation, body))),
                  1e-14);
        EXPECT_SAME_ROTATION(to_quat(m), p.rotation, 4.0);
    }
}

// A vertical climb on a Catmull-Rom path: yaw+pitch stays continuous and forward on the tangent.
TEST(PathAnimation, VerticalClimbYawPitch) {
    const CatmullRomCurve<double> c(
        std::vector<V>{{-3, 0, 0}, {0, 0, 0}, {0, 3, 0}, {0, 6, 0}, {-3, 6, 0}});
    const PathAnimation<double> anim(c, PathTiming<double>::constant_speed(5.0),
                                     PathOrientation<double>::yaw_pitch({0, 1, 0}));
    const auto poses = anim.sample_uniform(1001);
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const V d = c.derivative(poses[i].parameter);
        EXPECT_LE(max_abs(forward_of(poses[i].rotation) - normalized(d)), 1e-12);
        if (i > 0) {
            EXPECT_LT(static_cast<double>(angle_between(poses[i].rotation, poses[i - 1].rotation)),
                      0.05)
                << i;
        }
    }
}

// A `once` play takes its clip time by detail::once_offset, without playback_offset's checks of
// the duration and rate (made at construction): the clip's start plus |rate|·t held in [0, D]
// (from the end for a negative rate), worked here by hand, bit for bit, as playback_offset
// gives it, for every rate sign and size and times before, inside, at the ends of and after the
// play (±0 and the smallest subnormals too); and invalid_input for a non-finite time and for a
// rate·time that overflows.
TEST(PathAnimation, OncePlayClipTimeIsTheStartPlusThePlaybackOffset) {
    const CatmullRomCurve<double> c = wiggly_curve();
    const std::size_t n = c.points().size();
    for (const double start : {0.0, 2.5}) {
        std::vector<double> times;
        for (std::size_t k = 0; k < n; ++k)
            times.push_back(start + 0.1 * double(k * k) + 1.3 * double(k));
        const double D = times.back() - times.front();
        for (const double rate : {1.0, 0.5, 2.5, 1.0 / 3.0, -1.0, -3.0, 0.0}) {
            PathAnimationOptions<double> o;
            o.playback = {PlayMode::once, rate, Easing::linear};
            const PathAnimation<double> anim(c, PathTiming<double>::key_times(times),
                                             PathOrientation<double>::follow_path({0, 1, 0}), o);
            const double end = rate == 0.0 ? 1.0 : D / std::abs(rate);
            for (const double t :
                 {-5.0, -1e-300, -0.0, 0.0, 4.9e-324, 1e-300, 0.3, 1.0, 0.5 * end,
                  std::nextafter(end, 0.0), end, std::nextafter(end, 1e9), 2 * end, 1e6}) {
                // By hand: c = |rate|·t held in [0, D], from the end for a negative rate.
                const double held = std::clamp(std::abs(rate) * t, 0.0, D);
                const double tau = std::min(start + (rate < 0 ? D - held : held), start + D);
                EXPECT_EQ(start + playback_offset(o.playback, D, t).value, tau);
                EXPECT_EQ(anim.sample(t).clip_time, tau) << "rate " << rate << ", t " << t;
                EXPECT_EQ(anim.placement(t).clip_time, tau) << "rate " << rate << ", t " << t;
            }
            for (const double t : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
                EXPECT_THROW(anim.sample(t), invalid_input) << t;
                EXPECT_THROW(anim.placement(t), invalid_input) << t;
            }
        }
        PathAnimationOptions<double> huge;
        huge.playback.rate = 1e300;
        const PathAnimation<double> anim(c, PathTiming<double>::key_times(times),
                                         PathOrientation<double>::follow_path({0, 1, 0}), huge);
        EXPECT_THROW(anim.placement(1e10), invalid_input);
        EXPECT_THROW(playback_offset(huge.playback, D, 1e10), invalid_input);
    }
}

TEST(PathAnimation, BadInputThrows) {
    const CatmullRomCurve<double> c = wiggly_curve();
    const auto follow = PathOrientation<double>::follow_path({0, 1, 0});
    EXPECT_THROW(PathAnimation<double>(c, PathTiming<double>::constant_speed(0.0), follow),
                 invalid_input);
    EXPECT_THROW(PathAnimation<double>(c, PathTiming<double>::constant_speed(1.0),
                                       PathOrientation<double>::follow_path({0, 0, 0})),
                 invalid_input);
    PathAnimationOptions<double> o;
    o.samples_per_segment = 0;
    EXPECT_THROW(PathAnimation<double>(c, PathTiming<double>::constant_speed(1.0), follow, o),
                 invalid_input);
    o = {};
    o.banking = {true, -1.0, 0.5};
    EXPECT_THROW(PathAnimation<double>(c, PathTiming<double>::constant_speed(1.0), follow, o),
                 invalid_input);
    const PathAnimation<double> ok(c, PathTiming<double>::constant_speed(1.0), follow);
    EXPECT_THROW(ok.sample(std::nan("")), invalid_input);
    EXPECT_THROW(ok.sample_uniform(1), invalid_input);
}

// Other scalars compile and agree with double.
template<class T>
class AnimationScalars : public ::testing::Test {};
TYPED_TEST_SUITE(AnimationScalars, orient::test::Scalars);
TYPED_TEST(AnimationScalars, FollowPathForwardIsTheTangent) {
    using T = TypeParam;
    const CatmullRomCurve<T> c(std::vector<Vec3<T>>{
        {T(0), T(0), T(0)}, {T(2), T(1), T(0)}, {T(3), T(2), T(1)}, {T(1), T(3), T(2)}});
    PathAnimationOptions<T> o;
    o.samples_per_segment = 8;
    const PathAnimation<T> anim(c, PathTiming<T>::constant_speed(T(2)),
                                PathOrientation<T>::follow_path({T(0), T(1), T(0)}), o);
    for (const Pose<T>& p : anim.sample_uniform(9)) {
        const Vec3<T> t = normalized(c.derivative(p.parameter));
        EXPECT_LE(max_abs(rotate(p.rotation, Vec3<T>{T(0), T(0), T(-1)}) - t),
                  T(64) * epsilon<T>());
    }
}

} // namespace
