#pragma once
// A growable array kept in fixed-size chunks: growing it never copies what is stored, so the
// builder's largest array never needs twice its size while it grows.

#include "core/populate.hpp"

#include <cstddef>
#include <memory>
#include <vector>

namespace gr1x::detail {

template <class T>
class chunked_vector {
public:
    std::size_t size() const { return size_; }
    T& operator[](std::size_t i) { return chunks_[i / chunk][i % chunk]; }
    const T& operator[](std::size_t i) const { return chunks_[i / chunk][i % chunk]; }

    void push_back(const T& value) {
        if (size_ == chunks_.size() * chunk) chunks_.push_back(std::make_unique_for_overwrite<T[]>(chunk));
        chunks_[size_ / chunk][size_ % chunk] = value;
        ++size_;
    }
    /// Drops the elements from `n` on.
    void truncate(std::size_t n) {
        size_ = n;
        chunks_.resize((n + chunk - 1) / chunk);
    }
    std::size_t memory_bytes() const { return chunks_.size() * chunk * sizeof(T); }

    /// Appends everything to `out` and empties this, freeing each chunk as soon as it is copied.
    void move_into(std::vector<T>& out) {
        reserve_mapped(out, out.size() + size_);
        for (std::size_t k = 0; k < chunks_.size(); ++k) {
            const std::size_t n = std::min(chunk, size_ - k * chunk);
            out.insert(out.end(), chunks_[k].get(), chunks_[k].get() + n);
            chunks_[k].reset();
        }
        chunks_.clear();
        size_ = 0;
    }

private:
    static constexpr std::size_t chunk = std::size_t{1} << 20;
    std::vector<std::unique_ptr<T[]>> chunks_;
    std::size_t size_ = 0;
};

}  // namespace gr1x::detail
