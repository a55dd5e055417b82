#include <gr1x/game.hpp>

#include <boost/graph/compressed_sparse_row_graph.hpp>

#include <catch2/catch.hpp>

#include <random>
#include <tuple>
#include <vector>

using namespace gr1x;

namespace {

game_parts random_parts(std::mt19937_64& rng, std::uint32_t states) {
    game_parts p;
    p.packed_states.assign(states, 0);
    p.choice_begin = {0};
    p.reply_begin = {0};
    for (std::uint32_t s = 0; s < states; ++s) {
        const auto choices = static_cast<std::uint32_t>(rng() % 4);
        for (std::uint32_t c = 0; c < choices; ++c) {
            const auto replies = static_cast<std::uint32_t>(rng() % 4);
            for (std::uint32_t r = 0; r < replies; ++r) p.reply_target.push_back(static_cast<node_id>(rng() % states));
            p.reply_begin.push_back(static_cast<std::uint32_t>(p.reply_target.size()));
        }
        p.choice_begin.push_back(static_cast<std::uint32_t>(p.reply_begin.size() - 1));
    }
    p.initial.states = {0};
    p.initial.group_begin = {0, 1};
    return p;
}

}  // namespace

TEST_CASE("the game's graph is the one Boost's own CSR constructor builds", "[game]") {
    std::mt19937_64 rng(7);
    for (int round = 0; round < 20; ++round) {
        game_parts parts = random_parts(rng, 1 + static_cast<std::uint32_t>(rng() % 60));
        // The reply edges, listed for Boost; the state -> choice edges are offset tables.
        const std::uint32_t states = static_cast<std::uint32_t>(parts.choice_begin.size() - 1);
        const std::vector<std::uint32_t> choice_begin = parts.choice_begin;
        std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
        for (std::uint32_t c = 0; c + 1 < parts.reply_begin.size(); ++c)
            for (std::uint32_t r = parts.reply_begin[c]; r < parts.reply_begin[c + 1]; ++r)
                edges.push_back({states + c, parts.reply_target[r]});
        const game::graph_type expected(boost::edges_are_unsorted_multi_pass, edges.begin(), edges.end(),
                                        static_cast<std::uint32_t>(states + parts.reply_begin.size() - 1));
        const game g(std::move(parts));
        const game::graph_type& actual = g.graph();
        REQUIRE(num_vertices(actual) == num_vertices(expected));
        REQUIRE(num_edges(actual) == num_edges(expected));
        auto listing = [](const game::graph_type& graph, std::uint32_t v, bool in) {
            std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>> out;
            if (in) {
                for (auto [it, end] = in_edges(v, graph); it != end; ++it)
                    out.emplace_back(source(*it, graph), target(*it, graph), get(boost::edge_index, graph, *it));
            } else {
                for (auto [it, end] = out_edges(v, graph); it != end; ++it)
                    out.emplace_back(source(*it, graph), target(*it, graph), get(boost::edge_index, graph, *it));
            }
            return out;
        };
        for (std::uint32_t v = 0; v < num_vertices(actual); ++v) {
            CHECK(listing(actual, v, false) == listing(expected, v, false));
            CHECK(listing(actual, v, true) == listing(expected, v, true));
        }
        // Boost's edge index is the reply id, in the order of the predecessor lists.
        for (node_id t = 0; t < states; ++t) {
            const auto preds = g.predecessors(t);
            const auto ids = g.predecessor_edges(t);
            REQUIRE(preds.size() == ids.size());
            for (std::size_t k = 0; k < preds.size(); ++k) {
                const reply_id first = g.reply_edge(preds[k], 0);
                REQUIRE(ids[k] - first < g.replies(preds[k]).size());
                CHECK(g.replies(preds[k])[ids[k] - first] == t);
            }
        }
        for (node_id s = 0; s < states; ++s) {
            REQUIRE(g.choices(s).size() == choice_begin[s + 1] - choice_begin[s]);
            if (!g.choices(s).empty()) CHECK(g.choices(s).front() == states + choice_begin[s]);
            for (node_id c : g.choices(s)) {
                CHECK(g.owner(c) == s);
                CHECK(g.owners()[c - states] == s);
            }
        }
        CHECK(g.num_edges() == std::uint64_t{g.num_choices()} + g.num_replies());
    }
}
