// src/cli/animate.cpp: `orient animate`; see animate.hpp, docs/cli.md and docs/scene.md.
#include "animate.hpp"

#include "html_viewer.hpp"
#include "number_io.hpp"
#include "output_target.hpp"
#include "scene.hpp"
#include "svg_plot.hpp"

#include <orient/convert.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

namespace orient::cli {

namespace {

struct AnimateSettings {
    std::string scene, out, format, html, svg, euler;
    double fps = 0; // 0: the scene's
    bool degrees = false;
    int precision = 0;
};

constexpr const char* animate_help =
    "Reads a scene (JSON: a Catmull-Rom path, its timing, the orientation as keys in any REP\n"
    "or a path-following mode, playback; docs/scene.md, examples in examples/scenes/) and\n"
    "samples one play of it (0 to the period: the clip duration over |rate|, twice that for\n"
    "ping_pong) at n = ceil(period * fps) + 1 evenly spaced wall times (spacing exactly 1/fps\n"
    "when period * fps is whole, else a little less).\n"
    "\n"
    "Samples: CSV with a header row (the default, to standard output unless --out, --svg or\n"
    "--html is given), or JSON (--out FILE.json or --format json):\n"
    "  time,x,y,z,qx,qy,qz,qw[,euler1_A,euler2_B,euler3_C]\n"
    "time in the scene's time unit (seconds), the position in its length unit, the rotation\n"
    "body -> world as a unit quaternion x y z w (signs continuous from sample to sample), and\n"
    "with --euler SEQ (or the scene's output.euler) the three angles of SEQ (radians, or\n"
    "degrees with --degrees), in orient convert's ranges unless output.continuous_euler.\n"
    "--svg FILE: the path from above and from the side with the body axes drawn along it, the\n"
    "angular speed over time, and Euler angles over time.\n"
    "--html FILE: one self-contained page (no network; three.js inlined) with an interactive 3D\n"
    "view of the samples (path, the object and its body axes, play/pause, time slider, orbit),\n"
    "LERP, SLERP and SQUAD side by side, and Euler-angle against quaternion interpolation (the\n"
    "lecture's halfway between (0,0,0) and (0,180,0)). Builds without Node.js have no viewer:\n"
    "there --html is a usage error.\n"
    "\n"
    "A bad scene stops with \"orient: SCENE: JSON.PATH: what is wrong\" (status 1); output\n"
    "files are written whole or not at all.\n"
    "Exit status: 0 done, 1 bad scene or a read/write error, 2 bad usage.\n"
    "\n"
    "Examples:\n"
    "  orient animate examples/scenes/camera_orbit.json --fps 10\n"
    "  orient animate examples/scenes/drone_keys.json --euler ZYX --degrees --out drone.csv\n"
    "  orient animate examples/scenes/coaster_loop.json --svg coaster.svg\n"
    "  orient animate examples/scenes/drone_keys.json --html drone.html\n";

/// The format of the samples file: from --format, else the extension of --out (default CSV).
bool wants_json(const AnimateSettings& s) {
    if (!s.format.empty()) {
        if (s.format == "json") return true;
        if (s.format == "csv") return false;
        throw usage_error("--format: unknown format \"" + s.format + "\": expected csv or json");
    }
    const auto ends_with = [&](const char* suffix) {
        const std::string x = suffix;
        return s.out.size() >= x.size() && s.out.compare(s.out.size() - x.size(), x.size(), x) == 0;
    };
    if (s.out.empty() || s.out == "-" || ends_with(".csv") || ends_with(".CSV")) return false;
    if (ends_with(".json") || ends_with(".JSON")) return true;
    throw usage_error("--out \"" + s.out +
                      "\": name a .csv or .json file, or give --format csv|json");
}

double angle_out(double a, bool degrees) {
    return degrees ? to_degrees(a) : a;
}

/// One sample's Euler angles (radians): canonical, or nearest to `previous`.
std::array<double, 3> euler_of(const Quat<double>& q, const EulerSequence& s, bool continuous,
                               const std::array<double, 3>* previous) {
    const EulerResult<double> r =
        continuous && previous ? to_euler_nearest(q, s, *previous) : to_euler(q, s);
    return r.angles.angles;
}

std::vector<std::array<double, 3>> euler_series(const std::vector<Pose<double>>& poses,
                                                const EulerSequence& s, bool continuous) {
    std::vector<std::array<double, 3>> e;
    e.reserve(poses.size());
    for (const Pose<double>& p : poses)
        e.push_back(euler_of(p.rotation, s, continuous, e.empty() ? nullptr : &e.back()));
    return e;
}

std::string column_names(const EulerSequence& s) {
    const std::string n = s.name();
    std::string c;
    for (int i = 0; i < 3; ++i)
        c += ",euler" + std::to_string(i + 1) + "_" + n[static_cast<std::size_t>(i)];
    return c;
}

void write_csv(OutputBuffer& out, const std::vector<Pose<double>>& poses,
               const std::optional<EulerSequence>& euler, const SceneOutput& o, int precision) {
    out.text("time,x,y,z,qx,qy,qz,qw");
    if (euler) out.text(column_names(*euler));
    out.character('\n');
    std::vector<std::array<double, 3>> angles;
    if (euler) angles = euler_series(poses, *euler, o.continuous_euler);
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const Pose<double>& p = poses[i];
        const double v[] = {p.time,       p.position.x, p.position.y, p.position.z,
                            p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w};
        for (std::size_t k = 0; k < 8; ++k) {
            if (k) out.character(',');
            out.number(v[k], precision);
        }
        if (euler)
            for (const double a : angles[i]) {
                out.character(',');
                out.number(angle_out(a, o.degrees), precision);
            }
        out.character('\n');
    }
}

void write_json(OutputBuffer& out, const Scene& scene, const std::vector<Pose<double>>& poses,
                const std::optional<EulerSequence>& euler, const SceneOutput& o, int precision) {
    const auto num = [&](double x) { out.number(x, precision); };
    const auto triple = [&](double a, double b, double c) {
        out.character('[');
        num(a), out.character(','), num(b), out.character(','), num(c);
        out.character(']');
    };
    out.text("{\"name\":");
    out.text(nlohmann::json(scene.name).dump());
    out.text(",\"fps\":");
    num(o.fps);
    out.text(",\"period\":");
    num(scene.animation.period());
    out.text(",\"euler\":");
    out.text(euler ? "\"" + euler->name() + "\"" : std::string("null"));
    out.text(",\"angle_unit\":");
    out.text(o.degrees ? "\"deg\"" : "\"rad\"");
    out.text(",\"samples\":[\n");
    std::vector<std::array<double, 3>> angles;
    if (euler) angles = euler_series(poses, *euler, o.continuous_euler);
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const Pose<double>& p = poses[i];
        out.text("{\"time\":");
        num(p.time);
        out.text(",\"position\":");
        triple(p.position.x, p.position.y, p.position.z);
        out.text(",\"quaternion_xyzw\":[");
        num(p.rotation.x), out.character(','), num(p.rotation.y), out.character(',');
        num(p.rotation.z), out.character(','), num(p.rotation.w);
        out.character(']');
        if (euler) {
            out.text(",\"euler\":");
            triple(angle_out(angles[i][0], o.degrees), angle_out(angles[i][1], o.degrees),
                   angle_out(angles[i][2], o.degrees));
        }
        out.text(i + 1 < poses.size() ? "},\n" : "}\n");
    }
    out.text("]}\n");
}

// --- SVG ---------------------------------------------------------------------------------------

/// A view of the path on a world plane: which components go right and up the page.
struct View {
    int right, up;     ///< component indices (0 x, 1 y, 2 z)
    bool up_down_page; ///< the "up" component grows down the page
    std::string title, right_label, up_label;
};

double component(const Vec3<double>& v, int i) {
    return i == 0 ? v.x : (i == 1 ? v.y : v.z);
}

void draw_view(svg::Document& doc, const svg::Box& box, const View& view,
               const std::vector<Pose<double>>& poses) {
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    std::vector<svg::Point> path;
    for (const Pose<double>& p : poses) {
        const double a = component(p.position, view.right), b = component(p.position, view.up);
        path.push_back({a, b});
        lo[0] = std::min(lo[0], a), hi[0] = std::max(hi[0], a);
        lo[1] = std::min(lo[1], b), hi[1] = std::max(hi[1], b);
    }
    const svg::Axes axes =
        svg::Axes::equal_aspect(box, lo[0], hi[0], lo[1], hi[1], view.up_down_page);
    axes.draw_frame(doc, view.title, view.right_label, view.up_label);
    axes.plot(doc, svg::Series{"path", svg::Stroke{"#555", 1.5, ""}, path});
    // The body axes at 12 poses, each 40 px long (projected: foreshortened when tilted).
    const double length = 40 * axes.units_per_pixel();
    const svg::Stroke strokes[3] = {{"#d62728", 2, ""}, {"#2ca02c", 2, ""}, {"#1f77b4", 2, ""}};
    const std::size_t glyphs = 12;
    for (std::size_t g = 0; g < glyphs && poses.size() > 1; ++g) {
        const Pose<double>& p = poses[g * (poses.size() - 1) / (glyphs - 1)];
        const svg::Point at = {component(p.position, view.right), component(p.position, view.up)};
        for (int k = 0; k < 3; ++k) {
            Vec3<double> e{};
            e[k] = 1;
            const Vec3<double> w = rotate(p.rotation, e);
            axes.segment(
                doc, at,
                {at.x + length * component(w, view.right), at.y + length * component(w, view.up)},
                strokes[k]);
        }
    }
    doc.circle(axes.to_pixels(path.front()), 5, "#000");
    doc.text({axes.to_pixels(path.front()).x + 8, axes.to_pixels(path.front()).y - 8}, "start", 12);
}

std::string write_svg(const Scene& scene, const std::vector<Pose<double>>& poses,
                      const EulerSequence& sequence, bool degrees) {
    const double width = 1100, height = 1300;
    svg::Document doc(width, height, "orient animate: " + scene.name);
    doc.text({width / 2, 32},
             "Scene \"" + scene.name + "\": " + std::to_string(poses.size()) + " samples over " +
                 svg::short_number(scene.animation.period()) + " s",
             18, "middle", 0, true);
    const bool z_up = scene.output.up_axis == 'z';
    const View top = z_up ? View{0,
                                 1,
                                 false,
                                 "Path from above (looking down -z)",
                                 "x (scene length units)",
                                 "y (scene length units)"}
                          : View{0,
                                 2,
                                 true,
                                 "Path from above (looking down -y; z grows down)",
                                 "x (scene length units)",
                                 "z (scene length units)"};
    const View side = z_up ? View{0,
                                  2,
                                  false,
                                  "Path from the side (looking along +y)",
                                  "x (scene length units)",
                                  "z (scene length units)"}
                           : View{0,
                                  1,
                                  false,
                                  "Path from the side (looking along -z)",
                                  "x (scene length units)",
                                  "y (scene length units)"};
    {
        const svg::Series path{"path", svg::Stroke{"#555", 1.5, ""}, {}};
        const svg::Series bx{"body x axis", svg::Stroke{"#d62728", 2, ""}, {}};
        const svg::Series by{"body y axis", svg::Stroke{"#2ca02c", 2, ""}, {}};
        const svg::Series bz{"body z axis", svg::Stroke{"#1f77b4", 2, ""}, {}};
        svg::legend_row(doc, {90, 62}, {&path, &bx, &by, &bz});
        doc.text({1080, 62}, "axes at 12 evenly spaced times, 40 px long, projected", 12, "end");
    }
    doc.begin_group("view-from-above");
    draw_view(doc, {90, 110, 440, 420}, top, poses);
    doc.end_group();
    doc.begin_group("view-from-side");
    draw_view(doc, {640, 110, 440, 420}, side, poses);
    doc.end_group();

    const double t_end = poses.back().time;
    doc.begin_group("angular-speed");
    {
        svg::Series speed{"|omega|", svg::Stroke{"#9467bd", 2, ""}, {}};
        double top_speed = 0;
        for (const Pose<double>& p : poses) {
            const double w = angle_out(norm(p.angular_velocity), degrees);
            speed.points.push_back({p.time, w});
            top_speed = std::max(top_speed, w);
        }
        const svg::Axes axes({90, 640, 990, 200}, 0, t_end, 0, top_speed > 0 ? top_speed : 1);
        axes.draw_frame(doc, "Angular speed |omega| over time (world frame)", "time t (s)",
                        degrees ? "|omega| (deg/s)" : "|omega| (rad/s)");
        axes.plot(doc, speed);
    }
    doc.end_group();

    doc.begin_group("euler-angles");
    {
        const std::vector<std::array<double, 3>> e = euler_series(poses, sequence, true);
        const std::string colors[3] = {"#d62728", "#2ca02c", "#1f77b4"};
        const std::string name = sequence.name();
        const bool intrinsic = std::isupper(static_cast<unsigned char>(name[0])) != 0;
        std::vector<svg::Series> series(3);
        double lo = 0, hi = 0;
        for (int k = 0; k < 3; ++k) {
            series[static_cast<std::size_t>(k)].label =
                "angle " + std::to_string(k + 1) + ": about " +
                std::string(1, static_cast<char>(std::toupper(name[static_cast<std::size_t>(k)])));
            series[static_cast<std::size_t>(k)].stroke = {colors[k], 2, ""};
            for (std::size_t i = 0; i < poses.size(); ++i) {
                const double a = to_degrees(e[i][static_cast<std::size_t>(k)]);
                series[static_cast<std::size_t>(k)].points.push_back({poses[i].time, a});
                lo = std::min(lo, a), hi = std::max(hi, a);
            }
        }
        const svg::Axes axes({90, 940, 990, 270}, 0, t_end, lo, hi);
        axes.draw_frame(doc,
                        "Euler angles " + name + " (" + (intrinsic ? "intrinsic" : "extrinsic") +
                            ", unwrapped to stay continuous) over time",
                        "time t (s)", "angle (deg)");
        for (const svg::Series& s : series)
            axes.plot(doc, s);
        svg::legend_row(doc, {90, 1280}, {&series[0], &series[1], &series[2]});
    }
    doc.end_group();
    return doc.finish();
}

int run_animate(const AnimateSettings& s) {
    if (!s.html.empty() && !html_viewer_available())
        throw usage_error("--html: this build of orient has no viewer page (Node.js and npm were "
                          "not found when it was built: CMake ORIENT_BUILD_VIEWER=OFF); use --svg "
                          "FILE for the plots, or --out FILE.json for the samples");
    const bool json_out = wants_json(s);
    std::optional<EulerSequence> euler_flag;
    if (!s.euler.empty()) {
        const auto e = EulerSequence::try_parse(s.euler);
        if (!e || e->size() != 3)
            throw usage_error("--euler: unknown Euler sequence \"" + s.euler +
                              "\": expected three of the letters X, Y, Z, all uppercase "
                              "(intrinsic) or all lowercase (extrinsic), such as ZYX or zxz");
        euler_flag = *e;
    }
    Scene scene = [&] {
        try {
            return load_scene(s.scene);
        } catch (const invalid_input& e) {
            throw invalid_input(s.scene + ": " + e.what());
        }
    }();
    SceneOutput& o = scene.output;
    if (s.fps != 0) o.fps = s.fps;
    if (euler_flag) o.euler = euler_flag;
    if (s.degrees) o.degrees = true;

    const double period = scene.animation.period();
    const double frames = std::ceil(period * o.fps - 1e-9);
    if (!(frames + 1 <= 1e7))
        throw invalid_input(s.scene + ": " + shortest_text(period) + " s at " +
                            shortest_text(o.fps) + " fps is more than 10^7 samples");
    const std::size_t n = static_cast<std::size_t>(std::max(frames, 1.0)) + 1;
    const std::vector<Pose<double>> poses = scene.animation.sample_uniform(n);

    const bool samples_out = !s.out.empty() || (s.svg.empty() && s.html.empty());
    std::optional<OutputTarget> samples_target, svg_target, html_target;
    if (samples_out) {
        if (s.out.empty() || s.out == "-")
            samples_target.emplace();
        else
            samples_target.emplace(s.out);
    }
    if (!s.svg.empty()) {
        if (s.svg == "-")
            svg_target.emplace();
        else
            svg_target.emplace(s.svg);
    }
    if (!s.html.empty()) {
        if (s.html == "-")
            html_target.emplace();
        else
            html_target.emplace(s.html);
    }
    if (!s.svg.empty()) {
        const std::vector<Pose<double>> plot =
            n >= 401 ? poses : scene.animation.sample_uniform(401);
        const EulerSequence sequence =
            o.euler ? *o.euler : (o.up_axis == 'z' ? seq::ZYX : seq::YXZ);
        const std::string text = write_svg(scene, plot, sequence, o.degrees);
        OutputBuffer out(svg_target->fd());
        out.text(text);
        out.flush();
    }
    if (html_target) {
        // The page shows the same samples as --out (its time slider runs over them).
        OutputBuffer out(html_target->fd());
        write_html_viewer(out, scene, poses, s.precision);
        out.flush();
    }
    if (samples_out) {
        OutputBuffer out(samples_target->fd());
        if (json_out)
            write_json(out, scene, poses, o.euler, o, s.precision);
        else
            write_csv(out, poses, o.euler, o, s.precision);
        out.flush();
    }
    if (svg_target) svg_target->commit();
    if (html_target) html_target->commit();
    if (samples_target) samples_target->commit();
    return exit_success;
}

} // namespace

Command add_animate_command(CLI::App& parent) {
    auto s = std::make_shared<AnimateSettings>();
    CLI::App* app = parent.add_subcommand(
        "animate",
        "Sample a scene's path animation (JSON, docs/scene.md) as CSV, JSON, SVG or HTML");
    app->add_option("SCENE", s->scene, "The scene file (JSON)")->required()->type_name("SCENE");
    app->add_option("--fps", s->fps,
                    "Samples per second of wall time (default: the scene's "
                    "output.fps, 30)")
        ->type_name("F")
        ->check(CLI::Range(1e-6, 1e6));
    app->add_option("--out", s->out,
                    "Write the samples to FILE.csv or FILE.json (default: CSV on standard "
                    "output, unless --svg or --html is given)")
        ->type_name("FILE");
    app->add_option("--format", s->format, "csv or json (default: from --out's extension)")
        ->type_name("FORMAT");
    app->add_option("--euler", s->euler,
                    "Add the Euler angles of sequence SEQ (such as ZYX, xyz) to the samples")
        ->type_name("SEQ");
    app->add_flag("--degrees", s->degrees,
                  "Euler angles (and the plotted angular speed) in "
                  "degrees");
    app->add_option("--precision", s->precision,
                    "Print N significant digits (1 to 17) instead of the shortest round trip")
        ->type_name("N")
        ->check(CLI::Range(1, 17));
    app->add_option("--svg", s->svg,
                    "Write plots to FILE.svg: the path from above and from the side with the "
                    "body axes, angular speed and Euler angles over time")
        ->type_name("FILE");
    app->add_option("--html", s->html,
                    "Write FILE.html: an interactive 3D viewer of the samples (one file, no "
                    "network), with LERP/SLERP/SQUAD and Euler-vs-quaternion comparisons")
        ->type_name("FILE");
    app->footer(animate_help);
    return Command{app, [s] { return run_animate(*s); }};
}

} // namespace orient::cli
