#pragma once
// How the gr1x executables tune glibc's malloc (run_command) so that their operator new
// (huge_pages.cpp) can give its blocks transparent huge pages.

#include <cstddef>

namespace gr1x::cli {

/// Blocks of this size and more get mappings of their own: operator new maps them itself, and
/// glibc maps the blocks that other code mallocs (M_MMAP_THRESHOLD) when its heap has no room.
inline constexpr std::size_t own_mapping_from = std::size_t{2} << 20;

/// The heaps grow by this much at least (M_TOP_PAD): whole huge pages, and a thread arena's heap
/// (64 MiB) writable all at once, so that huge_pages.cpp can advise it in one call.
inline constexpr std::size_t heap_step = std::size_t{64} << 20;

}  // namespace gr1x::cli
