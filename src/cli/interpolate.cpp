// src/cli/interpolate.cpp: `orient interpolate`; see interpolate.hpp and docs/cli.md.
#include "interpolate.hpp"

#include "number_io.hpp"
#include "output_target.hpp"
#include "rep.hpp"
#include "rep_io.hpp"

#include <orient/interpolate.hpp>
#include <orient/track.hpp>

#include <cerrno>
#include <charconv>
#include <memory>
#include <optional>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace orient::cli {

namespace {

enum class Method { lerp, nlerp, slerp, squad, spline };

struct InterpolateSettings {
    std::string from, to, method, input, output;
    bool times = false, degrees = false, normalize = false, orthonormalize = false, strict = false;
    std::string samples_text; // --samples N, parsed by samples_of (CLI11 would wrap "-1")
    int precision = 0;
};

constexpr const char* interpolate_help =
    "Reads key rotations in --from REP (see \"orient convert --help\"), one per line; with\n"
    "--times each line starts with its key time (strictly increasing), otherwise the keys are\n"
    "at t = 0, 1, 2, ... Writes --samples N lines at the times t_i = t_first + i (t_last -\n"
    "t_first) / (N - 1), i = 0 .. N-1 (the last exactly t_last): the time, then the rotation\n"
    "in --to REP (default: --from).\n"
    "\n"
    "Methods (between neighbouring keys; keys are first put each in the hemisphere of the one\n"
    "before, so no piece takes the long way round):\n"
    "  lerp    the lecture's raw (1-u) q_i + u q_i+1: NOT a unit quaternion between keys, printed\n"
    "          as is; only for --to quat or quat-wxyz (use nlerp for a rotation)\n"
    "  nlerp   lerp normalised: a rotation, not at constant angular velocity\n"
    "  slerp   constant angular velocity on each piece (orient::RotationTrack, linear)\n"
    "  squad   SQUAD with time-corrected control points: angular velocity continuous at the\n"
    "          keys (Shoemake's points for equally spaced keys; RotationTrack, squad)\n"
    "  spline  C2 cubic rotation spline: angular acceleration continuous too (RotationTrack,\n"
    "          cubic_spline)\n"
    "Quaternions are printed with the curve's own sign (continuous along the curve, starting\n"
    "with the first key's hemisphere as given), not w >= 0; the other REPs as orient convert\n"
    "prints them. At gimbal lock in an euler: output a note \"orient: sample I (t = T): gimbal\n"
    "lock\" goes to standard error (--strict: an error).\n"
    "\n"
    "Bad input stops before any output with \"orient: line N: what is wrong: \"the line\"\"\n"
    "(status 1); an --output FILE is written whole or not at all.\n"
    "Exit status: 0 done, 1 bad data or a read/write error, 2 bad usage.\n"
    "\n"
    "Examples:\n"
    "  printf '0 0 0\\n90 0 0\\n' | orient interpolate --from euler:ZYX --degrees "
    "--method slerp --samples 3 --precision 12\n"
    "      0 0 0 0\n"
    "      0.5 45 0 0\n"
    "      1 90 0 0\n"
    "  orient interpolate --from quat --method squad --times --samples 101 --input keys.txt\n";

Method parse_method(const std::string& m) {
    if (m == "lerp") return Method::lerp;
    if (m == "nlerp") return Method::nlerp;
    if (m == "slerp") return Method::slerp;
    if (m == "squad") return Method::squad;
    if (m == "spline") return Method::spline;
    throw usage_error("--method: unknown method \"" + m +
                      "\": expected lerp, nlerp, slerp, squad or spline");
}

TrackInterpolation track_mode(Method m) {
    switch (m) {
    case Method::squad:
        return TrackInterpolation::squad;
    case Method::spline:
        return TrackInterpolation::cubic_spline;
    default:
        return TrackInterpolation::linear;
    }
}

/// Closes a descriptor it owns.
struct InputFile {
    int fd = 0;
    bool owned = false;
    ~InputFile() {
        if (owned) ::close(fd);
    }
};

/// The curve's value at t: a unit quaternion (the track's sign), or lerp's raw 4-vector.
Quat<double> curve_at(Method method, const RotationTrack<double>& track, double t) {
    if (method != Method::lerp && method != Method::nlerp) return track.rotation_at(t);
    const std::span<const double> times = track.times();
    const std::span<const Quat<double>> keys = track.keys();
    if (t <= times.front()) return keys.front();
    if (t >= times.back()) return keys.back();
    const std::size_t i = track.interval_at(t);
    if (t == times[i]) return keys[i];
    const double u = (t - times[i]) / (times[i + 1] - times[i]);
    return method == Method::lerp ? lerp(keys[i], keys[i + 1], u)
                                  : nlerp(keys[i], keys[i + 1], u, SlerpPath::as_given);
}

/// The number of --samples: a whole decimal number from 2 to 2^64 - 1 (digits only: no sign,
/// no exponent). Throws usage_error otherwise.
unsigned long long samples_of(const std::string& text) {
    unsigned long long n = 0;
    const char* const end = text.data() + text.size();
    const auto r = std::from_chars(text.data(), end, n);
    const bool digits = !text.empty() && text[0] >= '0' && text[0] <= '9';
    if (!digits || r.ptr != end || r.ec == std::errc::invalid_argument)
        throw usage_error("--samples: \"" + text + "\" is not a whole number of samples");
    if (r.ec == std::errc::result_out_of_range)
        throw usage_error("--samples: " + text + " is more than 2^64 - 1 samples");
    if (n < 2)
        throw usage_error("--samples: N = " + text +
                          ": at least 2 samples (the first and the last key time)");
    return n;
}

int run_interpolate(const InterpolateSettings& s) {
    Rep from, to;
    try {
        from = parse_rep(s.from);
    } catch (const invalid_input& e) {
        throw usage_error(std::string("--from: ") + e.what());
    }
    try {
        to = parse_rep(s.to.empty() ? s.from : s.to);
    } catch (const invalid_input& e) {
        throw usage_error(std::string("--to: ") + e.what());
    }
    const Method method = parse_method(s.method);
    if (method == Method::lerp && to.kind != RepKind::quat && to.kind != RepKind::quat_wxyz)
        throw usage_error("--method lerp gives the raw blend (1-u) q0 + u q1, which is not a "
                          "unit quaternion between keys, so it can only be printed as --to quat "
                          "or quat-wxyz, not " +
                          to.name() + " (use --method nlerp for a rotation)");
    const unsigned long long samples = samples_of(s.samples_text);

    InputFile input;
    std::string input_name = "standard input";
    if (!s.input.empty() && s.input != "-") {
        input.fd = ::open(s.input.c_str(), O_RDONLY | O_CLOEXEC);
        if (input.fd < 0) throw io_error("cannot open input \"" + s.input + "\"", errno);
        input.owned = true;
        input_name = "input \"" + s.input + "\"";
    }
    const RepOptions options{s.degrees, s.normalize, s.orthonormalize};
    const TimedKeys keys = read_timed_keys(input.fd, input_name, from, options, s.times);
    if (keys.times.size() < 2)
        throw invalid_input(std::string("interpolation needs at least 2 keys, ") +
                            (keys.times.empty() ? "the input has none" : "the input has only 1"));
    // Keys normalised and hemisphere-aligned by the track; lerp and nlerp use them too.
    const RotationTrack<double> track(keys.times, keys.rotations, track_mode(method));

    OutputTarget target = s.output.empty() ? OutputTarget() : OutputTarget(s.output);
    OutputBuffer out(target.fd());
    OutputBuffer notes(2, std::size_t(1) << 16, "standard error");
    const double t0 = keys.times.front(), t1 = keys.times.back();
    const double steps = static_cast<double>(samples - 1);
    for (unsigned long long i = 0; i < samples; ++i) {
        const double t = i + 1 == samples ? t1 : t0 + (t1 - t0) * (static_cast<double>(i) / steps);
        const Quat<double> q = curve_at(method, track, t);
        double v[16];
        std::size_t count = 4;
        if (to.kind == RepKind::quat) {
            v[0] = q.x, v[1] = q.y, v[2] = q.z, v[3] = q.w;
        } else if (to.kind == RepKind::quat_wxyz) {
            v[0] = q.w, v[1] = q.x, v[2] = q.y, v[3] = q.z;
        } else {
            const Written w = write_rotation(to, q, options, v);
            count = w.count;
            if (w.gimbal_lock) {
                const std::string where =
                    "sample " + std::to_string(i) + " (t = " + shortest_text(t) + ")";
                if (s.strict) {
                    out.flush();
                    notes.flush();
                    throw invalid_input(where + ": gimbal lock in " + to.name() +
                                        ": the middle angle is at its limit, only the sum or "
                                        "difference of the outer angles is determined (--strict)");
                }
                notes.text("orient: " + where + ": gimbal lock\n");
            }
        }
        out.number(t, s.precision);
        for (std::size_t k = 0; k < count; ++k) {
            out.character(' ');
            out.number(v[k], s.precision);
        }
        out.character('\n');
    }
    out.flush();
    try {
        notes.flush();
    } catch (const io_error&) {
    }
    target.commit();
    return exit_success;
}

} // namespace

Command add_interpolate_command(CLI::App& parent) {
    auto s = std::make_shared<InterpolateSettings>();
    CLI::App* app = parent.add_subcommand(
        "interpolate", "Sample a rotation curve (lerp, nlerp, slerp, squad, spline) through keys");
    app->add_option("--from", s->from, "Representation of the keys (REP, as orient convert)")
        ->required()
        ->type_name("REP");
    app->add_option("--to", s->to, "Representation of the output (default: --from)")
        ->type_name("REP");
    app->add_option("--method", s->method, "lerp, nlerp, slerp, squad or spline")
        ->required()
        ->type_name("METHOD");
    app->add_option("--samples", s->samples_text, "Number of output lines, at least 2")
        ->required()
        ->type_name("N");
    app->add_flag("--times", s->times,
                  "Each key line starts with its time (default: keys at t = 0, 1, 2, ...)");
    app->add_flag("--degrees", s->degrees,
                  "Angles of euler: and axis-angle are degrees, in and out (times are not "
                  "angles)");
    app->add_option("--input", s->input,
                    "Read the keys from FILE (default: standard input; - is standard input)")
        ->type_name("FILE");
    app->add_option("--output", s->output,
                    "Write to FILE, replaced whole on success and left untouched on error "
                    "(default: standard output)")
        ->type_name("FILE");
    app->add_option("--precision", s->precision,
                    "Print N significant digits (1 to 17) instead of the shortest round trip")
        ->type_name("N")
        ->check(CLI::Range(1, 17));
    app->add_flag("--normalize", s->normalize,
                  "Accept key quaternions of any non-zero norm and normalise them");
    app->add_flag("--orthonormalize", s->orthonormalize,
                  "Replace a key matrix by its nearest rotation");
    app->add_flag("--strict", s->strict,
                  "Make gimbal lock in an Euler output an error instead of a note");
    app->footer(interpolate_help);
    return Command{app, [s] { return run_interpolate(*s); }};
}

} // namespace orient::cli
