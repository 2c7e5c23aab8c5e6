// fuzz/track_fuzz.cpp: interpolation (orient/interpolate.hpp) and rotation tracks
// (orient/track.hpp: RotationTrack, GltfRotationSampler) with arbitrary keys and times.
//
// Properties:
// - slerp, nlerp, squad, rotate_towards of unit keys at any finite parameter: a unit
//   quaternion (or the documented invalid_input: negative extra turns, a NaN max angle, the zero
//   blend of nlerp);
// - RotationTrack / GltfRotationSampler refuse exactly the documented bad input (times NaN,
//   infinite or not increasing, keys zero or not finite, counts that differ) with
//   invalid_input; a track that is built evaluates at any time to a finite unit rotation with
//   finite derivatives, or refuses the time as documented (NaN; infinite with extend); at a key
//   time it returns that key bit for bit.
#include "fuzz_support.hpp"

#include <orient/interpolate.hpp>
#include <orient/track.hpp>

#include <vector>

namespace {

using namespace orient;
using fuzz::any_number;

/// Whether the derivatives must be finite: key intervals and times of moderate size. With
/// intervals near the smallest double or times near the largest the true angular velocity
/// (angle / interval) is not representable; then only the rotation is checked.
bool moderate_derivatives = true;

void check_sample(const TrackSample<double>& s, const char* what) {
    ORIENT_FUZZ_CHECK(fuzz::is_unit_within(s.rotation, 64.0), what);
    if (!moderate_derivatives) return;
    // The derivatives may overflow to ±∞ where their true value does (keys 1e-300 apart), but
    // are never NaN.
    const auto no_nan = [](const Vec3<double>& v) {
        return v.x == v.x && v.y == v.y && v.z == v.z;
    };
    ORIENT_FUZZ_CHECK(no_nan(s.angular_velocity), what);
    ORIENT_FUZZ_CHECK(no_nan(s.angular_acceleration), what);
}

void check_interpolation(FuzzedDataProvider& in) {
    const Quat<double> a = fuzz::unit_quat<double>(in), b = fuzz::unit_quat<double>(in);
    double t = any_number<double>(in);
    // slerp and nlerp document |t| ≤ 1e300 or so (t·Ω' and (1 − t)·a + t·e must not overflow).
    if (!std::isfinite(t) || std::abs(t) > 1e300) t = 0.5;
    const SlerpPath path = static_cast<SlerpPath>(in.ConsumeIntegralInRange<int>(0, 2));
    const int turns = in.ConsumeIntegralInRange<int>(-1, 3);
    const auto dump_ab = [&] {
        fuzz::print_quat("a", a), fuzz::print_quat("b", b), fuzz::print_value("t", t);
        std::fprintf(stderr, "  path %d, extra turns %d\n", static_cast<int>(path), turns);
    };
    const fuzz::Context context_ab(dump_ab);
    try {
        const Quat<double> q = slerp(a, b, t, path, turns);
        ORIENT_FUZZ_CHECK(turns >= 0, "slerp accepted negative extra turns");
        ORIENT_FUZZ_CHECK(fuzz::is_unit_within(q, 8.0), "slerp: not unit");
        if (t == 0) ORIENT_FUZZ_CHECK(q == a, "slerp(t = 0) is not a");
        const Vec3<double> w = slerp_angular_velocity(a, b, path, turns);
        ORIENT_FUZZ_CHECK(is_finite(w), "slerp_angular_velocity not finite");
    } catch (const invalid_input& e) {
        fuzz::check_message(e);
        ORIENT_FUZZ_CHECK(turns < 0, "slerp refused valid input");
    }
    try {
        const Quat<double> q = nlerp(a, b, t, path);
        ORIENT_FUZZ_CHECK(fuzz::is_unit_within(q, 8.0), "nlerp: not unit");
    } catch (const invalid_input& e) {
        fuzz::check_message(e);
        ORIENT_FUZZ_CHECK(path != SlerpPath::shortest || std::abs(t) > 1e15,
                          "nlerp refused the shortest path");
    }
    if (t >= -1 && t <= 2) { // slerp_fast's documented range (it extrapolates to [−1, 2])
        const Quat<double> q = slerp_fast(a, b, t);
        ORIENT_FUZZ_CHECK(is_finite(q) && std::abs(norm(q) - 1) <= 1e-8, "slerp_fast: not unit");
    }
    const Quat<double> c = fuzz::unit_quat<double>(in), d = fuzz::unit_quat<double>(in);
    const auto dump = [&] {
        fuzz::print_quat("a", a), fuzz::print_quat("b", b), fuzz::print_quat("c", c);
        fuzz::print_quat("d", d), fuzz::print_value("t", t);
    };
    const fuzz::Context context(dump);
    const Quat<double> s1 = squad_control_point(c, a, b), s2 = squad_control_point(a, b, d);
    ORIENT_FUZZ_CHECK(fuzz::is_unit_within(s1, 16.0), "squad_control_point: not unit");
    if (std::abs(t) <= 1e150) { // beyond, squad's blend weight 2t(1 − t) overflows (documented)
        const Quat<double> sq = squad(a, dot(a, b) < 0 ? -b : b, s1, s2, t);
        ORIENT_FUZZ_CHECK(fuzz::is_unit_within(sq, 16.0), "squad: not unit");
    }
    const double max_angle = any_number<double>(in);
    try {
        const Quat<double> r = rotate_towards(a, b, max_angle);
        ORIENT_FUZZ_CHECK(max_angle == max_angle, "rotate_towards accepted a NaN angle");
        ORIENT_FUZZ_CHECK(fuzz::is_unit_within(r, 8.0), "rotate_towards: not unit");
    } catch (const invalid_input& e) {
        fuzz::check_message(e);
        ORIENT_FUZZ_CHECK(max_angle != max_angle, "rotate_towards refused a number");
    }
}

/// Key times: any bits, or strictly increasing from a start and positive gaps.
std::vector<double> key_times(FuzzedDataProvider& in, std::size_t n) {
    std::vector<double> times(n);
    const bool raw = in.ConsumeIntegralInRange<int>(0, 3) == 0;
    double t = any_number<double>(in);
    if (!raw && !std::isfinite(t)) t = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (raw) {
            times[i] = any_number<double>(in);
            continue;
        }
        times[i] = t;
        double gap = std::abs(any_number<double>(in));
        if (!(gap > 0) || !std::isfinite(gap)) gap = 1;
        t += gap;
    }
    return times;
}

bool valid_times(const std::vector<double>& times) {
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (!std::isfinite(times[i])) return false;
        if (i > 0 && !(times[i] > times[i - 1])) return false;
    }
    return true;
}

void check_track(FuzzedDataProvider& in) {
    const std::size_t n = in.ConsumeIntegralInRange<std::size_t>(0, 7);
    const std::vector<double> times =
        key_times(in, n + (in.ConsumeIntegralInRange<int>(0, 15) == 0));
    const bool raw_keys = in.ConsumeIntegralInRange<int>(0, 3) == 0;
    std::vector<Quat<double>> keys(n);
    bool keys_ok = true;
    for (Quat<double>& k : keys) {
        k = raw_keys ? Quat<double>::from_xyzw(any_number<double>(in), any_number<double>(in),
                                               any_number<double>(in), any_number<double>(in))
                     : fuzz::nonzero_quat<double>(in);
        keys_ok = keys_ok && is_finite(k) && max_abs(k) > 0;
    }
    const auto mode = static_cast<TrackInterpolation>(in.ConsumeIntegralInRange<int>(0, 3));
    TrackOptions<double> options;
    options.out_of_range = in.ConsumeBool() ? OutOfRange::extend : OutOfRange::clamp;
    options.squad_tangents =
        in.ConsumeBool() ? SquadTangents::shoemake : SquadTangents::time_corrected;
    options.spline.method =
        in.ConsumeBool() ? SplineSolveMethod::fixed_point : SplineSolveMethod::newton;
    options.on_nonconvergence =
        in.ConsumeBool() ? OnNonConvergence::keep : OnNonConvergence::throw_error;
    bool intervals_ok = true; // RotationTrack's documented bounds on key intervals
    for (std::size_t k = 0; k + 1 < times.size(); ++k) {
        const double h = times[k + 1] - times[k];
        intervals_ok = intervals_ok &&
                       h >= std::cbrt(std::numeric_limits<double>::min() /
                                      std::numeric_limits<double>::epsilon()) &&
                       h <= std::cbrt(std::numeric_limits<double>::max()) / 4;
    }
    const bool valid = n > 0 && times.size() == n && valid_times(times) && intervals_ok && keys_ok;
    const auto dump = [&] {
        std::fprintf(stderr, "  mode %d, extend %d, squad_tangents %d, method %d\n",
                     static_cast<int>(mode), options.out_of_range == OutOfRange::extend,
                     static_cast<int>(options.squad_tangents),
                     static_cast<int>(options.spline.method));
        for (std::size_t k = 0; k < times.size(); ++k)
            fuzz::print_value("time", times[k]);
        for (const Quat<double>& k : keys)
            fuzz::print_quat("key", k);
    };
    const fuzz::Context context(dump);

    moderate_derivatives = true;
    for (std::size_t k = 0; k + 1 < times.size(); ++k) {
        const double h = times[k + 1] - times[k];
        moderate_derivatives = moderate_derivatives && h >= 1e-200 && h <= 1e200 &&
                               std::abs(times[k]) <= 1e200 && std::abs(times[k + 1]) <= 1e200;
    }
    std::optional<RotationTrack<double>> track;
    try {
        track.emplace(std::span<const double>(times), std::span<const Quat<double>>(keys), mode,
                      options);
        ORIENT_FUZZ_CHECK(valid, "RotationTrack accepted invalid keys or times");
    } catch (const invalid_input& e) {
        fuzz::check_message(e);
        const bool nonconvergence =
            std::string_view(e.what()).find("converge") != std::string_view::npos;
        ORIENT_FUZZ_CHECK(!valid || (mode == TrackInterpolation::cubic_spline && nonconvergence),
                          "RotationTrack refused valid keys and times");
        return;
    }
    // A spline kept unconverged (OnNonConvergence::keep) may hold diverged rates: documented.
    if (!track->spline_report().converged) return;
    for (std::size_t k = 0; k < n; ++k) {
        const TrackSample<double> s = track->evaluate(times[k]);
        ORIENT_FUZZ_CHECK(s.rotation == track->keys()[k], "evaluate(t_k) is not key k");
        check_sample(s, "RotationTrack at a key time");
    }
    const int m = in.ConsumeIntegralInRange<int>(1, 6);
    for (int j = 0; j < m; ++j) {
        const double t = in.ConsumeBool() && n > 1
                             ? in.ConsumeFloatingPointInRange<double>(times.front(), times.back())
                             : any_number<double>(in);
        const bool refuse =
            t != t || (std::isinf(t) && options.out_of_range == OutOfRange::extend && n > 1 &&
                       mode != TrackInterpolation::step);
        const bool moderate_keys = moderate_derivatives;
        // Extended far beyond the keys, a spline's derivatives grow as t² and overflow.
        if (n > 1) {
            const double span = times.back() - times.front();
            if (!(t >= times.front() - span && t <= times.back() + span))
                moderate_derivatives = false;
        }
        const auto dump_t = [&] { fuzz::print_value("evaluated at t", t); };
        const fuzz::Context context_t(dump_t);
        try {
            const TrackSample<double> s = track->evaluate(t);
            ORIENT_FUZZ_CHECK(!refuse, "RotationTrack::evaluate accepted a bad time");
            check_sample(s, "RotationTrack::evaluate");
            const Quat<double> r = track->rotation_at(t);
            ORIENT_FUZZ_CHECK(r == s.rotation, "rotation_at differs from evaluate");
        } catch (const invalid_input& e) {
            fuzz::check_message(e);
            // Documented: NaN, infinite with extend, or extended so far that the curve overflows.
            const bool overflow =
                options.out_of_range == OutOfRange::extend &&
                (t < times.front() || t > times.back()) &&
                std::string_view(e.what()).find("overflows") != std::string_view::npos;
            ORIENT_FUZZ_CHECK(refuse || overflow, "RotationTrack::evaluate refused a valid time");
        }
        if (n > 1 && std::isfinite(t)) {
            const std::size_t i = track->interval_at(t);
            ORIENT_FUZZ_CHECK(i + 1 < n, "interval_at out of range");
            try {
                const TrackSample<double> s =
                    track->evaluate_on_interval(i, std::clamp(t, times[i], times[i + 1]));
                check_sample(s, "RotationTrack::evaluate_on_interval");
            } catch (const invalid_input& e) {
                std::fprintf(stderr, "%s\n", e.what());
                ORIENT_FUZZ_CHECK(false, "evaluate_on_interval refused a time in its interval");
            }
        }
        moderate_derivatives = moderate_keys;
    }
}

void check_gltf(FuzzedDataProvider& in) {
    const auto mode = static_cast<GltfInterpolation>(in.ConsumeIntegralInRange<int>(0, 2));
    moderate_derivatives = false; // glTF times are checked as RotationTrack's; rotations here
    const std::size_t n = in.ConsumeIntegralInRange<std::size_t>(0, 5);
    const std::vector<double> times = key_times(in, n);
    const std::size_t per_key = mode == GltfInterpolation::cubic_spline ? 12 : 4;
    std::vector<double> output(per_key * n + (in.ConsumeIntegralInRange<int>(0, 15) == 0));
    for (double& v : output)
        v = in.ConsumeIntegralInRange<int>(0, 7) == 0 ? any_number<double>(in)
                                                      : in.ConsumeFloatingPointInRange(-2.0, 2.0);
    std::optional<GltfRotationSampler<double>> sampler;
    try {
        sampler.emplace(std::span<const double>(times), std::span<const double>(output), mode);
    } catch (const invalid_input& e) {
        fuzz::check_message(e);
        return;
    }
    ORIENT_FUZZ_CHECK(valid_times(times) && output.size() == per_key * n && n > 0,
                      "GltfRotationSampler accepted invalid times or output");
    for (double v : output)
        ORIENT_FUZZ_CHECK(std::isfinite(v), "GltfRotationSampler accepted a non-finite value");
    for (int j = 0; j < 4; ++j) {
        const double t = any_number<double>(in);
        try {
            const TrackSample<double> s = sampler->evaluate(t);
            ORIENT_FUZZ_CHECK(t == t, "GltfRotationSampler accepted a NaN time");
            check_sample(s, "GltfRotationSampler::evaluate");
        } catch (const invalid_input& e) {
            fuzz::check_message(e); // NaN t, or a cubic Hermite through zero (documented)
            ORIENT_FUZZ_CHECK(t != t || mode == GltfInterpolation::cubic_spline,
                              "GltfRotationSampler refused a valid time");
        }
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    FuzzedDataProvider in(data, size);
    switch (in.ConsumeIntegralInRange<int>(0, 2)) {
    case 0:
        check_interpolation(in);
        break;
    case 1:
        check_track(in);
        break;
    default:
        check_gltf(in);
        break;
    }
    return 0;
}
