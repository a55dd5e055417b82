#include <gr1x/expr.hpp>

#include <algorithm>
#include <functional>

namespace gr1x {

std::size_t expr_store::node_hash::operator()(const expr_node& n) const {
    std::size_t h = std::hash<std::int64_t>{}(n.value);
    for (std::uint64_t part : {std::uint64_t(n.op), std::uint64_t(n.type), std::uint64_t(n.next), std::uint64_t(n.var),
                               std::uint64_t(n.lhs), std::uint64_t(n.rhs)})
        h = (h ^ part) * 0x100000001b3ULL + 0x9e3779b97f4a7c15ULL;
    return h;
}

expr_id expr_store::intern(const expr_node& n) {
    auto [it, inserted] = index_.try_emplace(n, static_cast<expr_id>(nodes_.size()));
    if (inserted) nodes_.push_back(n);
    return it->second;
}

const expr_node* expr_store::constant_of(expr_id id) const {
    return nodes_[id].op == expr_op::constant ? &nodes_[id] : nullptr;
}

bool expr_store::is_constant(expr_id id, bool value) const {
    const expr_node* c = constant_of(id);
    return c != nullptr && c->type == expr_type::boolean && c->value == (value ? 1 : 0);
}

expr_id expr_store::boolean(bool value) {
    return intern({.op = expr_op::constant, .type = expr_type::boolean, .value = value ? 1 : 0});
}

expr_id expr_store::integer(std::int64_t value) {
    return intern({.op = expr_op::constant, .type = expr_type::integer, .value = value});
}

expr_id expr_store::variable(std::uint32_t var, expr_type type, bool next) {
    return intern({.op = expr_op::variable, .type = type, .next = next, .var = var});
}

expr_id expr_store::negation(expr_id a) {
    if (const expr_node* c = constant_of(a)) return boolean(c->value == 0);
    if (nodes_[a].op == expr_op::negation) return nodes_[a].lhs;
    return intern({.op = expr_op::negation, .lhs = a});
}

expr_id expr_store::conjunction(expr_id a, expr_id b) {
    if (is_constant(a, false) || is_constant(b, false)) return boolean(false);
    if (is_constant(a, true) || a == b) return b;
    if (is_constant(b, true)) return a;
    return intern({.op = expr_op::conjunction, .lhs = std::min(a, b), .rhs = std::max(a, b)});
}

expr_id expr_store::disjunction(expr_id a, expr_id b) {
    if (is_constant(a, true) || is_constant(b, true)) return boolean(true);
    if (is_constant(a, false) || a == b) return b;
    if (is_constant(b, false)) return a;
    return intern({.op = expr_op::disjunction, .lhs = std::min(a, b), .rhs = std::max(a, b)});
}

expr_id expr_store::exclusive_or(expr_id a, expr_id b) {
    if (a == b) return boolean(false);
    if (is_constant(a, false)) return b;
    if (is_constant(b, false)) return a;
    if (is_constant(a, true)) return negation(b);
    if (is_constant(b, true)) return negation(a);
    return intern({.op = expr_op::exclusive_or, .lhs = std::min(a, b), .rhs = std::max(a, b)});
}

expr_id expr_store::sum(expr_id a, expr_id b) {
    const expr_node* ca = constant_of(a);
    const expr_node* cb = constant_of(b);
    if (ca && cb) return integer(ca->value + cb->value);
    return intern({.op = expr_op::sum, .type = expr_type::integer, .lhs = std::min(a, b), .rhs = std::max(a, b)});
}

expr_id expr_store::equal(expr_id a, expr_id b) {
    const expr_node* ca = constant_of(a);
    const expr_node* cb = constant_of(b);
    if (ca && cb) return boolean(ca->value == cb->value);
    if (a == b) return boolean(true);
    return intern({.op = expr_op::equal, .lhs = std::min(a, b), .rhs = std::max(a, b)});
}

expr_id expr_store::less(expr_id a, expr_id b) {
    const expr_node* ca = constant_of(a);
    const expr_node* cb = constant_of(b);
    if (ca && cb) return boolean(ca->value < cb->value);
    if (a == b) return boolean(false);
    return intern({.op = expr_op::less, .lhs = a, .rhs = b});
}

expr_id expr_store::less_equal(expr_id a, expr_id b) {
    const expr_node* ca = constant_of(a);
    const expr_node* cb = constant_of(b);
    if (ca && cb) return boolean(ca->value <= cb->value);
    if (a == b) return boolean(true);
    return intern({.op = expr_op::less_equal, .lhs = a, .rhs = b});
}

}  // namespace gr1x
