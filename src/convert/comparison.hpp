#pragma once
// Writing an integer comparison for gr1c, which compares a variable with a number only: the
// comparison holds exactly for some values of the integer variables it mentions, and the spc
// writer spells out those. (slugsin gets a circuit over the integers' bits instead.)

#include <gr1x/error.hpp>
#include <gr1x/spec.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gr1x::detail {

/// An integer variable, current (false) or next (true) value.
using integer_mention = std::pair<std::uint32_t, bool>;
using integer_values = std::map<integer_mention, std::int64_t>;

/// The values of the other integers, and the run of values of the innermost one, for which a
/// comparison holds.
struct comparison_case {
    integer_values values;
    std::int64_t low = 0, high = 0;
};

struct comparison_cases {
    std::optional<integer_mention> inner;  ///< the integer with the largest domain; none without integers
    std::vector<comparison_case> holds;    ///< every case in which it holds
    std::uint64_t combinations = 1;        ///< of values of all its integers
    std::uint64_t satisfying = 0;          ///< of those, how many it holds for
};

/// Tries every combination of values of the integers `comparison` mentions, the one with the
/// largest domain (the last of those) innermost, so that a case gives a run of its values (a
/// linear comparison holds on one run). More than 65536 cases of the others, or 2^24
/// combinations in all, throw usage_error naming `target`.
inline comparison_cases expand_comparison(const spec& s, expr_id comparison, const std::string& target) {
    integer_values value;
    comparison_cases out;
    std::function<void(expr_id)> collect = [&](expr_id e) {
        const expr_node& n = s.exprs[e];
        if (n.op == expr_op::variable) value.try_emplace({n.var, n.next}, s.variables[n.var].low);
        if (n.op != expr_op::constant && n.op != expr_op::variable) {
            collect(n.lhs);
            if (n.op != expr_op::negation) collect(n.rhs);
        }
    };
    collect(comparison);
    const auto domain = [&](const integer_mention& m) { return s.variables[m.first].domain_size(); };
    constexpr std::uint64_t most = std::uint64_t{1} << 24;
    std::uint64_t inner_size = 1;
    for (const auto& [key, x] : value) {
        // Saturated, so that domains of up to 10^12 values cannot wrap the product around.
        out.combinations = domain(key) > most / out.combinations ? most + 1 : out.combinations * domain(key);
        if (domain(key) >= inner_size) out.inner = key, inner_size = domain(key);
    }
    if (out.combinations > most || out.combinations / inner_size > 65536)
        throw usage_error("a comparison over " + std::to_string(value.size()) + " integers has " +
                          (out.combinations > most ? "more than 16777216" : std::to_string(out.combinations)) +
                          " value combinations, too many to write " + target);
    const std::uint64_t outer = out.combinations / inner_size;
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
    for (std::uint64_t k = 0; k < outer; ++k) {
        std::uint64_t rest = k;
        for (auto& [key, x] : value) {
            if (key == out.inner) continue;
            x = s.variables[key.first].low + static_cast<std::int64_t>(rest % domain(key));
            rest /= domain(key);
        }
        comparison_case run;
        bool open = false;
        for (std::uint64_t i = 0; i < inner_size; ++i) {
            std::int64_t inner_value = 0;
            if (out.inner) inner_value = value.at(*out.inner) = s.variables[out.inner->first].low + static_cast<std::int64_t>(i);
            const bool holds = eval(comparison) != 0;
            out.satisfying += holds;
            if (holds && !open) run = {value, inner_value, inner_value}, open = true;
            if (holds) run.high = inner_value;
            if ((!holds || i + 1 == inner_size) && open) out.holds.push_back(run), open = false;
        }
    }
    return out;
}

}  // namespace gr1x::detail
