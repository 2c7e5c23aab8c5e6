// bench/speed_path.cpp: sampling throughput of PathAnimation (orient/animation/path_animation.hpp),
// poses per second for a 100-point path, beside glm where glm has the pieces (issue 3). Float and
// double, N = 65,536 samples per iteration, at random clip times in [0, 99] and at the same times
// sorted (successive samples then fall in the same segment). Items are samples, so Google
// Benchmark's items_per_second is poses per second and the table's ns per element is ns per pose.
//   path_pose_keyed/orient           centripetal (α = ½) Catmull-Rom through 100 points, point k
//                                    at clip time k, and a 100-key linear (slerp) RotationTrack
//                                    at the same times: PathAnimation::sample, the whole Pose
//                                    (position, velocity, rotation, angular velocity)
//   path_placement_uniform/orient    uniform Catmull-Rom (α = 0) and the same track, position and
//                                    rotation only (PathAnimation::placement): the work glm's
//                                    loop below does, like for like
//   path_placement_uniform/glm       glm::catmullRom (uniform, phantom end points 2P₀ − P₁ as
//                                    orient's reflect end) for the position and glm::slerp
//                                    between the keys of the segment found by binary search
//   path_pose_follow/orient          the centripetal path with the rotation-minimising frame
//                                    (PathOrientation::follow_path; 64 precomputed frames per
//                                    segment), PathAnimation::sample (its angular velocity is a
//                                    central difference: two more frames per pose)
//   path_placement_follow/orient     the same, PathAnimation::placement (one frame per pose)
//   path_placement_*/orient_batch    batch::sample into an array of Placement
//   (orient/batch/path.hpp:
//                                    one PathCursor per chunk); orient_soa into position and
//                                    rotation columns, orient_soa_mt2 the same on two threads
// Each `_sorted` op is the same on sorted times (orient's through a PathCursor, as a caller
// sampling in time order would). Registered at static initialisation (this
// file is a member of the `speed` target; bench/speed.cpp needs no call).
#include "speed_ops.hpp"

#include <orient/animation/path_animation.hpp>

#include <glm/gtx/spline.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <utility>

namespace orient::bench {
namespace {

constexpr std::size_t path_points = 100;

/// 100 points of a wandering 3D path (a helix with random offsets, fixed seed), in T.
template<class T>
std::vector<Vec3<T>> path_points_of() {
    std::mt19937_64 gen(31337);
    std::uniform_real_distribution<double> jitter(-0.4, 0.4);
    std::vector<Vec3<T>> p;
    for (std::size_t k = 0; k < path_points; ++k) {
        const double a = 0.35 * double(k);
        p.push_back(Vec3<T>{T(3 * std::cos(a) + jitter(gen)), T(0.2 * double(k) + jitter(gen)),
                            T(3 * std::sin(a) + jitter(gen))});
    }
    return p;
}

/// Key times 0 … 99 and 100 hemisphere-aligned rotation keys (the benchmark inputs' first 100).
template<class T>
std::pair<std::vector<T>, std::vector<Quat<T>>> rotation_keys() {
    auto& in = inputs<OrientInputs, T>(path_points);
    std::vector<T> times(path_points);
    std::vector<Quat<T>> keys(in.a.begin(), in.a.begin() + path_points);
    for (std::size_t k = 0; k < path_points; ++k) {
        times[k] = T(static_cast<double>(k));
        if (k > 0 && dot(keys[k - 1], keys[k]) < T(0)) keys[k] = -keys[k];
    }
    return {times, keys};
}

/// The sample times: the inputs' uniform times in [0, 99], as drawn or sorted.
template<class T>
std::vector<T> sample_times(std::size_t n, bool sorted) {
    std::vector<T> t = inputs<OrientInputs, T>(n).times;
    if (sorted) std::sort(t.begin(), t.end());
    return t;
}

template<class T>
PathAnimation<T> keyed_animation(const T& alpha) {
    const auto [times, keys] = rotation_keys<T>();
    CatmullRomOptions<T> options;
    options.alpha = alpha;
    return PathAnimation<T>(
        CatmullRomCurve<T>(path_points_of<T>(), options), PathTiming<T>::key_times(times),
        PathOrientation<T>::keyframed(RotationTrack<T>(times, keys, TrackInterpolation::linear)));
}

template<class T>
PathAnimation<T> follow_animation() {
    return PathAnimation<T>(CatmullRomCurve<T>(path_points_of<T>()),
                            PathTiming<T>::key_times(rotation_keys<T>().first),
                            PathOrientation<T>::follow_path(Vec3<T>::unit_y()));
}

/// anim.sample at each time into out: sorted times through one PathCursor, as a caller sampling
/// in time order does (it spares the interval searches while times stay in an interval; the
/// poses are the same), others without.
template<class T>
void time_poses(benchmark::State& st, const PathAnimation<T>& anim, const std::vector<T>& times,
                bool sorted, std::vector<Pose<T>>& out) {
    if (sorted) {
        PathCursor cursor;
        time_map(st, times.size(), out,
                 [&](std::size_t i) { return anim.sample(times[i], cursor); });
    } else {
        time_map(st, times.size(), out, [&](std::size_t i) { return anim.sample(times[i]); });
    }
}

/// As time_poses, with anim.placement.
template<class T>
void time_placements(benchmark::State& st, const PathAnimation<T>& anim,
                     const std::vector<T>& times, bool sorted, std::vector<Placement<T>>& out) {
    if (sorted) {
        PathCursor cursor;
        time_map(st, times.size(), out,
                 [&](std::size_t i) { return anim.placement(times[i], cursor); });
    } else {
        time_map(st, times.size(), out, [&](std::size_t i) { return anim.placement(times[i]); });
    }
}

template<class T>
struct GlmPositionRotation {
    GlmVec<T> position;
    GlmQuat<T> rotation;
};

/// glm's uniform Catmull-Rom with orient's reflect end condition (phantoms 2P₀ − P₁ and
/// 2P₉₉ − P₉₈) and glm::slerp between the keys of the segment, at time t in [0, 99].
template<class T>
class GlmPath {
public:
    GlmPath() {
        const auto [times, keys] = rotation_keys<T>();
        times_ = times;
        const std::vector<Vec3<T>> p = path_points_of<T>();
        points_.push_back(to_glm(p[0] * T(2) - p[1]));
        for (const Vec3<T>& v : p)
            points_.push_back(to_glm(v));
        points_.push_back(to_glm(p[path_points - 1] * T(2) - p[path_points - 2]));
        for (const Quat<T>& q : keys)
            keys_.push_back(to_glm(q));
    }
    GlmPositionRotation<T> operator()(const T& t) const {
        const std::size_t j = std::min<std::size_t>(
            path_points - 2,
            static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) -
                                     times_.begin()) -
                1);
        const T s = (t - times_[j]) / (times_[j + 1] - times_[j]);
        // points_[j + 1] is P_j (points_[0] is the phantom before P_0).
        return {glm::catmullRom(points_[j], points_[j + 1], points_[j + 2], points_[j + 3], s),
                glm::slerp(keys_[j], keys_[j + 1], s)};
    }

private:
    std::vector<T> times_;
    std::vector<GlmVec<T>> points_;
    std::vector<GlmQuat<T>> keys_;
};

/// Checks, once, that the uniform orient path and glm's loop compute the same poses (so the two
/// time the same curve): aborts the benchmark program with a message if they do not.
template<class T>
void check_like_for_like(const PathAnimation<T>& anim, const GlmPath<T>& glm_path) {
    const T tol = std::is_same_v<T, float> ? T(1e-3) : T(1e-9);
    for (double td : {0.0, 0.37, 12.5, 50.01, 98.99, 99.0}) {
        const T t(td);
        const Placement<T> placement = anim.placement(t);
        const Vec3<T>& p = placement.position;
        const GlmPositionRotation<T> g = glm_path(t);
        const Quat<T> q = placement.rotation, gq = from_glm(g.rotation);
        if (!(norm(p - from_glm(g.position)) <= tol * T(30)) || !(angle_between(q, gq) <= tol)) {
            std::fprintf(stderr, "speed_path: orient's and glm's path differ at t = %g\n", td);
            std::abort();
        }
    }
}

/// batch::sample of anim at the times (random or sorted) into Placements (layout "orient_batch"),
/// or into position and rotation columns ("orient_soa"; two threads: "orient_soa_mt2").
template<class T>
void add_batch_placements(const std::string& op, std::size_t n, double bytes, bool sorted,
                          PathAnimation<T> (*make)()) {
    add<T>(op, "orient_batch", n, bytes, [=](auto& st, std::size_t n) {
        const PathAnimation<T> anim = make();
        const std::vector<T> times = sample_times<T>(n, sorted);
        std::vector<Placement<T>> out(n);
        for ([[maybe_unused]] auto _ : st)
            batch::sample<T>(anim, times, std::span(out)), keep(out);
    });
    for (const bool mt : {false, true})
        add<T>(op, mt ? "orient_soa_mt2" : "orient_soa", n, bytes, [=](auto& st, std::size_t n) {
            const PathAnimation<T> anim = make();
            const std::vector<T> times = sample_times<T>(n, sorted);
            VecColumns<T> positions(n);
            QuatColumns<T> rotations(n);
            for ([[maybe_unused]] auto _ : st)
                batch::sample<T>(anim, times,
                                 batch::Vec3SoA<T>(positions.x, positions.y, positions.z),
                                 rotations.view(), mt ? two_threads : batch::parallel()),
                    keep(rotations.x);
        });
}

template<class T>
PathAnimation<T> uniform_keyed_animation() {
    return keyed_animation<T>(T(0));
}

template<class T>
void path_ops(std::size_t n) {
    const double bytes = sizeof(T) + sizeof(Pose<T>);
    for (const bool sorted : {false, true}) {
        const std::string suffix = sorted ? "_sorted" : "";
        add<T>("path_pose_keyed" + suffix, "orient", n, bytes, [=](auto& st, std::size_t n) {
            const PathAnimation<T> anim = keyed_animation<T>(T(0.5));
            const std::vector<T> times = sample_times<T>(n, sorted);
            std::vector<Pose<T>> out(n);
            time_poses(st, anim, times, sorted, out);
        });
        add<T>("path_placement_uniform" + suffix, "orient", n, bytes, [=](auto& st, std::size_t n) {
            const PathAnimation<T> anim = keyed_animation<T>(T(0));
            check_like_for_like(anim, GlmPath<T>());
            const std::vector<T> times = sample_times<T>(n, sorted);
            std::vector<Placement<T>> out(n);
            time_placements(st, anim, times, sorted, out);
        });
        add<T>("path_placement_uniform" + suffix, "glm", n, bytes, [=](auto& st, std::size_t n) {
            const GlmPath<T> glm_path;
            const std::vector<T> times = sample_times<T>(n, sorted);
            std::vector<GlmPositionRotation<T>> out(n);
            time_map(st, n, out, [&](std::size_t i) { return glm_path(times[i]); });
        });
        add_batch_placements<T>("path_placement_uniform" + suffix, n, bytes, sorted,
                                &uniform_keyed_animation<T>);
        add_batch_placements<T>("path_placement_follow" + suffix, n, bytes, sorted,
                                &follow_animation<T>);
        add<T>("path_pose_follow" + suffix, "orient", n, bytes, [=](auto& st, std::size_t n) {
            const PathAnimation<T> anim = follow_animation<T>();
            const std::vector<T> times = sample_times<T>(n, sorted);
            std::vector<Pose<T>> out(n);
            time_poses(st, anim, times, sorted, out);
        });
        add<T>("path_placement_follow" + suffix, "orient", n, bytes, [=](auto& st, std::size_t n) {
            const PathAnimation<T> anim = follow_animation<T>();
            const std::vector<T> times = sample_times<T>(n, sorted);
            std::vector<Placement<T>> out(n);
            time_placements(st, anim, times, sorted, out);
        });
    }
}

[[maybe_unused]] const bool registered = [] {
    path_ops<float>(65536);
    path_ops<double>(65536);
    return true;
}();

} // namespace
} // namespace orient::bench
