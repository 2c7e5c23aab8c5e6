// src/cli/rep_io.cpp: see rep_io.hpp.
#include "rep_io.hpp"

#include "number_io.hpp"

#include <orient/error.hpp>

namespace orient::cli {

std::string quoted_line(std::string_view text) {
    return quoted_text(text, 200);
}

TimedKeys read_timed_keys(int fd, const std::string& name, const Rep& rep,
                          const RepOptions& options, bool timed) {
    TimedKeys keys;
    LineReader reader(fd, name);
    std::string_view line;
    const std::size_t want = rep.count() + (timed ? 1 : 0);
    while (reader.next(line)) {
        if (reader.line_number() == 1) line = strip_byte_order_mark(line);
        if (is_blank_or_comment(line)) continue;
        try {
            double v[17];
            const std::size_t n = parse_numbers(line, v, 17);
            if (n != want)
                throw invalid_input("expected " + std::to_string(want) + " numbers (" +
                                    (timed ? "time, then " : "") + rep.name() + ": " +
                                    rep.layout() + "), found " + std::to_string(n));
            const double t = timed ? v[0] : static_cast<double>(keys.times.size());
            if (!keys.times.empty() && !(t > keys.times.back()))
                throw invalid_input(
                    "key time " + shortest_text(t) + " is not greater than the previous key time " +
                    shortest_text(keys.times.back()) + " (times must strictly increase)");
            keys.rotations.push_back(read_rotation(rep, v + (timed ? 1 : 0), options));
            keys.times.push_back(t);
        } catch (const invalid_input& e) {
            throw invalid_input("line " + std::to_string(reader.line_number()) + ": " + e.what() +
                                ": " + quoted_line(line));
        }
    }
    return keys;
}

} // namespace orient::cli
