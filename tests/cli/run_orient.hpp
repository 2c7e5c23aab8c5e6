// tests/cli/run_orient.hpp: runs the built `orient` program as a child process (fork, execv),
// with its standard input from a file and its standard output and error captured in files,
// and reports its exit status, output and peak memory (getrusage through wait4).
//
// ORIENT_CLI_WRAPPER: when this environment variable is set (words separated by spaces, such as
// "valgrind --tool=memcheck --error-exitcode=99 --log-file=/tmp/vg.%p.log"), the `orient`
// program (a program whose file name is "orient") is run under it; scripts/valgrind.sh uses it.
// Other programs (bash in a pipeline test) are run as they are.
#pragma once

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/select.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace orient::test::cli {

/// A temporary directory, removed (with its files) on destruction.
class TempDir {
public:
    TempDir() {
        const char* base = std::getenv("TMPDIR");
        std::string templ = std::string(base && *base ? base : "/tmp") + "/orient-cli-XXXXXX";
        std::vector<char> buf(templ.begin(), templ.end());
        buf.push_back('\0');
        if (!::mkdtemp(buf.data())) throw std::runtime_error("mkdtemp failed");
        path_ = buf.data();
    }
    ~TempDir() {
        const std::string cmd = "rm -rf '" + path_ + "'";
        if (std::system(cmd.c_str()) != 0) {
        }
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::string& path() const { return path_; }
    std::string file(const std::string& name) const { return path_ + "/" + name; }
    /// The names of the files in the directory (to find temporaries left behind).
    std::vector<std::string> listing() const {
        std::vector<std::string> names;
        const std::string cmd = "ls -A '" + path_ + "'";
        FILE* p = ::popen(cmd.c_str(), "r");
        if (!p) return names;
        char line[4096];
        while (std::fgets(line, sizeof line, p)) {
            std::string s(line);
            if (!s.empty() && s.back() == '\n') s.pop_back();
            names.push_back(s);
        }
        ::pclose(p);
        return names;
    }

private:
    std::string path_;
};

inline std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void write_file(const std::string& path, const std::string& content) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << content;
}

/// The command line that runs `program` with `args` (after the program name): the program
/// itself, or under ORIENT_CLI_WRAPPER (see the file comment) when it is orient.
inline std::vector<std::string> command_line(const std::string& program,
                                             const std::vector<std::string>& args) {
    std::vector<std::string> argv;
    const char* wrapper = std::getenv("ORIENT_CLI_WRAPPER");
    const std::size_t slash = program.rfind('/');
    const std::string base = slash == std::string::npos ? program : program.substr(slash + 1);
    if (wrapper && *wrapper && base == "orient") {
        std::istringstream words(wrapper);
        for (std::string w; words >> w;)
            argv.push_back(w);
    }
    argv.push_back(program);
    argv.insert(argv.end(), args.begin(), args.end());
    return argv;
}

/// execv of a command line from command_line (execvp when wrapped: the wrapper is found on
/// PATH). Returns only on failure.
inline void exec_command(std::vector<std::string>& argv_s) {
    std::vector<char*> argv;
    for (std::string& a : argv_s)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    if (argv_s.front().find('/') == std::string::npos)
        ::execvp(argv[0], argv.data());
    else
        ::execv(argv[0], argv.data());
}

/// What a run of the program did.
struct RunResult {
    int status = -1;      ///< exit status (when exited)
    bool exited = false;  ///< ended by exit, not by a signal
    int signal = 0;       ///< the signal that ended it, if any
    std::string out, err; ///< standard output (unless redirected elsewhere) and error
    long max_rss_kb = 0;  ///< peak resident memory of the child, in KiB
};

/// How to run it.
struct RunSpec {
    std::vector<std::string> args;   ///< after the program name
    std::string input;               ///< standard input's content (ignored when stdin_path set)
    std::string stdin_path;          ///< read standard input from this file instead
    std::string stdout_path;         ///< send standard output here instead of capturing it
    bool stdout_closed_pipe = false; ///< standard output is a pipe whose reader has gone
    bool stdout_closed = false;      ///< no standard output at all (descriptor 1 closed)
    bool stdin_closed = false;       ///< no standard input at all (descriptor 0 closed)
};

inline RunResult run_program(const std::string& program, const RunSpec& spec, const TempDir& dir) {
    const std::string in_path = spec.stdin_path.empty() ? dir.file(".stdin") : spec.stdin_path;
    if (spec.stdin_path.empty()) write_file(in_path, spec.input);
    const std::string out_path = dir.file(".stdout"), err_path = dir.file(".stderr");
    int pipe_fds[2] = {-1, -1};
    if (spec.stdout_closed_pipe && ::pipe(pipe_fds) != 0) throw std::runtime_error("pipe");

    std::vector<std::string> argv_s = command_line(program, spec.args);

    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
        const int in = ::open(in_path.c_str(), O_RDONLY);
        int out;
        if (spec.stdout_closed_pipe) {
            out = pipe_fds[1];
            ::close(pipe_fds[0]); // the reader is gone before the program writes
        } else {
            const std::string& p = spec.stdout_path.empty() ? out_path : spec.stdout_path;
            out = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        }
        const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (in < 0 || out < 0 || err < 0) ::_exit(126);
        ::dup2(in, 0);
        ::dup2(out, 1);
        ::dup2(err, 2);
        if (spec.stdin_closed) ::close(0);
        if (spec.stdout_closed) ::close(1);
        ::signal(SIGPIPE, SIG_DFL); // as a shell would start it
        exec_command(argv_s);
        ::_exit(127);
    }
    if (spec.stdout_closed_pipe) {
        ::close(pipe_fds[0]);
        ::close(pipe_fds[1]);
    }
    int wstatus = 0;
    struct rusage usage {};
    while (::wait4(pid, &wstatus, 0, &usage) < 0)
        if (errno != EINTR) throw std::runtime_error("wait4 failed");
    RunResult r;
    r.exited = WIFEXITED(wstatus);
    if (r.exited) r.status = WEXITSTATUS(wstatus);
    if (WIFSIGNALED(wstatus)) r.signal = WTERMSIG(wstatus);
    if (!spec.stdout_closed_pipe && spec.stdout_path.empty()) r.out = read_file(out_path);
    r.err = read_file(err_path);
    r.max_rss_kb = usage.ru_maxrss;
    ::unlink(out_path.c_str());
    ::unlink(err_path.c_str());
    if (spec.stdin_path.empty()) ::unlink(in_path.c_str());
    return r;
}

/// The program with its standard input and output on pipes, for a conversation: write a line,
/// read the answer before writing the next. Standard error goes to /dev/null.
class Conversation {
public:
    Conversation(const std::string& program, std::vector<std::string> args) {
        int to_child[2], from_child[2];
        if (::pipe(to_child) != 0 || ::pipe(from_child) != 0) throw std::runtime_error("pipe");
        std::vector<std::string> argv_s = command_line(program, args);
        pid_ = ::fork();
        if (pid_ < 0) throw std::runtime_error("fork failed");
        if (pid_ == 0) {
            ::dup2(to_child[0], 0);
            ::dup2(from_child[1], 1);
            const int null = ::open("/dev/null", O_WRONLY);
            ::dup2(null, 2);
            ::close(to_child[1]);
            ::close(from_child[0]);
            exec_command(argv_s);
            ::_exit(127);
        }
        ::close(to_child[0]);
        ::close(from_child[1]);
        in_ = to_child[1];
        out_ = from_child[0];
    }
    ~Conversation() { finish(); }
    Conversation(const Conversation&) = delete;
    Conversation& operator=(const Conversation&) = delete;

    void send(const std::string& text) {
        if (::write(in_, text.data(), text.size()) != static_cast<ssize_t>(text.size()))
            throw std::runtime_error("write to child failed");
    }
    /// One line of the child's output (without "\n"), or "<timeout>" after `seconds`.
    std::string receive_line(int seconds = 20) {
        std::string line;
        for (;;) {
            struct timeval tv {
                seconds, 0
            };
            fd_set set;
            FD_ZERO(&set);
            FD_SET(out_, &set);
            if (::select(out_ + 1, &set, nullptr, nullptr, &tv) <= 0) return "<timeout>";
            char c;
            if (::read(out_, &c, 1) != 1) return line + "<eof>";
            if (c == '\n') return line;
            line += c;
        }
    }
    /// Closes the child's input and waits for it; returns its exit status (-1 if signalled).
    int finish() {
        if (pid_ <= 0) return status_;
        ::close(in_);
        ::close(out_);
        int w = 0;
        while (::waitpid(pid_, &w, 0) < 0 && errno == EINTR) {
        }
        pid_ = 0;
        status_ = WIFEXITED(w) ? WEXITSTATUS(w) : -1;
        return status_;
    }

private:
    pid_t pid_ = 0;
    int in_ = -1, out_ = -1;
    int status_ = -1;
};

} // namespace orient::test::cli
