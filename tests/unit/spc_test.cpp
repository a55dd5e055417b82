// gr1c's .spc format: the corpus verdicts measured with gr1c and gr1py, gr1c's flawed specs,
// located errors, gr1c's precedence, and specs written by write_spc and read back.

#include "support/parse_helpers.hpp"
#include "support/random_spec.hpp"

#include <gr1x/error.hpp>
#include <gr1x/gr1x.hpp>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

using namespace gr1x;
using gr1x::test::first_error;
using gr1x::test::parse_ok;

namespace {

namespace fs = std::filesystem;

const fs::path corpus = fs::path(GR1X_SHARED_DIR) / "corpus";

bool realizable(const spec& s, init_mode mode) { return solve(compile(s), {.init = mode}).realizable; }

std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

parse_result parse_spc(const std::string& text, const std::string& file = "test.spec") {
    return parse_string(text, input_format::spc, file);
}

std::string all_errors(const parse_result& r) {
    std::string out;
    for (const diagnostic& d : r.errors) out += to_string(d) + "\n";
    return out;
}

// One row of an EXPECTED.md verdict table: the `ae` and `all` columns, as written there.
struct expected_row {
    fs::path file;
    std::string ae, all;
};

std::vector<std::string> cells(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, '|')) {
        cell.erase(0, cell.find_first_not_of(' '));
        cell.erase(cell.find_last_not_of(' ') + 1);
        out.push_back(cell);
    }
    return out;
}

// The rows whose first cell is a .spc file: the verdict tables of both EXPECTED.md files
// (the flawed specs' table has a different shape and is checked below).
std::vector<expected_row> expected_rows(const fs::path& dir) {
    std::vector<expected_row> rows;
    std::stringstream table(read(dir / "EXPECTED.md"));
    for (std::string line; std::getline(table, line);) {
        if (line.rfind("## Flawed", 0) == 0) break;
        const std::vector<std::string> c = cells(line);  // c[0] is the text before the first '|'
        if (c.size() > 5 && c[1].size() > 4 && c[1].ends_with(".spc")) rows.push_back({dir / c[1], c[4], c[5]});
    }
    return rows;
}

bool corpus_missing() {
    if (fs::exists(corpus / "gr1c" / "EXPECTED.md")) return false;
    WARN("skipped: " << corpus << " is not available");
    return true;
}

const std::string reach_error = "'<>' is a reachability goal of 'gr1c rg'";

// Decides the rows of both verdict tables for which `wanted(file)` holds; returns how many.
std::size_t check_verdicts(const std::function<bool(const fs::path&)>& wanted) {
    std::vector<expected_row> rows = expected_rows(corpus / "gr1c");
    const std::vector<expected_row> gr1py = expected_rows(corpus / "gr1py");
    rows.insert(rows.end(), gr1py.begin(), gr1py.end());
    CHECK(rows.size() == 35);
    std::size_t decided = 0;
    for (const expected_row& row : rows) {
        if (!wanted(row.file)) continue;
        INFO(row.file.string());
        const parse_result r = parse_spc(read(row.file), row.file.string());
        if (row.ae == "error (R)") {
            // Reachability specs are for `gr1c rg`; `gr1c -r` rejects them too.
            REQUIRE_FALSE(r.spec);
            CHECK(r.errors.front().message.find(reach_error) != std::string::npos);
            continue;
        }
        INFO(all_errors(r));
        REQUIRE(r.spec);
        const std::string text = write_spec(*r.spec, input_format::spc);
        INFO(text);
        const game original = compile(*r.spec);
        const game again = compile(parse_ok(text, input_format::spc));
        for (init_mode mode : {init_mode::ae, init_mode::all}) {
            const bool expected = (mode == init_mode::ae ? row.ae : row.all) == "realizable";
            CHECK(solve(original, {.init = mode}).realizable == expected);
            CHECK(solve(again, {.init = mode}).realizable == expected);
        }
        ++decided;
    }
    return decided;
}

// The one corpus spec that takes gr1x most of a minute to compile (900k environment nodes).
bool slow(const fs::path& file) { return file.filename() == "2trolls.spc"; }

}  // namespace

TEST_CASE("every gr1c and gr1py corpus spec gets the verdicts measured with gr1c, and keeps them through write_spc",
          "[spc][corpus]") {
    if (corpus_missing()) return;
    CHECK(check_verdicts([](const fs::path& f) { return !slow(f); }) == 28);
    WARN("examples/jit/2trolls.spc is left to the test tagged [.slow]");
}

TEST_CASE("the slow corpus spec gets its verdicts too", "[corpus][.slow]") {
    if (corpus_missing()) return;
    CHECK(check_verdicts(slow) == 1);
}

TEST_CASE("gr1c's flawed specs are rejected where gr1c rejects them", "[spc][corpus]") {
    if (corpus_missing()) return;
    struct flaw {
        std::string file;
        std::uint32_t line;
        std::string message;
    };
    const std::vector<flaw> flaws = {
        {"flawed_specs/duplicate_crossvars.spc", 2, "duplicate variable 'x' (first declared at line 1)"},
        {"flawed_specs/duplicate_envvars.spc", 1, "duplicate variable 'x' (first declared at line 1)"},
        {"flawed_specs/invalidvarnames.spc", 1, "expected a number, the lower bound of the domain of 'y', found '['"},
        {"flawed_specs/trivial_dupeinit.spc", 5, "duplicate ENVINIT section (the first is at line 4)"},
        {"flawed_specs/trivial_novars.spc", 1, "no variables declared"},
        {"flawed_specs/trivial_trans.spc", 5, "expected '[]' to begin the sentence in ENVTRANS, found 'y'"},
        {"flawed_specs/trivial_trans2.spc", 6, "expected ';' to end the ENVTRANS section of line 5"},
        {"flawed_specs/trivial_trans3.spc", 5, "system variable 'y'' is not allowed in ENVTRANS"},
        {"flawed_specs/trivialnb_lowerbound.spc", 1, "the lower bound of 'y' must be 0"},
        {"flawed_reach_specs/duplicate_crossvars.spc", 2, "duplicate variable 'x'"},
        {"flawed_reach_specs/duplicate_envvars.spc", 1, "duplicate variable 'x'"},
        {"flawed_reach_specs/trivial_extragoals.spc", 10, reach_error},
    };
    std::size_t flawed_specs = 0;
    for (const auto& entry : fs::directory_iterator(corpus / "gr1c" / "tests" / "flawed_specs"))
        flawed_specs += entry.path().extension() == ".spc";
    CHECK(flawed_specs == 9);
    for (const flaw& f : flaws) {
        const fs::path path = corpus / "gr1c" / "tests" / f.file;
        const parse_result r = parse_spc(read(path), path.string());
        INFO(f.file << "\n" << all_errors(r));
        REQUIRE_FALSE(r.spec);
        REQUIRE_FALSE(r.errors.empty());
        CHECK(r.errors.front().where.line == f.line);
        CHECK(r.errors.front().message.find(f.message) != std::string::npos);
    }
    // Flawed only as a reachability game: as a GR(1) spec `gr1c -r` finds it realizable.
    const spec repgoal =
        parse_ok(read(corpus / "gr1c" / "tests" / "flawed_reach_specs" / "trivial_repgoal.spc"), input_format::spc);
    CHECK(realizable(repgoal, init_mode::ae));
    CHECK(realizable(repgoal, init_mode::all));
}

TEST_CASE("spc errors point at the offending token", "[spc]") {
    const std::string head = "ENV: x;\nSYS: y n [0,3];\n";
    CHECK(first_error(head + "SYSINIT: y & z;\n", input_format::spc) == "test.spec:3:14: error: unknown variable 'z'");
    CHECK(
        first_error(head + "ENVTRANS: [](x' -> y');\n", input_format::spc) ==
        "test.spec:3:20: error: system variable 'y'' is not allowed in ENVTRANS, which may mention unprimed variables "
        "and primed environment variables");
    CHECK(first_error(head + "SYSGOAL: []<>y';\n", input_format::spc) ==
          "test.spec:3:14: error: system variable 'y'' is not allowed in SYSGOAL, which may mention only unprimed "
          "variables");
    CHECK(first_error(head + "ENVINIT: y;\n", input_format::spc) ==
          "test.spec:3:10: error: system variable 'y' is not allowed in ENVINIT, which may mention only unprimed "
          "environment variables");
    CHECK(first_error("SYS: n [1,3];\n", input_format::spc) ==
          "test.spec:1:9: error: the lower bound of 'n' must be 0: gr1c's integer domains are [0,n]");
    CHECK(first_error("SYS: n [0 3];\n", input_format::spc) == "test.spec:1:11: error: expected ',', found '3'");
    CHECK(first_error("SYS: n [0,2.5];\n", input_format::spc) ==
          "test.spec:1:11: error: the number 2.5 is not an integer (gr1c would silently truncate it)");
    CHECK(first_error(head + "SYSINIT: y ) ;\n", input_format::spc) ==
          "test.spec:3:12: error: expected an operator or the end of the formula, found ')'");
    CHECK(first_error(head + "SYSINIT: y & ;\n", input_format::spc) ==
          "test.spec:3:14: error: expected a formula, found ';'");
    CHECK(first_error(head + "SYSINIT: (y | x;\n", input_format::spc) ==
          "test.spec:3:16: error: expected ')', found ';'");
    CHECK(first_error(head + "SYSGOAL: []<>y", input_format::spc) ==
          "test.spec:3:15: error: expected ';' to end the SYSGOAL section of line 3, found the end of the file");
    CHECK(first_error(head + "SYSTRANS: [](n' = 1 + n);\n", input_format::spc) ==
          "test.spec:3:21: error: arithmetic ('+') is not part of gr1c's format: a comparison is a variable against a "
          "number, as in x <= 3");
    CHECK(first_error(head + "SYSTRANS: [](n' = n);\n", input_format::spc) ==
          "test.spec:3:19: error: gr1c compares a variable only with a number, not with another variable");
    CHECK(first_error(head + "SYSINIT: y = 1;\n", input_format::spc) ==
          "test.spec:3:12: error: 'y' is Boolean: gr1c compares only integer variables with numbers; write y or !y");
    CHECK(first_error(head + "SYSINIT: n;\n", input_format::spc) ==
          "test.spec:3:10: error: integer variable 'n' must be compared with a number, as in n = 0");
    CHECK(first_error(head + "SYSTRANS: [] y [] y';\n", input_format::spc) ==
          "test.spec:3:16: error: expected an operator or the end of the formula, found '[]'");
    CHECK(
        first_error(head + "SYSGOAL: <>y;\n", input_format::spc).starts_with("test.spec:3:10: error: " + reach_error));
    CHECK(first_error("x;\nSYS: y;\n", input_format::spc) ==
          "test.spec:1:1: error: expected a section keyword such as 'ENV:', 'SYSTRANS:' or 'SYSGOAL:', found 'x'");
    CHECK(first_error("", input_format::spc) ==
          "test.spec:1:1: error: no variables declared: gr1c needs at least one variable after 'ENV:' or 'SYS:'");

    // Errors in separate sentences and sections are all reported, in file order.
    const parse_result r = parse_spc(head + "SYSTRANS: [](y' & q) & [](n' = 9) & [](y -> );\nSYSGOAL: []<>w;\n");
    REQUIRE(r.errors.size() == 3);
    CHECK(to_string(r.errors[0]) == "test.spec:3:19: error: unknown variable 'q'");
    CHECK(to_string(r.errors[2]) == "test.spec:4:14: error: unknown variable 'w'");
    CHECK(r.errors[1].where.line == 3);
}

TEST_CASE("spc sections, sentences and goals become conjuncts", "[spc]") {
    const parse_result r = parse_spc(
        "# comment\nENV: x;\nSYS: y n [0,4] z;  # three\n"
        "ENVTRANS: [] (x -> !x')   # alternate\n & [] True;\n"
        "SYSTRANS:;\nSYSTRANS: [](n' >= 2)\n& [](n' != 3);\n"
        "SYSGOAL: []<>y&x & []<> !y;\nSYSINIT: n = 7; ENVGOAL:;\n");
    INFO(all_errors(r));
    REQUIRE(r.spec);
    const spec& s = *r.spec;
    REQUIRE(s.variables.size() == 4);
    CHECK(s.variables[2].name == "n");
    CHECK(s.variables[2].type == expr_type::integer);
    CHECK(s.variables[2].high == 4);
    CHECK(s.variables[3].owner == player::sys);
    CHECK(s[section::env_trans].size() == 2);
    CHECK(s[section::env_trans][0].text == "(x -> !x')");
    CHECK(s[section::env_trans][0].where.line == 4);
    CHECK(s[section::env_trans][0].where.column == 14);
    CHECK(s[section::sys_trans].size() == 2);  // TRANS sections accumulate
    REQUIRE(s[section::sys_liveness].size() == 2);
    CHECK(s[section::sys_liveness][0].text == "y&x");
    CHECK(s[section::env_liveness].empty());
    // `n = 7` is out of the domain: simply false, as in gr1c.
    CHECK_FALSE(realizable(s, init_mode::ae));
    // SYS: not at the start of a line is gr1c-incompatible but readable.
    REQUIRE(r.warnings.size() == 1);
    CHECK(to_string(r.warnings[0]) == "test.spec:10:17: warning: gr1c accepts 'ENVGOAL:' only at the start of a line");
}

TEST_CASE("spc formulas use gr1c's precedence, where gr1py's differs", "[spc]") {
    // The test specs of corpus/gr1py/EXPECTED.md, with the verdicts of a gr1c build.
    const parse_result flat =
        parse_spc("ENV: ;\nSYS: a b c;\nSYSINIT: a | b & c;\nSYSTRANS: [](c' <-> c);\nSYSGOAL: []<>!c;\n");
    REQUIRE(flat.spec);
    CHECK_FALSE(realizable(*flat.spec, init_mode::ae));  // (a | b) & c forces c
    REQUIRE(flat.warnings.size() == 1);
    CHECK(flat.warnings[0].message.starts_with("gr1c reads 'a | b & c' as '(a | b) & c'"));
    CHECK(flat.warnings[0].where.column == 16);
    const spec grouped = parse_ok(
        "ENV: ;\nSYS: a b c;\nSYSINIT: a | (b & c);\nSYSTRANS: [](c' <-> c);\nSYSGOAL: []<>!c;\n", input_format::spc);
    CHECK(realizable(grouped, init_mode::ae));

    const std::string chain =
        "ENV: ;\nSYS: a b c;\nSYSINIT: a -> b -> c;\nSYSTRANS: [](a' <-> a) & [](c' <-> c);\n"
        "SYSGOAL: []<>!a & []<>!c;\n";
    const parse_result left = parse_spc(chain);
    REQUIRE(left.spec);
    CHECK_FALSE(realizable(*left.spec, init_mode::ae));  // (a -> b) -> c is false where a = c = 0
    REQUIRE(left.warnings.size() == 1);
    CHECK(left.warnings[0].message.starts_with("gr1c reads 'a -> b -> c' as '(a -> b) -> c'"));

    // Readings both tools share: '!' takes one operand, '&' and '|' go left to right, and
    // '->' binds more loosely than both; none of these warns.
    const std::string vars = "ENV: ;\nSYS: a b c;\n";
    for (const char* same :
         {"SYSINIT: !a & b;", "SYSINIT: a & b | c;", "SYSINIT: a & b -> c;", "SYSINIT: (a -> b) -> c;"}) {
        INFO(same);
        const parse_result r = parse_spc(vars + same);
        REQUIRE(r.spec);
        CHECK(r.warnings.empty());
    }
    const spec s = parse_ok(vars + "SYSINIT: !a & b | c;\n", input_format::spc);
    const expr_node& top = s.exprs[s[section::sys_init][0].formula];  // ((!a) & b) | c
    REQUIRE(top.op == expr_op::disjunction);
    const expr_node& l = s.exprs[top.lhs].op == expr_op::conjunction ? s.exprs[top.lhs] : s.exprs[top.rhs];
    REQUIRE(l.op == expr_op::conjunction);
    CHECK((s.exprs[l.lhs].op == expr_op::negation || s.exprs[l.rhs].op == expr_op::negation));
}

TEST_CASE("spc: an env dead end is a win for the system, as in gr1c", "[spc]") {
    const spec s =
        parse_ok("ENV: x;\nSYS: y;\nENVTRANS: [](!y);\nSYSINIT: y;\nSYSGOAL: []<>False;\n", input_format::spc);
    CHECK(realizable(s, init_mode::ae));
}

TEST_CASE("write_spc: shifted integers, expanded comparisons, step goals", "[spc][writer]") {
    const spec s = parse_ok(
        "[INPUT]\nr\n[OUTPUT]\nc:2...4\nd:0...1\n[SYS_INIT]\nc = 3\n[SYS_TRANS]\nc' = c\nc + d < 4\n"
        "[SYS_LIVENESS]\nc' > 2\nr & c' = 4\n",
        input_format::structuredslugs);
    const std::string text = write_spec(s, input_format::spc);
    INFO(text);
    CHECK(text.find("# c is written minus 2: gr1c's domains start at 0\n") != std::string::npos);
    CHECK(text.find("ENV: r;\nSYS: c [0,2] d [0,1] sys_step_goal;\n") != std::string::npos);
    CHECK(text.find("SYSINIT:\n  # line 7: c = 3\n  (c = 1)\n;\n") != std::string::npos);
    CHECK(text.find("[]((c = 0 & c' = 0) | (c = 1 & c' = 1) | (c = 2 & c' = 2))") != std::string::npos);
    CHECK(text.find("[]<>(c > 0)") != std::string::npos);  // next-only goal, over the current state
    CHECK(text.find("& []<>sys_step_goal\n") != std::string::npos);
    CHECK(text.find("& [](sys_step_goal' <-> (r & (c' = 2)))\n") != std::string::npos);
    const spec again = parse_ok(text, input_format::spc);
    for (init_mode mode : {init_mode::ae, init_mode::all}) CHECK(realizable(again, mode) == realizable(s, mode));

    CHECK_THROWS_AS(write_spec(parse_ok("[OUTPUT]\n_x\n", input_format::structuredslugs), input_format::spc),
                    usage_error);
    // gr1c needs a variable; an unused one changes nothing.
    const std::string empty =
        write_spec(parse_ok("[SYS_LIVENESS]\nFALSE\n", input_format::structuredslugs), input_format::spc);
    CHECK(empty.find("SYS: unused;\n") != std::string::npos);
    CHECK_FALSE(realizable(parse_ok(empty, input_format::spc), init_mode::ae));
}

TEST_CASE("random specs written by write_spc keep their verdicts", "[spc][writer][random]") {
    std::size_t step_goals = 0, integers = 0;
    for (std::uint64_t seed = 1; seed <= 300; ++seed) {
        const test::random_spec r = test::make_random_spec(seed);
        const spec s = parse_ok(r.text, r.format);
        const std::string text = write_spec(s, input_format::spc);
        INFO("seed " << seed << "\n" << r.text << "\n---\n" << text);
        step_goals += text.find("step_goal") != std::string::npos;
        integers += text.find(" [0,") != std::string::npos;
        const spec again = parse_ok(text, input_format::spc);
        for (init_mode mode : {init_mode::ae, init_mode::all}) CHECK(realizable(again, mode) == realizable(s, mode));
    }
    CHECK(step_goals > 30);
    CHECK(integers > 50);
}
