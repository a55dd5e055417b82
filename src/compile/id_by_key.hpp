#pragma once
// Ids by 64-bit keys, for the enumerator's memo of late residuals (a lookup per move and late
// conjunct): open addressing in one array, where std::unordered_map divided by a prime twice
// and followed a node (cinderella_stepmother n5c2_7_by_4: half of late_residual_of's time).

#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

namespace gr1x::detail {

class id_by_key {
public:
    static constexpr std::uint32_t absent = ~std::uint32_t{0};

    std::uint32_t find(std::uint64_t key) const {
        if (slots_.empty()) return absent;
        for (std::size_t i = slot_of(key);; i = (i + 1) & (slots_.size() - 1)) {
            const slot& s = slots_[i];
            if (s.id == absent || s.key == key) return s.id;
        }
    }

    /// Stores `id` (not `absent`) for `key`, which must be absent.
    void insert(std::uint64_t key, std::uint32_t id) {
        if (2 * (count_ + 1) > slots_.size()) grow();
        place(key, id);
        ++count_;
    }

    std::size_t size() const { return count_; }

    void clear() {
        slots_.clear();
        count_ = 0;
    }

private:
    struct slot {
        std::uint64_t key = 0;
        std::uint32_t id = absent;
    };

    // The keys pack small values at fixed shifts: multiplying alone (Fibonacci hashing) left
    // them in runs, 2.7 probes a lookup in fastslow_ICRA, where the xor-shifts first make it 1.15.
    std::size_t slot_of(std::uint64_t key) const {
        key ^= key >> 33;
        key *= 0xff51afd7ed558ccdULL;
        key ^= key >> 33;
        return static_cast<std::size_t>((key * 0x9e3779b97f4a7c15ULL) >> shift_);
    }

    void place(std::uint64_t key, std::uint32_t id) {
        std::size_t i = slot_of(key);
        while (slots_[i].id != absent) i = (i + 1) & (slots_.size() - 1);
        slots_[i] = {key, id};
    }

    void grow() {
        std::vector<slot> old(std::max<std::size_t>(64, 2 * slots_.size()));
        old.swap(slots_);
        shift_ = 64 - static_cast<std::uint32_t>(std::countr_zero(slots_.size()));
        for (const slot& s : old)
            if (s.id != absent) place(s.key, s.id);
    }

    std::vector<slot> slots_;
    std::size_t count_ = 0;
    std::uint32_t shift_ = 64;
};

}  // namespace gr1x::detail
