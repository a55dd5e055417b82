#pragma once
/// \file
/// GR(1) realizability on an explicit game: the nested fixpoint of Bloem et al. (JCSS 2012)
///
///     W = νZ. ⋀_j μY. ⋁_i νX. cpre( (Js_j ∧ Z') ∨ Y' ∨ (¬Je_i ∧ X') )
///
/// with goals as predicates over steps, evaluated with counter-based attractors in time
/// linear in the game per attractor. The deadlock-free region is computed first and the
/// fixpoint runs inside it. Sub-fixpoints for different goals and assumptions run in
/// parallel; large attractor frontiers are swept level by level. Results do not depend on
/// the number of threads.

#include <gr1x/game.hpp>
#include <gr1x/state_set.hpp>

#include <cstdint>
#include <functional>
#include <limits>
#include <string_view>
#include <vector>

namespace gr1x {

/// How the initial states are quantified (CONTRACT §2).
enum class init_mode {
    ae,   ///< every allowed initial input has some allowed initial output that wins
    all,  ///< every state allowed by both initial conditions wins
};
std::string_view init_mode_name(init_mode m);

struct solve_progress {
    std::uint32_t outer_iterations = 0;  ///< finished so far
    std::uint64_t candidates = 0;        ///< states still possibly winning (Z shrinks)
};

struct solve_options {
    init_mode init = init_mode::ae;
    unsigned threads = 0;  ///< 0 = all cores
    /// A game with fewer edges than this is solved on the calling thread alone, without TBB (as
    /// every game is on one thread), and so is one where nothing could run in parallel: fewer
    /// states than a level split over threads needs (4 096), at most one system goal and one
    /// environment goal that not every step meets. 0 = use TBB whatever the game.
    std::uint64_t serial_below_edges = small_game_edges;
    /// Stop as soon as the initial condition is lost (Z only shrinks, so the verdict is
    /// then known); the winning region is left as an over-approximation.
    bool stop_early = true;
    /// Keep the per-goal ranks strategy extraction needs (8 bytes per state and system goal).
    bool record_ranks = true;
    /// Keep what counterstrategy extraction needs (see counter_data). The system goals are
    /// then solved one after the other, to bound the memory this takes.
    bool record_counter_data = false;
    /// Throw limit_error, before solving, when the game and the solver's working memory
    /// (solve_memory_bytes) together need more bytes than this; 0 = three quarters of the
    /// physical memory.
    std::uint64_t max_memory_bytes = 0;
    /// Called on the calling thread after each outer iteration.
    std::function<void(const solve_progress&)> progress;
};

inline constexpr std::uint32_t no_rank = std::numeric_limits<std::uint32_t>::max();

/// What strategy extraction needs about one system goal j, from the last outer iteration:
/// rank[s] = r when s entered the least fixpoint for goal j in round r (round 0 = the states
/// from which goal j can be forced next), assumption[s] = the smallest environment goal i
/// whose greatest fixpoint admitted s in that round. States outside the winning region
/// have rank no_rank.
struct goal_ranks {
    std::vector<std::uint32_t> rank;
    std::vector<std::uint32_t> assumption;
};

/// How the environment wins from each losing state, as the fixpoint found out: either it can
/// force a deadlock of the system, or, from the outer iteration that removed the state, it can
/// keep some system goal j from recurring while meeting every assumption.
struct counter_data {
    /// Per state: 0 when the environment can force a system deadlock from it (it is not
    /// safe); k >= 1 when outer iteration k removed it from Z; no_rank when it is not known
    /// to lose (winning, or the solver stopped early before removing it).
    std::vector<std::uint32_t> removed_at;
    /// Per state not safe: the round of the deadlock attractor that reached it (0: some move
    /// of the environment leaves the system without reply); no_rank for safe states.
    std::vector<std::uint32_t> deadlock_level;
    /// The environment goals not met by every step, in index order; the levels below are
    /// given for these only (an assumption every step meets needs no serving).
    std::vector<std::uint32_t> assumptions;
    /// For each state s removed at iteration k and each system goal j whose least fixpoint
    /// of that iteration did not contain s: the levels of s, one per entry of `assumptions`,
    /// in the environment's attractor to that assumption inside Z minus the fixpoint. Levels
    /// are not consecutive; they only decrease along the environment's attracting moves (each
    /// reply that stays without meeting the assumption leads to a lower level).
    struct block {
        node_id state;
        std::uint32_t goal;
        std::uint32_t first_level;  ///< index into `levels`
        friend bool operator<(const block& a, const block& b) {
            return a.state != b.state ? a.state < b.state : a.goal < b.goal;
        }
    };
    std::vector<block> blocks;  ///< sorted by (state, goal)
    std::vector<std::uint32_t> levels;

    /// The block of state s for goal j, or nullptr.
    const block* find(node_id s, std::uint32_t j) const;
    /// The first goal that s has a block for, or nullptr.
    const block* first(node_id s) const;
};

struct solve_result {
    bool realizable = false;
    /// The fixpoint ran to the end, so `winning` and `ranks` are exact. False when the solver
    /// stopped early on a lost initial condition.
    bool complete = false;
    bit_set winning;  ///< states from which the system wins (exact when complete)
    bit_set safe;     ///< states from which the system can avoid deadlock forever
    std::vector<goal_ranks> ranks;  ///< per system goal; filled when complete, realizable and asked for
    counter_data counter;           ///< filled when asked for and unrealizable

    std::uint32_t outer_iterations = 0;
    std::uint64_t edge_visits = 0;  ///< edges inspected by all attractor sweeps
};

/// Throws limit_error when the memory limit of `options` is too small (see max_memory_bytes).
solve_result solve(const game& g, const solve_options& options = {});

/// About the most bytes solve(g, options) allocates beyond the game: the ranks and counter
/// data it keeps (the counterstrategy's blocks excepted: they depend on the result), and for
/// each system goal solved at the same time (as many as the threads, the cores and the goals
/// allow; one when recording counter data) its sets, traps and sweep scratch.
std::uint64_t solve_memory_bytes(const game& g, const solve_options& options);

/// Whether the initial condition holds with `winning` as the winning region.
bool initial_condition_holds(const game& g, const bit_set& winning, init_mode mode);

/// Initial states that lie in `winning`.
std::uint64_t count_winning_initial(const game& g, const bit_set& winning);

}  // namespace gr1x
