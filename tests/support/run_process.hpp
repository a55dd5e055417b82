#pragma once
// Runs a command line (through /bin/sh) and captures its exit code, stdout, stderr and peak
// memory; and small file helpers for the command-line tests.

#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace gr1x::test {

struct process_result {
    int exit_code = -1;
    std::string out;
    std::string err;
    long peak_rss_kib = 0;  ///< the largest resident set of the shell and what it ran
};

inline std::string read_file(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Writes `text` to a file under /tmp named after `name` and returns its path.
inline std::string write_temp(const std::string& name, const std::string& text) {
    const std::string path = "/tmp/gr1x_cli_test_" + name;
    std::ofstream(path) << text;
    return path;
}

inline std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

inline process_result run_process(const std::string& command) {
    char out_name[] = "/tmp/gr1x_test_out_XXXXXX";
    char err_name[] = "/tmp/gr1x_test_err_XXXXXX";
    const int out_fd = mkstemp(out_name);
    const int err_fd = mkstemp(err_name);
    close(out_fd);
    close(err_fd);
    const std::string full = command + " >" + out_name + " 2>" + err_name;
    process_result r;
    // wait4, not std::system: its usage is this child's (and what the child waited for) alone,
    // where getrusage(RUSAGE_CHILDREN) would be the largest of every child so far.
    const char* argv[] = {"sh", "-c", full.c_str(), nullptr};
    pid_t pid = 0;
    int status = 0;
    rusage usage{};
    if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) == 0) {
        while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
        }
        r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        r.peak_rss_kib = usage.ru_maxrss;
    }
    r.out = read_file(out_name);
    r.err = read_file(err_name);
    std::remove(out_name);
    std::remove(err_name);
    return r;
}

}  // namespace gr1x::test
