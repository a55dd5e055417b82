// analyze_bench: the time gr1x::analyze takes, with minimal cores and explanations, on each
// spec (directories are searched for *.spec, *.slugsin and *.structuredslugs). See bench/README.md.

#include "spec_files.hpp"

#include <gr1x/gr1x.hpp>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <string>
#include <vector>

using gr1x::bench::collect_specs;
using gr1x::bench::spec_file;
using gr1x::bench::usage_failure;

namespace {

struct options {
    std::string init;  ///< empty: the format's default
    std::uint64_t max_states = 1'000'000;
    bool cores = true;
    std::vector<std::string> inputs;
};

std::string measure(const spec_file& file, const options& o, std::size_t width) {
    using namespace gr1x;
    const input_format format = format_from_path(file.path.string()).value();
    const auto start = std::chrono::steady_clock::now();
    const parse_result parsed = parse_file(file.path.string(), format);
    if (!parsed.spec) return fmt::format("{:<{}} bad input: {}", file.shown, width, to_string(parsed.errors.front()));
    const init_mode mode = o.init.empty() ? default_init(format) : o.init == "all" ? init_mode::all : init_mode::ae;
    try {
        const analysis a = analyze(*parsed.spec, {.init = mode, .cores = o.cores, .max_states = o.max_states});
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::string codes;
        std::size_t core = 0;
        for (const finding& f : a.findings) {
            codes += (codes.empty() ? "" : ",") + std::string(f.who == player::sys ? "sys:" : "env:") +
                     std::string(finding_code_name(f.code));
            if (f.core) core = std::max(core, f.core->size());
        }
        std::size_t sentences = 0;
        for (section sec : all_sections) sentences += (*parsed.spec)[sec].size();
        return fmt::format("{:<{}} {:<7} {:>9} {:>6} {:>9} {:>9.3f} {}", file.shown, width,
                           a.synthesizable ? "yes" : "no", sentences, a.games_solved, core, seconds, codes.empty() ? "-" : codes);
    } catch (const limit_error& e) {
        return fmt::format("{:<{}} limit: {}", file.shown, width, e.what());
    }
}

}  // namespace

int main(int argc, char** argv) {
    options o;
    CLI::App app{"Times gr1x::analyze (findings, minimal cores, explanations) on each spec."};
    app.add_option("--init", o.init, "initial-state semantics (default: the format's: all for .spec, ae otherwise)")
        ->check(CLI::IsMember({"ae", "all"}));
    app.add_option("--max-states", o.max_states, "stop a spec whose games grow beyond this")->capture_default_str();
    app.add_flag("!--no-core", o.cores, "skip the minimal-core search");
    app.add_option("FILE_OR_DIR", o.inputs, "spec files or directories")->required();
    CLI11_PARSE(app, argc, argv);
    try {
        const std::vector<spec_file> specs = collect_specs(o.inputs, {".spec", ".slugsin", ".structuredslugs"});
        std::size_t width = 4;
        for (const spec_file& f : specs) width = std::max(width, f.shown.size());
        fmt::print("{:<{}} {:<7} {:>9} {:>6} {:>9} {:>9} {}\n", "file", width, "synth", "conjuncts", "games", "core conj",
                   "seconds", "findings");
        for (const spec_file& f : specs) {
            fmt::print("{}\n", measure(f, o, width));
            std::fflush(stdout);
        }
    } catch (const usage_failure& f) {
        fmt::print(stderr, "analyze_bench: {}\n", f.message);
        return 2;
    } catch (const std::exception& e) {
        fmt::print(stderr, "analyze_bench: {}\n", e.what());
        return 4;
    }
    return 0;
}
