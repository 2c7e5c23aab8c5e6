// tests/cli/cli_test.cpp: the `orient` command-line tool, run as a child process. Its output is
// checked against the library (the same conversion computed here, equal to within 1 ulp, and
// the rotation compared as a rotation with the one the input was made from), against exact
// expected text, and for every bad-input case its status, message and files.
#include "run_orient.hpp"
#include "support/orient_test.hpp"

#include <orient/checked.hpp>
#include <orient/toolkit/nearest_rotation.hpp>

#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#ifndef ORIENT_CLI_PATH
#error "ORIENT_CLI_PATH must name the built orient program (tests/cli/CMakeLists.txt)"
#endif

namespace {

using orient::test::cli::read_file;
using orient::test::cli::run_program;
using orient::test::cli::RunResult;
using orient::test::cli::RunSpec;
using orient::test::cli::TempDir;
using orient::test::cli::write_file;
using Q = orient::Quat<double>;

const std::string program = ORIENT_CLI_PATH;

// Under AddressSanitizer each start of the program costs a quarter of a second: the sanitizer
// build runs fewer cases of the same code (orient::test::sanitized).
using orient::test::sanitized;

// --- Text ------------------------------------------------------------------------------------

std::string shortest(double x) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
}

std::string line_of(const std::vector<double>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (i) s += ' ';
        s += shortest(v[i]);
    }
    return s;
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (;;) {
        const std::size_t p = s.find(sep, start);
        if (p == std::string::npos) {
            parts.push_back(s.substr(start));
            return parts;
        }
        parts.push_back(s.substr(start, p - start));
        start = p + 1;
    }
}

/// The lines of output text, which must end with "\n" (the last, empty part dropped).
std::vector<std::string> lines_of(const std::string& out) {
    EXPECT_TRUE(out.empty() || out.back() == '\n') << "output does not end with a newline";
    std::vector<std::string> lines = split(out, '\n');
    lines.pop_back();
    return lines;
}

double parse_number(const std::string& token) {
    double x = std::nan("");
    const auto r = std::from_chars(token.data(), token.data() + token.size(), x);
    EXPECT_TRUE(r.ec == std::errc() && r.ptr == token.data() + token.size())
        << "not a number: \"" << token << "\"";
    return x;
}

/// The numbers of an output line, checking its format on the way: single spaces, no leading
/// or trailing space, each number the shortest text that reads back as itself.
std::vector<double> numbers_of_line(const std::string& line) {
    std::vector<double> v;
    for (const std::string& token : split(line, ' ')) {
        EXPECT_FALSE(token.empty()) << "empty field (double or edge space) in \"" << line << "\"";
        if (token.empty()) continue;
        const double x = parse_number(token);
        v.push_back(x);
        EXPECT_EQ(token, shortest(x)) << "not the shortest round-trip text in \"" << line << "\"";
    }
    return v;
}

double ulps_apart(double a, double b) {
    if (a == b) return 0;
    double n = 0;
    for (double x = a; x != b && n < 3; ++n)
        x = std::nextafter(x, b);
    return n;
}

// --- The library's side of each REP ---------------------------------------------------------

orient::EulerSequence sequence_of(const std::string& rep) {
    return orient::EulerSequence(rep.substr(6));
}

/// The numbers of rotation q in `rep`, as the library converts (radians). Quaternions keep the
/// sign of q when `raw` (input may have w < 0); otherwise w ≥ 0.
std::vector<double> library_numbers(const std::string& rep, const Q& q0, bool raw = false) {
    const Q q = raw ? q0 : orient::canonical(q0);
    if (rep == "quat") return {q.x, q.y, q.z, q.w};
    if (rep == "quat-wxyz") return {q.w, q.x, q.y, q.z};
    if (rep == "matrix") {
        const auto m = orient::to_mat3(q);
        std::vector<double> v;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                v.push_back(m(r, c));
        return v;
    }
    if (rep == "matrix4") {
        const auto m = orient::to_mat4(q);
        std::vector<double> v;
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c)
                v.push_back(m(r, c));
        return v;
    }
    if (rep == "axis-angle") {
        const auto aa = orient::to_axis_angle(q);
        return {aa.axis.x, aa.axis.y, aa.axis.z, aa.angle};
    }
    if (rep == "rotvec") {
        const auto rv = orient::to_rotation_vector(q);
        return {rv.v.x, rv.v.y, rv.v.z};
    }
    const auto e = orient::to_euler(q, sequence_of(rep)).angles;
    return {e[0], e[1], e[2]};
}

/// The unit quaternion the library reads from numbers in `rep` (validated, radians).
Q library_rotation(const std::string& rep, const std::vector<double>& v) {
    namespace checked = orient::checked;
    if (rep == "quat") return checked::to_quat(Q::from_xyzw(v[0], v[1], v[2], v[3]));
    if (rep == "quat-wxyz") return checked::to_quat(Q::from_wxyz(v[0], v[1], v[2], v[3]));
    if (rep == "matrix")
        return checked::to_quat(
            orient::Mat3<double>::from_rows(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]));
    if (rep == "matrix4") {
        std::array<double, 16> a{};
        std::copy(v.begin(), v.end(), a.begin());
        return checked::to_quat(orient::Mat4<double>::from_rows(a));
    }
    if (rep == "axis-angle")
        return checked::to_quat(orient::AxisAngle<double>{{v[0], v[1], v[2]}, v[3]});
    if (rep == "rotvec")
        return checked::to_quat(orient::RotationVector<double>{{v[0], v[1], v[2]}});
    return checked::to_quat(orient::EulerAngles<double>(sequence_of(rep), v[0], v[1], v[2]));
}

// --- Running it ------------------------------------------------------------------------------

class Cli : public ::testing::Test {
protected:
    RunResult run(std::vector<std::string> args, const std::string& input = "") {
        RunSpec spec;
        spec.args = std::move(args);
        spec.input = input;
        return run_program(program, spec, dir);
    }
    RunResult run(RunSpec spec) { return run_program(program, spec, dir); }

    TempDir dir;
};

std::vector<std::string> convert_args(const std::string& from, const std::string& to,
                                      std::vector<std::string> more = {}) {
    std::vector<std::string> a{"convert", "--from", from, "--to", to};
    a.insert(a.end(), more.begin(), more.end());
    return a;
}

#define EXPECT_EXIT_STATUS(result, want)                                                           \
    do {                                                                                           \
        EXPECT_TRUE((result).exited) << "ended by signal " << (result).signal;                     \
        EXPECT_EQ((result).status, (want)) << "stderr: " << (result).err;                          \
    } while (0)

// --- Every pair against the library ---------------------------------------------------------

// For random rotations, REP to REP: the input is the library's numbers of a random rotation
// (quaternions with either sign, axis-angle with a non-unit axis and an angle outside [0, π]),
// printed exactly; the expected output is the library's conversion of those numbers, and the
// CLI must print it to within 1 ulp per number. The output also rebuilds the rotation the
// input was made from.
class CliPairs : public Cli {
protected:
    static constexpr int n = 12;

    CliPairs() {
        orient::test::RandomQuats random(20240601);
        for (int i = 0; i < n; ++i)
            rotations.push_back(random.next());
    }

    void check_pair(const std::string& from, const std::string& to) {
        SCOPED_TRACE(from + " -> " + to);
        std::string input;
        std::vector<std::vector<double>> inputs;
        for (int i = 0; i < n; ++i) {
            std::vector<double> v = library_numbers(from, rotations[i], true);
            if (from == "axis-angle") { // a non-unit axis, an angle of either sign beyond π
                const double scale = 0.25 + i;
                const bool flip = i % 2 == 1;
                for (int k = 0; k < 3; ++k)
                    v[k] *= flip ? -scale : scale;
                // (−axis, −θ − 2π) is the rotation (axis, θ).
                v[3] = flip ? -v[3] - 2 * orient::pi<double>() : v[3];
            }
            inputs.push_back(v);
            input += line_of(v) + "\n";
        }
        const RunResult r = run(convert_args(from, to), input);
        EXPECT_EXIT_STATUS(r, 0);
        EXPECT_EQ(r.err, "");
        const std::vector<std::string> lines = lines_of(r.out);
        ASSERT_EQ(lines.size(), std::size_t(n));
        for (int i = 0; i < n; ++i) {
            const std::vector<double> got = numbers_of_line(lines[i]);
            const std::vector<double> want = library_numbers(to, library_rotation(from, inputs[i]));
            ASSERT_EQ(got.size(), want.size()) << lines[i];
            for (std::size_t k = 0; k < got.size(); ++k)
                EXPECT_LE(ulps_apart(got[k], want[k]), 1)
                    << "number " << k << " of line " << i << ": " << lines[i];
            EXPECT_SAME_ROTATION(library_rotation(to, got), rotations[i], 32);
        }
    }

    std::vector<Q> rotations;
};

// All 900 pairs of the 30 REPs (six plain ones and euler: with each of the 24 conventions).
// Under the sanitizers, where each start of the program costs a quarter of a second, every
// pair of ten REPs that differ in kind (intrinsic and extrinsic, Tait–Bryan and proper) and
// each other convention in and out of quat: 140 pairs of the same code.
std::vector<std::string> all_reps() {
    std::vector<std::string> reps = {"quat",    "quat-wxyz",  "matrix",
                                     "matrix4", "axis-angle", "rotvec"};
    for (const orient::EulerSequence& s : orient::seq::all)
        reps.push_back("euler:" + s.name());
    return reps;
}

TEST_F(CliPairs, EveryPairOfAllThirtyRepsMatchesTheLibrary) {
    const std::vector<std::string> reps = all_reps();
    ASSERT_EQ(reps.size(), 30u);
    if (!sanitized) {
        for (const std::string& from : reps)
            for (const std::string& to : reps)
                check_pair(from, to);
        return;
    }
    const std::vector<std::string> kinds = {"quat",       "quat-wxyz", "matrix",    "matrix4",
                                            "axis-angle", "rotvec",    "euler:ZYX", "euler:xyz",
                                            "euler:ZXZ",  "euler:yzy"};
    for (const std::string& from : kinds)
        for (const std::string& to : kinds)
            check_pair(from, to);
    for (const std::string& e : reps)
        if (e.starts_with("euler:") && e != "euler:ZYX" && e != "euler:xyz" && e != "euler:ZXZ" &&
            e != "euler:yzy") {
            check_pair(e, "quat");
            check_pair("quat", e);
        }
}

// --- Output format ---------------------------------------------------------------------------

TEST_F(Cli, PrintsShortestRoundTripTextWithSingleSpaces) {
    // Hand-worked: ZYX (90°, 0, 0) is a quarter turn about z: (0, 0, sin 45°, cos 45°).
    RunResult r = run(convert_args("euler:ZYX", "quat", {"--degrees", "90", "0", "0"}));
    EXPECT_EXIT_STATUS(r, 0);
    const Q q =
        orient::to_quat(orient::EulerAngles<double>(orient::seq::ZYX, orient::deg(90.0), 0.0, 0.0));
    EXPECT_EQ(r.out, "0 0 " + shortest(q.z) + " " + shortest(q.w) + "\n");
    EXPECT_EQ(r.out, "0 0 0.7071067811865475 0.7071067811865476\n");

    // Exact values print as short as they are; 1e-300 and 5e-324 (subnormal) round-trip.
    r = run(convert_args("quat", "quat", {"1e-300", "0", "5e-324", "1"}));
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.out, "1e-300 0 5e-324 1\n");
    r = run(convert_args("quat", "quat"), "0 0 0 1\n0.6 0 0 0.8\n");
    EXPECT_EQ(r.out, "0 0 0 1\n0.6 0 0 0.8\n");
    // −0 prints as 0 (the identity at w = −1 flips to w = 1, its −0 components to 0).
    r = run(convert_args("quat", "quat"), "-0 -0 -0 -1\n");
    EXPECT_EQ(r.out, "0 0 0 1\n");
}

TEST_F(Cli, QuaternionsArePrintedWithNonNegativeW) {
    orient::test::RandomQuats random(7);
    std::string input;
    std::vector<Q> qs;
    for (int i = 0; i < 50; ++i) {
        Q q = random.next();
        if (q.w > 0) q = -q;
        qs.push_back(q);
        input += line_of({q.x, q.y, q.z, q.w}) + "\n";
    }
    for (const std::string to : {"quat", "quat-wxyz"}) {
        const RunResult r = run(convert_args("quat", to), input);
        EXPECT_EXIT_STATUS(r, 0);
        const auto lines = lines_of(r.out);
        ASSERT_EQ(lines.size(), qs.size());
        for (std::size_t i = 0; i < qs.size(); ++i) {
            const auto v = numbers_of_line(lines[i]);
            ASSERT_EQ(v.size(), 4u);
            const double w = to == std::string("quat") ? v[3] : v[0];
            EXPECT_GE(w, 0) << lines[i];
            const Q want = orient::normalize(-qs[i]);
            const Q got = to == std::string("quat") ? Q::from_xyzw(v[0], v[1], v[2], v[3])
                                                    : Q::from_wxyz(v[0], v[1], v[2], v[3]);
            EXPECT_EQ(got.x, want.x);
            EXPECT_EQ(got.w, want.w);
        }
    }
    // A 180° turn (w = 0): the first non-zero component is made positive.
    const RunResult r = run(convert_args("quat", "quat", {"--", "-1", "0", "0", "0"}));
    EXPECT_EQ(r.out, "1 0 0 0\n");
}

TEST_F(Cli, PrecisionGivesSignificantDigits) {
    RunResult r =
        run(convert_args("rotvec", "matrix", {"--precision", "6", "0", "0", "1.5707963267948966"}));
    EXPECT_EXIT_STATUS(r, 0);
    const auto m = orient::to_mat3(
        orient::to_quat(orient::RotationVector<double>{{0, 0, 1.5707963267948966}}));
    std::string want;
    for (int i = 0; i < 9; ++i) {
        char buf[32];
        const double x = m(i / 3, i % 3) == 0 ? 0.0 : m(i / 3, i % 3);
        const auto e = std::to_chars(buf, buf + 32, x, std::chars_format::general, 6);
        if (i) want += ' ';
        want.append(buf, e.ptr);
    }
    EXPECT_EQ(r.out, want + "\n");
    EXPECT_EQ(r.out, "2.22045e-16 -1 0 1 2.22045e-16 0 0 0 1\n");
    r = run(convert_args(
        "quat", "euler:ZYX",
        {"--degrees", "--precision", "12", "0", "0", "-0.3826834323650898", "0.9238795325112867"}));
    EXPECT_EQ(r.out, "-45 0 0\n");
    r = run(
        convert_args("quat", "quat",
                     {"--precision", "3", "0", "0", "0.7071067811865475", "0.7071067811865476"}));
    EXPECT_EQ(r.out, "0 0 0.707 0.707\n");
}

// --- Degrees, negative values ----------------------------------------------------------------

TEST_F(Cli, DegreesApplyToEulerAndAxisAngleInAndOut) {
    // Axis-angle in degrees → quaternion: (0, 0, 1) by 90° is (0, 0, sin 45°, cos 45°).
    RunResult r = run(convert_args("axis-angle", "quat", {"--degrees", "0", "0", "2", "90"}));
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.out, "0 0 0.7071067811865475 0.7071067811865476\n");
    // And out: a half turn about x is 180 degrees.
    r = run(convert_args("quat", "axis-angle", {"--degrees", "1", "0", "0", "0"}));
    EXPECT_EQ(r.out, "1 0 0 180\n");
    // Euler in degrees equals the library with deg() and to_degrees().
    r = run(convert_args("euler:zxz", "euler:YXZ", {"--degrees", "30", "40", "50"}));
    EXPECT_EXIT_STATUS(r, 0);
    const Q q = orient::to_quat(orient::EulerAngles<double>(orient::seq::zxz, orient::deg(30.0),
                                                            orient::deg(40.0), orient::deg(50.0)));
    const auto e = orient::to_euler(q, orient::seq::YXZ).angles;
    EXPECT_EQ(r.out, line_of({orient::to_degrees(e[0]), orient::to_degrees(e[1]),
                              orient::to_degrees(e[2])}) +
                         "\n");
    // Without --degrees the same numbers are radians.
    r = run(convert_args("axis-angle", "quat", {"0", "0", "1", "90"}));
    const Q rad = orient::to_quat(orient::AxisAngle<double>{{0, 0, 1}, 90.0});
    EXPECT_EQ(r.out, line_of({rad.x, rad.y, rad.z, rad.w}) + "\n");
}

TEST_F(Cli, RotationVectorsStayRadiansUnderDegrees) {
    const RunResult r = run(convert_args("rotvec", "rotvec", {"--degrees", "0", "0", "1.5"}));
    EXPECT_EQ(r.out, "0 0 1.5\n");
}

TEST_F(Cli, NegativeNumbersAreValuesNotOptions) {
    const Q want = orient::to_quat(orient::EulerAngles<double>(
        orient::seq::ZYX, orient::deg(-45.0), orient::deg(-0.5), orient::deg(-1e-3)));
    const std::string expected = line_of({want.x, want.y, want.z, want.w}) + "\n";
    RunResult r = run(convert_args("euler:ZYX", "quat", {"--degrees", "-45", "-.5", "-1e-3"}));
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.out, expected);
    r = run(convert_args("euler:ZYX", "quat", {"--degrees", "--", "-45", "-0.5", "-0.001"}));
    EXPECT_EQ(r.out, expected);
    // Values may come before the options, and with commas.
    r = run(
        {"convert", "-45,", "-.5,", "-1e-3", "--from", "euler:ZYX", "--degrees", "--to", "quat"});
    EXPECT_EQ(r.out, expected);
}

// --- Input syntax ----------------------------------------------------------------------------

TEST_F(Cli, SkipsCommentsAndBlankLinesReadsCommasAndCrlf) {
    const std::string input = "# x y z w\r\n"
                              "\r\n"
                              "   \t\n"
                              "0,0,0,1\r\n"
                              "  # an indented comment\n"
                              "0.6, 0, 0, 0.8\r\n"
                              "\t0 ,0.8,\t0 , 0.6 \n"
                              "+0 0 +.6 0.8\n";
    const RunResult r = run(convert_args("quat", "quat-wxyz"), input);
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(r.out, "1 0 0 0\n0.8 0.6 0 0\n0.6 0 0.8 0\n0.8 0 0 0.6\n");
}

TEST_F(Cli, ReadsALastLineWithoutNewlineAndSkipsAByteOrderMark) {
    RunResult r = run(convert_args("quat", "quat"), "\xEF\xBB\xBF"
                                                    "0 0 0 1\n0.6 0 0 0.8");
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.out, "0 0 0 1\n0.6 0 0 0.8\n");
    r = run(convert_args("quat", "quat"), "0.6 0 0 0.8\r");
    EXPECT_EQ(r.out, "0.6 0 0 0.8\n");
    r = run(convert_args("quat", "quat"), "");
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.out, "");
}

TEST_F(Cli, ReadsInputFileAndMatrix4IgnoresTranslation) {
    write_file(dir.file("in.txt"), "1 0 0 5\n0 0 -1 6\n0 1 0 7\n0 0 0 1\n");
    // Not one line: four lines of 4 numbers are four bad rotations; the first is reported.
    RunResult r = run(convert_args("matrix4", "quat", {"--input", dir.file("in.txt")}));
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_EQ(r.err.rfind("orient: line 1: expected 16 numbers", 0), 0u) << r.err;
    write_file(dir.file("in.txt"), "1 0 0 5 0 0 -1 6 0 1 0 7 0 0 0 1\n");
    r = run(convert_args("matrix4", "axis-angle", {"--degrees", "--input", dir.file("in.txt")}));
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.out, "1 0 0 90\n"); // a quarter turn about x, translation dropped
}

// --- Gimbal lock -----------------------------------------------------------------------------

TEST_F(Cli, GimbalLockIsANoteOrWithStrictAnError) {
    // ZYX with pitch 90°: only yaw − roll is determined; the output puts it all in yaw.
    const std::string input = "0 0 0.3826834323650898 0.9238795325112867\n" // 45° about z
                              "0 0.7071067811865476 0 0.7071067811865476\n" // pitch 90°
                              "0 0 0 1\n";
    RunResult r = run(convert_args("quat", "euler:ZYX", {"--degrees"}), input);
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.err, "orient: line 2: gimbal lock\n");
    const auto lines = lines_of(r.out);
    ASSERT_EQ(lines.size(), 3u);
    const auto locked = numbers_of_line(lines[1]);
    ASSERT_EQ(locked.size(), 3u);
    EXPECT_EQ(locked[2], 0); // the third angle is 0 at lock
    EXPECT_NEAR(locked[1], 90, 1e-12);
    const Q back = orient::to_quat(orient::EulerAngles<double>(
        orient::seq::ZYX, orient::deg(locked[0]), orient::deg(locked[1]), 0.0));
    EXPECT_SAME_ROTATION(back, Q::from_xyzw(0, 0.7071067811865476, 0, 0.7071067811865476), 8);

    r = run(convert_args("quat", "euler:ZYX", {"--degrees", "--strict"}), input);
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_EQ(r.out, lines[0] + "\n"); // the lines before the bad one
    EXPECT_EQ(r.err.rfind("orient: line 2: gimbal lock in euler:ZYX", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("\"0 0.7071067811865476 0 0.7071067811865476\""), std::string::npos);

    // Proper Euler sequences lock at the identity; the VALUEs are named "values".
    r = run(convert_args("quat", "euler:ZXZ", {"0", "0", "0", "1"}));
    EXPECT_EQ(r.out, "0 0 0\n");
    EXPECT_EQ(r.err, "orient: values: gimbal lock\n");
}

// --- Bad input -------------------------------------------------------------------------------

struct BadCase {
    std::string from;
    std::vector<std::string> options;
    std::string bad_line;
    std::string message; // what stderr must contain after "orient: line 2: "
};

// Each bad line comes second, after a good one: status 1; the message names the line and
// quotes it; standard output holds the first line's output only; an --output file that existed
// keeps its content, and no temporary file is left beside it.
TEST_F(Cli, BadDataStopsWithTheLineNumberAndLeavesOutputFilesAlone) {
    const std::vector<BadCase> cases = {
        {"quat", {}, "0 0 x 1", "\"x\" is not a number"},
        {"quat", {}, "0 0 0.5.1 1", "\"0.5.1\" is not a number"},
        {"quat", {}, "0 0 0x1 1", "\"0x1\" is not a number"},
        {"quat", {}, "0 0 1", "expected 4 numbers (quat: x y z w), found 3"},
        {"quat", {}, "0 0 0 1 0", "expected 4 numbers (quat: x y z w), found 5"},
        {"matrix", {}, "1 0 0 0 1 0 0 0", "expected 9 numbers (matrix"},
        {"quat", {}, "nan 0 0 1", "\"nan\" is not finite"},
        {"quat", {}, "0 -inf 0 1", "\"-inf\" is not finite"},
        {"quat", {"--normalize"}, "0 0 0 infinity", "\"infinity\" is not finite"},
        {"rotvec", {}, "1e999 0 0", "\"1e999\" is out of the range of double"},
        {"quat", {}, "0,,0 0 1", "an empty field between two commas"},
        {"quat", {}, "0 0 0 1,", "a comma after the last number"},
        {"quat", {}, ", 0 0 0 1", "a comma before the first number"},
        {"quat", {}, "0 0 0 1.1", "quaternion has norm 1.1, not 1 within 1e-06"},
        {"quat-wxyz", {}, "2 0 0 0", "quaternion has norm 2, not 1 within 1e-06"},
        {"quat", {}, "0 0 0 0", "a zero quaternion is not a rotation"},
        {"quat", {"--normalize"}, "0 0 0 0", "a zero quaternion is not a rotation"},
        {"matrix", {}, "1 0 0 0 1 0 0 0 1.1", "matrix is not a rotation"},
        {"matrix", {}, "1 0 0 0 1 0 0 0 -1", "it is a reflection"},
        {"matrix", {"--orthonormalize"}, "1 0 0 0 1 0 0 0 -1", "it is a reflection"},
        {"matrix", {"--orthonormalize"}, "1 0 0 0 1 0 0 0 0", "singular"},
        {"matrix4", {}, "1 0 0 0 0 1 0 0 0 0 1 0 0 0 1 1", "bottom row 0 0 1 1"},
        {"matrix4", {}, "1 0 0 0 0 1 0 0 0 0 1.1 0 0 0 0 1", "matrix is not a rotation"},
        {"axis-angle", {}, "0 0 0 0.5", "axis 0 0 0 with angle 0.5"},
        {"axis-angle", {"--degrees"}, "0 0 0 30", "axis 0 0 0 with angle 30"},
    };
    for (const BadCase& c : cases) {
        SCOPED_TRACE(c.from + ": " + c.bad_line);
        const std::string good = c.from == "quat"        ? "0 0 0 1"
                                 : c.from == "quat-wxyz" ? "1 0 0 0"
                                 : c.from == "matrix"    ? "1 0 0 0 1 0 0 0 1"
                                 : c.from == "matrix4"   ? "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1"
                                 : c.from == "rotvec"    ? "0 0 0"
                                                         : "1 0 0 0";
        const std::string input = good + "\n" + c.bad_line + "\n0 0 0 1\n";
        std::vector<std::string> options = c.options;
        RunResult r = run(convert_args(c.from, "quat", options), input);
        EXPECT_EXIT_STATUS(r, 1);
        EXPECT_EQ(r.out, "0 0 0 1\n");
        const std::string prefix = "orient: line 2: ";
        EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("\"" + c.bad_line + "\""), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;

        // With --output: the existing file is kept as it was, nothing else is left behind.
        write_file(dir.file("out.txt"), "precious\n");
        options.insert(options.end(), {"--output", dir.file("out.txt")});
        r = run(convert_args(c.from, "quat", options), input);
        EXPECT_EXIT_STATUS(r, 1);
        EXPECT_EQ(r.out, "");
        EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
        EXPECT_EQ(read_file(dir.file("out.txt")), "precious\n");
        EXPECT_EQ(dir.listing(), std::vector<std::string>{"out.txt"});
        // A new file is not created.
        if (sanitized && &c != &cases.front()) continue;
        ::unlink(dir.file("out.txt").c_str());
        r = run(convert_args(c.from, "quat", options), input);
        EXPECT_EXIT_STATUS(r, 1);
        EXPECT_TRUE(dir.listing().empty());
    }
}

TEST_F(Cli, BadCommandLineValuesAreNamedValues) {
    const RunResult r = run(convert_args("quat", "quat", {"1", "2", "3", "4"}));
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "orient: values: quaternion has norm 5.477225575051661, not 1 within 1e-06 "
                     "(--normalize accepts it): \"1 2 3 4\"\n");
}

TEST_F(Cli, MessagesEscapeControlBytesAndCutLongLines) {
    RunResult r = run(convert_args("quat", "quat"), "0 0 0 \x01\n");
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_NE(r.err.find("\"0 0 0 \\x01\""), std::string::npos) << r.err;
    r = run(convert_args("quat", "quat"), std::string(1000, '7') + "\n");
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_NE(r.err.find("...\""), std::string::npos) << r.err;
    EXPECT_LT(r.err.size(), 700u);
}

TEST_F(Cli, NormalizeAndOrthonormalizeAcceptWhatTheyName) {
    RunResult r = run(convert_args("quat", "quat", {"--normalize", "0", "0", "0", "2"}));
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.out, "0 0 0 1\n");
    r = run(convert_args("quat-wxyz", "quat", {"--normalize", "4", "0", "0", "3"}));
    EXPECT_EQ(r.out, "0 0 0.6 0.8\n");
    // Within 1e-6 the norm is accepted without --normalize.
    r = run(convert_args("quat", "quat", {"0", "0", "0", "1.0000005"}));
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.out, "0 0 0 1\n");

    // A scaled, slightly skewed matrix: its nearest rotation, as orient::nearest_rotation.
    const std::vector<double> m = {2, 0.01, 0, 0, 2, 0, 0, 0, 2};
    r = run(convert_args("matrix", "quat", {"--orthonormalize", line_of(m)}));
    EXPECT_EXIT_STATUS(r, 0);
    const Q want = orient::canonical(orient::nearest_rotation_quat(
        orient::Mat3<double>::from_rows(2, 0.01, 0, 0, 2, 0, 0, 0, 2)));
    EXPECT_EQ(r.out, line_of({want.x, want.y, want.z, want.w}) + "\n");
    // Zero axis with zero angle is the identity.
    r = run(convert_args("axis-angle", "quat", {"0", "0", "0", "0"}));
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.out, "0 0 0 1\n");
}

TEST_F(Cli, BadUsageExitsWithStatus2) {
    struct Usage {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Usage> cases = {
        {convert_args("qaut", "quat", {"0", "0", "0", "1"}),
         "--from: unknown representation \"qaut\""},
        {convert_args("quat", "euler:ZZY"), "--to: unknown Euler sequence \"ZZY\""},
        {convert_args("quat", "euler:ZY"), "--to: unknown Euler sequence \"ZY\""},
        {convert_args("quat", "euler:ZyX"), "unknown Euler sequence"},
        {convert_args("quat", "euler"), "unknown representation \"euler\""},
        {convert_args("quat", "quat", {"--bogus"}), "--bogus"},
        {convert_args("quat", "quat", {"--precision", "0"}), "--precision"},
        {convert_args("quat", "quat", {"--precision", "18"}), "--precision"},
        {convert_args("quat", "quat", {"--input", "x", "0", "0", "0", "1"}), "not both"},
        {{"convert", "--to", "quat"}, "--from is required"},
        {{}, "subcommand"},
        {{"rotate"}, "unknown subcommand \"rotate\""},
    };
    for (const Usage& u : cases) {
        SCOPED_TRACE(::testing::PrintToString(u.args));
        const RunResult r = run(u.args);
        EXPECT_EXIT_STATUS(r, 2);
        EXPECT_EQ(r.out, "");
        EXPECT_EQ(r.err.rfind("orient: ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find(u.message), std::string::npos) << r.err;
    }
}

// --- Files and streams -----------------------------------------------------------------------

TEST_F(Cli, OutputFileIsReplacedWholeKeepingItsMode) {
    write_file(dir.file("out.txt"), "old content\n");
    ASSERT_EQ(::chmod(dir.file("out.txt").c_str(), 0640), 0);
    RunResult r = run(convert_args("quat", "quat", {"--output", dir.file("out.txt")}),
                      "0 0 0 1\n0.6 0 0 0.8\n");
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(read_file(dir.file("out.txt")), "0 0 0 1\n0.6 0 0 0.8\n");
    struct stat st {};
    ASSERT_EQ(::stat(dir.file("out.txt").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0640u);
    EXPECT_EQ(dir.listing(), std::vector<std::string>{"out.txt"});

    // The input file may be the output file.
    r = run(convert_args("quat", "quat-wxyz",
                         {"--input", dir.file("out.txt"), "--output", dir.file("out.txt")}));
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(read_file(dir.file("out.txt")), "1 0 0 0\n0.8 0.6 0 0\n");

    // A missing input: status 1, the output untouched.
    r = run(convert_args("quat", "quat",
                         {"--input", dir.file("missing.txt"), "--output", dir.file("out.txt")}));
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_EQ(r.err, "orient: cannot open input \"" + dir.file("missing.txt") +
                         "\": No such file or directory\n");
    EXPECT_EQ(read_file(dir.file("out.txt")), "1 0 0 0\n0.8 0.6 0 0\n");
    EXPECT_EQ(dir.listing(), std::vector<std::string>{"out.txt"});
}

TEST_F(Cli, OutputThroughASymlinkReplacesTheFileItNames) {
    write_file(dir.file("target.txt"), "old\n");
    ASSERT_EQ(::symlink("target.txt", dir.file("link.txt").c_str()), 0);
    const RunResult r =
        run(convert_args("quat", "quat", {"--output", dir.file("link.txt"), "0", "0", "0", "1"}));
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(read_file(dir.file("target.txt")), "0 0 0 1\n");
    struct stat st {};
    ASSERT_EQ(::lstat(dir.file("link.txt").c_str(), &st), 0);
    EXPECT_TRUE(S_ISLNK(st.st_mode));
}

// Each answer is flushed before orient waits for more input: a program (or a person at a
// terminal) can send a line and read its answer.
TEST_F(Cli, AnswersEachLineBeforeWaitingForTheNext) {
    orient::test::cli::Conversation c(program, convert_args("quat-wxyz", "quat"));
    c.send("1 0 0 0\n");
    EXPECT_EQ(c.receive_line(), "0 0 0 1");
    c.send("0.8 0.6 0 0\n");
    EXPECT_EQ(c.receive_line(), "0.6 0 0 0.8");
    EXPECT_EQ(c.finish(), 0);
}

TEST_F(Cli, WriteErrorIsReported) {
    RunSpec spec;
    spec.args = convert_args("quat", "quat", {"0", "0", "0", "1"});
    spec.stdout_path = "/dev/full";
    RunResult r = run(spec);
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_EQ(r.err, "orient: cannot write output: No space left on device\n");
    r = run(convert_args("quat", "quat", {"--output", "/dev/full", "0", "0", "0", "1"}));
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_EQ(r.err, "orient: cannot write output: No space left on device\n");
}

std::string many_lines(std::size_t n) {
    std::string s;
    s.reserve(n * 16);
    for (std::size_t i = 0; i < n; ++i)
        s += i % 2 ? "0.6 0 0 0.8\n" : "0.5 0.5 0.5 0.5\n";
    return s;
}

TEST_F(Cli, ClosedPipeEndsQuietlyWithStatus0) {
    write_file(dir.file("in.txt"), many_lines(200000));
    RunSpec spec;
    spec.args = convert_args("quat", "euler:ZYX", {"--input", dir.file("in.txt")});
    spec.stdout_closed_pipe = true;
    const RunResult r = run(spec);
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.err, "");
}

TEST_F(Cli, HeadOneThroughAShell) {
    if (::access("/bin/bash", X_OK) != 0) GTEST_SKIP() << "no /bin/bash";
    write_file(dir.file("in.txt"), many_lines(200000));
    RunSpec spec;
    spec.args = {"-c",
                 "\"$0\" convert --from quat --to quat --input \"$1\" | head -1; "
                 "echo \"status ${PIPESTATUS[0]}\"",
                 program, dir.file("in.txt")};
    const RunResult shell = run_program("/bin/bash", spec, dir);
    EXPECT_EQ(shell.out, "0.5 0.5 0.5 0.5\nstatus 0\n");
    EXPECT_EQ(shell.err, "");
}

// A million lines stream through in bounded memory: the peak resident memory of the child is
// the same (within 8 MiB) for a million lines (16 MB in, 16 MB out; a quarter of that with
// sanitizers) as for a thousand.
TEST_F(Cli, MillionLinesStreamInBoundedMemory) {
    const std::size_t n = sanitized ? 250000 : 1000000;
    write_file(dir.file("big.txt"), many_lines(n));
    write_file(dir.file("small.txt"), many_lines(1000));
    RunSpec spec;
    spec.args = convert_args("quat", "quat", {"--input", dir.file("big.txt")});
    spec.stdout_path = dir.file("big.out");
    const RunResult big = run(spec);
    EXPECT_EXIT_STATUS(big, 0);
    spec.args = convert_args("quat", "quat", {"--input", dir.file("small.txt")});
    spec.stdout_path = dir.file("small.out");
    const RunResult small = run(spec);
    EXPECT_EXIT_STATUS(small, 0);
    const std::string out = read_file(dir.file("big.out"));
    EXPECT_EQ(out.size(), read_file(dir.file("big.txt")).size());
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), std::ptrdiff_t(n));
    EXPECT_EQ(out.substr(0, 28), "0.5 0.5 0.5 0.5\n0.6 0 0 0.8\n");
    // Half the input's size (a program holding the input or output would exceed it), at most
    // 8 MiB.
    const long bound_kb = std::min<long>(8 * 1024, long(n * 16 / 2 / 1024));
    EXPECT_LT(big.max_rss_kb - small.max_rss_kb, bound_kb)
        << "peak memory " << big.max_rss_kb << " KiB for a million lines, " << small.max_rss_kb
        << " KiB for a thousand (bound " << bound_kb << " KiB)";
}

// --- Help ------------------------------------------------------------------------------------

TEST_F(Cli, EverySubcommandHasHelpWithExamples) {
    RunResult r = run({"--help"});
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_NE(r.out.find("Usage: orient"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("convert"), std::string::npos);
    EXPECT_NE(r.out.find("Examples:"), std::string::npos);
    for (const std::string sub : {"convert"}) {
        for (const std::string flag : {"--help", "-h"}) {
            r = run({sub, flag});
            EXPECT_EXIT_STATUS(r, 0);
            EXPECT_NE(r.out.find("Usage: orient " + sub), std::string::npos) << r.out;
            EXPECT_NE(r.out.find("Examples:"), std::string::npos) << r.out;
        }
    }
    // The convert help names every option and every REP.
    r = run({"convert", "--help"});
    for (const std::string word :
         {"--from", "--to", "--degrees", "--input", "--output", "--precision", "--normalize",
          "--orthonormalize", "--strict", "quat-wxyz", "matrix4", "axis-angle", "rotvec",
          "euler:SEQ", "intrinsic", "extrinsic", "Exit status"})
        EXPECT_NE(r.out.find(word), std::string::npos) << word;
    // Help works even when the rest of the command line is incomplete.
    r = run({"convert", "--from", "quat", "--help"});
    EXPECT_EXIT_STATUS(r, 0);
}

TEST_F(Cli, VersionIsTheProjectVersion) {
    const RunResult r = run({"--version"});
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.out, std::string("orient ") + ORIENT_CLI_VERSION + "\n");
}

} // namespace
