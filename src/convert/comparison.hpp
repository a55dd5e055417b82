#pragma once
// Writing an integer comparison for a target that cannot say it directly (slugsin has no
// integers, gr1c compares a variable with a number only): the comparison holds exactly for
// some values of the integer variables it mentions, and the writers spell out those.

#include <gr1x/error.hpp>
#include <gr1x/spec.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace gr1x::detail {

/// An integer variable, current (false) or next (true) value.
using integer_mention = std::pair<std::uint32_t, bool>;
using integer_values = std::map<integer_mention, std::int64_t>;

struct comparison_cases {
    std::vector<integer_values> holds;  ///< every combination of values for which it holds
    std::uint64_t combinations = 1;     ///< all combinations tried
};

/// Tries every combination of values of the integers `comparison` mentions; more than 65536
/// combinations throw usage_error naming `target`.
inline comparison_cases expand_comparison(const spec& s, expr_id comparison, const std::string& target) {
    integer_values value;
    comparison_cases out;
    std::function<void(expr_id)> collect = [&](expr_id e) {
        const expr_node& n = s.exprs[e];
        if (n.op == expr_op::variable && value.try_emplace({n.var, n.next}, s.variables[n.var].low).second)
            out.combinations *= s.variables[n.var].domain_size();
        if (n.op != expr_op::constant && n.op != expr_op::variable) {
            collect(n.lhs);
            if (n.op != expr_op::negation) collect(n.rhs);
        }
    };
    collect(comparison);
    if (out.combinations > 65536)
        throw usage_error("a comparison over " + std::to_string(value.size()) + " integers has " +
                          std::to_string(out.combinations) + " value combinations, too many to write " + target);
    std::function<std::int64_t(expr_id)> eval = [&](expr_id e) -> std::int64_t {
        const expr_node& n = s.exprs[e];
        switch (n.op) {
            case expr_op::constant: return n.value;
            case expr_op::variable: return value.at({n.var, n.next});
            case expr_op::sum: return eval(n.lhs) + eval(n.rhs);
            case expr_op::equal: return eval(n.lhs) == eval(n.rhs);
            case expr_op::less: return eval(n.lhs) < eval(n.rhs);
            case expr_op::less_equal: return eval(n.lhs) <= eval(n.rhs);
            default: throw internal_error("a Boolean term inside a comparison");
        }
    };
    for (std::uint64_t k = 0; k < out.combinations; ++k) {
        std::uint64_t rest = k;
        for (auto& [key, x] : value) {
            const std::uint64_t size = s.variables[key.first].domain_size();
            x = s.variables[key.first].low + static_cast<std::int64_t>(rest % size);
            rest /= size;
        }
        if (eval(comparison)) out.holds.push_back(value);
    }
    return out;
}

}  // namespace gr1x::detail
