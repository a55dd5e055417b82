#include "compile/compiled_spec.hpp"
#include "support/game_helpers.hpp"

#include <gr1x/compile.hpp>
#include <gr1x/on_the_fly.hpp>
#include <gr1x/error.hpp>
#include <gr1x/generate.hpp>
#include <gr1x/solve.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

using namespace gr1x;
using gr1x::test::compile_text;
using gr1x::test::state_with;
using gr1x::test::values_of;

namespace {
compile_options every_variable() {
    compile_options o;
    o.drop_unread_variables = false;
    return o;
}

// The same game node for node: states and their values, choices, replies and goal edges.
void require_same_game(const game& a, const game& b) {
    REQUIRE(a.num_states() == b.num_states());
    REQUIRE(a.num_choices() == b.num_choices());
    REQUIRE(a.num_replies() == b.num_replies());
    for (node_id n = 0; n < a.num_nodes(); ++n) {
        const bool same = a.is_choice(n) ? std::ranges::equal(a.replies(n), b.replies(n)) : std::ranges::equal(a.choices(n), b.choices(n));
        REQUIRE(same);
    }
    for (node_id n = 0; n < a.num_states(); ++n) CHECK(values_of(a, n) == values_of(b, n));
    for (player p : {player::env, player::sys}) {
        REQUIRE(a.goals(p).size() == b.goals(p).size());
        for (std::size_t goal = 0; goal < a.goals(p).size(); ++goal) REQUIRE(a.goals(p)[goal] == b.goals(p)[goal]);
    }
}

// The game of `s` with every reply enumerated, on one thread.
game compile_without_templates(const spec& s, compile_options enumerated = {}) {
    enumerated.threads = 1;
    enumerated.reuse_replies = false;
    return compile(s, enumerated);
}

// Requires the games of `s` that copy replies, on one thread and on all, to be `a`.
void require_same_with_templates(const spec& s, const game& a, const compile_options& base = {}) {
    for (unsigned threads : {1U, 0U}) {
        compile_options copied = base;
        copied.threads = threads;
        copied.serial_below_edges = 0;
        require_same_game(a, compile(s, copied));
    }
}
}  // namespace

TEST_CASE("an unconstrained game has every valuation, move and reply", "[compile]") {
    const game g = compile_text("[INPUT]\na\n[OUTPUT]\nb\n", input_format::structuredslugs, every_variable());
    CHECK(g.num_states() == 4);
    // Every state has both moves, and a move has the same replies from every state: the states
    // share its choice node.
    CHECK(g.num_choices() == 2);
    CHECK(g.num_choice_edges() == 8);
    CHECK(g.num_replies() == 4);
    CHECK(g.num_edges() == 12);
    // ae groups: one per initial input, each with both outputs.
    REQUIRE(g.initial().groups() == 2);
    CHECK(g.initial().group(0).size() == 2);
    CHECK(g.initial().states.size() == 4);
    for (node_id s = 0; s < g.num_states(); ++s) {
        CHECK(g.choices(s).size() == 2);
        for (node_id c : g.choices(s)) CHECK(std::ranges::count(g.owners(c), s) == 1);
    }
}

TEST_CASE("only states reachable from the initial states are built", "[compile]") {
    const game g = compile_text(R"([INPUT]
a
[OUTPUT]
b
[ENV_INIT]
!a
[SYS_INIT]
!b
[SYS_TRANS]
b' <-> a'
)",
                                input_format::structuredslugs, every_variable());
    REQUIRE(g.num_states() == 2);
    CHECK(values_of(g, 0) == std::vector<std::int64_t>{0, 0});
    CHECK(values_of(g, 1) == std::vector<std::int64_t>{1, 1});
    CHECK(g.initial().states == std::vector<node_id>{0});
    for (node_id s = 0; s < 2; ++s) {
        REQUIRE(g.choices(s).size() == 2);
        for (node_id c : g.choices(s)) CHECK(g.replies(c).size() == 1);
    }
    // Predecessor lists mirror the successor lists.
    std::size_t preds = 0;
    for (node_id t = 0; t < 2; ++t) {
        const auto p = g.predecessors(t);
        const auto e = g.predecessor_edges(t);
        REQUIRE(p.size() == e.size());
        for (std::size_t k = 0; k < p.size(); ++k) CHECK(g.replies(p[k])[e[k] - g.reply_edge(p[k], 0)] == t);
        // replies_by_target() is the predecessor edge lists end to end.
        REQUIRE(g.predecessor_offset(t) == preds);
        for (std::size_t k = 0; k < e.size(); ++k) CHECK(g.replies_by_target()[preds + k] == e[k]);
        preds += p.size();
    }
    CHECK(preds == g.num_replies());
    CHECK(g.replies_by_target().size() == g.num_replies());
}

TEST_CASE("integers are enumerated over their domain and constrained exactly", "[compile]") {
    const game g = compile_text(R"([INPUT]
x:2...5
[ENV_INIT]
x = 2
[ENV_TRANS]
x' = x + 1 | x = 5 & x' = 2
)");
    CHECK(g.num_states() == 4);
    for (node_id s = 0; s < g.num_states(); ++s) {
        REQUIRE(g.choices(s).size() == 1);
        const node_id t = g.replies(g.choices(s)[0])[0];
        CHECK(g.value(t, 0) == (g.value(s, 0) == 5 ? 2 : g.value(s, 0) + 1));
    }
}

TEST_CASE("deadlocks appear as states without choices and choices without replies", "[compile]") {
    const game g = compile_text(R"([INPUT]
a
[OUTPUT]
b
[ENV_INIT]
!a
[SYS_INIT]
!b
[ENV_TRANS]
!b
[SYS_TRANS]
a' -> FALSE
)");
    // From (0,0): the env may pick a'=0 (reply b'=0 or 1) or a'=1 (no reply).
    const node_id s0 = state_with(g, {0, 0});
    REQUIRE(g.choices(s0).size() == 2);
    std::multiset<std::size_t> replies;
    for (node_id c : g.choices(s0)) replies.insert(g.replies(c).size());
    CHECK(replies == std::multiset<std::size_t>{0, 2});
    // From (0,1) the environment has no legal move at all.
    CHECK(g.choices(state_with(g, {0, 1})).empty());
}

TEST_CASE("a state that SYS_TRANS rules out keeps its moves, each without a reply", "[compile]") {
    // `!b` reads the current state only: from b = 1 the system has no reply to any move (both
    // moves are then the one choice node without replies), while the moves from b = 0 keep
    // their replies and step goal.
    const game g = compile_text(R"([INPUT]
a
[OUTPUT]
b
[SYS_TRANS]
!b
[SYS_LIVENESS]
a' & b'
)",
                                input_format::structuredslugs, every_variable());
    REQUIRE(g.num_states() == 4);
    for (node_id s = 0; s < g.num_states(); ++s) {
        REQUIRE(g.choices(s).size() == (g.value(s, 1) == 1 ? 1U : 2U));
        for (node_id c : g.choices(s)) {
            const auto targets = g.replies(c);
            CHECK(targets.size() == (g.value(s, 1) == 1 ? 0U : 2U));
            for (std::uint32_t k = 0; k < targets.size(); ++k)
                CHECK(g.goals(player::sys)[0].contains(g.reply_edge(c, k)) == (g.value(targets[k], 0) == 1 && g.value(targets[k], 1) == 1));
        }
    }
}

TEST_CASE("liveness goals become sets of reply edges", "[compile]") {
    const game g = compile_text(R"([INPUT]
a
[OUTPUT]
b
[ENV_LIVENESS]
a
b'
a & b'
TRUE
[SYS_LIVENESS]
a' <-> b
)");
    REQUIRE(g.goals(player::env).size() == 4);
    REQUIRE(g.goals(player::sys).size() == 1);
    for (node_id s = 0; s < g.num_states(); ++s) {
        const std::vector<node_id> choices(g.choices(s).begin(), g.choices(s).end());
        for (node_id c : choices) {
            const auto targets = g.replies(c);
            for (std::uint32_t k = 0; k < targets.size(); ++k) {
                const reply_id e = g.reply_edge(c, k);
                const node_id t = targets[k];
                const bool a = g.value(s, 0) == 1, b = g.value(s, 1) == 1;
                const bool a_next = g.value(t, 0) == 1, b_next = g.value(t, 1) == 1;
                // A goal on the current state is read on the next (GF a = GF a').
                CHECK(g.goals(player::env)[0].contains(e) == a_next);
                CHECK(g.goals(player::env)[1].contains(e) == b_next);
                CHECK(g.goals(player::env)[2].contains(e) == (a && b_next));
                CHECK(g.goals(player::env)[3].contains(e));
                CHECK(g.goals(player::sys)[0].contains(e) == (a_next == b));
            }
        }
    }
}

TEST_CASE("an empty liveness section is the single goal true", "[compile]") {
    const game g = compile_text("[INPUT]\na\n");
    REQUIRE(g.goals(player::env).size() == 1);
    REQUIRE(g.goals(player::sys).size() == 1);
    CHECK(g.goals(player::sys)[0].count() == g.num_replies());
}

TEST_CASE("the initial condition may be unsatisfiable for either player", "[compile]") {
    const game none = compile_text("[INPUT]\na\n[ENV_INIT]\na & !a\n");
    CHECK(none.initial().groups() == 0);
    CHECK(none.num_states() == 0);
    const game empty_group = compile_text("[INPUT]\na\n[OUTPUT]\nb\n[SYS_INIT]\na -> FALSE\n");
    REQUIRE(empty_group.initial().groups() == 2);
    // b, which no formula reads, is not enumerated: the group of !a lists its one state once.
    CHECK(empty_group.initial().group(0).size() + empty_group.initial().group(1).size() == 1);
    CHECK((empty_group.initial().group(0).empty() || empty_group.initial().group(1).empty()));
}

TEST_CASE("variables that no formula reads are neither stored nor enumerated", "[compile]") {
    const std::string sections = "[SYS_TRANS]\nb' <-> a\n[SYS_LIVENESS]\nb\n";
    std::string unused_inputs, unused_outputs;
    for (int k = 0; k < 20; ++k) {
        unused_inputs.append("u").append(std::to_string(k)).append("\n");
        unused_outputs.append("v").append(std::to_string(k)).append("\n");
    }
    // Enumerating the 2^20 values of either group would pass this limit at once.
    const compile_options small{.max_memory_bytes = std::uint64_t{4} << 20};
    const game plain = compile_text("[INPUT]\na\n[OUTPUT]\nb\n" + sections, input_format::structuredslugs, small);
    const game padded = compile_text("[INPUT]\na\n" + unused_inputs + "[OUTPUT]\nb\n" + unused_outputs + sections,
                                     input_format::structuredslugs, small);
    CHECK(padded.num_states() == plain.num_states());
    CHECK(padded.num_choices() == plain.num_choices());
    CHECK(padded.num_edges() == plain.num_edges());
    CHECK(padded.initial().groups() == plain.initial().groups());
    CHECK(padded.initial().states == plain.initial().states);
    // With every variable kept, they are enumerated like the others.
    const game kept = compile_text("[INPUT]\na\nu\n[OUTPUT]\nb\n" + sections, input_format::structuredslugs, every_variable());
    CHECK(kept.num_states() == 2 * compile_text("[INPUT]\na\n[OUTPUT]\nb\n" + sections, input_format::structuredslugs, every_variable()).num_states());
}

TEST_CASE("initial inputs that differ only where the states leave them out give one initial group", "[compile]") {
    // x1..x4 are read only as next values, so the states leave their current values out, and
    // ENV_INIT allows all 4^4 of them. z is left out too, but SYS_INIT reads it: its two values
    // give two groups. (Seven such inputs of slugs' cinderella, written as slugsin, made 117 649
    // groups and would not compile in 90 s.)
    const std::string text =
        "[INPUT]\nx1:0...3\nx2:0...3\nx3:0...3\nx4:0...3\nz\n[OUTPUT]\ny\n[ENV_TRANS]\nx1' + x2' + x3' + x4' <= 3\n"
        "[SYS_INIT]\ny <-> z\n[SYS_TRANS]\ny' <-> y | x1' = 3\n[SYS_LIVENESS]\ny\n";
    const game g = compile_text(text);
    CHECK(g.initial().groups() == 2);
    CHECK(g.initial().states.size() == 2);
    const game kept = compile_text(text, input_format::structuredslugs, every_variable());
    CHECK(kept.initial().groups() == 512);
    for (init_mode mode : {init_mode::ae, init_mode::all})
        CHECK(solve(g, {.init = mode}).realizable == solve(kept, {.init = mode}).realizable);
}

TEST_CASE("a state limit stops the build with a limit_error that says how far it got", "[compile]") {
    const std::string counter = "[OUTPUT]\nc:0...99\n[SYS_INIT]\nc = 0\n[SYS_TRANS]\nc' = c + 1 | c = 99\n";
    CHECK(compile_text(counter).num_states() == 100);
    compile_options limited;
    limited.max_states = 10;
    try {
        compile(gr1x::test::parse_ok(counter, input_format::structuredslugs), limited);
        FAIL("expected a limit_error");
    } catch (const limit_error& e) {
        CHECK(std::string(e.what()).find("more than 10 states") != std::string::npos);
    }
    compile_options tiny_memory;
    tiny_memory.max_memory_bytes = 1000;
    CHECK_THROWS_AS(compile(gr1x::test::parse_ok(counter, input_format::structuredslugs), tiny_memory), limit_error);
}

TEST_CASE("the memory limit bounds the initial states and one state's replies as they are made", "[compile]") {
    std::string variables = "[INPUT]\n", outputs = "[OUTPUT]\n", pinned = "[ENV_INIT]\n", follow = "[SYS_TRANS]\n",
                goals = "[SYS_LIVENESS]\n";
    for (int k = 0; k < 12; ++k) {
        const std::string i = std::to_string(k);
        variables.append("a").append(i).append("\n");
        outputs.append("b").append(i).append("\n");
        pinned.append("!a").append(i).append("\n");
        follow.append("b").append(i).append("' <-> a").append(i).append(" & b").append(i).append("\n");
        goals.append("a").append(i).append(" & b").append(i).append("\n");
    }
    variables += outputs;
    auto message = [](const std::string& text, bool on_the_fly) {
        const spec s = gr1x::test::parse_ok(text, input_format::structuredslugs);
        const compile_options limit{.max_memory_bytes = std::uint64_t{64} << 20};
        try {
            if (on_the_fly)
                solve_on_the_fly(s, {.compile = limit});
            else
                compile(s, limit);
        } catch (const limit_error& e) {
            return std::string(e.what());
        }
        return std::string("no limit_error");
    };
    // Every valuation of the 24 variables is initial: 2^24 states, 400 MiB with their index.
    CHECK(message(variables + follow, false).find("the game would need more than 64 MiB") != std::string::npos);
    CHECK(message(variables + follow, true).find("the initial states need more than 64 MiB") != std::string::npos);
    // One initial input; each of the first state's 2^12 moves has 2^11 replies, all different:
    // 128 MiB, against half the limit.
    CHECK(message(variables + pinned + "[SYS_TRANS]\nb0' <-> !a0'\n" + goals, false)
              .find("the replies of one state's moves need more than 32 MiB") != std::string::npos);
}

TEST_CASE("the game does not depend on the number of threads", "[compile]") {
    // Levels of more than one batch of states (64), so that the pipeline runs.
    const spec s = gr1x::test::parse_ok(generate("gridworld", {{"width", 8}, {"height", 5}, {"obstacles", 2}}).structuredslugs,
                                        input_format::structuredslugs);
    compile_options one;
    one.threads = 1;
    const game a = compile(s, one);
    // The pipeline from the start, and from halfway through a level on: the level of states 608
    // to 911 starts at 23 100 edges.
    for (std::uint64_t serial_below_edges : {0, 25'000}) {
        compile_options all;
        all.threads = 0;
        all.serial_below_edges = serial_below_edges;
        require_same_game(a, compile(s, all));
    }
}

TEST_CASE("choices that copy an earlier choice's replies make the same game", "[compile]") {
    // Every move x' gets the replies y' != x', with their step goals: the same for the same x'
    // (and x, which a goal reads) from every state, so most choices copy an earlier one's, and
    // the states share their choice nodes whether the replies were copied or enumerated.
    const spec s = gr1x::test::parse_ok(R"([INPUT]
x:0...7
[OUTPUT]
y:0...15
[ENV_TRANS]
x' != y
[SYS_TRANS]
y' != x'
[ENV_LIVENESS]
x' = 0 | x = 7
[SYS_LIVENESS]
y' = x' + 1
)",
                                        input_format::structuredslugs);
    const game a = compile_without_templates(s);
    REQUIRE(a.num_choice_edges() == 64 * 7 + 64 * 8);  // states with y < 8 have 7 moves
    // A choice per x', and for x' != 0 one more from x = 7, where the assumption holds anyway.
    REQUIRE(a.num_choices() == 8 + 7);
    REQUIRE(a.num_replies() == (8 + 7) * 15);
    require_same_with_templates(s, a);
}

TEST_CASE("states of one class but with other moves do not copy its list of moves", "[compile]") {
    // SYS_TRANS reads only y, so the states with the same y are of one class, and the second of
    // them could copy the first one's templates move by move; but x decides which moves there
    // are. A list of a class's moves keyed by the class alone would give a state the moves of
    // another. Nothing reads z, kept in the states here: the states that differ only in z have
    // the same class and moves, and the second of each pair copies the first one's list.
    const spec s = gr1x::test::parse_ok(R"([INPUT]
x:0...7
[OUTPUT]
y:0...3
z
[ENV_TRANS]
x' <= x
[SYS_TRANS]
y' != y
)",
                                        input_format::structuredslugs);
    const game a = compile_without_templates(s, every_variable());
    REQUIRE(a.num_states() == 8 * 4 * 2);
    REQUIRE(a.num_choice_edges() == 4 * 2 * (1 + 2 + 3 + 4 + 5 + 6 + 7 + 8));
    require_same_with_templates(s, a, every_variable());
}

TEST_CASE("moves that differ only in inputs the states leave out keep their own replies", "[compile]") {
    // Nothing reads z's current value, so the states leave z out, but SYS_TRANS reads z': the
    // moves of a state that differ only in z' have different replies. A reply template keyed by
    // the values the states keep would hand one move the replies of another.
    const spec s = gr1x::test::parse_ok(R"([INPUT]
x:0...3
z:0...3
[OUTPUT]
y:0...3
[ENV_TRANS]
x' != x
[SYS_TRANS]
y' != z'
y' != x
y' != y
[SYS_LIVENESS]
y = x
)",
                                        input_format::structuredslugs);
    const game a = compile_without_templates(s);
    REQUIRE(a.layout().stored == std::vector<bool>{true, false, true});
    require_same_with_templates(s, a);
}

TEST_CASE("a state's moves come in the same order whatever its thread met before", "[compile]") {
    // Two inputs that move independently: their residuals form two groups, and the order of the
    // groups is the order of the moves. Each builder thread numbers residuals as it meets them;
    // the order must not follow those numbers (it did, and games built on 1 and 2 threads
    // numbered their states differently).
    const spec s = gr1x::test::parse_ok(R"([INPUT]
a:0...3
b:0...3
[OUTPUT]
go
[ENV_TRANS]
a' <= a + 1 & a <= a' + 1
b' <= b + 1 & b <= b' + 1
)",
                                        input_format::structuredslugs);
    const detail::compiled_spec c(s, false);
    auto moves_of = [&](detail::section_solver::workspace& ws, std::int64_t a, std::int64_t b) {
        std::vector<std::uint64_t> state(c.layout.words, 0), moves;
        c.layout.store(state, 0, a);
        c.layout.store(state, 1, b);
        std::vector<detail::interval> slots = c.domains;
        c.load(slots, state, 0, c.inputs);
        c.load(slots, state, 0, c.outputs);
        c.env_trans->prepare(ws, slots);
        c.env_trans->solve(ws, slots, moves);
        return moves;
    };
    const auto fresh = c.env_trans->make_workspace();
    const auto used = c.env_trans->make_workspace();
    moves_of(*used, 0, 2);  // meets b's residual for b = 2 before a's for a = 2
    const std::vector<std::uint64_t> expected = moves_of(*fresh, 2, 2);
    CHECK(expected.size() == 9 * c.layout.words);
    CHECK(moves_of(*used, 2, 2) == expected);
}

TEST_CASE("replies that the next inputs narrow are those of a search, in its order", "[compile]") {
    // The robot steps within its grid; an obstacle's next cell is a next input. Where the step
    // rule ties x' and y' into one group, the enumerator filters the state's few steps by the
    // obstacle instead of searching for each move; where it does not, the obstacle joins two
    // groups and only a search will do. Either way the replies must be the valuations that
    // satisfy SYS_TRANS, in the order of a search: x' slowest, ascending.
    const bool tied = GENERATE(true, false);
    const spec s = gr1x::test::parse_ok(std::string(R"([INPUT]
ob:0...5
[OUTPUT]
x:0...5
y:0...2
[SYS_TRANS]
x' <= x + 1 & x <= x' + 1 & y' <= y + 1 & y <= y' + 1
!(y' = 1 & x' = ob')
)") + (tied ? "x' = x | y' = y\n" : ""),
                                        input_format::structuredslugs);
    const detail::compiled_spec c(s, false);
    const auto ws = c.sys_trans->make_workspace();
    std::vector<detail::interval> slots = c.domains;
    for (std::int64_t x = 0; x <= 5; ++x)
        for (std::int64_t y = 0; y <= 2; ++y) {
            std::vector<std::uint64_t> state(c.layout.words, 0);
            c.layout.store(state, 1, x);
            c.layout.store(state, 2, y);
            c.load(slots, state, 0, c.inputs);
            c.load(slots, state, 0, c.outputs);
            c.sys_trans->prepare(*ws, slots);
            for (std::int64_t ob = 0; ob <= 5; ++ob) {
                std::vector<std::uint64_t> move(c.layout.words, 0), replies;
                c.layout.store(move, 0, ob);
                c.load(slots, move, c.n, c.inputs);
                c.sys_trans->solve(*ws, slots, replies);
                c.forget(slots, c.n, c.inputs);
                std::vector<std::pair<std::int64_t, std::int64_t>> found, expected;
                for (std::size_t at = 0; at < replies.size(); at += c.layout.words) {
                    const std::span<const std::uint64_t> reply(replies.data() + at, c.layout.words);
                    found.emplace_back(c.layout.value(reply, 1), c.layout.value(reply, 2));
                }
                for (std::int64_t x2 = 0; x2 <= 5; ++x2)
                    for (std::int64_t y2 = 0; y2 <= 2; ++y2)
                        if (std::abs(x2 - x) <= 1 && std::abs(y2 - y) <= 1 && !(y2 == 1 && x2 == ob) && (!tied || x2 == x || y2 == y))
                            expected.emplace_back(x2, y2);
                INFO("x " << x << ", y " << y << ", ob' " << ob);
                CHECK(found == expected);
            }
        }
    // The two ways were taken (the replies memo is off for lack of hits only after many calls).
    CHECK((ws->filter_uses > 0) == tied);
    CHECK((ws->filter_misses > 0) != tied);
}

namespace {

// Both games have the same verdicts, and a full state wins exactly when its reduced
// counterpart (the variables `left_out` at 0) does.
void check_same_winners(const game& full, const game& reduced, const std::vector<std::uint32_t>& left_out) {
    for (init_mode mode : {init_mode::ae, init_mode::all}) {
        const solve_result a = solve(full, {.init = mode});
        const solve_result b = solve(reduced, {.init = mode});
        CHECK(a.realizable == b.realizable);
        for (node_id s = 0; s < full.num_states(); ++s) {
            std::vector<std::int64_t> v = values_of(full, s);
            for (std::uint32_t var : left_out) v[var] = 0;
            CHECK(a.winning.contains(s) == b.winning.contains(state_with(reduced, v)));
        }
    }
}

}  // namespace

TEST_CASE("variables that only goals read are left out, their goals read on the reply edges", "[compile]") {
    // `sensor` is read by the assumption alone and `wave` by a guarantee alone: both goals move
    // to the next state (GF p = GF p') and are read on the reply edges, so the states hold `room`
    // only. Moves and replies that reach the same states must then stay apart where they differ
    // in their goals.
    const std::string text = R"([INPUT]
sensor
[OUTPUT]
room:0...2
wave
[SYS_INIT]
room = 0
[ENV_TRANS]
room = 2 -> !sensor'
[SYS_TRANS]
room' = room + 1 | room' = 0
[ENV_LIVENESS]
!sensor
[SYS_LIVENESS]
room = 2
wave
)";
    const game full = compile_text(text, input_format::structuredslugs, every_variable());
    const game reduced = compile_text(text);
    CHECK(reduced.layout().stored == std::vector<bool>{false, true, false});
    REQUIRE(reduced.num_states() == 3);
    const bit_set& assumption = reduced.goals(player::env)[0];
    const bit_set& waving = reduced.goals(player::sys)[1];
    for (node_id s = 0; s < reduced.num_states(); ++s) {
        const bool last_room = reduced.value(s, 1) == 2;
        // The moves sensor' = 0 and 1 reach the same rooms, and only sensor' = 0 meets the
        // assumption; in room 2 the environment must choose sensor' = 0.
        REQUIRE(reduced.choices(s).size() == (last_room ? 1U : 2U));
        std::set<bool> assumed;
        for (node_id c : reduced.choices(s)) {
            const auto targets = reduced.replies(c);
            // Each room is reached twice, once waving (meeting the guarantee) and once not.
            CHECK(targets.size() == (last_room ? 2U : 4U));
            std::map<node_id, std::set<bool>> waves;
            std::set<bool> meets;
            for (std::uint32_t k = 0; k < targets.size(); ++k) {
                waves[targets[k]].insert(waving.contains(reduced.reply_edge(c, k)));
                meets.insert(assumption.contains(reduced.reply_edge(c, k)));
            }
            for (const auto& [target, both] : waves) CHECK(both.size() == 2);
            CHECK(meets.size() == 1);  // a move's replies all meet the assumption, or none does
            assumed.insert(*meets.begin());
        }
        CHECK(assumed.size() == reduced.choices(s).size());
    }
    check_same_winners(full, reduced, {0, 2});
}

TEST_CASE("variables whose current value no formula reads are left out of the states", "[compile]") {
    // `noise` (an input) and `log` (an output) are only ever set; `door` and `go` are read (by
    // liveness lines over the whole step, which read their current values).
    const std::string text = R"([INPUT]
door
noise
[OUTPUT]
go
log
[SYS_TRANS]
go' -> door'
log' -> noise'
[ENV_LIVENESS]
door & !door'
[SYS_LIVENESS]
go & go'
)";
    const game full = compile_text(text, input_format::structuredslugs, every_variable());
    const game reduced = compile_text(text);
    CHECK(full.num_states() == 16);
    CHECK(reduced.layout().stored == std::vector<bool>{true, false, true, false});
    CHECK(reduced.num_states() == 4);
    // Each state: the moves door' x noise' reduce to two distinct ones (noise' only decides
    // whether log' may be set, which is forgotten), each with distinct replies only.
    for (node_id s = 0; s < reduced.num_states(); ++s) {
        CHECK(reduced.choices(s).size() == 2);
        for (node_id c : reduced.choices(s)) {
            const auto r = reduced.replies(c);
            CHECK(std::set<node_id>(r.begin(), r.end()).size() == r.size());
        }
    }
    check_same_winners(full, reduced, {1, 3});
}
