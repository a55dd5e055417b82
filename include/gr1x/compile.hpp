#pragma once
/// \file
/// Spec -> explicit game. Only states reachable from the initial states are built
/// (CONTRACT §2). Successors are enumerated without trying every valuation: each conjunct
/// is partially evaluated on the current state (cached by the state's projection onto the
/// conjunct's support), independent groups of next variables are solved separately and
/// cached, and next variables are assigned one by one with three-valued pruning.

#include <gr1x/game.hpp>
#include <gr1x/spec.hpp>

#include <cstdint>
#include <functional>

namespace gr1x {

struct compile_progress {
    std::uint64_t states = 0;    ///< discovered so far
    std::uint64_t expanded = 0;  ///< states whose successors are built
    std::uint64_t edges = 0;
};

struct compile_options {
    /// Stop with limit_error once more states than this are discovered; 0 = no count limit.
    std::uint64_t max_states = 0;
    /// Stop with limit_error once the game under construction needs more bytes than this;
    /// 0 = three quarters of the physical memory.
    std::uint64_t max_memory_bytes = 0;
    /// Worker threads; 0 = all cores. The game, its node and edge numbering included, is the same
    /// for every number of threads.
    unsigned threads = 0;
    /// While the game has fewer edges than this (not counting the replies copied from an earlier
    /// choice, see reuse_replies, but counting the choice), its states are expanded on the calling
    /// thread alone, without TBB (one thread does that for every game); 0 = use TBB from the start.
    std::uint64_t serial_below_edges = small_game_edges;
    /// Leave out of the states the variables whose current value no transition formula reads
    /// (see state_layout::stored), and merge the replies and moves that become equal. The verdict
    /// and the winning status of every valuation are the same either way.
    bool drop_unread_variables = true;
    /// Let a choice whose replies are bound to be those of an earlier one (the same move
    /// values and the same residual formulas) copy them instead of enumerating them again, where
    /// a trial shows that this saves work. The game is the same either way.
    bool reuse_replies = true;
    /// Called now and then from the calling thread while the game is built.
    std::function<void(const compile_progress&)> progress;
};

/// Builds the explicit game of `s`. A section without liveness lines gets the single goal
/// `true`, as in slugs. A liveness line over the current state alone that reads a variable no
/// transition formula reads (nor a line over the whole step) is read on the next state of
/// each step instead, which holds infinitely often on the same plays; stepper::satisfies reads
/// it so too. Throws limit_error when a limit of `options` is reached.
game compile(const spec& s, const compile_options& options = {});

/// The memory limit that a max_memory_bytes of 0 stands for, here and in solve_options and the
/// machines: three quarters of the physical memory.
std::uint64_t default_max_memory_bytes();

}  // namespace gr1x
