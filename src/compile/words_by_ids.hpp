#pragma once
// A memo from a list of ids (residual ids) to a list of words (packed solutions), for the
// enumerator's caches. Keys and values live in pooled arrays and the index is open-addressed,
// so a lookup allocates nothing and dropping the whole memo frees nothing: node-based maps
// keyed by vectors spent more time in malloc and rehashing than in the lookups themselves.
// Values stay where they are until clear(), so spans to them may be held across inserts.

#include "compile/same_ids.hpp"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace gr1x::detail {

class words_by_ids {
public:
    /// The words stored for `key`, or nullptr; the pointer (not the span) is valid until the next insert.
    const std::span<const std::uint64_t>* find(std::span<const std::uint32_t> key) const {
        if (slots_.empty()) return nullptr;
        const std::uint64_t h = hash(key);
        const std::size_t mask = slots_.size() - 1;
        for (std::size_t i = h & mask;; i = (i + 1) & mask) {
            if (slots_[i] == empty) return nullptr;
            const entry& e = entries_[slots_[i]];
            if (e.hash == h && e.key_length == key.size() && same_ids(key, keys_.data() + e.key_at)) return &e.value;
        }
    }

    /// Stores a copy of `value` for `key` (which must be absent) and returns where it lies.
    std::span<const std::uint64_t> insert(std::span<const std::uint32_t> key, std::span<const std::uint64_t> value) {
        if (2 * (entries_.size() + 1) > slots_.size()) grow();
        const std::uint64_t h = hash(key);
        slots_[free_slot(h)] = static_cast<std::uint32_t>(entries_.size());
        entries_.push_back({h, keys_.size(), static_cast<std::uint32_t>(key.size()), store(value)});
        keys_.insert(keys_.end(), key.begin(), key.end());
        words_ += value.size();
        return entries_.back().value;
    }

    /// Words held in values (what the enumerator bounds).
    std::size_t words() const { return words_; }

    /// Forgets every entry, keeping the memory for reuse.
    void clear() {
        std::fill(slots_.begin(), slots_.end(), empty);
        entries_.clear();
        keys_.clear();
        pool_used_ = 0;
        pool_at_ = 0;
        words_ = 0;
    }

private:
    static constexpr std::uint32_t empty = ~std::uint32_t{0};
    static constexpr std::size_t block_words = std::size_t{1} << 16;

    struct entry {
        std::uint64_t hash;
        std::size_t key_at;
        std::uint32_t key_length;
        std::span<const std::uint64_t> value;
    };

    static std::uint64_t hash(std::span<const std::uint32_t> key) {
        std::uint64_t h = key.size() * 0x9e3779b97f4a7c15ULL;
        for (std::uint32_t id : key) h = (h ^ id) * 0xbf58476d1ce4e5b9ULL;
        return h ^ (h >> 31);
    }

    // Values are copied into fixed blocks (a longer value gets a block of its own), which never move.
    std::span<const std::uint64_t> store(std::span<const std::uint64_t> value) {
        if (value.empty()) return {};
        const std::size_t need = std::max(block_words, value.size());
        if (pool_used_ == 0 || pool_at_ + value.size() > block_size_[pool_used_ - 1]) {
            if (pool_used_ == blocks_.size() || block_size_[pool_used_] < need) {
                blocks_.insert(blocks_.begin() + static_cast<std::ptrdiff_t>(pool_used_), std::make_unique_for_overwrite<std::uint64_t[]>(need));
                block_size_.insert(block_size_.begin() + static_cast<std::ptrdiff_t>(pool_used_), need);
            }
            ++pool_used_;
            pool_at_ = 0;
        }
        std::uint64_t* at = blocks_[pool_used_ - 1].get() + pool_at_;
        std::copy(value.begin(), value.end(), at);
        pool_at_ += value.size();
        return {at, value.size()};
    }

    // The first empty slot on the probe sequence of hash h.
    std::size_t free_slot(std::uint64_t h) const {
        const std::size_t mask = slots_.size() - 1;
        std::size_t i = h & mask;
        while (slots_[i] != empty) i = (i + 1) & mask;
        return i;
    }

    void grow() {
        slots_.assign(std::max<std::size_t>(64, 2 * slots_.size()), empty);
        for (std::size_t k = 0; k < entries_.size(); ++k) slots_[free_slot(entries_[k].hash)] = static_cast<std::uint32_t>(k);
    }

    // The index holds entry numbers only: the whole page-touching cost of a small memo is its
    // index (4 bytes a slot at half load, where whole entries in the slots took 40).
    std::vector<std::uint32_t> slots_;
    std::vector<entry> entries_;
    std::vector<std::uint32_t> keys_;
    std::vector<std::unique_ptr<std::uint64_t[]>> blocks_;
    std::vector<std::size_t> block_size_;  // parallel to blocks_
    std::size_t pool_used_ = 0;            // blocks in use; the last one is filled up to pool_at_
    std::size_t pool_at_ = 0;
    std::size_t words_ = 0;
};

}  // namespace gr1x::detail
