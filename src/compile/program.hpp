#pragma once
// Formulas compiled to straight-line programs over "slots": slot v < n is the current value
// of variable v, slot n + v its next value. Programs are evaluated over intervals, which
// gives three-valued logic for Booleans ([0,1] = unknown) and bounds for integer terms, and
// can be specialized to known slots (partial evaluation), leaving a residual program.

#include <gr1x/expr.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace gr1x::detail {

using slot_id = std::uint32_t;

struct interval {
    std::int64_t low = 0;
    std::int64_t high = 0;

    bool known() const { return low == high; }
    friend bool operator==(const interval&, const interval&) = default;
};

inline constexpr interval bool_true{1, 1};
inline constexpr interval bool_false{0, 0};
inline constexpr interval bool_unknown{0, 1};

enum class opcode : std::uint8_t {
    constant,  // value
    load,      // slot `a`
    negation,  // operands are earlier instruction indices
    conjunction,
    disjunction,
    exclusive_or,
    sum,
    equal,
    less,
    less_equal,
};

struct instruction {
    opcode op = opcode::constant;
    std::uint32_t a = 0;
    std::uint32_t b = 0;
    std::int64_t value = 0;

    friend bool operator==(const instruction&, const instruction&) = default;
};

/// Instructions in dependency order; the value of the program is that of the last one.
struct program {
    std::vector<instruction> code;
    std::vector<slot_id> support;  ///< the slots it loads, sorted, distinct

    /// A program that is a single constant.
    bool is_constant() const { return code.size() == 1 && code[0].op == opcode::constant; }
    bool is_constant(bool value) const { return is_constant() && code[0].value == (value ? 1 : 0); }
    friend bool operator==(const program& x, const program& y) { return x.code == y.code; }
};

/// Compiles the sub-DAG below `root`. `num_vars` is n, the number of variables.
program compile_formula(const expr_store& exprs, expr_id root, std::uint32_t num_vars);

/// Evaluates programs over interval valuations (one interval per slot); reuses its registers.
class evaluator {
public:
    interval evaluate(const program& p, std::span<const interval> slots);

private:
    std::vector<interval> registers_;
};

/// The residual of `p` once the slots whose interval is a single value are substituted:
/// constants folded, sub-terms whose interval is decided replaced by constants, unused code
/// dropped. Its support contains only slots that are still unknown.
program specialize(const program& p, std::span<const interval> slots);

/// Splits a formula at its top-level conjunctions.
std::vector<expr_id> split_conjunction(const expr_store& exprs, expr_id root);

}  // namespace gr1x::detail
