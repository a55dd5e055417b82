// The gr1x executables' global operator new: it asks for transparent huge pages (madvise: where
// the kernel's THP mode is "madvise", as on the VM of bench/README.md, it gives them only on
// request) for all the memory new hands out.
// The game's arrays and the builder's buffers are written right after they are allocated, and
// where the first touch of a 4 KiB page is expensive (on the 2-core VM of bench/README.md, about
// 15 microseconds a page) those faults cost more than the work.
// - Blocks of 2 MiB and more start on a 2 MiB boundary, and their whole 2 MiB ranges are advised
//   (their tail is never rounded up to a huge page): example_outermost_fixed_point_unrealizability
//   (0.8 M edges) took 90 -> 59 ms and 4 400 -> 2 100 page faults, gridworld_40 (15 M edges)
//   2.41 -> 1.92 s.
// - Smaller blocks come from glibc's heaps: the main one, which grows with brk, and one per
//   thread arena, a 64 MiB-aligned reservation of 64 MiB (glibc's HEAP_MAX_SIZE on 64-bit
//   systems) that grows inside. Each is advised as it grows, and they grow in steps of
//   `heap_step` (run_command sets M_TOP_PAD), which hold whole huge pages: networks
//   685 -> 236 page faults, 21.1 -> 16.1 ms.
//
// A process-wide policy, so it lives in the executables and not in the library. Sanitizer
// builds keep their own allocator, which checks that new and delete are paired.

#include "huge_pages.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

#if !defined(__SANITIZE_ADDRESS__)

namespace {

constexpr std::uintptr_t huge_page = std::uintptr_t{2} << 20;
constexpr std::uintptr_t thread_heap_span = std::uintptr_t{64} << 20;

// Only a hint: failure changes nothing.
void advise(std::uintptr_t from, std::uintptr_t to) {
    if (to > from) madvise(reinterpret_cast<void*>(from), to - from, MADV_HUGEPAGE);
}

std::uintptr_t address(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }

// The main heap lies below the brk, which only grows (run_command keeps freed memory in the
// heap); the thread arenas' heaps are mapped above it. Zero until the first block: the heap up to
// there (static initialization) is left alone, as below it may lie the executable's own data.
constinit std::atomic<std::uintptr_t> main_heap_advised_to{0};

void advise_heap_of(const void* block) {
    const std::uintptr_t brk = address(sbrk(0));
    if (address(block) < brk) {
        std::uintptr_t from = main_heap_advised_to.load(std::memory_order_relaxed);
        if (from == 0) {
            main_heap_advised_to.compare_exchange_strong(from, (brk + huge_page - 1) & ~(huge_page - 1));
            return;
        }
        const std::uintptr_t to = brk & ~(huge_page - 1);
        if (to > from && main_heap_advised_to.compare_exchange_strong(from, to)) advise(from, to);
        return;
    }
    // A thread keeps to its arena, so one advice per thread and heap.
    thread_local std::uintptr_t advised_heap = 0;
    const std::uintptr_t heap = address(block) & ~(thread_heap_span - 1);
    if (heap != advised_heap) {
        advise(heap, heap + thread_heap_span);
        advised_heap = heap;
    }
}

void* allocate(std::size_t size) {
    if (size >= huge_page) {
        void* block = nullptr;
        if (posix_memalign(&block, huge_page, size) != 0) return nullptr;
        advise(address(block), address(block) + (size & ~(huge_page - 1)));
        return block;
    }
    void* block = std::malloc(size == 0 ? 1 : size);
    // Blocks from 1 MiB get mappings of their own (run_command sets M_MMAP_THRESHOLD), and
    // a mapping of less than 2 MiB cannot hold a huge page.
    if (block != nullptr && size < gr1x::cli::own_mapping_from) advise_heap_of(block);
    return block;
}

}  // namespace

void* operator new(std::size_t size) {
    for (;;) {
        if (void* block = allocate(size)) return block;
        const std::new_handler handler = std::get_new_handler();
        if (handler == nullptr) throw std::bad_alloc();
        handler();
    }
}

void operator delete(void* block) noexcept { std::free(block); }
void operator delete(void* block, std::size_t) noexcept { std::free(block); }

#endif
