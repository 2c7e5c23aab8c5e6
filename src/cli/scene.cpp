// src/cli/scene.cpp: see scene.hpp; the schema is docs/scene.md.
#include "scene.hpp"

#include "number_io.hpp"
#include "rep.hpp"

#include <orient/error.hpp>

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <initializer_list>
#include <string_view>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

namespace orient::cli {

namespace {

using json = nlohmann::json;

/// A JSON value and its path from the root ("orientation.keys[3].rotation"), for messages.
struct Node {
    const json* value;
    std::string path;

    const json& operator*() const { return *value; }
    const json* operator->() const { return value; }

    [[noreturn]] void fail(const std::string& what) const {
        throw invalid_input((path.empty() ? std::string("scene") : path) + ": " + what);
    }
    /// The field `key` (a null value when absent: the const operator[] of nlohmann-json must
    /// not be used for a missing key).
    Node child(std::string_view key) const {
        static const json absent;
        const auto it = value->is_object() ? value->find(std::string(key)) : value->end();
        return {it == value->end() ? &absent : &*it,
                path.empty() ? std::string(key) : path + "." + std::string(key)};
    }
    Node element(std::size_t i) const {
        return {&(*value)[i], path + "[" + std::to_string(i) + "]"};
    }
};

std::string type_of(const json& j) {
    switch (j.type()) {
    case json::value_t::null:
        return "null";
    case json::value_t::object:
        return "an object";
    case json::value_t::array:
        return "an array";
    case json::value_t::string:
        return "a string";
    case json::value_t::boolean:
        return "a boolean";
    case json::value_t::discarded:
        return "nothing";
    default:
        return "a number";
    }
}

std::string names_of(std::initializer_list<std::string_view> names) {
    std::string s;
    for (const std::string_view n : names) {
        if (!s.empty()) s += ", ";
        s += n;
    }
    return s;
}

/// Checks that `object` is an object whose fields are all in `known` (or "comment", ignored).
void require_object(const Node& object, std::initializer_list<std::string_view> known) {
    if (!object->is_object()) object.fail("expected an object, found " + type_of(*object));
    for (auto it = object->begin(); it != object->end(); ++it) {
        if (it.key() == "comment") continue;
        bool ok = false;
        for (const std::string_view k : known)
            ok = ok || it.key() == k;
        if (!ok)
            object.child(it.key()).fail("unknown field (the fields here: " + names_of(known) +
                                        ", comment)");
    }
}

/// The field `key` of an object, or nothing when it is absent or null (the default applies).
std::optional<Node> field(const Node& object, std::string_view key) {
    const auto it = object->find(std::string(key));
    if (it == object->end() || it->is_null()) return std::nullopt;
    return object.child(key);
}

double number(const Node& n) {
    if (!n->is_number()) n.fail("expected a number, found " + type_of(*n));
    const double x = n->get<double>();
    if (!std::isfinite(x)) n.fail("the number is out of the range of double");
    return x;
}

double positive_number(const Node& n) {
    const double x = number(n);
    if (!(x > 0)) n.fail("expected a number > 0, found " + shortest_text(x));
    return x;
}

double number_in(const Node& n, double lo, double hi) {
    const double x = number(n);
    if (!(x >= lo && x <= hi))
        n.fail("expected a number in [" + shortest_text(lo) + ", " + shortest_text(hi) +
               "], found " + shortest_text(x));
    return x;
}

bool boolean(const Node& n) {
    if (!n->is_boolean()) n.fail("expected true or false, found " + type_of(*n));
    return n->get<bool>();
}

std::string text(const Node& n) {
    if (!n->is_string()) n.fail("expected a string, found " + type_of(*n));
    return n->get<std::string>();
}

/// The index of the string value in `choices`.
std::size_t choice(const Node& n, std::initializer_list<std::string_view> choices) {
    const std::string s = text(n);
    std::size_t i = 0;
    for (const std::string_view c : choices) {
        if (s == c) return i;
        ++i;
    }
    n.fail("unknown value \"" + s + "\" (expected one of: " + names_of(choices) + ")");
}

/// An array of numbers of exactly `count` entries (`what` describes them in the message).
std::vector<double> numbers(const Node& n, std::size_t count, const std::string& what) {
    if (!n->is_array())
        n.fail("expected " + std::to_string(count) + " numbers (" + what + "), found " +
               type_of(*n));
    if (n->size() != count)
        n.fail("expected " + std::to_string(count) + " numbers (" + what + "), found " +
               std::to_string(n->size()));
    std::vector<double> v;
    for (std::size_t i = 0; i < count; ++i)
        v.push_back(number(n.element(i)));
    return v;
}

Vec3<double> vec3(const Node& n) {
    const std::vector<double> v = numbers(n, 3, "x, y, z");
    return {v[0], v[1], v[2]};
}

Vec3<double> direction(const Node& n) {
    const Vec3<double> v = vec3(n);
    if (!(max_abs(v) > 0)) n.fail("the zero vector has no direction");
    return v;
}

/// A non-empty array; returns its size.
std::size_t array_size(const Node& n, std::size_t at_least) {
    if (!n->is_array()) n.fail("expected an array, found " + type_of(*n));
    if (n->size() < at_least)
        n.fail("expected at least " + std::to_string(at_least) + " entries, found " +
               std::to_string(n->size()));
    return n->size();
}

/// Strictly increasing finite times, each named by its path; neighbours far enough apart that
/// rates per unit of time (1 / their difference) are finite.
void check_increasing(const std::vector<double>& times, const std::vector<std::string>& paths) {
    for (std::size_t i = 1; i < times.size(); ++i) {
        if (!(times[i] > times[i - 1]))
            throw invalid_input(paths[i] + ": time " + shortest_text(times[i]) +
                                " is not greater than the time before it, " +
                                shortest_text(times[i - 1]) + " (times must strictly increase)");
        if (!std::isfinite(1 / (times[i] - times[i - 1])))
            throw invalid_input(paths[i] + ": time " + shortest_text(times[i]) +
                                " is too close to the time before it, " +
                                shortest_text(times[i - 1]) +
                                ": 1 / their difference, a rate per unit of time, overflows");
    }
}

EndCondition<double> end_condition(const Node& n) {
    if (n->is_string()) {
        switch (choice(n, {"reflect", "natural"})) {
        case 0:
            return EndCondition<double>::reflect();
        default:
            return EndCondition<double>::natural();
        }
    }
    if (!n->is_object())
        n.fail("expected \"reflect\", \"natural\", {\"clamped\": [x, y, z]} or "
               "{\"phantom\": [x, y, z]}, found " +
               type_of(*n));
    require_object(n, {"clamped", "phantom"});
    const auto clamped = field(n, "clamped"), phantom = field(n, "phantom");
    if (clamped && phantom) n.fail("give either clamped or phantom, not both");
    if (clamped) return EndCondition<double>::clamped(vec3(*clamped));
    if (phantom) return EndCondition<double>::phantom(vec3(*phantom));
    n.fail("expected {\"clamped\": [x, y, z]} or {\"phantom\": [x, y, z]}");
}

/// The curve of "path" and, for timed position keys ("path.keys"), their times.
struct PathPart {
    std::vector<Vec3<double>> points;
    CatmullRomOptions<double> options;
    std::vector<double> key_times; ///< empty unless path.keys
};

PathPart read_path(const std::optional<Node>& node) {
    PathPart p;
    p.points = {{0, 0, 0}, {1, 0, 0}};
    if (!node) return p;
    const Node& n = *node;
    require_object(
        n, {"points", "keys", "closed", "parameterization", "alpha", "tension", "start", "end"});
    if (const auto c = field(n, "closed")) p.options.closed = boolean(*c);
    const auto points = field(n, "points"), keys = field(n, "keys");
    if (points && keys) n.fail("give either points or keys (timed positions), not both");
    if (points) {
        p.points.clear();
        const std::size_t count = array_size(*points, 2);
        for (std::size_t i = 0; i < count; ++i)
            p.points.push_back(vec3(points->element(i)));
    }
    if (keys) {
        p.points.clear();
        const std::size_t count = array_size(*keys, p.options.closed ? 3 : 2);
        std::vector<std::string> paths;
        for (std::size_t i = 0; i < count; ++i) {
            const Node k = keys->element(i);
            require_object(k, {"time", "position"});
            const auto t = field(k, "time"), pos = field(k, "position");
            if (!t) k.fail("a position key needs a \"time\"");
            if (!pos) k.fail("a position key needs a \"position\"");
            p.key_times.push_back(number(*t));
            paths.push_back(t->path);
            p.points.push_back(vec3(*pos));
        }
        check_increasing(p.key_times, paths);
        if (p.options.closed) {
            // The last key is the return to the first point.
            const Node last = keys->element(count - 1).child("position");
            if (!(p.points.back() == p.points.front()))
                last.fail("a closed path's last key returns to its first point: expected the "
                          "position of keys[0]");
            p.points.pop_back();
        }
    }
    const auto alpha = field(n, "alpha"), parameterization = field(n, "parameterization");
    if (alpha && parameterization) n.fail("give either alpha or parameterization, not both");
    if (alpha) p.options.alpha = number_in(*alpha, 0, 1);
    if (parameterization) {
        static constexpr double alphas[] = {0, 0.5, 1};
        p.options.alpha = alphas[choice(*parameterization, {"uniform", "centripetal", "chordal"})];
    }
    if (const auto t = field(n, "tension")) p.options.tension = number_in(*t, 0, 1);
    const auto start = field(n, "start"), end = field(n, "end");
    if (p.options.closed && (start || end))
        (start ? *start : *end).fail("a closed path has no ends (leave start and end out)");
    if (start) p.options.start = end_condition(*start);
    if (end) p.options.end = end_condition(*end);
    return p;
}

Playback<double> read_playback(const std::optional<Node>& node) {
    Playback<double> play;
    if (!node) return play;
    if (const auto m = field(*node, "play"))
        play.mode = static_cast<PlayMode>(choice(*m, {"once", "loop", "ping_pong"}));
    if (const auto r = field(*node, "rate")) {
        play.rate = number(*r);
        if (play.rate == 0)
            r->fail("rate 0 freezes the clip, so there is nothing to sample (a negative rate "
                    "plays backwards)");
    }
    if (const auto e = field(*node, "easing"))
        play.easing =
            static_cast<Easing>(choice(*e, {"linear", "ease_in", "ease_out", "ease_in_out"}));
    return play;
}

/// Timing of the position: key times (timing.times or path.keys) or constant speed (duration or
/// speed). Needs the curve for "speed" (duration = length / speed).
PathTiming<double> read_timing(const std::optional<Node>& node, const PathPart& path,
                               const CatmullRomCurve<double>& curve) {
    if (node) require_object(*node, {"duration", "speed", "times", "play", "rate", "easing"});
    const auto duration = node ? field(*node, "duration") : std::nullopt;
    const auto speed = node ? field(*node, "speed") : std::nullopt;
    const auto times = node ? field(*node, "times") : std::nullopt;
    int given = (duration ? 1 : 0) + (speed ? 1 : 0) + (times ? 1 : 0);
    if (given > 1) node->fail("give one of duration, speed or times");
    if (!path.key_times.empty()) {
        if (given)
            (duration ? *duration
             : speed  ? *speed
                      : *times)
                .fail("the path has timed keys (path.keys), which set the timing already");
        return PathTiming<double>::key_times(path.key_times);
    }
    if (times) {
        const std::size_t want = path.points.size() + (path.options.closed ? 1 : 0);
        const std::size_t count = array_size(*times, 0);
        if (count != want)
            times->fail("expected " + std::to_string(want) + " times (one per path point" +
                        (path.options.closed ? std::string(", and one more for the return to the "
                                                           "first point of the closed path")
                                             : std::string()) +
                        "), found " + std::to_string(count));
        std::vector<double> t;
        std::vector<std::string> paths;
        for (std::size_t i = 0; i < count; ++i) {
            t.push_back(number(times->element(i)));
            paths.push_back(times->element(i).path);
        }
        check_increasing(t, paths);
        return PathTiming<double>::key_times(std::move(t));
    }
    if (speed) {
        const double v = positive_number(*speed);
        const double d = curve.length() / v;
        if (!(d > 0) || !std::isfinite(d))
            speed->fail("the path's length " + shortest_text(curve.length()) + " at speed " +
                        shortest_text(v) + " gives no usable duration (a path of length 0?)");
        return PathTiming<double>::constant_speed(d);
    }
    const double d = duration ? positive_number(*duration) : 1.0;
    // Constant speed: the speed, length / duration, must be finite.
    if (!std::isfinite(curve.length()))
        throw invalid_input("path: the curve's length " + shortest_text(curve.length()) +
                            " is not finite (its points are too far apart for constant speed; "
                            "timing.times gives a timing that needs no length)");
    if (duration && !(std::isfinite(curve.length() / d) && std::isfinite(1 / d)))
        duration->fail("the duration " + shortest_text(d) +
                       " is too short: the speed along the path (length / duration) overflows");
    return PathTiming<double>::constant_speed(d);
}

LookFrame read_frame(const Node& n) {
    switch (choice(n, {"opengl", "unity", "x_forward_z_up"})) {
    case 0:
        return look_frames::opengl;
    case 1:
        return look_frames::unity;
    default:
        return look_frames::x_forward_z_up;
    }
}

/// The orientation, given the clip range [start, end] (for keys without times).
struct OrientationPart {
    std::optional<PathOrientation<double>> orientation;
    BankingOptions<double> banking;
    LookFrame frame = look_frames::opengl;
    int samples_per_segment = 64;
    Vec3<double> up{0, 1, 0};
};

RotationTrack<double> read_keys(const Node& node, const Node& keys, double clip_start,
                                double clip_end) {
    Rep rep;
    if (const auto r = field(node, "rep")) {
        try {
            rep = parse_rep(text(*r));
        } catch (const invalid_input& e) {
            r->fail(e.what());
        }
    }
    RepOptions options;
    if (const auto d = field(node, "degrees")) options.degrees = boolean(*d);
    if (const auto z = field(node, "normalize")) options.normalize = boolean(*z);
    if (const auto o = field(node, "orthonormalize")) options.orthonormalize = boolean(*o);
    TrackInterpolation mode = TrackInterpolation::squad;
    if (const auto m = field(node, "interpolation")) {
        static constexpr TrackInterpolation modes[] = {
            TrackInterpolation::step, TrackInterpolation::linear, TrackInterpolation::squad,
            TrackInterpolation::cubic_spline};
        mode = modes[choice(*m, {"step", "linear", "squad", "spline"})];
    }
    const std::size_t count = array_size(keys, 1);
    std::vector<double> times;
    std::vector<std::string> time_paths;
    std::vector<Quat<double>> rotations;
    std::size_t timed = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const Node k = keys.element(i);
        require_object(k, {"time", "rotation"});
        const auto t = field(k, "time"), r = field(k, "rotation");
        if (!r) k.fail("a key needs a \"rotation\"");
        if (t) {
            ++timed;
            times.push_back(number(*t));
            time_paths.push_back(t->path);
        }
        const std::vector<double> v = numbers(*r, rep.count(), rep.name() + ": " + rep.layout());
        try {
            rotations.push_back(read_rotation(rep, v.data(), options));
        } catch (const invalid_input& e) {
            r->fail(e.what());
        }
    }
    if (timed != 0 && timed != count)
        keys.fail("give every key a time, or none (then they are spread evenly over the clip)");
    if (timed == 0) {
        for (std::size_t i = 0; i < count; ++i)
            times.push_back(count == 1 ? clip_start
                                       : clip_start + (clip_end - clip_start) *
                                                          (static_cast<double>(i) /
                                                           static_cast<double>(count - 1)));
        times.back() = count == 1 ? clip_start : clip_end;
    } else {
        check_increasing(times, time_paths);
    }
    try {
        return RotationTrack<double>(times, rotations, mode);
    } catch (const invalid_input& e) {
        keys.fail(e.what());
    }
}

OrientationPart read_orientation(const std::optional<Node>& node, double clip_start,
                                 double clip_end) {
    OrientationPart o;
    if (!node) {
        o.orientation = PathOrientation<double>::follow_path(o.up);
        return o;
    }
    const Node& n = *node;
    require_object(n, {"mode", "keys", "rep", "degrees", "normalize", "orthonormalize",
                       "interpolation", "up", "target", "frame", "banking", "samples_per_segment"});
    const auto keys = field(n, "keys");
    enum { keyframed, follow_path, yaw_only, yaw_pitch, fixed_up, look_at };
    std::size_t mode = keys ? keyframed : follow_path;
    const auto m = field(n, "mode");
    if (m)
        mode = choice(*m,
                      {"keyframed", "follow_path", "yaw_only", "yaw_pitch", "fixed_up", "look_at"});
    if (mode == keyframed && !keys) (m ? *m : n).fail("a keyframed orientation needs \"keys\"");
    if (mode != keyframed && keys)
        keys->fail("keys are for the keyframed mode (mode is \"" + text(*m) + "\")");
    if (const auto up = field(n, "up")) o.up = direction(*up);
    Vec3<double> target{0, 0, 0};
    if (const auto t = field(n, "target")) {
        if (mode != look_at) t->fail("a target is for the look_at mode");
        target = vec3(*t);
    }
    if (const auto f = field(n, "frame")) o.frame = read_frame(*f);
    if (const auto s = field(n, "samples_per_segment")) {
        const double v = number_in(*s, 1, 100000);
        if (v != std::floor(v)) s->fail("expected a whole number, found " + shortest_text(v));
        o.samples_per_segment = static_cast<int>(v);
    }
    if (const auto b = field(n, "banking")) {
        require_object(*b, {"enabled", "gravity", "max_angle"});
        if (const auto e = field(*b, "enabled")) o.banking.enabled = boolean(*e);
        if (const auto g = field(*b, "gravity")) o.banking.gravity = positive_number(*g);
        if (const auto a = field(*b, "max_angle"))
            o.banking.max_angle = number_in(*a, 0, pi<double>() / 2);
        if (o.banking.enabled && mode == keyframed)
            b->child("enabled").fail("banking is for derived orientations, not keyframed");
    }
    switch (mode) {
    case keyframed:
        o.orientation =
            PathOrientation<double>::keyframed(read_keys(n, *keys, clip_start, clip_end));
        break;
    case follow_path:
        o.orientation = PathOrientation<double>::follow_path(o.up);
        break;
    case yaw_only:
        o.orientation = PathOrientation<double>::yaw_only(o.up);
        break;
    case yaw_pitch:
        o.orientation = PathOrientation<double>::yaw_pitch(o.up);
        break;
    case fixed_up:
        o.orientation = PathOrientation<double>::fixed_up(o.up);
        break;
    default:
        o.orientation = PathOrientation<double>::look_at(target, o.up);
        break;
    }
    if (mode != keyframed) {
        // Key options only make sense with keys.
        for (const char* k : {"rep", "degrees", "normalize", "orthonormalize", "interpolation"})
            if (const auto f = field(n, k)) f->fail("is for keyframed orientations (with keys)");
    }
    return o;
}

SceneOutput read_output(const std::optional<Node>& node, const Vec3<double>& up) {
    SceneOutput out;
    using std::abs;
    out.up_axis = abs(up.z) > abs(up.y) && abs(up.z) >= abs(up.x) ? 'z' : 'y';
    if (!node) return out;
    require_object(*node, {"fps", "euler", "degrees", "continuous_euler", "up_axis"});
    if (const auto f = field(*node, "fps")) out.fps = number_in(*f, 1e-6, 1e6);
    if (const auto e = field(*node, "euler")) {
        const std::string s = text(*e);
        const auto sequence = EulerSequence::try_parse(s);
        if (!sequence || sequence->size() != 3)
            e->fail("unknown Euler sequence \"" + s +
                    "\": expected three of the letters X, Y, Z, all uppercase (intrinsic) or all "
                    "lowercase (extrinsic), no axis twice in a row, such as ZYX or zxz");
        out.euler = *sequence;
    }
    if (const auto d = field(*node, "degrees")) out.degrees = boolean(*d);
    if (const auto c = field(*node, "continuous_euler")) out.continuous_euler = boolean(*c);
    if (const auto u = field(*node, "up_axis"))
        out.up_axis = choice(*u, {"y", "z"}) == 0 ? 'y' : 'z';
    return out;
}

std::string base_name(const std::string& path) {
    std::string name = path.substr(path.find_last_of('/') + 1);
    const std::size_t dot = name.rfind('.');
    if (dot != std::string::npos && dot > 0) name.resize(dot);
    return name;
}

/// nlohmann-json's message with the bytes it quotes from the input ("last read: '...'", which
/// may be binary) shown as \xNN where they are control bytes or not UTF-8: one clean line.
std::string clean_message(const std::string& what) {
    const std::string q = quoted_text(what, what.size());
    return q.substr(1, q.size() - 2);
}

} // namespace

Scene parse_scene(const std::string& json_text, const std::string& file_name) {
    json root;
    try {
        root = json::parse(json_text);
    } catch (const json::parse_error& e) {
        std::string what = e.what();
        const std::size_t p = what.find("] ");
        if (p != std::string::npos) what = what.substr(p + 2);
        if (what.rfind("parse error ", 0) == 0) what = what.substr(12);
        throw invalid_input("JSON syntax error " + clean_message(what));
    } catch (const json::exception& e) {
        // A number out of the range of double (1e999) is reported here, without a position.
        std::string what = e.what();
        const std::size_t p = what.find("] ");
        if (p != std::string::npos) what = what.substr(p + 2);
        throw invalid_input("JSON: " + clean_message(what));
    }
    const Node top{&root, ""};
    require_object(top, {"name", "path", "timing", "orientation", "output"});

    std::string name = base_name(file_name);
    if (const auto n = field(top, "name")) name = text(*n);

    const PathPart path = read_path(field(top, "path"));
    std::optional<CatmullRomCurve<double>> curve;
    try {
        curve.emplace(path.points, path.options);
    } catch (const invalid_input& e) {
        throw invalid_input(std::string("path: ") + e.what());
    }
    const auto timing_node = field(top, "timing");
    const PathTiming<double> timing = read_timing(timing_node, path, *curve);
    double clip_start = 0, clip_end = timing.duration();
    if (timing.kind() == PathTiming<double>::Kind::key_times)
        clip_start = timing.times().front(), clip_end = timing.times().back();

    const auto orientation_node = field(top, "orientation");
    OrientationPart o = read_orientation(orientation_node, clip_start, clip_end);
    PathAnimationOptions<double> options;
    options.playback = read_playback(timing_node);
    options.banking = o.banking;
    options.frame = o.frame;
    options.samples_per_segment = o.samples_per_segment;
    SceneOutput output = read_output(field(top, "output"), o.up);
    try {
        return Scene{
            name,
            PathAnimation<double>(std::move(*curve), timing, std::move(*o.orientation), options),
            output};
    } catch (const invalid_input& e) {
        throw invalid_input(std::string("scene: ") + e.what());
    }
}

Scene load_scene(const std::string& path) {
    constexpr std::size_t max_scene_bytes = std::size_t(16) << 20;
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw io_error("cannot open scene \"" + path + "\"", errno);
    std::string content;
    char buffer[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int e = errno;
            ::close(fd);
            throw io_error("cannot read scene \"" + path + "\"", e);
        }
        if (n == 0) break;
        content.append(buffer, static_cast<std::size_t>(n));
        // Parsed, a scene takes about 15 times its size in memory (nlohmann-json's tree): the
        // size is bounded so that memory is too (keys by the million: `orient interpolate`).
        if (content.size() > max_scene_bytes) {
            ::close(fd);
            throw invalid_input("the scene file is larger than " + std::to_string(max_scene_bytes) +
                                " bytes (16 MiB), the most orient animate reads (key rotations by "
                                "the million stream through orient interpolate)");
        }
    }
    ::close(fd);
    return parse_scene(content, path);
}

} // namespace orient::cli
