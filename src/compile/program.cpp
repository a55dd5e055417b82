#include "compile/program.hpp"

#include <gr1x/error.hpp>

#include <algorithm>
#include <unordered_map>

namespace gr1x::detail {
namespace {

opcode opcode_of(expr_op op) {
    switch (op) {
        case expr_op::constant: return opcode::constant;
        case expr_op::variable: return opcode::load;
        case expr_op::negation: return opcode::negation;
        case expr_op::conjunction: return opcode::conjunction;
        case expr_op::disjunction: return opcode::disjunction;
        case expr_op::exclusive_or: return opcode::exclusive_or;
        case expr_op::sum: return opcode::sum;
        case expr_op::equal: return opcode::equal;
        case expr_op::less: return opcode::less;
        case expr_op::less_equal: return opcode::less_equal;
    }
    throw internal_error("unknown expression operator");
}

bool is_binary(opcode op) { return op >= opcode::conjunction; }

interval truth(bool b) { return b ? bool_true : bool_false; }

interval apply(opcode op, interval x, interval y) {
    switch (op) {
        case opcode::negation: return {1 - x.high, 1 - x.low};
        case opcode::conjunction: return {std::min(x.low, y.low), std::min(x.high, y.high)};
        case opcode::disjunction: return {std::max(x.low, y.low), std::max(x.high, y.high)};
        case opcode::exclusive_or: return x.known() && y.known() ? truth(x.low != y.low) : bool_unknown;
        case opcode::sum: return {x.low + y.low, x.high + y.high};
        case opcode::equal:
            if (x.known() && y.known() && x.low == y.low) return bool_true;
            return x.high < y.low || y.high < x.low ? bool_false : bool_unknown;
        case opcode::less:
            if (x.high < y.low) return bool_true;
            return x.low >= y.high ? bool_false : bool_unknown;
        case opcode::less_equal:
            if (x.high <= y.low) return bool_true;
            return x.low > y.high ? bool_false : bool_unknown;
        case opcode::constant:
        case opcode::load: break;
    }
    throw internal_error("apply() called on a leaf instruction");
}

void fill_support(program& p) {
    p.support.clear();
    for (const instruction& in : p.code)
        if (in.op == opcode::load) p.support.push_back(in.a);
    std::sort(p.support.begin(), p.support.end());
    p.support.erase(std::unique(p.support.begin(), p.support.end()), p.support.end());
}

}  // namespace

program compile_formula(const expr_store& exprs, expr_id root, std::uint32_t num_vars) {
    program p;
    std::unordered_map<expr_id, std::uint32_t> index;
    // Iterative post-order: deep slugsin formulas must not exhaust the stack.
    std::vector<std::pair<expr_id, bool>> stack = {{root, false}};
    while (!stack.empty()) {
        auto [id, operands_done] = stack.back();
        stack.pop_back();
        if (index.count(id)) continue;
        const expr_node& n = exprs[id];
        const opcode op = opcode_of(n.op);
        if (!operands_done && op != opcode::constant && op != opcode::load) {
            stack.push_back({id, true});
            stack.push_back({n.lhs, false});
            if (is_binary(op)) stack.push_back({n.rhs, false});
            continue;
        }
        instruction in{.op = op, .value = n.value};
        if (op == opcode::load) in.a = n.var + (n.next ? num_vars : 0);
        if (op != opcode::constant && op != opcode::load) in.a = index.at(n.lhs);
        if (is_binary(op)) in.b = index.at(n.rhs);
        index.emplace(id, static_cast<std::uint32_t>(p.code.size()));
        p.code.push_back(in);
    }
    fill_support(p);
    return p;
}

interval evaluator::evaluate(const program& p, std::span<const interval> slots) {
    if (registers_.size() < p.code.size()) registers_.resize(p.code.size());
    for (std::size_t i = 0; i < p.code.size(); ++i) {
        const instruction& in = p.code[i];
        switch (in.op) {
            case opcode::constant: registers_[i] = {in.value, in.value}; break;
            case opcode::load: registers_[i] = slots[in.a]; break;
            default: registers_[i] = apply(in.op, registers_[in.a], registers_[in.b]); break;
        }
    }
    return registers_[p.code.size() - 1];
}

program specialize(const program& p, std::span<const interval> slots) {
    const std::size_t n = p.code.size();
    constexpr std::uint32_t none = ~std::uint32_t{0};
    // Scratch reused across calls on this thread: the compiler calls this once per state and
    // conjunct, and the allocations would cost as much as the work.
    thread_local std::vector<interval> value;
    thread_local std::vector<std::uint32_t> residual_of;  // index in `out`, none while constant
    thread_local std::vector<instruction> out;
    thread_local std::vector<std::uint8_t> live;
    thread_local std::vector<std::uint32_t> renumber;
    value.resize(n);
    residual_of.assign(n, none);
    out.clear();
    auto emit = [&](instruction in) {
        out.push_back(in);
        return static_cast<std::uint32_t>(out.size() - 1);
    };
    // The residual index of instruction i, materializing a decided value as a constant.
    auto operand = [&](std::uint32_t i) { return residual_of[i] != none ? residual_of[i] : emit({.value = value[i].low}); };

    for (std::uint32_t i = 0; i < n; ++i) {
        const instruction& in = p.code[i];
        if (in.op == opcode::constant) {
            value[i] = {in.value, in.value};
            continue;
        }
        if (in.op == opcode::load) {
            value[i] = slots[in.a];
            if (!value[i].known()) residual_of[i] = emit(in);
            continue;
        }
        const interval x = value[in.a];
        const interval y = value[in.b];
        value[i] = apply(in.op, x, y);
        if (value[i].known()) continue;
        // A decided Boolean operand either decides the result (handled above) or drops out.
        const bool x_decided = x.known() && in.op != opcode::negation;
        const bool y_decided = y.known() && in.op != opcode::negation;
        if ((in.op == opcode::conjunction || in.op == opcode::disjunction) && (x_decided || y_decided)) {
            residual_of[i] = residual_of[x_decided ? in.b : in.a];
        } else if (in.op == opcode::exclusive_or && (x_decided || y_decided)) {
            const std::uint32_t other = residual_of[x_decided ? in.b : in.a];
            const bool flips = (x_decided ? x.low : y.low) == 1;
            residual_of[i] = flips ? emit({.op = opcode::negation, .a = other}) : other;
        } else if (in.op == opcode::negation && out[residual_of[in.a]].op == opcode::negation) {
            residual_of[i] = out[residual_of[in.a]].a;
        } else {
            instruction r{.op = in.op, .a = operand(in.a)};
            if (in.op != opcode::negation) r.b = operand(in.b);
            residual_of[i] = emit(r);
        }
    }
    if (value[n - 1].known()) return program{{{.value = value[n - 1].low}}, {}};

    // Keep only what the root needs, in the same order.
    const std::uint32_t root = residual_of[n - 1];
    live.assign(out.size(), 0);
    live[root] = 1;
    std::size_t live_count = 0;
    for (std::uint32_t i = root + 1; i-- > 0;) {
        if (!live[i]) continue;
        ++live_count;
        const instruction& in = out[i];
        if (in.op == opcode::constant || in.op == opcode::load) continue;
        live[in.a] = 1;
        if (in.op != opcode::negation) live[in.b] = 1;
    }
    program compact;
    compact.code.reserve(live_count);
    renumber.assign(out.size(), none);
    for (std::uint32_t i = 0; i <= root; ++i) {
        if (!live[i]) continue;
        instruction in = out[i];
        if (in.op != opcode::constant && in.op != opcode::load) {
            in.a = renumber[in.a];
            if (in.op != opcode::negation) in.b = renumber[in.b];
        }
        renumber[i] = static_cast<std::uint32_t>(compact.code.size());
        compact.code.push_back(in);
    }
    fill_support(compact);
    return compact;
}

std::vector<expr_id> split_conjunction(const expr_store& exprs, expr_id root) {
    std::vector<expr_id> parts;
    std::vector<expr_id> stack = {root};
    while (!stack.empty()) {
        const expr_id id = stack.back();
        stack.pop_back();
        if (exprs[id].op == expr_op::conjunction) {
            stack.push_back(exprs[id].rhs);
            stack.push_back(exprs[id].lhs);
        } else if (std::find(parts.begin(), parts.end(), id) == parts.end()) {
            parts.push_back(id);
        }
    }
    return parts;
}

}  // namespace gr1x::detail
