#pragma once
// What every gr1x command shares: options, exit codes (CONTRACT §4), loading a spec with
// diagnostics, progress on a terminal, and writing results (atomically with -o).

#include <gr1x/gr1x.hpp>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace gr1x::cli {

enum exit_code : int {
    exit_ok = 0,
    exit_bad_input = 1,
    exit_usage = 2,
    exit_limit = 3,
    exit_internal = 4,
    exit_verify_failed = 5,
    exit_realizable = 10,
    exit_unrealizable = 20,
};

/// A failure that ends the command with `code` after printing `message` to stderr.
struct failure {
    int code;
    std::string message;
};

struct common_options {
    std::string spec_path;
    std::string format;
    std::string init;
    unsigned threads = 0;
    std::uint64_t max_states = 0;
    std::uint64_t max_memory_mib = 0;
    double max_seconds = 0;
    bool json = false;
    std::string output;
    bool quiet = false;
    bool all_variables = false;
    bool on_the_fly = false;

    /// Adds SPEC and the options every command that builds a game takes (--json when `json_result`).
    void add_to(CLI::App& command, bool json_result);
    /// Adds SPEC, --format, --init, --threads, --max-states and --max-memory only.
    void add_game_options(CLI::App& command);
    /// Adds --max-seconds.
    void add_time_limit(CLI::App& command);
    /// Adds --on-the-fly: for a safety spec, `what` comes from solve_on_the_fly.
    void add_on_the_fly(CLI::App& command, const std::string& what);
    /// --init, or the default of the spec's format.
    gr1x::init_mode init_mode(input_format spec_format) const;
};

struct loaded_spec {
    gr1x::spec spec;
    input_format format;
    double parse_seconds;
    std::optional<gr1x::workspace> workspace;  ///< ltlmop specs: their region map
    std::optional<std::uint32_t> location_variable;  ///< ltlmop specs: the robot's location
};

/// Adds SPEC and --format.
void add_spec_options(CLI::App& command, std::string& spec_path, std::string& format);

/// Parses the spec named on the command line; bad input becomes failure{exit_bad_input}. Starts
/// the time limit of --max-seconds first.
loaded_spec load_spec(const common_options& o);

/// From now on, once `seconds` have passed (0: never), ends the process with exit code 3 and
/// a message saying what it was doing (note_work), unless write_output has begun writing the
/// result: a watchdog thread does it, so that the limit holds wherever the work is.
void start_time_limit(double seconds);

/// Names the work under way, for the message of the time limit.
void note_work(std::string text);

/// One self-overwriting status line on stderr, shown only on a terminal and only once the
/// work has taken more than a second; erased when it goes. What it shows, or else `work`, is
/// the work under way (note_work).
class progress_line {
public:
    progress_line(bool enabled, std::string work);
    ~progress_line();
    progress_line(const progress_line&) = delete;
    progress_line& operator=(const progress_line&) = delete;
    void show(const std::string& text);

private:
    bool enabled_;
    bool shown_ = false;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// How far a game is built, for a progress line: "N states (M expanded), E edges".
std::string build_progress_text(const compile_progress& p);

/// Builds the game, showing progress on stderr when it is a terminal and the work is slow.
game build_game(const loaded_spec& s, const common_options& o, double& seconds);

/// solve_on_the_fly with `options` and the limits of `o`, showing progress on stderr when it is
/// a terminal and the work is slow; nullopt for a spec it does not apply to.
std::optional<on_the_fly_result> explore_safety_spec(const loaded_spec& s, const common_options& o,
                                                     on_the_fly_options options, double& seconds);

/// What --on-the-fly says on stderr (unless quiet) for a spec it does not apply to.
void say_whole_game_needed(const common_options& o);

/// Solves the game, showing progress on stderr when it is a terminal and the work is slow.
solve_result solve_game(const game& g, const common_options& o, solve_options options, double& seconds);

/// Writes the command's result to stdout, or atomically to the -o file.
void write_output(const common_options& o, const std::string& text);

/// Seconds since `start`.
double seconds_since(std::chrono::steady_clock::time_point start);

/// Peak resident memory of this process so far, in KiB.
std::uint64_t peak_rss_kib();

/// Runs a command body, turning failures and exceptions into messages and exit codes.
int run_command(const std::function<int()>& body);

}  // namespace gr1x::cli
