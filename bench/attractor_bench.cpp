// attractor_bench: the GR(1) solver alone, on large synthetic games built directly through
// gr1x::game_parts (no spec, no compiler). Deterministic for a given --seed. For each variant
// (safety-only, GR(1)) it times gr1x::solve with 1 thread and with all cores and reports
// solver edge visits per second and the bytes per edge of the game. See bench/README.md.

#include <gr1x/error.hpp>
#include <gr1x/game.hpp>
#include <gr1x/solve.hpp>

#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <tbb/info.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace {

struct options {
    std::uint64_t edges = 10'000'000;
    std::uint64_t seed = 1;
    unsigned threads = 0;
    unsigned repeat = 3;
    gr1x::init_mode init = gr1x::init_mode::ae;
    double env_density = 0.5;
    double sys_density = 0.05;
    double deadlocks = 0.002;
};

/// Reads the command line into `o`; throws CLI::ParseError (--help included).
void parse_arguments(CLI::App& app, options& o, int argc, char** argv) {
    // Counts are plain decimal digits (CLI11 alone would also read 0x10 as hex and 010 as octal).
    // Installed with transform() so that it runs before the clamping transforms of --threads and --repeat.
    const CLI::Validator count(
        [](const std::string& v) {
            return !v.empty() && v.find_first_not_of("0123456789") == std::string::npos ? std::string()
                                                                                        : "not a count: '" + v + "'";
        },
        "");
    // A fraction in [0, 1]; CLI::Range alone lets "nan" through (no comparison with NaN is true).
    auto add_fraction = [&app](const char* name, double& value, const char* help) {
        app.add_option(name, value, help)
            ->type_name("D")
            ->capture_default_str()
            ->check(CLI::Range(0.0, 1.0))
            ->check([](const std::string& v) {
                return std::isnan(std::strtod(v.c_str(), nullptr)) ? "not a fraction in [0, 1]: '" + v + "'"
                                                                   : std::string();
            });
    };
    std::string init = "ae";
    app.add_option("--edges", o.edges, "reply edges of the synthetic game")
        ->type_name("N")
        ->capture_default_str()
        ->check(CLI::Range(std::uint64_t{1000}, std::uint64_t{2'000'000'000}))
        ->transform(count);
    app.add_option("--seed", o.seed, "seed of the generator")->type_name("S")->capture_default_str()->transform(count);
    app.add_option("--threads", o.threads, "the 'all cores' thread count (default: TBB's default concurrency)")
        ->type_name("T")
        ->transform(CLI::Bound(std::uint64_t{0}, std::uint64_t{4096}))
        ->transform(count);
    app.add_option("--repeat", o.repeat, "solve each configuration R times and report the fastest")
        ->type_name("R")
        ->capture_default_str()
        ->transform(CLI::Bound(std::uint64_t{1}, std::uint64_t{1000}))
        ->transform(count);
    app.add_option("--init", init, "initial-state semantics")->capture_default_str()->check(CLI::IsMember({"ae", "all"}));
    add_fraction("--env-density", o.env_density,
                 "fraction of reply edges in each of the 2 assumptions of the GR(1) variant");
    add_fraction("--sys-density", o.sys_density, "fraction of reply edges in each of the 2 guarantees of the GR(1) variant");
    add_fraction("--deadlocks", o.deadlocks, "fraction of choices without replies (system deadlocks)");
    app.parse(argc, argv);
    o.init = init == "ae" ? gr1x::init_mode::ae : gr1x::init_mode::all;
    if (o.threads == 0) o.threads = static_cast<unsigned>(std::max(1, tbb::info::default_concurrency()));
}

// SplitMix64: small, fast, and the same sequence on every platform (unlike std::*_distribution).
class rng {
public:
    explicit rng(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    /// Uniform in [0, n) (Lemire's multiply-shift; the bias is negligible here).
    std::uint32_t below(std::uint32_t n) {
        return static_cast<std::uint32_t>(((next() >> 32) * n) >> 32);
    }
    std::uint32_t between(std::uint32_t low, std::uint32_t high) { return low + below(high - low + 1); }
    bool chance(double p) { return static_cast<double>(next() >> 11) * 0x1.0p-53 < p; }

private:
    std::uint64_t state_;
};

enum class variant { safety, gr1 };

constexpr std::uint32_t min_choices = 2, max_choices = 4;
constexpr std::uint32_t min_replies = 3, max_replies = 6;
constexpr std::uint32_t initial_group_size = 8;

/// The same graph for every variant of one seed; only the goals differ.
gr1x::game_parts make_parts(const options& o, variant v) {
    const double replies_per_state = (min_choices + max_choices) / 2.0 * (1.0 - o.deadlocks) *
                                     (min_replies + max_replies) / 2.0;
    const auto states = static_cast<std::uint32_t>(
        std::max(16.0, std::ceil(static_cast<double>(o.edges) / replies_per_state)));

    gr1x::game_parts p;
    p.packed_states.assign(states, 0);  // no variables: one zero word per state
    p.choice_begin.reserve(std::size_t{states} + 1);
    p.reply_begin.reserve(std::size_t{states} * (min_choices + max_choices) / 2 + 1);
    p.reply_target.reserve(o.edges + o.edges / 50);
    rng graph(o.seed);
    p.choice_begin.push_back(0);
    p.reply_begin.push_back(0);
    for (std::uint32_t s = 0; s < states; ++s) {
        const std::uint32_t choices = graph.between(min_choices, max_choices);
        for (std::uint32_t c = 0; c < choices; ++c) {
            if (!graph.chance(o.deadlocks)) {
                const std::uint32_t replies = graph.between(min_replies, max_replies);
                for (std::uint32_t r = 0; r < replies; ++r) p.reply_target.push_back(graph.below(states));
            }
            p.reply_begin.push_back(static_cast<std::uint32_t>(p.reply_target.size()));
        }
        p.choice_begin.push_back(static_cast<std::uint32_t>(p.reply_begin.size() - 1));
    }

    // One initial group (ae: some of these must win; all: each of them must) of random states
    // none of whose choices is a deadlock, so that the initial condition is not lost at once.
    rng pick(o.seed ^ 0x5eed'1417'a11c'e5ULL);
    while (p.initial.states.size() < initial_group_size) {
        const std::uint32_t s = pick.below(states);
        bool deadlock = false;
        for (std::uint32_t c = p.choice_begin[s]; c < p.choice_begin[s + 1]; ++c)
            deadlock = deadlock || p.reply_begin[c] == p.reply_begin[c + 1];
        if (!deadlock && std::find(p.initial.states.begin(), p.initial.states.end(), s) == p.initial.states.end())
            p.initial.states.push_back(s);
    }
    p.initial.group_begin = {0, static_cast<std::uint32_t>(p.initial.states.size())};

    const std::size_t replies = p.reply_target.size();
    auto random_goal = [&](rng& r, double density) {
        gr1x::bit_set goal(replies);
        for (std::size_t e = 0; e < replies; ++e)
            if (r.chance(density)) goal.insert(e);
        return goal;
    };
    if (v == variant::safety) {
        p.env_goals.emplace_back(replies, true);
        p.sys_goals.emplace_back(replies, true);
    } else {
        rng goals(o.seed ^ 0x60a1'5000'0000'0001ULL);
        for (int k = 0; k < 2; ++k) p.env_goals.push_back(random_goal(goals, o.env_density));
        for (int k = 0; k < 2; ++k) p.sys_goals.push_back(random_goal(goals, o.sys_density));
    }
    return p;
}

std::uint64_t peak_rss_kib() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<std::uint64_t>(usage.ru_maxrss);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string si(double v) {
    if (v < 1e3) return fmt::format("{:.0f}", v);
    if (v < 1e6) return fmt::format("{:.1f}k", v / 1e3);
    if (v < 1e9) return fmt::format("{:.1f}M", v / 1e6);
    return fmt::format("{:.2f}G", v / 1e9);
}

int run(const options& o) {
    fmt::print("attractor_bench: --edges {} --seed {} --repeat {} --init {}; GR(1) variant: 2 assumptions of density "
               "{:g}, 2 guarantees of density {:g}; {:g} of the choices are system deadlocks\n",
               o.edges, o.seed, o.repeat, gr1x::init_mode_name(o.init), o.env_density, o.sys_density, o.deadlocks);
    fmt::print("{:<7} {:>7} {:>9} {:>10} {:>5} {:>8} {:>9} {:>12} {:>9} {:>10} {:>8} {:>8} {:>9}\n", "variant",
               "threads", "states", "edges", "real", "outer", "solve s", "edge visits", "visits/s", "v/s/thread",
               "game B/e", "RSS B/e", "winning");
    std::fflush(stdout);

    std::vector<unsigned> thread_counts = {1};
    if (o.threads != 1) thread_counts.push_back(o.threads);
    int status = 0;
    for (variant v : {variant::safety, variant::gr1}) {
        const auto build_start = std::chrono::steady_clock::now();
        const gr1x::game g(make_parts(o, v));
        const double build_seconds = seconds_since(build_start);
        const auto edges = static_cast<double>(g.num_edges());
        std::optional<gr1x::bit_set> first_winning;
        for (unsigned threads : thread_counts) {
            double best = INFINITY;
            gr1x::solve_result result;
            for (unsigned k = 0; k < o.repeat; ++k) {
                const auto start = std::chrono::steady_clock::now();
                gr1x::solve_result r = gr1x::solve(g, {.init = o.init, .threads = threads, .stop_early = false});
                const double seconds = seconds_since(start);
                if (seconds < best) best = seconds;
                result = std::move(r);
            }
            const double visits = static_cast<double>(result.edge_visits);
            fmt::print("{:<7} {:>7} {:>9} {:>10} {:>5} {:>8} {:>9.3f} {:>12} {:>9} {:>10} {:>8.1f} {:>8.1f} {:>9}\n",
                       v == variant::safety ? "safety" : "gr1", threads, g.num_states(), g.num_edges(),
                       result.realizable ? "yes" : "no", result.outer_iterations, best, result.edge_visits,
                       si(visits / best), si(visits / best / threads),
                       static_cast<double>(g.memory_bytes()) / edges,
                       static_cast<double>(peak_rss_kib()) * 1024.0 / edges, result.winning.count());
            std::fflush(stdout);
            if (!result.complete) {
                std::fprintf(stderr, "attractor_bench: error: the solver did not run to the end (stop_early=false)\n");
                status = 1;
            }
            if (!first_winning) first_winning = std::move(result.winning);
            else if (*first_winning != result.winning) {
                std::fprintf(stderr, "attractor_bench: error: the winning region depends on the thread count\n");
                status = 1;
            }
        }
        fmt::print("{:<7} built in {:.2f} s: {} choices, {} reply edges, game {:.1f} MiB\n", "", build_seconds,
                   g.num_choices(), g.num_replies(), static_cast<double>(g.memory_bytes()) / 1048576.0);
    }
    fmt::print("process peak RSS {:.1f} MiB (game generation included)\n", static_cast<double>(peak_rss_kib()) / 1024.0);
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"attractor_bench: the GR(1) solver alone, on large synthetic games (deterministic for a given --seed)",
                 "attractor_bench"};
    options o;
    try {
        parse_arguments(app, o, argc, argv);
        return run(o);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "attractor_bench: error: %s\n", e.what());
        return 1;
    }
}
