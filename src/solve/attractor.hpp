#pragma once
// Counter-based attractors on the bipartite game, each linear in the edges it touches.
// Frontiers are swept level by level; a large level is split over threads, with atomic
// counters and atomic set insertion, so the result (and every level) is the same as with one
// thread.

#include <gr1x/game.hpp>
#include <gr1x/state_set.hpp>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace gr1x::detail {

/// Below this many states a level is swept on one thread (and a set of fewer than four times
/// as many is visited on one).
inline constexpr std::size_t parallel_level = 4096;

/// One number per node, as narrow as the game allows (see counter_bytes): only the vector of
/// that width is sized. Several sweeps run at once, each with its own numbers: narrow ones keep
/// them small next to the game.
struct narrow_numbers {
    narrow_numbers(std::size_t size, std::uint32_t bytes);

    std::vector<std::uint8_t> n8;
    std::vector<std::uint16_t> n16;
    std::vector<std::uint32_t> n32;
};

/// Memory one sweep needs: a counter per choice node (or state) and two frontiers.
struct sweep_scratch {
    /// With `size` counters of `bytes` bytes each.
    sweep_scratch(std::size_t size, std::uint32_t bytes) : counters(size, bytes) {}

    narrow_numbers counters;
    std::vector<node_id> frontier;
    std::vector<node_id> next;
};

/// Bytes (1, 2 or 4) a counter needs on `g`: it must hold the replies of any choice and the
/// choices of any state.
std::uint32_t counter_bytes(const game& g);

/// Hands out scratch memory to concurrent sweeps (a thread-local buffer is not safe: a thread
/// that waits inside a nested parallel loop may start another sweep). Every scratch it hands
/// out has all its counters at 0, and every sweep gives its scratch back so: the assumption
/// trap touches only the counters of the states it looks at.
class scratch_pool {
public:
    /// Scratch for every sweep on `g`: a counter per state or per choice, of counter_bytes(g).
    explicit scratch_pool(const game& g);
    std::uint32_t counter_bytes() const { return bytes_; }

    class lease {
    public:
        lease(scratch_pool& pool, std::unique_ptr<sweep_scratch> s) : pool_(pool), s_(std::move(s)) {}
        lease(const lease&) = delete;
        lease& operator=(const lease&) = delete;
        ~lease() { pool_.give_back(std::move(s_)); }
        sweep_scratch& operator*() { return *s_; }
        sweep_scratch* operator->() { return s_.get(); }

    private:
        scratch_pool& pool_;
        std::unique_ptr<sweep_scratch> s_;
    };

    lease acquire();

private:
    void give_back(std::unique_ptr<sweep_scratch> s);

    std::size_t counters_;
    std::uint32_t bytes_;
    std::mutex mutex_;
    std::vector<std::unique_ptr<sweep_scratch>> free_;
};

struct sweep_stats {
    std::atomic<std::uint64_t> edge_visits{0};
};

/// States from which the environment can force the system into a deadlock (a choice node
/// without replies). Their complement is the safety-winning region νZ. cpre(Z).
/// level[s] = the round that reached s (0: a move without replies); an empty `level`
/// records nothing.
bit_set deadlock_losing(const game& g, std::vector<std::uint32_t>& level, sweep_scratch& scratch, sweep_stats& stats);

/// For the states of `open` (= Z minus the states already known to reach goal j), the set C
/// of states from which the environment wins the inner game of environment goal i:
/// C = μC. { s | some choice c of s has no `good` reply and every reply of c either
///               satisfies the assumption, or leaves Z, or enters C }.
/// The greatest fixpoint X_i of the GR(1) formula is open \ C.
///
/// One object serves all rounds of one goal's least fixpoint. From round to round `open` only
/// loses the states that joined Y and `good` only gains the choices into them, so C only
/// shrinks. Each state of C keeps the choice that put it there (its witness); a round drops the
/// states that joined Y or whose witness turned good, then, transitively, those whose witness
/// has a reply (staying in Z without the assumption) into a dropped state, and derives C again
/// from the states kept, looking only at the dropped states still open. Every state kept is
/// still in C (its witness's replies lead to states kept, derived before it), and C is the least
/// fixpoint above them, so a round costs the edges around the states that changed instead of
/// every edge of `open`. When more than half of C would go, the round derives C anew.
class assumption_trap {
public:
    /// `assumption` is the assumption over the reply edges and `assumption_by_target` the same
    /// in backward order (see by_target). Each round leases its scratch from `pool`.
    assumption_trap(const game& g, const bit_set& z, const bit_set& assumption, const bit_set& assumption_by_target,
                    scratch_pool& pool);

    /// C for this round. `fresh` = the states that joined Y in the last round and `turned_good`
    /// the choices (numbered from 0) that turned good by a reply into them, both empty in the
    /// first round; `good_choice` marks the choices with a reply that reaches the goal or Y.
    /// level[s] grows along derivations: each reply of the witness of s that stays in Z without
    /// the assumption leads to a state of C with a lower level; an empty `level` records nothing.
    const bit_set& update(const bit_set& open, const bit_set& fresh, const bit_set& turned_good,
                          const bit_set& good_choice, std::vector<std::uint32_t>& level, sweep_stats& stats);

private:
    template <class Counter>
    bit_set drop_invalid(const bit_set& open, const bit_set& fresh, const bit_set& turned_good,
                         const Counter* witness, sweep_scratch& scratch, sweep_stats& stats);
    // Out of line: inlined into update() (which GCC 12 does once update has two call sites of
    // its round), the solve of patrol_96 took 8% longer.
    template <class Counter>
    [[gnu::noinline]] void derive(const bit_set& candidates, const bit_set& good_choice,
                                  std::vector<std::uint32_t>& level, sweep_scratch& scratch, sweep_stats& stats,
                                  Counter* counter, Counter* witness);

    const game& g_;
    const bit_set& z_;
    const bit_set& assumption_;
    const bit_set& assumption_by_target_;
    scratch_pool& pool_;
    bit_set trap_;
    // Per state of trap_: the choice that put it there, as its place among the state's choices
    // (fewer than 2^(8 * bytes), see counter_bytes).
    narrow_numbers witness_;
    std::uint32_t next_level_ = 0;
    bool started_ = false;
};

/// After the states of `fresh` joined Y: marks the choices with a reply into them good, and
/// those that were not good before in `turned_good` too (both numbered from 0). Returns the
/// edges looked at.
std::uint64_t mark_good(const game& g, const bit_set& fresh, bit_set& good_choice, bit_set& turned_good);

/// Marks in `good_choice` (numbered from 0) every choice with a reply in `goal` that ends in Z.
/// Returns the edges looked at.
std::uint64_t mark_goal_choices(const game& g, const bit_set& goal, const bit_set& z, bit_set& good_choice);

/// A set of reply edges renumbered in the order of game::replies_by_target.
bit_set by_target(const game& g, const bit_set& replies);

/// The system attractor inside Z to the reply edges in `goal` that end in Z:
/// μY. cpre((goal ∧ Z') ∨ Y'). rank[s] = the level at which s joined (no_rank outside);
/// an empty `rank` records nothing.
/// This is the least fixpoint for one system goal when the only environment goal always holds.
bit_set goal_attractor(const game& g, const bit_set& z, const bit_set& goal, std::vector<std::uint32_t>& rank,
                       sweep_scratch& scratch, sweep_stats& stats);

}  // namespace gr1x::detail
