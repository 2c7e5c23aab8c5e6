// src/cli/number_io.hpp: the command-line tool's text I/O: lines read from a file descriptor in
// large chunks, numbers parsed with std::from_chars and printed with std::to_chars, output
// buffered and written with write(2). No iostreams, no locale: the decimal point is always '.'.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace orient::cli {

/// A failure of the operating system to read or write (open, read, write, fsync, rename...).
/// `what()` is the complete message, such as "cannot write output: No space left on device".
class io_error : public std::runtime_error {
public:
    io_error(const std::string& action, int error_number);
    int error_number() const { return error_number_; }

private:
    int error_number_;
};

/// Writing failed because the reader of a pipe went away (EPIPE, `orient ... | head -1`).
/// Not an error of orient's: the tool stops quietly.
class broken_pipe : public io_error {
public:
    using io_error::io_error;
};

/// Reads a file descriptor in large chunks and splits it into lines. A line ends at "\n"; a "\r"
/// just before it (CRLF files) is dropped; a last line without "\n" is a line too. Memory is
/// bounded: one chunk, grown only for a line longer than a chunk, up to `max_line` bytes.
class LineReader {
public:
    static constexpr std::size_t default_chunk = std::size_t(1) << 17;
    static constexpr std::size_t default_max_line = std::size_t(1) << 24;

    /// `name` names the input in error messages ("standard input", a file name). The descriptor
    /// is not closed here. `before_read`, if set, is called before each read(2) that may wait
    /// for input: the caller flushes its output there, so that a user typing lines into a
    /// terminal, or a program talking to orient through pipes, sees each answer.
    LineReader(int fd, std::string name, std::function<void()> before_read = {},
               std::size_t chunk = default_chunk, std::size_t max_line = default_max_line);

    /// Stores the next line, without its line end, in `line` (valid until the next call) and
    /// returns true; returns false at the end of the input. Throws io_error when reading fails,
    /// orient::invalid_input for a line longer than `max_line` bytes (counting a "\r" before its
    /// "\n", not the "\n").
    bool next(std::string_view& line);

    /// The number of the line last returned, from 1.
    std::uint64_t line_number() const { return line_number_; }

private:
    bool fill(); // reads more; false at end of input

    int fd_;
    std::string name_;
    std::function<void()> before_read_;
    std::size_t max_line_;
    std::vector<char> buffer_;
    std::size_t begin_ = 0;   // start of the unread text
    std::size_t scanned_ = 0; // [begin_, scanned_) holds no '\n'
    std::size_t end_ = 0;     // end of the text read
    bool at_end_ = false;
    std::uint64_t line_number_ = 0;
};

/// Whether a line holds no data: empty or only spaces, tabs and "\r", or a comment (first
/// character other than a space or tab is '#'). A UTF-8 byte order mark at the start of the
/// first line is to be removed by the caller (strip_byte_order_mark).
bool is_blank_or_comment(std::string_view line);

/// The line without a leading UTF-8 byte order mark (EF BB BF), if it has one.
std::string_view strip_byte_order_mark(std::string_view line);

/// Parses the numbers of a line: decimal floating-point numbers as std::from_chars reads them
/// (an optional '+' is accepted too), separated by spaces, tabs and at most one comma
/// ("1 2 3", "1,2,3", "1, 2, 3"). Stores the first `capacity` of them in `out` and returns how
/// many numbers the line holds (which may exceed `capacity`). Throws orient::invalid_input,
/// naming the offending text, for text that is not a number, a NaN or infinity, a value out of
/// the range of double (such as 1e999 or 1e-999), or an empty field between commas.
std::size_t parse_numbers(std::string_view line, double* out, std::size_t capacity);

/// `text` quoted for a message: cut after `limit` bytes (then "..." follows, and a UTF-8
/// character is never split), control bytes (below 0x20, 0x7f) and bytes that are not part of
/// a well-formed UTF-8 character shown as \xNN, so that a message is always one line of valid
/// UTF-8 whatever the input holds (NUL bytes, terminal escapes, binary data).
std::string quoted_text(std::string_view text, std::size_t limit);

/// x as the shortest text that reads back as x (for messages).
std::string shortest_text(double x);

/// A buffered writer to a file descriptor, with numbers printed by std::to_chars.
class OutputBuffer {
public:
    static constexpr std::size_t default_capacity = std::size_t(1) << 17;

    /// `what` names the output in error messages ("output"). The descriptor is not closed here.
    explicit OutputBuffer(int fd, std::size_t capacity = default_capacity,
                          std::string what = "output");

    /// Appends x: with precision 0, the shortest text that reads back (std::from_chars,
    /// strtod) as exactly x; otherwise `precision` significant digits as printf's "%.*g". −0 is
    /// printed as "0". Precondition: x finite.
    void number(double x, int precision = 0);
    void text(std::string_view s);
    void character(char c);

    /// Writes what is buffered. Throws broken_pipe for EPIPE, io_error for other failures
    /// ("cannot write output: No space left on device").
    void flush();

    std::size_t buffered() const { return used_; }

private:
    void make_room(std::size_t n) {
        if (buffer_.size() - used_ < n) flush();
    }

    int fd_;
    std::vector<char> buffer_;
    std::size_t used_ = 0;
    std::string what_;
};

} // namespace orient::cli
