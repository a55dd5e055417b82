#pragma once
// Room for arrays that are written front to back right after they are allocated, mapped in one
// call instead of one page fault per 4 KiB page. Where a page fault is expensive (on the VM of
// bench/README.md the first touch of a page costs about 14 microseconds, and a page mapped by
// MADV_POPULATE_WRITE about 5 more when first written) this halves the cost of fresh memory.
// Only a hint: on kernels without MADV_POPULATE_WRITE (before Linux 5.14) nothing changes.

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gr1x::detail {

/// Maps the pages that lie wholly inside [from, to) (the pages it shares with other blocks are
/// theirs to fault in).
inline void map_for_writing(const void* from, const void* to) {
#ifdef MADV_POPULATE_WRITE
    constexpr std::uintptr_t page = 4096;
    const auto first = (reinterpret_cast<std::uintptr_t>(from) + page - 1) & ~(page - 1);
    const auto last = reinterpret_cast<std::uintptr_t>(to) & ~(page - 1);
    if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_POPULATE_WRITE);
#endif
}

/// Reserves room for `n` elements in `v` and maps that room beyond v.size().
template <class T>
void reserve_mapped(std::vector<T>& v, std::size_t n) {
    v.reserve(n);
    map_for_writing(v.data() + v.size(), v.data() + n);
}

}  // namespace gr1x::detail
