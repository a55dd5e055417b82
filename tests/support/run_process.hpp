#pragma once
// Runs a command line (through /bin/sh) and captures its exit code, stdout and stderr; and
// small file helpers for the command-line tests.

#include <sys/wait.h>

#include <array>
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
    const int status = std::system(full.c_str());
    process_result r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_file(out_name);
    r.err = read_file(err_name);
    std::remove(out_name);
    std::remove(err_name);
    return r;
}

}  // namespace gr1x::test
