// Bad input never crashes and never yields a verdict (issue 2 §2): seeded mutations of real
// specs (the bundled ones, and the corpus beside the checkout when it is there) go through
// every parser. Each must return a spec or errors at a line and column of the file; a spec
// that parses must compile and solve, or stop at a limit, and keep its verdict when written in
// each of the other formats and read back.

#include "support/random_spec.hpp"

#include <gr1x/gr1x.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace gr1x;
namespace fs = std::filesystem;

namespace {

struct seed_file {
    std::string path;
    input_format format;
    std::string text;
};

std::vector<seed_file> seed_files() {
    std::vector<seed_file> out;
    for (const fs::path& root : {fs::path(GR1X_SPECS_DIR), fs::path(GR1X_SHARED_DIR) / "corpus"}) {
        if (!fs::exists(root)) continue;
        for (const auto& entry : fs::recursive_directory_iterator(root)) {
            const std::optional<input_format> format = format_from_path(entry.path().string());
            if (!entry.is_regular_file() || !format || entry.file_size() > 20000) continue;
            std::ifstream in(entry.path(), std::ios::binary);
            std::stringstream text;
            text << in.rdbuf();
            out.push_back({entry.path().string(), *format, text.str()});
        }
    }
    std::sort(out.begin(), out.end(), [](const seed_file& a, const seed_file& b) { return a.path < b.path; });
    return out;
}

// Pieces of every format's syntax, and bytes no format allows.
const std::vector<std::string> pieces = {
    "&", "|", "!", "'", "->", "<->", "(", ")", "[", "]", "$", "?", "0", "1", "99999999999999999999", "-1", "...",
    ":", "=", "<", ">=", "+", "-", "*", "[INPUT]", "[SYS_TRANS]", "[SYS_LIVENESS]", "ENV_TRANS:", "SYS:", ";", "[]",
    "<>", "X", "True", "\t", "#", "if", "then", "and", "or", "not", "always", "visit", "go to", "is", "do",
    "infinitely often", "x:0...3", "x'", "\"", "\\", std::string(1, '\0'), "\xff", "Spec:", "RegionFile:", "Sensors:",
    "group", "corresponds to"};

std::vector<std::string> split(const std::string& text, char at) {
    std::vector<std::string> out(1);
    for (char ch : text) {
        if (ch == at)
            out.emplace_back();
        else
            out.back().push_back(ch);
    }
    return out;
}

// One to three edits: a line deleted, repeated or moved; a piece inserted; a word swapped for
// a piece or another word of the file; a character dropped; the text cut short.
std::string mutate(const std::string& text, std::mt19937_64& rng) {
    std::vector<std::string> lines = split(text, '\n');
    auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
    const std::size_t edits = 1 + pick(3);
    for (std::size_t e = 0; e < edits; ++e) {
        std::string& line = lines[pick(lines.size())];
        switch (pick(7)) {
            case 0:
                if (lines.size() > 1) lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(pick(lines.size())));
                break;
            case 1: lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(pick(lines.size())), lines[pick(lines.size())]); break;
            case 2: std::swap(line, lines[pick(lines.size())]); break;
            case 3: line.insert(pick(line.size() + 1), pieces[pick(pieces.size())]); break;
            case 4: {
                const std::vector<std::string> words = split(line, ' ');
                const std::string& word = words[pick(words.size())];
                const std::vector<std::string> others = split(lines[pick(lines.size())], ' ');
                const std::string by = pick(2) ? pieces[pick(pieces.size())] : others[pick(others.size())];
                if (const auto at = line.find(word); !word.empty() && at != std::string::npos) line.replace(at, word.size(), by);
                break;
            }
            case 5:
                if (!line.empty()) line.erase(pick(line.size()), 1);
                break;
            default: {
                std::string whole;
                for (std::size_t k = 0; k < lines.size(); ++k) whole += (k ? "\n" : "") + lines[k];
                lines = split(whole.substr(0, pick(whole.size() + 1)), '\n');
            }
        }
    }
    std::string out;
    for (std::size_t k = 0; k < lines.size(); ++k) out += (k ? "\n" : "") + lines[k];
    return out;
}

// The verdict under `ae`, or nullopt past the limits (a mutation may make a spec far larger).
std::optional<bool> realizable_within_limits(const spec& s) {
    try {
        return solve(compile(s, {.max_states = 3000, .max_memory_bytes = std::uint64_t{32} << 20, .threads = 1}),
                     {.init = init_mode::ae, .threads = 1, .record_ranks = false})
            .realizable;
    } catch (const limit_error&) {
        return std::nullopt;
    }
}

}  // namespace

TEST_CASE("mutated specs: every parser returns a spec or errors at a line, and what parses keeps its verdict when converted",
          "[parse][mutation]") {
    const std::vector<seed_file> seeds = seed_files();
    REQUIRE(seeds.size() >= 5);  // the bundled specs at least
    const std::uint64_t first_seed = test::seed_setting("GR1X_RANDOM_FIRST_SEED", 1);
#if defined(__SANITIZE_ADDRESS__)
    const std::uint64_t default_count = 300;  // 1 500 took 371 s there, 14 s in release
#else
    const std::uint64_t default_count = 1500;
#endif
    const std::uint64_t count = test::seed_setting("GR1X_RANDOM_SEEDS", default_count);
    std::uint64_t parsed = 0, decided = 0, converted = 0;
    for (std::uint64_t seed = first_seed; seed < first_seed + count; ++seed) {
        std::mt19937_64 rng(seed);
        const seed_file& from = seeds[rng() % seeds.size()];
        const std::string text = mutate(from.text, rng);
        INFO("seed " << seed << ", a mutation of " << from.path << ":\n" << text);
        // Parsed as if it were the file itself, so that an LTLMoP spec finds its region map.
        parse_result r;
        REQUIRE_NOTHROW(r = parse_string(text, from.format, from.path));
        CHECK(r.spec.has_value() == r.errors.empty());
        for (const diagnostic& d : r.errors) {
            INFO(to_string(d));
            // A region file that the mutated spec names and that cannot be read has no line.
            CHECK((d.where.line >= 1 && d.where.column >= 1) != (d.where.file != from.path && d.where.line == 0));
        }
        if (!r.spec) continue;
        ++parsed;
        std::optional<bool> realizable;
        REQUIRE_NOTHROW(realizable = realizable_within_limits(*r.spec));
        if (!realizable) continue;
        ++decided;
        for (input_format to : {input_format::slugsin, input_format::structuredslugs, input_format::spc}) {
            std::string written;
            try {
                written = write_spec(*r.spec, to, {.region_variable = r.location_variable});
            } catch (const usage_error&) {
                continue;  // a comparison too large for gr1c, or a name the format cannot hold
            }
            INFO("written as " << format_name(to) << ":\n" << written);
            const parse_result again = parse_string(written, to, "converted");
            std::string errors;
            for (const diagnostic& d : again.errors) errors += to_string(d) + "\n";
            INFO("read back:\n" << errors);
            REQUIRE(again.spec);
            std::optional<bool> again_realizable;
            REQUIRE_NOTHROW(again_realizable = realizable_within_limits(*again.spec));
            if (again_realizable) CHECK(*again_realizable == *realizable);
            ++converted;
        }
    }
    // Mutations mostly break a spec, but not all of them (without the corpus, only the bundled
    // specs are mutated).
    CHECK(parsed > 0);
    CHECK(decided > 0);
    CHECK(converted > 0);
}
