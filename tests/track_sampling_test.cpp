// The fast sampling paths of the tracks and the path animation against the straightforward
// computation they replace, bit for bit: detail::SlerpPiece (slerp with its per-interval part
// precomputed) against slerp(a, e, t, as_given); the branch-free interval search, with and
// without a hint, against std::upper_bound; RotationTrack's precomputed intervals against slerp,
// squad and the spline's cubic evaluated per sample; the cursors (TrackCursor, PathCursor)
// against the calls without one; PathAnimation::placement against sample. Random inputs and the
// hard cases: times exactly at keys, before the first and after the last key, repeated times,
// one- and two-key tracks, equal, nearly equal, opposite and nearly opposite keys.
#include "support/track_reference.hpp"

#include <orient/animation.hpp>
#include <orient/track.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

using namespace orient;

namespace {

/// A time a few ulps beside t (below for side −1, above for +1): within rounding of a key.
template<class T>
T beside(const T& t, int side) {
    using std::abs;
    return t + T(side) * (abs(t) + T(1)) * epsilon<T>();
}

template<class T>
class TrackSampling : public ::testing::Test {};
TYPED_TEST_SUITE(TrackSampling, orient::test::Scalars);

/// Blend parameters: the ends, the middle and its neighbours, tiny ones, outside [0, 1], random.
template<class T>
std::vector<T> blend_parameters(std::mt19937_64& gen, int random_count) {
    const T eps = epsilon<T>();
    std::vector<T> u{T(0),       T(1),     T(0.5),  T(0.5) - eps, T(0.5) + eps, eps,
                     T(1) - eps, T(1e-30), T(0.25), T(0.75),      T(-0.3),      T(1.7),
                     T(-2),      T(3.5),   -eps,    T(1) + eps,   T(0.999),     T(0.001)};
    std::uniform_real_distribution<double> frac(0.0, 1.0);
    for (int i = 0; i < random_count; ++i)
        u.push_back(T(frac(gen)));
    return u;
}

/// Pairs of unit keys: random, equal, nearly equal, opposite, nearly opposite, orthogonal
/// (a·e = 0 exactly) and nearly orthogonal, in both signs.
template<class T>
std::vector<std::pair<Quat<T>, Quat<T>>> key_pairs(std::mt19937_64& gen, int random_count) {
    test::RandomQuats quats(gen());
    std::vector<std::pair<Quat<T>, Quat<T>>> out;
    const T eps = epsilon<T>();
    for (int i = 0; i < random_count; ++i) {
        const Quat<T> a = quats.next<T>(), b = quats.next<T>();
        out.push_back({a, b});
        out.push_back({a, a});
        out.push_back({a, -a});
        for (const T& d : {eps, T(16) * eps, T(1e-5), T(1e-3)}) {
            const Quat<T> near = normalize(a + Quat<T>::from_xyzw(d, -d, d / T(2), T(0)));
            out.push_back({a, near});
            out.push_back({a, -near});
        }
        // A key orthogonal to a: the rotation by π relative to it.
        const Quat<T> ortho = a * Quat<T>::from_xyzw(T(0), T(1), T(0), T(0));
        out.push_back({a, ortho});
        out.push_back({a, normalize(ortho + a * T(1e-7))});
        out.push_back({a, normalize(ortho - a * T(1e-7))});
    }
    out.push_back({Quat<T>::identity(), Quat<T>::identity()});
    out.push_back({Quat<T>::identity(), Quat<T>::from_xyzw(T(1), T(0), T(0), T(0))});
    return out;
}

TYPED_TEST(TrackSampling, SlerpPieceIsSlerpBitForBit) {
    using T = TypeParam;
    std::mt19937_64 gen(901);
    const int count = test::sweep_count(std::is_same_v<T, test::quad> ? 6 : 40);
    const std::vector<T> us = blend_parameters<T>(gen, 30);
    for (const auto& [a, e] : key_pairs<T>(gen, count)) {
        const detail::SlerpPiece<T> piece(a, e);
        for (const T& u : us) {
            const Quat<T> want = slerp(a, e, u, SlerpPath::as_given);
            const Quat<T> got = piece.at(u);
            ASSERT_EQ(got, want) << "u = " << u << ", a = " << a << ", e = " << e;
        }
    }
}

/// The index std::upper_bound gives, clamped to [0, n − 2]: the reference for interval_index.
template<class T>
std::size_t upper_bound_interval(const std::vector<T>& times, const T& t) {
    const auto it = std::upper_bound(times.begin(), times.end(), t);
    const std::size_t i =
        it == times.begin() ? 0 : static_cast<std::size_t>(it - times.begin()) - 1;
    return std::min(i, times.size() - 2);
}

TYPED_TEST(TrackSampling, IntervalSearchIsUpperBoundWithAndWithoutAHint) {
    using T = TypeParam;
    std::mt19937_64 gen(902);
    std::uniform_int_distribution<std::size_t> any_hint(0, 200);
    for (std::size_t n = 2; n <= 70; n += (n < 12 ? 1 : 7)) {
        const std::vector<T> times = test::random_uneven_times<T>(gen, n, 0.01, 2.0, -3.0);
        std::vector<T> queries;
        for (const T& t : times) { // at, just below and just above every key
            queries.push_back(t);
            queries.push_back(beside(t, -1));
            queries.push_back(beside(t, 1));
        }
        std::uniform_real_distribution<double> in(-4.0, double(times.back()) + 1.0);
        for (int i = 0; i < 40; ++i)
            queries.push_back(T(in(gen)));
        queries.push_back(-std::numeric_limits<T>::infinity());
        queries.push_back(std::numeric_limits<T>::infinity());
        std::size_t sorted_hint = 0;
        std::vector<T> sorted = queries;
        std::sort(sorted.begin(), sorted.end());
        for (const T& t : sorted) {
            const std::size_t want = upper_bound_interval(times, t);
            ASSERT_EQ(detail::interval_index(std::span<const T>(times), t, sorted_hint), want);
            ASSERT_EQ(sorted_hint, want);
        }
        for (const T& t : queries) {
            const std::size_t want = upper_bound_interval(times, t);
            ASSERT_EQ(detail::interval_index(std::span<const T>(times), t), want) << "t = " << t;
            std::size_t hint = any_hint(gen);
            ASSERT_EQ(detail::interval_index(std::span<const T>(times), t, hint), want);
            ASSERT_EQ(hint, want);
            std::size_t huge = std::numeric_limits<std::size_t>::max();
            ASSERT_EQ(detail::interval_index(std::span<const T>(times), t, huge), want);
        }
    }
}

/// Sample times for a track over `times`: every key, its neighbours, outside, repeated, random.
template<class T>
std::vector<T> track_queries(std::mt19937_64& gen, const std::vector<T>& times, int random_count) {
    std::vector<T> q;
    for (const T& t : times) {
        q.push_back(t);
        q.push_back(t); // repeated
        q.push_back(beside(t, -1));
        q.push_back(beside(t, 1));
    }
    q.push_back(times.front() - T(1));
    q.push_back(times.back() + T(1));
    std::uniform_real_distribution<double> in(double(times.front()), double(times.back()));
    for (int i = 0; i < random_count; ++i)
        q.push_back(T(in(gen)));
    return q;
}

TYPED_TEST(TrackSampling, PrecomputedIntervalsAreThePerSampleFormulas) {
    using T = TypeParam;
    std::mt19937_64 gen(903);
    const int trials = test::sweep_count(std::is_same_v<T, test::quad> ? 2 : 6);
    for (int trial = 0; trial < trials; ++trial)
        for (const std::size_t n : {std::size_t(2), std::size_t(3), std::size_t(9)}) {
            const std::vector<T> t = test::random_uneven_times<T>(gen, n, 0.05, 2.0, -1.0);
            std::vector<Quat<T>> k = test::random_walk_keys<T>(gen, n, 2.5, true);
            if (n == 9) {
                k[3] = k[2];  // a held pose
                k[5] = -k[4]; // the same rotation, opposite sign
                k[7] = normalize(k[6] + Quat<T>::from_xyzw(T(1e-6), T(0), T(0), T(0)));
            }
            const std::vector<T> queries = track_queries<T>(gen, t, 40);
            for (const TrackInterpolation mode :
                 {TrackInterpolation::linear, TrackInterpolation::squad,
                  TrackInterpolation::cubic_spline}) {
                const RotationTrack<T> track(t, k, mode);
                const std::span<const Quat<T>> q = track.keys();
                for (const T& time : queries) {
                    if (!(time > t.front() && time < t.back())) continue;
                    const std::size_t i = upper_bound_interval(t, time);
                    if (time == t[i]) continue; // the key itself (tested elsewhere)
                    const T h = t[i + 1] - t[i];
                    const T u = (time - t[i]) / h;
                    const Quat<T> got = track.rotation_at(time);
                    const TrackSample<T> s = track.evaluate(time);
                    ASSERT_EQ(s.rotation, got);
                    if (mode == TrackInterpolation::linear) {
                        ASSERT_EQ(got, slerp(q[i], q[i + 1], u, SlerpPath::as_given));
                        ASSERT_EQ(s.angular_velocity,
                                  slerp_angular_velocity(q[i], q[i + 1], SlerpPath::as_given) / h);
                    } else if (mode == TrackInterpolation::squad) {
                        const std::span<const Quat<T>> c = track.squad_control_points();
                        ASSERT_EQ(got, squad(q[i], q[i + 1], c[i], c[i + 1], u));
                        const detail::SquadPieceDerivatives<T> d =
                            detail::squad_piece_derivatives(q[i], q[i + 1], c[i], c[i + 1], u);
                        ASSERT_EQ(s.angular_velocity, rotate(d.rotation, d.body_velocity / h));
                    } else {
                        // The spline's cubic evaluated per sample, as before the
                        // coefficients were precomputed: r = ((c3 τ + c2) τ + v0) τ.
                        const std::vector<T> tv(t.begin(), t.end());
                        const std::vector<Quat<T>> kv(q.begin(), q.end());
                        const detail::SplineRates<T> rates =
                            detail::solve_spline_rates(tv, kv, track.options().spline);
                        const Vec3<T>&theta = rates.theta[i], &v0 = rates.start_rate[i],
                              &v1 = rates.end_rate[i];
                        const T tau = time - t[i];
                        const Vec3<T> c2 = (T(3) * theta - T(2) * h * v0 - h * v1) / (h * h);
                        const Vec3<T> c3 = (T(-2) * theta + h * v0 + h * v1) / (h * h * h);
                        const Vec3<T> r = ((c3 * tau + c2) * tau + v0) * tau;
                        ASSERT_EQ(got, q[i] * detail::exp_rotation_vector(r));
                        const Vec3<T> r_d = (T(3) * c3 * tau + T(2) * c2) * tau + v0;
                        ASSERT_EQ(s.angular_velocity,
                                  rotate(got, detail::exp_jacobian_times(r, r_d)));
                    }
                }
            }
        }
}

TYPED_TEST(TrackSampling, CursorGivesTheSameSamplesInAnyOrder) {
    using T = TypeParam;
    std::mt19937_64 gen(904);
    // The Boost type under the sanitizers: 12 keys, not 40 (its spline solve dominates there).
    const std::size_t many = test::sanitized && std::is_same_v<T, test::quad> ? 12 : 40;
    for (const std::size_t n : {std::size_t(1), std::size_t(2), std::size_t(5), many}) {
        const std::vector<T> t = test::random_uneven_times<T>(gen, n, 0.05, 2.0, 1.0);
        const std::vector<Quat<T>> k = test::random_walk_keys<T>(gen, n, 1.5, true);
        const std::vector<T> shuffled = track_queries<T>(
            gen, t, test::sweep_count(std::is_same_v<T, test::quad> ? 30 : 150, 4));
        const std::vector<T> sorted = [&] {
            std::vector<T> v = shuffled;
            std::sort(v.begin(), v.end());
            return v;
        }();
        for (const TrackInterpolation mode :
             {TrackInterpolation::step, TrackInterpolation::linear, TrackInterpolation::squad,
              TrackInterpolation::cubic_spline})
            for (const OutOfRange range : {OutOfRange::clamp, OutOfRange::extend}) {
                TrackOptions<T> options;
                options.out_of_range = range;
                const RotationTrack<T> track(t, k, mode, options); // built once for both orders
                for (const std::vector<T>* queries : {&shuffled, &sorted}) {
                    TrackCursor a, b{1000};
                    for (const T& time : *queries) {
                        const TrackSample<T> want = track.evaluate(time);
                        const TrackSample<T> got = track.evaluate(time, a);
                        ASSERT_EQ(got.rotation, want.rotation) << "t = " << time;
                        ASSERT_EQ(got.angular_velocity, want.angular_velocity);
                        ASSERT_EQ(got.angular_acceleration, want.angular_acceleration);
                        ASSERT_EQ(track.rotation_at(time, b), track.rotation_at(time));
                    }
                }
            }
        // Bad input through a cursor: the same refusal as without one.
        const RotationTrack<T> track(t, k, TrackInterpolation::linear);
        TrackCursor c;
        EXPECT_THROW(track.evaluate(std::numeric_limits<T>::quiet_NaN(), c), invalid_input);
        EXPECT_THROW(track.rotation_at(std::numeric_limits<T>::quiet_NaN(), c), invalid_input);
    }
}

TEST(PathSampling, CursorAndSharedLookupGiveTheSamePoses) {
    std::mt19937_64 gen(905);
    const std::size_t n = 30;
    std::vector<Vec3<double>> points;
    std::uniform_real_distribution<double> coord(-5.0, 5.0);
    for (std::size_t i = 0; i < n; ++i)
        points.push_back({coord(gen), coord(gen), coord(gen)});
    const std::vector<double> times = test::random_uneven_times<double>(gen, n, 0.1, 2.0, 0.5);
    const std::vector<Quat<double>> keys = test::random_walk_keys<double>(gen, n, 1.0, true);
    // Track times the timing's (the shared lookup hits) and different ones (it misses).
    std::vector<double> other_times = test::random_uneven_times<double>(gen, n, 0.1, 2.0, 0.0);
    std::vector<double> queries = track_queries<double>(gen, times, 300);
    for (const bool same_times : {true, false}) {
        const PathAnimation<double> anim(
            CatmullRomCurve<double>(points), PathTiming<double>::key_times(times),
            PathOrientation<double>::keyframed(RotationTrack<double>(
                same_times ? times : other_times, keys, TrackInterpolation::linear)));
        const RotationTrack<double>& track = *anim.orientation().track();
        for (const bool sorted : {false, true}) {
            if (sorted) std::sort(queries.begin(), queries.end());
            PathCursor cursor;
            for (const double t : queries) {
                const Pose<double> want = anim.sample(t), got = anim.sample(t, cursor);
                ASSERT_EQ(got.position, want.position);
                ASSERT_EQ(got.velocity, want.velocity);
                ASSERT_EQ(got.rotation, want.rotation);
                ASSERT_EQ(got.angular_velocity, want.angular_velocity);
                ASSERT_EQ(got.parameter, want.parameter);
                // Against the pieces computed one by one (the straightforward pose).
                const ValueRate<double> tau = anim.clip_time_at(t);
                const ValueRate<double> u = anim.parameter_at_clip_time(tau.value);
                ASSERT_EQ(want.position, anim.curve().position(u.value));
                ASSERT_EQ(want.velocity, anim.curve().derivative(u.value) * u.rate * tau.rate);
                const TrackSample<double> s = track.evaluate(tau.value);
                ASSERT_EQ(want.rotation, s.rotation);
                ASSERT_EQ(want.angular_velocity, s.angular_velocity * tau.rate);
            }
        }
    }
    // A cursor on a derived orientation and on constant-speed timing: the same poses.
    const PathAnimation<double> follow(CatmullRomCurve<double>(points),
                                       PathTiming<double>::constant_speed(7.0),
                                       PathOrientation<double>::follow_path({0, 1, 0}));
    PathCursor cursor;
    for (const double t : {0.0, 0.3, 3.5, 7.0, 9.0, 2.0})
        EXPECT_EQ(follow.sample(t, cursor).rotation, follow.sample(t).rotation);
    EXPECT_THROW(follow.sample(std::numeric_limits<double>::infinity(), cursor), invalid_input);
}

// placement(t) is sample(t) without the rates: the same position, rotation, clip time and
// parameter, bit for bit, for every orientation kind, both timings, open and closed curves,
// banking and a looping, eased, reversed playback; with and without a cursor, in any order.
TEST(PathSampling, PlacementIsThePoseWithoutRates) {
    std::mt19937_64 gen(907);
    const std::size_t n = 12;
    std::vector<Vec3<double>> points;
    std::uniform_real_distribution<double> coord(-5.0, 5.0), wall(-3.0, 30.0);
    for (std::size_t i = 0; i < n; ++i)
        points.push_back({coord(gen), coord(gen), coord(gen)});
    const Vec3<double> up{0, 1, 0};
    std::vector<double> queries{0.0, 1e-300, 7.0, 29.5, -2.0, 40.0};
    for (int i = 0; i < 150; ++i)
        queries.push_back(wall(gen));
    for (const bool closed : {false, true}) {
        CatmullRomOptions<double> curve_options;
        curve_options.closed = closed;
        const CatmullRomCurve<double> curve(points, curve_options);
        const std::size_t n_times = closed ? n + 1 : n;
        const std::vector<double> times =
            test::random_uneven_times<double>(gen, n_times, 0.1, 2.0, 0.5);
        const std::vector<Quat<double>> keys =
            test::random_walk_keys<double>(gen, n_times, 1.0, true);
        const std::vector<PathOrientation<double>> orientations{
            PathOrientation<double>::keyframed(
                RotationTrack<double>(times, keys, TrackInterpolation::cubic_spline)),
            PathOrientation<double>::follow_path(up),
            PathOrientation<double>::yaw_only(up),
            PathOrientation<double>::yaw_pitch(up),
            PathOrientation<double>::fixed_up(up),
            PathOrientation<double>::look_at({0, 9, 1}, up)};
        for (const PathOrientation<double>& orientation : orientations) {
            const bool keyframed = orientation.kind() == PathOrientation<double>::Kind::keyframed;
            for (const bool constant_speed : {false, true}) {
                for (const bool playback : {false, true}) {
                    PathAnimationOptions<double> options;
                    if (playback) {
                        options.playback.mode = PlayMode::loop;
                        options.playback.rate = -1.5;
                        options.playback.easing = Easing::ease_in_out;
                        options.banking.enabled = !keyframed;
                    }
                    const PathAnimation<double> anim(curve,
                                                     constant_speed
                                                         ? PathTiming<double>::constant_speed(9.0)
                                                         : PathTiming<double>::key_times(times),
                                                     orientation, options);
                    std::vector<double> ts = queries;
                    for (const bool sorted : {false, true}) {
                        if (sorted) std::sort(ts.begin(), ts.end());
                        PathCursor cursor;
                        for (const double t : ts) {
                            const Pose<double> want = anim.sample(t);
                            for (const Placement<double>& got :
                                 {anim.placement(t), anim.placement(t, cursor)}) {
                                ASSERT_EQ(got.time, want.time) << t;
                                ASSERT_EQ(got.clip_time, want.clip_time) << t;
                                ASSERT_EQ(got.parameter, want.parameter) << t;
                                ASSERT_EQ(got.position, want.position) << t;
                                ASSERT_EQ(got.rotation, want.rotation) << t;
                            }
                            ASSERT_EQ(to_mat4(anim.placement(t)), to_mat4(want));
                        }
                    }
                    PathCursor cursor;
                    EXPECT_THROW(anim.placement(std::numeric_limits<double>::quiet_NaN()),
                                 invalid_input);
                    EXPECT_THROW(anim.placement(std::numeric_limits<double>::infinity(), cursor),
                                 invalid_input);
                }
            }
        }
    }
}

TEST(CurveSampling, PositionAndDerivativeAreTheSeparateCalls) {
    std::mt19937_64 gen(906);
    std::uniform_real_distribution<double> coord(-5.0, 5.0), param(-1.0, 12.0);
    std::vector<Vec3<double>> points;
    for (int i = 0; i < 11; ++i)
        points.push_back({coord(gen), coord(gen), coord(gen)});
    for (const bool closed : {false, true}) {
        CatmullRomOptions<double> o;
        o.closed = closed;
        const CatmullRomCurve<double> curve(points, o);
        std::vector<double> us{0.0, 1.0, 10.0, 11.0, -0.5, 12.5};
        for (int i = 0; i < 200; ++i)
            us.push_back(param(gen));
        for (const double u : us) {
            const auto [p, d] = curve.position_and_derivative(u);
            EXPECT_EQ(p, curve.position(u));
            EXPECT_EQ(d, curve.derivative(u));
        }
        EXPECT_THROW(curve.position_and_derivative(std::nan("")), invalid_input);
    }
}

} // namespace
