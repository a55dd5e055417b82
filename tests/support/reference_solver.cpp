// The naive reference solver. Everything here is the definition, spelled out: no caching,
// no reachability, no attractors. See reference_solver.hpp.

#include "support/reference_solver.hpp"

#include <stdexcept>
#include <string>

namespace gr1x::test {

std::int64_t reference_solver::evaluate(const expr_store& exprs, expr_id id, std::span<const std::int64_t> cur,
                                        std::span<const std::int64_t> next) {
    const expr_node& n = exprs[id];
    auto sub = [&](expr_id operand) { return evaluate(exprs, operand, cur, next); };
    auto truth = [](bool b) -> std::int64_t { return b ? 1 : 0; };
    switch (n.op) {
        case expr_op::constant: return n.value;
        case expr_op::variable: return n.next ? next[n.var] : cur[n.var];
        case expr_op::negation: return truth(sub(n.lhs) == 0);
        case expr_op::conjunction: return truth(sub(n.lhs) != 0 && sub(n.rhs) != 0);
        case expr_op::disjunction: return truth(sub(n.lhs) != 0 || sub(n.rhs) != 0);
        case expr_op::exclusive_or: return truth((sub(n.lhs) != 0) != (sub(n.rhs) != 0));
        case expr_op::sum: return sub(n.lhs) + sub(n.rhs);
        case expr_op::equal: return truth(sub(n.lhs) == sub(n.rhs));
        case expr_op::less: return truth(sub(n.lhs) < sub(n.rhs));
        case expr_op::less_equal: return truth(sub(n.lhs) <= sub(n.rhs));
    }
    throw std::logic_error("reference_solver: unknown expression operator");
}

reference_solver::reference_solver(const spec& s) {
    const std::size_t n = s.variables.size();
    std::size_t total = 1;
    for (std::uint32_t v = 0; v < n; ++v) {
        const variable& var = s.variables[v];
        if (var.high < var.low) throw std::invalid_argument("reference_solver: empty domain of " + var.name);
        const std::size_t size = static_cast<std::size_t>(var.high - var.low) + 1;
        if (size > max_valuations || total * size > max_valuations)
            throw std::invalid_argument("reference_solver: more than " + std::to_string(max_valuations) +
                                        " valuations; the reference is only for small specs");
        lows_.push_back(var.low);
        sizes_.push_back(size);
        strides_.push_back(total);
        total *= size;
        (var.owner == player::env ? inputs_ : outputs_).push_back(v);
    }
    for (std::uint32_t v : inputs_) num_input_valuations_ *= sizes_[v];
    for (std::uint32_t v : outputs_) num_output_valuations_ *= sizes_[v];

    // Every valuation, by mixed-radix decoding of its index.
    values_.resize(total);
    for (std::size_t index = 0; index < total; ++index) {
        std::vector<std::int64_t>& vals = values_[index];
        vals.resize(n);
        for (std::size_t v = 0; v < n; ++v)
            vals[v] = lows_[v] + static_cast<std::int64_t>((index / strides_[v]) % sizes_[v]);
    }

    const auto& env_live = s[section::env_liveness];
    const auto& sys_live = s[section::sys_liveness];
    if (env_live.size() > max_goals || sys_live.size() > max_goals)
        throw std::invalid_argument("reference_solver: too many liveness lines");
    env_goal_count_ = env_live.empty() ? 1 : env_live.size();
    sys_goal_count_ = sys_live.empty() ? 1 : sys_live.size();
    // Goal bits of a step; an empty section is the single goal `true`.
    auto goal_bits = [&](const std::vector<conjunct>& lines, std::span<const std::int64_t> cur,
                         std::span<const std::int64_t> next) {
        if (lines.empty()) return std::uint64_t{1};
        std::uint64_t bits = 0;
        for (std::size_t k = 0; k < lines.size(); ++k)
            if (evaluate(s.exprs, lines[k].formula, cur, next) != 0) bits |= std::uint64_t{1} << k;
        return bits;
    };

    // Initial conditions read only current values; the next valuation passed is irrelevant.
    env_init_.resize(total);
    sys_init_.resize(total);
    for (std::size_t st = 0; st < total; ++st) {
        env_init_[st] = all_conjuncts_hold(s, section::env_init, values_[st], values_[st]);
        sys_init_[st] = all_conjuncts_hold(s, section::sys_init, values_[st], values_[st]);
    }

    // Moves: for every state, every x' (ENV_TRANS reads no y', so any y' will do; we pass
    // the first output valuation), and for every legal x' every y'.
    moves_.resize(total);
    for (std::size_t st = 0; st < total; ++st) {
        const std::vector<std::int64_t>& cur = values_[st];
        for (std::size_t xi = 0; xi < num_input_valuations_; ++xi) {
            if (!all_conjuncts_hold(s, section::env_trans, cur, values_[combine(xi, 0)])) continue;
            env_move m;
            m.next_inputs = xi;
            for (std::size_t yi = 0; yi < num_output_valuations_; ++yi) {
                const std::size_t target = combine(xi, yi);
                const std::vector<std::int64_t>& next = values_[target];
                if (!all_conjuncts_hold(s, section::sys_trans, cur, next)) continue;
                m.replies.push_back({target, goal_bits(env_live, cur, next), goal_bits(sys_live, cur, next)});
            }
            moves_[st].push_back(std::move(m));
        }
    }
    solve();
}

bool reference_solver::all_conjuncts_hold(const spec& s, section sec, std::span<const std::int64_t> cur,
                                          std::span<const std::int64_t> next) const {
    for (const conjunct& c : s[sec])
        if (evaluate(s.exprs, c.formula, cur, next) == 0) return false;
    return true;
}

std::size_t reference_solver::combine(std::size_t input_index, std::size_t output_index) const {
    std::vector<std::int64_t> vals(lows_.size());
    for (std::uint32_t v : inputs_) {
        vals[v] = lows_[v] + static_cast<std::int64_t>(input_index % sizes_[v]);
        input_index /= sizes_[v];
    }
    for (std::uint32_t v : outputs_) {
        vals[v] = lows_[v] + static_cast<std::int64_t>(output_index % sizes_[v]);
        output_index /= sizes_[v];
    }
    return index_of(vals);
}

std::size_t reference_solver::index_of(std::span<const std::int64_t> vals) const {
    if (vals.size() != lows_.size()) throw std::out_of_range("reference_solver: wrong number of values");
    std::size_t index = 0;
    for (std::size_t v = 0; v < vals.size(); ++v) {
        if (vals[v] < lows_[v] || vals[v] - lows_[v] >= static_cast<std::int64_t>(sizes_[v]))
            throw std::out_of_range("reference_solver: value outside the domain of variable " + std::to_string(v));
        index += static_cast<std::size_t>(vals[v] - lows_[v]) * strides_[v];
    }
    return index;
}

void reference_solver::solve() {
    const std::size_t total = values_.size();
    using set = std::vector<bool>;

    // Cpre(T)(s): for every legal x' there is a legal y' with (s, x', y') in T.
    auto cpre = [&](auto&& in_target) {
        set result(total, false);
        for (std::size_t st = 0; st < total; ++st) {
            bool every_move_answered = true;
            for (const env_move& m : moves_[st]) {
                bool answered = false;
                for (const step& r : m.replies)
                    if (in_target(r)) answered = true;
                if (!answered) every_move_answered = false;
            }
            result[st] = every_move_answered;
        }
        return result;
    };
    auto env_goal = [](const step& r, std::size_t i) { return ((r.env_goals >> i) & 1U) != 0; };
    auto sys_goal = [](const step& r, std::size_t j) { return ((r.sys_goals >> j) & 1U) != 0; };

    set z(total, true);
    while (true) {
        set next_z(total, true);
        for (std::size_t j = 0; j < sys_goal_count_; ++j) {
            set y(total, false);
            while (true) {
                set next_y(total, false);
                for (std::size_t i = 0; i < env_goal_count_; ++i) {
                    set x(total, true);
                    while (true) {
                        set next_x = cpre([&](const step& r) {
                            return (sys_goal(r, j) && z[r.target]) || y[r.target] || (!env_goal(r, i) && x[r.target]);
                        });
                        if (next_x == x) break;
                        x = next_x;
                    }
                    for (std::size_t st = 0; st < total; ++st)
                        if (x[st]) next_y[st] = true;
                }
                if (next_y == y) break;
                y = next_y;
            }
            for (std::size_t st = 0; st < total; ++st)
                if (!y[st]) next_z[st] = false;
        }
        if (next_z == z) break;
        z = next_z;
    }
    winning_ = z;
}

bool reference_solver::realizable_ae() const {
    for (std::size_t xi = 0; xi < num_input_valuations_; ++xi) {
        if (!env_init_[combine(xi, 0)]) continue;
        bool some_output_wins = false;
        for (std::size_t yi = 0; yi < num_output_valuations_; ++yi) {
            const std::size_t st = combine(xi, yi);
            if (sys_init_[st] && winning_[st]) some_output_wins = true;
        }
        if (!some_output_wins) return false;
    }
    return true;
}

bool reference_solver::realizable_all() const {
    for (std::size_t st = 0; st < values_.size(); ++st)
        if (initial(st) && !winning_[st]) return false;
    return true;
}

std::vector<bool> reference_solver::reachable() const {
    std::vector<bool> seen(values_.size(), false);
    std::vector<std::size_t> work;
    for (std::size_t st = 0; st < values_.size(); ++st)
        if (initial(st)) {
            seen[st] = true;
            work.push_back(st);
        }
    while (!work.empty()) {
        const std::size_t st = work.back();
        work.pop_back();
        for (const env_move& m : moves_[st])
            for (const step& r : m.replies)
                if (!seen[r.target]) {
                    seen[r.target] = true;
                    work.push_back(r.target);
                }
    }
    return seen;
}

bool reference_solver::has_env_deadlock() const {
    for (const auto& m : moves_)
        if (m.empty()) return true;
    return false;
}

bool reference_solver::has_sys_deadlock() const {
    for (const auto& ms : moves_)
        for (const env_move& m : ms)
            if (m.replies.empty()) return true;
    return false;
}

}  // namespace gr1x::test
