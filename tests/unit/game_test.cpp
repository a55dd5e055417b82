#include <gr1x/game.hpp>

#include <boost/graph/compressed_sparse_row_graph.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <random>
#include <tuple>
#include <vector>

using namespace gr1x;

namespace {

// With `shared`, states list choices of a common pool (each at most once); otherwise each state
// has choices of its own (state_choices left empty).
game_parts random_parts(std::mt19937_64& rng, std::uint32_t states, bool shared) {
    game_parts p;
    p.packed_states.assign(states, 0);
    p.choice_begin = {0};
    p.reply_begin = {0};
    auto add_choice = [&] {
        const auto replies = static_cast<std::uint32_t>(rng() % 4);
        for (std::uint32_t r = 0; r < replies; ++r) p.reply_target.push_back(static_cast<node_id>(rng() % states));
        p.reply_begin.push_back(static_cast<std::uint32_t>(p.reply_target.size()));
    };
    const auto pool = static_cast<std::uint32_t>(1 + rng() % 8);
    if (shared)
        for (std::uint32_t c = 0; c < pool; ++c) add_choice();
    for (std::uint32_t s = 0; s < states; ++s) {
        // State 0 has a choice where they are shared: an empty state_choices means choices of their own.
        const auto choices = static_cast<std::uint32_t>(rng() % 4) + (shared && s == 0);
        if (!shared) {
            for (std::uint32_t c = 0; c < choices; ++c) add_choice();
            p.choice_begin.push_back(static_cast<std::uint32_t>(p.reply_begin.size() - 1));
            continue;
        }
        std::vector<std::uint32_t> ids(pool);
        std::iota(ids.begin(), ids.end(), 0U);
        std::shuffle(ids.begin(), ids.end(), rng);
        p.state_choices.insert(p.state_choices.end(), ids.begin(), ids.begin() + std::min(choices, pool));
        p.choice_begin.push_back(static_cast<std::uint32_t>(p.state_choices.size()));
    }
    p.initial.states = {0};
    p.initial.group_begin = {0, 1};
    return p;
}

}  // namespace

TEST_CASE("the game's graph is the one Boost's own CSR constructor builds", "[game]") {
    std::mt19937_64 rng(7);
    for (int round = 0; round < 40; ++round) {
        const bool shared = round % 2 == 1;
        game_parts parts = random_parts(rng, 1 + static_cast<std::uint32_t>(rng() % 60), shared);
        // The reply edges, listed for Boost; the state -> choice edges are offset tables.
        const std::uint32_t states = static_cast<std::uint32_t>(parts.choice_begin.size() - 1);
        const std::vector<std::uint32_t> choice_begin = parts.choice_begin;
        std::vector<std::uint32_t> state_choices = parts.state_choices;
        if (!shared) {
            state_choices.resize(parts.reply_begin.size() - 1);
            std::iota(state_choices.begin(), state_choices.end(), 0U);
        }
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
        // Each state's choices as listed, and backward, each choice's states in order.
        std::vector<std::vector<node_id>> owners(g.num_choices());
        for (node_id s = 0; s < states; ++s) {
            const auto choices = g.choices(s);
            REQUIRE(choices.size() == choice_begin[s + 1] - choice_begin[s]);
            for (std::size_t k = 0; k < choices.size(); ++k) {
                CHECK(choices[k] == states + state_choices[choice_begin[s] + k]);
                owners[choices[k] - states].push_back(s);
            }
        }
        for (node_id c = states; c < g.num_nodes(); ++c) CHECK(std::ranges::equal(g.owners(c), owners[c - states]));
        CHECK(g.num_choice_edges() == state_choices.size());
        CHECK(g.num_edges() == std::uint64_t{g.num_choice_edges()} + g.num_replies());
    }
}

TEST_CASE("a game whose state lists one choice twice is refused", "[game]") {
    // Two states share choice 0; the second lists it twice, which the sweeps could not count down.
    game_parts p;
    p.packed_states.assign(2, 0);
    p.reply_begin = {0, 1};
    p.reply_target = {1};
    p.choice_begin = {0, 1, 3};
    p.state_choices = {0, 0, 0};
    p.initial.states = {0};
    p.initial.group_begin = {0, 1};
    CHECK_THROWS_WITH(game(std::move(p)), Catch::Contains("a choice repeated in a state"));
}
