// src/cli/html_viewer.cpp: the page of `orient animate --html`; see html_viewer.hpp.
#include "html_viewer.hpp"

#include "viewer_template.hpp"

#include <orient/convert.hpp>
#include <orient/interpolate.hpp>
#include <orient/track.hpp>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <span>
#include <string>
#include <string_view>

namespace orient::cli {

namespace {

/// The JSON text of a string with '<', '>' and '&' escaped (safe inside a <script> element).
std::string script_safe_json_string(const std::string& s) {
    const std::string json =
        nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    std::string safe;
    safe.reserve(json.size());
    for (const char c : json) {
        if (c == '<')
            safe += "\\u003c";
        else if (c == '>')
            safe += "\\u003e";
        else if (c == '&')
            safe += "\\u0026";
        else
            safe += c;
    }
    return safe;
}

/// Writes JSON values to an OutputBuffer: numbers at the page's precision, lists of them.
class JsonWriter {
public:
    JsonWriter(OutputBuffer& out, int precision) : out_(out), precision_(precision) {}

    void raw(std::string_view s) { out_.text(s); }
    /// `"name":` (name is a plain identifier, no escaping needed).
    void key(std::string_view name) {
        out_.character('"');
        out_.text(name);
        out_.text("\":");
    }
    void number(double x) { out_.number(x, precision_); }
    void numbers(std::span<const double> xs) {
        out_.character('[');
        for (std::size_t i = 0; i < xs.size(); ++i) {
            if (i) out_.character(',');
            number(xs[i]);
        }
        out_.character(']');
    }
    /// A flat list x0 y0 z0 x1 y1 z1 ...
    void vectors(std::span<const Vec3<double>> vs) {
        out_.character('[');
        for (std::size_t i = 0; i < vs.size(); ++i) {
            if (i) out_.character(',');
            number(vs[i].x), out_.character(','), number(vs[i].y), out_.character(',');
            number(vs[i].z);
        }
        out_.character(']');
    }
    /// A flat list x0 y0 z0 w0 x1 ... (quaternions x y z w).
    void quaternions(std::span<const Quat<double>> qs) {
        out_.character('[');
        for (std::size_t i = 0; i < qs.size(); ++i) {
            if (i) out_.character(',');
            number(qs[i].x), out_.character(','), number(qs[i].y), out_.character(',');
            number(qs[i].z), out_.character(','), number(qs[i].w);
        }
        out_.character(']');
    }

private:
    OutputBuffer& out_;
    int precision_;
};

/// `q`, or −q when that is nearer `previous` (signs continuous along a sequence).
Quat<double> near_sign(const Quat<double>& q, const Quat<double>* previous) {
    return previous && dot(q, *previous) < 0 ? -q : q;
}

/// The keys of the comparison: the scene's keyframed track (times and aligned keys), or a default
/// set when the orientation is derived from the path (or has a single key).
struct ComparisonKeys {
    std::vector<double> times;
    std::vector<Quat<double>> keys;
    bool from_scene = false;
};

ComparisonKeys comparison_keys(const Scene& scene) {
    if (const RotationTrack<double>* track = scene.animation.orientation().track();
        track && track->size() >= 2)
        return {{track->times().begin(), track->times().end()},
                {track->keys().begin(), track->keys().end()},
                true};
    // Default: identity; 90° about y; 120° about (1, 1, 1); 180° about y, one second apart: big
    // enough turns that LERP's uneven speed and SQUAD's smooth corners show.
    const double h = std::sqrt(0.5);
    return {{0, 1, 2, 3},
            {Quat<double>::identity(), Quat<double>::from_xyzw(0, h, 0, h),
             Quat<double>::from_xyzw(0.5, 0.5, 0.5, 0.5), Quat<double>::from_xyzw(0, 1, 0, 0)},
            false};
}

void write_comparison(JsonWriter& w, const Scene& scene) {
    const ComparisonKeys k = comparison_keys(scene);
    const RotationTrack<double> slerp_track(k.times, k.keys, TrackInterpolation::linear);
    const RotationTrack<double> squad_track(k.times, k.keys, TrackInterpolation::squad);
    const std::span<const Quat<double>> keys = slerp_track.keys(); // hemisphere-aligned
    constexpr std::size_t per_interval = 48;
    const std::size_t intervals = keys.size() - 1;
    std::vector<double> times, lerp_norm, lerp_speed, slerp_speed, squad_speed;
    std::vector<Quat<double>> lerp_raw, slerp_q, squad_q;
    for (std::size_t i = 0; i < intervals; ++i) {
        const double t0 = k.times[i], t1 = k.times[i + 1], h = t1 - t0;
        const std::size_t last = i + 1 == intervals ? per_interval : per_interval - 1;
        for (std::size_t j = 0; j <= last; ++j) {
            const double u = static_cast<double>(j) / static_cast<double>(per_interval);
            const double t = j == per_interval ? t1 : t0 + u * h;
            times.push_back(t);
            const Quat<double> raw = lerp(keys[i], keys[i + 1], u);
            lerp_raw.push_back(raw);
            lerp_norm.push_back(norm(raw));
            lerp_speed.push_back(
                norm(nlerp_angular_velocity(keys[i], keys[i + 1], u, SlerpPath::as_given)) / h);
            // On interval i from its own formula, so the end of each interval is its left limit.
            const TrackSample<double> s = slerp_track.evaluate_on_interval(i, t);
            const TrackSample<double> q = squad_track.evaluate_on_interval(i, t);
            slerp_q.push_back(near_sign(s.rotation, slerp_q.empty() ? nullptr : &slerp_q.back()));
            squad_q.push_back(near_sign(q.rotation, squad_q.empty() ? nullptr : &squad_q.back()));
            slerp_speed.push_back(norm(s.angular_velocity));
            squad_speed.push_back(norm(q.angular_velocity));
        }
    }
    w.key("comparison");
    w.raw("{");
    w.key("source");
    w.raw(k.from_scene ? "\"scene\"" : "\"default\"");
    w.raw(",");
    w.key("key_times");
    w.numbers(k.times);
    w.raw(",");
    w.key("keys_xyzw");
    w.quaternions(keys);
    w.raw(",\n");
    w.key("time");
    w.numbers(times);
    w.raw(",\n");
    w.key("lerp_xyzw");
    w.quaternions(lerp_raw);
    w.raw(",\n");
    w.key("lerp_norm");
    w.numbers(lerp_norm);
    w.raw(",\n");
    w.key("lerp_speed");
    w.numbers(lerp_speed);
    w.raw(",\n");
    w.key("slerp_xyzw");
    w.quaternions(slerp_q);
    w.raw(",\n");
    w.key("slerp_speed");
    w.numbers(slerp_speed);
    w.raw(",\n");
    w.key("squad_xyzw");
    w.quaternions(squad_q);
    w.raw(",\n");
    w.key("squad_speed");
    w.numbers(squad_speed);
    w.raw("}");
}

/// The lecture's example, intrinsic XYZ in degrees: (0, 0, 0) → (0, 180, 0) and → (180, 0, 180),
/// the same end rotation; their Euler-angle halfway points (0, 90, 0) and (90, 0, 90) differ, the
/// quaternion slerp has one halfway point.
void write_euler_example(JsonWriter& w) {
    const EulerSequence s = seq::XYZ;
    const double half_turn = pi<double>();
    const std::array<double, 3> to = {0, half_turn, 0}, alias = {half_turn, 0, half_turn};
    const Quat<double> end = to_quat(EulerAngles<double>(s, to));
    constexpr std::size_t n = 101;
    std::vector<double> us;
    std::vector<Quat<double>> direct, via_alias, slerped;
    for (std::size_t i = 0; i < n; ++i) {
        const double u = static_cast<double>(i) / static_cast<double>(n - 1);
        us.push_back(u);
        const Quat<double> a = to_quat(EulerAngles<double>(s, u * to[0], u * to[1], u * to[2]));
        const Quat<double> b =
            to_quat(EulerAngles<double>(s, u * alias[0], u * alias[1], u * alias[2]));
        const Quat<double> c = slerp(Quat<double>::identity(), end, u);
        direct.push_back(near_sign(a, direct.empty() ? nullptr : &direct.back()));
        via_alias.push_back(near_sign(b, via_alias.empty() ? nullptr : &via_alias.back()));
        slerped.push_back(near_sign(c, slerped.empty() ? nullptr : &slerped.back()));
    }
    const Quat<double> end_alias = to_quat(EulerAngles<double>(s, alias));
    const std::size_t mid = (n - 1) / 2;
    w.key("euler_example");
    w.raw("{\"sequence\":\"XYZ\",");
    w.key("from_deg");
    w.raw("[0,0,0],");
    w.key("to_deg");
    w.raw("[0,180,0],");
    w.key("alias_deg");
    w.raw("[180,0,180],");
    w.key("end_difference_rad"); // the two end triples as rotations: 0 up to rounding
    w.number(angle_between(end, end_alias));
    w.raw(",");
    w.key("halfway_difference_rad"); // (0, 90, 0) against (90, 0, 90): 180°
    w.number(angle_between(direct[mid], via_alias[mid]));
    w.raw(",\n");
    w.key("u");
    w.numbers(us);
    w.raw(",\n");
    w.key("euler_direct_xyzw");
    w.quaternions(direct);
    w.raw(",\n");
    w.key("euler_alias_xyzw");
    w.quaternions(via_alias);
    w.raw(",\n");
    w.key("slerp_xyzw");
    w.quaternions(slerped);
    w.raw("}");
}

const char* play_mode_name(PlayMode m) {
    switch (m) {
    case PlayMode::loop:
        return "loop";
    case PlayMode::ping_pong:
        return "ping_pong";
    case PlayMode::once:
    default:
        return "once";
    }
}

const char* orientation_mode_name(const PathOrientation<double>& o) {
    using K = PathOrientation<double>::Kind;
    switch (o.kind()) {
    case K::keyframed:
        return "keyframed";
    case K::follow_path:
        return "follow_path";
    case K::yaw_only:
        return "yaw_only";
    case K::yaw_pitch:
        return "yaw_pitch";
    case K::fixed_up:
        return "fixed_up";
    case K::look_at:
    default:
        return "look_at";
    }
}

} // namespace

#ifndef ORIENT_HAVE_VIEWER
// This build has no viewer: the template is not generated.
viewer_template::Parts viewer_template::parts() {
    return {};
}
#endif

bool html_viewer_available() {
#ifdef ORIENT_HAVE_VIEWER
    return true;
#else
    return false;
#endif
}

void write_viewer_data(OutputBuffer& out, const Scene& scene,
                       const std::vector<Pose<double>>& poses, int precision) {
    JsonWriter w(out, precision);
    const PathAnimation<double>& a = scene.animation;
    w.raw("{\"format\":\"orient-viewer 1\",");
    w.key("name");
    w.raw(script_safe_json_string(scene.name));
    w.raw(",");
    w.key("up_axis");
    w.raw(scene.output.up_axis == 'z' ? "\"z\"," : "\"y\",");
    w.key("period");
    w.number(a.period());
    w.raw(",");
    w.key("fps");
    w.number(scene.output.fps);
    w.raw(",");
    w.key("play");
    w.raw("\"");
    w.raw(play_mode_name(a.options().playback.mode));
    w.raw("\",");
    w.key("orientation_mode");
    w.raw("\"");
    w.raw(orientation_mode_name(a.orientation()));
    w.raw("\",\n");

    std::vector<double> times, speeds;
    std::vector<Vec3<double>> positions;
    std::vector<Quat<double>> rotations;
    for (const Pose<double>& p : poses) {
        times.push_back(p.time);
        speeds.push_back(norm(p.angular_velocity));
        positions.push_back(p.position);
        rotations.push_back(p.rotation);
    }
    w.key("samples");
    w.raw("{");
    w.key("time");
    w.numbers(times);
    w.raw(",\n");
    w.key("position");
    w.vectors(positions);
    w.raw(",\n");
    w.key("quaternion_xyzw");
    w.quaternions(rotations);
    w.raw(",\n");
    w.key("angular_speed");
    w.numbers(speeds);
    w.raw("},\n");

    const CatmullRomCurve<double>& curve = a.curve();
    constexpr std::size_t per_segment = 32;
    std::vector<Vec3<double>> dense;
    const std::size_t segments = curve.segment_count();
    for (std::size_t i = 0; i <= segments * per_segment; ++i)
        dense.push_back(curve.position(static_cast<double>(i) / static_cast<double>(per_segment)));
    w.key("path");
    w.raw("{");
    w.key("closed");
    w.raw(curve.closed() ? "true," : "false,");
    w.key("points");
    w.vectors(curve.points());
    w.raw(",\n");
    w.key("curve");
    w.vectors(dense);
    w.raw("},\n");

    write_comparison(w, scene);
    w.raw(",\n");
    write_euler_example(w);
    w.raw("}");
}

void write_html_viewer(OutputBuffer& out, const Scene& scene,
                       const std::vector<Pose<double>>& poses, int precision) {
    const viewer_template::Parts parts = viewer_template::parts();
    out.text(parts.head);
    write_viewer_data(out, scene, poses, precision);
    out.text(parts.tail);
}

} // namespace orient::cli
