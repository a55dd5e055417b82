#pragma once
/// \file
/// Finite-state strategies over full valuations: the system's winning strategy (a Mealy
/// machine whose memory is the goal being pursued) and the environment's counterstrategy
/// (memory: the system goal being blocked and the assumption being served). Both are
/// extracted on the fly from a solved game, visiting only what the machine can reach.

#include <gr1x/game.hpp>
#include <gr1x/solve.hpp>
#include <gr1x/spec.hpp>

#include <cstdint>
#include <vector>

namespace gr1x {

/// A goal index, or none (-1 in the file formats).
inline constexpr std::uint32_t no_goal = 0xffffffffU;

struct strategy {
    struct node {
        std::vector<std::int64_t> values;  ///< one per variable, declaration order
        bool initial = false;
        std::uint32_t goal = 0;  ///< the system goal pursued (slugs' and JTLV's "rank", gr1c's "mode")
        std::uint32_t rank = 0;  ///< the round of the least fixpoint for `goal` (gr1c's "rgrad")
        std::vector<std::uint32_t> successors;  ///< one per legal environment move
    };
    std::vector<variable> variables;
    init_mode init = init_mode::ae;  ///< the initial-state semantics it was made for
    std::vector<node> nodes;
    std::size_t nodes_before_reduction = 0;
};

struct counterstrategy {
    struct node {
        /// One per variable; for a deadlock node only the inputs mean anything (the system has
        /// no legal reply to them), and its outputs are left at their lowest values.
        std::vector<std::int64_t> values;
        bool initial = false;
        bool deadlock = false;
        std::uint32_t blocked_goal = no_goal;  ///< the system goal kept from recurring; none while forcing a deadlock
        std::uint32_t env_goal = no_goal;      ///< the assumption being served next
        std::vector<std::uint32_t> successors;  ///< every legal system reply to the node's one move
    };
    std::vector<variable> variables;
    init_mode init = init_mode::ae;  ///< the initial-state semantics it was made for
    std::vector<node> nodes;
    std::size_t nodes_before_reduction = 0;
};

/// The system's strategy from the initial states `mode` asks for: under `all` every initial
/// state, under `ae` one winning initial state per allowed initial input. `solved` must be a
/// complete, realizable solution of `g` (compiled from `s`) with ranks; throws usage_error
/// otherwise. Replies are chosen deterministically (the first best one in enumeration order),
/// goals already met by a step are skipped, and nodes with equal behaviour are merged.
/// Throws limit_error once the machine would need more than `max_memory_bytes` beside the game
/// and `solved` (0 = three quarters of the physical memory); writing it out needs more.
strategy extract_strategy(const spec& s, const game& g, const solve_result& solved, init_mode mode,
                          std::uint64_t max_memory_bytes = 0);

/// The environment's counterstrategy: under `all` from every losing initial state, under
/// `ae` from one allowed initial input all of whose initial states lose (all of them are
/// initial nodes). `solved` must be a complete, unrealizable solution of `g` recorded with
/// solve_options::record_counter_data; throws usage_error otherwise. The memory limit is as for
/// extract_strategy.
counterstrategy extract_counterstrategy(const spec& s, const game& g, const solve_result& solved, init_mode mode,
                                        std::uint64_t max_memory_bytes = 0);

}  // namespace gr1x
