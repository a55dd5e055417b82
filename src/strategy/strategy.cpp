#include "core/memory_limit.hpp"
#include "strategy/full_valuations.hpp"

#include <gr1x/error.hpp>
#include <gr1x/stepper.hpp>
#include <gr1x/strategy.hpp>

#include <algorithm>
#include <deque>
#include <map>
#include <string>
#include <tuple>
#include <unordered_map>

namespace gr1x {
namespace {

using detail::item;
using detail::mask_of;
using detail::packed;
using detail::projection;
using detail::values_of;

// The next goal after `current` once a step met it, skipping the goals the same step meets
// too (never past `current` itself).
template <class Meets>
std::uint32_t advance(std::uint32_t current, std::uint32_t count, Meets&& meets) {
    std::uint32_t next = (current + 1) % count;
    while (next != current && meets(next)) next = (next + 1) % count;
    return next;
}

// Nodes keyed by their full valuation and memory, numbered in discovery order, expanded
// breadth first.
template <class Memory>
class node_numbering {
public:
    std::uint32_t id(const packed& state, const Memory& memory, bool& fresh) {
        auto [it, inserted] = ids_.try_emplace({state, memory}, static_cast<std::uint32_t>(order_.size()));
        fresh = inserted;
        if (inserted) order_.push_back({state, memory});
        return it->second;
    }
    std::size_t size() const { return order_.size(); }
    const std::pair<packed, Memory>& operator[](std::size_t k) const { return order_[k]; }

private:
    std::map<std::pair<packed, Memory>, std::uint32_t> ids_;
    std::vector<std::pair<packed, Memory>> order_;
};

// Merges nodes with the same values and equivalent successors (the coarsest such partition,
// by refinement), keeping each block's first node as its representative.
template <class Node>
std::vector<Node> reduce(const std::vector<Node>& nodes) {
    std::vector<std::uint32_t> block(nodes.size());
    {
        std::map<std::vector<std::int64_t>, std::uint32_t> by_values;
        for (std::size_t n = 0; n < nodes.size(); ++n)
            block[n] = by_values.try_emplace(nodes[n].values, static_cast<std::uint32_t>(by_values.size())).first->second;
    }
    for (std::size_t blocks = 0;;) {
        std::map<std::vector<std::uint32_t>, std::uint32_t> by_signature;
        std::vector<std::uint32_t> next(nodes.size());
        for (std::size_t n = 0; n < nodes.size(); ++n) {
            std::vector<std::uint32_t> signature = {block[n]};
            for (std::uint32_t t : nodes[n].successors) signature.push_back(block[t]);
            next[n] = by_signature.try_emplace(signature, static_cast<std::uint32_t>(by_signature.size())).first->second;
        }
        block.swap(next);
        if (by_signature.size() == blocks) break;
        blocks = by_signature.size();
    }
    // Number the blocks in the order of their first node.
    std::vector<std::uint32_t> renumber(nodes.size(), no_goal);
    std::vector<Node> out;
    for (std::size_t n = 0; n < nodes.size(); ++n) {
        if (renumber[block[n]] != no_goal) {
            out[renumber[block[n]]].initial |= nodes[n].initial;
            continue;
        }
        renumber[block[n]] = static_cast<std::uint32_t>(out.size());
        out.push_back(nodes[n]);
    }
    for (Node& n : out)
        for (std::uint32_t& t : n.successors) t = renumber[block[t]];
    return out;
}

// The memory a machine under construction may take: the limit less the game and its solution,
// which live beside it. Each node is charged for its key in the numbering (kept twice: the map
// and the discovery order) and its values, twice for reduce()'s copies, and each successor
// three times (the node's list, reduce()'s signature and its copy); a limit_error says so once
// the charges pass the rest. Writing the machine out is not charged.
class machine_budget {
public:
    machine_budget(const game& g, const solve_result& solved, std::uint64_t max_memory_bytes, const char* kind,
                   std::size_t node_size, std::size_t key_size, std::uint32_t words, std::size_t variables)
        : kind_(kind),
          limit_(detail::memory_limit(max_memory_bytes)),
          node_bytes_(2 * (node_size + 8 * variables + 16) + 2 * (key_size + 8 * std::uint64_t{words} + 16) + 48) {
        std::uint64_t beside = g.memory_bytes() + (solved.winning.size() + solved.safe.size()) / 8;
        for (const goal_ranks& r : solved.ranks) beside += (r.rank.size() + r.assumption.size()) * sizeof(std::uint32_t);
        const counter_data& c = solved.counter;
        beside += (c.removed_at.size() + c.deadlock_level.size() + c.levels.size()) * sizeof(std::uint32_t) +
                  c.blocks.size() * sizeof(counter_data::block);
        left_ = limit_ > beside ? limit_ - beside : 0;
    }

    void add_node() {
        ++nodes_;
        charge(node_bytes_);
    }
    void add_successors(std::size_t count) { charge(3 * count * sizeof(std::uint32_t)); }

private:
    void charge(std::uint64_t bytes) {
        used_ += bytes;
        if (used_ > left_)
            throw limit_error(std::string("memory limit reached: the ") + kind_ + " would need more than " +
                              std::to_string(left_ >> 20) + " MiB beside the game and its solution (limit " +
                              std::to_string(limit_ >> 20) + " MiB); " + std::to_string(nodes_) + " nodes built");
    }

    const char* kind_;
    std::uint64_t limit_;
    std::uint64_t node_bytes_;
    std::uint64_t left_ = 0;
    std::uint64_t used_ = 0;
    std::uint64_t nodes_ = 0;
};

}  // namespace

strategy extract_strategy(const spec& s, const game& g, const solve_result& solved, init_mode mode,
                          std::uint64_t max_memory_bytes) {
    const std::size_t k = g.goals(player::sys).size();
    if (!solved.complete || !solved.realizable || solved.ranks.size() != k)
        throw usage_error("extract_strategy needs a complete, realizable solution with ranks");
    stepper steps(s);
    projection project(g);
    const std::uint32_t w = steps.words();
    const bit_set& winning = solved.winning;

    strategy out;
    out.variables = s.variables;
    out.init = mode;
    node_numbering<std::uint32_t> numbering;
    machine_budget budget(g, solved, max_memory_bytes, "strategy", sizeof(strategy::node),
                          sizeof(std::pair<packed, std::uint32_t>), w, s.variables.size());
    auto node_of = [&](const packed& state, std::uint32_t goal) {
        bool fresh = false;
        const std::uint32_t id = numbering.id(state, goal, fresh);
        if (fresh) {
            budget.add_node();
            out.nodes.push_back({values_of(steps.layout(), state), false, goal, 0, {}});
        }
        return id;
    };
    for (const stepper::initial_group& group : steps.initial_groups()) {
        for (std::size_t i = 0; i < group.states.size() / w; ++i) {
            const packed state(item(group.states, i, w).begin(), item(group.states, i, w).end());
            if (!winning.contains(project.state_of(state))) continue;
            out.nodes[node_of(state, 0)].initial = true;
            if (mode == init_mode::ae) break;  // one winning output per input suffices
        }
    }

    for (std::size_t n = 0; n < numbering.size(); ++n) {
        const packed state = numbering[n].first;
        const std::uint32_t j = numbering[n].second;
        const node_id here = project.state_of(state);
        const goal_ranks& ranks = solved.ranks[j];
        const auto pair_of = [&](node_id t) { return std::pair(ranks.rank[t], ranks.assumption[t]); };
        const auto here_pair = pair_of(here);
        out.nodes[n].rank = here_pair.first;
        std::vector<std::uint32_t> successors;
        for (const stepper::move& move : steps.moves(state)) {
            // The first reply of the best kind: meeting the goal, then a smaller (round,
            // assumption) pair, then the same pair on a step that misses that assumption.
            int best_kind = 3;
            std::size_t best = 0;
            for (std::size_t r = 0; r < move.replies.size() / w && best_kind > 0; ++r) {
                const auto next = item(move.replies, r, w);
                const node_id t = project.state_of(next);
                if (!winning.contains(t)) continue;
                int kind = 3;
                if (steps.satisfies(player::sys, j, state, next))
                    kind = 0;
                else if (pair_of(t) < here_pair)
                    kind = 1;
                else if (pair_of(t) == here_pair && !steps.satisfies(player::env, here_pair.second, state, next))
                    kind = 2;
                if (kind < best_kind) best_kind = kind, best = r;
            }
            if (best_kind == 3) throw internal_error("no reply keeps a winning state winning");
            const auto next = item(move.replies, best, w);
            const std::uint32_t goal =
                best_kind == 0 ? advance(j, static_cast<std::uint32_t>(k),
                                         [&](std::uint32_t g2) { return steps.satisfies(player::sys, g2, state, next); })
                               : j;
            successors.push_back(node_of(packed(next.begin(), next.end()), goal));
        }
        budget.add_successors(successors.size());
        out.nodes[n].successors = std::move(successors);
    }
    out.nodes_before_reduction = out.nodes.size();
    out.nodes = reduce(out.nodes);
    return out;
}

counterstrategy extract_counterstrategy(const spec& s, const game& g, const solve_result& solved, init_mode mode,
                                        std::uint64_t max_memory_bytes) {
    const counter_data& data = solved.counter;
    if (solved.realizable || data.removed_at.size() != g.num_states())
        throw usage_error("extract_counterstrategy needs an unrealizable solution recorded with counter data");
    stepper steps(s);
    projection project(g);
    const std::uint32_t w = steps.words();
    const auto m = static_cast<std::uint32_t>(data.assumptions.size());

    // Memory: (blocked goal, index into data.assumptions, deadlock node).
    using memory = std::tuple<std::uint32_t, std::uint32_t, bool>;
    counterstrategy out;
    out.variables = s.variables;
    out.init = mode;
    node_numbering<memory> numbering;
    // The usual moves are charged with the nodes: one per inputs and memory, at most one per node.
    machine_budget budget(g, solved, max_memory_bytes, "counterstrategy", sizeof(counterstrategy::node),
                          2 * sizeof(std::pair<packed, memory>), w, s.variables.size());
    auto node_of = [&](const packed& state, memory mem) {
        bool fresh = false;
        const std::uint32_t id = numbering.id(state, mem, fresh);
        if (fresh) {
            budget.add_node();
            const auto [goal, a, deadlock] = mem;
            out.nodes.push_back({values_of(steps.layout(), state), false, deadlock, goal,
                                 a == no_goal ? no_goal : data.assumptions[a], {}});
        }
        return id;
    };
    // How the environment continues from a state it entered from a lower level or at the start.
    auto start = [&](node_id t) -> memory {
        if (data.removed_at[t] == 0) return {no_goal, no_goal, false};
        return {data.first(t)->goal, m > 0 ? 0U : no_goal, false};
    };
    auto loses = [&](node_id t) { return data.removed_at[t] != no_rank; };
    const packed input_mask = mask_of(steps.layout(), [&](std::uint32_t v) { return steps.layout().variables[v].owner == player::env; });
    auto inputs_of = [&](const packed& state) {
        packed x(w);
        for (std::uint32_t k = 0; k < w; ++k) x[k] = state[k] & input_mask[k];
        return x;
    };
    std::map<std::pair<packed, memory>, packed> usual_move;

    for (const stepper::initial_group& group : steps.initial_groups()) {
        std::vector<node_id> states;
        for (std::size_t i = 0; i < group.states.size() / w; ++i) states.push_back(project.state_of(item(group.states, i, w)));
        if (mode == init_mode::ae && !std::all_of(states.begin(), states.end(), loses)) continue;
        if (mode == init_mode::ae && states.empty()) {  // no initial output at all: the system is stuck at once
            out.nodes[node_of(group.inputs, {no_goal, no_goal, true})].initial = true;
            break;
        }
        for (std::size_t i = 0; i < states.size(); ++i)
            if (loses(states[i])) {
                const packed state(item(group.states, i, w).begin(), item(group.states, i, w).end());
                out.nodes[node_of(state, start(states[i]))].initial = true;
            }
        if (mode == init_mode::ae) break;  // one input whose every initial state loses
    }
    if (out.nodes.empty()) throw internal_error("no losing initial condition for the counterstrategy");

    for (std::size_t n = 0; n < numbering.size(); ++n) {
        const auto [state, mem] = numbering[n];
        const auto [j, a, deadlock] = mem;
        if (deadlock) continue;
        const node_id here = project.state_of(state);
        const std::uint32_t level_here = data.removed_at[here];
        // A move is fit when every reply keeps the environment winning by the recorded data.
        auto fit = [&](const stepper::move& move) {
            for (std::size_t r = 0; r < move.replies.size() / w; ++r) {
                const auto next = item(move.replies, r, w);
                const node_id t = project.state_of(next);
                if (level_here == 0) {  // forcing a deadlock: every reply one round closer
                    if (data.removed_at[t] != 0 || data.deadlock_level[t] >= data.deadlock_level[here]) return false;
                    continue;
                }
                const bool exits = data.removed_at[t] < level_here;
                if (exits) continue;
                const counter_data::block* stay = data.removed_at[t] == level_here ? data.find(t, j) : nullptr;
                if (!stay || steps.satisfies(player::sys, j, state, next)) return false;  // goal j or its fixpoint
                if (m == 0 || steps.satisfies(player::env, data.assumptions[a], state, next)) continue;
                const std::uint32_t here_level = data.levels[data.find(here, j)->first_level + a];
                if (data.levels[stay->first_level + a] >= here_level) return false;
            }
            return true;
        };
        // The move chosen before for the same inputs and memory, when it fits here too: the
        // environment then ignores the system's outputs where it can, and plays share nodes.
        const std::vector<stepper::move> moves = steps.moves(state);
        packed& usual = usual_move[{inputs_of(state), mem}];
        auto chosen = std::find_if(moves.begin(), moves.end(), [&](const stepper::move& mv) { return mv.inputs == usual && fit(mv); });
        if (chosen == moves.end()) chosen = std::find_if(moves.begin(), moves.end(), fit);
        if (chosen == moves.end()) throw internal_error("no move keeps a losing state losing");
        usual = chosen->inputs;
        std::vector<std::uint32_t> successors;
        if (chosen->replies.empty()) successors.push_back(node_of(chosen->inputs, {no_goal, no_goal, true}));
        for (std::size_t r = 0; r < chosen->replies.size() / w; ++r) {
            const auto next = item(chosen->replies, r, w);
            const packed next_state(next.begin(), next.end());
            const node_id t = project.state_of(next);
            memory after;
            if (data.removed_at[t] == 0) {
                after = {no_goal, no_goal, false};
            } else if (data.removed_at[t] < level_here) {
                after = start(t);
            } else {
                const std::uint32_t a2 =
                    m > 0 && steps.satisfies(player::env, data.assumptions[a], state, next)
                        ? advance(a, m, [&](std::uint32_t b) { return steps.satisfies(player::env, data.assumptions[b], state, next); })
                        : a;
                after = {j, a2, false};
            }
            successors.push_back(node_of(next_state, after));
        }
        budget.add_successors(successors.size());
        out.nodes[n].successors = std::move(successors);
    }
    out.nodes_before_reduction = out.nodes.size();
    out.nodes = reduce(out.nodes);
    return out;
}

}  // namespace gr1x
