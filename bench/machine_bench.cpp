// machine_bench: strategy and counterstrategy extraction against game size. For each spec it
// compiles and solves the game in process, extracts the strategy (realizable) or the
// counterstrategy (unrealizable), times the extraction and the independent verifier, and
// prints the machine's size next to the game's. See bench/README.md.

#include "spec_files.hpp"

#include <gr1x/gr1x.hpp>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

using gr1x::bench::collect_specs;
using gr1x::bench::spec_file;
using gr1x::bench::usage_failure;

namespace {

struct options {
    std::string init = "ae";
    std::uint64_t max_states = 2'000'000;
    std::uint64_t max_memory_mib = 4096;
    bool verify = true;
    std::vector<std::string> inputs;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

template <class Machine>
std::size_t transitions(const Machine& m) {
    std::size_t n = 0;
    for (const auto& node : m.nodes) n += node.successors.size();
    return n;
}

// One row: the game, then the machine. Failures (bad input, limits) fill the note.
std::string measure(const spec_file& file, const options& o, std::size_t width) {
    using namespace gr1x;
    const parse_result parsed = parse_file(file.path.string(), format_from_path(file.path.string()).value());
    if (!parsed.spec) return fmt::format("{:<{}} bad input: {}", file.shown, width, to_string(parsed.errors.front()));
    const spec& s = *parsed.spec;
    const init_mode mode = o.init == "all" ? init_mode::all : init_mode::ae;
    try {
        compile_options limits;
        limits.max_states = o.max_states;
        limits.max_memory_bytes = o.max_memory_mib << 20;
        const game g = compile(s, limits);
        auto start = std::chrono::steady_clock::now();
        const solve_result r = solve(g, {.init = mode, .record_counter_data = true});
        const double solve_s = seconds_since(start);
        auto row = [&](const auto& m, const char* kind, double extract_s) {
            double verify_s = 0;
            std::string verdict = "-";
            if (o.verify) {
                start = std::chrono::steady_clock::now();
                verdict = verify(s, m, mode).correct ? "CORRECT" : "INCORRECT";
                verify_s = seconds_since(start);
            }
            return fmt::format("{:<{}} {:>9} {:>10} {:>8.3f} {:<7} {:>8.3f} {:>9} {:>9} {:>10} {:>8.3f} {}", file.shown,
                               width, g.num_states(), g.num_edges(), solve_s, kind, extract_s, m.nodes_before_reduction,
                               m.nodes.size(), transitions(m), verify_s, verdict);
        };
        start = std::chrono::steady_clock::now();
        if (r.realizable) {
            const strategy m = extract_strategy(s, g, r, mode);
            return row(m, "synth", seconds_since(start));
        }
        const counterstrategy m = extract_counterstrategy(s, g, r, mode);
        return row(m, "counter", seconds_since(start));
    } catch (const limit_error& e) {
        return fmt::format("{:<{}} limit: {}", file.shown, width, e.what());
    }
}

}  // namespace

int main(int argc, char** argv) {
    options o;
    CLI::App app{"Extracts the strategy or counterstrategy of each spec (directories are searched recursively for "
                 "*.slugsin and *.structuredslugs) and prints its size and timing next to the game's."};
    app.add_option("--init", o.init, "initial-state semantics")->check(CLI::IsMember({"ae", "all"}))->capture_default_str();
    app.add_option("--max-states", o.max_states, "skip specs whose game has more states")->capture_default_str();
    app.add_option("--max-memory", o.max_memory_mib, "skip specs whose game would need more MiB")->capture_default_str();
    app.add_flag("!--no-verify", o.verify, "do not run the independent verifier on each machine");
    app.add_option("FILE_OR_DIR", o.inputs, "spec files or directories")->required();
    CLI11_PARSE(app, argc, argv);
    try {
        const std::vector<spec_file> specs = collect_specs(o.inputs);
        std::size_t width = 4;
        for (const spec_file& file : specs) width = std::max(width, file.shown.size());
        fmt::print("{:<{}} {:>9} {:>10} {:>8} {:<7} {:>8} {:>9} {:>9} {:>10} {:>8} {}\n", "file", width, "states", "edges",
                   "solve s", "machine", "extr s", "nodes", "reduced", "trans", "verify s", "verdict");
        for (const spec_file& file : specs) {
            fmt::print("{}\n", measure(file, o, width));
            std::fflush(stdout);
        }
    } catch (const usage_failure& f) {
        fmt::print(stderr, "machine_bench: {}\n", f.message);
        return 2;
    } catch (const std::exception& e) {
        fmt::print(stderr, "machine_bench: {}\n", e.what());
        return 4;
    }
    return 0;
}
