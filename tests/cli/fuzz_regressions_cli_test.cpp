// Inputs the fuzz target numbers_fuzz (fuzz/, docs/reliability.md) found in the command-line
// tool's text input, pinned here. These test src/cli/number_io.cpp directly (compiled into this
// test), with limits small enough to reach the edge cases.
#include "number_io.hpp"

#include <orient/error.hpp>

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include <sys/mman.h>
#include <unistd.h>

namespace {

using orient::cli::LineReader;

/// The lines LineReader returns for `text` (chunk and max_line as given), or the error message.
std::vector<std::string> read_lines(std::string_view text, std::size_t chunk, std::size_t max_line,
                                    std::string& error) {
    const int fd = memfd_create("fuzz_regression", 0);
    EXPECT_GE(fd, 0);
    EXPECT_EQ(::write(fd, text.data(), text.size()), static_cast<ssize_t>(text.size()));
    EXPECT_EQ(lseek(fd, 0, SEEK_SET), 0);
    std::vector<std::string> lines;
    try {
        LineReader reader(fd, "test input", {}, chunk, max_line);
        std::string_view line;
        while (reader.next(line))
            lines.emplace_back(line);
    } catch (const orient::invalid_input& e) {
        error = e.what();
    }
    ::close(fd);
    return lines;
}

} // namespace

// numbers_fuzz: a last line (no "\n") of exactly max_line bytes was refused as "longer than
// max_line bytes", and so was a line of max_line bytes followed by "\n": the buffer held max_line
// bytes, with no room for the "\n" or for noticing the end of the input.
TEST(FuzzRegressionsCli, LineOfExactlyTheLimit) {
    for (const std::size_t chunk : {1, 3, 8}) {
        std::string error;
        EXPECT_EQ(read_lines("12345678", chunk, 8, error), std::vector<std::string>{"12345678"});
        EXPECT_EQ(error, "");
        EXPECT_EQ(read_lines("ab\n12345678\ncd", chunk, 8, error),
                  (std::vector<std::string>{"ab", "12345678", "cd"}));
        EXPECT_EQ(error, "");
        // A "\r" before the "\n" counts: "1234567\r" is 8 bytes, the line is "1234567".
        EXPECT_EQ(read_lines("1234567\r\n", chunk, 8, error), std::vector<std::string>{"1234567"});
        EXPECT_EQ(error, "");
    }
}

TEST(FuzzRegressionsCli, LineOverTheLimitIsRefused) {
    for (const std::size_t chunk : {1, 3, 8}) {
        std::string error;
        const std::vector<std::string> lines = read_lines("ok\n123456789\n", chunk, 8, error);
        EXPECT_EQ(lines, std::vector<std::string>{"ok"});
        EXPECT_EQ(error, "line 2 is longer than 8 bytes");
        read_lines("12345678\r\n", chunk, 8, error); // 9 bytes before the "\n"
        EXPECT_EQ(error, "line 1 is longer than 8 bytes");
    }
}
