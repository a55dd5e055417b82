#pragma once
/// \file
/// Realizability of a safety spec without building its whole game.
///
/// Where every liveness line of the system is `true` (no line at all, as in slugs' generated
/// safety families), the system wins a play exactly by never being deadlocked, whatever the
/// environment's assumptions, so the winning states are the greatest fixpoint
///
///     W = νZ. { s : every legal move x' of s has a legal reply y' with (x', y') in Z }
///
/// This evaluates that fixpoint locally, from the initial condition outwards, in the manner of
/// Liu and Smolka's local algorithm for Boolean equation systems: a state is taken to be
/// winning until shown to lose; each of its choices relies on one reply at a time (one into a
/// state already expanded where there is one); a state is expanded only when a choice relies
/// on it; and a state shown to lose (a choice whose every reply loses) makes the choices that
/// relied on it pick another reply. It stops when the initial condition is lost, or when
/// every state some choice relies on is expanded, which makes those states a set the system
/// can stay in: the verdict is exact either way, while the states explored may be a small part
/// of the reachable ones (a realizable spec needs one winning strategy's states, and those of
/// the losing replies tried before: bench/README.md). The states are those compile() builds,
/// in another numbering.

#include <gr1x/compile.hpp>
#include <gr1x/solve.hpp>
#include <gr1x/spec.hpp>
#include <gr1x/strategy.hpp>

#include <cstdint>
#include <optional>

namespace gr1x {

struct on_the_fly_options {
    init_mode init = init_mode::ae;
    /// max_states (counted as states discovered), max_memory_bytes, drop_unread_variables,
    /// reuse_replies and progress apply as in compile(); the exploration runs on the calling
    /// thread, so `threads` is not read.
    compile_options compile;
    /// Also give the system's strategy when the spec is realizable. The states are then stored
    /// whole (compile.drop_unread_variables is not applied), so that its nodes hold every value.
    bool want_strategy = false;
    /// Also give the environment's counterstrategy when the spec is unrealizable. Its nodes are
    /// full valuations, stepped through the spec after the exploration. With both machines
    /// wanted and unread variables dropped, a realizable spec is explored twice: first with
    /// them dropped, then whole for the strategy (whose figures the result then gives).
    bool want_counterstrategy = false;
};

struct on_the_fly_result {
    bool realizable = false;
    std::uint64_t states = 0;          ///< discovered: initial, or a reply of an expanded state
    std::uint64_t expanded_states = 0;  ///< whose choices were built
    std::uint64_t choices = 0;          ///< of the expanded states; moves known to have the same replies share one
    std::uint64_t edges = 0;            ///< the expanded states' moves (state -> choice edges) and the choices' replies
    std::uint64_t initial_states = 0;
    std::uint64_t env_goals = 0, sys_goals = 0;  ///< as compile() would give the game
    std::uint64_t reply_visits = 0;              ///< replies inspected while choosing what to rely on
    /// With options.want_strategy and a realizable spec: one node per state the solution relies on
    /// (from the initial states the mode asks for, one per allowed input under `ae`), each
    /// answering every legal move with the reply its move relied on at the end (goal and rank
    /// 0). Memoryless, and not reduced.
    gr1x::strategy machine;
    /// With options.want_counterstrategy and an unrealizable spec: from the initial states
    /// shown to lose (under `ae`, every initial state of one input), each node a valuation whose
    /// state was shown to lose, making the move, of those whose replies all lost, nearest to a
    /// deadlock over the states explored, so that every play ends in a deadlock node
    /// (blocked_goal and env_goal none). Not reduced.
    gr1x::counterstrategy counter;
};

/// The verdict of `s` under `options.init`, or nullopt when some liveness line of the system
/// is not `true` (then only the whole game decides: compile() and solve()). Throws
/// limit_error when a limit of `options.compile` is reached, the memory limit also while a
/// machine is built (writing it out is not counted).
std::optional<on_the_fly_result> solve_on_the_fly(const spec& s, const on_the_fly_options& options = {});

}  // namespace gr1x
