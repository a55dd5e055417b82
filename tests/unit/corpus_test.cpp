// Verdicts on the public slugs corpus must match the table measured with slugs itself
// (../shared/corpus/slugs/EXPECTED.md), and the hand-written examples' strategies and
// counterstrategies must pass the independent verifier. Skips when the shared folder is not
// beside the checkout.

#include <gr1x/gr1x.hpp>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace gr1x;

namespace {

struct expected_row {
    std::string file;
    std::string ae, all;  // "yes", "no", or anything else for unknown
};

std::vector<std::string> cells(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream in(line);
    std::string cell;
    while (std::getline(in, cell, '|')) {
        const auto first = cell.find_first_not_of(' ');
        const auto last = cell.find_last_not_of(' ');
        out.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
    }
    return out;
}

std::vector<expected_row> read_expected(const fs::path& table) {
    std::vector<expected_row> rows;
    std::ifstream in(table);
    for (std::string line; std::getline(in, line);) {
        const std::vector<std::string> c = cells(line);
        // "| file | ae | all | ..." splits into "", file, ae, all, ...
        if (c.size() < 4 || c[1].empty() || c[1] == "file" || c[1].find("---") != std::string::npos) continue;
        rows.push_back({c[1], c[2], c[3]});
    }
    return rows;
}

// The files that carry this row's spec: the slugsin file itself and its structured source.
std::vector<std::pair<fs::path, input_format>> inputs_of(const fs::path& root, const std::string& file) {
    std::vector<std::pair<fs::path, input_format>> out{{root / file, input_format::slugsin}};
    const fs::path stem = (root / file).replace_extension();
    for (const char* ext : {".structuredslugs", ".structureslugs"})
        if (fs::exists(fs::path(stem).replace_extension(ext)))
            out.push_back({fs::path(stem).replace_extension(ext), input_format::structuredslugs});
    return out;
}

// The test decides what fits these limits quickly; bench/ measures the rest.
constexpr std::uint64_t max_states = 400'000;
constexpr std::uint64_t max_memory = std::uint64_t{512} << 20;
// On the fly, the machines of the runs that discovered at most this many states are verified.
constexpr std::uint64_t max_machine_states = 20'000;

enum class decide { game, game_and_machines, on_the_fly };

// Decides every row of the table whose files match `filter`; specs beyond the limits below are
// listed, not failed, and the count of decided specs must reach `min_decided`. With
// decide::game_and_machines, each decided spec's strategy or counterstrategy must pass the
// verifier; decide::on_the_fly takes the rows whose specs are safety specs (all the generated
// ones) and solves them with solve_on_the_fly, verifying the machines of the smaller runs.
void check_corpus(bool (*filter)(const std::string&), std::size_t min_decided, decide how) {
    const bool with_machines = how == decide::game_and_machines;
    const fs::path root = fs::path(GR1X_SHARED_DIR) / "corpus" / "slugs";
    if (!fs::exists(root / "EXPECTED.md")) {
        WARN("skipped: " << root << " is not available");
        return;
    }
    std::size_t decided = 0;
    std::string undecided;
    for (const expected_row& row : read_expected(root / "EXPECTED.md")) {
        const auto known = [](const std::string& v) { return v == "yes" || v == "no"; };
        if (!filter(row.file) || !(known(row.ae) || known(row.all))) continue;
        for (const auto& [path, format] : inputs_of(root, row.file)) {
            parse_result parsed = parse_file(path.string(), format);
            INFO(path << (parsed.errors.empty() ? "" : ": " + to_string(parsed.errors.front())));
            REQUIRE(parsed.spec);
            try {
                compile_options limits;
                limits.max_states = max_states;
                limits.max_memory_bytes = max_memory;
                if (how == decide::on_the_fly) {
                    for (const auto& [mode, expected] : {std::pair{init_mode::ae, row.ae}, std::pair{init_mode::all, row.all}}) {
                        if (!known(expected)) continue;
                        INFO("init " << init_mode_name(mode) << ", on the fly");
                        const std::optional<on_the_fly_result> r = solve_on_the_fly(*parsed.spec, {.init = mode, .compile = limits});
                        REQUIRE(r.has_value());
                        CHECK(r->realizable == (expected == "yes"));
                        ++decided;
                        if (r->states > max_machine_states) continue;
                        const on_the_fly_result m = *solve_on_the_fly(
                            *parsed.spec, {.init = mode, .compile = limits, .want_strategy = true, .want_counterstrategy = true});
                        const verdict v = m.realizable ? verify(*parsed.spec, m.machine, mode) : verify(*parsed.spec, m.counter, mode);
                        INFO((m.realizable ? "strategy: " : "counterstrategy: ") << v.reason);
                        CHECK(v.correct);
                    }
                    continue;
                }
                const game g = compile(*parsed.spec, limits);
                for (const auto& [mode, expected] : {std::pair{init_mode::ae, row.ae}, std::pair{init_mode::all, row.all}}) {
                    if (!known(expected)) continue;
                    INFO("init " << init_mode_name(mode));
                    const solve_result r = solve(g, {.init = mode, .record_counter_data = with_machines});
                    CHECK(r.realizable == (expected == "yes"));
                    ++decided;
                    if (!with_machines) continue;
                    const verdict v = r.realizable ? verify(*parsed.spec, extract_strategy(*parsed.spec, g, r, mode), mode)
                                                   : verify(*parsed.spec, extract_counterstrategy(*parsed.spec, g, r, mode), mode);
                    INFO((r.realizable ? "strategy: " : "counterstrategy: ") << v.reason);
                    CHECK(v.correct);
                }
            } catch (const limit_error& e) {
                undecided += "\n  " + path.string() + ": " + e.what();
            }
        }
    }
    if (!undecided.empty()) WARN("beyond this test's limits (" << max_states << " states, " << (max_memory >> 20) << " MiB):" << undecided);
    CHECK(decided >= min_decided);
}

bool hand_written(const std::string& file) { return file.rfind("examples/", 0) == 0; }
bool generated(const std::string& file) { return file.rfind("generated/", 0) == 0; }

}  // namespace

TEST_CASE("slugs corpus: hand-written examples get slugs' verdicts and verified machines", "[corpus]") {
    check_corpus(hand_written, 50, decide::game_and_machines);
}

TEST_CASE("slugs corpus: generated benchmark families get slugs' verdicts", "[corpus][generated]") {
    check_corpus(generated, 20, decide::game);
}

TEST_CASE("slugs corpus: generated safety families get slugs' verdicts on the fly", "[corpus][generated][on_the_fly]") {
    check_corpus(generated, 30, decide::on_the_fly);
}
