#pragma once
/// \file
/// A deliberately naive GR(1) solver used as the oracle of the differential tests.
///
/// It is written to be obviously right, not fast, and shares no code with src/: it reads
/// the gr1x::spec data structure directly, enumerates every valuation of every variable
/// (no reachability), evaluates formulas with its own recursive evaluator, and runs the
/// textbook fixpoint
///
///     W = νZ. ⋀_j μY. ⋁_i νX. Cpre((Js_j ∧ Z') ∨ Y' ∨ (¬Je_i ∧ X'))
///
/// on plain std::vector<bool> sets, where Cpre(T)(s) holds when for every legal x' there
/// is a legal y' such that the step (s, x', y') is in T. So a state without legal x' is
/// winning, and a state with a legal x' that has no legal y' is losing (CONTRACT §2).

#include <gr1x/expr.hpp>
#include <gr1x/spec.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace gr1x::test {

class reference_solver {
public:
    /// Specs with more valuations than this are refused (std::invalid_argument).
    static constexpr std::size_t max_valuations = 4096;
    /// Liveness sections with more lines than this are refused (goals are kept as bit masks).
    static constexpr std::size_t max_goals = 64;

    /// One step (s, x', y'): its target valuation (x', y') and which goals it satisfies.
    struct step {
        std::size_t target = 0;
        std::uint64_t env_goals = 0;  ///< bit i: ENV_LIVENESS goal i holds on this step
        std::uint64_t sys_goals = 0;  ///< bit j: SYS_LIVENESS goal j holds on this step
    };
    /// One legal environment move x' from a state, with all legal system replies y'.
    struct env_move {
        std::size_t next_inputs = 0;  ///< index of x' in the enumeration of input valuations
        std::vector<step> replies;    ///< empty: the system is deadlocked after this move
    };

    /// Builds the whole game and solves it. Throws std::invalid_argument when the spec is too big.
    explicit reference_solver(const spec& s);

    /// Evaluates a formula (or integer term) at the current valuation `cur` and the next
    /// valuation `next`, both indexed by variable. Booleans are 0 / 1.
    static std::int64_t evaluate(const expr_store& exprs, expr_id id, std::span<const std::int64_t> cur,
                                 std::span<const std::int64_t> next);

    /// Number of valuations of all variables (the product of the domain sizes).
    std::size_t num_valuations() const { return values_.size(); }
    /// The variable values of valuation `state`, indexed by variable.
    const std::vector<std::int64_t>& values(std::size_t state) const { return values_[state]; }
    /// The index of the valuation with these values (one per variable, in declaration order).
    /// Throws std::out_of_range for a value outside its domain or a wrong number of values.
    std::size_t index_of(std::span<const std::int64_t> values) const;

    /// Winning status of a valuation, by index or by its values.
    bool winning_state(std::size_t state) const { return winning_[state]; }
    bool winning(std::span<const std::int64_t> values) const { return winning_[index_of(values)]; }
    const std::vector<bool>& winning_region() const { return winning_; }

    /// ENV_INIT holds at the valuation (it reads only current inputs).
    bool env_initial(std::size_t state) const { return env_init_[state]; }
    /// ENV_INIT and SYS_INIT both hold at the valuation.
    bool initial(std::size_t state) const { return env_init_[state] && sys_init_[state]; }

    /// `ae`: for every x allowed by ENV_INIT there is a y allowed by SYS_INIT with (x, y) winning.
    bool realizable_ae() const;
    /// `all`: every (x, y) allowed by ENV_INIT and SYS_INIT is winning.
    bool realizable_all() const;

    /// The legal environment moves of a valuation, each with its legal system replies.
    const std::vector<env_move>& moves(std::size_t state) const { return moves_[state]; }
    /// Valuations reachable from the initial ones (ENV_INIT and SYS_INIT) by steps.
    std::vector<bool> reachable() const;

    /// Number of goals of each side; an empty liveness section counts as the one goal `true`.
    std::size_t env_goal_count() const { return env_goal_count_; }
    std::size_t sys_goal_count() const { return sys_goal_count_; }

    /// Whether some valuation has no legal environment move / has a legal environment move
    /// without legal system reply (statistics for the generator's coverage).
    bool has_env_deadlock() const;
    bool has_sys_deadlock() const;

private:
    bool all_conjuncts_hold(const spec& s, section sec, std::span<const std::int64_t> cur,
                            std::span<const std::int64_t> next) const;
    std::size_t combine(std::size_t input_index, std::size_t output_index) const;
    void solve();

    std::vector<std::int64_t> lows_;
    std::vector<std::size_t> sizes_;    // domain size per variable
    std::vector<std::size_t> strides_;  // mixed radix, variable 0 least significant
    std::vector<std::uint32_t> inputs_, outputs_;
    std::vector<std::vector<std::int64_t>> values_;  // per valuation
    std::size_t num_input_valuations_ = 1;
    std::size_t num_output_valuations_ = 1;
    std::vector<bool> env_init_, sys_init_;
    std::vector<std::vector<env_move>> moves_;
    std::size_t env_goal_count_ = 1;
    std::size_t sys_goal_count_ = 1;
    std::vector<bool> winning_;
};

}  // namespace gr1x::test
