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

/// Memory one sweep needs: a counter per choice node (or state) and two frontiers. Counters are
/// as narrow as the game allows (see counter_bytes); only the vector of that width is sized.
/// Several sweeps run at once, each with its own counters: narrow ones keep them small next to the game.
struct sweep_scratch {
    /// With `counters` counters of `bytes` bytes each.
    sweep_scratch(std::size_t counters, std::uint32_t bytes);

    std::vector<std::uint8_t> counter8;
    std::vector<std::uint16_t> counter16;
    std::vector<std::uint32_t> counter32;
    std::vector<node_id> frontier;
    std::vector<node_id> next;
};

/// Bytes (1, 2 or 4) a counter needs on `g`: it must hold the replies of any choice and the
/// choices of any state.
std::uint32_t counter_bytes(const game& g);

/// Hands out scratch memory to concurrent sweeps (a thread-local buffer is not safe: a thread
/// that waits inside a nested parallel loop may start another sweep).
class scratch_pool {
public:
    scratch_pool(std::size_t counters, std::uint32_t bytes) : counters_(counters), bytes_(bytes) {}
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

/// For every choice of a state in Z, the replies that neither satisfy `assumption` nor leave Z:
/// what assumption_trap counts down, into `staying`'s counters. They depend on Z and the
/// assumption only, so every round of every goal's least fixpoint in an outer iteration starts
/// from the same counts.
void count_staying(const game& g, const bit_set& z, const bit_set& assumption, sweep_scratch& staying,
                   sweep_stats& stats);

/// For the states of `open` (= Z minus the states already known to reach goal j), the set C
/// of states from which the environment wins the inner game of environment goal i:
/// C = μC. { s | some choice c of s has no `good` reply and every reply of c either
///               satisfies `assumption`, or leaves Z, or enters C }.
/// `good_choice` marks the choice nodes with a reply that reaches the goal or Y; `staying` holds
/// count_staying's counts for Z and the assumption, and `assumption_by_target` is the
/// assumption over the reply edges in backward order (see by_target), which the sweep reads
/// front to back. The greatest fixpoint X_i of the GR(1) formula is open \ C. level[s] = the
/// round that reached s (0: the environment has a move all of whose replies satisfy the
/// assumption or leave Z); an empty `level` records nothing.
bit_set assumption_trap(const game& g, const bit_set& open, const bit_set& good_choice, const sweep_scratch& staying,
                        const bit_set& assumption_by_target, std::vector<std::uint32_t>& level,
                        sweep_scratch& scratch, sweep_stats& stats);

/// A set of reply edges renumbered in the order of game::replies_by_target.
bit_set by_target(const game& g, const bit_set& replies);

/// The system attractor inside Z to the reply edges in `goal` that end in Z:
/// μY. cpre((goal ∧ Z') ∨ Y'). rank[s] = the level at which s joined (no_rank outside);
/// an empty `rank` records nothing.
/// This is the least fixpoint for one system goal when the only environment goal always holds.
bit_set goal_attractor(const game& g, const bit_set& z, const bit_set& goal, std::vector<std::uint32_t>& rank,
                       sweep_scratch& scratch, sweep_stats& stats);

}  // namespace gr1x::detail
