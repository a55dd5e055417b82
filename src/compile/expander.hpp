#pragma once
// Successor enumeration of a batch of states, one expander per thread: what the game builder
// (compile.cpp) runs in its pipeline and on-the-fly solving (successors.hpp) runs one state at
// a time.

#include "compile/compiled_spec.hpp"
#include "compile/enumerator.hpp"
#include "compile/id_by_key.hpp"
#include "compile/program.hpp"
#include "compile/state_table.hpp"

#include <gr1x/error.hpp>
#include <gr1x/game.hpp>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

namespace gr1x::detail {

// The successors of a batch of consecutive states, as produced by one worker.
struct expansion {
    std::uint32_t state_count = 0;
    std::span<const std::uint64_t> packed;      // the states to expand
    std::vector<std::uint32_t> choice_counts;   // per state
    std::vector<std::uint32_t> reply_counts;    // per choice that lists its replies (copies none)
    std::vector<std::uint64_t> targets;         // words per reply
    std::vector<std::uint64_t> target_hashes;   // per reply, for the state table
    std::vector<bool> step_goal_bits;           // per reply, per step goal
    // Per choice: 2t + 1 when its replies are those of reply template t of the expander that
    // made the batch (then it lists no replies here), 2t when it makes template t, no_template
    // otherwise (see expander::reply_template).
    std::vector<std::uint32_t> choice_templates;
    std::uint32_t expander = 0;

    std::uint64_t memory_bytes() const {
        return 4 * (choice_counts.capacity() + reply_counts.capacity() + choice_templates.capacity()) +
               8 * (targets.capacity() + target_hashes.capacity()) +
               step_goal_bits.capacity() / 8;
    }

    void clear() {
        choice_counts.clear();
        reply_counts.clear();
        targets.clear();
        target_hashes.clear();
        step_goal_bits.clear();
        choice_templates.clear();
    }
};

constexpr std::uint32_t no_template = ~std::uint32_t{0};

// Whether a choice_templates entry says the choice copies a template's replies.
constexpr bool copies_template(std::uint32_t t) { return t != no_template && t % 2 == 1; }

// Step goals are partially evaluated once per state, and again once per move where they read
// the next inputs, so that each reply only evaluates what depends on the next outputs (often
// nothing), loading only the outputs that those residuals read. The residuals are memoized by
// the values they were specialized to: the states (and the moves) that agree on those values
// share one, numbered here. The memo starts afresh once it holds too many; it only saves time
// (networks.slugsin 34.8 -> 33.2 ms, fastslow_ICRA 39.9 -> 36.6).
class goal_memo {
public:
    explicit goal_memo(const compiled_spec& c) : c_(c) {
        for (const program& p : c.step_goal_programs) {
            std::vector<detail::slot_id> current;
            for (detail::slot_id v : p.support)
                if (v < c.n) current.push_back(v);
            keys_.emplace_back(current, c.layout);
            by_state_.emplace_back(keys_.back().fits() ? keys_.back().bits() : 64);
        }
    }

    /// Call before each state: ids handed out for earlier states may then lapse.
    void start_state() {
        if (residuals_.size() < max_residuals) return;
        ++resets_;
        residuals_.clear();
        ids_by_code_.clear();
        for (detail::residual_cache& cache : by_state_) cache.clear();
        by_move_.clear();
    }

    /// Goal g specialized to the current values in `slots`.
    std::uint32_t for_state(std::uint32_t g, std::span<const interval> slots) {
        return by_state_[g].find_or_make(keys_[g], slots, [&] { return add(detail::specialize(c_.step_goal_programs[g], slots)); });
    }

    /// Residual `id` of a state specialized to the next inputs in `slots`.
    std::uint32_t for_move(std::uint32_t id, std::span<const interval> slots) {
        // A state's residuals read next values only.
        const std::optional<std::uint64_t> key = detail::values_key(id, residuals_[id].support, slots, c_.layout, [&](detail::slot_id v) {
            return c_.layout.variables[v - c_.n].owner == player::env;
        });
        if (!key) return add(detail::specialize(residuals_[id], slots));
        if (auto it = by_move_.find(*key); it != by_move_.end()) return it->second;
        const std::uint32_t move_id = add(detail::specialize(residuals_[id], slots));
        by_move_.emplace(*key, move_id);
        return move_id;
    }

    const program& operator[](std::uint32_t id) const { return residuals_[id]; }
    /// How often start_state() let the ids lapse.
    std::uint64_t resets() const { return resets_; }

private:
    static constexpr std::size_t max_residuals = std::size_t{1} << 14;

    // Equal residuals get one id: the reply templates are keyed by the ids (fastslow_ICRA: the
    // states of one room and different stop signs often leave the same residual).
    std::uint32_t add(program&& p) {
        auto [it, fresh] = ids_by_code_.try_emplace(p.code, static_cast<std::uint32_t>(residuals_.size()));
        if (fresh) residuals_.push_back(std::move(p));
        return it->second;
    }

    const compiled_spec& c_;
    std::vector<detail::key_layout> keys_;            // per step goal: its current values
    std::vector<detail::residual_cache> by_state_;    // per step goal
    std::unordered_map<std::uint64_t, std::uint32_t> by_move_;  // (residual, next inputs) -> residual
    std::vector<program> residuals_;
    std::unordered_map<std::vector<detail::instruction>, std::uint32_t, detail::section_solver::workspace::code_hash> ids_by_code_;
    std::uint64_t resets_ = 0;
};

// How many reply templates, and moves by class, an expander keeps before it starts them anew.
struct template_bounds {
    std::uint64_t templates, moves;
};
// The game builder's. There templates only spare enumerating replies (the merge shares choice
// nodes by their replies anyway), so they stay small enough for the caches. cinderella_stepmother
// n5c2_7_by_4 has 13 M moves of 2 560 classes; on one thread it took 1.07 s keeping 2^16 moves
// and 0.74 s keeping 2^18, where gridworld_40 took 1-3 % longer and the peak grew by 16 MiB
// (with words_by_ids for the moves, 2^18 cost gridworld_40 9 %); with 2^20 templates and 2^21
// moves, gridworld_40 took 28 % longer.
inline constexpr template_bounds builder_templates{std::uint64_t{1} << 16, std::uint64_t{1} << 18};
// On-the-fly solving's. There a template decides which moves share a choice (successors.hpp),
// and fewer choices leave less to solve: cinderella_stepmother n6c3_10_by_6 made 912 256 choices
// in 7.4 s with builder_templates, 207 503 in 4.1 s with these (bench/README.md).
inline constexpr template_bounds exploring_templates{std::uint64_t{1} << 20, std::uint64_t{1} << 21};

// Per-thread successor enumeration.
class expander {
public:
    /// `max_memory_bytes` bounds one state's moves and one move's replies (make_workspace).
    expander(const compiled_spec& c, std::uint32_t index, bool reuse_replies, template_bounds bounds, std::uint64_t max_memory_bytes)
        : index_(index),
          c_(c),
          slots_(c.domains),
          env_ws_(c.env_trans->make_workspace(max_memory_bytes)),
          sys_ws_(c.sys_trans->make_workspace(max_memory_bytes)),
          goals_(c),
          reuse_replies_(reuse_replies),
          templates_on_(reuse_replies),
          bounds_(bounds),
          templates_by_move_(1 + 2 * c.layout.words) {}

    void expand(expansion& e) {
        e.expander = index_;
        const std::uint32_t w = c_.layout.words;
        for (std::uint32_t k = 0; k < e.state_count; ++k) {
            const std::span<const std::uint64_t> s(e.packed.data() + std::size_t{k} * w, w);
            c_.load(slots_, s, 0, c_.inputs);
            c_.load(slots_, s, 0, c_.outputs);
            goals_.start_state();
            if (!templates_on_) retry_templates();  // counting the last state's moves, still in moves_
            moves_.clear();
            c_.env_trans->prepare(*env_ws_, slots_);
            c_.sys_trans->prepare(*sys_ws_, slots_);
            if (templates_on_) restart_stale_templates();
            if (c_.sys_trans->unsolvable(*sys_ws_)) {
                c_.env_trans->solve(*env_ws_, slots_, moves_);
                const std::uint32_t choices = static_cast<std::uint32_t>(moves_.size() / w);
                // SYS_TRANS is false on the state itself: no move has a reply (networks.slugsin:
                // 31 352 of 31 874 choices), and nothing reads a move's values. One choice
                // without replies stands for them all: the merge would list the state's one
                // shared choice without replies once anyway (factory_assembly 5x3_1_0errors: 9.1 M
                // moves of 1.3 M such states).
                const std::uint32_t empty = std::min(choices, 1U);
                e.choice_counts.push_back(empty);
                e.reply_counts.insert(e.reply_counts.end(), empty, 0);
                e.choice_templates.insert(e.choice_templates.end(), empty, no_template);
                continue;
            }
            state_goals_.resize(c_.step_goal_programs.size());
            goals_per_move_.clear();
            for (std::uint32_t g = 0; g < state_goals_.size(); ++g) {
                state_goals_[g] = goals_.for_state(g, slots_);
                if (reads_next_input(goals_[state_goals_[g]])) goals_per_move_.push_back(g);
            }
            choice_goals_ = state_goals_;
            if (goals_per_move_.empty()) note_goal_outputs();
            // When no SYS_TRANS conjunct reads the next inputs, all moves get the same replies,
            // and without step goals nothing reads a move's values.
            const bool replies_per_move = c_.sys_trans->reads_late_slots(*sys_ws_);
            const bool load_moves = replies_per_move || !goals_per_move_.empty();
            const bool classed = templates_on_;  // then state_class_ is this state's
            if (classed) note_state_class();
            const bool listed = classed && use_class_lists();  // then class_moves_key_ is this state's
            if (listed && replay_moves_of_class(e)) continue;
            c_.env_trans->solve(*env_ws_, slots_, moves_);
            const std::uint32_t choices = static_cast<std::uint32_t>(moves_.size() / w);
            bool specialized = false;  // SYS_TRANS to this state's moves
            class_moves_.clear();
            bool all_copyable = listed;  // whether class_moves_ will hold what every move got
            e.choice_counts.push_back(choices);
            for (std::size_t m = 0; m < moves_.size(); m += w) {
                const std::span<const std::uint64_t> x(moves_.data() + m, w);
                const bool looked_up = classed && templates_on_;  // then move_key_ is this move's
                all_copyable &= looked_up;
                if (looked_up) {
                    if (const std::optional<std::uint32_t> known = template_of_move(x)) {
                        add_known_move(e, *known);
                        class_moves_.push_back(*known);
                        continue;
                    }
                }
                if (load_moves) c_.load(slots_, x, c_.n, c_.inputs);
                if (!goals_per_move_.empty()) {
                    for (std::uint32_t g : goals_per_move_) choice_goals_[g] = goals_.for_move(state_goals_[g], slots_);
                    note_goal_outputs();
                }
                if (replies_per_move || !specialized) {
                    solvable_ = c_.sys_trans->specialize_late(*sys_ws_, slots_);
                    replies_known_ = false;
                    specialized = true;
                }
                const std::uint32_t t = solvable_ && templates_on_ ? reply_template(x) : no_template;
                if (looked_up && (t != no_template || !solvable_)) {
                    remember_move(t);
                    class_moves_.push_back(t == no_template ? t : t | 1);
                } else {
                    all_copyable = false;
                }
                e.choice_templates.push_back(t);
                if (copies_template(t)) {
                    if (load_moves) c_.forget(slots_, c_.n, c_.inputs);
                    continue;
                }
                if (!replies_known_) {
                    replies_.clear();
                    if (solvable_) c_.sys_trans->solve_specialized(*sys_ws_, slots_, replies_);
                    replies_known_ = true;
                }
                e.reply_counts.push_back(static_cast<std::uint32_t>(replies_.size() / w));
                check_batch_words(e);
                for (std::size_t r = 0; r < replies_.size(); r += w) {
                    const std::size_t at = e.targets.size();
                    for (std::uint32_t i = 0; i < w; ++i) e.targets.push_back((x[i] | replies_[r + i]) & c_.stored_mask[i]);
                    e.target_hashes.push_back(detail::hash_state(std::span(e.targets).subspan(at, w)));
                    if (!choice_goals_.empty()) record_step_goals(e, std::span(replies_.data() + r, w));
                }
                if (load_moves) c_.forget(slots_, c_.n, c_.inputs);
            }
            if (all_copyable) remember_moves_of_class();
        }
    }

private:
    // A choice's replies and their goal bits are determined by the move's stored values, the
    // residuals of SYS_TRANS once the move is known, and the residuals of the step goals.
    // Choices that agree on those, from different states, share a
    // template: the first of them, whose choice node the merge gives the others, without
    // enumerating their replies (example_outermost_fixed_point_unrealizability: 18 872
    // choices, 122 templates). A lookup costs about what enumerating a few replies does, so
    // templates stay on only while at least one lookup in min_hit_share has hit, counted every
    // template_trial lookups (arbiter_7 has no hits), and are tried again after twice as many
    // choices as the last time: in lift_10 no two of the first 32 768 moves have the same
    // replies, and then nearly all do.
    std::uint32_t reply_template(std::span<const std::uint64_t> x) {
        key_.assign(choice_goals_.begin(), choice_goals_.end());
        for (std::uint32_t i = 0; i < x.size(); ++i) {
            const std::uint64_t stored = x[i] & c_.stored_mask[i];
            key_.push_back(static_cast<std::uint32_t>(stored));
            key_.push_back(static_cast<std::uint32_t>(stored >> 32));
        }
        key_.insert(key_.end(), sys_ws_->active.begin(), sys_ws_->active.end());
        const auto* known = templates_.find(key_);
        note_template_lookups(1, known != nullptr);
        if (known) {
            return 2 * static_cast<std::uint32_t>((*known)[0]) + 1;
        }
        const std::uint64_t id = next_template_++;
        templates_.insert(key_, std::span(&id, 1));
        return 2 * static_cast<std::uint32_t>(id);
    }

    // A move's replies are as well determined before SYS_TRANS and the step goals are
    // specialized to it: by the residuals the state left (its class) and the move's values.
    // Moves of one class and the same values are looked up by those first, sparing the
    // specializations, which cost more than the lookup (fastslow_ICRA: 17 residuals a move,
    // and 47 % of its moves meet an earlier one so). Also where nothing reads a move's values
    // (lift_12's 6.3 M moves): this key is short and its table a cache miss nearer, where the
    // templates' key holds every residual.
    void note_state_class() {
        key_.assign(sys_ws_->early_active.begin(), sys_ws_->early_active.end());
        key_.push_back(no_template);  // a separator no residual id equals
        key_.insert(key_.end(), sys_ws_->late_partial.begin(), sys_ws_->late_partial.end());
        key_.push_back(no_template);
        key_.insert(key_.end(), state_goals_.begin(), state_goals_.end());
        if (const auto* known = classes_.find(key_)) {
            state_class_ = static_cast<std::uint32_t>((*known)[0]);
            return;
        }
        const std::uint64_t id = next_class_++;
        classes_.insert(key_, std::span(&id, 1));
        state_class_ = static_cast<std::uint32_t>(id);
    }

    // A state's moves are determined by the residuals of ENV_TRANS on it, and each move's
    // template by the state's class and the move: states that agree on both make the same
    // moves with the same templates. The second of them copies the first one's list, sparing
    // enumerating the moves and looking each up (cinderella_stepmother n5c3_13_by_9: 23 457
    // states on the fly, 47 M moves, 344 such lists).
    void make_class_moves_key() {
        class_moves_key_.assign({state_class_, env_ws_->early_false});
        class_moves_key_.insert(class_moves_key_.end(), env_ws_->early_active.begin(), env_ws_->early_active.end());
        class_moves_key_.push_back(no_template);
        class_moves_key_.insert(class_moves_key_.end(), env_ws_->late_partial.begin(), env_ws_->late_partial.end());
    }

    // Lists of a class's moves pay only where states repeat: they stay on while at least one
    // state in min_list_hit_share finds one, counted every list_trial states (each state of
    // moving_obstacle 16x16_3glitches has its own: 1.43 -> 1.85 s with them always on), and are
    // tried again after twice as many states as the last time.
    bool use_class_lists() {
        if (lists_on_) return true;
        if (++states_without_lists_ < list_retry_after_) return false;
        lists_on_ = true;
        states_without_lists_ = 0;
        list_retry_after_ *= 2;
        return true;
    }

    // Lists the state's moves as an earlier state's of the same class and ENV_TRANS residuals,
    // if there was one.
    bool replay_moves_of_class(expansion& e) {
        make_class_moves_key();
        const auto* known = moves_by_class_.find(class_moves_key_);
        list_hits_ += known != nullptr;
        if (++list_lookups_ % list_trial == 0) lists_on_ = list_hits_ * min_list_hit_share >= list_lookups_;
        if (!known) return false;
        e.choice_counts.push_back(static_cast<std::uint32_t>(known->size()));
        for (const std::uint64_t t : *known) add_known_move(e, static_cast<std::uint32_t>(t));
        note_template_lookups(known->size(), known->size());
        return true;
    }

    // Adds a move whose template is known: a copy of one, or no_template for a move without
    // replies.
    static void add_known_move(expansion& e, std::uint32_t t) {
        e.choice_templates.push_back(t);
        if (!copies_template(t)) e.reply_counts.push_back(0);
    }

    // Stores class_moves_, what each move of the state got, for the next state of its class
    // and ENV_TRANS residuals (class_moves_key_, made by replay_moves_of_class).
    void remember_moves_of_class() { moves_by_class_.insert(class_moves_key_, class_moves_); }

    // The move's key, in move_key_: its class and all its values (those the states leave out
    // included, which SYS_TRANS and the step goals may read).
    void make_move_key(std::span<const std::uint64_t> x) {
        move_key_.assign(1, state_class_);
        for (std::uint64_t word : x) {
            move_key_.push_back(static_cast<std::uint32_t>(word));
            move_key_.push_back(static_cast<std::uint32_t>(word >> 32));
        }
    }

    // What an earlier move of the same class and values had: a copy of its template, or
    // no_template where it had no replies (SYS_TRANS false on it: cinderella_stepmother
    // n5c2_7_by_4, 2.4 M of 13 M moves); nullopt for a move not met (then reply_template looks
    // it up).
    std::optional<std::uint32_t> template_of_move(std::span<const std::uint64_t> x) {
        make_move_key(x);
        const std::uint32_t known = templates_by_move_.find(move_key_);
        if (known == detail::id_by_key::absent) return std::nullopt;
        note_template_lookups(1, 1);
        return known == no_replies ? no_template : 2 * known + 1;
    }

    // Counts moves' lookups, by any key.
    void note_template_lookups(std::uint64_t lookups, std::uint64_t hits) {
        const bool trial_ends = (template_lookups_ + lookups) / template_trial != template_lookups_ / template_trial;
        template_lookups_ += lookups;
        template_hits_ += hits;
        if (trial_ends) templates_on_ = template_hits_ * min_hit_share >= template_lookups_;
    }

    // Remembers the template t of the move template_of_move() did not find, or that it has no
    // replies (t = no_template).
    void remember_move(std::uint32_t t) {
        templates_by_move_.insert(move_key_, t == no_template ? no_replies : t / 2);
    }

    // Called at the start of a state while templates are off, before the state's moves replace
    // the last state's.
    void retry_templates() {
        if (!reuse_replies_ || (skipped_choices_ += moves_.size() / c_.layout.words) < retry_after_) return;
        templates_on_ = true;
        skipped_choices_ = 0;
        retry_after_ *= 2;
    }

    // Templates are keyed by residual ids, which lapse when a cache is trimmed: they start anew
    // then, and when there are many.
    void restart_stale_templates() {
        if (templates_by_move_.size() >= bounds_.moves) templates_by_move_.clear();
        if (moves_by_class_.words() >= bounds_.moves || env_ws_->trims != seen_env_trims_) moves_by_class_.clear();
        seen_env_trims_ = env_ws_->trims;
        if (sys_ws_->trims == seen_trims_ && goals_.resets() == seen_resets_ && next_template_ < bounds_.templates) return;
        templates_.clear();
        next_template_ = 0;
        classes_.clear();
        next_class_ = 0;
        templates_by_move_.clear();
        moves_by_class_.clear();
        seen_trims_ = sys_ws_->trims;
        seen_resets_ = goals_.resets();
    }

    // One state's replies are bounded as each move's are (section_solver::make_workspace): a
    // state with 2^20 moves of 2^20 replies each, all different, would fill any memory before
    // the builder could count them.
    void check_batch_words(const expansion& e) const {
        const std::uint64_t w = c_.layout.words;
        const std::uint64_t words = e.targets.size() + e.target_hashes.size() + replies_.size() / w * (w + 1);
        if (words > sys_ws_->max_words)
            throw limit_error("memory limit reached: the replies of one state's moves need more than " +
                              std::to_string((sys_ws_->max_words * 8) >> 20) + " MiB");
    }

    bool reads_next_input(const program& p) const {
        return std::any_of(p.support.begin(), p.support.end(), [&](detail::slot_id v) {
            return v >= c_.n && c_.layout.variables[v - c_.n].owner == player::env;
        });
    }

    // The next outputs the choice's goals still read: what each of its replies must load.
    void note_goal_outputs() {
        goal_outputs_.clear();
        for (std::uint32_t id : choice_goals_)
            for (detail::slot_id v : goals_[id].support) goal_outputs_.push_back(v - c_.n);  // residuals read next outputs only
        std::sort(goal_outputs_.begin(), goal_outputs_.end());
        goal_outputs_.erase(std::unique(goal_outputs_.begin(), goal_outputs_.end()), goal_outputs_.end());
    }

    void record_step_goals(expansion& e, std::span<const std::uint64_t> y) {
        c_.load(slots_, y, c_.n, goal_outputs_);
        for (std::uint32_t id : choice_goals_) {
            const program& p = goals_[id];
            e.step_goal_bits.push_back(p.is_constant() ? p.is_constant(true) : eval_.evaluate(p, slots_) == detail::bool_true);
        }
        c_.forget(slots_, c_.n, goal_outputs_);
    }

    static constexpr std::uint32_t no_replies = detail::id_by_key::absent - 1;  // in templates_by_move_
    static constexpr std::uint64_t template_trial = 512;
    static constexpr std::uint64_t min_hit_share = 16;
    static constexpr std::uint64_t list_trial = 1024;
    static constexpr std::uint64_t min_list_hit_share = 8;

    std::uint32_t index_;
    const compiled_spec& c_;
    std::vector<interval> slots_;
    std::unique_ptr<section_solver::workspace> env_ws_, sys_ws_;
    detail::evaluator eval_;
    goal_memo goals_;
    std::vector<std::uint32_t> state_goals_, choice_goals_;  // ids in goals_
    std::vector<std::uint32_t> goals_per_move_;  // the state's goals that read the next inputs
    std::vector<std::uint32_t> goal_outputs_;    // the outputs whose next values those goals read
    std::vector<std::uint64_t> moves_, replies_;
    bool solvable_ = false, replies_known_ = false;  // of the current move's SYS_TRANS residuals
    bool reuse_replies_, templates_on_;
    template_bounds bounds_;
    std::uint64_t skipped_choices_ = 0, retry_after_ = 4096;  // while templates are off
    bool lists_on_ = true;
    std::uint64_t list_lookups_ = 0, list_hits_ = 0, states_without_lists_ = 0, list_retry_after_ = 4096;
    detail::words_by_ids templates_;          // the template id by key_
    detail::words_by_ids classes_;            // a state's class by its residuals
    detail::id_by_key templates_by_move_;     // the template id by class and move
    detail::words_by_ids moves_by_class_;     // what each move got, by class and ENV_TRANS residuals
    std::vector<std::uint32_t> key_, move_key_, class_moves_key_;
    std::vector<std::uint64_t> class_moves_;  // what each move of the state got, as moves_by_class_ keeps it
    std::uint32_t state_class_ = 0;
    std::uint64_t next_template_ = 0, next_class_ = 0, seen_trims_ = 0, seen_env_trims_ = 0, seen_resets_ = 0, template_lookups_ = 0, template_hits_ = 0;
};

/// Adds the initial states to `out`, grouped for the `ae` semantics (see initial_states), each
/// numbered by insert(packed state); `max_memory_bytes` as for expander. Calls check_memory()
/// after every 4096 new states: 2^24 initial states take 400 MiB before any expansion. Initial
/// inputs that differ only in inputs the states leave out (and SYS_INIT does not read) give one
/// group: 7^6 valuations of six such inputs made 117 649 copies of one group, each of them
/// enumerating SYS_INIT anew.
template <class Insert, class Check>
void add_initial_states(const compiled_spec& c, std::uint64_t max_memory_bytes, initial_states& out, Insert&& insert,
                        Check&& check_memory) {
    const std::uint32_t w = c.layout.words;
    std::vector<interval> slots = c.domains;
    auto env_ws = c.env_init->make_workspace(max_memory_bytes);
    auto sys_ws = c.sys_init->make_workspace(max_memory_bytes);
    std::vector<std::uint64_t> inputs, outputs, state(w);
    // Per state: 1 + the last group that lists it. Valuations that differ only in variables the
    // states leave out are one state, listed once per group.
    std::vector<std::uint32_t> listed_in;
    detail::state_table groups(w);  // the inputs' group_mask bits, once per group
    c.env_init->prepare(*env_ws, slots);
    c.env_init->solve(*env_ws, slots, inputs);
    for (std::size_t i = 0; i < inputs.size(); i += w) {
        const std::span<const std::uint64_t> x(inputs.data() + i, w);
        if (c.drops_input) {
            for (std::uint32_t k = 0; k < w; ++k) state[k] = x[k] & c.group_mask[k];
            const std::uint32_t known = groups.size();
            if (groups.insert(state, hash_state(state)) < known) continue;
        }
        c.load(slots, x, 0, c.inputs);
        outputs.clear();
        c.sys_init->prepare(*sys_ws, slots);
        c.sys_init->solve(*sys_ws, slots, outputs);
        const auto group = static_cast<std::uint32_t>(out.group_begin.size());  // 1 + this group's index
        for (std::size_t o = 0; o < outputs.size(); o += w) {
            for (std::uint32_t k = 0; k < w; ++k) state[k] = (x[k] | outputs[o + k]) & c.stored_mask[k];
            const std::uint32_t id = insert(std::span<const std::uint64_t>(state));
            if (id >= listed_in.size()) {
                listed_in.resize(std::size_t{id} + 1, 0);
                if (listed_in.size() % 4096 == 0) check_memory();
            }
            if (listed_in[id] == group) continue;
            listed_in[id] = group;
            out.states.push_back(id);
        }
        out.group_begin.push_back(static_cast<std::uint32_t>(out.states.size()));
        c.forget(slots, 0, c.inputs);
    }
}

}  // namespace gr1x::detail
