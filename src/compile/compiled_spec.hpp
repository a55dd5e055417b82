#pragma once
// A spec compiled once into what successor enumeration needs: the state layout, one
// section_solver per init and trans section, and the liveness goals as programs. Shared
// read-only by the game builder's threads and by on-the-fly exploration (stepper).

#include "compile/enumerator.hpp"
#include "compile/program.hpp"

#include <gr1x/game.hpp>
#include <gr1x/spec.hpp>

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace gr1x::detail {

// A liveness goal is a predicate over a step (s, x', y'). Most read only the target state
// (those on the source state are moved there); those are evaluated once per state, not once
// per edge.
struct goal_program {
    enum class reads { nothing, target, step } kind;
    program code;
};

struct compiled_spec {
    state_layout layout;
    std::uint32_t n;                // variables; slots are 2n
    std::vector<interval> domains;  // per slot
    std::vector<std::uint32_t> inputs, outputs;
    std::unique_ptr<section_solver> env_init, sys_init, env_trans, sys_trans;
    std::vector<goal_program> goals[2];       // [env, sys]
    std::vector<program> step_goal_programs;  // the goals that read the whole step: env's, then sys'

    std::vector<std::uint64_t> stored_mask;  // per state word: the bits of stored variables
    // Per state word: the bits of the inputs that tell initial groups apart, those stored and
    // those SYS_INIT reads. Initial inputs equal on these give the same group.
    std::vector<std::uint64_t> group_mask;
    bool drops_input = false;                // some input is not stored, so moves may coincide
    bool drops_output = false;               // some output is not stored
    // Some goal evaluated on the reply edges reads a variable that is not stored: replies that
    // reach the same state may then differ in their goal bits.
    bool replies_differ_in_goals = false;

    /// With `drop_unread`, variables whose current value no transition formula reads (nor a goal
    /// over the whole step) are not stored.
    compiled_spec(const spec& s, bool drop_unread);
    compiled_spec(const compiled_spec&) = delete;  // the section solvers refer to `layout`
    compiled_spec& operator=(const compiled_spec&) = delete;

    bool drops_variables() const { return drops_input || drops_output; }
    const std::vector<goal_program>& goals_of(player p) const { return goals[p == player::env ? 0 : 1]; }

    /// Sets the slots of `vars` from the packed state, as current values (offset 0) or next
    /// values (offset n).
    void load(std::span<interval> slots, std::span<const std::uint64_t> packed, std::uint32_t offset,
              const std::vector<std::uint32_t>& vars) const;
    /// Sets those slots back to their whole domain.
    void forget(std::span<interval> slots, std::uint32_t offset, const std::vector<std::uint32_t>& vars) const;
};

}  // namespace gr1x::detail
