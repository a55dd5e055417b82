#pragma once
// Packed states with dense ids in discovery order, and an open-addressing index over them.
// Single writer: only the builder's merge step touches it.

#include "core/release.hpp"

#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace gr1x::detail {

/// The hash the state table uses for a packed state; pure, so workers can compute it ahead.
inline std::uint64_t hash_state(std::span<const std::uint64_t> state) {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (std::uint64_t word : state) {
        h ^= word + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
        h ^= h >> 31;
        h *= 0xbf58476d1ce4e5b9ULL;
        h ^= h >> 29;
    }
    return h;
}

class state_table {
public:
    explicit state_table(std::uint32_t words) : words_(words), slots_(1024, 0) {}

    std::uint32_t size() const { return count_; }

    static constexpr std::uint32_t absent = ~std::uint32_t{0};

    /// The id of `state`, or absent.
    std::uint32_t find(std::span<const std::uint64_t> state) const {
        const std::uint64_t h = hash_state(state);
        const std::uint64_t tag = h & ~std::uint64_t{0xffffffff};
        const std::size_t mask = slots_.size() - 1;
        for (std::size_t i = home(tag);; i = (i + 1) & mask) {
            const std::uint64_t slot = slots_[i];
            if (slot == 0) return absent;
            const std::uint32_t id = static_cast<std::uint32_t>(slot) - 1;
            if ((slot & ~std::uint64_t{0xffffffff}) == tag && equal(states_.data() + std::size_t{id} * words_, state.data()))
                return id;
        }
    }

    /// How many inserts ahead callers prefetch: enough to hide a cache miss behind the inserts
    /// in between, few enough that the prefetched slots are still cached when reached.
    static constexpr std::size_t prefetch_distance = 8;

    /// Starts loading the slot where a state with hash `h` would be found.
    void prefetch(std::uint64_t h) const { __builtin_prefetch(&slots_[home(h)]); }

    /// The id of `state`, whose hash_state() is `h`, adding it when new.
    std::uint32_t insert(std::span<const std::uint64_t> state, std::uint64_t h) {
        if (2 * (std::uint64_t{count_} + 1) > slots_.size()) grow();
        const std::uint64_t tag = h & ~std::uint64_t{0xffffffff};
        const std::size_t mask = slots_.size() - 1;
        for (std::size_t i = home(tag);; i = (i + 1) & mask) {
            const std::uint64_t slot = slots_[i];
            if (slot == 0) {
                slots_[i] = tag | (std::uint64_t{count_} + 1);
                states_.insert(states_.end(), state.begin(), state.end());
                return count_++;
            }
            if ((slot & ~std::uint64_t{0xffffffff}) == tag) {
                const std::uint32_t id = static_cast<std::uint32_t>(slot) - 1;
                if (equal(states_.data() + std::size_t{id} * words_, state.data())) return id;
            }
        }
    }

    /// State `id`, words_ words; valid until the next insert.
    std::span<const std::uint64_t> state(std::uint32_t id) const { return {states_.data() + std::size_t{id} * words_, words_}; }

    /// A copy of the states [begin, end), words_ words each.
    std::vector<std::uint64_t> copy_states(std::uint32_t begin, std::uint32_t end) const {
        return {states_.begin() + std::size_t{begin} * words_, states_.begin() + std::size_t{end} * words_};
    }

    /// Hands the packed states over and drops the index.
    std::vector<std::uint64_t> release_states() {
        release(slots_);
        return std::move(states_);
    }

    std::size_t memory_bytes() const { return (slots_.capacity() + states_.capacity()) * sizeof(std::uint64_t); }

private:
    bool equal(const std::uint64_t* a, const std::uint64_t* b) const {
        return words_ == 1 ? *a == *b : std::memcmp(a, b, words_ * sizeof(std::uint64_t)) == 0;
    }

    // A slot holds its state's tag, the hash's high half, which also picks the home slot:
    // growing then reads no state. Past 2^32 slots the high slots go unused, and probing still
    // finds every state.
    std::size_t home(std::uint64_t tag) const { return (tag >> 32) & (slots_.size() - 1); }

    void grow() {
        std::vector<std::uint64_t> old(slots_.size() * 2, 0);
        old.swap(slots_);
        const std::size_t mask = slots_.size() - 1;
        for (std::uint64_t slot : old) {
            if (slot == 0) continue;
            std::size_t i = home(slot);
            while (slots_[i] != 0) i = (i + 1) & mask;
            slots_[i] = slot;
        }
    }

    std::uint32_t words_;
    std::uint32_t count_ = 0;
    std::vector<std::uint64_t> slots_;
    std::vector<std::uint64_t> states_;
};

}  // namespace gr1x::detail
