// fuzz/numbers_fuzz.cpp: the command-line tool's text input (src/cli/number_io.hpp, rep.hpp,
// rep_io.hpp): LineReader, parse_numbers, parse_rep, read_timed_keys, read_rotation and
// write_rotation.
//
// Input: the last bytes choose the options (FuzzedDataProvider takes integers from the end), the
// rest is the text of a key file. Properties:
// - LineReader returns the lines of the text split at "\n", a final "\r" dropped, for any chunk
//   size; a line longer than its limit is refused with orient::invalid_input, never truncated.
// - parse_numbers accepts only finite numbers, each equal to strtod of its token; the shortest
//   text of each number reads back bit for bit.
// - parse_rep accepts a name that round-trips through Rep::name().
// - read_timed_keys either refuses with "line N: ..." or returns strictly increasing finite times
//   and unit rotations, one per data line; each rotation written in the REP and read back is the
//   same rotation.
// Any other exception type escapes and aborts (a crash for libFuzzer).
#include "fuzz_support.hpp"

#include "number_io.hpp"
#include "rep.hpp"
#include "rep_io.hpp"

#include <orient/error.hpp>

#include <cstdlib>
#include <string>
#include <vector>

#include <sys/mman.h>
#include <unistd.h>

namespace {

using namespace orient;
using namespace orient::cli;
using orient::fuzz::check_message;

/// A memory file holding `text`, rewound; closed by the destructor.
struct MemoryFile {
    int fd;
    explicit MemoryFile(std::string_view text) : fd(memfd_create("orient_fuzz", 0)) {
        ORIENT_FUZZ_CHECK(fd >= 0, "memfd_create failed");
        std::size_t done = 0;
        while (done < text.size()) {
            const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
            ORIENT_FUZZ_CHECK(n > 0, "write to memfd failed");
            done += static_cast<std::size_t>(n);
        }
        ORIENT_FUZZ_CHECK(lseek(fd, 0, SEEK_SET) == 0, "lseek failed");
    }
    ~MemoryFile() { ::close(fd); }
    MemoryFile(const MemoryFile&) = delete;
    MemoryFile& operator=(const MemoryFile&) = delete;
};

/// The lines of `text` as number_io.hpp defines them: split at '\n', one '\r' before the '\n'
/// (or at the end of a last line without '\n') dropped; no line after a final '\n'.
std::vector<std::string_view> reference_lines(std::string_view text, std::size_t& longest_raw) {
    std::vector<std::string_view> lines;
    longest_raw = 0;
    std::size_t begin = 0;
    while (begin < text.size()) {
        std::size_t stop = text.find('\n', begin);
        const bool has_newline = stop != std::string_view::npos;
        if (!has_newline) stop = text.size();
        std::string_view line = text.substr(begin, stop - begin);
        longest_raw = std::max(longest_raw, line.size()); // with its "\r", without its "\n"
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        lines.push_back(line);
        begin = stop + 1;
    }
    return lines;
}

void check_line_reader(std::string_view text, std::size_t chunk, std::size_t max_line) {
    std::size_t longest_raw = 0;
    const std::vector<std::string_view> want = reference_lines(text, longest_raw);
    const MemoryFile file(text);
    LineReader reader(file.fd, "fuzz input", {}, chunk, max_line);
    std::size_t k = 0;
    try {
        std::string_view line;
        while (reader.next(line)) {
            ORIENT_FUZZ_CHECK(k < want.size(), "LineReader returned an extra line");
            ORIENT_FUZZ_CHECK(line == want[k], "LineReader returned a wrong line");
            ORIENT_FUZZ_CHECK(reader.line_number() == k + 1, "LineReader: wrong line number");
            ++k;
        }
    } catch (const invalid_input& e) {
        check_message(e);
        // Refused only for a line longer than max_line bytes (with its "\r", without "\n").
        ORIENT_FUZZ_CHECK(longest_raw > max_line, "LineReader refused a line within its limit");
        ORIENT_FUZZ_CHECK(std::string_view(e.what()).find("longer than") != std::string_view::npos,
                          "LineReader: unexpected message");
        return;
    }
    ORIENT_FUZZ_CHECK(k == want.size(), "LineReader missed lines");
    ORIENT_FUZZ_CHECK(longest_raw <= max_line, "LineReader accepted a line over its limit");
}

bool is_separator(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == ',';
}

void check_parse_numbers(std::string_view line, std::size_t capacity) {
    double values[17];
    std::size_t count = 0;
    try {
        count = parse_numbers(line, values, capacity);
    } catch (const invalid_input& e) {
        check_message(e);
        return;
    }
    // Every token (between separators) is one of the numbers, equal to strtod's reading.
    std::size_t k = 0, p = 0;
    while (p < line.size()) {
        if (is_separator(line[p])) {
            ++p;
            continue;
        }
        std::size_t q = p;
        while (q < line.size() && !is_separator(line[q]))
            ++q;
        const std::string token(line.substr(p, q - p));
        char* stop = nullptr;
        const double reference = std::strtod(token.c_str(), &stop);
        ORIENT_FUZZ_CHECK(stop == token.c_str() + token.size(), "accepted a token strtod refuses");
        if (k < capacity && k < count) {
            ORIENT_FUZZ_CHECK(std::isfinite(values[k]),
                              "parse_numbers accepted a non-finite value");
            ORIENT_FUZZ_CHECK(std::bit_cast<std::uint64_t>(values[k]) ==
                                  std::bit_cast<std::uint64_t>(reference),
                              "parse_numbers differs from strtod");
            // The shortest text reads back bit for bit.
            const std::string shortest = shortest_text(values[k]);
            double back = 0;
            ORIENT_FUZZ_CHECK(parse_numbers(shortest, &back, 1) == 1,
                              "shortest text: not 1 number");
            ORIENT_FUZZ_CHECK(std::bit_cast<std::uint64_t>(back) ==
                                  std::bit_cast<std::uint64_t>(values[k]),
                              "shortest_text does not read back");
        }
        ++k;
        p = q;
    }
    ORIENT_FUZZ_CHECK(k == count, "parse_numbers count differs from the tokens");
}

const char* const rep_names[] = {"quat",        "quat-wxyz", "matrix",    "matrix4",
                                 "axis-angle",  "rotvec",    "euler:ZYX", "euler:xyz",
                                 "euler:ZXZ",   "euler:yzy", "unity",     "ros:quat",
                                 "blender:ZXY", "aerospace", "unreal",    "threejs:XYZ"};

void check_rep_name(std::string_view text) {
    try {
        const Rep rep = parse_rep(text);
        const Rep again = parse_rep(rep.name());
        ORIENT_FUZZ_CHECK(again.name() == rep.name() && again.count() == rep.count(),
                          "parse_rep(name()) differs");
        ORIENT_FUZZ_CHECK(rep.count() >= 3 && rep.count() <= 16, "REP count out of range");
    } catch (const invalid_input& e) {
        check_message(e);
    }
}

void check_keys(std::string_view text, const Rep& rep, const RepOptions& options, bool timed) {
    const MemoryFile file(text);
    TimedKeys keys;
    try {
        keys = read_timed_keys(file.fd, "fuzz input", rep, options, timed);
    } catch (const invalid_input& e) {
        check_message(e);
        ORIENT_FUZZ_CHECK(std::string_view(e.what()).rfind("line ", 0) == 0,
                          "read_timed_keys: message does not name the line");
        return;
    }
    ORIENT_FUZZ_CHECK(keys.times.size() == keys.rotations.size(), "times and rotations differ");
    for (std::size_t i = 0; i < keys.times.size(); ++i) {
        ORIENT_FUZZ_CHECK(std::isfinite(keys.times[i]), "non-finite key time");
        ORIENT_FUZZ_CHECK(i == 0 || keys.times[i] > keys.times[i - 1], "key times not increasing");
        const Quat<double> q = keys.rotations[i];
        ORIENT_FUZZ_CHECK(fuzz::is_unit_within(q, 8.0), "key rotation not unit");
        // Written in the REP and read back: the same rotation.
        double out[16];
        const Written w = write_rotation(rep, q, options, out);
        ORIENT_FUZZ_CHECK(w.count == rep.count(), "write_rotation count");
        for (std::size_t j = 0; j < w.count; ++j)
            ORIENT_FUZZ_CHECK(std::isfinite(out[j]), "write_rotation wrote a non-finite number");
        const Quat<double> back = read_rotation(rep, out, options);
        ORIENT_FUZZ_CHECK(fuzz::rotation_distance(q, back) <= 1e-9L,
                          "write_rotation / read_rotation round trip differs");
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    FuzzedDataProvider in(data, size);
    const std::size_t chunk = in.ConsumeIntegralInRange<std::size_t>(1, 64);
    const std::size_t max_line = in.ConsumeIntegralInRange<std::size_t>(chunk, 512);
    const std::size_t capacity = in.ConsumeIntegralInRange<std::size_t>(0, 17);
    const std::uint8_t flags = in.ConsumeIntegral<std::uint8_t>();
    const std::size_t rep_index = in.ConsumeIntegralInRange<std::size_t>(0, std::size(rep_names));
    const std::string text = in.ConsumeRemainingBytesAsString();

    check_line_reader(text, chunk, max_line);

    std::size_t longest = 0;
    const std::vector<std::string_view> lines = reference_lines(text, longest);
    for (const std::string_view line : lines)
        check_parse_numbers(line, capacity);
    if (!lines.empty()) check_rep_name(lines.front());

    // The text as a key file, in a listed REP, or in the REP its first line names.
    Rep rep;
    std::string_view body = text;
    try {
        if (rep_index < std::size(rep_names)) {
            rep = parse_rep(rep_names[rep_index]);
        } else {
            if (lines.empty()) return 0;
            rep = parse_rep(lines.front());
            body.remove_prefix(std::min(body.size(), lines.front().size() + 1));
        }
    } catch (const invalid_input& e) {
        check_message(e);
        return 0;
    }
    RepOptions options;
    options.degrees = flags & 1;
    options.normalize = flags & 2;
    options.orthonormalize = flags & 4;
    check_keys(body, rep, options, flags & 8);
    return 0;
}
