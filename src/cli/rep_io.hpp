// src/cli/rep_io.hpp: reading a whole file of rotations in a REP, one per line, optionally with
// a leading time column: the key rotations of `orient interpolate`. Errors name the line.
#pragma once

#include "rep.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace orient::cli {

/// A line of input in error messages: quoted, cut after 200 bytes, control bytes and bytes that
/// are not UTF-8 shown as \xNN (the same form as `orient convert`'s messages).
std::string quoted_line(std::string_view text);

/// Key rotations at key times.
struct TimedKeys {
    std::vector<double> times;           ///< strictly increasing, finite
    std::vector<Quat<double>> rotations; ///< unit, the signs as read_rotation returns them
};

/// Reads every rotation line of the open descriptor `fd` (named `name` in messages): blank and
/// comment lines, CRLF, a byte order mark are handled as `orient convert` does. Each line holds
/// `rep.count()` numbers, preceded by the key time when `timed`; untimed keys get the times
/// 0, 1, 2, ... in their order. Throws orient::invalid_input with the message
/// `line N: WHAT IS WRONG: "THE LINE"` for a bad number, a wrong count, a bad rotation (see
/// read_rotation) or a time not greater than the one before; io_error when reading fails.
TimedKeys read_timed_keys(int fd, const std::string& name, const Rep& rep,
                          const RepOptions& options, bool timed);

} // namespace orient::cli
