#include "compile/program.hpp"

#include <gr1x/expr.hpp>

#include <catch2/catch.hpp>

#include <vector>

using namespace gr1x;
using namespace gr1x::detail;

namespace {
// Two variables: slot 0 = b (Boolean, current), slot 1 = x (0..5, current), slots 2, 3 = next.
struct fixture {
    expr_store e;
    expr_id b = e.variable(0, expr_type::boolean, false);
    expr_id x = e.variable(1, expr_type::integer, false);
    expr_id b_next = e.variable(0, expr_type::boolean, true);
    expr_id x_next = e.variable(1, expr_type::integer, true);
    std::vector<interval> unknown{bool_unknown, {0, 5}, bool_unknown, {0, 5}};
};
}  // namespace

TEST_CASE("programs evaluate over intervals: three-valued logic and integer bounds", "[program]") {
    fixture f;
    // b -> x' = x + 1
    const expr_id formula = f.e.implication(f.b, f.e.equal(f.x_next, f.e.sum(f.x, f.e.integer(1))));
    const program p = compile_formula(f.e, formula, 2);
    CHECK(p.support == std::vector<slot_id>{0, 1, 3});
    evaluator eval;
    std::vector<interval> v = f.unknown;
    CHECK(eval.evaluate(p, v) == bool_unknown);
    v[0] = bool_false;
    CHECK(eval.evaluate(p, v) == bool_true);
    v[0] = bool_true;
    v[1] = {5, 5};
    CHECK(eval.evaluate(p, v) == bool_false);  // x' <= 5 < 6 = x + 1
    v[1] = {2, 2};
    CHECK(eval.evaluate(p, v) == bool_unknown);
    v[3] = {0, 2};
    CHECK(eval.evaluate(p, v) == bool_false);  // x' in 0..2 cannot be 3
    v[3] = {3, 3};
    CHECK(eval.evaluate(p, v) == bool_true);
}

TEST_CASE("specialize folds known slots and keeps only what is still open", "[program]") {
    fixture f;
    const expr_id formula =
        f.e.conjunction(f.e.implication(f.b, f.e.less_equal(f.x_next, f.e.sum(f.x, f.e.integer(1)))), f.e.negation(f.b_next));
    const program p = compile_formula(f.e, formula, 2);
    std::vector<interval> v = f.unknown;
    v[0] = bool_false;
    v[1] = {2, 2};
    const program r = specialize(p, v);
    CHECK(r.support == std::vector<slot_id>{2});  // only !b' is left
    evaluator eval;
    for (std::int64_t bn : {0, 1}) {
        for (std::int64_t xn = 0; xn <= 5; ++xn) {
            std::vector<interval> full = v;
            full[2] = {bn, bn};
            full[3] = {xn, xn};
            CHECK(eval.evaluate(r, full) == eval.evaluate(p, full));
        }
    }
    v[0] = bool_true;
    const program r2 = specialize(p, v);
    CHECK(r2.support == std::vector<slot_id>{2, 3});
    v[2] = bool_true;
    CHECK(specialize(p, v).is_constant(false));
    // A bound decided by the domain alone folds too: x' <= 5 + 1 always holds.
    std::vector<interval> w = f.unknown;
    w[0] = bool_true;
    w[1] = {5, 5};
    w[2] = bool_false;
    CHECK(specialize(p, w).is_constant(true));
}

TEST_CASE("split_conjunction flattens top-level conjunctions only", "[program]") {
    fixture f;
    const expr_id parts = f.e.conjunction(f.e.conjunction(f.b, f.b_next), f.e.disjunction(f.b, f.e.equal(f.x, f.x_next)));
    CHECK(split_conjunction(f.e, parts).size() == 3);
    CHECK(split_conjunction(f.e, f.b).size() == 1);
}
