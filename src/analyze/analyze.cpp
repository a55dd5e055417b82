// Algorithm 1 of Raman & Kress-Gazit for both players, on explicit games. Each check builds
// the game of a restricted copy of the spec (only the sections the check is about) and asks
// one question of it: a fixpoint (can the opponent force a deadlock? keep a goal from
// recurring?) or a cooperative question answered with strongly connected components (is
// there any run at all that keeps this player's safety and meets these goals?).

#include <gr1x/analyze.hpp>
#include <gr1x/compile.hpp>
#include <gr1x/error.hpp>
#include <gr1x/strategy.hpp>

#include "analyze/state_steps.hpp"
#include "core/memory_limit.hpp"

#include <boost/graph/strong_components.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <deque>
#include <map>
#include <string>

namespace gr1x {
namespace {

constexpr std::array<std::string_view, 8> code_names = {
    "trivial_strategy", "init_unsat", "trans_unsat", "trans_unsat_multistep",
    "goal_unsat",       "goal_trans_unsat", "safety_unrealizable", "goal_unrealizable"};

section init_of(player p) { return p == player::env ? section::env_init : section::sys_init; }
section trans_of(player p) { return p == player::env ? section::env_trans : section::sys_trans; }
section goals_of(player p) { return p == player::env ? section::env_liveness : section::sys_liveness; }

// Two-valued evaluation of a formula over a step, for the checks on single formulas.
std::int64_t evaluate(const expr_store& e, expr_id id, const valuation& now, const valuation& next) {
    const expr_node& n = e[id];
    switch (n.op) {
        case expr_op::constant: return n.value;
        case expr_op::variable: return (n.next ? next : now)[n.var];
        case expr_op::negation: return evaluate(e, n.lhs, now, next) == 0;
        case expr_op::conjunction: return evaluate(e, n.lhs, now, next) && evaluate(e, n.rhs, now, next);
        case expr_op::disjunction: return evaluate(e, n.lhs, now, next) || evaluate(e, n.rhs, now, next);
        case expr_op::exclusive_or: return (evaluate(e, n.lhs, now, next) != 0) != (evaluate(e, n.rhs, now, next) != 0);
        case expr_op::sum: return evaluate(e, n.lhs, now, next) + evaluate(e, n.rhs, now, next);
        case expr_op::equal: return evaluate(e, n.lhs, now, next) == evaluate(e, n.rhs, now, next);
        case expr_op::less: return evaluate(e, n.lhs, now, next) < evaluate(e, n.rhs, now, next);
        case expr_op::less_equal: return evaluate(e, n.lhs, now, next) <= evaluate(e, n.rhs, now, next);
    }
    return 0;
}

// Whether some step satisfies the formula, by trying every value of the (variable, next)
// pairs it reads; too many combinations count as satisfiable (no claim is made then).
bool satisfiable(const spec& s, expr_id f) {
    std::vector<std::pair<std::uint32_t, bool>> reads;
    std::vector<expr_id> stack = {f};
    while (!stack.empty()) {
        const expr_node& n = s.exprs[stack.back()];
        stack.pop_back();
        if (n.op == expr_op::variable && std::find(reads.begin(), reads.end(), std::pair(n.var, n.next)) == reads.end())
            reads.push_back({n.var, n.next});
        if (n.op != expr_op::constant && n.op != expr_op::variable) {
            stack.push_back(n.lhs);
            if (n.op != expr_op::negation) stack.push_back(n.rhs);
        }
    }
    std::uint64_t combinations = 1;
    for (const auto& [v, next] : reads)
        if ((combinations *= s.variables[v].domain_size()) > (std::uint64_t{1} << 22)) return true;
    valuation now(s.variables.size()), next(s.variables.size());
    for (std::uint64_t k = 0; k < combinations; ++k) {
        std::uint64_t rest = k;
        for (const auto& [v, is_next] : reads) {
            const std::uint64_t size = s.variables[v].domain_size();
            (is_next ? next : now)[v] = s.variables[v].low + static_cast<std::int64_t>(rest % size);
            rest /= size;
        }
        if (evaluate(s.exprs, f, now, next)) return true;
    }
    return false;
}

// Cooperative questions on a game: both players work together.
class cooperation {
public:
    /// Throws limit_error when the game and the components' bookkeeping would need more than
    /// `memory_limit` bytes.
    cooperation(const game& g, std::uint64_t memory_limit) : g_(g) {
        // Per state: its component, the search's root, discovery time and colour, its place on
        // the depth-first stack (a vertex and an edge range) and on Tarjan's stack.
        constexpr std::uint64_t bytes_per_state = 72;
        const std::uint64_t needed = g.memory_bytes() + bytes_per_state * g.num_states();
        if (needed > memory_limit)
            throw limit_error("memory limit reached: the components of a game of " + std::to_string(g.num_states()) +
                              " states need about " + std::to_string(needed >> 20) + " MiB with the game, more than " +
                              std::to_string(memory_limit >> 20) + " MiB");
        component_.resize(g.num_states());
        const boost::typed_identity_property_map<node_id> index;
        components_ = boost::strong_components(detail::state_steps{&g}, boost::make_iterator_property_map(component_.begin(), index),
                                               boost::vertex_index_map(index));
        reachable_ = reachable_from_initial();
    }

    // Some reachable step (state -> choice -> state).
    bool has_step() const {
        for (node_id s = 0; s < g_.num_states(); ++s)
            if (reachable_[s])
                for (node_id c : g_.choices(s))
                    if (!g_.replies(c).empty()) return true;
        return false;
    }

    // Some reachable step meets the goal.
    bool meets_somewhere(const bit_set& goal) const {
        bool found = false;
        for_each_reachable_edge([&](node_id, node_id, reply_id e) { found |= goal.contains(e); });
        return found;
    }

    // A run from an initial state that goes on forever and meets each of `goals` infinitely
    // often: a reachable component with an inner step, whose inner steps meet every goal. With
    // `dead_ends_count`, a run that reaches a state where the environment has no move counts
    // too (the play ends there, and the system has won it).
    bool infinite_run(const std::vector<const bit_set*>& goals, bool dead_ends_count) const {
        if (dead_ends_count)
            for (node_id s = 0; s < g_.num_states(); ++s)
                if (reachable_[s] && g_.choices(s).empty()) return true;
        std::vector<std::vector<bool>> met(components_, std::vector<bool>(goals.size(), false));
        std::vector<bool> cyclic(components_, false);
        for_each_reachable_edge([&](node_id s, node_id t, reply_id e) {
            if (component_[s] != component_[t]) return;
            cyclic[component_[s]] = true;
            for (std::size_t k = 0; k < goals.size(); ++k)
                if (goals[k]->contains(e)) met[component_[s]][k] = true;
        });
        for (std::uint32_t c = 0; c < components_; ++c)
            if (cyclic[c] && std::all_of(met[c].begin(), met[c].end(), [](bool b) { return b; })) return true;
        return false;
    }

private:
    template <class F>
    void for_each_reachable_edge(F&& f) const {
        for (node_id s = 0; s < g_.num_states(); ++s) {
            if (!reachable_[s]) continue;
            for (node_id c : g_.choices(s)) {
                const auto replies = g_.replies(c);
                for (std::uint32_t i = 0; i < replies.size(); ++i) f(s, replies[i], g_.reply_edge(c, i));
            }
        }
    }

    std::vector<bool> reachable_from_initial() const {
        std::vector<bool> seen(g_.num_states(), false);
        std::deque<node_id> queue;
        for (node_id s : g_.initial().states)
            if (!seen[s]) seen[s] = true, queue.push_back(s);
        while (!queue.empty()) {
            const node_id s = queue.front();
            queue.pop_front();
            for (node_id c : g_.choices(s))
                for (node_id t : g_.replies(c))
                    if (!seen[t]) seen[t] = true, queue.push_back(t);
        }
        return seen;
    }

    const game& g_;
    std::vector<std::uint32_t> component_;
    std::uint32_t components_ = 0;
    std::vector<bool> reachable_;
};

class analyzer {
public:
    analyzer(const spec& s, const analyze_options& o) : s_(s), o_(o) {}

    analysis run() {
        check_ = "the spec itself";
        a_.synthesizable = solve_spec(s_, o_.init).realizable;
        if (a_.synthesizable) check_trivial();
        check_player(player::sys);
        check_player(player::env);
        return std::move(a_);
    }

private:
    compile_options building() const {
        compile_options c{.max_states = o_.max_states,
                          .max_memory_bytes = o_.max_memory_bytes,
                          .threads = o_.threads,
                          .drop_unread_variables = o_.drop_unread_variables};
        if (o_.progress) c.progress = [this](const compile_progress& p) { o_.progress({check_, a_.games_solved, p}); };
        return c;
    }
    solve_options solving(init_mode mode, bool complete) const {
        return {.init = mode,
                .threads = o_.threads,
                .stop_early = !complete,
                .record_ranks = false,
                .max_memory_bytes = o_.max_memory_bytes};
    }
    game build(const spec& s) {
        ++a_.games_solved;
        if (o_.progress) o_.progress({check_, a_.games_solved, {}});
        return compile(s, building());
    }
    cooperation cooperate(const game& g) const { return cooperation(g, detail::memory_limit(o_.max_memory_bytes)); }
    solve_result solve_spec(const spec& s, init_mode mode, bool complete = false) {
        const game g = build(s);
        return solve(g, solving(mode, complete));
    }

    // The conjuncts of the given sections, in spec order.
    std::vector<conjunct_ref> refs(std::initializer_list<section> sections, std::optional<std::uint32_t> goal = std::nullopt,
                                   std::optional<section> goal_section = std::nullopt) const {
        std::vector<conjunct_ref> out;
        for (section sec : all_sections) {
            if (std::find(sections.begin(), sections.end(), sec) != sections.end())
                for (std::uint32_t k = 0; k < s_[sec].size(); ++k) out.push_back({sec, k});
            if (goal && goal_section == sec) out.push_back({sec, *goal});
        }
        return out;
    }

    // The spec with the given sections only, of `goal_owner`'s liveness section only the goals
    // listed, and with `never` a single system goal false instead of the system's goals.
    spec part(std::initializer_list<section> keep, player goal_owner = player::sys, std::vector<std::uint32_t> goals = {},
              bool never = false) const {
        spec out = restrict_spec(s_, [&](conjunct_ref r) {
            if (r.in == goals_of(goal_owner) && std::find(keep.begin(), keep.end(), r.in) != keep.end())
                return std::find(goals.begin(), goals.end(), r.index) != goals.end();
            return std::find(keep.begin(), keep.end(), r.in) != keep.end();
        });
        if (never) out[section::sys_liveness] = {conjunct{out.exprs.boolean(false), {}, "false", 0}};
        return out;
    }

    // Records a finding. `fails`, when given, re-asks the check on a smaller spec: the core is
    // then the fewest of the player's own sentences (guarantees for the system, assumptions
    // for the environment) of `base` for which it still fails.
    void add(finding_code code, player who, std::optional<std::uint32_t> goal, finding_method method, std::string message,
             std::vector<conjunct_ref> blamed, const spec* base = nullptr,
             const std::function<bool(const spec&)>& fails = {}) {
        finding f{code, who, goal, method, std::move(message), std::move(blamed), std::nullopt, std::nullopt};
        if (o_.cores && base && fails) {
            check_ = "a minimal core of sentences for " + std::string(finding_code_name(code));
            std::vector<conjunct_ref> own;
            for (section sec : {init_of(who), trans_of(who), goals_of(who)})
                for (std::uint32_t k = 0; k < (*base)[sec].size(); ++k) own.push_back({sec, k});
            f.core = to_original(*base, minimal_core(*base, own, fails));  // each test builds its games with build()
        }
        if (o_.explanations && who == player::sys &&
            (code == finding_code::safety_unrealizable || code == finding_code::goal_unrealizable)) {
            check_ = "how the environment wins";
            f.explanation = explain_system_failure(s_, o_.init, building());
        }
        a_.findings.push_back(std::move(f));
    }

    // Conjuncts of a restricted copy, named as in the analyzed spec (matched by formula and
    // place, which identify them).
    std::vector<conjunct_ref> to_original(const spec& base, const std::vector<conjunct_ref>& in) const {
        std::vector<conjunct_ref> out;
        for (const conjunct_ref& r : in) {
            const conjunct& c = base[r.in][r.index];
            for (std::uint32_t k = 0; k < s_[r.in].size(); ++k)
                if (s_[r.in][k].where.line == c.where.line && s_[r.in][k].where.file == c.where.file &&
                    s_[r.in][k].formula == c.formula) {
                    out.push_back({r.in, k});
                    break;
                }
        }
        return out;
    }

    bool unrealizable(const spec& x) { return !solve_spec(x, o_.init).realizable; }

    // No initial state is winning: the environment wins wherever the robot may start.
    bool loses_everywhere(const spec& x) {
        const game g = build(x);
        const solve_result r = solve(g, solving(o_.init, true));
        return std::none_of(g.initial().states.begin(), g.initial().states.end(), [&](node_id n) { return r.winning.contains(n); });
    }

    // What a system core must keep failing. Dropping an initial condition adds initial states,
    // which can never make an unrealizable spec realizable; so when the environment wins from
    // every initial state, the core must keep that, which keeps the initial conditions that
    // put the robot where it loses.
    std::function<bool(const spec&)> system_failure(const spec& base) {
        if (loses_everywhere(base)) return [this](const spec& x) { return loses_everywhere(x); };
        return [this](const spec& x) { return unrealizable(x); };
    }

    static std::string name(player p) { return p == player::sys ? "System" : "Environment"; }
    static std::string noun(player p) { return p == player::sys ? "system" : "environment"; }

    void check_trivial() {
        check_ = "whether the strategy is trivial";
        const game g = build(s_);
        solve_options ranked = solving(o_.init, true);
        ranked.record_ranks = true;
        const solve_result r = solve(g, ranked);
        const strategy m = extract_strategy(s_, g, r, o_.init, o_.max_memory_bytes);
        a_.trivial = std::none_of(m.nodes.begin(), m.nodes.end(), [](const strategy::node& n) { return !n.successors.empty(); });
        if (a_.trivial)
            add(finding_code::trivial_strategy, player::env, std::nullopt, finding_method::paper,
                "Automaton is trivial: the environment has no legal move, so the robot wins without ever moving. "
                "Further analysis is recommended.",
                refs({section::env_init, section::env_trans}));
    }

    // Algorithm 1 for one player; once a finding explains the player's failure, the later,
    // coarser checks of that player are skipped (as LTLMoP's analysis does).
    void check_player(player p) {
        const section init = init_of(p), trans = trans_of(p), goals = goals_of(p);
        const std::string who = name(p);

        // The player's part alone, the opponent free: is it satisfiable at all? Its game is freed
        // before a finding is added (the core search and the explanation build games of their
        // own), and so is every game below: the games analyze holds at once are what
        // --max-memory bounds, one at a time.
        const spec safety = part({init, trans});
        const auto no_run = [&](const spec& x) {
            const game g = build(x);
            std::vector<const bit_set*> all;
            for (const bit_set& goal : g.goals(p)) all.push_back(&goal);
            return !cooperate(g).infinite_run(all, p == player::sys && x[goals].empty());
        };
        enum class failure { none, no_initial_state, no_step, no_infinite_run };
        check_ = "the " + noun(p) + "'s part alone";
        const failure alone = [&] {
            const game own = build(safety);
            if (own.initial().states.empty()) return failure::no_initial_state;
            const cooperation steps = cooperate(own);
            if (!steps.has_step()) return failure::no_step;
            return steps.infinite_run({}, p == player::sys) ? failure::none : failure::no_infinite_run;
        }();
        if (alone == failure::no_initial_state) {
            add(finding_code::init_unsat, p, std::nullopt, finding_method::paper, who + " initial condition is unsatisfiable.",
                refs({init}), &safety, [&](const spec& x) { return build(x).initial().states.empty(); });
            return;
        }
        if (alone == failure::no_step) {
            add(finding_code::trans_unsat, p, std::nullopt, finding_method::paper, who + " transition relation is unsatisfiable.",
                refs({init, trans}), &safety, [&](const spec& x) { return !cooperate(build(x)).has_step(); });
            return;
        }
        if (alone == failure::no_infinite_run) {
            add(finding_code::trans_unsat_multistep, p, std::nullopt, finding_method::exact,
                who + " initial condition inconsistent with transition relation. Every play deadlocks the " +
                    (p == player::sys ? "robot" : "environment") + " within a few steps, whatever the " +
                    (p == player::sys ? "environment" : "robot") + " does (found on the explicit game; the paper's "
                    "single-step check misses it).",
                refs({init, trans}), &safety, no_run);
            return;
        }

        // Goals: unsatisfiable alone; then with the player's safety, alone and accumulated.
        bool explained = false;
        std::vector<std::uint32_t> so_far;
        for (std::uint32_t i = 0; i < s_[goals].size(); ++i) {
            if (!satisfiable(s_, s_[goals][i].formula)) {
                add(finding_code::goal_unsat, p, i, finding_method::paper,
                    who + " highlighted goal(s) unsatisfiable: " + std::to_string(i), {{goals, i}});
                explained = true;
                continue;
            }
            check_ = noun(p) + " goal " + std::to_string(i) + " with its safety";
            const spec with_goal_spec = part({init, trans, goals}, p, {i});
            const auto [met, recurs] = [&] {
                const game with_goal = build(with_goal_spec);
                const cooperation run = cooperate(with_goal);
                const bit_set& goal = with_goal.goals(p).front();
                const bool meets = run.meets_somewhere(goal);
                return std::pair(meets, meets && run.infinite_run({&goal}, false));
            }();
            so_far.push_back(i);
            if (!met) {
                add(finding_code::goal_trans_unsat, p, i, finding_method::paper,
                    who + " highlighted goal(s) inconsistent with transition relation: " + std::to_string(i),
                    refs({init, trans}, i, goals), &with_goal_spec, no_run);
                explained = true;
            } else if (!recurs) {
                add(finding_code::goal_trans_unsat, p, i, finding_method::exact,
                    who + " highlighted goal(s) inconsistent with transition relation: " + std::to_string(i) +
                        ". The goal can be met, but not again and again under the " +
                        (p == player::sys ? "robot's" : "environment's") + " safety (found on the explicit game; the "
                        "paper's single-step check misses it).",
                    refs({init, trans}, i, goals), &with_goal_spec, no_run);
                explained = true;
            } else if (!explained && so_far.size() > 1) {
                check_ = noun(p) + " goals 0 to " + std::to_string(i) + " together";
                const spec together = part({init, trans, goals}, p, so_far);
                if (no_run(together)) {
                    add(finding_code::goal_trans_unsat, p, i, finding_method::exact,
                        who + " highlighted goal(s) inconsistent with transition relation: " + std::to_string(i) +
                            ". Each goal can recur on its own, but not together with the goals before it.",
                        refs({init, trans}, i, goals), &together, no_run);
                    explained = true;
                }
            }
        }
        if (explained) return;

        if (p == player::sys)
            check_system_realizability();
        else
            check_environment_realizability();
    }

    // Deadlock first (the environment forces a safety violation), then the goals added one by one.
    void check_system_realizability() {
        check_ = "the system's safety against the environment";
        const spec safety = part({section::env_init, section::sys_init, section::env_trans, section::sys_trans});
        if (unrealizable(safety)) {
            add(finding_code::safety_unrealizable, player::sys, std::nullopt, finding_method::paper,
                "System is unrealizable because the environment can force a safety violation.",
                refs({section::sys_init, section::sys_trans}), &safety, system_failure(safety));
            return;
        }
        std::vector<std::uint32_t> goals;
        for (std::uint32_t i = 0; i < s_[section::sys_liveness].size(); ++i) {
            goals.push_back(i);
            check_ = "system goals 0 to " + std::to_string(i) + " against the environment";
            const spec first = part({section::env_init, section::sys_init, section::env_trans, section::sys_trans,
                                     section::env_liveness, section::sys_liveness},
                                    player::sys, goals);
            if (!unrealizable(first)) continue;
            add(finding_code::goal_unrealizable, player::sys, i, finding_method::paper,
                "System highlighted goal(s) unrealizable: " + std::to_string(i),
                refs({section::sys_init, section::sys_trans}, i, section::sys_liveness), &first, system_failure(first));
            return;
        }
    }

    // Can the system force a deadlock of the environment, or keep one of its goals from
    // recurring, from some initial state? Asked as a game in which the system's only goal is
    // false: it then wins exactly by blocking what the environment needs.
    void check_environment_realizability() {
        check_ = "whether the system can block the environment";
        const spec blocks_all = part({section::env_init, section::sys_init, section::env_trans, section::sys_trans},
                                     player::env, {}, true);
        const auto fails = [&](const spec& x) { return some_initial_state_wins(x); };
        if (some_initial_state_wins(blocks_all)) {
            add(finding_code::safety_unrealizable, player::env, std::nullopt, finding_method::paper,
                "Environment is unrealizable because the system can force a safety violation.", refs({section::env_trans}),
                &blocks_all, fails);
            return;
        }
        for (std::uint32_t i = 0; i < s_[section::env_liveness].size(); ++i) {
            check_ = "whether the system can keep environment goal " + std::to_string(i) + " from recurring";
            const spec blocks_i = part({section::env_init, section::sys_init, section::env_trans, section::sys_trans,
                                        section::env_liveness},
                                       player::env, {i}, true);
            if (!some_initial_state_wins(blocks_i)) continue;
            add(finding_code::goal_unrealizable, player::env, i, finding_method::exact,
                "Environment highlighted goal(s) unrealizable: " + std::to_string(i),
                refs({section::env_trans}, i, section::env_liveness), &blocks_i, fails);
        }
    }

    bool some_initial_state_wins(const spec& s) {
        const game g = build(s);
        const solve_result r = solve(g, solving(init_mode::all, true));
        return std::any_of(g.initial().states.begin(), g.initial().states.end(), [&](node_id n) { return r.winning.contains(n); });
    }

    const spec& s_;
    const analyze_options& o_;
    analysis a_;
    std::string check_;  // what the games built now are for (analyze_progress::check)
};

}  // namespace

std::string_view finding_code_name(finding_code c) { return code_names[static_cast<std::size_t>(c)]; }
std::string_view finding_method_name(finding_method m) { return m == finding_method::paper ? "paper" : "exact"; }

analysis analyze(const spec& s, const analyze_options& options) { return analyzer(s, options).run(); }

}  // namespace gr1x
