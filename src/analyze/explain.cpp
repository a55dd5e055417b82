// How a system failure plays out: the environment's shortest forcing play into a deadlock,
// with the safety conjuncts that block the last reply, or the livelock trap of its
// counterstrategy.
//
// Plays are walked with the stepper over full valuations (every variable, also those the
// compiled game leaves out because no transition formula reads them), and each valuation is projected
// onto its game state to read the solver's counter data.

#include "strategy/full_valuations.hpp"

#include <gr1x/compile.hpp>
#include <gr1x/error.hpp>
#include <gr1x/analyze.hpp>
#include <gr1x/stepper.hpp>
#include <gr1x/strategy.hpp>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>

#include <algorithm>
#include <deque>
#include <map>
#include <set>

namespace gr1x {
namespace {

using detail::item;
using detail::packed;
using detail::projection;
using detail::values_of;

// The inputs of `inputs` with the outputs of `state` (a valuation the system never got to
// choose: its outputs are only context).
valuation inputs_over(const state_layout& l, std::span<const std::uint64_t> state, std::span<const std::uint64_t> inputs) {
    valuation v = values_of(l, state);
    for (std::uint32_t var = 0; var < l.variables.size(); ++var)
        if (l.variables[var].owner == player::env) v[var] = l.value(inputs, var);
    return v;
}

// Deadlock: the environment forces the system, from a losing initial choice, into a state
// where one of its moves has no legal reply. Returns false when it cannot (a livelock).
bool explain_deadlock(const spec& s, const game& g, const counter_data& data, init_mode mode, explanation& out) {
    stepper steps(s);
    projection project(g);
    const state_layout& l = steps.layout();
    const std::uint32_t w = steps.words();
    auto unsafe = [&](node_id t) { return data.removed_at[t] == 0; };

    // The start the environment can force with the fewest rounds to the deadlock.
    std::optional<packed> start;
    std::uint32_t best = no_rank;
    for (const stepper::initial_group& group : steps.initial_groups()) {
        const std::size_t n = group.states.size() / w;
        if (mode == init_mode::ae && n == 0) {
            // An allowed input with no allowed initial output: the system is stuck at once, and
            // SYS_INIT is to blame.
            out.final_inputs = values_of(l, group.inputs);
            out.blocking = blocking_conjuncts(s, section::sys_init, out.final_inputs, out.final_inputs);
            return true;
        }
        // Under `all` the environment chooses the state too, so the nearest unsafe one counts;
        // under `ae` the system does, so the group counts by its farthest, and only when no
        // state of it is safe.
        std::optional<std::size_t> pick;
        std::uint32_t pick_level = 0;
        bool all_unsafe = true;
        for (std::size_t i = 0; i < n; ++i) {
            const node_id t = project.state_of(item(group.states, i, w));
            if (!unsafe(t)) {
                all_unsafe = false;
                continue;
            }
            const std::uint32_t level = data.deadlock_level[t];
            if (!pick || (mode == init_mode::all ? level < pick_level : level > pick_level)) pick = i, pick_level = level;
        }
        if (pick && (mode == init_mode::all || all_unsafe) && pick_level < best) {
            best = pick_level;
            start = packed(item(group.states, *pick, w).begin(), item(group.states, *pick, w).end());
        }
    }
    if (!start) return false;

    packed current = *start;
    out.play.push_back(values_of(l, current));
    for (;;) {
        const std::uint32_t level = data.deadlock_level[project.state_of(current)];
        // The environment's first move all of whose replies are a round closer to the deadlock
        // (a move without replies qualifies at once).
        const std::vector<stepper::move> moves = steps.moves(current);
        const auto chosen = std::find_if(moves.begin(), moves.end(), [&](const stepper::move& m) {
            for (std::size_t r = 0; r < m.replies.size() / w; ++r) {
                const node_id t = project.state_of(item(m.replies, r, w));
                if (!unsafe(t) || data.deadlock_level[t] >= level) return false;
            }
            return true;
        });
        if (chosen == moves.end()) throw internal_error("no move keeps forcing the deadlock");
        if (chosen->replies.empty()) {
            out.final_inputs = inputs_over(l, current, chosen->inputs);
            out.blocking = blocking_conjuncts(s, section::sys_trans, values_of(l, current), out.final_inputs);
            return true;
        }
        // The system's reply that stays away from the deadlock longest (the first such), so
        // the play is as long as the environment's guarantee.
        std::size_t reply = 0;
        std::uint32_t reply_level = 0;
        for (std::size_t r = 0; r < chosen->replies.size() / w; ++r) {
            const std::uint32_t l2 = data.deadlock_level[project.state_of(item(chosen->replies, r, w))];
            if (r == 0 || l2 > reply_level) reply = r, reply_level = l2;
        }
        current.assign(item(chosen->replies, reply, w).begin(), item(chosen->replies, reply, w).end());
        out.play.push_back(values_of(l, current));
    }
}

// Livelock: the first non-trivial strongly connected part of the counterstrategy that a
// breadth-first search from its initial nodes meets.
void explain_livelock(const spec& s, const game& g, const solve_result& solved, init_mode mode, explanation& out) {
    const counterstrategy cs = extract_counterstrategy(s, g, solved, mode);
    using graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
    graph nodes(cs.nodes.size());
    std::vector<bool> self_loop(cs.nodes.size(), false);
    for (std::size_t n = 0; n < cs.nodes.size(); ++n)
        for (std::uint32_t t : cs.nodes[n].successors) {
            boost::add_edge(n, t, nodes);
            if (t == n) self_loop[n] = true;
        }
    std::vector<std::uint32_t> component(cs.nodes.size());
    const auto count = boost::strong_components(nodes, boost::make_iterator_property_map(component.begin(), get(boost::vertex_index, nodes)));
    std::vector<std::uint32_t> size(static_cast<std::size_t>(count), 0);
    for (std::uint32_t c : component) ++size[c];
    auto cycles = [&](std::size_t n) { return size[component[n]] > 1 || self_loop[n]; };

    std::deque<std::uint32_t> queue;
    std::vector<bool> seen(cs.nodes.size(), false);
    for (std::uint32_t n = 0; n < cs.nodes.size(); ++n)
        if (cs.nodes[n].initial) queue.push_back(n), seen[n] = true;
    std::optional<std::uint32_t> found;
    while (!queue.empty() && !found) {
        const std::uint32_t n = queue.front();
        queue.pop_front();
        if (cycles(n)) found = n;
        for (std::uint32_t t : cs.nodes[n].successors)
            if (!seen[t]) queue.push_back(t), seen[t] = true;
    }
    if (!found) return;

    std::map<std::uint32_t, std::uint32_t> goal_votes;
    for (std::size_t n = 0; n < cs.nodes.size(); ++n) {
        if (component[n] != component[*found]) continue;
        const counterstrategy::node& node = cs.nodes[n];
        if (std::find(out.trap.begin(), out.trap.end(), node.values) == out.trap.end()) out.trap.push_back(node.values);
        valuation inputs = node.values;
        for (std::size_t v = 0; v < s.variables.size(); ++v)
            if (s.variables[v].owner == player::sys) inputs[v] = s.variables[v].low;
        if (std::find(out.recurring_inputs.begin(), out.recurring_inputs.end(), inputs) == out.recurring_inputs.end())
            out.recurring_inputs.push_back(inputs);
        if (node.blocked_goal != no_goal) ++goal_votes[node.blocked_goal];
    }
    // The nodes of one part block the same goal (the memory changes only on leaving a level);
    // the most common one is taken should they not.
    for (const auto& [goal, votes] : goal_votes)
        if (!out.unreached_goal || votes > goal_votes[*out.unreached_goal]) out.unreached_goal = goal;
}

}  // namespace

std::vector<conjunct_ref> blocking_conjuncts(const spec& s, section sec, const valuation& state, const valuation& inputs) {
    if (sec != section::sys_init && sec != section::sys_trans && sec != section::env_trans)
        throw usage_error("blocking_conjuncts: only SYS_INIT, SYS_TRANS and ENV_TRANS can block a move");
    stepper full(s);
    const packed now = detail::packed_of(full.layout(), state, [](std::uint32_t) { return true; });
    const packed x = detail::packed_of(full.layout(), inputs, [&](std::uint32_t v) { return s.variables[v].owner == player::env; });
    auto blocked = [&](stepper& r) {
        if (sec == section::sys_init) {
            for (const stepper::initial_group& group : r.initial_groups())
                if (group.inputs == x) return group.states.empty();
            return false;
        }
        const std::vector<stepper::move> moves = r.moves(now);
        if (sec == section::env_trans) return moves.empty();
        for (const stepper::move& m : moves)
            if (m.inputs == x) return m.replies.empty();
        return false;
    };
    if (!blocked(full)) throw usage_error("blocking_conjuncts: the move is not blocked");
    // By deletion in index order; the other sections stay whole. Each test builds a stepper of
    // the restricted spec, so the formulas are evaluated by the same code that built the game.
    std::set<std::uint32_t> kept;
    for (std::uint32_t k = 0; k < s[sec].size(); ++k) kept.insert(k);
    for (std::uint32_t k = 0; k < s[sec].size(); ++k) {
        kept.erase(k);
        const spec r = restrict_spec(s, [&](conjunct_ref c) { return c.in != sec || kept.contains(c.index); });
        stepper steps(r);
        if (!blocked(steps)) kept.insert(k);
    }
    std::vector<conjunct_ref> out;
    for (std::uint32_t k : kept) out.push_back({sec, k});
    return out;
}

explanation explain_system_failure(const spec& s, init_mode mode, const compile_options& options) {
    const game g = compile(s, options);
    const solve_result solved = solve(g, {.init = mode,
                                          .threads = options.threads,
                                          .stop_early = false,
                                          .record_counter_data = true,
                                          .max_memory_bytes = options.max_memory_bytes});
    explanation out;
    if (solved.realizable) return out;
    if (!explain_deadlock(s, g, solved.counter, mode, out)) explain_livelock(s, g, solved, mode, out);
    return out;
}

}  // namespace gr1x
