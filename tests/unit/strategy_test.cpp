// Strategies and counterstrategies: every extracted machine passes the independent verifier,
// and machines broken on purpose fail it for the right reason.

#include "support/game_helpers.hpp"
#include "support/random_spec.hpp"

#include <gr1x/gr1x.hpp>

#include <catch2/catch.hpp>

#include <optional>
#include <string>

using namespace gr1x;
using gr1x::test::compile_text;
using gr1x::test::parse_ok;

namespace {

struct solved {
    game g;
    solve_result r;
};

solved solve_spec(const spec& s, init_mode mode, bool drop_unread = true, bool stop_early = true) {
    compile_options o;
    o.drop_unread_variables = drop_unread;
    game g = compile(s, o);
    solve_result r = solve(g, {.init = mode, .stop_early = stop_early, .record_counter_data = true});
    return {std::move(g), std::move(r)};
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// How many broken machines of each kind the verifier rejected for the right reason; the test
// requires every kind to have been tried often enough to mean something.
struct rejections {
    std::size_t dropped_successor = 0, missing_initial = 0, flipped_output = 0;
};

// Breaks a strategy so that the verifier must object, and says what it should say.
void check_mutations(const spec& s, const strategy& m, init_mode mode, rejections& seen) {
    // A dropped successor leaves that environment input unanswered.
    for (std::size_t n = 0; n < m.nodes.size(); ++n) {
        if (m.nodes[n].successors.empty()) continue;
        strategy broken = m;
        broken.nodes[n].successors.erase(broken.nodes[n].successors.begin());
        const verdict v = verify(s, broken, mode);
        CHECK_FALSE(v.correct);
        CHECK(contains(v.reason, "no successor answers the legal input"));
        CHECK(v.node == n);
        ++seen.dropped_successor;
        break;
    }
    // An initial node left out leaves an initial condition uncovered.
    for (std::size_t n = 0; n < m.nodes.size(); ++n) {
        if (!m.nodes[n].initial) continue;
        strategy broken = m;
        broken.nodes[n].initial = false;
        // Under all, another initial node with the same values would still cover it (nodes may repeat values).
        const bool repeated = std::any_of(m.nodes.begin(), m.nodes.end(), [&](const strategy::node& o) {
            return &o != &m.nodes[n] && o.initial && o.values == m.nodes[n].values;
        });
        if (repeated || mode == init_mode::ae) break;  // under ae another output may cover the input
        const verdict v = verify(s, broken, mode);
        CHECK_FALSE(v.correct);
        CHECK(contains(v.reason, "no initial node for the initial state"));
        ++seen.missing_initial;
        break;
    }
    // A flipped output that the spec forbids after some step.
    for (std::size_t n = 0; n < m.nodes.size(); ++n)
        for (std::uint32_t t : m.nodes[n].successors)
            for (std::size_t var = 0; var < s.variables.size(); ++var) {
                if (s.variables[var].owner != player::sys || s.variables[var].type != expr_type::boolean) continue;
                strategy broken = m;
                broken.nodes[t].values[var] = 1 - broken.nodes[t].values[var];
                const verdict v = verify(s, broken, mode);
                if (v.correct || !contains(v.reason, "violates SYS_TRANS")) continue;
                ++seen.flipped_output;
                return;
            }
}

void check_mutations(const spec& s, const counterstrategy& m, init_mode mode, rejections& seen) {
    // A dropped system reply.
    for (std::size_t n = 0; n < m.nodes.size(); ++n) {
        const auto& succ = m.nodes[n].successors;
        if (m.nodes[n].deadlock || succ.empty() || m.nodes[succ.front()].deadlock) continue;
        counterstrategy broken = m;
        broken.nodes[n].successors.pop_back();
        const verdict v = verify(s, broken, mode);
        CHECK_FALSE(v.correct);
        CHECK((contains(v.reason, "is missing") || contains(v.reason, "makes no move")));
        ++seen.dropped_successor;
        break;
    }
    // No initial node at all.
    counterstrategy broken = m;
    for (auto& node : broken.nodes) node.initial = false;
    const verdict v = verify(s, broken, mode);
    CHECK_FALSE(v.correct);
    CHECK(contains(v.reason, "there is no initial node"));
    ++seen.missing_initial;
}

}  // namespace

TEST_CASE("random specs: machines verify, broken machines do not", "[strategy][random]") {
    std::size_t strategies = 0, counterstrategies = 0;
    rejections strategy_rejections, counter_rejections;
    const std::uint64_t first_seed = test::seed_setting("GR1X_RANDOM_FIRST_SEED", 1);
    const std::uint64_t seed_count = test::seed_setting("GR1X_RANDOM_SEEDS", 1500);
    for (std::uint64_t seed = first_seed; seed < first_seed + seed_count; ++seed) {
        const test::random_spec r = test::make_random_spec(seed);
        const spec s = parse_ok(r.text, r.format);
        for (init_mode mode : {init_mode::ae, init_mode::all}) {
            INFO("seed " << seed << ", init " << init_mode_name(mode) << "\n" << r.text);
            const solved x = solve_spec(s, mode, seed % 2 == 0, seed % 3 == 0);
            auto check = [&](const auto& m, rejections& seen, std::size_t& count) {
                const verdict v = verify(s, m, mode);
                INFO(v.reason);
                REQUIRE(v.correct);
                CHECK(m.nodes.size() <= m.nodes_before_reduction);
                if (seed % 5 == 0) check_mutations(s, m, mode, seen);
                ++count;
            };
            if (x.r.realizable)
                check(extract_strategy(s, x.g, x.r, mode), strategy_rejections, strategies);
            else
                check(extract_counterstrategy(s, x.g, x.r, mode), counter_rejections, counterstrategies);
        }
    }
    // Both kinds must be well represented for the test to mean something: at least these
    // shares of 1500 seeds.
    if (seed_count < 1500) return;
    auto often = [&](std::size_t count, std::uint64_t per_1500) { return count * 1500 > per_1500 * seed_count; };
    CHECK(often(strategies, 800));
    CHECK(often(counterstrategies, 800));
    CHECK(often(strategy_rejections.dropped_successor, 50));
    CHECK(often(strategy_rejections.missing_initial, 20));
    CHECK(often(strategy_rejections.flipped_output, 20));
    CHECK(often(counter_rejections.dropped_successor, 20));
    CHECK(often(counter_rejections.missing_initial, 50));
}

TEST_CASE("machines stop with limit_error once they would not fit the memory limit", "[strategy]") {
    // The system copies the environment's number, 1 000 values: the strategy has a node per
    // value with a successor per value (a million successors) on a game of one state (the
    // numbers are read by no formula). The environment avoids e = 1 forever, which the system's
    // goal needs, whatever of its 1 000 replies the system picks: as large a counterstrategy.
    const std::string copy = "[INPUT]\ne:0...999\n[OUTPUT]\ny:0...999\n[ENV_INIT]\ne = 0\n[SYS_INIT]\ny = 0\n[SYS_TRANS]\ny' = e'\n";
    const spec realizable = parse_ok(copy, input_format::structuredslugs);
    const solved win = solve_spec(realizable, init_mode::ae);
    const solve_result ranked = solve(win.g, {.init = init_mode::ae});
    CHECK_THROWS_AS(extract_strategy(realizable, win.g, ranked, init_mode::ae, 4 << 20), limit_error);
    CHECK(extract_strategy(realizable, win.g, ranked, init_mode::ae, 64 << 20).nodes_before_reduction == 1000);

    const std::string avoid = "[INPUT]\ne:0...999\n[OUTPUT]\ny:0...999\n[ENV_INIT]\ne = 0\n[SYS_INIT]\ny = 0\n[SYS_LIVENESS]\ne = 1\n";
    const spec unrealizable = parse_ok(avoid, input_format::structuredslugs);
    const solved lose = solve_spec(unrealizable, init_mode::ae);
    REQUIRE_FALSE(lose.r.realizable);
    CHECK_THROWS_AS(extract_counterstrategy(unrealizable, lose.g, lose.r, init_mode::ae, 4 << 20), limit_error);
    CHECK(extract_counterstrategy(unrealizable, lose.g, lose.r, init_mode::ae, 64 << 20).nodes_before_reduction >= 1000);
}

TEST_CASE("machines read back from JSON are the machines written", "[strategy]") {
    const spec s = parse_ok("[INPUT]\nreq\n[OUTPUT]\ngrant\nn:0...2\n[SYS_TRANS]\ngrant' <-> req'\n[SYS_LIVENESS]\nreq -> grant\n",
                            input_format::structuredslugs);
    const solved x = solve_spec(s, init_mode::all);
    REQUIRE(x.r.realizable);
    // Written, read back and written again, a machine gives the same text.
    auto round_trip = [](const auto& m, const spec& of) {
        const std::string text = write(m, machine_format::json);
        const machine_file back = read_machine_json(text, of);
        REQUIRE(back.error.empty());
        const auto& again = std::get<std::decay_t<decltype(m)>>(back.machine);
        CHECK(again.init == m.init);
        CHECK(write(again, machine_format::json) == text);
        return text;
    };
    const std::string text = round_trip(extract_strategy(s, x.g, x.r, init_mode::all), s);
    CHECK(write(extract_strategy(s, x.g, x.r, init_mode::all), machine_format::json) == text);  // reproducible

    const spec u = parse_ok("[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\nb' <-> a\n[SYS_LIVENESS]\nb & a'\n", input_format::structuredslugs);
    const solved y = solve_spec(u, init_mode::ae);
    REQUIRE_FALSE(y.r.realizable);
    round_trip(extract_counterstrategy(u, y.g, y.r, init_mode::ae), u);
    CHECK(read_machine_json("{\"type\": \"pizza\"}", u).error.find("neither") != std::string::npos);
    CHECK(read_machine_json("not json", u).syntax_error);
    CHECK_FALSE(read_machine_json(text, u).error.empty());  // another spec's variables
}

TEST_CASE("the request/grant strategy in every format", "[strategy][formats]") {
    // req is free; the system must answer grant' <-> req'; GF(req -> grant). Under all every
    // initial state is a node: (req, grant) in {0,1}^2.
    const spec s = parse_ok("[INPUT]\nreq\n[OUTPUT]\ngrant\n[SYS_TRANS]\ngrant' <-> req'\n[SYS_LIVENESS]\nreq -> grant\n",
                            input_format::structuredslugs);
    const solved x = solve_spec(s, init_mode::all);
    const strategy m = extract_strategy(s, x.g, x.r, init_mode::all);
    // Four initial nodes; from each, req' = 0 leads to (0,0) and req' = 1 to (1,1). No
    // transition reads the current req or grant, so the goal is read on the next state (GF p =
    // GF p'): every step meets it, and even (1,0), which misses it, has rank 0.
    CHECK(write(m, machine_format::aut) ==
          "State 0 with rank 0 -> <req:0, grant:0>\n\tWith successors : 0, 3\n"
          "State 1 with rank 0 -> <req:0, grant:1>\n\tWith successors : 0, 3\n"
          "State 2 with rank 0 -> <req:1, grant:0>\n\tWith successors : 0, 3\n"
          "State 3 with rank 0 -> <req:1, grant:1>\n\tWith successors : 0, 3\n");
    const std::string slugs = write(m, machine_format::slugs_json);
    CHECK(contains(slugs, "\"variables\": [\n  \"req\",\n  \"grant\"\n ]"));
    CHECK(contains(slugs, "\"3\": {\n   \"rank\": 0,\n   \"state\": [\n    1,\n    1\n   ],\n   \"trans\": [\n    0,\n    3\n   ]"));
    const std::string gr1c = write(m, machine_format::gr1c_json);
    CHECK(contains(gr1c, "\"ENV\": [\n  {\n   \"req\": \"boolean\"\n  }\n ]"));
    CHECK(contains(gr1c, "\"mode\": 0"));
    CHECK(contains(gr1c, "\"trans\": [\n    \"0\",\n    \"3\"\n   ]"));
    const std::string dot = write(m, machine_format::dot);
    CHECK(contains(dot, "3 [label=\"3\\ngoal 0, rank 0\\nreq, grant\"];"));
    CHECK(contains(dot, "\"\" -> 0;"));
    CHECK(contains(dot, "3 -> 0;"));
    CHECK(contains(dot, "2 [label=\"2\\ngoal 0, rank 0\\nreq\"];"));
    CHECK(contains(dot, "0 [label=\"0\\ngoal 0, rank 0\"];"));  // nothing true, no valuation line
    CHECK(m.nodes_before_reduction == 4);
    CHECK(verify(s, m, init_mode::all).correct);
}

TEST_CASE("integers appear as slugs' bits in slugs-json", "[strategy][formats]") {
    const spec s = parse_ok("[OUTPUT]\nc:2...5\n[SYS_INIT]\nc = 4\n[SYS_TRANS]\nc' = c\n", input_format::structuredslugs);
    const solved x = solve_spec(s, init_mode::ae);
    const strategy m = extract_strategy(s, x.g, x.r, init_mode::ae);
    const std::string slugs = write(m, machine_format::slugs_json);
    CHECK(contains(slugs, "\"c@0.2.5\",\n  \"c@1\""));
    CHECK(contains(slugs, "\"state\": [\n    0,\n    1\n   ]"));  // 4 - 2 = 2 = bits (0, 1)
}

TEST_CASE("a counterstrategy shows deadlocks and what the environment serves", "[strategy][formats]") {
    // The environment may raise `a`; the system must then answer `b'`, which SYS_TRANS forbids
    // while `a` holds: raising `a` deadlocks the system.
    const spec s = parse_ok("[INPUT]\na\n[OUTPUT]\nb\n[ENV_INIT]\n!a\n[SYS_TRANS]\na' -> b'\na -> !b'\n", input_format::structuredslugs);
    const solved x = solve_spec(s, init_mode::ae);
    REQUIRE_FALSE(x.r.realizable);
    const counterstrategy c = extract_counterstrategy(s, x.g, x.r, init_mode::ae);
    REQUIRE(verify(s, c, init_mode::ae).correct);
    const std::string aut = write(c, machine_format::aut);
    CHECK(contains(aut, "With no successors."));
    CHECK(contains(aut, "rank (-1,-1) -> <a:"));
    const std::string json = write(c, machine_format::json);
    CHECK(contains(json, "\"deadlock\": true"));
    const std::string dot = write(c, machine_format::dot);
    CHECK(contains(dot, "shape=box, label=\"3\\ndeadlock\\na\""));
    CHECK(contains(dot, "2 [label=\"2\\nforcing a deadlock\\na, b\"];"));
    CHECK_THROWS_AS(write(c, machine_format::slugs_json), usage_error);
}
