#pragma once
// Walking plays over full valuations (gr1x::stepper) on top of a compiled game: strategy
// extraction and failure explanations map each valuation to the game state it projects to
// (the game leaves out the variables no transition formula reads) to read what the solver recorded.

#include "compile/state_table.hpp"

#include <gr1x/error.hpp>
#include <gr1x/game.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace gr1x::detail {

using packed = std::vector<std::uint64_t>;

/// The bits of the variables `wanted` accepts.
template <class Wanted>
packed mask_of(const state_layout& l, Wanted&& wanted) {
    packed mask(l.words, 0);
    for (std::uint32_t v = 0; v < l.variables.size(); ++v)
        if (wanted(v) && l.fields[v].width > 0) mask[l.fields[v].word] |= ((std::uint64_t{1} << l.fields[v].width) - 1) << l.fields[v].shift;
    return mask;
}

/// Maps full valuations (packed as the stepper packs them, which places every variable where
/// the game's layout does) to the game states they project to.
class projection {
public:
    explicit projection(const game& g)
        : table_(g.layout().words), mask_(mask_of(g.layout(), [&](std::uint32_t v) { return g.layout().stored[v]; })) {
        for (node_id s = 0; s < g.num_states(); ++s) table_.insert(g.packed(s), hash_state(g.packed(s)));
    }

    node_id state_of(std::span<const std::uint64_t> full) {
        for (std::size_t k = 0; k < mask_.size(); ++k) scratch_[k] = full[k] & mask_[k];
        const std::uint32_t s = table_.find(scratch_);
        if (s == state_table::absent) throw internal_error("a reachable valuation is not a state of the game");
        return s;
    }

private:
    state_table table_;
    packed mask_;
    packed scratch_ = packed(mask_.size());
};

/// The values of a packed valuation, one per variable.
inline std::vector<std::int64_t> values_of(const state_layout& layout, std::span<const std::uint64_t> packed_state) {
    std::vector<std::int64_t> v;
    for (std::uint32_t var = 0; var < layout.variables.size(); ++var) v.push_back(layout.value(packed_state, var));
    return v;
}

/// Packs the values of the variables `wanted` accepts (the others stay 0).
template <class Wanted>
packed packed_of(const state_layout& layout, const std::vector<std::int64_t>& values, Wanted&& wanted) {
    packed out(layout.words, 0);
    for (std::uint32_t var = 0; var < layout.variables.size(); ++var)
        if (wanted(var)) layout.store(out, var, values[var]);
    return out;
}

/// The k-th valuation of a list of packed valuations, `w` words each.
inline std::span<const std::uint64_t> item(const packed& list, std::size_t k, std::uint32_t w) {
    return std::span<const std::uint64_t>(list).subspan(k * w, w);
}

}  // namespace gr1x::detail
