#include "support/cooperative_run.hpp"

#include "support/reference_solver.hpp"

#include <deque>
#include <set>
#include <stdexcept>

namespace gr1x::test {

bool has_cooperative_run(const spec& s, player p, std::optional<std::uint32_t> goal) {
    // Every valuation, mixed radix.
    std::vector<std::vector<std::int64_t>> values(1);
    for (const variable& v : s.variables) {
        std::vector<std::vector<std::int64_t>> longer;
        for (const auto& prefix : values)
            for (std::int64_t x = v.low; x <= v.high; ++x) {
                longer.push_back(prefix);
                longer.back().push_back(x);
            }
        values = std::move(longer);
        if (values.size() > 4096) throw std::invalid_argument("has_cooperative_run: spec too large");
    }
    const section init = p == player::env ? section::env_init : section::sys_init;
    const section trans = p == player::env ? section::env_trans : section::sys_trans;
    const section live = p == player::env ? section::env_liveness : section::sys_liveness;
    auto holds = [&](section sec, std::size_t a, std::size_t b) {
        for (const conjunct& c : s[sec])
            if (reference_solver::evaluate(s.exprs, c.formula, values[a], values[b]) == 0) return false;
        return true;
    };
    const std::size_t goals = goal ? *goal + 1 : 0;
    const std::uint64_t full = (std::uint64_t{1} << goals) - 1;
    auto met = [&](std::size_t a, std::size_t b) {
        std::uint64_t mask = 0;
        for (std::size_t k = 0; k < goals; ++k)
            if (reference_solver::evaluate(s.exprs, s[live][k].formula, values[a], values[b]) != 0) mask |= std::uint64_t{1} << k;
        return mask;
    };
    const std::size_t n = values.size();
    std::vector<std::vector<std::size_t>> next(n);
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = 0; b < n; ++b)
            if (holds(trans, a, b)) next[a].push_back(b);
    // Reachable from the initial valuations.
    std::vector<bool> reachable(n, false);
    std::deque<std::size_t> queue;
    for (std::size_t a = 0; a < n; ++a)
        if (holds(init, a, a)) reachable[a] = true, queue.push_back(a);
    while (!queue.empty()) {
        const std::size_t a = queue.front();
        queue.pop_front();
        for (std::size_t b : next[a])
            if (!reachable[b]) reachable[b] = true, queue.push_back(b);
    }
    // A cycle from v back to v meeting every required goal.
    for (std::size_t v = 0; v < n; ++v) {
        if (!reachable[v]) continue;
        std::set<std::pair<std::size_t, std::uint64_t>> seen;
        std::deque<std::pair<std::size_t, std::uint64_t>> todo;
        for (std::size_t b : next[v]) todo.push_back({b, met(v, b)});
        while (!todo.empty()) {
            const auto [a, mask] = todo.front();
            todo.pop_front();
            if (!seen.insert({a, mask}).second) continue;
            if (a == v && mask == full) return true;
            for (std::size_t b : next[a]) todo.push_back({b, mask | met(a, b)});
        }
    }
    return false;
}

}  // namespace gr1x::test
