#include "core/arena.hpp"
#include "core/memory_limit.hpp"
#include "core/release.hpp"
#include "solve/attractor.hpp"

#include <gr1x/error.hpp>
#include <gr1x/solve.hpp>

#include <tbb/info.h>

#include <algorithm>
#include <string>

namespace gr1x {
namespace {

using detail::scratch_pool;
using detail::sweep_stats;

// The environment goals that matter: an assumption that every step satisfies adds nothing to
// the disjunction over assumptions (its greatest fixpoint is contained in every other one).
std::vector<std::uint32_t> assumptions_that_matter(const game& g) {
    std::vector<std::uint32_t> out;
    const auto& env_goals = g.goals(player::env);
    for (std::uint32_t i = 0; i < env_goals.size(); ++i)
        if (env_goals[i].count() != env_goals[i].size()) out.push_back(i);
    return out;
}

// Also where nothing could run in parallel: fewer states than a level split over threads needs,
// and at most one goal and one assumption to run as tasks. Entering TBB's arena costs 1.5-2.5 ms
// on the VM of bench/README.md: example_outermost_fixed_point_unrealizability (2 928 states,
// 0.8 M edges, one goal, lost at once) took 2.1 ms to solve on 2 threads, 0.4 ms on one.
bool solved_serially(const game& g, const solve_options& o) {
    if (o.threads == 1) return true;
    if (o.serial_below_edges == 0) return false;
    return g.num_edges() < o.serial_below_edges ||
           (g.num_states() < detail::parallel_level && g.goals(player::sys).size() < 2 && assumptions_that_matter(g).size() < 2);
}

// TBB runs no more threads than cores, whatever the arena's slots.
unsigned threads_used(const solve_options& o) {
    const auto cores = static_cast<unsigned>(tbb::info::default_concurrency());
    return o.threads ? std::min(o.threads, cores) : cores;
}

class gr1_solver {
public:
    gr1_solver(const game& g, const solve_options& o)
        : g_(g), options_(o), pool_(g), assumptions_(assumptions_that_matter(g)) {
        const auto& env_goals = g.goals(player::env);
        assumptions_by_target_.resize(assumptions_.size());
        detail::for_each_index(assumptions_.size(), [&](std::size_t a) {
            assumptions_by_target_[a] = detail::by_target(g, env_goals[assumptions_[a]]);
        });
    }

    solve_result run() {
        solve_result r;
        const bool record = options_.record_counter_data;
        counter_data& counter = r.counter;
        if (record) {
            counter.removed_at.assign(g_.num_states(), no_rank);
            counter.deadlock_level.assign(g_.num_states(), no_rank);
            counter.assumptions = assumptions_;
            trap_levels_.assign(assumptions_.size(), std::vector<std::uint32_t>(g_.num_states(), no_rank));
        }
        const bit_set unsafe = detail::deadlock_losing(g_, counter.deadlock_level, *pool_.acquire(), stats_);
        if (record) unsafe.for_each([&](std::size_t s) { counter.removed_at[s] = 0; });
        bit_set z(g_.num_states(), true);
        z -= unsafe;
        r.safe = z;
        const std::size_t k = g_.goals(player::sys).size();
        // Empty rank vectors record nothing.
        r.ranks.resize(k);
        for (goal_ranks& gr : r.ranks) {
            gr.rank.assign(options_.record_ranks ? g_.num_states() : 0, no_rank);
            gr.assumption.assign(options_.record_ranks ? g_.num_states() : 0, 0);
        }
        bool lost = !initial_condition_holds(g_, z, options_.init);
        while (!(lost && options_.stop_early)) {
            ++r.outer_iterations;
            std::vector<bit_set> reach(k);
            auto goal = [&](std::size_t j) { reach[j] = least_fixpoint(j, z, r.ranks[j], record ? &counter : nullptr); };
            if (record) {
                for (std::size_t j = 0; j < k; ++j) goal(j);  // one at a time: they share trap_levels_
            } else {
                detail::for_each_task(k, goal);
            }
            bit_set next = z;
            for (const bit_set& y : reach) next &= y;
            const bool stable = next == z;
            if (record) {
                bit_set removed = z;
                removed -= next;
                removed.for_each([&](std::size_t s) { counter.removed_at[s] = r.outer_iterations; });
            }
            z = std::move(next);
            if (options_.progress) options_.progress({r.outer_iterations, z.count()});
            if (stable) break;
            lost = !initial_condition_holds(g_, z, options_.init);
        }
        r.complete = !(lost && options_.stop_early);
        r.realizable = !lost;
        r.winning = std::move(z);
        if (!r.complete || !r.realizable || !options_.record_ranks) detail::release(r.ranks);
        if (r.realizable) r.counter = {};
        std::sort(counter.blocks.begin(), counter.blocks.end());
        r.edge_visits = stats_.edge_visits.load();
        return r;
    }

private:
    // μY. ⋁_i νX. cpre((Js_j ∧ Z') ∨ Y' ∨ (¬Je_i ∧ X')), recording ranks, and when `counter`
    // is given, how the environment keeps the states of Z outside the fixpoint from goal j.
    bit_set least_fixpoint(std::size_t j, const bit_set& z, goal_ranks& out, counter_data* counter) {
        const bit_set& goal = g_.goals(player::sys)[j];
        if (assumptions_.empty()) {
            // With no assumption to wait for, the least fixpoint is the attractor to the goal.
            bit_set y = detail::goal_attractor(g_, z, goal, out.rank, *pool_.acquire(), stats_);
            std::fill(out.assumption.begin(), out.assumption.end(), 0U);
            if (counter) record_blocks(*counter, j, z, y);
            return y;
        }
        std::fill(out.rank.begin(), out.rank.end(), no_rank);
        const bool record = !out.rank.empty();
        // Choices with a reply that reaches the goal inside Z or enters Y.
        bit_set good_choice(g_.num_choices());
        std::uint64_t visits = detail::mark_goal_choices(g_, goal, z, good_choice);
        std::vector<detail::assumption_trap> traps;
        traps.reserve(assumptions_.size());
        for (std::size_t a = 0; a < assumptions_.size(); ++a)
            traps.emplace_back(g_, z, g_.goals(player::env)[assumptions_[a]], assumptions_by_target_[a], pool_);
        bit_set y(g_.num_states());
        bit_set fresh(g_.num_states());         // the states that joined Y in the last round
        bit_set turned_good(g_.num_choices());  // the choices that turned good by a reply into them
        for (std::uint32_t round = 0;; ++round) {
            bit_set open = z;
            open -= y;
            if (open.empty()) break;  // every state of Z reaches the goal
            std::vector<bit_set> x(assumptions_.size());
            detail::for_each_task(assumptions_.size(), [&](std::size_t a) {
                std::vector<std::uint32_t> none;
                x[a] = open;
                x[a] -= traps[a].update(open, fresh, turned_good, good_choice, counter ? trap_levels_[a] : none, stats_);
            });
            fresh = bit_set(g_.num_states());
            for (std::size_t a = 0; a < x.size(); ++a) {
                x[a] -= fresh;
                if (record)
                    x[a].for_each([&](std::size_t s) {
                        out.rank[s] = round;
                        out.assumption[s] = assumptions_[a];
                    });
                fresh |= x[a];
            }
            if (fresh.empty()) break;
            y |= fresh;
            turned_good = bit_set(g_.num_choices());
            visits += detail::mark_good(g_, fresh, good_choice, turned_good);
        }
        stats_.edge_visits += visits;
        // The last round added nothing: every open state is in every trap, at the levels kept.
        if (counter) record_blocks(*counter, j, z, y);
        return y;
    }

    void record_blocks(counter_data& counter, std::size_t j, const bit_set& z, const bit_set& y) const {
        bit_set outside = z;
        outside -= y;
        outside.for_each([&](std::size_t s) {
            counter.blocks.push_back(
                {static_cast<node_id>(s), static_cast<std::uint32_t>(j), static_cast<std::uint32_t>(counter.levels.size())});
            for (const std::vector<std::uint32_t>& level : trap_levels_) counter.levels.push_back(level[s]);
        });
    }

    const game& g_;
    const solve_options& options_;
    scratch_pool pool_;
    sweep_stats stats_;
    std::vector<std::uint32_t> assumptions_;  // the environment goals that matter
    std::vector<bit_set> assumptions_by_target_;  // parallel to assumptions_, in backward order
    std::vector<std::vector<std::uint32_t>> trap_levels_;  // per assumption, when recording counter data
};

}  // namespace

const counter_data::block* counter_data::find(node_id s, std::uint32_t j) const {
    auto it = std::lower_bound(blocks.begin(), blocks.end(), block{s, j, 0});
    return it != blocks.end() && it->state == s && it->goal == j ? &*it : nullptr;
}

const counter_data::block* counter_data::first(node_id s) const {
    auto it = std::lower_bound(blocks.begin(), blocks.end(), block{s, 0, 0});
    return it != blocks.end() && it->state == s ? &*it : nullptr;
}

std::string_view init_mode_name(init_mode m) { return m == init_mode::ae ? "ae" : "all"; }

bool initial_condition_holds(const game& g, const bit_set& winning, init_mode mode) {
    const initial_states& init = g.initial();
    if (mode == init_mode::all)
        return std::all_of(init.states.begin(), init.states.end(), [&](node_id s) { return winning.contains(s); });
    for (std::size_t k = 0; k < init.groups(); ++k) {
        const auto group = init.group(k);
        if (std::none_of(group.begin(), group.end(), [&](node_id s) { return winning.contains(s); })) return false;
    }
    return true;
}

std::uint64_t count_winning_initial(const game& g, const bit_set& winning) {
    const auto& states = g.initial().states;
    return static_cast<std::uint64_t>(
        std::count_if(states.begin(), states.end(), [&](node_id s) { return winning.contains(s); }));
}

std::uint64_t solve_memory_bytes(const game& g, const solve_options& options) {
    const std::uint64_t states = g.num_states(), choices = g.num_choices();
    const std::uint64_t goals = g.goals(player::sys).size();
    const std::uint64_t assumptions = assumptions_that_matter(g).size();
    const std::uint64_t counter = detail::counter_bytes(g);
    const std::uint64_t state_set = states / 8 + 8, choice_set = choices / 8 + 8;
    // A sweep's counters, and its frontier and next frontier of states.
    const std::uint64_t scratch = std::max(states, choices) * counter + 2 * sizeof(node_id) * states;
    // good and turned-good choices; open, Y, the fresh states and a set per assumption; per
    // assumption a trap with its witnesses, and the scratch of its update.
    const std::uint64_t per_goal = 2 * choice_set + (3 + assumptions) * state_set +
                                   assumptions * (state_set + states * counter) + std::max<std::uint64_t>(assumptions, 1) * scratch;
    const std::uint64_t at_once = options.record_counter_data || solved_serially(g, options)
                                      ? 1
                                      : std::min<std::uint64_t>(std::max<std::uint64_t>(goals, 1), threads_used(options));
    // Z and its next value, the safe and the winning region, and each goal's least fixpoint;
    // the assumptions in backward order; the deadlock attractor's scratch.
    std::uint64_t kept = (4 + goals) * state_set + assumptions * (g.num_replies() / 8 + 8) + scratch;
    if (options.record_ranks) kept += goals * states * 2 * sizeof(std::uint32_t);
    if (options.record_counter_data) kept += states * 2 * sizeof(std::uint32_t) + assumptions * states * sizeof(std::uint32_t);
    return kept + at_once * per_goal;
}

solve_result solve(const game& g, const solve_options& options) {
    const std::uint64_t limit = detail::memory_limit(options.max_memory_bytes);
    const std::uint64_t game_bytes = g.memory_bytes(), solver_bytes = solve_memory_bytes(g, options);
    if (game_bytes + solver_bytes > limit)
        throw limit_error("memory limit reached: solving needs about " + std::to_string(solver_bytes >> 20) +
                          " MiB beside the game's " + std::to_string(game_bytes >> 20) + " MiB, more than the limit of " +
                          std::to_string(limit >> 20) + " MiB");
    return detail::run_with(options.threads, solved_serially(g, options), [&] { return gr1_solver(g, options).run(); });
}

}  // namespace gr1x
