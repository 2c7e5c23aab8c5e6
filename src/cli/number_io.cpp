// src/cli/number_io.cpp: see number_io.hpp.
#include "number_io.hpp"

#include <orient/error.hpp>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <system_error>

#include <unistd.h>

namespace orient::cli {

io_error::io_error(const std::string& action, int error_number)
    : std::runtime_error(action + ": " + std::strerror(error_number)), error_number_(error_number) {
}

// --- LineReader -----------------------------------------------------------------------------

LineReader::LineReader(int fd, std::string name, std::function<void()> before_read,
                       std::size_t chunk, std::size_t max_line)
    : fd_(fd), name_(std::move(name)), before_read_(std::move(before_read)), max_line_(max_line),
      buffer_(chunk) {}

bool LineReader::fill() {
    if (at_end_) return false;
    // Keep the unread text, moved to the front; grow only when it fills the whole buffer.
    if (begin_ > 0) {
        std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
        end_ -= begin_;
        scanned_ -= begin_;
        begin_ = 0;
    }
    if (end_ == buffer_.size()) {
        // Room for a line of max_line_ bytes and its "\n" (doubling, straight to max_line_ + 1
        // rather than to max_line_ and then one byte more).
        if (buffer_.size() > max_line_)
            throw invalid_input("line " + std::to_string(line_number_ + 1) + " is longer than " +
                                std::to_string(max_line_) + " bytes");
        const std::size_t doubled = buffer_.size() * 2;
        buffer_.resize(doubled >= max_line_ ? max_line_ + 1 : doubled);
    }
    if (before_read_) before_read_();
    for (;;) {
        const ssize_t n = ::read(fd_, buffer_.data() + end_, buffer_.size() - end_);
        if (n > 0) {
            end_ += static_cast<std::size_t>(n);
            return true;
        }
        if (n == 0) {
            at_end_ = true;
            return false;
        }
        if (errno != EINTR) throw io_error("cannot read " + name_, errno);
    }
}

bool LineReader::next(std::string_view& line) {
    for (;;) {
        const void* nl = std::memchr(buffer_.data() + scanned_, '\n', end_ - scanned_);
        if (nl) {
            const std::size_t stop =
                static_cast<std::size_t>(static_cast<const char*>(nl) - buffer_.data());
            std::size_t len = stop - begin_;
            if (len > 0 && buffer_[stop - 1] == '\r') --len;
            line = std::string_view(buffer_.data() + begin_, len);
            begin_ = scanned_ = stop + 1;
            ++line_number_;
            return true;
        }
        scanned_ = end_;
        if (!fill()) {
            if (begin_ == end_) return false;
            // The last line, without a final newline.
            std::size_t len = end_ - begin_;
            if (buffer_[end_ - 1] == '\r') --len;
            line = std::string_view(buffer_.data() + begin_, len);
            begin_ = scanned_ = end_;
            ++line_number_;
            return true;
        }
    }
}

// --- Parsing ---------------------------------------------------------------------------------

namespace {
constexpr bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r';
}

/// A token in a message: quoted, cut after 40 bytes (the whole line is quoted after it).
std::string quoted(std::string_view s) {
    return quoted_text(s, 40);
}

/// The length of the well-formed UTF-8 character (2 to 4 bytes) at the start of s, or 0.
std::size_t utf8_length(std::string_view s) {
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
    const unsigned char c = byte(0);
    std::size_t n;
    unsigned char lo = 0x80, hi = 0xbf; // the allowed range of the second byte
    if (c >= 0xc2 && c <= 0xdf)
        n = 2;
    else if (c >= 0xe0 && c <= 0xef) {
        n = 3;
        if (c == 0xe0) lo = 0xa0; // no overlong forms
        if (c == 0xed) hi = 0x9f; // no surrogates
    } else if (c >= 0xf0 && c <= 0xf4) {
        n = 4;
        if (c == 0xf0) lo = 0x90;
        if (c == 0xf4) hi = 0x8f; // nothing above U+10FFFF
    } else
        return 0;
    if (s.size() < n || byte(1) < lo || byte(1) > hi) return 0;
    for (std::size_t i = 2; i < n; ++i)
        if (byte(i) < 0x80 || byte(i) > 0xbf) return 0;
    return n;
}
} // namespace

std::string quoted_text(std::string_view text, std::size_t limit) {
    static constexpr char hex[] = "0123456789abcdef";
    std::string s = "\"";
    std::size_t i = 0;
    while (i < text.size() && i < limit) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 && c < 0x7f) {
            s += static_cast<char>(c);
            ++i;
            continue;
        }
        const std::size_t n = c >= 0x80 ? utf8_length(text.substr(i)) : 0;
        if (n > 0 && i + n <= limit) {
            s.append(text.substr(i, n));
            i += n;
            continue;
        }
        if (n > 0) break; // a character that does not fit before the cut
        s += "\\x";
        s += hex[c >> 4];
        s += hex[c & 15];
        ++i;
    }
    if (i < text.size()) s += "...";
    return s + "\"";
}

bool is_blank_or_comment(std::string_view line) {
    for (const char c : line) {
        if (is_space(c)) continue;
        return c == '#';
    }
    return true;
}

std::string_view strip_byte_order_mark(std::string_view line) {
    if (line.size() >= 3 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
    return line;
}

std::size_t parse_numbers(std::string_view line, double* out, std::size_t capacity) {
    const char* p = line.data();
    const char* const end = p + line.size();
    std::size_t count = 0;
    bool comma_pending = false; // a comma seen since the last number
    for (;;) {
        while (p != end && is_space(*p))
            ++p;
        if (p == end) break;
        if (*p == ',') {
            if (count == 0 || comma_pending)
                throw invalid_input(count == 0 ? "a comma before the first number"
                                               : "an empty field between two commas");
            comma_pending = true;
            ++p;
            continue;
        }
        // std::from_chars takes no '+'; accept one before a digit or '.'.
        const char* first = p;
        if (*first == '+' && first + 1 != end &&
            ((first[1] >= '0' && first[1] <= '9') || first[1] == '.'))
            ++first;
        double value = 0;
        const auto [stop, ec] = std::from_chars(first, end, value);
        // The number must fill its token: up to a separator or the end of the line.
        if (ec != std::errc() || (stop != end && !is_space(*stop) && *stop != ',')) {
            const char* token_end = p;
            while (token_end != end && !is_space(*token_end) && *token_end != ',')
                ++token_end;
            const std::string_view token(p, static_cast<std::size_t>(token_end - p));
            if (ec == std::errc::result_out_of_range && stop == token_end)
                throw invalid_input(quoted(token) + " is out of the range of double");
            throw invalid_input(quoted(token) + " is not a number");
        }
        if (!std::isfinite(value)) {
            const std::string_view token(p, static_cast<std::size_t>(stop - p));
            throw invalid_input(quoted(token) + " is not finite (NaN and infinity are refused)");
        }
        if (count < capacity) out[count] = value;
        ++count;
        comma_pending = false;
        p = stop;
    }
    if (comma_pending) throw invalid_input("a comma after the last number");
    return count;
}

std::string shortest_text(double x) {
    char buf[32];
    const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
}

// --- OutputBuffer ----------------------------------------------------------------------------

OutputBuffer::OutputBuffer(int fd, std::size_t capacity, std::string what)
    : fd_(fd), buffer_(capacity < 64 ? 64 : capacity), what_(std::move(what)) {}

void OutputBuffer::number(double x, int precision) {
    make_room(32);     // the longest double ("-2.2250738585072014e-308") is 24 characters
    if (x == 0) x = 0; // −0 → +0
    char* const first = buffer_.data() + used_;
    char* const last = buffer_.data() + buffer_.size();
    const std::to_chars_result r =
        precision > 0 ? std::to_chars(first, last, x, std::chars_format::general, precision)
                      : std::to_chars(first, last, x);
    used_ = static_cast<std::size_t>(r.ptr - buffer_.data());
}

void OutputBuffer::text(std::string_view s) {
    if (s.size() > buffer_.size()) {
        flush();
        // Larger than the buffer: written through a temporary copy of the view's bytes.
        const std::size_t saved = buffer_.size();
        buffer_.resize(s.size());
        std::memcpy(buffer_.data(), s.data(), s.size());
        used_ = s.size();
        flush();
        buffer_.resize(saved);
        return;
    }
    make_room(s.size());
    std::memcpy(buffer_.data() + used_, s.data(), s.size());
    used_ += s.size();
}

void OutputBuffer::character(char c) {
    make_room(1);
    buffer_[used_++] = c;
}

void OutputBuffer::flush() {
    std::size_t done = 0;
    while (done < used_) {
        const ssize_t n = ::write(fd_, buffer_.data() + done, used_ - done);
        if (n >= 0) {
            done += static_cast<std::size_t>(n);
            continue;
        }
        if (errno == EINTR) continue;
        const int e = errno;
        used_ = 0; // what could not be written is dropped: the caller stops
        if (e == EPIPE) throw broken_pipe("cannot write " + what_, e);
        throw io_error("cannot write " + what_, e);
    }
    used_ = 0;
}

} // namespace orient::cli
