// solve_on_the_fly: the local safety fixpoint against the reference solver and the whole game.

#include "support/parse_helpers.hpp"
#include "support/random_spec.hpp"
#include "support/reference_solver.hpp"

#include <gr1x/compile.hpp>
#include <gr1x/error.hpp>
#include <gr1x/on_the_fly.hpp>
#include <gr1x/parse.hpp>
#include <gr1x/solve.hpp>
#include <gr1x/verify.hpp>

#include <catch2/catch.hpp>

#include <string>

namespace gr1x::test {
namespace {

spec parsed(const std::string& text) { return parse_ok(text, input_format::structuredslugs); }

}  // namespace

TEST_CASE("on the fly: only specs whose system liveness is true", "[on_the_fly]") {
    const spec live = parsed("[INPUT]\na\n[OUTPUT]\nb\n[SYS_LIVENESS]\nb\n");
    CHECK_FALSE(solve_on_the_fly(live).has_value());
    // An assumption does not matter once every guarantee is true.
    const spec assumed = parsed("[INPUT]\na\n[OUTPUT]\nb\n[ENV_LIVENESS]\na\n[SYS_LIVENESS]\n1\n");
    const auto r = solve_on_the_fly(assumed);
    REQUIRE(r.has_value());
    CHECK(r->realizable);
    CHECK(r->sys_goals == 1);
    CHECK(r->env_goals == 1);
}

TEST_CASE("on the fly: a deadlock the environment can force, and one it cannot", "[on_the_fly]") {
    // The system must answer a with b' = a'; it may not set b twice in a row.
    const std::string base = "[INPUT]\na\n[OUTPUT]\nb\n[SYS_INIT]\n!b\n[SYS_TRANS]\nb' <-> a'\n!(b & b')\n";
    const auto lost = solve_on_the_fly(parsed(base));
    REQUIRE(lost.has_value());
    CHECK_FALSE(lost->realizable);
    const auto kept = solve_on_the_fly(parsed(base + "[ENV_TRANS]\na -> !a'\n"));
    REQUIRE(kept.has_value());
    CHECK(kept->realizable);
    CHECK(kept->expanded_states <= kept->states);
}

TEST_CASE("on the fly: a realizable spec needs only a strategy's states", "[on_the_fly]") {
    // x may stay at 0 forever; every other value is reachable but never needed.
    const spec s = parsed("[OUTPUT]\nx:0...200\n[SYS_INIT]\nx = 0\n[SYS_TRANS]\nx' <= x + 1\n");
    const auto r = solve_on_the_fly(s);
    REQUIRE(r.has_value());
    CHECK(r->realizable);
    CHECK(r->expanded_states == 1);
    CHECK(compile(s).num_states() == 201);
}

TEST_CASE("on the fly: moves with the same replies share a choice", "[on_the_fly]") {
    // From y the environment may set any x' >= y, and the system must copy it: 55 moves from
    // the 10 states, but only 10 different sets of replies, one per value of x'.
    const std::string base = "[INPUT]\nx:0...9\n[OUTPUT]\ny:0...9\n[SYS_INIT]\ny = 0\n[ENV_TRANS]\nx' >= y\n"
                             "[SYS_TRANS]\ny' = x'\n";
    const auto shared = solve_on_the_fly(parsed(base));
    REQUIRE(shared.has_value());
    CHECK(shared->realizable);
    CHECK(shared->expanded_states == 10);
    CHECK(shared->choices == 10);
    CHECK(shared->edges == 55 + 10);
    const auto apart = solve_on_the_fly(parsed(base), {.compile = {.reuse_replies = false}});
    CHECK(apart->choices == 55);
    CHECK(apart->edges == 55 + 55);
    // Once y = 9 may not stay, the choice x' = 9 loses, for every state at once.
    const auto lost = solve_on_the_fly(parsed(base + "y = 9 -> y' != 9\n"));
    CHECK_FALSE(lost->realizable);
}

TEST_CASE("on the fly: a strategy keeps every variable only once the spec is known realizable", "[on_the_fly]") {
    // Nothing reads x, so checking leaves it out of the states; a strategy's nodes need it.
    const std::string base = "[INPUT]\ne\nx:0...9\n[OUTPUT]\ny\n[SYS_TRANS]\ne' -> y'\n";
    const spec stuck = parsed(base + "e' -> !y'\n");
    const auto checked = solve_on_the_fly(stuck);
    const auto whole = solve_on_the_fly(stuck, {.compile = {.drop_unread_variables = false}});
    const auto wanted = solve_on_the_fly(stuck, {.want_strategy = true});
    REQUIRE((checked && whole && wanted));
    CHECK_FALSE(wanted->realizable);
    CHECK(wanted->states == checked->states);
    CHECK(checked->states < whole->states);
    const spec fine = parsed(base);
    const auto strategy = solve_on_the_fly(fine, {.want_strategy = true});
    REQUIRE(strategy);
    REQUIRE(strategy->realizable);
    CHECK(strategy->machine.nodes.front().values.size() == 3);
    CHECK(verify(fine, strategy->machine, init_mode::ae).correct);
}

TEST_CASE("on the fly: the state limit", "[on_the_fly]") {
    // Staying is forbidden, so the system must walk the whole ring of 100 values.
    const spec s = parsed("[OUTPUT]\nx:0...99\n[SYS_INIT]\nx = 0\n[SYS_TRANS]\nx < 99 -> x' = x + 1\nx = 99 -> x' = 0\n");
    CHECK(solve_on_the_fly(s)->realizable);
    CHECK(solve_on_the_fly(s)->expanded_states == 100);
    CHECK_THROWS_AS(solve_on_the_fly(s, {.compile = {.max_states = 50}}), limit_error);
}

TEST_CASE("on the fly: the memory limit also holds while a machine is built", "[on_the_fly]") {
    // The environment counts up a chain of 50 000 values, where the system is stuck (realizable
    // without that line): the machines have a node per state, which take more memory than the
    // exploration, so some limits let the exploration finish and stop the machine.
    const std::string chain = "[INPUT]\nx:0...49999\n[OUTPUT]\ny\n[ENV_INIT]\nx = 0\n[ENV_TRANS]\n"
                              "x < 49999 -> x' = x + 1\nx = 49999 -> x' = x\n";
    for (const bool stuck : {true, false}) {
        const spec s = parsed(chain + (stuck ? "[SYS_TRANS]\nx = 49999 -> y & !y\n" : ""));
        const std::string machine = stuck ? "the counterstrategy" : "the strategy";
        INFO(machine);
        bool machine_stopped = false;
        for (std::uint64_t mib = 4; mib <= 64; mib += mib / 4) {
            try {
                const auto r = solve_on_the_fly(s, {.compile = {.max_memory_bytes = mib << 20},
                                                    .want_strategy = true,
                                                    .want_counterstrategy = true});
                CHECK(r->realizable == !stuck);
            } catch (const limit_error& e) {
                machine_stopped |= std::string(e.what()).find(machine + " needs more than") != std::string::npos;
            }
        }
        CHECK(machine_stopped);
        const auto r = solve_on_the_fly(s, {.want_strategy = true, .want_counterstrategy = true});
        CHECK((stuck ? r->counter.nodes.size() : r->machine.nodes.size()) >= 50'000);
    }
}

// The random specs of the differential test with their system liveness lines left out, so
// that each is a safety spec: both initial modes, with and without the dropped variables and
// the copied replies, against the reference solver; never more states than the game has; and
// the strategy of each realizable one, and the counterstrategy of each unrealizable one, pass
// the independent verifier.
TEST_CASE("random safety specs: on the fly agrees with the reference solver", "[random][on_the_fly]") {
    const std::uint64_t first_seed = seed_setting("GR1X_RANDOM_FIRST_SEED", 1);
    const std::uint64_t seed_count = seed_setting("GR1X_RANDOM_SEEDS", 6000);
    std::uint64_t realizable = 0, fewer_states = 0, failed = 0;
    for (std::uint64_t seed = first_seed; seed < first_seed + seed_count; ++seed) {
        const random_spec r = make_random_spec(seed);
        INFO(describe(r) << "\n(with its SYS_LIVENESS lines left out)");
        parse_result p = parse_string(r.text, r.format, "random." + std::string(format_name(r.format)));
        REQUIRE(p.spec);
        spec s = std::move(*p.spec);
        s[section::sys_liveness].clear();
        const reference_solver ref(s);
        const bool drop = seed % 2 == 0, reuse = seed % 3 != 0;
        const game g = compile(s, {.drop_unread_variables = drop});
        for (init_mode mode : {init_mode::ae, init_mode::all}) {
            const bool want = mode == init_mode::ae ? ref.realizable_ae() : ref.realizable_all();
            const auto got = solve_on_the_fly(s, {.init = mode, .compile = {.drop_unread_variables = drop, .reuse_replies = reuse}});
            const bool agrees = got.has_value() && got->realizable == want && got->states <= g.num_states();
            if (!agrees) {
                ++failed;
                if (failed <= 5)
                    FAIL_CHECK("init " << init_mode_name(mode) << ": reference " << want << ", on the fly "
                                       << (got ? std::to_string(got->realizable) + " with " + std::to_string(got->states) +
                                                     " states (the game has " + std::to_string(g.num_states()) + ")"
                                               : std::string("not applied")));
                continue;
            }
            realizable += got->realizable;
            fewer_states += got->states < g.num_states();
            const auto with = solve_on_the_fly(
                s, {.init = mode, .compile = {.reuse_replies = reuse}, .want_strategy = true, .want_counterstrategy = true});
            const verdict v = got->realizable ? verify(s, with->machine, mode) : verify(s, with->counter, mode);
            if (!v.correct) {
                ++failed;
                if (failed <= 5)
                    FAIL_CHECK("init " << init_mode_name(mode) << ": the " << (got->realizable ? "strategy" : "counterstrategy")
                                       << " is wrong: " << v.reason);
            }
        }
    }
    CHECK(failed == 0);
    // Both verdicts are common, and the exploration often stops short of the whole game.
    if (seed_count < 1000) return;
    CHECK(realizable * 5 >= seed_count);
    CHECK(realizable * 5 <= 9 * seed_count);
    CHECK(fewer_states * 10 >= seed_count);
}

}  // namespace gr1x::test
