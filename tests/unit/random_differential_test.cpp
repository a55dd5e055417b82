// Differential test: the fast pipeline (parse -> compile -> solve) against the naive
// reference solver of tests/support on thousands of seeded random specs.

#include "solve/attractor.hpp"
#include "support/random_spec.hpp"
#include "support/reference_solver.hpp"

#include <gr1x/compile.hpp>
#include <gr1x/parse.hpp>
#include <gr1x/solve.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <exception>
#include <limits>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace gr1x::test {
namespace {

// A valuation as `(name=value, ...)`, in declaration order.
std::string show(const spec& sp, const std::vector<std::int64_t>& values) {
    std::string s = "(";
    for (std::size_t k = 0; k < values.size(); ++k) {
        if (k) s += ", ";
        s += sp.variables[k].name;
        s += '=';
        s += std::to_string(values[k]);
    }
    s += ')';
    return s;
}

const char* yes_no(bool b) { return b ? "true" : "false"; }

struct statistics {
    std::uint64_t specs = 0, slugsin = 0, realizable_ae = 0, realizable_all = 0;
    std::uint64_t env_deadlock = 0, sys_deadlock = 0, env_init_unsat = 0, sys_init_unsat = 0, stopped_early = 0;
    std::uint64_t total_states = 0, compiled_states = 0, nonempty_games = 0;
};

// Which variables the states of a compiled game keep: a variable whose current value no
// formula reads may be left out (it cannot influence the rest of the play) and then reads as
// its lowest value.
std::vector<bool> stored_variables(const state_layout& layout) {
    return std::vector<bool>(layout.stored.begin(), layout.stored.end());
}

// Marks the variables `id` reads, as current and as next values.
void note_reads(const expr_store& exprs, expr_id id, std::vector<bool>& current, std::vector<bool>& next) {
    const expr_node& e = exprs[id];
    if (e.op == expr_op::variable) (e.next ? next : current)[e.var] = true;
    if (e.op == expr_op::constant || e.op == expr_op::variable) return;
    note_reads(exprs, e.lhs, current, next);
    if (e.op != expr_op::negation) note_reads(exprs, e.rhs, current, next);
}

// The liveness lines the compiler moves to the next state: those that read only current values.
// GF p and GF p' hold on the same infinite plays, so their bit on a step is their value at its
// target. Per player: whether each goal moves.
std::array<std::vector<bool>, 2> moved_goals(const spec& sp) {
    const std::size_t n = sp.variables.size();
    const section liveness[2] = {section::env_liveness, section::sys_liveness};
    std::array<std::vector<bool>, 2> moved;
    for (int p = 0; p < 2; ++p)
        for (const conjunct& c : sp[liveness[p]]) {
            std::vector<bool> current(n, false), next(n, false);
            note_reads(sp.exprs, c.formula, current, next);
            moved[p].push_back(std::count(next.begin(), next.end(), true) == 0);
        }
    return moved;
}

// The compile options of the other state representation (unread variables kept or dropped).
compile_options other_representation(compile_options o) {
    o.drop_unread_variables = !o.drop_unread_variables;
    return o;
}

// Compares compiled games of one spec with the reference.
class spec_checker {
public:
    spec_checker(const random_spec& r, const spec& sp, const reference_solver& ref, const std::vector<bool>& reachable,
                 statistics& stats)
        : r_(r), sp_(sp), ref_(ref), reachable_(reachable), stats_(stats), moved_(moved_goals(sp)) {}

    std::vector<std::string> problems;

    /// Checks the structure of `g`, then its solutions: every solver configuration when
    /// `all_solves`, one solve per initial mode otherwise.
    void check(const game& g, const std::string& label, bool all_solves) {
        label_ = label;
        if (structure(g)) solves(g, all_solves);
    }

private:
    void fail(std::string what) {
        if (problems.size() < 12) problems.push_back(label_ + std::move(what));
    }
    std::string show_state(std::size_t valuation) const { return show(sp_, ref_.values(valuation)); }

    // The valuation a game state stands for: left-out variables at their lowest value.
    std::size_t project(std::size_t valuation) const {
        std::vector<std::int64_t> vals = ref_.values(valuation);
        for (std::size_t v = 0; v < vals.size(); ++v)
            if (!stored_[v]) vals[v] = sp_.variables[v].low;
        return ref_.index_of(vals);
    }

    // The compiled game is the reachable part of the reference game (up to left-out variables).
    bool structure(const game& g) {
        stored_ = stored_variables(g.layout());
        const bool all_stored = std::find(stored_.begin(), stored_.end(), false) == stored_.end();
        if (g.layout().variables.size() != sp_.variables.size()) {
            fail("the game's layout has " + std::to_string(g.layout().variables.size()) + " variables");
            return false;
        }
        ref_of_.assign(g.num_states(), 0);
        state_of_.assign(ref_.num_valuations(), no_state);
        std::vector<std::int64_t> vals(sp_.variables.size());
        for (node_id s = 0; s < g.num_states(); ++s) {
            for (std::uint32_t v = 0; v < sp_.variables.size(); ++v) vals[v] = g.value(s, v);
            std::size_t idx = 0;
            try {
                idx = ref_.index_of(vals);
            } catch (const std::out_of_range&) {
                fail("compiled state " + std::to_string(s) + " has values " + show(sp_, vals) + " outside the domains");
                return false;
            }
            if (idx != project(idx)) fail("compiled state " + show(sp_, vals) + " has a left-out variable that is not at its lowest value");
            if (state_of_[idx] != no_state) fail("two compiled states have the values " + show(sp_, vals));
            state_of_[idx] = s;
            ref_of_[s] = idx;
        }
        std::vector<bool> want(ref_.num_valuations(), false);
        for (std::size_t st = 0; st < ref_.num_valuations(); ++st)
            if (reachable_[st]) want[project(st)] = true;
        for (std::size_t st = 0; st < ref_.num_valuations(); ++st)
            if (want[st] != (state_of_[st] != no_state)) {
                fail("valuation " + show_state(st) +
                     (want[st] ? " is reachable but not in the compiled game" : " is in the compiled game but not reachable"));
                return false;
            }
        if (!problems.empty()) return false;

        // Initial states, grouped by input valuation for `ae`.
        std::vector<std::size_t> want_initial, got_initial;
        for (std::size_t st = 0; st < ref_.num_valuations(); ++st)
            if (ref_.initial(st)) want_initial.push_back(project(st));
        for (node_id s : g.initial().states) got_initial.push_back(ref_of_[s]);
        std::sort(want_initial.begin(), want_initial.end());
        std::sort(got_initial.begin(), got_initial.end());
        if (!all_stored) {
            want_initial.erase(std::unique(want_initial.begin(), want_initial.end()), want_initial.end());
            got_initial.erase(std::unique(got_initial.begin(), got_initial.end()), got_initial.end());
        }
        if (got_initial != want_initial) fail("the compiled initial states differ from ENV_INIT & SYS_INIT");
        if (all_stored) {
            std::set<std::vector<std::int64_t>> inputs;
            for (std::size_t st = 0; st < ref_.num_valuations(); ++st)
                if (ref_.env_initial(st)) {
                    std::vector<std::int64_t> x;
                    for (std::uint32_t v = 0; v < sp_.variables.size(); ++v)
                        if (sp_.variables[v].owner == player::env) x.push_back(ref_.values(st)[v]);
                    inputs.insert(x);
                }
            if (g.initial().groups() != inputs.size())
                fail("the compiled game has " + std::to_string(g.initial().groups()) + " initial groups, ENV_INIT allows " +
                     std::to_string(inputs.size()) + " input valuations");
        }

        // Moves, replies and goal edges of every state.
        if (g.goals(player::env).size() != ref_.env_goal_count() || g.goals(player::sys).size() != ref_.sys_goal_count()) {
            fail("the compiled game has " + std::to_string(g.goals(player::env).size()) + "/" +
                 std::to_string(g.goals(player::sys).size()) + " env/sys goals, the reference " +
                 std::to_string(ref_.env_goal_count()) + "/" + std::to_string(ref_.sys_goal_count()));
            return false;
        }
        using reply_key = std::vector<std::tuple<std::size_t, std::uint64_t, std::uint64_t>>;
        // Moves with the same replies are one choice node. Without left-out variables the
        // replies of a move must match one for one; with them, replies that became equal may be
        // merged.
        auto normalize = [&](std::vector<reply_key>& moves) {
            for (reply_key& k : moves) {
                std::sort(k.begin(), k.end());
                if (!all_stored) k.erase(std::unique(k.begin(), k.end()), k.end());
            }
            std::sort(moves.begin(), moves.end());
            moves.erase(std::unique(moves.begin(), moves.end()), moves.end());
        };
        for (node_id s = 0; s < g.num_states(); ++s) {
            std::vector<reply_key> got, wanted;
            for (node_id c : g.choices(s)) {
                reply_key key;
                const auto targets = g.replies(c);
                for (std::uint32_t k = 0; k < targets.size(); ++k) {
                    const reply_id e = g.reply_edge(c, k);
                    std::uint64_t env_bits = 0, sys_bits = 0;
                    for (std::size_t i = 0; i < g.goals(player::env).size(); ++i)
                        if (g.goals(player::env)[i].contains(e)) env_bits |= std::uint64_t{1} << i;
                    for (std::size_t j = 0; j < g.goals(player::sys).size(); ++j)
                        if (g.goals(player::sys)[j].contains(e)) sys_bits |= std::uint64_t{1} << j;
                    key.emplace_back(ref_of_[targets[k]], env_bits, sys_bits);
                }
                got.push_back(std::move(key));
            }
            for (const auto& m : ref_.moves(ref_of_[s])) {
                reply_key key;
                for (const auto& st : m.replies)
                    key.emplace_back(project(st.target), on_compiled_steps(0, st.env_goals, st.target),
                                     on_compiled_steps(1, st.sys_goals, st.target));
                wanted.push_back(std::move(key));
            }
            normalize(got);
            normalize(wanted);
            if (got != wanted) {
                fail("the moves of state " + show_state(ref_of_[s]) + " differ: compiled " + std::to_string(got.size()) +
                     " env moves, reference " + std::to_string(wanted.size()) + " (or their replies / goal edges differ)");
                return false;
            }
        }
        return problems.empty();
    }

    // The goal bits of a reference step to `target` with the moved goals of player p (0 env,
    // 1 sys) evaluated at the target instead.
    std::uint64_t on_compiled_steps(int p, std::uint64_t bits, std::size_t target) const {
        const auto& lines = sp_[p == 0 ? section::env_liveness : section::sys_liveness];
        const std::vector<std::int64_t>& at = ref_.values(target);
        for (std::size_t i = 0; i < lines.size(); ++i) {
            if (!moved_[p][i]) continue;
            const std::uint64_t bit = std::uint64_t{1} << i;
            bits = reference_solver::evaluate(sp_.exprs, lines[i].formula, at, at) ? bits | bit : bits & ~bit;
        }
        return bits;
    }

    void solves(const game& g, bool all_solves) {
        for (init_mode mode : {init_mode::ae, init_mode::all}) {
            const std::string m = "init=" + std::string(init_mode_name(mode)) + ": ";
            const bool want = mode == init_mode::ae ? ref_.realizable_ae() : ref_.realizable_all();
            if (all_solves) (mode == init_mode::ae ? stats_.realizable_ae : stats_.realizable_all) += want;
            const solve_result one = solve(g, {.init = mode, .threads = 1, .stop_early = false});

            // (a) the verdict
            if (one.realizable != want)
                fail(m + "threads=1 says realizable=" + yes_no(one.realizable) + ", the reference " + yes_no(want));
            if (!one.complete) fail(m + "complete=false although stop_early=false");
            if (initial_condition_holds(g, one.winning, mode) != one.realizable)
                fail(m + "initial_condition_holds disagrees with the verdict");

            // (c) the winning region: every reachable valuation has the status of its state
            for (std::size_t st = 0; st < ref_.num_valuations(); ++st) {
                if (!reachable_[st]) continue;
                const bool w = ref_.winning_state(st);
                if (one.winning.contains(state_of_[project(st)]) != w) {
                    fail(m + "state " + show_state(st) + " is " + (w ? "winning" : "losing") + " in the reference but " +
                         (w ? "losing" : "winning") + " for the solver");
                    break;
                }
            }
            bit_set outside = one.winning;  // the safe region over-approximates the winning one
            outside -= one.safe;
            if (!outside.empty()) fail(m + "a winning state lies outside the safe region");
            if (one.realizable) {
                if (one.ranks.size() != ref_.sys_goal_count())
                    fail(m + "ranks for " + std::to_string(one.ranks.size()) + " goals, expected " +
                         std::to_string(ref_.sys_goal_count()));
                for (std::size_t j = 0; j < one.ranks.size(); ++j)
                    for (node_id s = 0; s < g.num_states(); ++s)
                        if ((one.ranks[j].rank[s] != no_rank) != one.winning.contains(s)) {
                            fail(m + "goal " + std::to_string(j) + ": state " + show_state(ref_of_[s]) +
                                 (one.winning.contains(s) ? " is winning but has no rank" : " is losing but has a rank"));
                            break;
                        }
            }
            if (!all_solves) continue;

            const solve_result all = solve(g, {.init = mode, .threads = 0, .serial_below_edges = 0, .stop_early = false});
            const solve_result early =
                solve(g, {.init = mode, .threads = r_.seed % 2 == 0 ? 0U : 1U, .serial_below_edges = 0, .stop_early = true});
            if (all.realizable != want)
                fail(m + "threads=0 says realizable=" + yes_no(all.realizable) + ", the reference " + yes_no(want));
            if (!all.complete) fail(m + "complete=false although stop_early=false (threads=0)");

            // (b) the number of threads changes nothing
            if (one.winning != all.winning) fail(m + "threads=1 and threads=0 give different winning regions");
            if (one.safe != all.safe) fail(m + "threads=1 and threads=0 give different safe regions");
            if (one.ranks.size() != all.ranks.size()) {
                fail(m + "threads=1 and threads=0 give ranks for different numbers of goals");
            } else {
                for (std::size_t j = 0; j < one.ranks.size(); ++j)
                    if (one.ranks[j].rank != all.ranks[j].rank || one.ranks[j].assumption != all.ranks[j].assumption)
                        fail(m + "threads=1 and threads=0 give different ranks for goal " + std::to_string(j));
            }

            // (d) stopping early never changes the verdict, and the region only when incomplete
            stats_.stopped_early += !early.complete;
            if (early.realizable != want)
                fail(m + "stop_early=true says realizable=" + yes_no(early.realizable) + ", the reference " + yes_no(want));
            if (early.complete && early.winning != one.winning)
                fail(m + "stop_early=true completed with a different winning region");
            if (!early.complete && early.realizable) fail(m + "stop_early=true stopped early on a realizable spec");
        }
    }

    static constexpr node_id no_state = std::numeric_limits<node_id>::max();

    const random_spec& r_;
    const spec& sp_;
    const reference_solver& ref_;
    const std::vector<bool>& reachable_;
    statistics& stats_;
    std::array<std::vector<bool>, 2> moved_;  // per player, per goal: see moved_goals
    std::string label_;
    std::vector<bool> stored_;
    std::vector<std::size_t> ref_of_;  // compiled state -> the valuation it decodes to
    std::vector<node_id> state_of_;    // valuation -> compiled state (no_state: none)
};

// Everything checked for one spec; returns the problems found (empty: all agree).
std::vector<std::string> check_spec(const random_spec& r, statistics& stats) {
    std::vector<std::string> problems;
    auto fail = [&](std::string what) {
        if (problems.size() < 12) problems.push_back(std::move(what));
    };

    parse_result parsed = parse_string(r.text, r.format, "random." + std::string(format_name(r.format)));
    if (!parsed.spec) {
        for (const diagnostic& d : parsed.errors) fail("parse error (the generator wrote a bad spec?): " + to_string(d));
        return problems;
    }
    const spec& sp = *parsed.spec;

    // --- the parser read what the generator meant --------------------------------------
    if (sp.variables.size() != r.variables.size()) {
        fail("the parser found " + std::to_string(sp.variables.size()) + " variables, the generator declared " +
             std::to_string(r.variables.size()));
        return problems;
    }
    for (std::size_t v = 0; v < sp.variables.size(); ++v) {
        const variable& a = sp.variables[v];
        const random_variable& b = r.variables[v];
        if (a.name != b.name || (a.owner == player::env) != b.input || (a.type == expr_type::integer) != b.integer ||
            a.low != b.low || a.high != b.high)
            fail("variable " + std::to_string(v) + " was read as " + a.name + ":" + std::to_string(a.low) + "..." +
                 std::to_string(a.high) + ", declared as " + b.name + ":" + std::to_string(b.low) + "..." +
                 std::to_string(b.high));
    }
    if (!problems.empty()) return problems;

    reference_solver ref(sp);
    stats.total_states += ref.num_valuations();

    {
        std::mt19937_64 rng(r.seed * 7919 + 13);
        const std::size_t n = ref.num_valuations();
        for (section sec : all_sections) {
            const auto& got = sp[sec];
            const auto& want = r.sections[static_cast<std::size_t>(sec)];
            if (got.size() != want.size()) {
                fail("[" + std::string(section_name(sec)) + "] has " + std::to_string(got.size()) +
                     " conjuncts after parsing, the generator wrote " + std::to_string(want.size()) + " lines");
                continue;
            }
            for (std::size_t k = 0; k < got.size(); ++k) {
                // Every (cur, next) pair for small specs, a sample for the others.
                const bool every_pair = n <= 16;
                const std::size_t tries = every_pair ? n * n : 96;
                for (std::size_t t = 0; t < tries; ++t) {
                    const std::size_t a = every_pair ? t / n : rng() % n;
                    const std::size_t b = every_pair ? t % n : rng() % n;
                    const bool parsed_value =
                        reference_solver::evaluate(sp.exprs, got[k].formula, ref.values(a), ref.values(b)) != 0;
                    const bool meant = want[k]->evaluate(ref.values(a), ref.values(b));
                    if (parsed_value != meant) {
                        fail("[" + std::string(section_name(sec)) + "] line '" + got[k].text + "' evaluates to " +
                             yes_no(parsed_value) + " at current " + show(sp, ref.values(a)) + ", next " +
                             show(sp, ref.values(b)) + " but the generator meant " + yes_no(meant));
                        break;
                    }
                }
            }
        }
    }
    if (!problems.empty()) return problems;

    // --- coverage statistics (over the states the compiled game will hold) -----------------
    const std::vector<bool> reachable = ref.reachable();
    {
        bool env_dl = false, sys_dl = false, env_init_sat = false, sys_init_sat = false;
        for (std::size_t st = 0; st < ref.num_valuations(); ++st) {
            if (ref.env_initial(st)) env_init_sat = true;
            if (ref.initial(st)) sys_init_sat = true;
            if (!reachable[st]) continue;
            if (ref.moves(st).empty()) env_dl = true;
            for (const auto& m : ref.moves(st))
                if (m.replies.empty()) sys_dl = true;
        }
        stats.env_deadlock += env_dl;
        stats.sys_deadlock += sys_dl;
        stats.env_init_unsat += !env_init_sat;
        stats.sys_init_unsat += env_init_sat && !sys_init_sat;
    }

    spec_checker checker(r, sp, ref, reachable, stats);
    const game g = compile(sp);
    stats.compiled_states += g.num_states();
    stats.nonempty_games += g.num_states() > 0;
    checker.check(g, "", true);
    // The other state representation (all variables kept) must agree as well.
    if (checker.problems.empty()) checker.check(compile(sp, other_representation({})), "[all variables kept] ", false);
    for (std::string& p : checker.problems) problems.push_back(std::move(p));
    return problems;
}

}  // namespace

TEST_CASE("the reference solver agrees with slugs' documented semantics", "[random][reference]") {
    auto solve_text = [](const std::string& text) {
        parse_result p = parse_string(text, input_format::slugsin, "probe.slugsin");
        REQUIRE(p.spec);
        return reference_solver(*p.spec);
    };
    SECTION("an environment deadlock wins for the system, even with SYS_LIVENESS 0") {
        const auto r = solve_text("[INPUT]\na\n[OUTPUT]\nb\n[ENV_TRANS]\n0\n[SYS_LIVENESS]\n0\n");
        CHECK(r.realizable_ae());
        CHECK(r.realizable_all());
        for (std::size_t s = 0; s < r.num_valuations(); ++s) CHECK(r.winning_state(s));
    }
    SECTION("a system deadlock loses") {
        const auto r = solve_text("[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n0\n");
        CHECK_FALSE(r.realizable_ae());
        for (std::size_t s = 0; s < r.num_valuations(); ++s) CHECK_FALSE(r.winning_state(s));
    }
    SECTION("the system sees the next input (y' <-> x' is realizable)") {
        const auto r = solve_text("[INPUT]\nx\n[OUTPUT]\ny\n[SYS_TRANS]\n! ^ x' y'\n[SYS_LIVENESS]\n! ^ x y\n");
        CHECK(r.realizable_ae());
        CHECK(r.realizable_all());  // (x, !x) breaks the goal once, which GF forgives
    }
    SECTION("SYS_INIT 0: unrealizable under ae, vacuously realizable under all") {
        const auto r = solve_text("[INPUT]\na\n[OUTPUT]\nb\n[SYS_INIT]\n0\n");
        CHECK_FALSE(r.realizable_ae());
        CHECK(r.realizable_all());
    }
    SECTION("ENV_INIT 0 is vacuously realizable") {
        const auto r = solve_text("[INPUT]\na\n[OUTPUT]\nb\n[ENV_INIT]\n0\n[SYS_TRANS]\n0\n");
        CHECK(r.realizable_ae());
        CHECK(r.realizable_all());
    }
    SECTION("semantics difference: SYS_TRANS bit0 (a current-state literal)") {
        const auto r = solve_text("[OUTPUT]\nbit0\n[SYS_TRANS]\nbit0\n");
        CHECK(r.realizable_ae());
        CHECK_FALSE(r.realizable_all());
    }
    SECTION("an assumption the environment can violate forever excuses a lost guarantee") {
        // GF a -> GF 0: the system wins only by the environment giving up a forever.
        const auto r = solve_text("[INPUT]\na\n[ENV_LIVENESS]\na\n[SYS_LIVENESS]\n0\n");
        CHECK_FALSE(r.realizable_ae());
        const auto r2 = solve_text("[INPUT]\na\n[ENV_TRANS]\n! a'\n[ENV_LIVENESS]\na\n[SYS_LIVENESS]\n0\n");
        CHECK(r2.realizable_ae());
    }
    SECTION("goals over steps: GF (x' != x) against an environment that may stutter") {
        const auto r = solve_text("[INPUT]\nx\n[SYS_LIVENESS]\n^ x x'\n");
        CHECK_FALSE(r.realizable_ae());
        const auto r2 = solve_text("[INPUT]\nx\n[ENV_LIVENESS]\n^ x x'\n[SYS_LIVENESS]\n^ x x'\n");
        CHECK(r2.realizable_ae());
    }
    SECTION("too big specs are refused") {
        std::string text = "[INPUT]\n";
        for (int k = 0; k < 13; ++k) {
            text += 'v';
            text += std::to_string(k);
            text += '\n';
        }
        parse_result p = parse_string(text, input_format::slugsin, "big.slugsin");
        REQUIRE(p.spec);
        CHECK_THROWS_AS(reference_solver(*p.spec), std::invalid_argument);
    }
}

TEST_CASE("random specs: the solver agrees with the reference solver", "[random]") {
    statistics stats;
    std::uint64_t failed = 0;
    const auto started = std::chrono::steady_clock::now();
    const std::uint64_t first_seed = seed_setting("GR1X_RANDOM_FIRST_SEED", 1);
    const std::uint64_t seed_count = seed_setting("GR1X_RANDOM_SEEDS", 6000);
    for (std::uint64_t seed = first_seed; seed < first_seed + seed_count; ++seed) {
        const random_spec r = make_random_spec(seed);
        ++stats.specs;
        stats.slugsin += r.format == input_format::slugsin;
        // Reported with any failure, a crash included: the seed and the whole spec text.
        INFO(describe(r));
        std::vector<std::string> problems;
        try {
            problems = check_spec(r, stats);
        } catch (const std::exception& e) {
            problems.push_back(std::string("exception: ") + e.what());
        }
        if (problems.empty()) continue;
        ++failed;
        if (failed <= 5) {
            std::string message = "the fast pipeline disagrees with the reference on seed " + std::to_string(seed) + ":\n";
            for (const std::string& p : problems) message += "  - " + p + "\n";
            FAIL_CHECK(message);
        }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    auto pct = [&](std::uint64_t k) { return std::to_string(100.0 * static_cast<double>(k) / static_cast<double>(stats.specs)).substr(0, 5) + "%"; };
    const double ratio = static_cast<double>(stats.realizable_ae) / static_cast<double>(stats.specs);
    // Shown once with -s (or any reporter that lists successes).
    SUCCEED("random specs: " << stats.specs << " (" << stats.slugsin << " slugsin, " << stats.specs - stats.slugsin
                          << " structuredslugs) in " << seconds << " s; realizable: ae " << pct(stats.realizable_ae)
                          << ", all " << pct(stats.realizable_all) << "; reachable env deadlock " << pct(stats.env_deadlock)
                          << ", reachable sys deadlock " << pct(stats.sys_deadlock) << ", ENV_INIT unsat "
                          << pct(stats.env_init_unsat) << ", SYS_INIT unsat " << pct(stats.sys_init_unsat)
                          << "; stop_early stopped " << stats.stopped_early << " solves early; avg valuations "
                          << static_cast<double>(stats.total_states) / static_cast<double>(stats.specs)
                          << ", avg compiled states " << static_cast<double>(stats.compiled_states) / static_cast<double>(stats.specs)
                          << ", nonempty games " << pct(stats.nonempty_games)
                          << "; failing specs " << failed);
    CHECK(failed == 0);
    // The generator's mix (deterministic for these seeds): both verdicts common, and a fair
    // share of deadlocks and unsatisfiable initial conditions.
    if (stats.specs < 1000) return;  // too few seeds asked for to judge the mix
    CHECK(ratio >= 0.3);
    CHECK(ratio <= 0.7);
    CHECK(stats.env_deadlock * 10 >= stats.specs);
    CHECK(stats.sys_deadlock * 10 >= stats.specs);
    CHECK(stats.env_init_unsat * 20 >= stats.specs);
    CHECK(stats.sys_init_unsat * 20 >= stats.specs);
}

}  // namespace gr1x::test

namespace gr1x::test {

// The random specs have at most 256 valuations, so every choice has fewer than 256 replies and
// the solver's counters are one byte wide. These specs give choices up to 300 replies (two-byte
// counters) and reach the deadlock attractor, the assumption traps and, without assumptions,
// the goal attractor.
TEST_CASE("wide branching: the solver agrees with the reference solver", "[random][wide]") {
    std::mt19937_64 rng(2027);
    auto value = [&](int high) { return std::to_string(rng() % static_cast<std::uint64_t>(high + 1)); };
    for (int k = 0; k < 24; ++k) {
        const bool assumption = k % 2 == 0;
        std::string text = "[INPUT]\ne:0...2\n\n[OUTPUT]\ny:0...299\n\n[ENV_INIT]\ne = 0\n\n[SYS_INIT]\ny = 0\n\n";
        text += "[ENV_TRANS]\ne' <= e + 1\n\n[SYS_TRANS]\n";
        text += "y' != " + value(299) + " | e' = 0\n";
        text += "y = " + value(299) + " -> y' = " + value(299) + "\n";
        text += "!(y = " + value(299) + " & e' = 2)\n";
        text += "y' < " + value(299) + " | e' != 1 | y = " + value(299) + "\n";
        if (assumption) text += "\n[ENV_LIVENESS]\ne = " + value(2) + "\n";
        text += "\n[SYS_LIVENESS]\ny = " + value(299) + "\ny = " + value(299) + " | e = " + value(2) + "\n";
        INFO(text);
        parse_result p = parse_string(text, input_format::structuredslugs, "wide.structuredslugs");
        REQUIRE(p.spec);
        const reference_solver ref(*p.spec);
        const game g = compile(*p.spec, {.drop_unread_variables = false});
        CHECK(detail::counter_bytes(g) == 2);
        for (unsigned threads : {1U, 0U})
            for (init_mode mode : {init_mode::ae, init_mode::all}) {
                const solve_result r = solve(g, {.init = mode, .threads = threads, .serial_below_edges = 0, .stop_early = false});
                CHECK(r.realizable == (mode == init_mode::ae ? ref.realizable_ae() : ref.realizable_all()));
                for (node_id s = 0; s < g.num_states(); ++s) {
                    std::vector<std::int64_t> values;
                    for (std::uint32_t var = 0; var < g.layout().variables.size(); ++var) values.push_back(g.value(s, var));
                    if (r.winning.contains(s) != ref.winning(values)) {
                        FAIL_CHECK("state e=" << values[0] << " y=" << values[1] << " disagrees");
                        break;
                    }
                }
            }
    }
}

}  // namespace gr1x::test
