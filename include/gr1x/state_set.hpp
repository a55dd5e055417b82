#pragma once
/// \file
/// A fixed-size set of dense ids (states, choice nodes, edges) stored as a bitset.
/// Words are exposed so that parallel sweeps can split work on word boundaries:
/// two tasks that own different words never write the same memory.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace gr1x {

class bit_set {
public:
    bit_set() = default;
    explicit bit_set(std::size_t size, bool filled = false)
        : size_(size), words_((size + 63) / 64, filled ? ~std::uint64_t{0} : 0) {
        clear_padding();
    }

    /// Bit i of a word array laid out as a bit_set's, for loops that keep the array's address.
    static bool contains(const std::uint64_t* words, std::size_t i) { return (words[i >> 6] >> (i & 63)) & 1U; }
    static void insert(std::uint64_t* words, std::size_t i) { words[i >> 6] |= std::uint64_t{1} << (i & 63); }

    std::size_t size() const { return size_; }
    bool contains(std::size_t i) const { return contains(words_.data(), i); }
    void insert(std::size_t i) { insert(words_.data(), i); }
    void erase(std::size_t i) { words_[i >> 6] &= ~(std::uint64_t{1} << (i & 63)); }
    void assign(std::size_t i, bool value) { value ? insert(i) : erase(i); }
    /// Inserts first, first + 1, ..., last - 1.
    void insert_range(std::size_t first, std::size_t last) {
        if (first >= last) return;
        const std::size_t a = first >> 6, b = (last - 1) >> 6;
        const std::uint64_t head = ~std::uint64_t{0} << (first & 63), tail = ~std::uint64_t{0} >> (63 - ((last - 1) & 63));
        if (a == b) {
            words_[a] |= head & tail;
            return;
        }
        words_[a] |= head;
        for (std::size_t k = a + 1; k < b; ++k) words_[k] = ~std::uint64_t{0};
        words_[b] |= tail;
    }

    std::size_t count() const {
        std::size_t n = 0;
        for (std::uint64_t w : words_) n += static_cast<std::size_t>(std::popcount(w));
        return n;
    }
    bool empty() const {
        for (std::uint64_t w : words_)
            if (w != 0) return false;
        return true;
    }

    bit_set& operator&=(const bit_set& o) {
        for (std::size_t k = 0; k < words_.size(); ++k) words_[k] &= o.words_[k];
        return *this;
    }
    bit_set& operator|=(const bit_set& o) {
        for (std::size_t k = 0; k < words_.size(); ++k) words_[k] |= o.words_[k];
        return *this;
    }
    /// Removes every member of `o`.
    bit_set& operator-=(const bit_set& o) {
        for (std::size_t k = 0; k < words_.size(); ++k) words_[k] &= ~o.words_[k];
        return *this;
    }
    friend bool operator==(const bit_set&, const bit_set&) = default;

    /// Calls f(i) for each member in increasing order.
    template <class F>
    void for_each(F&& f) const {
        for (std::size_t k = 0; k < words_.size(); ++k)
            for (std::uint64_t w = words_[k]; w != 0; w &= w - 1) f(k * 64 + std::countr_zero(w));
    }

    std::span<std::uint64_t> words() { return words_; }
    std::span<const std::uint64_t> words() const { return words_; }

private:
    void clear_padding() {
        if (size_ % 64 != 0) words_.back() &= (std::uint64_t{1} << (size_ % 64)) - 1;
    }

    std::size_t size_ = 0;
    std::vector<std::uint64_t> words_;
};

}  // namespace gr1x
