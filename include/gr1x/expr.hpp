#pragma once
/// \file
/// Formulas as a hash-consed DAG over the current and next values of spec variables.
/// Integers stay integers: comparisons and sums are nodes, nothing is bit-blasted.

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace gr1x {

/// Index of a node in an expr_store.
using expr_id = std::uint32_t;

enum class expr_type : std::uint8_t { boolean, integer };

enum class expr_op : std::uint8_t {
    constant,      ///< literal `value` (0/1 for Booleans)
    variable,      ///< variable `var`, its next value when `next` is set
    negation,      ///< !lhs
    conjunction,   ///< lhs & rhs
    disjunction,   ///< lhs | rhs
    exclusive_or,  ///< lhs ^ rhs
    sum,           ///< lhs + rhs over integers, exact (no wrap-around)
    equal,         ///< lhs = rhs over integers
    less,          ///< lhs < rhs over integers
    less_equal,    ///< lhs <= rhs over integers
};

struct expr_node {
    expr_op op = expr_op::constant;
    expr_type type = expr_type::boolean;
    bool next = false;
    std::uint32_t var = 0;
    expr_id lhs = 0;
    expr_id rhs = 0;
    std::int64_t value = 0;

    friend bool operator==(const expr_node&, const expr_node&) = default;
};

/// Owns the nodes of all formulas of one specification. Structurally equal nodes are
/// shared, operands of commutative operators are ordered, and constants are folded, so
/// equal sub-formulas have equal ids. Node ids are stable; operands precede their users.
class expr_store {
public:
    expr_id boolean(bool value);
    expr_id integer(std::int64_t value);
    expr_id variable(std::uint32_t var, expr_type type, bool next);

    expr_id negation(expr_id a);
    expr_id conjunction(expr_id a, expr_id b);
    expr_id disjunction(expr_id a, expr_id b);
    expr_id exclusive_or(expr_id a, expr_id b);
    expr_id implication(expr_id a, expr_id b) { return disjunction(negation(a), b); }
    expr_id equivalence(expr_id a, expr_id b) { return negation(exclusive_or(a, b)); }

    expr_id sum(expr_id a, expr_id b);
    expr_id equal(expr_id a, expr_id b);
    expr_id less(expr_id a, expr_id b);
    expr_id less_equal(expr_id a, expr_id b);

    const expr_node& operator[](expr_id id) const { return nodes_[id]; }
    std::size_t size() const { return nodes_.size(); }

    /// True when `id` is a Boolean constant with the given value.
    bool is_constant(expr_id id, bool value) const;

private:
    struct node_hash {
        std::size_t operator()(const expr_node& n) const;
    };
    expr_id intern(const expr_node& n);
    const expr_node* constant_of(expr_id id) const;

    std::vector<expr_node> nodes_;
    std::unordered_map<expr_node, expr_id, node_hash> index_;
};

}  // namespace gr1x
