#include "common.hpp"
#include "allocator.hpp"

#include <fmt/core.h>

#include <fcntl.h>
#include <malloc.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <new>
#include <thread>

namespace gr1x::cli {

namespace {

// What the heap may hold beside the memory --max-memory bounds (cap_heap): the spec, the compiled
// formulas, and each thread's caches, which the library's estimates leave out.
constexpr std::uint64_t heap_beside_limit = std::uint64_t{64} << 20;
std::uint64_t heap_cap_bytes = 0;  // what load_spec set

}  // namespace

void add_spec_options(CLI::App& command, std::string& spec_path, std::string& format) {
    command.add_option("SPEC", spec_path, "the specification file")->required();
    command.add_option("--format", format, "input format; default: from the file name (.slugsin, .structuredslugs, .spec, .spc)")
        ->check(CLI::IsMember({"slugsin", "structuredslugs", "ltlmop", "spc"}));
}

void common_options::add_to(CLI::App& command, bool json_result) {
    add_game_options(command);
    add_time_limit(command);
    command.add_flag("--all-variables", all_variables,
                     "keep in the game states also the variables whose current value no transition formula reads "
                     "(a larger game, the same verdict)");
    if (json_result) command.add_flag("--json", json, "print the result as one JSON object");
    command.add_option("-o,--output", output, "write the result to this file (atomically) instead of stdout");
    command.add_flag("-q,--quiet", quiet, "print only the result, no sizes and no progress");
}

void common_options::add_game_options(CLI::App& command) {
    add_spec_options(command, spec_path, format);
    command.add_option("--init", init, "initial-state semantics: ae (every allowed input has a winning output; default "
                                       "for slugs formats) or all (every allowed state wins; default for ltlmop)")
        ->check(CLI::IsMember({"ae", "all"}));
    command.add_option("--threads", threads, "worker threads, at most the cores; 0 = all cores (games under 2^18 edges use one)")->default_val(0);
    command.add_option("--max-states", max_states, "stop with exit code 3 after this many states; 0 = no limit")
        ->default_val(0);
    command.add_option("--max-memory", max_memory_mib,
                       fmt::format("stop with exit code 3 when the game, or the game and the solver's working memory (and for synth and counter the "
                                   "machine), would need more MiB than this, or when all the memory in use would pass it by more "
                                   "than {} MiB; 0 = 3/4 of the RAM",
                                   heap_beside_limit >> 20))
        ->default_val(0);
}

void common_options::add_time_limit(CLI::App& command) {
    command.add_option("--max-seconds", max_seconds,
                       "stop with exit code 3 once this many seconds of wall time have passed, saying what was under way; 0 = no limit")
        ->default_val(0)
        ->check(CLI::Validator(
            [](const std::string& value) {
                char* end = nullptr;
                const double seconds = std::strtod(value.c_str(), &end);
                return end != value.c_str() && *end == '\0' && std::isfinite(seconds) && seconds >= 0 ? std::string() : "expected a number of seconds, 0 or more";
            },
            "", "seconds"));
}

void common_options::add_on_the_fly(CLI::App& command, const std::string& what) {
    command.add_flag("--on-the-fly", on_the_fly,
                     "for a spec whose system liveness lines are all true (or absent): " + what +
                         ", expanding only the states the verdict needs, on one thread; other specs build the whole game");
}

gr1x::init_mode common_options::init_mode(input_format spec_format) const {
    if (init.empty()) return default_init(spec_format);
    return init == "all" ? gr1x::init_mode::all : gr1x::init_mode::ae;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

namespace {

// Who ends the run: the command, writing its result, or the time limit's watchdog.
enum run_end : int { working, writing, timed_out };
std::atomic<int> run_end_state{working};

// Never destroyed: the watchdog may read them while main() returns.
std::mutex& work_mutex() {
    static auto* m = new std::mutex;
    return *m;
}
std::string& work_text() {
    static auto* t = new std::string;
    return *t;
}

// What note_work said last, for the messages of the limits.
std::string work_under_way() {
    const std::lock_guard lock(work_mutex());
    return work_text();
}

// Called before writing a result: after the time limit has struck, nothing is written and the
// watchdog ends the process.
void claim_output() {
    int expected = working;
    if (run_end_state.compare_exchange_strong(expected, writing) || expected == writing) return;
    for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
}

}  // namespace

void note_work(std::string text) {
    const std::lock_guard lock(work_mutex());
    work_text() = std::move(text);
}

void start_time_limit(double seconds) {
    if (seconds <= 0 || seconds > 1e9) return;  // past 30 years: none, and no overflow of the clock
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    std::thread([deadline, seconds] {
        std::this_thread::sleep_until(deadline);
        int expected = working;
        if (!run_end_state.compare_exchange_strong(expected, timed_out)) return;  // the result is being written
        const std::string doing = work_under_way();
        fmt::print(stderr, "{}gr1x: error: time limit reached: more than {} s of wall time (--max-seconds){}\n",
                   isatty(STDERR_FILENO) ? "\r\033[K" : "", seconds, doing.empty() ? "" : "; " + doing);
        std::fflush(stderr);
        std::_Exit(exit_limit);
    }).detach();
}

loaded_spec load_spec(const common_options& o) {
    start_time_limit(o.max_seconds);
    heap_cap_bytes = (o.max_memory_mib == 0 ? default_max_memory_bytes() : o.max_memory_mib << 20) + heap_beside_limit;
    cap_heap(heap_cap_bytes);
    note_work("parsing " + o.spec_path);
    const auto start = std::chrono::steady_clock::now();
    std::optional<input_format> format = o.format.empty() ? format_from_path(o.spec_path) : format_from_name(o.format);
    if (!format)
        throw failure{exit_usage, fmt::format("gr1x: error: cannot tell the format of '{}' from its name; "
                                              "use --format slugsin|structuredslugs|ltlmop",
                                              o.spec_path)};
    parse_result parsed = parse_file(o.spec_path, *format);
    if (!o.quiet)
        for (const diagnostic& w : parsed.warnings) std::cerr << to_string(w) << '\n';
    if (!parsed.spec) {
        constexpr std::size_t shown = 20;
        std::string message;
        for (std::size_t k = 0; k < parsed.errors.size() && k < shown; ++k)
            message += (k ? "\n" : "") + to_string(parsed.errors[k]);
        if (parsed.errors.size() > shown)
            message += fmt::format("\ngr1x: {} more errors not shown", parsed.errors.size() - shown);
        throw failure{exit_bad_input, message};
    }
    return {std::move(*parsed.spec), *format, seconds_since(start), std::move(parsed.workspace), parsed.location_variable};
}

progress_line::progress_line(bool enabled, std::string work) : enabled_(enabled && isatty(STDERR_FILENO)) {
    note_work(std::move(work));
}

progress_line::~progress_line() {
    if (shown_) std::fputs("\r\033[K", stderr);
}

void progress_line::show(const std::string& text) {
    note_work(text);
    if (!enabled_ || seconds_since(start_) < 1.0) return;
    std::fprintf(stderr, "\r\033[Kgr1x: %s", text.c_str());
    std::fflush(stderr);
    shown_ = true;
}

std::string build_progress_text(const compile_progress& p) {
    return fmt::format("{} states ({} expanded), {} edges", p.states, p.expanded, p.edges);
}

namespace {

compile_options compile_options_of(const common_options& o, progress_line& line, std::string doing) {
    return {
        .max_states = o.max_states,
        .max_memory_bytes = o.max_memory_mib << 20,
        .threads = o.threads,
        .drop_unread_variables = !o.all_variables,
        .progress = [&line, doing](const compile_progress& p) { line.show(doing + build_progress_text(p)); },
    };
}

}  // namespace

game build_game(const loaded_spec& s, const common_options& o, double& seconds) {
    const auto start = std::chrono::steady_clock::now();
    progress_line line(!o.quiet, "building the game");
    game g = compile(s.spec, compile_options_of(o, line, "building the game: "));
    seconds = seconds_since(start);
    return g;
}

std::optional<on_the_fly_result> explore_safety_spec(const loaded_spec& s, const common_options& o,
                                                     on_the_fly_options options, double& seconds) {
    const auto start = std::chrono::steady_clock::now();
    progress_line line(!o.quiet, "exploring");
    options.compile = compile_options_of(o, line, "exploring: ");
    std::optional<on_the_fly_result> r = solve_on_the_fly(s.spec, options);
    seconds = seconds_since(start);
    return r;
}

void say_whole_game_needed(const common_options& o) {
    if (!o.quiet) fmt::print(stderr, "gr1x: --on-the-fly: the system has a liveness line other than true; building the whole game\n");
}

solve_result solve_game(const game& g, const common_options& o, solve_options options, double& seconds) {
    const auto start = std::chrono::steady_clock::now();
    progress_line line(!o.quiet, "solving");
    options.threads = o.threads;
    options.max_memory_bytes = o.max_memory_mib << 20;
    options.progress = [&](const solve_progress& p) {
        line.show(fmt::format("solving: outer iteration {} done, {} of {} states still candidates", p.outer_iterations,
                              p.candidates, g.num_states()));
    };
    solve_result r = solve(g, options);
    seconds = seconds_since(start);
    return r;
}

namespace {

failure cannot_write(const std::string& path, const std::string& reason) {
    return failure{exit_usage, fmt::format("gr1x: error: cannot write '{}': {}", path, reason)};
}

// Writes all of `text` to fd; on failure returns false with errno set.
bool write_all(int fd, const std::string& text) {
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        done += static_cast<std::size_t>(n);
    }
    return true;
}

}  // namespace

void write_output(const common_options& o, const std::string& text) {
    claim_output();
    if (o.output.empty()) {
        std::cout << text << std::flush;
        return;
    }
    // Links are followed, so that the file they name is replaced (or made) and they stay.
    std::error_code ec;
    std::filesystem::path target = o.output;
    for (int hops = 0; hops < 40 && std::filesystem::is_symlink(target, ec); ++hops) {
        const std::filesystem::path to = std::filesystem::read_symlink(target, ec);
        target = to.is_absolute() ? to : target.parent_path() / to;
    }
    const auto status = std::filesystem::status(target, ec);
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
        // A device, a pipe or a directory is written in place (or refused): a file renamed over
        // it would replace it, /dev/null included when run as root.
        const int fd = ::open(target.c_str(), O_WRONLY | O_CLOEXEC);
        if (fd < 0) throw cannot_write(o.output, std::strerror(errno));
        const bool written = write_all(fd, text);
        const int err = errno;
        ::close(fd);
        if (!written) throw cannot_write(o.output, std::strerror(err));
        return;
    }
    // Write a temporary file beside the target and rename it into place, so that a failed
    // run never leaves a half-written or clobbered file.
    const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    std::string temp = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
    const int fd = mkstemp(temp.data());
    if (fd < 0) throw cannot_write(o.output, std::strerror(errno));
    // mkstemp makes the file for its owner alone: give it the mode of the file it replaces, or
    // the one a new file gets (0666 less the umask).
    mode_t mode = static_cast<mode_t>(status.permissions()) & 07777;
    if (!std::filesystem::exists(status)) {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        mode = 0666 & ~mask;
    }
    const bool synced = ::fchmod(fd, mode) == 0 && write_all(fd, text) && ::fsync(fd) == 0;
    const int err = errno;
    ::close(fd);
    if (synced) std::filesystem::rename(temp, target, ec);
    if (!synced || ec) {
        std::remove(temp.c_str());
        throw cannot_write(o.output, synced ? ec.message() : std::strerror(err));
    }
}

std::uint64_t peak_rss_kib() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<std::uint64_t>(usage.ru_maxrss);
}

int run_command(const std::function<int()>& body) {
#ifdef __GLIBC__
    // Large blocks get mappings of their own, so that freeing one gives it back. By default glibc
    // raises this threshold up to 32 MiB as large blocks are freed, and then the builder's freed
    // arrays stay in the heap beside the game: peak RSS on gridworld_40 (15 M edges, 2 threads)
    // was 16.0-16.5 bytes per edge, with a fixed 1 MiB 15.6-15.8. (operator new maps its own
    // blocks of this size, allocator.cpp.)
    mallopt(M_MMAP_THRESHOLD, static_cast<int>(own_mapping_from));
    // Freed memory at the top of the heap stays there for the next blocks: by default glibc gives
    // back all over 128 KiB, and the solver's bit sets of every iteration (336 KiB each on
    // gridworld_40) were mapped afresh each time, where a fresh page costs about 20 microseconds
    // (bench/README.md): gridworld_40 0.87 -> 0.74 s, peak RSS the same. The builder still
    // trims before the game's arrays are allocated (compile.cpp, release_freed_memory).
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    // The heaps grow in large steps that operator new advises for huge pages (allocator.cpp),
    // unless the address space is limited (ulimit -v), where each step would count against it.
    rlimit address_space{};
    if (getrlimit(RLIMIT_AS, &address_space) == 0 && address_space.rlim_cur == RLIM_INFINITY)
        mallopt(M_TOP_PAD, static_cast<int>(heap_step));
#endif
    try {
        return body();
    } catch (const failure& f) {
        if (!f.message.empty()) std::cerr << f.message << '\n';
        return f.code;
    } catch (const limit_error& e) {
        std::cerr << "gr1x: error: " << e.what() << '\n';
        return exit_limit;
    } catch (const std::bad_alloc&) {
        if (!heap_cap_reached()) {
            std::cerr << "gr1x: error: out of memory (try --max-states or --max-memory to stop earlier)\n";
            return exit_limit;
        }
        const std::string doing = work_under_way();
        std::cerr << fmt::format("gr1x: error: memory limit reached: the work would hold more than {} MiB (the limit of "
                                 "--max-memory and {} MiB beside it){}\n",
                                 heap_cap_bytes >> 20, heap_beside_limit >> 20, doing.empty() ? "" : "; " + doing);
        return exit_limit;
    } catch (const std::exception& e) {
        std::cerr << "gr1x: internal error: " << e.what() << '\n';
        return exit_internal;
    }
}

}  // namespace gr1x::cli
