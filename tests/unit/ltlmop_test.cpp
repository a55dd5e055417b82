// LTLMoP .spec files end to end: the corpus specs get LTLMoP's verdicts, the paper's examples
// in specs/paper behave as the paper says, and bad specs fail with the right message.

#include <gr1x/gr1x.hpp>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace gr1x;

namespace {

const fs::path corpus = fs::path(GR1X_SHARED_DIR) / "corpus" / "ltlmop";
const fs::path paper = fs::path(GR1X_SPECS_DIR) / "paper";

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string all_messages(const parse_result& r) {
    std::string out;
    for (const diagnostic& d : r.errors) out += to_string(d) + "\n";
    return out;
}

// Synthesizable in LTLMoP's sense: every initial state wins (--init all).
bool synthesizable(const spec& s) { return solve(compile(s), {.init = init_mode::all}).realizable; }

std::vector<std::string> cells(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream in(line);
    for (std::string cell; std::getline(in, cell, '|');) {
        const auto first = cell.find_first_not_of(' ');
        out.push_back(first == std::string::npos ? "" : cell.substr(first, cell.find_last_not_of(' ') - first + 1));
    }
    return out;
}

struct expected_verdict {
    fs::path spec;
    std::string verdict;  ///< the table's cell: starts with "synthesizable", "unsynthesizable", "yes", "no" or "—"
};

// Rows `| file | ... |` of a markdown table whose verdict is in column `column` (1-based after the leading '|').
std::vector<expected_verdict> read_table(const fs::path& table, std::size_t column) {
    std::vector<expected_verdict> rows;
    std::ifstream in(table);
    for (std::string line; std::getline(in, line);) {
        const std::vector<std::string> c = cells(line);
        if (c.size() <= column || !c[1].ends_with(".spec")) continue;
        std::string file = c[1];
        if (file.front() == '`') file = file.substr(1, file.size() - 2);
        rows.push_back({table.parent_path() / file, c[column]});
    }
    return rows;
}

// Writes a small spec and its region map into a fresh folder and parses it.
parse_result parse_temp(const std::string& name, const std::string& settings_and_spec, const std::string& regions) {
    const fs::path dir = fs::temp_directory_path() / ("gr1x_ltlmop_test_" + name);
    fs::create_directories(dir);
    if (!regions.empty()) std::ofstream(dir / "map.regions") << regions;
    std::ofstream(dir / "test.spec") << settings_and_spec;
    return parse_file((dir / "test.spec").string(), input_format::ltlmop);
}

// Two rooms side by side inside a boundary, and optionally a third drawn outside it, touching nothing.
std::string two_rooms(bool island = false) {
    return std::string("Regions:\n[{\"name\": \"boundary\", \"type\": \"rect\", \"position\": [0, 0], \"size\": [300, 100]},\n") +
           " {\"name\": \"left\", \"type\": \"rect\", \"position\": [0, 0], \"size\": [100, 100]},\n" +
           " {\"name\": \"right\", \"type\": \"rect\", \"position\": [100, 0], \"size\": [100, 100]}" +
           (island ? ",\n {\"name\": \"island\", \"type\": \"rect\", \"position\": [400, 40], \"size\": [20, 20]}" : "") + "]\n";
}

std::string settings(const std::string& extra = "") {
    return "Actions:\nbeep, 1\nCustoms:\nRegionFile:\nmap.regions\nSensors:\nknock, 1\nhidden, 0\n" + extra + "Spec:\n";
}

}  // namespace

TEST_CASE("LTLMoP corpus specs get LTLMoP's verdicts", "[ltlmop][corpus]") {
    if (!fs::exists(corpus / "EXPECTED.md")) {
        WARN("skipped: " << corpus << " is not available");
        return;
    }
    std::vector<expected_verdict> rows = read_table(corpus / "EXPECTED.md", 3);
    for (const expected_verdict& r : read_table(corpus / "unsynth_cases" / "README.md", 4)) rows.push_back(r);
    std::size_t decided = 0, refused = 0;
    for (const expected_verdict& row : rows) {
        if (!fs::exists(row.spec)) continue;  // the slurp rows name a glob
        INFO(row.spec.string() << ": expected " << row.verdict);
        const parse_result parsed = parse_file(row.spec.string(), input_format::ltlmop);
        INFO(all_messages(parsed));
        REQUIRE(parsed.spec);
        const bool expect = row.verdict.starts_with("synthesizable") || row.verdict.starts_with("yes");
        CHECK(synthesizable(*parsed.spec) == expect);
        ++decided;
        // Round trip: the same spec written for slugs gets the same verdict.
        for (input_format to : {input_format::slugsin, input_format::structuredslugs}) {
            const std::string text = write_spec(*parsed.spec, to, {.region_variable = parsed.location_variable});
            const parse_result again = parse_string(text, to, "converted");
            INFO(format_name(to) << ": " << all_messages(again));
            REQUIRE(again.spec);
            CHECK(synthesizable(*again.spec) == expect);
        }
    }
    // SLURP specs need a parser that is not public: refused with a clear message.
    for (const fs::path& dir : {corpus / "slurptest", corpus / "slurp_unsynth"})
        for (const auto& entry : fs::directory_iterator(dir)) {
            if (entry.path().extension() != ".spec") continue;
            const parse_result parsed = parse_file(entry.path().string(), input_format::ltlmop);
            CHECK_FALSE(parsed.spec);
            CHECK(contains(all_messages(parsed), "SLURP"));
            ++refused;
        }
    CHECK(decided >= 25);
    CHECK(refused >= 4);
}

TEST_CASE("the paper's examples: Listing 1 synthesizes, Example 2 and Listing 2 do not", "[ltlmop]") {
    const parse_result listing1 = parse_file((paper / "listing1_firefighting.spec").string(), input_format::ltlmop);
    INFO(all_messages(listing1));
    REQUIRE(listing1.spec);
    CHECK(synthesizable(*listing1.spec));
    REQUIRE(listing1.workspace);
    CHECK(listing1.workspace->locations.size() == 6);  // the wall is an obstacle, no free space
    CHECK(listing1.workspace->adjacent.size() == 7);
    CHECK(listing1.warnings.empty());

    const parse_result example2 = parse_file((paper / "example2_firefighting.spec").string(), input_format::ltlmop);
    INFO(all_messages(example2));
    REQUIRE(example2.spec);
    CHECK_FALSE(synthesizable(*example2.spec));

    const parse_result listing2 = parse_file((paper / "listing2_unrealizable.spec").string(), input_format::ltlmop);
    INFO(all_messages(listing2));
    REQUIRE(listing2.spec);
    CHECK_FALSE(synthesizable(*listing2.spec));
    // "Visit porch" is the only system goal, and it keeps its sentence's line.
    REQUIRE((*listing2.spec)[section::sys_liveness].size() == 1);
    CHECK((*listing2.spec)[section::sys_liveness][0].spec_line == 3);
    CHECK((*listing2.spec)[section::sys_liveness][0].text == "Visit porch");
    // The location is one integer over the six rooms, not a bundle of Booleans.
    const auto location = listing2.spec->find_variable("location");
    REQUIRE(location);
    CHECK(listing2.spec->variables[*location].high == 5);
}

TEST_CASE("LTLMoP specs with parser: ltl", "[ltlmop]") {
    const std::string spec = settings("CompileOptions:\nparser: ltl\n") +
                             "# assumptions\n[]<>(e.knock)\n--\nleft\n[](e.knock -> next(s.beep))\n[]<>(right)\n";
    const parse_result r = parse_temp("ltl", spec, two_rooms());
    INFO(all_messages(r));
    REQUIRE(r.spec);
    CHECK((*r.spec)[section::env_liveness].size() == 1);
    CHECK((*r.spec)[section::sys_init].size() == 1);
    CHECK((*r.spec)[section::sys_liveness].size() == 1);
    CHECK(synthesizable(*r.spec));
    const parse_result bad = parse_temp("ltl_bad", settings("CompileOptions:\nparser: ltl\n") + "--\n[](next(next(s.beep)))\n", two_rooms());
    REQUIRE_FALSE(bad.spec);
    CHECK(contains(all_messages(bad), "next inside next"));
}

TEST_CASE("bad LTLMoP specs fail with the line and the reason", "[ltlmop]") {
    SECTION("an unknown sentence") {
        const parse_result r = parse_temp("unknown_sentence", settings() + "Please go left now\n", two_rooms());
        REQUIRE_FALSE(r.spec);
        CHECK(contains(all_messages(r), "test.spec:10:"));
    }
    SECTION("an unknown region") {
        const parse_result r = parse_temp("unknown_region", settings() + "Visit middle\n", two_rooms());
        REQUIRE_FALSE(r.spec);
        CHECK(contains(all_messages(r), "middle"));
    }
    SECTION("a disabled sensor") {
        const parse_result r = parse_temp("disabled", settings() + "If you are sensing hidden then do beep\n", two_rooms());
        REQUIRE_FALSE(r.spec);
        CHECK(contains(all_messages(r), "'hidden' is disabled in this spec"));
    }
    SECTION("a missing region file") {
        const parse_result r = parse_temp("missing_map", settings() + "Visit left\n", "");
        REQUIRE_FALSE(r.spec);
        CHECK(contains(all_messages(r), "map.regions"));
    }
    SECTION("a malformed region file") {
        const parse_result r = parse_temp("bad_map", settings() + "Visit left\n", "Regions:\n[{\"name\": \"boundary\", \n");
        REQUIRE_FALSE(r.spec);
        CHECK(contains(all_messages(r), "map.regions"));
    }
    SECTION("a SLURP spec") {
        const parse_result r = parse_temp("slurp", settings("CompileOptions:\nparser: slurp\n") + "Go to left.\n", two_rooms());
        REQUIRE_FALSE(r.spec);
        CHECK(contains(all_messages(r), "SLURP"));
    }
    SECTION("an empty LTL spec, at its Spec: header") {
        const parse_result r = parse_temp("empty_ltl", settings("CompileOptions:\nparser: ltl\n"), two_rooms());
        REQUIRE_FALSE(r.spec);
        CHECK(contains(all_messages(r), "test.spec:11:1: error: an LTL spec needs a line of dashes"));
    }
    SECTION("a proposition name that is not an identifier") {
        const parse_result r = parse_temp("bad_name", "Actions:\nbeep, 1\ndo beep if you are in left\nRegionFile:\nmap.regions\nSpec:\nVisit left\n", two_rooms());
        REQUIRE_FALSE(r.spec);
        CHECK(contains(all_messages(r), "test.spec:3:1: error: 'do beep if you are in left' is not a proposition name"));
    }
    SECTION("a file without the headers it needs, at its first line") {
        const parse_result no_header = parse_temp("no_header", "# nothing here\n", two_rooms());
        REQUIRE_FALSE(no_header.spec);
        CHECK(contains(all_messages(no_header), "test.spec:1:1: error: no 'Name:' header"));
        const parse_result no_spec = parse_temp("no_spec", "RegionFile:\nmap.regions\n", two_rooms());
        REQUIRE_FALSE(no_spec.spec);
        CHECK(contains(all_messages(no_spec), "test.spec:1:1: error: the file has no 'Spec:' header"));
        const parse_result no_map = parse_temp("no_map", "Sensors:\nknock, 1\nSpec:\nVisit left\n", two_rooms());
        REQUIRE_FALSE(no_map.spec);
        CHECK(contains(all_messages(no_map), "test.spec:1:1: error: the spec names no region file"));
    }
    SECTION("a region that touches nothing is a warning, not an error") {
        const parse_result r = parse_temp("island", settings() + "Visit left\n", two_rooms(true));
        INFO(all_messages(r));
        REQUIRE(r.spec);
        std::string warnings;
        for (const diagnostic& w : r.warnings) warnings += to_string(w) + "\n";
        CHECK(contains(warnings, "island"));
        CHECK(contains(warnings, "warning:"));
    }
}
