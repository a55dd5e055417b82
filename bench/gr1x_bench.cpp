// gr1x_bench: runs `gr1x check SPEC --json --quiet` on every spec of a corpus, one child
// process per spec, and prints one row per spec: verdict, game size, phase times, whole-process
// wall time, throughput and peak memory. With --expected it compares against the verdicts and
// run times of slugs listed in a corpus' EXPECTED.md. See bench/README.md.

#include "spec_files.hpp"

#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#ifndef GR1X_BENCH_DEFAULT_GR1X
#define GR1X_BENCH_DEFAULT_GR1X "gr1x"
#endif

namespace fs = std::filesystem;
using gr1x::bench::collect_specs;
using gr1x::bench::spec_file;
using gr1x::bench::usage_failure;

namespace {

// Exit codes of gr1x (CONTRACT §4).
constexpr int exit_bad_input = 1;
constexpr int exit_usage = 2;
constexpr int exit_limit = 3;
constexpr int exit_realizable = 10;
constexpr int exit_unrealizable = 20;

// Thresholds of the summary line "fast specs".
constexpr double slugs_fast_seconds = 1.0;
constexpr double gr1x_fast_seconds = 0.020;

struct options {
    std::string gr1x = GR1X_BENCH_DEFAULT_GR1X;
    double timeout = 60;
    unsigned runs = 1;
    std::string init = "ae";
    std::optional<std::string> threads;
    std::optional<std::string> max_memory;
    bool on_the_fly = false;
    std::optional<fs::path> expected;
    bool markdown = false;
    std::vector<std::string> inputs;
};


bool all_digits(std::string_view s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

void add_options(CLI::App& app, options& o) {
    // --threads and --max-memory go to gr1x as given, so they are kept as text: plain digits.
    const auto non_negative_integer = [](const std::string& v) {
        return all_digits(v) ? std::string() : "not a non-negative integer: '" + v + "'";
    };
    app.add_option("--gr1x", o.gr1x, "the gr1x binary")->type_name("PATH")->capture_default_str();
    app.add_option("--timeout", o.timeout, "kill a run after this wall time")
        ->type_name("SECONDS")
        ->capture_default_str()
        ->check(
            [](const std::string& v) {
                char* end = nullptr;
                const double seconds = std::strtod(v.c_str(), &end);
                return end != v.c_str() && *end == '\0' && seconds > 0
                           ? std::string()
                           : "not a positive number of seconds: '" + v + "'";
            },
            "POSITIVE");
    app.add_option("--runs", o.runs,
                   "runs of each spec; its row is the run of median wall time (a run that decides nothing ends "
                   "the series)")
        ->type_name("N")
        ->capture_default_str()
        ->check(CLI::Range(1U, 1000U));
    app.add_option("--init", o.init, "initial-state semantics passed to gr1x")
        ->capture_default_str()
        ->check(CLI::IsMember({"ae", "all"}));
    app.add_option("--threads", o.threads, "passed to gr1x (default: gr1x's default, all cores)")
        ->type_name("N")
        ->check(non_negative_integer, "UINT");
    app.add_option("--max-memory", o.max_memory, "passed to gr1x (default: gr1x's default, 3/4 of the RAM)")
        ->type_name("MIB")
        ->check(non_negative_integer, "UINT");
    app.add_flag("--on-the-fly", o.on_the_fly,
                 "passed to gr1x: safety specs are solved exploring only the states the verdict needs (the counts "
                 "are then of the explored part)");
    app.add_option("--expected", o.expected,
                   "slugs' EXPECTED.md: adds expected verdict, MATCH/MISMATCH, slugs seconds")
        ->type_name("FILE");
    app.add_flag("--markdown", o.markdown, "print a markdown table instead of aligned text");
    app.add_option("FILE_OR_DIR", o.inputs,
                   "spec files, or directories searched recursively for *.slugsin and *.structuredslugs")
        ->required();
}

// ---------------------------------------------------------------------------------------
// EXPECTED.md: | file | ae | all | slugs s (ae) | max RSS kB | ... |

struct expectation {
    std::string ae;   ///< yes, no, unknown, or "—" (not measured)
    std::string all;
    std::optional<double> slugs_seconds;
};

struct expected_table {
    fs::path folder;  ///< the corpus folder: paths in the table are relative to it
    std::map<std::string, expectation> rows;
};

std::string trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos) return {};
    const auto last = s.find_last_not_of(" \t\r\n");
    return std::string(s.substr(first, last - first + 1));
}

std::vector<std::string> split_row(std::string_view line) {
    std::vector<std::string> cells;
    line = line.substr(1);  // the leading '|'
    while (!line.empty()) {
        const auto bar = line.find('|');
        cells.push_back(trim(line.substr(0, bar)));
        if (bar == std::string_view::npos) break;
        line = line.substr(bar + 1);
    }
    if (!cells.empty() && cells.back().empty()) cells.pop_back();  // after the trailing '|'
    return cells;
}

std::optional<double> parse_double(const std::string& s) {
    double v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return v;
}

expected_table read_expected(const fs::path& file) {
    std::ifstream in(file);
    if (!in) throw usage_failure{fmt::format("cannot read '{}'", file.string())};
    expected_table t;
    t.folder = fs::weakly_canonical(fs::absolute(file)).parent_path();
    std::optional<std::size_t> col_file, col_ae, col_all, col_slugs;
    std::string line;
    while (std::getline(in, line)) {
        const std::string row = trim(line);
        if (row.empty() || row[0] != '|') continue;
        const std::vector<std::string> cells = split_row(row);
        if (cells.empty() || cells[0].starts_with("---") || cells[0].starts_with(":-")) continue;
        if (!col_file) {  // the header row names the columns
            for (std::size_t k = 0; k < cells.size(); ++k) {
                if (cells[k] == "file") col_file = k;
                else if (cells[k] == "ae") col_ae = k;
                else if (cells[k] == "all") col_all = k;
                else if (cells[k].starts_with("slugs s")) col_slugs = k;
            }
            if (!col_file || !col_ae || !col_all)
                throw usage_failure{fmt::format("{}: the table has no 'file', 'ae' and 'all' columns", file.string())};
            continue;
        }
        auto cell = [&](std::optional<std::size_t> k) { return k && *k < cells.size() ? cells[*k] : std::string(); };
        expectation e{cell(col_ae), cell(col_all), parse_double(cell(col_slugs))};
        t.rows[fs::path(cell(col_file)).lexically_normal().generic_string()] = std::move(e);
    }
    if (!col_file) throw usage_failure{fmt::format("{}: no markdown table found", file.string())};
    return t;
}

const expectation* find_expectation(const expected_table& t, const fs::path& spec) {
    std::error_code ec;
    const fs::path full = fs::weakly_canonical(fs::absolute(spec), ec);
    if (ec) return nullptr;
    const fs::path rel = full.lexically_relative(t.folder);
    if (rel.empty() || *rel.begin() == "..") return nullptr;
    if (auto it = t.rows.find(rel.generic_string()); it != t.rows.end()) return &it->second;
    // "For .structuredslugs files the verdict is that of the .slugsin compiled from them."
    if (rel.extension() == ".structuredslugs") {
        fs::path as_slugsin = rel;
        as_slugsin.replace_extension(".slugsin");
        if (auto it = t.rows.find(as_slugsin.generic_string()); it != t.rows.end()) return &it->second;
    }
    return nullptr;
}

// ---------------------------------------------------------------------------------------
// Running one child.

struct child_result {
    bool started = false;
    bool timed_out = false;  ///< killed by us at the timeout
    int exit_code = -1;      ///< when it exited normally
    int signal = 0;          ///< when a signal ended it
    double wall_seconds = 0;
    std::uint64_t max_rss_kib = 0;
    std::string out;
    std::string err;
};

bool drain(int fd, std::string& into) {  // false at end of file
    char buffer[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n > 0) {
            into.append(buffer, static_cast<std::size_t>(n));
            continue;
        }
        if (n < 0 && errno == EINTR) continue;
        if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return true;
        return false;
    }
}

child_result run_child(const std::vector<std::string>& argv, double timeout_seconds) {
    child_result r;
    int out_pipe[2];
    int err_pipe[2];
    if (pipe2(out_pipe, O_CLOEXEC) != 0) return r;
    if (pipe2(err_pipe, O_CLOEXEC) != 0) {
        ::close(out_pipe[0]);
        ::close(out_pipe[1]);
        return r;
    }
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);

    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    const auto deadline = start + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(timeout_seconds));
    const pid_t pid = fork();
    if (pid == 0) {
        // Child: stdin from /dev/null, stdout and stderr into the pipes (dup2 clears O_CLOEXEC).
        const int null_fd = ::open("/dev/null", O_RDONLY);
        if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
        ::dup2(out_pipe[1], STDOUT_FILENO);
        ::dup2(err_pipe[1], STDERR_FILENO);
        ::execvp(args[0], args.data());
        const char message[] = "gr1x_bench: cannot execute the gr1x binary\n";
        [[maybe_unused]] const ssize_t ignored = ::write(STDERR_FILENO, message, sizeof message - 1);
        ::_exit(127);
    }
    ::close(out_pipe[1]);
    ::close(err_pipe[1]);
    if (pid < 0) {
        ::close(out_pipe[0]);
        ::close(err_pipe[0]);
        return r;
    }
    r.started = true;
    for (int fd : {out_pipe[0], err_pipe[0]}) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);

    // Wait for output, the child's exit (through a pidfd, so the wall time is exact) or the deadline.
#ifdef SYS_pidfd_open
    const int pidfd = static_cast<int>(::syscall(SYS_pidfd_open, pid, 0));  // glibc's wrapper lacks extern "C" in 2.36
#else
    const int pidfd = -1;
#endif
    bool out_open = true, err_open = true, exited = false;
    while (!exited) {
        const auto now = clock::now();
        if (now >= deadline && !r.timed_out) {
            ::kill(pid, SIGKILL);
            r.timed_out = true;
        }
        int wait_ms = r.timed_out ? 10
                                  : static_cast<int>(std::chrono::ceil<std::chrono::milliseconds>(deadline - now).count());
        if (pidfd < 0) wait_ms = std::min(wait_ms, 1);  // no pidfd: poll for the exit every millisecond
        pollfd fds[3];
        nfds_t count = 0;
        if (out_open) fds[count++] = {out_pipe[0], POLLIN, 0};
        if (err_open) fds[count++] = {err_pipe[0], POLLIN, 0};
        if (pidfd >= 0) fds[count++] = {pidfd, POLLIN, 0};
        const int ready = ::poll(fds, count, std::max(wait_ms, 0));
        if (ready < 0 && errno != EINTR) break;
        for (nfds_t k = 0; k < count && ready > 0; ++k) {
            if (fds[k].revents == 0) continue;
            if (fds[k].fd == out_pipe[0]) out_open = drain(out_pipe[0], r.out);
            else if (fds[k].fd == err_pipe[0]) err_open = drain(err_pipe[0], r.err);
            else exited = true;
        }
        if (pidfd < 0) {
            siginfo_t info{};
            if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid)
                exited = true;
        }
    }
    int status = 0;
    rusage usage{};
    while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
    }
    r.wall_seconds = std::chrono::duration<double>(clock::now() - start).count();
    // Whatever the child wrote just before it exited.
    if (out_open) drain(out_pipe[0], r.out);
    if (err_open) drain(err_pipe[0], r.err);
    ::close(out_pipe[0]);
    ::close(err_pipe[0]);
    if (pidfd >= 0) ::close(pidfd);
    r.max_rss_kib = static_cast<std::uint64_t>(usage.ru_maxrss);
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    else if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
    return r;
}

// ---------------------------------------------------------------------------------------
// One row.

enum class outcome { yes, no, limit, timeout, error };

struct row {
    std::string file;
    outcome verdict = outcome::error;
    std::string verdict_text;
    std::string expected = "";  ///< yes/no/unknown/—; empty without --expected
    std::string match = "";     ///< MATCH, MISMATCH or -
    std::optional<double> slugs_seconds;
    std::optional<std::uint64_t> states, choices, edges, edge_visits;
    std::optional<double> parse_s, compile_s, solve_s;
    bool complete = true;
    bool internal_failure = false;  ///< exit code 4 or another unexpected code, or a crash
    double wall_s = 0;
    double rss_mib = 0;
    std::string note;
};

// The first non-empty line of gr1x's stderr (the error message, or the first of several).
std::string first_line(const std::string& text) {
    std::string line;
    for (std::size_t begin = 0; begin < text.size() && line.empty();) {
        const auto end = std::min(text.find('\n', begin), text.size());
        line = trim(std::string_view(text).substr(begin, end - begin));
        begin = end + 1;
    }
    if (line.starts_with("gr1x: ")) line.erase(0, 6);
    if (line.starts_with("error: ")) line.erase(0, 7);
    constexpr std::size_t max_note = 110;
    if (line.size() > max_note) line = line.substr(0, max_note - 3) + "...";
    return line;
}

row make_row(const spec_file& spec, const child_result& c, double timeout) {
    row r;
    r.file = spec.shown;
    r.wall_s = c.wall_seconds;
    r.rss_mib = static_cast<double>(c.max_rss_kib) / 1024.0;
    if (!c.started) {
        r.verdict = outcome::error;
        r.verdict_text = "error (fork)";
        r.note = std::strerror(errno);
        r.internal_failure = true;
        return r;
    }
    if (c.timed_out) {
        r.verdict = outcome::timeout;
        r.verdict_text = "timeout";
        r.note = fmt::format("killed after {:g} s", timeout);
        return r;
    }
    if (c.signal != 0) {
        // SIGKILL that we did not send is almost always the kernel's OOM killer.
        r.verdict = c.signal == SIGKILL ? outcome::limit : outcome::error;
        r.verdict_text = fmt::format("{} (sig {})", c.signal == SIGKILL ? "limit" : "error", c.signal);
        r.note = c.signal == SIGKILL ? "killed by SIGKILL (out of memory?)" : strsignal(c.signal);
        r.internal_failure = c.signal != SIGKILL;
        return r;
    }
    if (c.exit_code == exit_realizable || c.exit_code == exit_unrealizable) {
        const nlohmann::json j = nlohmann::json::parse(c.out, nullptr, false);
        const bool ok = j.is_object() && j.contains("realizable") && j["realizable"].is_boolean() &&
                        j["realizable"].get<bool>() == (c.exit_code == exit_realizable);
        if (!ok) {
            r.verdict = outcome::error;
            r.verdict_text = fmt::format("error ({})", c.exit_code);
            r.note = "no valid --json object on stdout, or it disagrees with the exit code";
            r.internal_failure = true;
            return r;
        }
        r.verdict = c.exit_code == exit_realizable ? outcome::yes : outcome::no;
        r.verdict_text = r.verdict == outcome::yes ? "yes" : "no";
        auto count = [&](const char* key) -> std::optional<std::uint64_t> {
            if (j.contains(key) && j[key].is_number_unsigned()) return j[key].get<std::uint64_t>();
            return std::nullopt;
        };
        auto seconds = [&](const char* key) -> std::optional<double> {
            if (j.contains("seconds") && j["seconds"].is_object() && j["seconds"].contains(key) &&
                j["seconds"][key].is_number())
                return j["seconds"][key].get<double>();
            return std::nullopt;
        };
        r.states = count("states");
        r.choices = count("env_nodes");
        r.edges = count("edges");
        r.edge_visits = count("edge_visits");
        r.parse_s = seconds("parse");
        r.compile_s = seconds("compile");
        r.solve_s = seconds("solve");
        r.complete = !(j.contains("complete") && j["complete"].is_boolean() && !j["complete"].get<bool>());
        if (j.value("solver", "") == "on-the-fly")
            r.note = "on the fly: " + std::to_string(j.value("expanded_states", std::uint64_t{0})) + " states expanded";
        else if (!r.complete)
            r.note = "solver stopped early";
        return r;
    }
    r.verdict = c.exit_code == exit_limit ? outcome::limit : outcome::error;
    r.verdict_text = fmt::format("{} ({})", c.exit_code == exit_limit ? "limit" : "error", c.exit_code);
    r.note = first_line(c.err);
    r.internal_failure = c.exit_code != exit_limit && c.exit_code != exit_bad_input && c.exit_code != exit_usage;
    if (r.note.empty()) {
        if (c.exit_code == exit_bad_input) r.note = "bad input";
        else if (c.exit_code == exit_usage) r.note = "bad usage";
        else if (c.exit_code == 127) r.note = "cannot execute the gr1x binary";
    }
    return r;
}

bool decided(const row& r) { return r.verdict == outcome::yes || r.verdict == outcome::no; }

// The row of the run of median wall time among o.runs runs of `argv` (for an even count, the
// faster of the middle two). A run that decides nothing (limit, timeout, error) is the row at
// once, and so is a verdict that differs from the first run's, as an error: gr1x's verdict does
// not depend on the run.
row median_run(const spec_file& spec, const std::vector<std::string>& argv, const options& o) {
    std::vector<row> runs;
    for (unsigned k = 0; k < o.runs; ++k) {
        row r = make_row(spec, run_child(argv, o.timeout), o.timeout);
        if (!decided(r)) return r;
        if (!runs.empty() && r.verdict != runs.front().verdict) {
            r.note = fmt::format("run {} said {}, run 1 said {}", k + 1, r.verdict_text, runs.front().verdict_text);
            r.verdict = outcome::error;
            r.verdict_text = "error (runs differ)";
            r.internal_failure = true;
            return r;
        }
        runs.push_back(std::move(r));
    }
    std::sort(runs.begin(), runs.end(), [](const row& a, const row& b) { return a.wall_s < b.wall_s; });
    return std::move(runs[(runs.size() - 1) / 2]);
}

// ---------------------------------------------------------------------------------------
// Output.

std::string si(double v) {  // 12.3M
    if (!std::isfinite(v)) return "-";
    if (v < 1e3) return fmt::format("{:.0f}", v);
    if (v < 1e6) return fmt::format("{:.1f}k", v / 1e3);
    if (v < 1e9) return fmt::format("{:.1f}M", v / 1e6);
    return fmt::format("{:.2f}G", v / 1e9);
}

std::string opt_count(std::optional<std::uint64_t> v) { return v ? fmt::format("{}", *v) : "-"; }
std::string opt_seconds(std::optional<double> v) { return v ? fmt::format("{:.4f}", *v) : "-"; }
std::string rate(std::optional<std::uint64_t> n, std::optional<double> s) {
    if (!n || !s || *s <= 0) return "-";
    return si(static_cast<double>(*n) / *s);
}

struct column {
    std::string title;
    std::size_t width;
    bool left;
};

class table {
public:
    table(bool markdown, std::vector<column> columns) : markdown_(markdown), columns_(std::move(columns)) {}

    void header() const {
        std::vector<std::string> titles;
        for (const column& c : columns_) titles.push_back(c.title);
        print(titles);
        if (markdown_) {
            std::string line = "|";
            for (const column& c : columns_) line += c.left ? "---|" : "---:|";
            std::puts(line.c_str());
        } else {
            std::size_t total = 0;
            for (const column& c : columns_) total += c.width + 2;
            std::puts(std::string(total, '-').c_str());
        }
    }

    void print(const std::vector<std::string>& cells) const {
        std::string line = markdown_ ? "|" : "";
        for (std::size_t k = 0; k < cells.size(); ++k) {
            const column& c = columns_[k];
            if (markdown_) {
                std::string cell = cells[k];
                for (std::size_t p = 0; (p = cell.find('|', p)) != std::string::npos; p += 2) cell.replace(p, 1, "\\|");
                line += " " + cell + " |";
            } else if (k + 1 == cells.size() && c.left) {
                line += cells[k];  // the last column is not padded
            } else {
                line += c.left ? fmt::format("{:<{}}", cells[k], c.width) : fmt::format("{:>{}}", cells[k], c.width);
                line += "  ";
            }
        }
        while (!markdown_ && !line.empty() && line.back() == ' ') line.pop_back();
        std::puts(line.c_str());
        std::fflush(stdout);
    }

private:
    bool markdown_;
    std::vector<column> columns_;
};

int run(const options& o) {
    const std::vector<spec_file> specs = collect_specs(o.inputs);
    if (specs.empty()) throw usage_failure{"no *.slugsin or *.structuredslugs files found"};
    std::optional<expected_table> expected;
    if (o.expected) expected = read_expected(*o.expected);
    if (o.gr1x.find('/') != std::string::npos && ::access(o.gr1x.c_str(), X_OK) != 0)
        throw usage_failure{fmt::format("cannot execute '{}' (use --gr1x PATH)", o.gr1x)};

    std::size_t file_width = 4;
    for (const spec_file& s : specs) file_width = std::max(file_width, s.shown.size());

    std::vector<column> columns = {{"file", file_width, true}, {"gr1x", 13, true}};
    if (expected) {
        columns.push_back({"expect", 7, true});
        columns.push_back({"match", 8, true});
        columns.push_back({"slugs s", 7, false});
    }
    for (column c : std::vector<column>{{"states", 10, false},
                                        {"choices", 10, false},
                                        {"edges", 11, false},
                                        {"parse s", 8, false},
                                        {"compile s", 9, false},
                                        {"solve s", 8, false},
                                        {"wall s", 8, false},
                                        {"build e/s", 9, false},
                                        {"solve v/s", 9, false},
                                        {"RSS MiB", 8, false},
                                        {"B/edge", 8, false},
                                        {"note", 4, true}})
        columns.push_back(std::move(c));
    const table out(o.markdown, columns);

    const std::string settings =
        fmt::format("gr1x_bench: {} specs, gr1x = {}, --init {}, --threads {}, --max-memory {}{}, timeout {:g} s, "
                    "{} run{} each{}",
                    specs.size(), o.gr1x, o.init, o.threads.value_or("default"), o.max_memory.value_or("default"),
                    o.on_the_fly ? ", --on-the-fly" : "",
                    o.timeout, o.runs, o.runs == 1 ? "" : "s", o.runs == 1 ? "" : " (the row of median wall time)");
    std::puts(o.markdown ? ("*" + settings + "*\n").c_str() : (settings + "\n").c_str());
    out.header();

    std::vector<row> rows;
    for (const spec_file& spec : specs) {
        std::vector<std::string> argv = {o.gr1x, "check", spec.path.string(), "--json", "--quiet", "--init", o.init};
        if (o.threads) argv.insert(argv.end(), {"--threads", *o.threads});
        if (o.max_memory) argv.insert(argv.end(), {"--max-memory", *o.max_memory});
        if (o.on_the_fly) argv.push_back("--on-the-fly");
        row r = median_run(spec, argv, o);
        if (expected) {
            const expectation* e = find_expectation(*expected, spec.path);
            if (e) {
                r.expected = o.init == "ae" ? e->ae : e->all;
                r.slugs_seconds = e->slugs_seconds;
            } else {
                r.expected = "?";
            }
            const bool known = r.expected == "yes" || r.expected == "no";
            r.match = known && decided(r) ? ((r.expected == "yes") == (r.verdict == outcome::yes) ? "MATCH" : "MISMATCH")
                                       : "-";
        }
        std::vector<std::string> cells = {r.file, r.verdict_text};
        if (expected) {
            cells.push_back(r.expected);
            cells.push_back(r.match);
            cells.push_back(r.slugs_seconds ? fmt::format("{:.2f}", *r.slugs_seconds) : "-");
        }
        const std::string bytes_per_edge =
            r.edges && *r.edges > 0 ? fmt::format("{:.1f}", r.rss_mib * 1048576.0 / static_cast<double>(*r.edges))
                                    : "-";
        for (std::string cell : {opt_count(r.states), opt_count(r.choices), opt_count(r.edges), opt_seconds(r.parse_s),
                                 opt_seconds(r.compile_s), opt_seconds(r.solve_s), fmt::format("{:.4f}", r.wall_s),
                                 rate(r.edges, r.compile_s), rate(r.edge_visits, r.solve_s),
                                 fmt::format("{:.1f}", r.rss_mib), bytes_per_edge, r.note})
            cells.push_back(std::move(cell));
        out.print(cells);
        rows.push_back(std::move(r));
    }

    // Summary.
    std::size_t yes = 0, no = 0, limits = 0, timeouts = 0, errors = 0;
    for (const row& r : rows) {
        switch (r.verdict) {
        case outcome::yes: ++yes; break;
        case outcome::no: ++no; break;
        case outcome::limit: ++limits; break;
        case outcome::timeout: ++timeouts; break;
        case outcome::error: ++errors; break;
        }
    }
    std::vector<std::string> lines;
    lines.push_back(fmt::format("{} specs: {} realizable, {} unrealizable, {} limit, {} timeout, {} error", rows.size(),
                                yes, no, limits, timeouts, errors));
    if (expected) {
        std::size_t match = 0, mismatch = 0, undecided_known = 0, unknown = 0;
        std::size_t fast = 0, fast_quick = 0, fast_decided = 0;
        double fast_slowest = 0;
        std::string mismatches;
        for (const row& r : rows) {
            const bool known = r.expected == "yes" || r.expected == "no";
            if (r.match == "MATCH") ++match;
            else if (r.match == "MISMATCH") {
                ++mismatch;
                mismatches += (mismatches.empty() ? "" : ", ") + r.file;
            } else if (known) ++undecided_known;
            else ++unknown;
            if (r.slugs_seconds && *r.slugs_seconds < slugs_fast_seconds && known) {
                ++fast;
                if (decided(r)) {
                    ++fast_decided;
                    if (r.wall_s < gr1x_fast_seconds) ++fast_quick;
                    fast_slowest = std::max(fast_slowest, r.wall_s);
                }
            }
        }
        lines.push_back(fmt::format("against {} (--init {}): {} MATCH, {} MISMATCH, {} with a known verdict not decided "
                                    "by gr1x (limit/timeout/error), {} without a known verdict (unknown, —, or not listed)",
                                    o.expected->string(), o.init, match, mismatch, undecided_known, unknown));
        if (!mismatches.empty()) lines.push_back("MISMATCH: " + mismatches);
        lines.push_back(fmt::format("of the {} specs slugs decides in under {:g} s, gr1x decided {} in under {:g} ms wall; "
                                    "it decided {} of them in all (slowest {:.1f} ms) and {} not (limit/timeout/error)",
                                    fast, slugs_fast_seconds, fast_quick, gr1x_fast_seconds * 1000, fast_decided,
                                    fast_slowest * 1000, fast - fast_decided));
    }
    std::puts("");
    for (const std::string& l : lines) std::puts(o.markdown ? ("- " + l).c_str() : l.c_str());
    // Failing status only for what needs a look: a wrong verdict, or gr1x crashing / failing internally.
    bool failed = false;
    for (const row& r : rows)
        failed = failed || r.match == "MISMATCH" || r.internal_failure;
    return failed ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Runs `gr1x check SPEC --json --quiet` on each spec (directories are searched recursively for "
                 "*.slugsin and *.structuredslugs) and prints one row per spec.",
                 "gr1x_bench"};
    options o;
    add_options(app, o);
    try {
        app.parse(argc, argv);
        return run(o);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : exit_usage;
    } catch (const usage_failure& f) {
        std::fprintf(stderr, "gr1x_bench: error: %s\n\n%s", f.message.c_str(), app.help().c_str());
        return exit_usage;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "gr1x_bench: error: %s\n", e.what());
        return exit_usage;
    }
}
