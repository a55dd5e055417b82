#include "support/parse_helpers.hpp"

#include <gr1x/parse.hpp>

#include <catch2/catch.hpp>

using namespace gr1x;
using gr1x::test::first_error;
using gr1x::test::parse_ok;

namespace {
const input_format slugsin = input_format::slugsin;
}

TEST_CASE("slugsin: variables, sections and prefix formulas", "[parse][slugsin]") {
    const spec s = parse_ok(R"(# comment
[INPUT]
req

[OUTPUT]
grant

[ENV_INIT]
! req

[SYS_INIT]
! grant

[ENV_TRANS]
| ! & req ! grant req'

[SYS_TRANS]
$ 2 ^ req' grant' ! ? 0

[SYS_LIVENESS]
| ! req grant
)",
                            slugsin);
    REQUIRE(s.variables.size() == 2);
    CHECK(s.variables[0].name == "req");
    CHECK(s.variables[0].owner == player::env);
    CHECK(s.variables[1].owner == player::sys);
    CHECK(s[section::env_init].size() == 1);
    CHECK(s[section::env_liveness].empty());
    REQUIRE(s[section::sys_trans].size() == 1);
    const conjunct& c = s[section::sys_trans][0];
    CHECK(c.where.line == 18);
    CHECK(c.where.column == 1);
    CHECK(c.text == "$ 2 ^ req' grant' ! ? 0");
    // The buffer's value is its last element: !(req' ^ grant').
    const expr_node& root = s.exprs[c.formula];
    REQUIRE(root.op == expr_op::negation);
    CHECK(s.exprs[root.lhs].op == expr_op::exclusive_or);
}

TEST_CASE("slugsin: sections may repeat and come in any order", "[parse][slugsin]") {
    const spec s = parse_ok("[SYS_TRANS]\na'\n[INPUT]\na\n[SYS_TRANS]\n1\n[OUTPUT]\nb\n", slugsin);
    CHECK(s[section::sys_trans].size() == 2);
    CHECK(s.variables.size() == 2);
}

TEST_CASE("slugsin: error classes carry file, line and column", "[parse][slugsin][errors]") {
    CHECK(first_error("", slugsin) == "test.spec:1:1: error: the file is empty: expected slugs sections such as [INPUT]");
    CHECK(first_error("# only a comment\n\n", slugsin).find("the file is empty") != std::string::npos);
    CHECK(first_error("[INPUT]\na\n[SYS_TRANS]\n& a b\n", slugsin) == "test.spec:4:5: error: unknown variable 'b'");
    CHECK(first_error("[INPUT]\na\n[ENV_INIT]\na'\n", slugsin) ==
          "test.spec:4:1: error: next input 'a'' is not allowed in [ENV_INIT], which may mention only current inputs");
    CHECK(first_error("[OUTPUT]\nb\n[ENV_TRANS]\nb'\n", slugsin).find("next output 'b'' is not allowed in [ENV_TRANS]") !=
          std::string::npos);
    CHECK(first_error("[OUTPUT]\nb\n[ENV_INIT]\nb\n", slugsin).find("output 'b' is not allowed in [ENV_INIT]") !=
          std::string::npos);
    CHECK(first_error("[OUTPUT]\nb\n[SYS_INIT]\nb'\n", slugsin).find("not allowed in [SYS_INIT]") != std::string::npos);
    CHECK(first_error("[INPUT]\na\n[OUTPUT]\na\n", slugsin) ==
          "test.spec:4:1: error: duplicate variable 'a' (first declared at line 2)");
    CHECK(first_error("[INPUT]\na\n[SYS_TRANS]\n& a a a\n", slugsin) ==
          "test.spec:4:7: error: unexpected 'a' after a complete formula");
    CHECK(first_error("[INPUT]\na\n[SYS_TRANS]\n&   a\n", slugsin) ==
          "test.spec:4:6: error: the formula ends too early: an operand is missing");
    CHECK(first_error("[INPUT]\na\n[SYS_TRANS]\n$ 2 a ? 1\n", slugsin).find("refers to a memory element that is not stored yet") !=
          std::string::npos);
    CHECK(first_error("[INPUT]\na\n[SYS_TRANS]\n& ? 0 a\n", slugsin).find("outside of any '$' buffer") != std::string::npos);
    CHECK(first_error("[INPUT]\na\n[SYS_TRANS]\n$ x a\n", slugsin).find("expected the size of the memory buffer") !=
          std::string::npos);
    CHECK(first_error("[INPUT]\na\n[SYS_TRANS]\n2\n", slugsin) == "test.spec:4:1: error: unknown variable '2'");
    CHECK(first_error("[INPUTS]\na\n", slugsin) == "test.spec:1:1: error: unknown section header '[INPUTS]'");
    CHECK(first_error("a\n[INPUT]\nb\n", slugsin) == "test.spec:1:1: error: this line comes before the first section header");
    CHECK(first_error("[INPUT]\na b\n", slugsin) == "test.spec:2:2: error: a variable name cannot contain blanks");
    CHECK(first_error("[INPUT]\na'\n", slugsin).find("cannot end with a prime") != std::string::npos);
    CHECK(first_error("[INPUT]\n&\n", slugsin).find("is an operator") != std::string::npos);
    CHECK(first_error("[OUTPUT_S]\na\n", slugsin).find("belongs to a special slugs option") != std::string::npos);
}

TEST_CASE("slugsin: every bad line is reported, in order", "[parse][slugsin][errors]") {
    parse_result r = parse_string("[INPUT]\na\n[SYS_TRANS]\n& a\nb\n| a a\n!\n", slugsin, "f");
    REQUIRE(r.errors.size() == 3);
    CHECK(r.errors[0].where.line == 4);
    CHECK(r.errors[1].where.line == 5);
    CHECK(r.errors[2].where.line == 7);
}

TEST_CASE("slugsin: deep nesting parses without exhausting the stack", "[parse][slugsin]") {
    std::string deep = "[INPUT]\na\n[SYS_TRANS]\n";
    for (int k = 0; k < 100000; ++k) deep += "& a ";
    deep += "a\n";
    spec s = parse_ok(deep, slugsin);
    CHECK(s[section::sys_trans][0].formula == s.exprs.variable(0, expr_type::boolean, false));  // a & a & ... = a
    CHECK(first_error(std::string("[INPUT]\na\0b\n", 12), slugsin).find("NUL") != std::string::npos);
}

TEST_CASE("parse_file reports unreadable files without a line", "[parse]") {
    parse_result r = parse_file("/nonexistent/x.slugsin", slugsin);
    REQUIRE(r.errors.size() == 1);
    CHECK(to_string(r.errors[0]).rfind("/nonexistent/x.slugsin: error: cannot read the file", 0) == 0);
    CHECK(to_string(parse_file("/tmp", slugsin).errors.at(0)) == "/tmp: error: this is a directory, not a file");
}

TEST_CASE("formats are chosen by extension or by name", "[parse]") {
    CHECK(format_from_path("a/b.slugsin") == input_format::slugsin);
    CHECK(format_from_path("b.structuredslugs") == input_format::structuredslugs);
    CHECK(format_from_path("robot.spec") == input_format::ltlmop);
    CHECK(format_from_path("arbiter.spc") == input_format::spc);
    CHECK_FALSE(format_from_path("b.txt").has_value());
    CHECK(format_from_name("structuredslugs") == input_format::structuredslugs);
    CHECK(format_from_name("spc") == input_format::spc);
    CHECK_FALSE(format_from_name("aut").has_value());
    CHECK(format_name(input_format::slugsin) == "slugsin");
}

TEST_CASE("slugsin: memory buffers nest, and ? sees only the innermost one", "[parse][slugsin]") {
    // Found by the random differential test: a nested '$' used to write into freed memory.
    spec s = parse_ok("[INPUT]\na\nb\n[SYS_TRANS]\n$ 1 $ 1 a\n$ 2 $ 2 b ! ? 0 & ? 0 a\n", slugsin);
    CHECK(s[section::sys_trans][0].formula == s.exprs.variable(0, expr_type::boolean, false));
    const expr_node& second = s.exprs[s[section::sys_trans][1].formula];
    REQUIRE(second.op == expr_op::conjunction);  // (! b) & a: the outer ? 0 is the inner buffer's value
}
