#pragma once
// The states of a game as a Boost graph, for BGL algorithms on plays: an edge s -> t for each
// reply edge of s's choices (a step of a play, the environment's move and the system's reply in
// one). Nothing is copied: a state's steps are one range of reply ids (game::state_replies). (A copy into an adjacency_list took 8 bytes
// per reply edge and more, as much as the game itself.)

#include <gr1x/game.hpp>

#include <boost/graph/graph_traits.hpp>
#include <boost/iterator/counting_iterator.hpp>
#include <boost/iterator/transform_iterator.hpp>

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

// Reply id -> edge, for the steps of one state.
struct step_from {
    node_id source = 0;
    step_edge operator()(reply_id e) const { return {source, e}; }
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
    using out_edge_iterator = boost::transform_iterator<gr1x::detail::step_from, boost::counting_iterator<gr1x::reply_id>,
                                                       gr1x::detail::step_edge>;
    using vertex_iterator = boost::counting_iterator<gr1x::node_id>;
    using degree_size_type = std::uint32_t;
    using vertices_size_type = std::uint32_t;
    using edges_size_type = std::uint32_t;
    static vertex_descriptor null_vertex() { return std::numeric_limits<gr1x::node_id>::max(); }
};

namespace gr1x::detail {

using step_iterator = boost::graph_traits<state_steps>::out_edge_iterator;

inline std::pair<step_iterator, step_iterator> out_edges(node_id s, const state_steps& steps) {
    const auto [first, last] = steps.g->state_replies(s);
    const step_from from{s};
    return {step_iterator(boost::counting_iterator<reply_id>(first), from), step_iterator(boost::counting_iterator<reply_id>(last), from)};
}
inline std::uint32_t out_degree(node_id s, const state_steps& steps) {
    const auto [first, last] = steps.g->state_replies(s);
    return last - first;
}
inline node_id source(const step_edge& e, const state_steps&) { return e.source; }
inline node_id target(const step_edge& e, const state_steps& steps) { return steps.g->out_targets()[e.reply]; }
inline std::pair<boost::counting_iterator<node_id>, boost::counting_iterator<node_id>> vertices(const state_steps& steps) {
    return {boost::counting_iterator<node_id>(0), boost::counting_iterator<node_id>(steps.g->num_states())};
}
inline std::uint32_t num_vertices(const state_steps& steps) { return steps.g->num_states(); }

}  // namespace gr1x::detail
