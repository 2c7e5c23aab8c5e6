// tests/cli/animate_cli_test.cpp: `orient animate`, run as a child process on the example
// scenes (examples/scenes/*.json) and on scenes written here. Its samples are checked against an
// orient::PathAnimation built here by hand from the scene's numbers (read with nlohmann-json;
// the modes, options and defaults are spelled out in the test, independently of scene.cpp) and
// sampled directly; every bad field's error must name its JSON path; the SVG must parse as XML
// and hold its three plots.
#include "output_text.hpp"
#include "run_orient.hpp"
#include "support/orient_test.hpp"

#include <orient/animation.hpp>
#include <orient/convert.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

#ifndef ORIENT_CLI_PATH
#error "ORIENT_CLI_PATH must name the built orient program (tests/cli/CMakeLists.txt)"
#endif

namespace {

using orient::test::cli::is_well_formed_xml;
using orient::test::cli::lines_of;
using orient::test::cli::numbers_of;
using orient::test::cli::read_file;
using orient::test::cli::run_program;
using orient::test::cli::RunResult;
using orient::test::cli::RunSpec;
using orient::test::cli::split;
using orient::test::cli::TempDir;
using orient::test::cli::write_file;
using json = nlohmann::json;
using Q = orient::Quat<double>;
using V = orient::Vec3<double>;
using Animation = orient::PathAnimation<double>;

const std::string program = ORIENT_CLI_PATH;
const std::string scenes = std::string(ORIENT_SOURCE_DIR) + "/examples/scenes/";

json read_json(const std::string& path) {
    return json::parse(read_file(path));
}

std::vector<V> points_of(const json& a) {
    std::vector<V> p;
    for (const json& x : a)
        p.push_back({x[0].get<double>(), x[1].get<double>(), x[2].get<double>()});
    return p;
}

RunResult run(const std::vector<std::string>& args) {
    TempDir dir;
    RunSpec spec;
    spec.args = args;
    return run_program(program, spec, dir);
}

/// n = ceil(period · fps) + 1 samples over one play (docs/cli.md).
std::size_t sample_count(const Animation& a, double fps) {
    return static_cast<std::size_t>(std::ceil(a.period() * fps - 1e-9)) + 1;
}

struct Expected {
    std::vector<orient::Pose<double>> poses;
    std::optional<orient::EulerSequence> euler;
    bool continuous = false;
};

/// Checks the CSV against the poses: header, count, and every value.
void check_csv(const std::string& out, const Expected& e, const std::string& what) {
    const std::vector<std::string> lines = lines_of(out);
    ASSERT_EQ(lines.size(), e.poses.size() + 1) << what;
    std::string header = "time,x,y,z,qx,qy,qz,qw";
    if (e.euler) {
        const std::string n = e.euler->name();
        for (int i = 0; i < 3; ++i)
            header += ",euler" + std::to_string(i + 1) + "_" + n[static_cast<std::size_t>(i)];
    }
    EXPECT_EQ(lines[0], header) << what;
    std::array<double, 3> previous{};
    for (std::size_t i = 0; i < e.poses.size(); ++i) {
        const std::vector<double> v = numbers_of(lines[i + 1], ',');
        ASSERT_EQ(v.size(), e.euler ? 11u : 8u) << what << " line " << i + 2;
        const orient::Pose<double>& p = e.poses[i];
        EXPECT_NEAR(v[0], p.time, 1e-12) << what;
        const V pos{v[1], v[2], v[3]};
        EXPECT_LE(orient::test::max_abs_diff(pos, p.position), 1e-10) << what << " t = " << v[0];
        const Q q = Q::from_xyzw(v[4], v[5], v[6], v[7]);
        // The sign too: the tool's samples are sign-continuous as sample_uniform's.
        EXPECT_LE(orient::max_abs(q - p.rotation), 1e-10) << what << " t = " << v[0];
        if (e.euler) {
            const orient::EulerResult<double> r =
                e.continuous && i > 0 ? orient::to_euler_nearest(p.rotation, *e.euler, previous)
                                      : orient::to_euler(p.rotation, *e.euler);
            previous = r.angles.angles;
            for (int k = 0; k < 3; ++k)
                EXPECT_NEAR(v[static_cast<std::size_t>(8 + k)], orient::to_degrees(r.angles[k]),
                            1e-8)
                    << what << " t = " << v[0] << " angle " << k;
        }
    }
}

TEST(AnimateCli, CameraOrbitLookAtLoop) {
    const json j = read_json(scenes + "camera_orbit.json");
    orient::CatmullRomOptions<double> o;
    o.alpha = 0.5, o.closed = true;
    orient::PathAnimationOptions<double> options;
    options.playback = {orient::PlayMode::loop, 1.0, orient::Easing::linear};
    const Animation a(orient::CatmullRomCurve<double>(points_of(j["path"]["points"]), o),
                      orient::PathTiming<double>::constant_speed(8),
                      orient::PathOrientation<double>::look_at({0, 0, 0}, {0, 1, 0}), options);
    const RunResult r = run({"animate", scenes + "camera_orbit.json"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(sample_count(a, 30), 241u);
    check_csv(r.out, {a.sample_uniform(241), orient::seq::YXZ, false}, "camera_orbit");
    // A hand-worked value: at t = 0 the camera at (5, 2, 0) looks at the origin: yaw 90°
    // (−Z forward turned to −X), pitch −atan(2/5).
    const std::vector<double> first = numbers_of(lines_of(r.out)[1], ',');
    EXPECT_NEAR(first[8], 90, 1e-9);
    EXPECT_NEAR(first[9], -orient::to_degrees(std::atan(0.4)), 1e-9);
    EXPECT_NEAR(first[10], 0, 1e-9);
}

TEST(AnimateCli, DroneKeyframedEulerDegrees) {
    const json j = read_json(scenes + "drone_keys.json");
    std::vector<V> points;
    std::vector<double> times;
    for (const json& k : j["path"]["keys"]) {
        times.push_back(k["time"].get<double>());
        points.push_back(points_of(json::array({k["position"]}))[0]);
    }
    orient::CatmullRomOptions<double> o;
    o.alpha = 0.5;
    o.start = orient::EndCondition<double>::natural();
    o.end = orient::EndCondition<double>::natural();
    std::vector<double> key_times;
    std::vector<Q> keys;
    for (const json& k : j["orientation"]["keys"]) {
        key_times.push_back(k["time"].get<double>());
        const json& e = k["rotation"];
        keys.push_back(orient::to_quat(orient::EulerAngles<double>(
            orient::seq::ZYX, orient::deg(e[0].get<double>()), orient::deg(e[1].get<double>()),
            orient::deg(e[2].get<double>()))));
    }
    orient::PathAnimationOptions<double> options;
    options.playback = {orient::PlayMode::once, 1.0, orient::Easing::ease_in_out};
    const Animation a(orient::CatmullRomCurve<double>(points, o),
                      orient::PathTiming<double>::key_times(times),
                      orient::PathOrientation<double>::keyframed(orient::RotationTrack<double>(
                          key_times, keys, orient::TrackInterpolation::squad)),
                      options);
    const RunResult r = run({"animate", scenes + "drone_keys.json"});
    ASSERT_EQ(r.status, 0) << r.err;
    check_csv(r.out, {a.sample_uniform(sample_count(a, 25)), orient::seq::ZYX, true}, "drone_keys");
    // The key at t = 4 (yaw 75, pitch −10, roll 20): with ease_in_out the clip reaches τ = 4 at
    // no sample in general, but the last sample is the last key (yaw 200 unwrapped).
    const std::vector<std::string> lines = lines_of(r.out);
    const std::vector<double> last = numbers_of(lines.back(), ',');
    EXPECT_NEAR(last[0], 9, 1e-12);
    EXPECT_NEAR(last[8], 200, 1e-9);
    EXPECT_NEAR(last[1], 0, 1e-12);
    EXPECT_NEAR(last[2], 5, 1e-12);
}

TEST(AnimateCli, CoasterFollowsThePathAtConstantSpeed) {
    const json j = read_json(scenes + "coaster_loop.json");
    orient::CatmullRomOptions<double> o;
    o.alpha = 0.5, o.closed = true;
    const orient::CatmullRomCurve<double> curve(points_of(j["path"]["points"]), o);
    const double duration = curve.length() / 12;
    const Animation a(curve, orient::PathTiming<double>::constant_speed(duration),
                      orient::PathOrientation<double>::follow_path({0, 1, 0}));
    const RunResult r = run({"animate", scenes + "coaster_loop.json", "--fps", "10"});
    ASSERT_EQ(r.status, 0) << r.err;
    check_csv(r.out, {a.sample_uniform(sample_count(a, 10)), orient::seq::YXZ, true}, "coaster");
}

TEST(AnimateCli, TurntableSplinePingPongAndJson) {
    const json j = read_json(scenes + "turntable.json");
    std::vector<Q> keys;
    for (const json& k : j["orientation"]["keys"]) {
        const json& q = k["rotation"];
        keys.push_back(orient::normalize(Q::from_xyzw(q[0].get<double>(), q[1].get<double>(),
                                                      q[2].get<double>(), q[3].get<double>())));
    }
    ASSERT_EQ(keys.size(), 4u);
    // Keys without times: spread evenly over the clip [0, 3].
    const std::vector<double> key_times = {0, 1, 2, 3};
    orient::PathAnimationOptions<double> options;
    options.playback.mode = orient::PlayMode::ping_pong;
    const Animation a(orient::CatmullRomCurve<double>(points_of(j["path"]["points"])),
                      orient::PathTiming<double>::constant_speed(3),
                      orient::PathOrientation<double>::keyframed(orient::RotationTrack<double>(
                          key_times, keys, orient::TrackInterpolation::cubic_spline)),
                      options);
    EXPECT_EQ(a.period(), 6.0);
    const RunResult r = run({"animate", scenes + "turntable.json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::vector<orient::Pose<double>> poses = a.sample_uniform(sample_count(a, 20));
    EXPECT_EQ(poses.size(), 121u);
    check_csv(r.out, {poses, std::nullopt, false}, "turntable");

    // The same samples as JSON, with Euler angles from the flag (radians).
    TempDir dir;
    RunSpec spec;
    spec.args = {"animate", scenes + "turntable.json", "--euler", "zxz",
                 "--out",   dir.file("s.json")};
    const RunResult rj = run_program(program, spec, dir);
    ASSERT_EQ(rj.status, 0) << rj.err;
    EXPECT_EQ(rj.out, "");
    const json out = read_json(dir.file("s.json"));
    EXPECT_EQ(out["name"], "turntable");
    EXPECT_EQ(out["euler"], "zxz");
    EXPECT_EQ(out["angle_unit"], "rad");
    EXPECT_EQ(out["period"].get<double>(), 6.0);
    ASSERT_EQ(out["samples"].size(), poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const json& s = out["samples"][i];
        EXPECT_NEAR(s["time"].get<double>(), poses[i].time, 1e-12);
        EXPECT_NEAR(s["position"][0].get<double>(), poses[i].position.x, 1e-12);
        const Q q = Q::from_xyzw(
            s["quaternion_xyzw"][0].get<double>(), s["quaternion_xyzw"][1].get<double>(),
            s["quaternion_xyzw"][2].get<double>(), s["quaternion_xyzw"][3].get<double>());
        EXPECT_LE(orient::max_abs(q - poses[i].rotation), 1e-12);
        const auto e = orient::to_euler(poses[i].rotation, orient::EulerSequence("zxz"));
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(s["euler"][static_cast<std::size_t>(k)].get<double>(), e.angles[k], 1e-12);
    }
}

TEST(AnimateCli, EmptySceneUsesTheDefaults) {
    // {}: the straight line (0,0,0) → (1,0,0) in 1 s at constant speed, following the path,
    // 30 fps, played once: 31 samples.
    TempDir dir;
    write_file(dir.file("empty.json"), "{}");
    RunSpec spec;
    spec.args = {"animate", dir.file("empty.json")};
    const RunResult r = run_program(program, spec, dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const Animation a(orient::CatmullRomCurve<double>(std::vector<V>{{0, 0, 0}, {1, 0, 0}}),
                      orient::PathTiming<double>::constant_speed(1),
                      orient::PathOrientation<double>::follow_path({0, 1, 0}));
    check_csv(r.out, {a.sample_uniform(31), std::nullopt, false}, "{}");
    // Forward (−Z of the OpenGL body) along +x: a −90° turn about y.
    const std::vector<double> v = numbers_of(lines_of(r.out)[5], ',');
    const orient::AxisAngle<double> turn{V{0, 1, 0}, -orient::pi<double>() / 2};
    EXPECT_SAME_ROTATION(Q::from_xyzw(v[4], v[5], v[6], v[7]), orient::to_quat(turn), 8);
}

TEST(AnimateCli, EveryBadFieldNamesItsJsonPath) {
    struct Case {
        std::string scene, message;
    };
    const std::vector<Case> cases = {
        {R"({"orientation": {"keys": [{"rotation": [0, 0, 0, 1]}, {"rotation": [0, 0, 1]}]}})",
         "orientation.keys[1].rotation: expected 4 numbers (quat: x y z w), found 3"},
        {R"({"orientation": {"rep": "euler:ZYX", "keys": [{"rotation": "north"}]}})",
         "orientation.keys[0].rotation: expected 3 numbers (euler:ZYX: three angles), found a "
         "string"},
        {R"({"orientation": {"keys": [{"rotation": [0, 0, 0, 2]}]}})",
         "orientation.keys[0].rotation: quaternion has norm 2, not 1 within 1e-06"},
        {R"({"orientation": {"keys": [{"time": 0, "rotation": [0, 0, 0, 1]}, {"rotation": [0, 0, 0, 1]}]}})",
         "orientation.keys: give every key a time, or none"},
        {R"({"orientation": {"keys": [{"time": 1, "rotation": [0, 0, 0, 1]}, {"time": 0.5, "rotation": [0, 0, 0, 1]}]}})",
         "orientation.keys[1].time: time 0.5 is not greater than the time before it, 1"},
        {R"({"orientation": {"keys": [{"rotatoin": [0, 0, 0, 1]}]}})",
         "orientation.keys[0].rotatoin: unknown field (the fields here: time, rotation, comment)"},
        {R"({"orientation": {"rep": "euler:ZZY", "keys": [{"rotation": [0, 0, 0]}]}})",
         "orientation.rep: unknown Euler sequence \"ZZY\""},
        {R"({"orientation": {"interpolation": "cubic", "keys": [{"rotation": [0, 0, 0, 1]}]}})",
         "orientation.interpolation: unknown value \"cubic\" (expected one of: step, linear, "
         "squad, spline)"},
        {R"({"orientation": {"mode": "look_at", "up": [0, 0, 0]}})",
         "orientation.up: the zero vector has no direction"},
        {R"({"orientation": {"mode": "look_at", "target": [0, 1]}})",
         "orientation.target: expected 3 numbers (x, y, z), found 2"},
        {R"({"orientation": {"mode": "keyframed"}})",
         "orientation.mode: a keyframed orientation needs \"keys\""},
        {R"({"orientation": {"mode": "yaw_only", "rep": "quat"}})",
         "orientation.rep: is for keyframed orientations"},
        {R"({"orientation": {"banking": {"enabled": true, "max_angle": 3}}})",
         "orientation.banking.max_angle: expected a number in [0, 1.5707963267948966], found 3"},
        {R"({"path": {"points": [[0, 0, 0], [1, "a", 0]]}})",
         "path.points[1][1]: expected a number, found a string"},
        {R"({"path": {"points": [[0, 0, 0]]}})",
         "path.points: expected at least 2 entries, found 1"},
        {R"({"path": {"pointz": []}})", "path.pointz: unknown field"},
        {R"({"path": {"tension": 2}})", "path.tension: expected a number in [0, 1], found 2"},
        {R"({"path": {"parameterization": "curvy"}})",
         "path.parameterization: unknown value \"curvy\" (expected one of: uniform, "
         "centripetal, chordal)"},
        {R"({"path": {"start": {"clamped": [1, 0]}}})",
         "path.start.clamped: expected 3 numbers (x, y, z), found 2"},
        {R"({"path": {"closed": "yes"}})", "path.closed: expected true or false, found a string"},
        {R"({"path": {"keys": [{"time": 0, "position": [0, 0, 0]}, {"time": 0, "position": [1, 0, 0]}]}})",
         "path.keys[1].time: time 0 is not greater than the time before it, 0"},
        {R"({"path": {"keys": [{"time": 0, "position": [0, 0, 0]}, {"position": [1, 0, 0]}]}})",
         "path.keys[1]: a position key needs a \"time\""},
        {R"({"timing": {"duration": -1}})", "timing.duration: expected a number > 0, found -1"},
        {R"({"timing": {"play": "bounce"}})",
         "timing.play: unknown value \"bounce\" (expected one of: once, loop, ping_pong)"},
        {R"({"timing": {"rate": 0}})", "timing.rate: rate 0 freezes the clip"},
        {R"({"timing": {"times": [0, 1, 2]}})",
         "timing.times: expected 2 times (one per path point), found 3"},
        {R"({"path": {"points": [[0, 0, 0], [1, 0, 0], [2, 0, 0]]}, "timing": {"times": [0, 1, 1]}})",
         "timing.times[2]: time 1 is not greater than the time before it, 1"},
        {R"({"timing": {"duration": 2, "times": [0, 1]}})",
         "timing: give one of duration, speed or times"},
        {R"({"output": {"euler": "XYZW"}})", "output.euler: unknown Euler sequence \"XYZW\""},
        {R"({"output": {"fps": 0}})", "output.fps: expected a number in [1e-06, 1e+06], found 0"},
        {R"({"name": 3})", "name: expected a string, found a number"},
        {R"({"scene": {}})", "scene: unknown field (the fields here: name, path, timing, "},
        {R"([1, 2])", "scene: expected an object, found an array"},
        {"{\"path\": }", "JSON syntax error at line 1, column 10"},
        {R"({"timing": {"duration": 1e999}})", "JSON: number overflow parsing '1e999'"},
        {R"({"path": {"points": [[0, 0, 0], [0, 0, 0]]}})",
         "scene: PathAnimation: constant speed along a curve of zero length"},
    };
    for (const Case& c : cases) {
        TempDir dir;
        write_file(dir.file("bad.json"), c.scene);
        write_file(dir.file("out.csv"), "old\n");
        RunSpec spec;
        spec.args = {"animate", dir.file("bad.json"), "--out", dir.file("out.csv")};
        const RunResult r = run_program(program, spec, dir);
        EXPECT_EQ(r.status, 1) << c.scene << "\n" << r.err;
        const std::string expected = "orient: " + dir.file("bad.json") + ": " + c.message;
        EXPECT_EQ(r.err.substr(0, expected.size()), expected) << c.scene;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
        EXPECT_EQ(read_file(dir.file("out.csv")), "old\n") << "output touched: " << c.scene;
        EXPECT_EQ(dir.listing().size(), 2u) << "a temporary file was left behind";
    }
}

TEST(AnimateCli, UsageErrors) {
    const std::string scene = scenes + "camera_orbit.json";
    struct Case {
        std::vector<std::string> args;
        int status;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"animate", scene, "--out", "x.txt"}, 2, "orient: --out \"x.txt\": name a .csv or .json"},
        {{"animate", scene, "--format", "xml"}, 2, "orient: --format: unknown format \"xml\""},
        {{"animate", scene, "--euler", "XXY"}, 2, "orient: --euler: unknown Euler sequence"},
        {{"animate", scene, "--fps", "0"}, 2, "orient: --fps: Value 0 not in range"},
        {{"animate", "/nonexistent/scene.json"},
         1,
         "orient: cannot open scene \"/nonexistent/scene.json\": No such file or directory"},
    };
    for (const Case& c : cases) {
        const RunResult r = run(c.args);
        EXPECT_EQ(r.status, c.status) << c.message << "\n" << r.err;
        EXPECT_EQ(r.err.substr(0, c.message.size()), c.message);
        EXPECT_EQ(r.out, "");
    }
}

// With the viewer built (Node.js and npm at build time) --html writes the page; without it,
// --html is a usage error that says why.
TEST(AnimateCli, HtmlWritesThePageOrSaysThisBuildHasNone) {
    TempDir dir;
    RunSpec spec;
    spec.args = {"animate", scenes + "camera_orbit.json", "--html", dir.file("v.html")};
    const RunResult r = run_program(program, spec, dir);
    EXPECT_EQ(r.out, "") << "--html alone writes no samples";
#if ORIENT_CLI_HAS_VIEWER
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string page = read_file(dir.file("v.html"));
    EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u) << page.substr(0, 80);
    EXPECT_NE(page.find("camera_orbit"), std::string::npos) << "the scene's name is in the page";
    EXPECT_EQ(page.find("<script src="), std::string::npos) << "nothing is loaded from outside";
#else
    EXPECT_EQ(r.status, 2) << r.err;
    const std::string message = "orient: --html: this build of orient has no viewer page";
    EXPECT_EQ(r.err.substr(0, message.size()), message);
    EXPECT_EQ(dir.listing().size(), 0u) << "no file written";
#endif
}

TEST(AnimateCli, SvgIsWellFormedAndHoldsThePlots) {
    for (const std::string name : {"camera_orbit", "drone_keys", "coaster_loop", "turntable"}) {
        TempDir dir;
        RunSpec spec;
        spec.args = {"animate", scenes + name + ".json", "--svg", dir.file("p.svg")};
        const RunResult r = run_program(program, spec, dir);
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.out, "") << "--svg alone writes no samples";
        const std::string svg = read_file(dir.file("p.svg"));
        EXPECT_TRUE(is_well_formed_xml(dir.file("p.svg"))) << name;
        EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
        for (const char* part :
             {"<g id=\"view-from-above\">", "<g id=\"view-from-side\">", "<g id=\"angular-speed\">",
              "<g id=\"euler-angles\">", "Path from above", "Path from the side", "Angular speed",
              "Euler angles", "time t (s)", "|omega| (", "angle (deg)", "(scene length units)",
              "body x axis", "</svg>"})
            EXPECT_NE(svg.find(part), std::string::npos) << name << ": no " << part;
        // Each plot draws data: polylines with many points.
        EXPECT_GE(std::count(svg.begin(), svg.end(), '\n'), 100) << name;
    }
    // --svg with --out: both files; a quote in the name is escaped in the SVG.
    TempDir dir;
    write_file(dir.file("q.json"), R"({"name": "a <b> & \"c\""})");
    RunSpec spec;
    spec.args = {"animate", dir.file("q.json"), "--svg",    dir.file("q.svg"),
                 "--out",   dir.file("q.csv"),  "--degrees"};
    const RunResult r = run_program(program, spec, dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(is_well_formed_xml(dir.file("q.svg")));
    EXPECT_NE(read_file(dir.file("q.svg")).find("(deg/s)"), std::string::npos);
    EXPECT_EQ(lines_of(read_file(dir.file("q.csv"))).size(), 32u);
}

} // namespace
