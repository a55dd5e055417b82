#pragma once
/// \file
/// Why a specification cannot be implemented (Raman & Kress-Gazit, Algorithm 1), for both
/// players, decided on explicit games: unsatisfiable versus unrealizable, system versus
/// environment, initial condition, safety (deadlock) or liveness (livelock), with the
/// sentences to blame, a minimal core of them, and an explanation a person can follow.

#include <gr1x/compile.hpp>
#include <gr1x/diagnostic.hpp>
#include <gr1x/solve.hpp>
#include <gr1x/spec.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gr1x {

/// CONTRACT §5's finding codes.
enum class finding_code : std::uint8_t {
    trivial_strategy,       ///< synthesizable, but the strategy never moves (the environment cannot)
    init_unsat,             ///< the player's initial condition is unsatisfiable
    trans_unsat,            ///< initial condition and one-step safety are inconsistent
    trans_unsat_multistep,  ///< every play deadlocks the player, whatever the opponent does
    goal_unsat,             ///< a liveness line is unsatisfiable by itself
    goal_trans_unsat,       ///< a liveness line cannot hold infinitely often under the player's safety
    safety_unrealizable,    ///< the opponent can force the player into a deadlock
    goal_unrealizable,      ///< the opponent can keep the player from this liveness line (livelock)
};
std::string_view finding_code_name(finding_code c);

/// "paper": a check of Algorithm 1 as the paper states it; "exact": a complete check on the
/// explicit game (cooperative runs found with strongly connected components).
enum class finding_method : std::uint8_t { paper, exact };
std::string_view finding_method_name(finding_method m);

/// A conjunct of the spec, named by section and index.
struct conjunct_ref {
    section in = section::sys_trans;
    std::uint32_t index = 0;
    friend bool operator==(const conjunct_ref&, const conjunct_ref&) = default;
    friend auto operator<=>(const conjunct_ref&, const conjunct_ref&) = default;
};

/// A full valuation, one value per spec variable (declaration order).
using valuation = std::vector<std::int64_t>;

/// How the failure plays out.
struct explanation {
    /// Deadlock: a shortest forcing play, from an initial state to the state in which the
    /// environment's last move (its inputs are in `final_inputs`) leaves the system no legal reply.
    /// Each step lists the state reached; the environment's choices are forced, the
    /// system's are any legal ones (the shortest the environment can guarantee).
    std::vector<valuation> play;
    valuation final_inputs;
    /// Deadlock: the safety conjuncts that together forbid every reply at the end.
    std::vector<conjunct_ref> blocking;
    /// Livelock: the states of the trap the environment keeps the play in (a strongly
    /// connected part of the counterstrategy), the distinct input valuations it cycles
    /// through there, and the goal never reached.
    std::vector<valuation> trap;
    std::vector<valuation> recurring_inputs;
    std::optional<std::uint32_t> unreached_goal;
};

struct finding {
    finding_code code = finding_code::init_unsat;
    player who = player::sys;              ///< whose part of the spec fails
    std::optional<std::uint32_t> goal;     ///< index into that player's liveness section
    finding_method method = finding_method::paper;
    std::string message;                   ///< one sentence (LTLMoP's wording where it had one)
    std::vector<conjunct_ref> blamed;      ///< the sections LTLMoP flags (paper Fig. 3), in spec order
    std::optional<std::vector<conjunct_ref>> core;  ///< the minimal core, when computed
    std::optional<gr1x::explanation> explanation;
};

struct analyze_progress {
    std::string_view check;      ///< what is being asked, e.g. "the system's part alone"
    std::uint32_t games = 0;     ///< games built so far, the one being built included
    compile_progress building;   ///< how far the current game is built
};

struct analyze_options {
    init_mode init = init_mode::all;
    unsigned threads = 0;
    bool cores = true;          ///< compute a minimal core per unrealizable/unsatisfiable system finding
    bool explanations = true;   ///< compute the deadlock play / livelock trap
    std::uint64_t max_states = 0;  ///< per game built (0 = no limit); throws limit_error beyond
    /// Per game built and solved, as compile_options::max_memory_bytes and
    /// solve_options::max_memory_bytes (0 = three quarters of the physical memory).
    std::uint64_t max_memory_bytes = 0;
    bool drop_unread_variables = true;  ///< as compile_options::drop_unread_variables
    /// Called now and then from the calling thread: as each game is started, and while it is
    /// built (as compile_options::progress).
    std::function<void(const analyze_progress&)> progress;
};

struct analysis {
    bool synthesizable = false;
    bool trivial = false;  ///< synthesizable, and the strategy has no transitions
    std::vector<finding> findings;
    std::uint32_t games_solved = 0;  ///< games built and solved along the way
};

/// Analyzes `s`. Never prints. Environment-side findings are reported also when `s` is
/// synthesizable (the robot then wins only because the environment fails).
analysis analyze(const spec& s, const analyze_options& options = {});

/// The spec with only the conjuncts `keep` accepts (all sections); the variables stay.
spec restrict_spec(const spec& s, const std::function<bool(conjunct_ref)>& keep);

/// Deletion-based minimal core of the conjuncts in `candidates`: their sentences are tried in
/// spec order, and each is dropped for good when `fails` still holds for the spec without it
/// and the sentences dropped before (one call of `fails` per test; conjuncts not in
/// `candidates` always stay). A sentence is the conjuncts of one source line; all LTLMoP
/// topology conjuncts (text "topology: ...") form one sentence, other conjuncts without a line
/// one each. The result is minimal: removing any one of its sentences makes `fails` false (a
/// sentence kept before a later removal is tested again, so this holds also when `fails` is
/// not monotone). It need not be a minimum: a smaller core may exist. Sorted by section, then
/// index. `fails(s)` must hold for `s` itself.
std::vector<conjunct_ref> minimal_core(const spec& s, const std::vector<conjunct_ref>& candidates,
                                       const std::function<bool(const spec&)>& fails);

/// The explanation of a system failure under `mode`: a deadlock play when the environment
/// can force a deadlock from the initial condition, else the livelock trap of its
/// counterstrategy. Empty when the system wins.
///
/// Valuations are full (every variable, also those no formula reads and the game leaves out).
/// Deadlock: the start is the forced one nearest to the deadlock (under `ae` an initial input
/// all of whose initial states are unsafe, with the system's longest-lasting output); the
/// environment takes its first move that brings every reply a round nearer, the system the
/// reply that lasts longest (the first of them), so the play is as long as the environment's
/// guarantee. `final_inputs` holds the last move's inputs with the outputs of the last state;
/// `blocking` is a minimal set of SYS_TRANS conjuncts (by deletion, in index order) that still
/// leave no reply to that move. When an allowed initial input has no allowed initial output
/// (`ae`), the play is empty and `blocking` names SYS_INIT conjuncts instead.
/// Livelock: the trap is the first non-trivial strongly connected part of the counterstrategy
/// that a breadth-first search from its initial nodes meets; in `recurring_inputs` the outputs
/// are at their lowest values.
/// The game is built with `options`, whose threads and memory limit also serve the solve.
explanation explain_system_failure(const spec& s, init_mode mode, const compile_options& options = {});

/// Why a move is impossible: a minimal set of the conjuncts of `sec` (by deletion, in index
/// order; the other sections stay whole) under which it still is. SYS_TRANS: the environment's
/// move to the inputs of `inputs` from the full valuation `state` has no legal reply;
/// ENV_TRANS: `state` has no legal environment move at all; SYS_INIT: the initial inputs of
/// `inputs` have no allowed initial output (`state` is not read). Throws usage_error when
/// the move is not blocked or `sec` is another section.
std::vector<conjunct_ref> blocking_conjuncts(const spec& s, section sec, const valuation& state, const valuation& inputs);

}  // namespace gr1x
