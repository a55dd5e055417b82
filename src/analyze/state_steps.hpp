#pragma once
// The states of a game as a Boost graph, for BGL algorithms on plays: an edge s -> t for each
// reply edge of s's choices (a step of a play, the environment's move and the system's reply in
// one). Nothing is copied: a state's steps are read off its choices' reply ranges. (A copy into
// an adjacency_list took 8 bytes per reply edge and more, as much as the game itself.)

#include <gr1x/game.hpp>

#include <boost/graph/graph_traits.hpp>
#include <boost/iterator/counting_iterator.hpp>
#include <boost/iterator/iterator_facade.hpp>

#include <span>

#include <cstdint>
#include <limits>
#include <utility>

namespace gr1x::detail {

struct state_steps {
    const game* g = nullptr;
};

struct step_edge {
    node_id source = 0;
    reply_id reply = 0;
    friend bool operator==(const step_edge&, const step_edge&) = default;
};

// The steps of one state: the reply edges of each of its choices in turn.
class step_iterator : public boost::iterator_facade<step_iterator, step_edge, boost::forward_traversal_tag, step_edge> {
public:
    step_iterator() = default;
    /// At the first step of s, or with `at_end` past its last.
    step_iterator(const game& g, node_id s, bool at_end)
        : g_(&g), source_(s), choices_(g.choices(s)), at_(at_end ? static_cast<std::uint32_t>(choices_.size()) : 0) {
        if (at_ < choices_.size()) reply_ = g.out_offsets()[choices_[at_]];
        skip_finished_choices();
    }

private:
    friend class boost::iterator_core_access;

    void skip_finished_choices() {
        while (at_ < choices_.size() && reply_ == g_->out_offsets()[choices_[at_] + 1])
            if (++at_ < choices_.size()) reply_ = g_->out_offsets()[choices_[at_]];
    }
    void increment() {
        ++reply_;
        skip_finished_choices();
    }
    bool equal(const step_iterator& other) const {
        return at_ == other.at_ && (at_ == choices_.size() || reply_ == other.reply_);
    }
    step_edge dereference() const { return {source_, reply_}; }

    const game* g_ = nullptr;
    node_id source_ = 0;
    std::span<const node_id> choices_;
    std::uint32_t at_ = 0;  // in choices_
    reply_id reply_ = 0;
};

struct state_steps_traversal : boost::incidence_graph_tag, boost::vertex_list_graph_tag {};

}  // namespace gr1x::detail

template <>
struct boost::graph_traits<gr1x::detail::state_steps> {
    using vertex_descriptor = gr1x::node_id;
    using edge_descriptor = gr1x::detail::step_edge;
    using directed_category = boost::directed_tag;
    using edge_parallel_category = boost::allow_parallel_edge_tag;
    using traversal_category = gr1x::detail::state_steps_traversal;
    using out_edge_iterator = gr1x::detail::step_iterator;
    using vertex_iterator = boost::counting_iterator<gr1x::node_id>;
    using degree_size_type = std::uint32_t;
    using vertices_size_type = std::uint32_t;
    using edges_size_type = std::uint32_t;
    static vertex_descriptor null_vertex() { return std::numeric_limits<gr1x::node_id>::max(); }
};

namespace gr1x::detail {

inline std::pair<step_iterator, step_iterator> out_edges(node_id s, const state_steps& steps) {
    return {step_iterator(*steps.g, s, false), step_iterator(*steps.g, s, true)};
}
inline std::uint32_t out_degree(node_id s, const state_steps& steps) {
    std::uint32_t steps_of_s = 0;
    for (node_id c : steps.g->choices(s)) steps_of_s += static_cast<std::uint32_t>(steps.g->replies(c).size());
    return steps_of_s;
}
inline node_id source(const step_edge& e, const state_steps&) { return e.source; }
inline node_id target(const step_edge& e, const state_steps& steps) { return steps.g->out_targets()[e.reply]; }
inline std::pair<boost::counting_iterator<node_id>, boost::counting_iterator<node_id>> vertices(const state_steps& steps) {
    return {boost::counting_iterator<node_id>(0), boost::counting_iterator<node_id>(steps.g->num_states())};
}
inline std::uint32_t num_vertices(const state_steps& steps) { return steps.g->num_states(); }

}  // namespace gr1x::detail
