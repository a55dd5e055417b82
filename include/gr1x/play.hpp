#pragma once
/// \file
/// The interactive game of the paper's §VI, without any I/O: a person plays one side of a
/// spec against a machine that wins. For an unrealizable spec the person plays the system
/// against the environment's counterstrategy (and sees why the task is impossible); for a
/// realizable one the person plays the environment against the system's strategy.
///
/// A play_game holds what every play of a spec shares (the spec and the machine, computed
/// once); a play_session is one play of it: the steps so far, with undo and restart. Choices
/// are full valuations (one value per spec variable, declaration order) of which only the
/// person's variables count.

#include <gr1x/analyze.hpp>
#include <gr1x/solve.hpp>
#include <gr1x/spec.hpp>
#include <gr1x/strategy.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace gr1x {

struct play_options {
    init_mode init = init_mode::all;
    unsigned threads = 0;
    std::uint64_t max_states = 0;        ///< 0: no limit; throws limit_error beyond
    std::uint64_t max_memory_bytes = 0;  ///< 0: compile()'s default; throws limit_error beyond
    /// For a safety spec, the machine of solve_on_the_fly (on_the_fly.hpp) instead of the whole
    /// game's; other specs solve the whole game either way.
    bool on_the_fly = false;
};

/// The spec, solved, with the machine the person plays against.
class play_game {
public:
    /// Solves `s` under `options.init` and extracts the winning machine. Throws usage_error
    /// when there is nothing to play (no state satisfies the initial conditions).
    explicit play_game(gr1x::spec s, const play_options& options = {});

    const gr1x::spec& spec() const { return spec_; }
    bool realizable() const { return strategy_.has_value(); }
    /// The side the person plays: sys when the spec is unrealizable, env otherwise.
    player person() const { return realizable() ? player::env : player::sys; }
    init_mode init() const { return init_; }
    const std::optional<gr1x::strategy>& strategy() const { return strategy_; }
    const std::optional<gr1x::counterstrategy>& counterstrategy() const { return counterstrategy_; }

    /// The conjuncts of `sec` that the step from `now` to `next` violates, in index order.
    std::vector<conjunct_ref> violated(section sec, const valuation& now, const valuation& next) const;
    /// Whether the step from `now` to `next` meets liveness line `goal` of player `p`.
    bool meets(player p, std::uint32_t goal, const valuation& now, const valuation& next) const;

private:
    gr1x::spec spec_;
    init_mode init_;
    std::optional<gr1x::strategy> strategy_;
    std::optional<gr1x::counterstrategy> counterstrategy_;
};

enum class play_status : std::uint8_t {
    ongoing,
    deadlock,  ///< the person has no legal choice (sys: the environment's move leaves no legal reply)
    livelock,  ///< the play is back in a situation it was in before: it can go round forever
};

/// One play. Step 0 is the machine's first initial node.
class play_session {
public:
    explicit play_session(std::shared_ptr<const play_game> game);

    const play_game& game() const { return *game_; }
    /// The states so far: front() the initial state, back() the current one.
    std::vector<valuation> history() const;
    const valuation& state() const;
    std::size_t step() const { return nodes_.size() - 1; }

    /// When the person plays the system: the environment's next move (its inputs, with the
    /// outputs of the current state). Empty when the person plays the environment: the
    /// strategy answers after the person's move.
    std::optional<valuation> opponent_move() const;
    /// The full next states the person may choose (for sys, each with the opponent's inputs;
    /// for env, each with the strategy's answer).
    std::vector<valuation> legal_choices() const;
    /// The values of variable `var` that some legal choice takes while agreeing with `draft` on
    /// all the person's other variables (the destinations left open by the chosen actions).
    std::vector<std::int64_t> allowed_values(std::uint32_t var, const valuation& draft) const;
    /// The person's safety conjuncts (SYS_TRANS or ENV_TRANS) that choosing `draft` violates;
    /// empty when it is legal.
    std::vector<conjunct_ref> violations(const valuation& draft) const;

    /// Plays `draft`; false (and nothing changes) when it is not legal or the play has ended.
    bool choose(const valuation& draft);
    /// Takes the last step back; false at step 0.
    bool undo();
    void restart();

    play_status status() const;
    /// The goal the person is kept from, when the machine says which (sys: the counterstrategy's
    /// blocked goal; nothing while it forces a deadlock).
    std::optional<std::uint32_t> blocked_goal() const;
    /// Deadlock: a minimal set of the person's conjuncts that together leave no legal choice
    /// (SYS_TRANS, or SYS_INIT/ENV_TRANS where those are to blame).
    std::vector<conjunct_ref> blocking() const;
    /// Livelock: the step at which the repeated situation was first reached (the cycle is
    /// history()[cycle_start() .. step()]).
    std::size_t cycle_start() const;
    /// Livelock: the person's liveness lines that no step of the cycle meets.
    std::vector<std::uint32_t> unmet_goals() const;

private:
    valuation with_person_values(const valuation& base, const valuation& draft) const;
    /// Whether `choice` and `draft` give the person's variables (but `except`) the same values.
    bool agrees(const valuation& choice, const valuation& draft, std::optional<std::uint32_t> except) const;
    std::optional<std::uint32_t> successor_for(const valuation& draft) const;
    const valuation& values(std::uint32_t node) const;
    const std::vector<std::uint32_t>& successors(std::uint32_t node) const;

    std::shared_ptr<const play_game> game_;
    std::vector<std::uint32_t> nodes_;  ///< machine node per step
};

}  // namespace gr1x
