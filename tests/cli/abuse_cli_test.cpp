// tests/cli/abuse_cli_test.cpp: the `orient` tool under abuse (issue 7). Hostile input of every
// kind: empty input, a 100 MB line, a line of a million numbers, binary garbage, NUL bytes,
// invalid UTF-8, terminal escapes, CRLF and CR line ends, numbers such as 1e999, -0, 0x1p3, nan,
// inf, a comma-decimal locale, a missing final newline, unwritable and full outputs, standard
// output closed early or missing, and scene files that are valid JSON but nonsense. Each must
// give one clear line of message (valid UTF-8, no control bytes: hostile bytes are shown as
// \xNN) and the documented exit status (docs/cli.md: 0 done, 1 bad data or a read/write error,
// 2 bad usage); memory stays bounded (peak resident memory of the child, from wait4); an
// existing output file is never damaged. (tests/cli/cli_test.cpp has the ordinary bad-data
// table, /dev/full and the closed pipe of `convert`; this file does not repeat them.)
//
// Small hostile files are committed in tests/data/abuse/; the big ones are made here, at run
// time, in the build directory (ORIENT_ABUSE_WORK_DIR).
#include "run_orient.hpp"
#include "support/orient_test.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#ifndef ORIENT_CLI_PATH
#error "ORIENT_CLI_PATH must name the built orient program (tests/cli/CMakeLists.txt)"
#endif
#ifndef ORIENT_ABUSE_DATA_DIR
#error "ORIENT_ABUSE_DATA_DIR must name tests/data/abuse (tests/cli/CMakeLists.txt)"
#endif
#ifndef ORIENT_ABUSE_WORK_DIR
#error "ORIENT_ABUSE_WORK_DIR must name a directory for generated files (the build directory)"
#endif

namespace {

using orient::test::sanitized;
using orient::test::cli::read_file;
using orient::test::cli::run_program;
using orient::test::cli::RunResult;
using orient::test::cli::RunSpec;
using orient::test::cli::TempDir;
using orient::test::cli::write_file;

const std::string program = ORIENT_CLI_PATH;
const std::string data_dir = ORIENT_ABUSE_DATA_DIR;

std::string data(const std::string& name) {
    return data_dir + "/" + name;
}

/// Whether s is well-formed UTF-8 (no overlong forms, surrogates or values above U+10FFFF).
bool is_utf8(const std::string& s) {
    std::size_t i = 0;
    while (i < s.size()) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        std::size_t n = 0;
        unsigned char lo = 0x80, hi = 0xbf;
        if (c < 0x80)
            n = 1;
        else if (c >= 0xc2 && c <= 0xdf)
            n = 2;
        else if (c >= 0xe0 && c <= 0xef)
            n = 3, lo = c == 0xe0 ? 0xa0 : 0x80, hi = c == 0xed ? 0x9f : 0xbf;
        else if (c >= 0xf0 && c <= 0xf4)
            n = 4, lo = c == 0xf0 ? 0x90 : 0x80, hi = c == 0xf4 ? 0x8f : 0xbf;
        else
            return false;
        if (i + n > s.size()) return false;
        for (std::size_t k = 1; k < n; ++k) {
            const unsigned char b = static_cast<unsigned char>(s[i + k]);
            if (k == 1 ? (b < lo || b > hi) : (b < 0x80 || b > 0xbf)) return false;
        }
        i += n;
    }
    return true;
}

/// A clear message: exactly one line, starting "orient: ", valid UTF-8, no control bytes.
#define EXPECT_ONE_CLEAN_LINE(err)                                                                 \
    do {                                                                                           \
        const std::string e_ = (err);                                                              \
        EXPECT_EQ(e_.rfind("orient: ", 0), 0u) << e_;                                              \
        ASSERT_FALSE(e_.empty());                                                                  \
        EXPECT_EQ(e_.back(), '\n') << e_;                                                          \
        EXPECT_EQ(std::count(e_.begin(), e_.end(), '\n'), 1) << e_;                                \
        EXPECT_TRUE(is_utf8(e_)) << e_;                                                            \
        EXPECT_TRUE(std::none_of(e_.begin(), e_.end() - 1, [](char c) {                            \
            const auto u = static_cast<unsigned char>(c);                                          \
            return u < 0x20 || u == 0x7f;                                                          \
        })) << e_;                                                                                 \
        EXPECT_LT(e_.size(), 1200u) << "a message, not a dump";                                    \
    } while (0)

#define EXPECT_EXIT_STATUS(result, want)                                                           \
    do {                                                                                           \
        EXPECT_TRUE((result).exited) << "ended by signal " << (result).signal;                     \
        EXPECT_EQ((result).status, (want)) << "stderr: " << (result).err;                          \
    } while (0)

/// Generated files go to the build directory (TMPDIR for TempDir), not /tmp.
class Abuse : public ::testing::Test {
protected:
    static void SetUpTestSuite() { ::setenv("TMPDIR", ORIENT_ABUSE_WORK_DIR, 1); }

    RunResult run(std::vector<std::string> args, const std::string& input = "") {
        RunSpec spec;
        spec.args = std::move(args);
        spec.input = input;
        return run_program(program, spec, dir);
    }
    RunResult run(RunSpec spec) { return run_program(program, spec, dir); }
    RunResult run_with_stdin_file(std::vector<std::string> args, const std::string& path) {
        RunSpec spec;
        spec.args = std::move(args);
        spec.stdin_path = path;
        return run(spec);
    }
    /// The peak memory of a run that does nothing much (the baseline of the memory checks).
    long baseline_kb() {
        const RunResult r = run({"convert", "--from", "quat", "--to", "quat"}, "0 0 0 1\n");
        EXPECT_EXIT_STATUS(r, 0);
        return r.max_rss_kb;
    }

    TempDir dir;
};

std::vector<std::string> convert_quat(std::vector<std::string> more = {}) {
    std::vector<std::string> a{"convert", "--from", "quat", "--to", "quat"};
    a.insert(a.end(), more.begin(), more.end());
    return a;
}

// --- Empty input ------------------------------------------------------------------------------

TEST_F(Abuse, EmptyInputIsNothingToConvertButNoKeysOrSceneIsAnError) {
    for (const std::string input : {"", "\n", "\r\n", "   \t\r\n\n", "# only a comment",
                                    "\xEF\xBB\xBF", "\xEF\xBB\xBF\n# x\n"}) {
        const RunResult r = run(convert_quat(), input);
        EXPECT_EXIT_STATUS(r, 0);
        EXPECT_EQ(r.out, "");
        EXPECT_EQ(r.err, "");
    }
    RunResult r = run({"interpolate", "--from", "quat", "--method", "slerp", "--samples", "3"}, "");
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_EQ(r.err, "orient: interpolation needs at least 2 keys, the input has none\n");
    r = run({"animate", data("scene_empty.json")});
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_ONE_CLEAN_LINE(r.err);
    EXPECT_NE(r.err.find("scene_empty.json: JSON syntax error at line 1, column 1"),
              std::string::npos)
        << r.err;
    // An empty --input file and /dev/null as input.
    write_file(dir.file("empty.txt"), "");
    r = run(convert_quat({"--input", dir.file("empty.txt")}));
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.out, "");
    r = run(convert_quat({"--input", "/dev/null"}));
    EXPECT_EXIT_STATUS(r, 0);
    // A directory as input: a read error, named.
    r = run(convert_quat({"--input", dir.path()}));
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_EQ(r.err, "orient: cannot read input \"" + dir.path() + "\": Is a directory\n");
    // No standard input at all (descriptor 0 closed).
    RunSpec spec;
    spec.args = convert_quat();
    spec.stdin_closed = true;
    r = run(spec);
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_EQ(r.err, "orient: cannot read standard input: Bad file descriptor\n");
}

// --- Huge lines -------------------------------------------------------------------------------

/// A file of `size` bytes: one line of "0 " repeated (a comment if `comment`), after `before`.
std::string make_long_line_file(const TempDir& dir, const std::string& name, std::size_t size,
                                const std::string& before = "", bool comment = false) {
    const std::string path = dir.file(name);
    std::FILE* f = std::fopen(path.c_str(), "wb");
    EXPECT_NE(f, nullptr);
    std::fwrite(before.data(), 1, before.size(), f);
    std::string chunk;
    for (int i = 0; i < 32768; ++i)
        chunk += "0 ";
    if (comment) chunk[0] = '#';
    std::size_t written = 0;
    while (written < size) {
        const std::size_t n = std::min(chunk.size(), size - written);
        std::fwrite(chunk.data(), 1, n, f);
        written += n;
        if (comment) chunk[0] = '0';
    }
    std::fputc('\n', f);
    std::fclose(f);
    return path;
}

// A 100 MB line is refused after 16 MiB (docs/cli.md: "a longer line is an error"), with the
// lines before it converted, in bounded memory, for convert and interpolate, and when the line is
// a comment.
TEST_F(Abuse, AHundredMegabyteLineIsRefusedInBoundedMemory) {
    const std::size_t size = 100u << 20;
    const std::string path = make_long_line_file(dir, "long.txt", size, "0 0 0 1\n# c\n");
    const long base = baseline_kb();
    RunResult r = run_with_stdin_file(convert_quat(), path);
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_EQ(r.out, "0 0 0 1\n");
    EXPECT_EQ(r.err, "orient: line 3 is longer than 16777216 bytes\n");
    // 16 MiB of buffer (and, with sanitizers, the smaller buffers it grew from in quarantine).
    EXPECT_LT(r.max_rss_kb - base, 48 * 1024) << "peak " << r.max_rss_kb << " KiB";

    // Into an existing --output file: left as it was.
    write_file(dir.file("out.txt"), "precious\n");
    r = run(convert_quat({"--input", path, "--output", dir.file("out.txt")}));
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_EQ(read_file(dir.file("out.txt")), "precious\n");

    r = run(
        {"interpolate", "--from", "quat", "--method", "slerp", "--samples", "3", "--input", path});
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "orient: line 3 is longer than 16777216 bytes\n");
    EXPECT_LT(r.max_rss_kb - base, 48 * 1024);

    const std::string comment = make_long_line_file(dir, "comment.txt", size, "", true);
    r = run_with_stdin_file(convert_quat(), comment);
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_EQ(r.err, "orient: line 1 is longer than 16777216 bytes\n");
    ::unlink(path.c_str());
    ::unlink(comment.c_str());

    // A line just under the limit is read: 12 MB of blanks after the numbers.
    const std::string blanks = dir.file("blanks.txt");
    write_file(blanks, "0 0 0.6 0.8" + std::string(12u << 20, ' ') + "\n");
    r = run_with_stdin_file(convert_quat(), blanks);
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.out, "0 0 0.6 0.8\n");
}

// A line of a million numbers: "expected 4 numbers, found 1000000", the line quoted only in
// part, memory bounded.
TEST_F(Abuse, ALineOfAMillionNumbersIsOneClearMessage) {
    std::string line;
    line.reserve(2000000);
    for (int i = 0; i < 1000000; ++i)
        line += i == 0 ? "0" : (i % 2 ? ",1" : " 0");
    write_file(dir.file("million.txt"), line + "\n");
    const long base = baseline_kb();
    RunResult r = run_with_stdin_file(convert_quat(), dir.file("million.txt"));
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_ONE_CLEAN_LINE(r.err);
    EXPECT_EQ(r.err.rfind("orient: line 1: expected 4 numbers (quat: x y z w), found 1000000: "
                          "\"0,1 0,1 0,1",
                          0),
              0u)
        << r.err.substr(0, 200);
    EXPECT_NE(r.err.find("...\"\n"), std::string::npos);
    EXPECT_LT(r.max_rss_kb - base, 16 * 1024);
    r = run({"interpolate", "--from", "quat", "--times", "--method", "slerp", "--samples", "2",
             "--input", dir.file("million.txt")});
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_ONE_CLEAN_LINE(r.err);
    EXPECT_NE(r.err.find("line 1: expected 5 numbers (time, then quat: x y z w), found 1000000"),
              std::string::npos)
        << r.err.substr(0, 200);
}

// A million key lines for interpolate: read and interpolated, memory proportional to the keys,
// none for the samples (they stream). SQUAD keeps per key its time, key and control point and,
// per interval, the two slerp pieces precomputed for sampling speed (track/slerp_piece.hpp):
// about 480 bytes per key measured in release (it was under 300 before the precomputation).
TEST_F(Abuse, AMillionKeysInterpolateInMemoryProportionalToTheKeys) {
    const std::size_t n = sanitized ? 200000 : 1000000;
    std::string keys;
    keys.reserve(n * 24);
    for (std::size_t i = 0; i < n; ++i)
        keys += std::to_string(i) + (i % 2 ? " 0 0 0.6 0.8\n" : " 0 0 0 1\n");
    write_file(dir.file("keys.txt"), keys);
    const long base = baseline_kb();
    RunSpec spec;
    spec.args = {"interpolate", "--from",    "quat", "--times", "--method",
                 "squad",       "--samples", "5",    "--input", dir.file("keys.txt")};
    const RunResult r = run(spec);
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 5);
    EXPECT_EQ(r.out.substr(0, 10), "0 0 0 0 1\n");
    const long per_key_bytes = (r.max_rss_kb - base) * 1024 / long(n);
    EXPECT_LT(per_key_bytes, sanitized ? 1500 : 640) << "peak " << r.max_rss_kb << " KiB";
}

// --- Bytes that are not text ------------------------------------------------------------------

TEST_F(Abuse, BinaryGarbageNulBytesAndInvalidUtf8GetOneCleanLine) {
    // Binary garbage: the first line that is not blank fails, whatever it holds.
    RunResult r = run_with_stdin_file(convert_quat(), data("garbage.bin"));
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_ONE_CLEAN_LINE(r.err);
    EXPECT_EQ(r.out, "");
    for (const std::string to : {"euler:ZYX", "matrix"}) {
        r = run_with_stdin_file({"convert", "--from", "matrix", "--to", to}, data("garbage.bin"));
        EXPECT_EXIT_STATUS(r, 1);
        EXPECT_ONE_CLEAN_LINE(r.err);
    }
    r = run({"interpolate", "--from", "quat", "--method", "slerp", "--samples", "3", "--input",
             data("garbage.bin")});
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_ONE_CLEAN_LINE(r.err);
    r = run({"animate", data("garbage.bin")});
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_ONE_CLEAN_LINE(r.err);

    // NUL bytes: shown as \x00, in the token and in the line (the message is not cut at the NUL).
    r = run_with_stdin_file(convert_quat(), data("nul_bytes.txt"));
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_EQ(r.out, "0 0 0 1\n");
    EXPECT_EQ(r.err, "orient: line 2: \"0\\x000\" is not a number: \"0 0\\x000 1\"\n");
    r = run(convert_quat(), std::string(5000, '\0'));
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_ONE_CLEAN_LINE(r.err);

    // Invalid UTF-8 (a UTF-8 comment before it is fine): the bytes shown as \xNN.
    r = run_with_stdin_file(convert_quat(), data("invalid_utf8.txt"));
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_EQ(r.out, "0 0 0 1\n");
    EXPECT_EQ(r.err, "orient: line 3: \"\\xff\\xfe\\xc0\\xaf\" is not a number: "
                     "\"\\xff\\xfe\\xc0\\xaf 0 0 1\"\n");
    // Well-formed UTF-8 is quoted as it is, and never cut inside a character.
    r = run(convert_quat(), "0 0 \xC3\xA9 1\n");
    EXPECT_EQ(r.err, "orient: line 1: \"\xC3\xA9\" is not a number: \"0 0 \xC3\xA9 1\"\n");
    r = run(convert_quat(), std::string(199, 'x') + "\xE2\x82\xAC\n");
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_ONE_CLEAN_LINE(r.err);
    EXPECT_NE(r.err.find(": \"" + std::string(199, 'x') + "...\"\n"), std::string::npos) << r.err;

    // Terminal escape sequences are not passed to the terminal.
    r = run_with_stdin_file(convert_quat(), data("terminal_escape.txt"));
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_EQ(r.err, "orient: line 2: \"\\x1b[2J\\x1b]0;owned\\x07\" is not a number: "
                     "\"0 0 \\x1b[2J\\x1b]0;owned\\x07 1\"\n");

    // In a scene: a NUL byte or invalid UTF-8 inside a JSON string is a JSON error.
    for (const std::string scene : {"scene_nul_byte.json", "scene_invalid_utf8.json"}) {
        r = run({"animate", data(scene)});
        EXPECT_EXIT_STATUS(r, 1);
        EXPECT_ONE_CLEAN_LINE(r.err);
        EXPECT_NE(r.err.find(scene + ": JSON syntax error at line 1"), std::string::npos) << r.err;
    }
}

// --- Line ends --------------------------------------------------------------------------------

TEST_F(Abuse, CrlfWithoutAFinalNewlineAndCrOnlyLineEnds) {
    // interpolate reads CRLF keys whose last line has no newline.
    RunResult r = run({"interpolate", "--from", "quat", "--times", "--method", "slerp", "--samples",
                       "3", "--input", data("crlf_no_final_newline.txt")});
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.err, "");
    // The keys exactly, and between them the quarter turn about z: (0, 0, √½, √½) to rounding.
    ASSERT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 3) << r.out;
    EXPECT_EQ(r.out.substr(0, 10), "0 0 0 0 1\n");
    EXPECT_EQ(r.out.substr(r.out.size() - 10), "2 0 0 1 0\n");
    const std::string middle = r.out.substr(10, r.out.size() - 20);
    for (const std::string half : {"0.7071067811865475", "0.7071067811865476"})
        EXPECT_NE(middle.find(half), std::string::npos) << middle;
    EXPECT_EQ(middle.rfind("1 0 0 0.707106781186547", 0), 0u) << middle;
    // CR-only line ends (classic Mac OS) make one line: the count says so, the CR is shown.
    r = run_with_stdin_file(convert_quat(), data("cr_only_line_ends.txt"));
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_EQ(r.err, "orient: line 1: expected 4 numbers (quat: x y z w), found 8: "
                     "\"0 0 0 1\\x0d0.6 0 0 0.8\"\n");
    // A last line without a newline that is a comment, or blanks.
    r = run(convert_quat(), "0 0 0 1\n# the end");
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.out, "0 0 0 1\n");
    r = run(convert_quat(), "0 0 0 1\r\n   ");
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.out, "0 0 0 1\n");
}

// --- Numbers ----------------------------------------------------------------------------------

TEST_F(Abuse, NumbersAreDecimalFiniteAndInRangeOrRefusedByName) {
    // Accepted: −0, +, leading zeros, subnormals (they are not 0), exponents.
    const struct {
        std::string in, out;
    } good[] = {
        {"-0 -0 -0 1", "0 0 0 1"},
        {"+0.6 -0 +0 +.8", "0.6 0 0 0.8"},
        {"0006e-1 0 0 0.8", "0.6 0 0 0.8"},
        {"1e-320 0 0 1", "1e-320 0 0 1"},
        {"0 0 0 1E0", "0 0 0 1"},
        {"0 0 0 100000000000000000000e-20", "0 0 0 1"},
        {"0,0,0,1", "0 0 0 1"},
        {"0 ,\t0 ,0,  1", "0 0 0 1"},
    };
    for (const auto& g : good) {
        const RunResult r = run(convert_quat(), g.in + "\n");
        EXPECT_EXIT_STATUS(r, 0);
        EXPECT_EQ(r.out, g.out + "\n") << g.in;
        EXPECT_EQ(r.err, "") << g.in;
    }
    // Refused, each with its message (after "orient: line 1: ").
    const struct {
        std::string in, message;
    } bad[] = {
        {"0 0 0 1e999", "\"1e999\" is out of the range of double"},
        {"0 0 0 -1e999", "\"-1e999\" is out of the range of double"},
        {"0 0 1e-999 1", "\"1e-999\" is out of the range of double"},
        {"0 0 0 0x1p3", "\"0x1p3\" is not a number"},
        {"0 0 0 0x1", "\"0x1\" is not a number"},
        {"0 0 0 nan", "\"nan\" is not finite (NaN and infinity are refused)"},
        {"0 0 0 NaN", "\"NaN\" is not finite (NaN and infinity are refused)"},
        {"0 0 0 -nan", "\"-nan\" is not finite (NaN and infinity are refused)"},
        {"0 0 0 nan(0x7)", "\"nan(0x7)\" is not finite (NaN and infinity are refused)"},
        {"0 0 0 inf", "\"inf\" is not finite (NaN and infinity are refused)"},
        {"0 0 0 -INF", "\"-INF\" is not finite (NaN and infinity are refused)"},
        {"0 0 0 +nan", "\"+nan\" is not a number"},
        {"0 0 0 1e", "\"1e\" is not a number"},
        {"0 0 0 1e+", "\"1e+\" is not a number"},
        {"0 0 0 .", "\".\" is not a number"},
        {"0 0 0 -", "\"-\" is not a number"},
        {"0 0 0 +", "\"+\" is not a number"},
        {"0 0 0 --1", "\"--1\" is not a number"},
        {"0 0 0 ++1", "\"++1\" is not a number"},
        {"0 0 0 1..0", "\"1..0\" is not a number"},
        {"0 0 0 1_000", "\"1_000\" is not a number"},
        {"0 0 0 1;", "\"1;\" is not a number"},
        {"0 0 0 \xD9\xA1", "\"\xD9\xA1\" is not a number"},         // ARABIC-INDIC DIGIT ONE
        {"0 0 0 \xEF\xBC\x91", "\"\xEF\xBC\x91\" is not a number"}, // FULLWIDTH DIGIT ONE
        {"0 0 0 1,5", "expected 4 numbers (quat: x y z w), found 5"},
        {"0 0 0 1,,", "an empty field between two commas"},
        {std::string(300, '9') + " 0 0 1", "quaternion has norm 1e+300, not 1 within 1e-06"},
    };
    for (const auto& b : bad) {
        const RunResult r = run(convert_quat(), b.in + "\n");
        EXPECT_EXIT_STATUS(r, 1);
        EXPECT_ONE_CLEAN_LINE(r.err);
        EXPECT_EQ(r.err.rfind("orient: line 1: " + b.message, 0), 0u) << r.err;
    }
    // As VALUEs on the command line too ("--" before a value starting with "-").
    RunResult r = run(convert_quat({"--", "0", "0", "0", "-1e999"}));
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_EQ(r.err.rfind("orient: values: \"-1e999\" is out of the range of double", 0), 0u)
        << r.err;
    // Huge and tiny values that are in range reach the library's checks, which refuse them by
    // norm, or accept them scaled with --normalize.
    r = run(convert_quat({"--normalize", "1e-300", "0", "0", "1e-300"}));
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.out, "0.7071067811865475 0 0 0.7071067811865475\n");
    r = run(convert_quat({"--normalize", "1e300", "0", "0", "-1e300"}));
    EXPECT_EQ(r.out, "-0.7071067811865475 0 0 0.7071067811865475\n");
    r = run(convert_quat({"--normalize", "5e-324", "0", "0", "0"}));
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.out, "1 0 0 0\n");
    r = run({"convert", "--from", "matrix", "--to", "quat", "--orthonormalize", "1e300", "0", "0",
             "0", "1e300", "0", "0", "0", "1e300"});
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.out, "0 0 0 1\n");
    r = run({"convert", "--from", "matrix", "--to", "quat", "--orthonormalize", "1e-300", "0", "0",
             "0", "1e-300", "0", "0", "0", "1e-300"});
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.out, "0 0 0 1\n");
    r = run({"convert", "--from", "rotvec", "--to", "quat", "1e300", "1e300", "1e300"});
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_ONE_CLEAN_LINE("orient: " + r.out); // a finite unit quaternion, whatever its value
    EXPECT_EQ(r.out.find("nan"), std::string::npos);
    r = run({"convert", "--from", "euler:ZYX", "--to", "quat", "--degrees", "1e308", "-1e308",
             "1e308"});
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("inf"), std::string::npos) << r.out;
}

// A comma-decimal locale changes nothing: orient never reads the locale. "1,5" is two numbers.
TEST_F(Abuse, ACommaDecimalLocaleChangesNothing) {
    const std::vector<std::vector<std::string>> commands = {
        {"convert", "--from", "euler:ZYX", "--to", "quat", "--degrees"},
        {"interpolate", "--from", "quat", "--method", "slerp", "--samples", "5"},
    };
    const std::string input[] = {"10.5 -20.25 1e-3\n0,5 1,5 2,5\n", "0 0 0 1\n0 0 0.6 0.8\n"};
    std::vector<RunResult> plain;
    for (std::size_t i = 0; i < commands.size(); ++i)
        plain.push_back(run(commands[i], input[i]));
    for (const char* locale : {"de_DE.UTF-8", "fr_FR", "C.UTF-8"}) {
        ::setenv("LC_ALL", locale, 1);
        ::setenv("LANG", locale, 1);
        ::setenv("LC_NUMERIC", locale, 1);
        for (std::size_t i = 0; i < commands.size(); ++i) {
            const RunResult r = run(commands[i], input[i]);
            EXPECT_EQ(r.status, plain[i].status) << locale;
            EXPECT_EQ(r.out, plain[i].out) << locale;
            EXPECT_EQ(r.err, plain[i].err) << locale;
            EXPECT_EQ(r.out.find(','), std::string::npos) << r.out;
        }
        ::unsetenv("LC_ALL");
        ::unsetenv("LANG");
        ::unsetenv("LC_NUMERIC");
    }
    // "0,5 1,5 2,5" is six numbers, not three.
    EXPECT_EXIT_STATUS(plain[0], 1);
    EXPECT_EQ(plain[0].err, "orient: line 2: expected 3 numbers (euler:ZYX: three angles), found "
                            "6: \"0,5 1,5 2,5\"\n");
}

// --- Counts and times at the edges ------------------------------------------------------------

// --samples takes a whole number: "-1" was once read as 2^64 - 1 samples (CLI11 wraps it), a
// number beyond 2^64 - 1 as the largest; both are usage errors now. Key times whose span
// overflows a double (−1e308 to 1e308) are refused (the interval length would be infinite and
// every sample time NaN: "RotationTrack: the time to evaluate at is NaN" before).
TEST_F(Abuse, SampleCountsAndKeyTimesAtTheEdges) {
    const std::string keys = "0 0 0 1\n0 0 1 0\n";
    const struct {
        std::string samples, message;
    } counts[] = {
        {"-1", "orient: --samples: \"-1\" is not a whole number of samples\n"},
        {"1e3", "orient: --samples: \"1e3\" is not a whole number of samples\n"},
        {"+5", "orient: --samples: \"+5\" is not a whole number of samples\n"},
        {"3x", "orient: --samples: \"3x\" is not a whole number of samples\n"},
        {"99999999999999999999999",
         "orient: --samples: 99999999999999999999999 is more than 2^64 - 1 samples\n"},
        {"1", "orient: --samples: N = 1: at least 2 samples (the first and the last key time)\n"},
        {"0", "orient: --samples: N = 0: at least 2 samples (the first and the last key time)\n"},
    };
    for (const auto& c : counts) {
        const RunResult r = run(
            {"interpolate", "--from", "quat", "--method", "slerp", "--samples", c.samples}, keys);
        EXPECT_EXIT_STATUS(r, 2);
        EXPECT_EQ(r.out, "");
        EXPECT_EQ(r.err, c.message);
    }
    RunResult r =
        run({"interpolate", "--from", "quat", "--method", "slerp", "--samples", "3"}, keys);
    EXPECT_EXIT_STATUS(r, 0);
    for (const std::string method : {"slerp", "squad", "spline", "nlerp"}) {
        r = run({"interpolate", "--from", "quat", "--times", "--method", method, "--samples", "3"},
                "-1e308 0 0 0 1\n1e308 0 0 1 0\n");
        EXPECT_EXIT_STATUS(r, 1);
        EXPECT_EQ(r.out, "");
        EXPECT_ONE_CLEAN_LINE(r.err);
        EXPECT_EQ(r.err.rfind("orient: RotationTrack: key times ", 0), 0u) << r.err;
    }
    // Key times 5e-324 apart: every sample finite, or a clear refusal (rates per unit of time
    // overflow there), never NaN.
    for (const std::string method : {"slerp", "squad", "spline"}) {
        r = run({"interpolate", "--from", "quat", "--times", "--method", method, "--samples", "3"},
                "0 0 0 0 1\n5e-324 0 0 1 0\n1e-323 0 1 0 0\n");
        EXPECT_TRUE(r.exited);
        EXPECT_TRUE(r.status == 0 || r.status == 1) << r.err;
        if (r.status == 0) {
            EXPECT_EQ(r.out, "0 0 0 0 1\n5e-324 0 0 1 0\n1e-323 0 1 0 0\n");
        } else {
            EXPECT_ONE_CLEAN_LINE(r.err);
        }
        EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
    }
}

// --- Outputs that cannot be written -----------------------------------------------------------

TEST_F(Abuse, UnwritableOrFullOutputsAreReportedAndNeverDamageAFile) {
    const std::string version_before = read_file("/proc/version");
    const std::vector<std::vector<std::string>> commands = {
        {"convert", "--from", "quat", "--to", "matrix", "0", "0", "0", "1"},
        {"interpolate", "--from", "quat", "--method", "squad", "--samples", "100"},
        {"animate", data("scene_negative_times.json"), "--fps", "50", "--format", "csv"},
    };
    const std::string keys = "0 0 0 1\n0 0 1 0\n0 1 0 0\n";
    const auto out_option = [](const std::vector<std::string>& c) {
        return c[0] == "animate" ? std::string("--out") : std::string("--output");
    };
    for (const auto& command : commands) {
        SCOPED_TRACE(command[0]);
        const std::string input = command[0] == "interpolate" ? keys : "";
        // A directory that does not exist, a directory, a file in /proc (its directory does not
        // take new files): status 1, one line naming the file, the file as it was.
        std::vector<std::string> a = command;
        a.insert(a.end(), {out_option(command), dir.file("missing/out.txt")});
        RunResult r = run(a, input);
        EXPECT_EXIT_STATUS(r, 1);
        EXPECT_EQ(r.err, "orient: cannot create output \"" + dir.file("missing/out.txt") +
                             "\": No such file or directory\n");
        ::mkdir(dir.file("adir").c_str(), 0755);
        a = command;
        a.insert(a.end(), {out_option(command), dir.file("adir")});
        r = run(a, input);
        EXPECT_EXIT_STATUS(r, 1);
        EXPECT_EQ(r.err,
                  "orient: cannot open output \"" + dir.file("adir") + "\": Is a directory\n");
        a = command;
        a.insert(a.end(), {out_option(command), "/proc/version"});
        r = run(a, input);
        EXPECT_EXIT_STATUS(r, 1);
        EXPECT_ONE_CLEAN_LINE(r.err);
        EXPECT_EQ(r.err.rfind("orient: cannot create output \"/proc/version\": ", 0), 0u) << r.err;
        EXPECT_EQ(read_file("/proc/version"), version_before);
        // A full device, as --output and as standard output.
        a = command;
        a.insert(a.end(), {out_option(command), "/dev/full"});
        r = run(a, input);
        EXPECT_EXIT_STATUS(r, 1);
        EXPECT_EQ(r.err, "orient: cannot write output: No space left on device\n");
        RunSpec spec;
        spec.args = command;
        spec.input = input;
        spec.stdout_path = "/dev/full";
        r = run(spec);
        EXPECT_EXIT_STATUS(r, 1);
        EXPECT_EQ(r.err, "orient: cannot write output: No space left on device\n");
        // No standard output at all (descriptor 1 closed). (Not under a wrapper: Valgrind's
        // log file would take descriptor 1.)
        if (!std::getenv("ORIENT_CLI_WRAPPER")) {
            spec.stdout_path.clear();
            spec.stdout_closed = true;
            r = run(spec);
            EXPECT_EXIT_STATUS(r, 1);
            EXPECT_EQ(r.err, "orient: cannot write output: Bad file descriptor\n");
        }
        EXPECT_EQ(dir.listing(), std::vector<std::string>{"adir"});
        ::rmdir(dir.file("adir").c_str());
    }
    // animate: an --svg that cannot be written leaves an existing --out file as it was.
    write_file(dir.file("samples.csv"), "precious\n");
    RunResult r = run({"animate", data("scene_negative_times.json"), "--out",
                       dir.file("samples.csv"), "--svg", "/dev/full"});
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_EQ(r.err, "orient: cannot write output: No space left on device\n");
    EXPECT_EQ(read_file(dir.file("samples.csv")), "precious\n");
    EXPECT_EQ(dir.listing(), std::vector<std::string>{"samples.csv"});
}

// Standard output closed early (`| head -1`): quietly status 0, for every subcommand.
TEST_F(Abuse, StandardOutputClosedEarlyEndsQuietly) {
    std::string keys;
    for (int i = 0; i < 50; ++i)
        keys += i % 2 ? "0 0 0.6 0.8\n" : "0 0 0 1\n";
    const std::vector<std::vector<std::string>> commands = {
        {"interpolate", "--from", "quat", "--to", "euler:ZYX", "--method", "spline", "--samples",
         "20000"},
        {"animate", data("scene_negative_times.json"), "--fps", "10000"},
        {"conventions"},
        {"conventions", "unity"},
        {"--help"},
        {"convert", "--help"},
    };
    for (const auto& command : commands) {
        SCOPED_TRACE(command[0]);
        RunSpec spec;
        spec.args = command;
        spec.input = keys;
        spec.stdout_closed_pipe = true;
        const RunResult r = run(spec);
        EXPECT_EXIT_STATUS(r, 0);
        EXPECT_EQ(r.err, "");
    }
}

// --- Scenes that are valid JSON but nonsense --------------------------------------------------

TEST_F(Abuse, NonsenseScenesGetTheirJsonPathAndStatus1) {
    const struct {
        std::string file;
        std::string message; // after "orient: FILE: "
    } cases[] = {
        {"scene_unsorted_orientation_keys.json",
         "orientation.keys[2].time: time 1 is not greater than the time before it, 2"},
        {"scene_unsorted_path_keys.json",
         "path.keys[2].time: time 3 is not greater than the time before it, 3"},
        {"scene_unsorted_timing_times.json",
         "timing.times[2]: time 1 is not greater than the time before it, 2"},
        {"scene_zero_length_path.json",
         "scene: PathAnimation: constant speed along a curve of zero length"},
        {"scene_zero_length_path_timed.json", "scene: PathAnimation: the curve never moves"},
        {"scene_overflowing_key_times.json", "orientation.keys: RotationTrack: key times "},
        {"scene_too_close_times.json",
         "timing.times[1]: time 5e-324 is too close to the time before it, 0"},
        {"scene_tiny_duration.json", "timing.duration: the duration 5e-324 is too short"},
        {"scene_far_points.json", "path: the curve's length inf is not finite"},
        {"scene_huge_duration.json", "1e+300 s at 30 fps is more than 10^7 samples"},
        {"scene_number_overflow.json", "JSON: number overflow parsing '1e999'"},
        {"scene_not_an_object.json", "scene: expected an object, found an array"},
        {"scene_empty_keys.json", "orientation.keys: expected at least 1 entries, found 0"},
        {"scene_wrong_types.json", "path.points[0][2]: expected a number, found a string"},
        {"scene_negative_rate_zero_fps.json",
         "output.fps: expected a number in [1e-06, 1e+06], found 0"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.file);
        write_file(dir.file("out.csv"), "precious\n");
        const RunResult r = run({"animate", data(c.file), "--out", dir.file("out.csv")});
        EXPECT_EXIT_STATUS(r, 1);
        EXPECT_ONE_CLEAN_LINE(r.err);
        EXPECT_EQ(r.err.rfind("orient: " + data(c.file) + ": " + c.message, 0), 0u) << r.err;
        EXPECT_EQ(read_file(dir.file("out.csv")), "precious\n");
        EXPECT_EQ(dir.listing(), std::vector<std::string>{"out.csv"});
    }
    // Negative times are times: valid, every sample finite.
    const RunResult r = run({"animate", data("scene_negative_times.json"), "--fps", "4"});
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(r.out.find("nan"), std::string::npos);
    EXPECT_EQ(r.out.find("inf"), std::string::npos);
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1 + 17) << r.out; // 4 s at 4 fps
}

// A scene of a million keys (39 MB) is refused after 16 MiB, in bounded memory (parsed, a scene
// takes some 15 times its size); deep nesting in a comment does not overflow the stack.
TEST_F(Abuse, AMillionKeySceneIsRefusedInBoundedMemory) {
    std::string scene = "{\"orientation\":{\"normalize\":true,\"keys\":[";
    scene.reserve(40000000);
    for (int i = 0; i < 1000000; ++i) {
        if (i) scene += ',';
        scene += "{\"time\":" + std::to_string(i) + ",\"rotation\":[0,0,0,1]}";
    }
    scene += "]}}";
    write_file(dir.file("million.json"), scene);
    scene.clear();
    scene.shrink_to_fit();
    const long base = baseline_kb();
    RunResult r = run({"animate", dir.file("million.json")});
    EXPECT_EXIT_STATUS(r, 1);
    EXPECT_EQ(r.err, "orient: " + dir.file("million.json") +
                         ": the scene file is larger than 16777216 bytes (16 MiB), the most orient "
                         "animate reads (key rotations by the million stream through orient "
                         "interpolate)\n");
    EXPECT_LT(r.max_rss_kb - base, 80 * 1024) << "peak " << r.max_rss_kb << " KiB";
    ::unlink(dir.file("million.json").c_str());

    // 100000 keys (about 4 MB) are read, and sampled.
    scene = "{\"orientation\":{\"interpolation\":\"linear\",\"keys\":[";
    const int n = sanitized ? 20000 : 100000;
    for (int i = 0; i < n; ++i) {
        if (i) scene += ',';
        scene += i % 2 ? "{\"rotation\":[0,0,0.6,0.8]}" : "{\"rotation\":[0,0,0,1]}";
    }
    scene += "]},\"timing\":{\"duration\":10}}";
    write_file(dir.file("many.json"), scene);
    r = run({"animate", dir.file("many.json"), "--fps", "1"});
    EXPECT_EXIT_STATUS(r, 0);
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1 + 11);

    // 100000 nested arrays in a comment: the JSON parser and the tree's destructor do not
    // recurse that deep (or the stack would overflow).
    scene = "{\"comment\":" + std::string(100000, '[') + std::string(100000, ']') + "}";
    write_file(dir.file("deep.json"), scene);
    r = run({"animate", dir.file("deep.json"), "--fps", "2"});
    EXPECT_TRUE(r.exited) << "ended by signal " << r.signal;
    EXPECT_EQ(r.status, 0) << r.err;
}

} // namespace
