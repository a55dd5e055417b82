#pragma once
// A growable array kept in fixed-size chunks: growing it never copies what is stored, so the
// builder's largest array never needs twice its size while it grows.

#include "core/populate.hpp"

#include <cstddef>
#include <vector>

namespace gr1x::detail {

template <class T>
class chunked_vector {
public:
    std::size_t size() const { return size_; }
    T& operator[](std::size_t i) { return chunks_[i / chunk][i % chunk]; }
    const T& operator[](std::size_t i) const { return chunks_[i / chunk][i % chunk]; }

    void push_back(const T& value) {
        if (size_ == chunks_.size() * chunk) chunks_.emplace_back().reserve(chunk);
        chunks_.back().push_back(value);
        ++size_;
    }
    /// Drops the elements from `n` on.
    void truncate(std::size_t n) {
        size_ = n;
        chunks_.resize((n + chunk - 1) / chunk);
        if (!chunks_.empty()) chunks_.back().resize(n - (chunks_.size() - 1) * chunk);
    }
    std::size_t memory_bytes() const { return chunks_.size() * chunk * sizeof(T); }

    /// Appends everything to `out` and empties this, freeing each chunk as soon as it is copied.
    /// A single chunk at least half full moves into an empty `out` without a copy, which would
    /// cost fresh memory, expensive where a page's first touch is (bench/README.md:
    /// example_outermost_fixed_point_unrealizability, 0.8 M edges, 34.4 -> 32.5 ms); a chunk
    /// less full is copied, so that `out` holds no more than half again what it needs.
    void move_into(std::vector<T>& out) {
        if (out.empty() && chunks_.size() == 1 && 2 * size_ >= chunk) {
            out = std::move(chunks_[0]);
        } else {
            reserve_mapped(out, out.size() + size_);
            for (std::vector<T>& c : chunks_) {
                out.insert(out.end(), c.begin(), c.end());
                std::vector<T>().swap(c);
            }
        }
        chunks_.clear();
        size_ = 0;
    }

private:
    static constexpr std::size_t chunk = std::size_t{1} << 20;
    std::vector<std::vector<T>> chunks_;
    std::size_t size_ = 0;
};

}  // namespace gr1x::detail
