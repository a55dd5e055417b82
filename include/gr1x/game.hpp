#pragma once
/// \file
/// The explicit GR(1) game graph. It knows nothing about specification syntax: it is a
/// bipartite graph, the liveness goals as edge sets, the initial states, and enough layout
/// information to decode a state back into variable values.
///
/// Nodes are numbered densely: state nodes (a valuation of all variables; the environment
/// moves) are `0 .. num_states()-1`, choice nodes `(s, x')` (the system moves) follow as
/// `num_states() .. num_nodes()-1`. Edges go from a state to each of its choices (one per
/// legal environment move) and from a choice to each target state (one per legal system
/// reply). A step of the play is one reply edge, so the liveness goals, which are
/// predicates over steps, are sets of reply edges.
///
/// A choice node is the environment's move as the system sees it: its replies and the goals
/// they meet. States whose moves lead to the same replies share one choice node (a robot's
/// moves, for one, rarely depend on where the robot is): the state -> choice edges are an
/// offset table per state and, backward, the states of each choice, and a choice node may have
/// many. The reply edges are stored in Boost's bidirectional compressed_sparse_row_graph with
/// 32-bit indices, over all nodes, its edge index being the reply id; it is filled in place
/// from the builder's arrays, and successor and predecessor lists are exposed as spans over its
/// arrays. Keeping the choice edges out of it keeps Boost's arrays to the edges the sweeps read.

#include <gr1x/spec.hpp>
#include <gr1x/state_set.hpp>

#include <boost/graph/compressed_sparse_row_graph.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace gr1x {

using node_id = std::uint32_t;
/// Index of a reply edge (choice -> state), counted from 0.
using reply_id = std::uint32_t;

/// compile and solve handle games with fewer edges than this on the calling thread alone,
/// without starting TBB: its start costs a process about 3 ms, and in such a game a second thread
/// saves less than that, or nothing (bench/README.md, 2026-12-24).
inline constexpr std::uint64_t small_game_edges = std::uint64_t{1} << 18;

/// How variable values are packed into the words of a state.
struct state_layout {
    struct field {
        std::uint32_t word = 0;
        std::uint32_t shift = 0;
        std::uint32_t width = 0;  ///< bits; 0 for a variable whose domain has one value
        std::int64_t low = 0;     ///< the stored number is value - low
    };
    std::vector<variable> variables;  ///< names, owners and domains, declaration order
    std::vector<field> fields;        ///< parallel to `variables`
    /// Parallel to `variables`: false for a variable whose current value no transition formula
    /// reads (and no liveness line over the whole step). Such a variable cannot influence the
    /// rest of the play, so game states leave it out (its packed bits are 0); the moves that set
    /// it are still enumerated, and the goals that read it are read on the reply edges.
    std::vector<bool> stored;
    std::uint32_t words = 1;  ///< 64-bit words per state

    /// Lays the variables out in declaration order, never splitting one across words; all stored.
    explicit state_layout(std::vector<variable> vars = {});

    std::int64_t value(std::span<const std::uint64_t> packed, std::uint32_t var) const {
        const field& f = fields[var];
        const std::uint64_t mask = f.width == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << f.width) - 1;
        return f.low + static_cast<std::int64_t>((packed[f.word] >> f.shift) & mask);
    }
    void store(std::span<std::uint64_t> packed, std::uint32_t var, std::int64_t value) const {
        const field& f = fields[var];
        packed[f.word] |= static_cast<std::uint64_t>(value - f.low) << f.shift;
    }
};

/// The initial states, grouped for the `ae` semantics: group k holds the states (x, y) for
/// the k-th input valuation x allowed by ENV_INIT, one per y allowed by SYS_INIT. An empty
/// group is an allowed initial input for which the system has no allowed initial output.
struct initial_states {
    std::vector<node_id> states;
    std::vector<std::uint32_t> group_begin = {0};  ///< size = groups + 1

    std::size_t groups() const { return group_begin.size() - 1; }
    std::span<const node_id> group(std::size_t k) const {
        return std::span<const node_id>(states).subspan(group_begin[k], group_begin[k + 1] - group_begin[k]);
    }
};

/// Everything a game is made of, in the plain arrays a builder produces.
struct game_parts {
    state_layout layout;
    std::vector<std::uint64_t> packed_states;  ///< layout.words words per state
    std::vector<std::uint32_t> choice_begin;   ///< per state, size states+1: where its choices start in state_choices
    /// The choices (numbered from 0) of each state, in order, without repeats within a state;
    /// empty: each state has choices of its own, consecutive (state_choices[k] = k).
    std::vector<std::uint32_t> state_choices;
    std::vector<std::uint32_t> reply_begin;    ///< per choice, size choices+1: its reply edges
    std::vector<node_id> reply_target;         ///< per reply edge: the target state
    gr1x::initial_states initial;
    std::vector<bit_set> env_goals;  ///< per ENV_LIVENESS goal: the reply edges that satisfy it
    std::vector<bit_set> sys_goals;  ///< per SYS_LIVENESS goal
};

class game {
public:
    /// The reply edges (choice -> state) over all nodes; edge index = reply id. The state ->
    /// choice edges are not in it (see choices() and owners()).
    using graph_type = boost::compressed_sparse_row_graph<boost::bidirectionalS, void, void, boost::no_property,
                                                          std::uint32_t, std::uint32_t>;

    game() = default;
    /// Takes the parts over and builds the graph storage; throws usage_error when they are
    /// inconsistent (sizes, out-of-range targets).
    explicit game(game_parts&& parts);

    std::uint32_t num_states() const { return num_states_; }
    std::uint32_t num_choices() const { return num_choices_; }
    std::uint32_t num_nodes() const { return num_states_ + num_choices_; }
    /// Reply edges (choice -> state).
    std::uint32_t num_replies() const { return num_replies_; }
    /// State -> choice edges and reply edges.
    std::uint64_t num_edges() const { return std::uint64_t{num_choice_edges()} + num_replies_; }

    bool is_choice(node_id n) const { return n >= num_states_; }

    /// The choice nodes of state s (its legal environment moves, those with the same replies
    /// once); empty: the environment is deadlocked.
    std::span<const node_id> choices(node_id s) const {
        return std::span<const node_id>(choice_nodes_).subspan(choice_begin_[s], choice_begin_[s + 1] - choice_begin_[s]);
    }
    /// State -> choice edges.
    std::uint32_t num_choice_edges() const { return static_cast<std::uint32_t>(choice_nodes_.size()); }
    /// The targets of choice c (its legal system replies); empty: the system is deadlocked.
    std::span<const node_id> replies(node_id c) const {
        return std::span<const node_id>(out_targets() + out_offsets()[c], out_offsets()[c + 1] - out_offsets()[c]);
    }
    /// Reply edge id of the i-th reply of choice c.
    reply_id reply_edge(node_id c, std::uint32_t i) const { return out_offsets()[c] + i; }
    /// The states that have choice c, ascending.
    std::span<const node_id> owners(node_id c) const {
        const std::uint32_t k = c - num_states_;
        return std::span<const node_id>(owner_nodes_).subspan(owner_begin_[k], owner_begin_[k + 1] - owner_begin_[k]);
    }
    /// The forward arrays, for loops that keep their addresses: choice c's replies are the reply edges
    /// out_offsets()[c] .. out_offsets()[c + 1] - 1, going to out_targets()[e].
    const std::uint32_t* out_offsets() const { return graph_.m_forward.m_rowstart.data(); }
    const node_id* out_targets() const { return graph_.m_forward.m_column.data(); }

    /// The choices with a reply into state t, and (aligned) the reply edge ids of those replies.
    std::span<const node_id> predecessors(node_id t) const;
    std::span<const reply_id> predecessor_edges(node_id t) const;
    /// The reply edge ids in backward order: predecessor_edges(t) for t = 0, 1, … concatenated.
    std::span<const reply_id> replies_by_target() const;
    /// Where predecessor_edges(t) starts in replies_by_target().
    std::uint32_t predecessor_offset(node_id t) const { return graph_.m_backward.m_rowstart[t]; }

    const std::vector<bit_set>& goals(player p) const { return p == player::env ? env_goals_ : sys_goals_; }
    const gr1x::initial_states& initial() const { return initial_; }

    const state_layout& layout() const { return layout_; }
    std::span<const std::uint64_t> packed(node_id s) const {
        return std::span<const std::uint64_t>(packed_states_).subspan(std::size_t{s} * layout_.words, layout_.words);
    }
    std::int64_t value(node_id s, std::uint32_t var) const { return layout_.value(packed(s), var); }

    /// The reply edges as a Boost.Graph, for generic BGL algorithms (see graph_type).
    const graph_type& graph() const { return graph_; }

    /// Bytes held by the graph, goals and states (for memory reports).
    std::size_t memory_bytes() const;

private:
    void build_choice_edges(game_parts& p);
    void build_graph(game_parts& p);

    state_layout layout_;
    std::vector<std::uint64_t> packed_states_;
    std::uint32_t num_states_ = 0;
    std::uint32_t num_choices_ = 0;
    std::uint32_t num_replies_ = 0;
    std::vector<std::uint32_t> choice_begin_;  ///< per state, size states+1: where its choices start in choice_nodes_
    std::vector<node_id> choice_nodes_;        ///< per state -> choice edge: the choice's node id
    std::vector<std::uint32_t> owner_begin_;   ///< per choice, size choices+1: where its states start in owner_nodes_
    std::vector<node_id> owner_nodes_;         ///< per state -> choice edge, by choice: the state
    graph_type graph_;
    gr1x::initial_states initial_;
    std::vector<bit_set> env_goals_;
    std::vector<bit_set> sys_goals_;
};

}  // namespace gr1x
