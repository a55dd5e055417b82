#include "core/arena.hpp"
#include "solve/attractor.hpp"
#include "support/game_helpers.hpp"

#include <gr1x/error.hpp>
#include <gr1x/solve.hpp>

#include <catch2/catch.hpp>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <random>
#include <string>
#include <vector>

using namespace gr1x;

namespace {

// A hand-made game: per state, per choice, the replies as (target, env goals, sys goals),
// where goal strings hold one character per goal ('1' = the step satisfies it).
struct reply {
    node_id target;
    std::string env = "1";
    std::string sys = "1";
};
using choice = std::vector<reply>;

game make_game(const std::vector<std::vector<choice>>& states, std::vector<std::vector<node_id>> init_groups,
               std::size_t env_goals = 1, std::size_t sys_goals = 1) {
    game_parts p;
    p.choice_begin = {0};
    p.reply_begin = {0};
    std::vector<std::string> env_bits, sys_bits;
    for (const auto& choices : states) {
        p.packed_states.push_back(0);
        p.choice_begin.push_back(p.choice_begin.back() + static_cast<std::uint32_t>(choices.size()));
        for (const choice& c : choices) {
            p.reply_begin.push_back(p.reply_begin.back() + static_cast<std::uint32_t>(c.size()));
            for (const reply& r : c) {
                p.reply_target.push_back(r.target);
                env_bits.push_back(r.env);
                sys_bits.push_back(r.sys);
            }
        }
    }
    auto goals = [&](std::size_t count, const std::vector<std::string>& bits) {
        std::vector<bit_set> out(count, bit_set(bits.size()));
        for (std::size_t e = 0; e < bits.size(); ++e)
            for (std::size_t j = 0; j < count; ++j)
                if (bits[e].at(j) == '1') out[j].insert(e);
        return out;
    };
    p.env_goals = goals(env_goals, env_bits);
    p.sys_goals = goals(sys_goals, sys_bits);
    for (const auto& group : init_groups) {
        p.initial.states.insert(p.initial.states.end(), group.begin(), group.end());
        p.initial.group_begin.push_back(static_cast<std::uint32_t>(p.initial.states.size()));
    }
    return game(std::move(p));
}

std::vector<bool> members(const bit_set& s) {
    std::vector<bool> v(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) v[i] = s.contains(i);
    return v;
}

solve_result solve_all(const game& g, init_mode mode = init_mode::ae) {
    return solve(g, {.init = mode, .threads = 1, .stop_early = false});
}

}  // namespace

TEST_CASE("deadlocks: the environment's is a win, the system's a loss", "[solve]") {
    // s0: env deadlocked. s1: its only move leaves the system without reply. s2: can go to s0 or s1.
    const game g = make_game({{}, {{}}, {{{0, "1", "0"}}, {{1, "1", "0"}}}}, {{0}, {1}, {2}});
    const solve_result r = solve_all(g);
    CHECK(members(r.winning) == std::vector<bool>{true, false, false});
    CHECK(members(r.safe) == std::vector<bool>{true, false, false});
    CHECK_FALSE(r.realizable);
    CHECK(r.complete);
}

TEST_CASE("a guarantee that is never met loses unless the assumption also fails", "[solve]") {
    const game loop_without_goal = make_game({{{{0, "1", "0"}}}}, {{0}});
    CHECK_FALSE(solve_all(loop_without_goal).realizable);
    const game loop_with_goal = make_game({{{{0, "1", "1"}}}}, {{0}});
    CHECK(solve_all(loop_with_goal).realizable);
    const game assumption_fails = make_game({{{{0, "0", "0"}}}}, {{0}});
    CHECK(solve_all(assumption_fails).realizable);
}

TEST_CASE("the system picks replies, the environment picks moves", "[solve]") {
    // s0 -(move)-> choice with replies to s1 (goal loop) or s2 (no goal); s2 self-loop without goal.
    const game sys_chooses = make_game({{{{1, "1", "0"}, {2, "1", "0"}}}, {{{1, "1", "1"}}}, {{{2, "1", "0"}}}}, {{0}});
    CHECK(solve_all(sys_chooses).realizable);
    // The same targets as two environment moves: the environment goes to s2.
    const game env_chooses = make_game({{{{1, "1", "0"}}, {{2, "1", "0"}}}, {{{1, "1", "1"}}}, {{{2, "1", "0"}}}}, {{0}});
    CHECK_FALSE(solve_all(env_chooses).realizable);
}

TEST_CASE("ae needs one winning output per input; all needs every initial state", "[solve]") {
    // s0 wins (goal loop), s1 loses (no goal); both are initial for the same input.
    const game g = make_game({{{{0, "1", "1"}}}, {{{1, "1", "0"}}}}, {{0, 1}});
    CHECK(solve_all(g, init_mode::ae).realizable);
    CHECK_FALSE(solve_all(g, init_mode::all).realizable);
    // An allowed initial input with no allowed initial output loses under ae only.
    const game no_output = make_game({{{{0, "1", "1"}}}}, {{0}, {}});
    CHECK_FALSE(solve_all(no_output, init_mode::ae).realizable);
    CHECK(solve_all(no_output, init_mode::all).realizable);
    // No initial input at all: vacuously realizable.
    CHECK(solve_all(make_game({{{{0, "1", "0"}}}}, {})).realizable);
}

TEST_CASE("generalized goals must all recur; the environment may block by waiting", "[solve]") {
    // Two guarantees met on different replies of the same choice: the system alternates.
    const game alternate = make_game({{{{0, "1", "10"}, {0, "1", "01"}}}}, {{0}}, 1, 2);
    CHECK(solve_all(alternate).realizable);
    // The environment may stay in s0 (no goals) forever, unless its assumption (met only
    // when moving to s1) forces it to leave.
    const std::vector<std::vector<choice>> waiting = {{{{0, "0", "0"}}, {{1, "1", "0"}}}, {{{0, "1", "1"}}}};
    CHECK(solve_all(make_game(waiting, {{0}})).realizable);
    std::vector<std::vector<choice>> no_assumption = waiting;
    no_assumption[0][0][0] = reply{0, "1", "0"};
    CHECK_FALSE(solve_all(make_game(no_assumption, {{0}})).realizable);
}

TEST_CASE("solve stops with limit_error when the game and the solver's memory exceed the limit", "[solve]") {
    // Two states, two guarantees, an assumption that the waiting move does not meet.
    const std::vector<std::vector<choice>> states = {{{{0, "0", "00"}}, {{1, "1", "10"}}}, {{{0, "1", "01"}}}};
    const game g = make_game(states, {{0}}, 1, 2);
    const solve_options one_thread{.threads = 1};
    const std::uint64_t need = g.memory_bytes() + solve_memory_bytes(g, one_thread);
    CHECK_THROWS_AS(solve(g, {.threads = 1, .max_memory_bytes = need - 1}), limit_error);
    CHECK(solve(g, {.threads = 1, .max_memory_bytes = need}).realizable);
    // The ranks a strategy needs: two numbers per state and guarantee.
    CHECK(solve_memory_bytes(g, one_thread) - solve_memory_bytes(g, {.threads = 1, .record_ranks = false}) ==
          2 * 2 * 2 * sizeof(std::uint32_t));
    // Goals solved at the same time each need their own sets; recording counter data solves one at a time.
    const std::uint64_t two_threads = solve_memory_bytes(g, {.threads = 2, .serial_below_edges = 0});
    if (tbb::info::default_concurrency() > 1) CHECK(two_threads > solve_memory_bytes(g, one_thread));
    CHECK(solve_memory_bytes(g, {.threads = 2, .record_counter_data = true}) ==
          solve_memory_bytes(g, {.threads = 1, .record_counter_data = true}));
}

TEST_CASE("early stopping keeps the verdict and says the region is partial", "[solve]") {
    const game g = make_game({{{{0, "1", "0"}}}, {{{1, "1", "1"}}}}, {{0}});
    const solve_result early = solve(g, {.init = init_mode::ae, .threads = 1, .stop_early = true});
    CHECK_FALSE(early.realizable);
    const solve_result full = solve_all(g);
    CHECK_FALSE(full.realizable);
    CHECK(full.complete);
    CHECK(members(full.winning) == std::vector<bool>{false, true});
}

TEST_CASE("ranks count the rounds needed to reach each goal", "[solve]") {
    // A chain s2 -> s1 -> s0, goal only on s0's self-loop.
    const game g = make_game({{{{0, "1", "1"}}}, {{{0, "1", "0"}}}, {{{1, "1", "0"}}}}, {{2}});
    for (unsigned threads : {1U, 0U}) {
        const solve_result r = solve(g, {.init = init_mode::ae, .threads = threads, .serial_below_edges = 0, .stop_early = false});
        REQUIRE(r.realizable);
        REQUIRE(r.ranks.size() == 1);
        CHECK(r.ranks[0].rank == std::vector<std::uint32_t>{0, 1, 2});
    }
    // With real assumptions a round also admits states that reach the goal through steps that
    // miss an assumption: s1 -> s0 misses assumption 0, so s1 is in round 0 via assumption 0;
    // s2 -> s1 meets assumption 0 and misses 1, where s1 is not winning, so s2 needs round 1.
    const game h = make_game({{{{0, "10", "1"}}}, {{{0, "01", "0"}}}, {{{1, "10", "0"}}}}, {{2}}, 2, 1);
    const solve_result r = solve_all(h);
    REQUIRE(r.realizable);
    CHECK(r.ranks[0].rank == std::vector<std::uint32_t>{0, 0, 1});
    CHECK(r.ranks[0].assumption[1] == 0);
}

TEST_CASE("specs: the initial-state semantics differ where slugs says they do", "[solve]") {
    // slugs' examples/semantics_diference: realizable under ae, not under all.
    const game g = gr1x::test::compile_text("[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\nb\n");
    CHECK(solve_all(g, init_mode::ae).realizable);
    CHECK_FALSE(solve_all(g, init_mode::all).realizable);
}

// A choice with more than 65 535 replies needs four-byte counters (the reference solver cannot
// enumerate this many valuations, so the expected regions are worked out by hand). From y = 0
// the system may jump anywhere, from elsewhere it must return to 0; e' forbids the top value,
// and y = 3 with e' is a system deadlock.
TEST_CASE("four-byte counters: a choice with 70 001 replies", "[solve][wide]") {
    auto spec_text = [](bool assumption, bool forbid_top) {
        std::string t = "[INPUT]\ne\n\n[OUTPUT]\ny:0...70000\n\n[SYS_INIT]\ny = 0\n\n[SYS_TRANS]\ny = 0 | y' = 0\n!(y = 3 & e')\n";
        if (forbid_top) t += "e' -> y' != 70000\n";
        if (assumption) t += "\n[ENV_LIVENESS]\n!e\n";
        return t + "\n[SYS_LIVENESS]\ny = 70000\n";
    };
    // Exactly the states with y = 3 lose: from them e' deadlocks the system.
    auto only_y3_loses = [](const game& g, const solve_result& r) {
        std::size_t losing = 0;
        for (node_id s = 0; s < g.num_states(); ++s) {
            const bool y3 = g.value(s, 1) == 3;
            losing += y3;
            if (r.winning.contains(s) == y3) return false;
        }
        return losing >= 1;
    };
    for (unsigned threads : {1U, 0U}) {
        const game waits = test::compile_text(spec_text(true, true));
        REQUIRE(detail::counter_bytes(waits) == 4);
        // Only the assumption reads e, on the reply edges: the states leave it out.
        CHECK(waits.num_states() == 70001);
        const solve_result r = solve(waits, {.threads = threads, .serial_below_edges = 0, .stop_early = false});
        CHECK(r.realizable);
        CHECK(only_y3_loses(waits, r));

        const game blocked = test::compile_text(spec_text(false, true));  // e' forever keeps y from the top
        CHECK_FALSE(solve(blocked, {.threads = threads, .stop_early = false}).realizable);

        const game free = test::compile_text(spec_text(false, false));  // no assumption: the goal attractor
        REQUIRE(detail::counter_bytes(free) == 4);
        const solve_result f = solve(free, {.threads = threads, .stop_early = false});
        CHECK(f.realizable);
        CHECK(only_y3_loses(free, f));
    }
}

TEST_CASE("by_target renumbers a set of reply edges in the order of the predecessor lists", "[solve]") {
    // Replies in forward order: 0: 0->1, 1: 0->0, 2: 1->1, 3: 1->0 (env goal '1' on 1 and 2).
    const game g = make_game({{{{1, "0"}, {0, "1"}}}, {{{1, "1"}, {0, "0"}}}}, {{0}});
    const bit_set& goal = g.goals(player::env)[0];
    const bit_set renumbered = detail::by_target(g, goal);
    REQUIRE(renumbered.size() == g.num_replies());
    for (node_id t = 0; t < g.num_states(); ++t) {
        const auto edges = g.predecessor_edges(t);
        for (std::size_t k = 0; k < edges.size(); ++k)
            CHECK(renumbered.contains(g.predecessor_offset(t) + k) == goal.contains(edges[k]));
    }
    // Into state 0 come replies 1 (in the goal) and 3; into state 1, replies 0 and 2 (in the goal).
    CHECK(members(renumbered) == std::vector<bool>{true, false, false, true});
}

namespace {

// A random game for the assumption trap: `states` states with 1-3 choices of 0-3 replies, each
// reply satisfying the assumption with probability 1/3.
game random_trap_game(std::mt19937& rng, std::uint32_t states) {
    std::uniform_int_distribution<std::uint32_t> target(0, states - 1), choices(1, 3), replies(0, 3), third(0, 2);
    std::vector<std::vector<choice>> all(states);
    for (auto& state : all) {
        state.resize(choices(rng));
        for (choice& c : state) {
            c.resize(replies(rng));
            for (reply& r : c) r = {target(rng), third(rng) == 0 ? "1" : "0", "0"};
        }
    }
    return make_game(all, {{0}});
}

// The trap's defining property, checked on its result: C is the least set such that each state
// in it has a choice without a good reply all of whose replies satisfy the assumption, leave Z
// or enter C; and the levels are a witness of leastness (such a choice whose replies that stay
// without the assumption all enter C at lower levels).
bit_set trap_by_definition(const game& g, const bit_set& z, const bit_set& open, const bit_set& good_choice) {
    const bit_set& assumption = g.goals(player::env)[0];
    bit_set c(g.num_states());
    for (bool grew = true; grew;) {
        grew = false;
        open.for_each([&](std::size_t s) {
            if (c.contains(s)) return;
            for (node_id ch : g.choices(static_cast<node_id>(s))) {
                if (good_choice.contains(ch - g.num_states())) continue;
                bool all = true;
                for (std::uint32_t k = 0; k < g.replies(ch).size(); ++k) {
                    const node_id t = g.replies(ch)[k];
                    all = all && (assumption.contains(g.reply_edge(ch, k)) || !z.contains(t) || c.contains(t));
                }
                if (all) {
                    c.insert(s);
                    grew = true;
                    return;
                }
            }
        });
    }
    return c;
}

bool levels_decrease(const game& g, const bit_set& z, const bit_set& trap, const bit_set& good_choice,
                     const std::vector<std::uint32_t>& level) {
    const bit_set& assumption = g.goals(player::env)[0];
    bool ok = true;
    trap.for_each([&](std::size_t s) {
        bool witnessed = false;
        for (node_id ch : g.choices(static_cast<node_id>(s))) {
            if (good_choice.contains(ch - g.num_states())) continue;
            bool lower = true;
            for (std::uint32_t k = 0; k < g.replies(ch).size(); ++k) {
                const node_id t = g.replies(ch)[k];
                if (assumption.contains(g.reply_edge(ch, k)) || !z.contains(t)) continue;
                lower = lower && trap.contains(t) && level[t] < level[s];
            }
            witnessed = witnessed || lower;
        }
        ok = ok && witnessed;
    });
    return ok;
}

}  // namespace

// The solver's rounds, played on random games: Y grows by random states of `open`, the choices
// with a reply into Y turn good, and the trap kept from round to round must equal the trap by
// its definition. Large games take the parallel paths (frontiers of 4096 states and more).
TEST_CASE("the assumption trap kept across rounds is the trap of each round", "[solve][trap]") {
    std::mt19937 rng(7);
    for (std::uint32_t trial = 0; trial < 300; ++trial) {
        const std::uint32_t states = trial % 50 == 49 ? 40000 : 2 + trial % 60;
        const game g = random_trap_game(rng, states);
        bit_set z(g.num_states());
        std::bernoulli_distribution in_z(0.85), joins(0.2);
        for (node_id s = 0; s < g.num_states(); ++s) z.assign(s, in_z(rng));
        const bit_set assumption_by_target = detail::by_target(g, g.goals(player::env)[0]);
        detail::scratch_pool pool(g);
        detail::sweep_stats stats;
        tbb::task_arena arena(2);
        arena.execute([&] {
            detail::assumption_trap trap(g, z, g.goals(player::env)[0], assumption_by_target, pool);
            bit_set open = z, fresh(g.num_states()), good_choice(g.num_choices());
            bit_set turned_good(g.num_choices());
            std::vector<std::uint32_t> level(g.num_states(), no_rank);
            for (int round = 0; round < 6 && !open.empty(); ++round) {
                INFO("trial " << trial << ", round " << round);
                const bit_set& got = trap.update(open, fresh, turned_good, good_choice, level, stats);
                REQUIRE(got == trap_by_definition(g, z, open, good_choice));
                REQUIRE(levels_decrease(g, z, got, good_choice, level));
                // Next round: some states join Y (the trap's states among them), and the
                // choices into them turn good.
                fresh = bit_set(g.num_states());
                open.for_each([&](std::size_t s) { fresh.assign(s, joins(rng)); });
                open -= fresh;
                turned_good = bit_set(g.num_choices());
                detail::mark_good(g, fresh, good_choice, turned_good);
            }
        });
    }
}

TEST_CASE("for_each_task runs each task with plain loops once the tasks fill the threads", "[solve]") {
    for (unsigned threads : {1U, 2U}) {
        detail::run_with(threads, false, [&] {
            const auto cores = static_cast<std::size_t>(detail::concurrency());
            for (std::size_t n : {std::size_t{1}, cores, cores + 3}) {
                // Counted in the tasks, checked here: Catch2's assertions are not thread-safe.
                std::vector<std::atomic<int>> runs(n);
                std::atomic<int> serial{0}, nested_parallel{0};
                detail::for_each_task(n, [&](std::size_t i) {
                    ++runs[i];
                    serial += detail::in_serial_run;
                    nested_parallel += detail::in_serial_run && detail::concurrency() != 1;
                });
                for (const auto& r : runs) CHECK(r.load() == 1);
                CHECK(serial.load() == (n >= cores ? static_cast<int>(n) : 0));
                CHECK(nested_parallel.load() == 0);
                CHECK_FALSE(detail::in_serial_run);
            }
        });
    }
}
