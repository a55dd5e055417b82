#include "support/parse_helpers.hpp"

#include <gr1x/parse.hpp>

#include <catch2/catch.hpp>

using namespace gr1x;
using gr1x::test::first_error;
using gr1x::test::parse_ok;

namespace {
const input_format structured = input_format::structuredslugs;

const expr_node& root_of(const spec& s, section sec, std::size_t k = 0) { return s.exprs[s[sec].at(k).formula]; }
}  // namespace

TEST_CASE("structuredslugs: integer declarations keep their range", "[parse][structuredslugs]") {
    const spec s = parse_ok("[INPUT]\nx:0...23\nc : 2 ... 8\nk:3...3\ndoor\n[OUTPUT]\nmove\n", structured);
    REQUIRE(s.variables.size() == 5);
    CHECK(s.variables[0].type == expr_type::integer);
    CHECK(s.variables[0].low == 0);
    CHECK(s.variables[0].high == 23);
    CHECK(s.variables[1].name == "c");
    CHECK(s.variables[1].low == 2);
    CHECK(s.variables[1].high == 8);
    CHECK(s.variables[2].domain_size() == 1);
    CHECK(s.variables[3].type == expr_type::boolean);
    CHECK(s.variables[4].owner == player::sys);
}

TEST_CASE("structuredslugs: precedence and associativity follow slugs' grammar", "[parse][structuredslugs]") {
    const spec s = parse_ok(R"([INPUT]
a
b
c
[SYS_TRANS]
a | b & c
b -> a -> b
a <-> b ^ c
!a & b
)",
                            structured);
    // a | (b & c)
    CHECK(root_of(s, section::sys_trans, 0).op == expr_op::disjunction);
    // -> is left-associative: (b -> a) -> b == !(!b | a) | b
    const expr_node& imp = root_of(s, section::sys_trans, 1);
    REQUIRE(imp.op == expr_op::disjunction);
    const bool left_is_negated_implication =
        s.exprs[imp.lhs].op == expr_op::negation || s.exprs[imp.rhs].op == expr_op::negation;
    CHECK(left_is_negated_implication);
    // <-> binds loosest: a <-> (b ^ c) is !(a ^ (b ^ c))
    const expr_node& iff = root_of(s, section::sys_trans, 2);
    REQUIRE(iff.op == expr_op::negation);
    CHECK(s.exprs[iff.lhs].op == expr_op::exclusive_or);
    // ! binds tighter than &
    CHECK(root_of(s, section::sys_trans, 3).op == expr_op::conjunction);
}

TEST_CASE("structuredslugs: arithmetic, comparisons and next", "[parse][structuredslugs]") {
    const spec s = parse_ok(R"([INPUT]
x:0...10
[OUTPUT]
y:3...7
go
[SYS_TRANS]
x' = x + 1
(y'+1) >= y
X(go & x = 2)
next(x) != 4 & ! go'
[ENV_LIVENESS]
x'=3
)",
                            structured);
    const expr_node& eq = root_of(s, section::sys_trans, 0);
    REQUIRE(eq.op == expr_op::equal);
    const expr_node& ge = root_of(s, section::sys_trans, 1);
    CHECK(ge.op == expr_op::less_equal);  // a >= b is b <= a
    // X(...) primes everything inside.
    const expr_node& nxt = root_of(s, section::sys_trans, 2);
    REQUIRE(nxt.op == expr_op::conjunction);
    for (expr_id side : {nxt.lhs, nxt.rhs}) {
        const expr_node& n = s.exprs[side];
        if (n.op == expr_op::variable) CHECK(n.next);
    }
    CHECK(s[section::env_liveness].size() == 1);
}

TEST_CASE("structuredslugs: slugsin lines pass through", "[parse][structuredslugs]") {
    const spec s = parse_ok("[INPUT]\na\nb\n[SYS_TRANS]\n| ! a b'\n$ 1 & a b\n& a b\n", structured);
    CHECK(root_of(s, section::sys_trans, 0).op == expr_op::disjunction);
    CHECK(root_of(s, section::sys_trans, 1).op == expr_op::conjunction);
    CHECK(root_of(s, section::sys_trans, 2).op == expr_op::conjunction);
}

TEST_CASE("structuredslugs: error classes carry file, line and column", "[parse][structuredslugs][errors]") {
    CHECK(first_error("", structured).find("the file is empty") != std::string::npos);
    CHECK(first_error("[INPUT]\nx:0...3\n[SYS_TRANS]\nx = y\n", structured) == "test.spec:4:5: error: unknown variable 'y'");
    CHECK(first_error("[INPUT]\nx:0...3\n[ENV_INIT]\nx' = 1\n", structured).find("4:1: error: next input 'x'' is not allowed") !=
          std::string::npos);
    CHECK(first_error("[INPUT]\nx:0...3\n[SYS_TRANS]\nx = 30\n", structured) ==
          "test.spec:4:5: error: 30 is outside the range 0...3 of 'x'");
    CHECK(first_error("[INPUT]\nx:0...3\n[SYS_TRANS]\n4 != x'\n", structured).find("4 is outside the range 0...3") !=
          std::string::npos);
    CHECK(first_error("[INPUT]\nx:5...3\n", structured) == "test.spec:2:3: error: the range 5...3 is empty");
    CHECK(first_error("[INPUT]\nx:-2...3\n", structured).find("negative range bounds") != std::string::npos);
    CHECK(first_error("[INPUT]\nx:0..3\n", structured).find("declared as name:low...high") != std::string::npos);
    CHECK(first_error("[INPUT]\nx:0...3\n[OUTPUT]\nx\n", structured).find("duplicate variable 'x'") != std::string::npos);
    CHECK(first_error("[INPUT]\nX\n", structured).find("is a keyword") != std::string::npos);
    CHECK(first_error("[INPUT]\na@1\n", structured).find("invalid character '@'") != std::string::npos);
    CHECK(first_error("[INPUT]\na\n[SYS_TRANS]\na & (a | a\n", structured) ==
          "test.spec:4:11: error: unexpected end of line, expected ')'");
    CHECK(first_error("[INPUT]\na\n[SYS_TRANS]\na a\n", structured) == "test.spec:4:3: error: unexpected 'a'");
    CHECK(first_error("[INPUT]\na\n[SYS_TRANS]\na &\n", structured).find("4:4: error: unexpected end of line") !=
          std::string::npos);
    CHECK(first_error("[INPUT]\nx:0...3\n[SYS_TRANS]\nx & x = 1\n", structured).find("expected a comparison operator") !=
          std::string::npos);
    CHECK(first_error("[INPUT]\na\n[SYS_TRANS]\na + 1 = 2\n", structured).find("Boolean variable 'a' cannot be used in an integer") !=
          std::string::npos);
    CHECK(first_error("[INPUT]\nx:0...3\n[SYS_TRANS]\nx - 1 = 2\n", structured).find("subtraction is not supported") !=
          std::string::npos);
    CHECK(first_error("[INPUT]\nx:0...3\n[SYS_TRANS]\nx * 2 = 2\n", structured).find("multiplication") != std::string::npos);
    CHECK(first_error("[INPUT]\na\n[SYS_TRANS]\nG a\n", structured).find("temporal operator 'G'") != std::string::npos);
    CHECK(first_error("[INPUT]\na\n[SYS_TRANS]\na U a\n", structured).find("temporal operator 'U'") != std::string::npos);
    CHECK(first_error("[INPUT]\na\n[SYS_TRANS]\nX X a\n", structured).find("nested next") != std::string::npos);
    CHECK(first_error("[INPUT]\na\n[SYS_TRANS]\nX a'\n", structured).find("primed inside a next operator") != std::string::npos);
    CHECK(first_error("[INPUT]\na\n[SYS_TRANS]\na # note\n", structured).find("comment must be on a line of its own") !=
          std::string::npos);
    // A '$' makes the line slugsin, as in slugs' compiler.
    CHECK(first_error("[INPUT]\na\n[SYS_TRANS]\na $ b\n", structured) ==
          "test.spec:4:3: error: unexpected '$' after a complete formula");
    CHECK(first_error("[INPUT]\na\n[SYS_TRANS]\na ; b\n", structured) == "test.spec:4:3: error: unexpected character ';'");
    CHECK(first_error("[OBSERVABLE_INPUT]\na\n", structured).find("special slugs option") != std::string::npos);
}
