#pragma once
// The gr1x executables' operator new (allocator.cpp): how they tune glibc's malloc (run_command)
// so that it can give its blocks transparent huge pages, and the cap it keeps the heap under.

#include <cstddef>
#include <cstdint>

namespace gr1x::cli {

/// Blocks of this size and more get mappings of their own: operator new maps them itself, and
/// glibc maps the blocks that other code mallocs (M_MMAP_THRESHOLD) when its heap has no room.
inline constexpr std::size_t own_mapping_from = std::size_t{2} << 20;

/// The heaps grow by this much at least (M_TOP_PAD): whole huge pages, and a thread arena's heap
/// (64 MiB) writable all at once, so that allocator.cpp can advise it in one call.
inline constexpr std::size_t heap_step = std::size_t{64} << 20;

/// From now on operator new throws std::bad_alloc instead of handing out a block that would
/// bring the bytes of all the blocks it has handed out, and not yet taken back, past `bytes`.
/// Each thread counts its blocks of less than a MiB a MiB at a time, so the cap may be passed by
/// that much per thread; once a block has been refused, 64 MiB more are let through for the run
/// to unwind. Sanitizer builds keep their own operator new, which this does not cap.
void cap_heap(std::uint64_t bytes);

/// Whether operator new has refused a block for the cap.
bool heap_cap_reached();

}  // namespace gr1x::cli
