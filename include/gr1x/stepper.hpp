#pragma once
/// \file
/// On-the-fly exploration of a spec's plays over full valuations (every variable, also
/// those a compiled game leaves out): the initial valuations, the legal moves of the
/// environment and the legal replies of the system, and which liveness goals a step meets.
/// Strategy extraction and the interactive game walk plays with it, without building the game.

#include <gr1x/game.hpp>
#include <gr1x/spec.hpp>

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace gr1x {

class stepper {
public:
    explicit stepper(const spec& s);
    ~stepper();
    stepper(const stepper&) = delete;
    stepper& operator=(const stepper&) = delete;

    /// Packs full valuations: every variable is stored.
    const state_layout& layout() const;
    std::uint32_t words() const { return layout().words; }

    /// The initial valuations, grouped as game::initial() groups them: one group per input
    /// valuation x allowed by ENV_INIT, holding the full states (x, y) that SYS_INIT allows.
    struct initial_group {
        std::vector<std::uint64_t> inputs;  ///< x (packed, outputs 0)
        std::vector<std::uint64_t> states;  ///< the full states (x, y), words() words each
    };
    std::vector<initial_group> initial_groups();

    struct move {
        std::vector<std::uint64_t> inputs;   ///< the next inputs x' (packed, outputs 0)
        std::vector<std::uint64_t> replies;  ///< the legal next states (x', y'), words() words each
    };
    /// The environment's legal moves from the full state `state`, each with the system's
    /// legal replies, in the order compile() enumerates them.
    std::vector<move> moves(std::span<const std::uint64_t> state);

    std::size_t goal_count(player p) const;
    /// Whether the step from `from` to `to` satisfies goal `goal` of player `p`, as the compiled
    /// game reads it (a line moved to the next state, see compile(), is read on `to`).
    bool satisfies(player p, std::size_t goal, std::span<const std::uint64_t> from, std::span<const std::uint64_t> to);

private:
    struct impl;
    std::unique_ptr<impl> impl_;
};

}  // namespace gr1x
