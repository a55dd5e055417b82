#include <gr1x/expr.hpp>

#include <catch2/catch.hpp>

using namespace gr1x;

TEST_CASE("expr_store shares equal nodes and orders commutative operands", "[expr]") {
    expr_store e;
    const expr_id a = e.variable(0, expr_type::boolean, false);
    const expr_id b = e.variable(1, expr_type::boolean, true);
    CHECK(e.variable(0, expr_type::boolean, false) == a);
    CHECK(a != b);
    CHECK(e.conjunction(a, b) == e.conjunction(b, a));
    CHECK(e.disjunction(a, b) == e.disjunction(b, a));
    CHECK(e.exclusive_or(a, b) == e.exclusive_or(b, a));
    CHECK(e.less(e.integer(1), e.variable(2, expr_type::integer, false)) !=
          e.less(e.variable(2, expr_type::integer, false), e.integer(1)));
}

TEST_CASE("expr_store folds constants", "[expr]") {
    expr_store e;
    const expr_id t = e.boolean(true);
    const expr_id f = e.boolean(false);
    const expr_id a = e.variable(0, expr_type::boolean, false);
    CHECK(e.negation(t) == f);
    CHECK(e.negation(e.negation(a)) == a);
    CHECK(e.conjunction(a, t) == a);
    CHECK(e.conjunction(a, f) == f);
    CHECK(e.disjunction(f, a) == a);
    CHECK(e.disjunction(a, t) == t);
    CHECK(e.exclusive_or(a, a) == f);
    CHECK(e.exclusive_or(t, a) == e.negation(a));
    CHECK(e.implication(f, a) == t);
    CHECK(e.equivalence(a, a) == t);
    CHECK(e.sum(e.integer(2), e.integer(3)) == e.integer(5));
    CHECK(e.is_constant(e.less(e.integer(2), e.integer(3)), true));
    CHECK(e.is_constant(e.less_equal(e.integer(4), e.integer(3)), false));
    const expr_id x = e.variable(1, expr_type::integer, true);
    CHECK(e.is_constant(e.equal(x, x), true));
    CHECK(e.is_constant(e.less(x, x), false));
    CHECK(e[e.sum(x, e.integer(1))].type == expr_type::integer);
}
