#pragma once
// The game's states and their successors, built on demand one state at a time, for solvers
// that explore only the part of the game they need (solve/on_the_fly.cpp). The states and the
// replies of each choice are those compile() builds; the states are numbered in the order they
// are discovered, which here depends on the order they are expanded in. As in the game, states
// share a choice where the expander knows two moves to have the same replies (a reply
// template), and every move without a reply is the one choice without replies.

#include "compile/compiled_spec.hpp"
#include "compile/expander.hpp"
#include "compile/state_table.hpp"

#include <gr1x/compile.hpp>
#include <gr1x/game.hpp>
#include <gr1x/spec.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace gr1x::detail {

class successors {
public:
    /// Enumerates the initial states of `c`, which must outlive this; uses reuse_replies and
    /// max_states of `options` (drop_unread_variables is `c`'s).
    successors(const compiled_spec& c, const compile_options& options);

    const compiled_spec& compiled() const { return c_; }
    /// The initial states, grouped for the `ae` semantics.
    const initial_states& initial() const { return initial_; }
    /// States discovered so far: the initial ones and every reply target of the expanded ones.
    std::uint32_t discovered() const { return table_.size(); }
    /// State s, packed as in compiled().layout; valid until the next expand().
    std::span<const std::uint64_t> state(node_id s) const { return table_.state(s); }
    /// The id of a discovered state, or state_table::absent.
    std::uint32_t find(std::span<const std::uint64_t> state) const { return table_.find(state); }

    /// The ids of the choices of state s, one per legal move of the environment in the
    /// expander's order (ids repeat where moves share a choice), valid until the next
    /// expand(); expand each state once. Throws limit_error when more than max_states states
    /// are discovered.
    std::span<const std::uint32_t> expand(node_id s);
    /// The reply targets of a choice (discovered, not necessarily expanded).
    std::span<const node_id> replies(std::uint32_t choice) const {
        return std::span<const node_id>(targets_).subspan(replies_[choice].first, replies_[choice].last - replies_[choice].first);
    }

    /// Distinct choices made so far.
    std::uint64_t choices() const { return replies_.size(); }
    /// State -> choice edges: the moves of the expanded states.
    std::uint64_t moves() const { return moves_; }
    /// Reply edges: one per reply of each choice.
    std::uint64_t stored_replies() const { return targets_.size(); }
    std::uint64_t memory_bytes() const;

private:
    node_id insert(std::span<const std::uint64_t> state, std::uint64_t hash);
    std::uint32_t choice_without_replies();

    const compiled_spec& c_;
    std::uint64_t max_states_;
    state_table table_;
    initial_states initial_;
    expander expander_;
    expansion batch_;
    std::vector<std::uint64_t> packed_;  // the state being expanded: the table moves as it grows
    struct range {
        std::uint32_t first, last;  // [first, last)
    };
    std::vector<node_id> targets_;
    std::vector<range> replies_;                   // per choice: its range of targets_
    std::vector<std::uint32_t> template_choices_;  // per reply template of the expander: the choice that made it
    std::uint32_t without_replies_ = ~std::uint32_t{0};  // the choice without replies, once made
    std::vector<std::uint32_t> state_choices_;     // what expand() returns
    std::uint64_t moves_ = 0;
};

}  // namespace gr1x::detail
