#pragma once
// Ids by keys of a fixed number of 32-bit words, for the expanders' lookups that come once per
// move (the late residuals by their values, the moves' templates by class and values). An
// open-addressed index of entry numbers over the entries, each its key's words then its id, in
// the order they were inserted: moves mostly meet entries made shortly before, which then lie
// near each other, and the index (4 bytes a slot) stays in the caches where a table with the
// entries in its slots did not (cinderella_stepmother n5c2_7_by_4: 11 % slower, 4 MiB of slots).
// std::unordered_map divided by a prime twice and followed a node (the same spec: half of
// late_residual_of's time); words_by_ids, for keys of any length, keeps them apart from its
// entries, one cache miss more (lift_12 on one thread: 4 % slower).

#include "compile/same_ids.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace gr1x::detail {

class id_by_key {
public:
    static constexpr std::uint32_t absent = ~std::uint32_t{0};

    explicit id_by_key(std::uint32_t key_words) : stride_(key_words + 1) {}

    /// The id stored for `key` (of key_words words), or absent.
    std::uint32_t find(std::span<const std::uint32_t> key) const {
        if (slots_.empty()) return absent;
        for (std::size_t i = slot_of(key);; i = next(i)) {
            if (slots_[i] == absent) return absent;
            const std::uint32_t* e = entry(slots_[i]);
            if (same_ids(key, e)) return e[key.size()];
        }
    }

    /// Stores `id` (not `absent`) for `key`, which must be absent.
    void insert(std::span<const std::uint32_t> key, std::uint32_t id) {
        // At most a quarter of the slots in use: a probe that meets another key costs a cache
        // miss on its entry (half full, cinderella_stepmother n5c2_7_by_4 took 8 % longer, lift_12
        // 5 %; an eighth full, the index outgrew the caches).
        if (4 * (size() + 1) > slots_.size()) grow();
        slots_[free_slot(key)] = static_cast<std::uint32_t>(size());
        entries_.insert(entries_.end(), key.begin(), key.end());
        entries_.push_back(id);
    }

    /// For keys of two words.
    std::uint32_t find(std::uint64_t key) const { return find(split(key)); }
    void insert(std::uint64_t key, std::uint32_t id) { insert(split(key), id); }

    std::size_t size() const { return entries_.size() / stride_; }

    /// Forgets every entry, keeping the memory: tables start anew often, and growing one again
    /// from nothing costs its rehashes and fresh pages.
    void clear() {
        std::fill(slots_.begin(), slots_.end(), absent);
        entries_.clear();
    }

private:
    std::size_t next(std::size_t i) const { return (i + 1) & (slots_.size() - 1); }
    const std::uint32_t* entry(std::uint32_t k) const { return entries_.data() + std::size_t{k} * stride_; }

    static std::array<std::uint32_t, 2> split(std::uint64_t key) {
        return {static_cast<std::uint32_t>(key), static_cast<std::uint32_t>(key >> 32)};
    }

    // Keys pack small values at fixed shifts: multiplying alone (Fibonacci hashing) left them in
    // runs, 2.7 probes a lookup in fastslow_ICRA, where the xor-shifts first make it 1.15.
    std::size_t slot_of(std::span<const std::uint32_t> key) const {
        std::uint64_t h = 0;
        for (std::uint32_t word : key) h = (h ^ word) * 0x9e3779b97f4a7c15ULL;
        h ^= h >> 33;
        h *= 0xff51afd7ed558ccdULL;
        h ^= h >> 33;
        return static_cast<std::size_t>(h) & (slots_.size() - 1);
    }

    std::size_t free_slot(std::span<const std::uint32_t> key) const {
        std::size_t i = slot_of(key);
        while (slots_[i] != absent) i = next(i);
        return i;
    }

    void grow() {
        slots_.assign(std::max<std::size_t>(64, 2 * slots_.size()), absent);
        for (std::uint32_t k = 0; k < size(); ++k) slots_[free_slot(std::span(entry(k), stride_ - 1))] = k;
    }

    std::uint32_t stride_;                // an entry's words: the key's, then the id
    std::vector<std::uint32_t> slots_;    // entry numbers, or absent
    std::vector<std::uint32_t> entries_;  // in the order of insertion
};

}  // namespace gr1x::detail
