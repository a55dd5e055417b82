#pragma once
// Enumerates the assignments of a set of "free" slots that satisfy a conjunction, given
// known values for the other slots: the legal environment moves x' of a state, the legal
// system replies y' of a state and move, or the initial inputs and outputs.
//
// Per call: every conjunct is specialized to the known slots, the residual being looked up
// in a cache keyed by the known values in its support. The residuals then fall apart into
// groups that share no free slot; each group is solved separately (and cached by the set of
// its residuals) by assigning its slots one by one, splitting integer domains in halves and
// pruning with interval evaluation. The solutions are the product of the groups' solutions.

#include "compile/program.hpp"

#include <gr1x/game.hpp>

#include <cstdint>
#include <memory>
#include <span>
#include <unordered_map>
#include <vector>

namespace gr1x::detail {

class section_solver {
public:
    /// `free_slots` in the order their solutions are enumerated (ascending values, the first
    /// slot varying slowest); `layout` packs the solutions.
    section_solver(std::vector<program> conjuncts, std::vector<slot_id> free_slots, const state_layout& layout);

    struct component {
        std::vector<slot_id> vars;             // free slots, ascending free index
        std::vector<std::uint32_t> residuals;  // residual ids, sorted
    };

    /// Caches and scratch space of one thread.
    class workspace {
    public:
        std::uint32_t intern(program&& p);
        /// Drops every cache once they hold too much; they only speed things up.
        void trim();
        std::uint32_t find(std::uint32_t x);

        struct code_hash {
            std::size_t operator()(const std::vector<instruction>& code) const;
        };
        struct ids_hash {
            std::size_t operator()(const std::vector<std::uint32_t>& ids) const;
        };

        evaluator eval;
        std::vector<program> residuals{program{{{.value = 1}}, {}}, program{{{.value = 0}}, {}}};  // ids 0, 1
        std::unordered_map<std::vector<instruction>, std::uint32_t, code_hash> residual_ids;
        std::vector<std::unordered_map<std::uint64_t, std::uint32_t>> by_known_values;  // per conjunct
        std::unordered_map<std::vector<std::uint32_t>, std::vector<std::uint64_t>, ids_hash> component_solutions;
        std::vector<std::vector<std::uint64_t>> domain_values;  // per free slot, built on first use
        std::size_t cached_words = 0;

        // Scratch reused across calls.
        std::vector<std::uint32_t> active;
        std::vector<std::uint32_t> union_find;
        std::vector<std::int32_t> component_of_root;
        std::vector<component> components;
        std::vector<std::span<const std::uint64_t>> parts;
        std::vector<std::uint64_t> combined;
    };
    std::unique_ptr<workspace> make_workspace() const;

    /// Appends each solution to `out` as a packed partial state (layout.words words holding
    /// only the free variables). `slots` must hold single values for every slot a conjunct
    /// reads apart from the free ones, and the full domain for the free slots; it is left so.
    void solve(workspace& ws, std::span<interval> slots, std::vector<std::uint64_t>& out) const;

private:
    struct conjunct_info {
        program code;
        std::vector<slot_id> known_support;  // support minus the free slots
        bool cacheable;                       // the known values fit a 64-bit key
    };

    std::uint32_t residual_of(workspace& ws, std::uint32_t c, std::span<const interval> slots) const;
    void solve_component(workspace& ws, std::span<interval> slots, const component& comp,
                         std::vector<std::uint64_t>& solutions) const;
    std::span<const std::uint64_t> all_values(workspace& ws, std::uint32_t free_index) const;

    std::vector<conjunct_info> conjuncts_;
    std::vector<slot_id> free_slots_;
    std::vector<std::int32_t> free_index_of_slot_;  // -1 when not free
    const state_layout& layout_;
    std::uint32_t num_vars_;
};

}  // namespace gr1x::detail
