#include "compile/successors.hpp"
#include "core/memory_limit.hpp"
#include "strategy/full_valuations.hpp"

#include <gr1x/error.hpp>
#include <gr1x/on_the_fly.hpp>
#include <gr1x/stepper.hpp>

#include <algorithm>
#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace gr1x {
namespace {

using detail::successors;

bool only_true_guarantees(const detail::compiled_spec& c) {
    return std::all_of(c.goals[1].begin(), c.goals[1].end(), [](const detail::goal_program& g) {
        return g.kind == detail::goal_program::reads::nothing && g.code.is_constant(true);
    });
}

// The local fixpoint (see on_the_fly.hpp). The initial condition is one more node, the root,
// with the shape of a state: its "choices" are the groups of initial states (`ae`: every group
// needs one winning state) or each initial state alone (`all`). Choices are numbered with the
// root's first, then successors' choices. States may share a choice (successors.hpp): each
// choice keeps its owners, and loses them all when its replies all lose.
class local_safety {
public:
    local_safety(successors& succ, const on_the_fly_options& o)
        : succ_(succ), options_(o), memory_limit_(detail::memory_limit(o.compile.max_memory_bytes)) {
        const initial_states& init = succ.initial();
        if (o.init == init_mode::ae) {
            for (std::size_t k = 0; k < init.groups(); ++k) root_choices_.push_back(init.group(k));
        } else {
            for (std::size_t k = 0; k < init.states.size(); ++k) root_choices_.push_back(std::span(init.states).subspan(k, 1));
        }
        grow_choices();
    }

    bool run() {
        grow_to(succ_.discovered());
        for (std::uint32_t k = 0; k < root_choices_.size() && !root_lost_; ++k) own(k, root);
        while (!root_lost_) {
            propagate_losses();
            if (root_lost_ || pending_.empty()) break;
            const node_id s = pending_.back();
            pending_.pop_back();
            if (!relied_on(s)) {
                status_[s] = discovered;  // a choice may come back to it
                continue;
            }
            expand(s);
        }
        report_progress(true);
        return !root_lost_;
    }

    // The strategy of a realizable run: the states relied on, from the root, each answering a
    // move with the reply it relied on.
    strategy machine(const spec& sp) const {
        const state_layout& layout = succ_.compiled().layout;
        strategy m;
        m.variables = sp.variables;
        m.init = options_.init;
        std::vector<std::uint32_t> node_of(status_.size(), none);
        std::vector<node_id> state_of;
        auto node = [&](std::uint32_t k) {
            const node_id t = relied(k);
            if (t == none) throw internal_error("a choice of the strategy relies on no reply");
            if (node_of[t] == none) {
                node_of[t] = static_cast<std::uint32_t>(state_of.size());
                state_of.push_back(t);
            }
            return node_of[t];
        };
        std::vector<std::uint32_t> initial;
        for (std::uint32_t k = 0; k < root_choices_.size(); ++k) initial.push_back(node(k));
        std::uint64_t machine_bytes = 4 * node_of.size();
        for (std::size_t n = 0; n < state_of.size(); ++n) {
            strategy::node out;
            out.values = detail::values_of(layout, succ_.state(state_of[n]));
            for (const std::uint32_t c : choices_of(state_of[n])) out.successors.push_back(node(static_cast<std::uint32_t>(root_choices_.size()) + c));
            machine_bytes += node_bytes(out) + 4;
            m.nodes.push_back(std::move(out));
            if (n % 1024 == 0) check_memory(machine_bytes, "the strategy");
        }
        for (std::uint32_t n : initial) m.nodes[n].initial = true;
        m.nodes_before_reduction = m.nodes.size();
        return m;
    }

    // The counterstrategy of an unrealizable run, over full valuations: the stepper lists each
    // node's moves with every variable, and a valuation is looked up as the explored state it
    // projects to (the states may leave out variables no transition reads, as in the game).
    // Every node projects to a lost state and makes the move, of those whose replies all lost,
    // nearest to a deadlock (deadlock_levels()).
    counterstrategy counter_machine(const spec& sp) const {
        const std::vector<std::uint32_t> level = deadlock_levels();
        std::uint64_t machine_bytes = 4 * level.size();
        stepper steps(sp);
        const std::uint32_t w = steps.words();
        counterstrategy m;
        m.variables = sp.variables;
        m.init = options_.init;
        detail::state_table nodes(w);  // the valuations of the nodes that are not deadlocks
        std::vector<std::uint32_t> valuation_of;  // per node: its index in `nodes`, or none for a deadlock
        std::map<detail::packed, std::uint32_t> deadlock_of;  // by the inputs no reply answers
        auto add = [&](std::span<const std::uint64_t> values, bool is_deadlock, std::uint32_t valuation) {
            valuation_of.push_back(valuation);
            m.nodes.push_back({detail::values_of(steps.layout(), values), false, is_deadlock, no_goal, no_goal, {}});
            machine_bytes += node_bytes(m.nodes.back()) + 8;
            return static_cast<std::uint32_t>(m.nodes.size() - 1);
        };
        std::vector<std::uint32_t> node_of;  // per valuation in `nodes`
        auto node = [&](std::span<const std::uint64_t> full) {
            const std::uint32_t v = nodes.insert(full, detail::hash_state(full));
            if (v == node_of.size()) node_of.push_back(add(full, false, v));
            return node_of[v];
        };
        auto deadlock = [&](const detail::packed& inputs) {
            const auto [it, fresh] = deadlock_of.try_emplace(inputs, static_cast<std::uint32_t>(m.nodes.size()));
            if (fresh) add(inputs, true, none);
            return it->second;
        };
        const std::vector<std::uint64_t>& stored = succ_.compiled().stored_mask;
        detail::packed projected(w);
        auto level_of = [&](std::span<const std::uint64_t> full) {
            for (std::uint32_t k = 0; k < w; ++k) projected[k] = full[k] & stored[k];
            const std::uint32_t t = succ_.find(projected);
            return t != detail::state_table::absent ? level[t] : none;
        };

        std::vector<std::uint32_t> initial;
        for (const stepper::initial_group& group : steps.initial_groups()) {
            const std::size_t count = group.states.size() / w;
            bool all_lost = true;
            for (std::size_t i = 0; i < count && all_lost; ++i) all_lost = level_of(detail::item(group.states, i, w)) != none;
            if (options_.init == init_mode::ae && !all_lost) continue;
            if (options_.init == init_mode::ae && count == 0) {  // no initial output at all: the system is stuck at once
                initial.push_back(deadlock(group.inputs));
                break;
            }
            for (std::size_t i = 0; i < count; ++i)
                if (const auto state = detail::item(group.states, i, w); level_of(state) != none) initial.push_back(node(state));
            if (options_.init == init_mode::ae) break;  // one input whose every initial state loses
        }
        if (initial.empty()) throw internal_error("no initial condition shown to lose for the counterstrategy");

        for (std::size_t n = 0; n < m.nodes.size(); ++n) {
            if (valuation_of[n] == none) continue;
            const detail::packed here(nodes.state(valuation_of[n]).begin(), nodes.state(valuation_of[n]).end());
            const std::uint32_t level_here = level_of(here);
            const std::vector<stepper::move> moves = steps.moves(here);
            // Of the moves whose replies all lost, the one nearest to a deadlock.
            std::uint32_t best_level = none;
            auto chosen = moves.end();
            for (auto mv = moves.begin(); mv != moves.end() && best_level != 0; ++mv) {
                std::uint32_t l = 0;  // the farthest reply's level
                for (std::size_t r = 0; r < mv->replies.size() / w && l != none; ++r) l = std::max(l, level_of(detail::item(mv->replies, r, w)));
                if (l < best_level) best_level = l, chosen = mv;
            }
            if (chosen == moves.end() || best_level >= level_here) throw internal_error("no move keeps a lost state losing");
            std::vector<std::uint32_t> successors;
            if (chosen->replies.empty()) successors.push_back(deadlock(chosen->inputs));
            for (std::size_t r = 0; r < chosen->replies.size() / w; ++r) successors.push_back(node(detail::item(chosen->replies, r, w)));
            machine_bytes += 4 * successors.capacity();
            m.nodes[n].successors = std::move(successors);
            if (n % 1024 == 0) check_memory(machine_bytes + nodes.memory_bytes(), "the counterstrategy");
        }
        for (std::uint32_t n : initial) m.nodes[n].initial = true;
        m.nodes_before_reduction = m.nodes.size();
        return m;
    }

    std::uint64_t expanded() const { return expanded_; }
    std::uint64_t reply_visits() const { return reply_visits_; }

private:
    // Per state, how many moves the environment needs at most to deadlock the system, playing
    // only the choices of lost states whose replies all lost (none for other states): an
    // attractor over the explored part. The order in which states lost bounds it too, but the
    // depth-first search makes that order far deeper than needed.
    std::vector<std::uint32_t> deadlock_levels() const {
        std::vector<std::uint32_t> level(status_.size(), none);
        std::vector<std::uint32_t> waiting(succ_.choices(), none);  // per usable choice: replies without a level
        std::vector<std::uint32_t> first_user(status_.size() + 1, 0), users;  // per state: the choices it is a reply of
        std::vector<std::uint32_t> first_owner(succ_.choices() + 1, 0), owners;  // per choice: the lost states it is of
        std::vector<node_id> frontier;
        auto each_usable_choice = [&](auto&& f) {
            for (node_id s = 0; s < status_.size(); ++s) {
                if (status_[s] != lost) continue;
                for (const std::uint32_t c : choices_of(s)) {
                    const std::span<const node_id> replies = succ_.replies(c);
                    if (std::all_of(replies.begin(), replies.end(), [&](node_id t) { return status_[t] == lost; })) f(s, c, replies);
                }
            }
        };
        // Counts, then fills, each usable choice's owners and (once per choice) its replies' users.
        auto fill_lists = [&](auto&& add_owner, auto&& add_user) {
            each_usable_choice([&](node_id s, std::uint32_t c, std::span<const node_id> replies) {
                add_owner(s, c);
                if (waiting[c] != none) return;
                waiting[c] = static_cast<std::uint32_t>(replies.size());
                for (const node_id t : replies) add_user(t, c);
            });
        };
        fill_lists([&](node_id, std::uint32_t c) { ++first_owner[c + 1]; }, [&](node_id t, std::uint32_t) { ++first_user[t + 1]; });
        for (std::size_t t = 0; t < status_.size(); ++t) first_user[t + 1] += first_user[t];
        for (std::size_t c = 0; c < waiting.size(); ++c) first_owner[c + 1] += first_owner[c];
        check_memory(4 * (level.size() + waiting.size() + 2 * (first_user.size() + first_owner.size()) + first_user.back() +
                          first_owner.back()),
                     "the counterstrategy");
        users.resize(first_user.back());
        owners.resize(first_owner.back());
        std::vector<std::uint32_t> user_fill(first_user.begin(), first_user.end() - 1);
        std::vector<std::uint32_t> owner_fill(first_owner.begin(), first_owner.end() - 1);
        std::fill(waiting.begin(), waiting.end(), none);
        fill_lists([&](node_id s, std::uint32_t c) { owners[owner_fill[c]++] = s; },
                   [&](node_id t, std::uint32_t c) { users[user_fill[t]++] = c; });
        auto reach = [&](std::uint32_t c, std::uint32_t l) {  // choice c's replies all have levels below l
            for (std::uint32_t o = first_owner[c]; o < first_owner[c + 1]; ++o) {
                if (level[owners[o]] != none) continue;
                level[owners[o]] = l;
                frontier.push_back(owners[o]);
            }
        };
        for (std::uint32_t c = 0; c < waiting.size(); ++c)
            if (waiting[c] == 0) reach(c, 1);
        for (std::size_t i = 0; i < frontier.size(); ++i) {  // breadth first: levels never decrease
            const node_id t = frontier[i];
            for (std::uint32_t u = first_user[t]; u < first_user[t + 1]; ++u)
                if (--waiting[users[u]] == 0) reach(users[u], level[t] + 1);
        }
        return level;
    }

    // discovered: assumed winning, not expanded, relied on by no choice; pending: relied on,
    // waiting in pending_; expanded: winning as far as is known; lost: shown to lose.
    enum status_code : std::uint8_t { discovered, pending, expanded_state, lost };
    static constexpr node_id root = ~node_id{0};
    static constexpr std::uint32_t none = ~std::uint32_t{0};

    struct link {
        std::uint32_t item;  // a choice (dependents) or a state (owners)
        std::uint32_t next;  // the next link of the same list, or none
    };
    // witness_ of a choice not yet relied on, and of one whose replies all lost.
    static constexpr std::uint32_t unrelied = none, lost_choice = none - 1;

    std::span<const node_id> replies_of(std::uint32_t k) const {
        return k < root_choices_.size() ? root_choices_[k] : succ_.replies(k - static_cast<std::uint32_t>(root_choices_.size()));
    }
    bool is_lost(node_id s) const { return s == root ? root_lost_ : status_[s] == lost; }
    // The reply choice k relies on, or none.
    node_id relied(std::uint32_t k) const { return witness_[k] < lost_choice ? replies_of(k)[witness_[k]] : none; }

    // Whether some owner of choice k is not known to lose. Drops the lost owners at the front of
    // its list, so that each is passed over once.
    bool live(std::uint32_t k) {
        std::uint32_t& o = first_owner_[k];
        while (o != none && is_lost(owners_[o].item)) o = owners_[o].next;
        return o != none;
    }

    std::span<const std::uint32_t> choices_of(node_id s) const {
        const auto [first, last] = choices_of_[s];
        return std::span(state_choices_).subspan(first, last - first);
    }

    void grow_to(std::uint32_t states) {
        if (status_.size() >= states) return;
        status_.resize(states, discovered);
        first_dependent_.resize(states, none);
        if (options_.want_strategy || options_.want_counterstrategy) choices_of_.resize(states);
    }

    void grow_choices() {
        const std::size_t count = root_choices_.size() + succ_.choices();
        first_owner_.resize(count, none);
        witness_.resize(count, unrelied);
    }

    void expand(node_id s) {
        const std::span<const std::uint32_t> choices = succ_.expand(s);
        ++expanded_;
        if (options_.want_strategy || options_.want_counterstrategy) {
            const auto first = static_cast<std::uint32_t>(state_choices_.size());
            state_choices_.insert(state_choices_.end(), choices.begin(), choices.end());
            choices_of_[s] = {first, static_cast<std::uint32_t>(state_choices_.size())};
        }
        status_[s] = expanded_state;
        grow_to(succ_.discovered());
        grow_choices();
        for (std::size_t i = 0; i < choices.size() && status_[s] != lost; ++i)
            own(static_cast<std::uint32_t>(root_choices_.size()) + choices[i], s);
        // Every time: one state of cinderella_stepmother_n6c2_13_by_6 adds about 12 000 edges.
        check_memory();
        report_progress(false);
    }

    // Makes s an owner of choice k: s loses if k has lost; else k relies on a reply again if it
    // has none yet or its reply lost while k had no owner left, and that reply is to be
    // expanded if it was put back while nothing relied on it.
    void own(std::uint32_t k, node_id s) {
        owners_.push_back({s, first_owner_[k]});
        first_owner_[k] = static_cast<std::uint32_t>(owners_.size() - 1);
        if (witness_[k] == lost_choice) {
            lose(s);
            return;
        }
        const node_id t = relied(k);
        if (t == none || status_[t] == lost)
            rely(k);
        else
            make_pending(t);
    }

    // Puts a state relied on into pending_ unless it is there, expanded or lost.
    void make_pending(node_id t) {
        if (status_[t] != discovered) return;
        status_[t] = pending;
        pending_.push_back(t);
    }

    // Lets choice k rely on a reply not known to lose, preferring one into an expanded state,
    // then one already pending (either adds no work); its owners lose when there is none.
    void rely(std::uint32_t k) {
        const std::span<const node_id> replies = replies_of(k);
        std::uint32_t best = none;
        for (std::uint32_t i = 0; i < replies.size(); ++i) {
            ++reply_visits_;
            const status_code st = static_cast<status_code>(status_[replies[i]]);
            if (st == lost) continue;
            if (best == none || st > status_[replies[best]]) best = i;
            if (st == expanded_state) break;
        }
        if (best == none) {
            witness_[k] = lost_choice;
            for (std::uint32_t o = first_owner_[k]; o != none; o = owners_[o].next)
                if (!is_lost(owners_[o].item)) lose(owners_[o].item);
            return;
        }
        witness_[k] = best;
        const node_id t = replies[best];
        dependents_.push_back({k, first_dependent_[t]});
        first_dependent_[t] = static_cast<std::uint32_t>(dependents_.size() - 1);
        make_pending(t);
    }

    void lose(node_id s) {
        if (s == root) {
            root_lost_ = true;
            return;
        }
        status_[s] = lost;
        losses_.push_back(s);
    }

    // Each choice with an owner left that relied on a state that lost relies on another reply.
    // A choice without one keeps its reply, until own() gives it an owner again.
    void propagate_losses() {
        while (!losses_.empty() && !root_lost_) {
            const node_id t = losses_.back();
            losses_.pop_back();
            for (std::uint32_t d = first_dependent_[t]; d != none && !root_lost_; d = dependents_[d].next) {
                const std::uint32_t k = dependents_[d].item;
                // Entries of choices that have moved on since stay behind in the lists.
                if (relied(k) == t && live(k)) rely(k);
            }
        }
    }

    bool relied_on(node_id t) {
        for (std::uint32_t d = first_dependent_[t]; d != none; d = dependents_[d].next) {
            const std::uint32_t k = dependents_[d].item;
            if (relied(k) == t && live(k)) return true;
        }
        return false;
    }

    std::uint64_t memory_bytes() const {
        return succ_.memory_bytes() + status_.capacity() +
               4 * (first_dependent_.capacity() + first_owner_.capacity() + witness_.capacity() + pending_.capacity() +
                    state_choices_.capacity()) +
               8 * (dependents_.capacity() + owners_.capacity() + choices_of_.capacity());
    }

    // `beside`: what a machine being built takes besides the exploration (`what`).
    void check_memory(std::uint64_t beside = 0, const char* what = "exploring") const {
        if (memory_bytes() + beside > memory_limit_)
            throw limit_error(std::string("memory limit reached: ") + what + " needs more than " +
                              std::to_string(memory_limit_ >> 20) + " MiB; " + std::to_string(succ_.discovered()) +
                              " states discovered, " + std::to_string(expanded_) + " expanded");
    }

    // What a machine's node takes: the node, its values and its successors. Writing the
    // machine out is not counted, as for the whole game's machines.
    template <class Node>
    static std::uint64_t node_bytes(const Node& n) {
        return sizeof(Node) + 8 * n.values.capacity() + 4 * n.successors.capacity();
    }

    void report_progress(bool force) {
        if (!options_.compile.progress) return;
        const auto now = std::chrono::steady_clock::now();
        if (!force && now - last_progress_ < std::chrono::milliseconds(250)) return;
        last_progress_ = now;
        options_.compile.progress({succ_.discovered(), expanded_, succ_.moves() + succ_.stored_replies()});
    }

    successors& succ_;
    const on_the_fly_options& options_;
    std::uint64_t memory_limit_;
    std::vector<std::span<const node_id>> root_choices_;
    bool root_lost_ = false;
    std::vector<std::uint8_t> status_;              // per state, a status_code
    std::vector<std::uint32_t> first_dependent_;    // per state: into dependents_, or none
    std::vector<link> dependents_;                  // the choices that relied on a state, newest first
    std::vector<std::uint32_t> first_owner_;        // per choice: into owners_, or none
    std::vector<link> owners_;                      // the states (or root) whose choice it is, newest first
    std::vector<std::uint32_t> witness_;            // per choice: the index of the reply it relies on, or unrelied, lost_choice
    std::vector<std::uint32_t> state_choices_;      // with a machine wanted: the expanded states' choices, state by state
    std::vector<std::pair<std::uint32_t, std::uint32_t>> choices_of_;  // per state, with a machine wanted: its range of state_choices_
    std::vector<node_id> pending_;                  // states to expand, the newest first (depth first)
    std::vector<node_id> losses_;                   // states shown to lose, not yet propagated
    std::uint64_t expanded_ = 0, reply_visits_ = 0;
    std::chrono::steady_clock::time_point last_progress_ = std::chrono::steady_clock::now();
};

// One exploration of c (options.compile.drop_unread_variables is c's).
on_the_fly_result explore(const detail::compiled_spec& c, const spec& s, const on_the_fly_options& options) {
    successors succ(c, options.compile);
    local_safety solver(succ, options);
    on_the_fly_result r;
    r.realizable = solver.run();
    r.states = succ.discovered();
    r.expanded_states = solver.expanded();
    r.choices = succ.choices();
    r.edges = succ.moves() + succ.stored_replies();
    r.initial_states = succ.initial().states.size();
    r.env_goals = succ.compiled().goals[0].size();
    r.sys_goals = succ.compiled().goals[1].size();
    r.reply_visits = solver.reply_visits();
    if (options.want_strategy && r.realizable) r.machine = solver.machine(s);
    if (options.want_counterstrategy && !r.realizable) r.counter = solver.counter_machine(s);
    return r;
}

}  // namespace

std::optional<on_the_fly_result> solve_on_the_fly(const spec& s, const on_the_fly_options& options) {
    const detail::compiled_spec c(s, options.compile.drop_unread_variables);
    if (!only_true_guarantees(c)) return std::nullopt;
    if (!options.want_strategy || !c.drops_variables()) return explore(c, s, options);
    // Only a strategy needs every variable in the states (a counterstrategy steps full
    // valuations itself), and keeping them can cost much more: explore as check does, and
    // again, whole, only when the spec turns out realizable (cinderella_stepmother
    // n5c3_12_by_9: 0.77 s against 19.9 s for a counterstrategy; n6c3_10_by_6, unrealizable,
    // 2.1 s against 47 s for synth's verdict).
    on_the_fly_options verdict_first = options;
    verdict_first.want_strategy = false;
    on_the_fly_result r = explore(c, s, verdict_first);
    if (!r.realizable) return r;
    on_the_fly_options strategy_only = options;
    strategy_only.want_counterstrategy = false;
    strategy_only.compile.drop_unread_variables = false;
    return explore(detail::compiled_spec(s, false), s, strategy_only);
}

}  // namespace gr1x
