// The gr1x executables' global operator new: it asks for transparent huge pages (madvise: where
// the kernel's THP mode is "madvise", as on the VM of bench/README.md, it gives them only on
// request) for all the memory new hands out.
// The game's arrays and the builder's buffers are written right after they are allocated, and
// where the first touch of a 4 KiB page is expensive (on the 2-core VM of bench/README.md, about
// 15 microseconds a page) those faults cost more than the work.
// - Blocks of own_mapping_from (2 MiB) and more get mappings of their own, mapped here and not by
//   glibc: glibc would carve them from the top of its heaps whenever they fit there, and these
//   grow in large steps (below), so a freed block would stay in the heap (gridworld_28's peak RSS
//   15.3 -> 17.2 bytes per edge). They start on a 2 MiB boundary, and their whole 2 MiB ranges
//   are advised (the tail is never rounded up to a huge page):
//   example_outermost_fixed_point_unrealizability (0.8 M edges) took 90 -> 59 ms and
//   4 400 -> 2 100 page faults, gridworld_40 (15 M edges) 2.41 -> 1.92 s.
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

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <mutex>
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

// `unit` is a power of two.
constexpr std::uintptr_t align_down(std::uintptr_t x, std::uintptr_t unit) { return x & ~(unit - 1); }
constexpr std::uintptr_t align_up(std::uintptr_t x, std::uintptr_t unit) { return align_down(x + unit - 1, unit); }

// The main heap lies below the brk; the thread arenas' heaps are mapped above it. Zero until the
// first block: the heap up to there (static initialization) is left alone, as below it may lie
// the executable's own data.
constinit std::atomic<std::uintptr_t> main_heap_advised_to{0};

void advise_heap_of(const void* block) {
    const std::uintptr_t brk = address(sbrk(0));
    if (address(block) < brk) {
        std::uintptr_t from = main_heap_advised_to.load(std::memory_order_relaxed);
        if (from == 0) {
            main_heap_advised_to.compare_exchange_strong(from, align_up(brk, huge_page));
            return;
        }
        // The brk comes down where the builder trims the heap (compile.cpp): what grows back is
        // advised anew.
        const std::uintptr_t to = align_down(brk, huge_page);
        if (to != from && main_heap_advised_to.compare_exchange_strong(from, to) && to > from) advise(from, to);
        return;
    }
    // A thread keeps to its arena, so one advice per thread and heap.
    thread_local std::uintptr_t advised_heap = 0;
    const std::uintptr_t heap = align_down(address(block), thread_heap_span);
    if (heap != advised_heap) {
        advise(heap, heap + thread_heap_span);
        advised_heap = heap;
    }
}

// The blocks mapped here, to tell them from glibc's when they are freed: only blocks that start
// on a 2 MiB boundary are looked up, and few blocks are this large, so a short list does.
class own_mappings {
public:
    void* map(std::size_t size) {
        const std::uintptr_t length = align_up(size, page);
        void* mapped = mmap(nullptr, length + huge_page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (mapped == MAP_FAILED) return nullptr;
        // Keep the 2 MiB-aligned part.
        const std::uintptr_t from = address(mapped), to = from + length + huge_page;
        const std::uintptr_t block = align_up(from, huge_page);
        if (block > from) munmap(mapped, block - from);
        if (to > block + length) munmap(reinterpret_cast<void*>(block + length), to - (block + length));
        const std::scoped_lock hold(lock_);
        if (count_ == blocks_.size()) {
            munmap(reinterpret_cast<void*>(block), length);
            return nullptr;
        }
        blocks_[count_++] = {block, length};
        advise(block, block + align_down(length, huge_page));
        return reinterpret_cast<void*>(block);
    }

    /// Unmaps `block` if it was mapped here.
    bool unmap(void* block) {
        if (align_down(address(block), huge_page) != address(block)) return false;
        const std::scoped_lock hold(lock_);
        for (std::size_t k = 0; k < count_; ++k) {
            if (blocks_[k].start != address(block)) continue;
            munmap(block, blocks_[k].length);
            blocks_[k] = blocks_[--count_];
            return true;
        }
        return false;
    }

private:
    static constexpr std::uintptr_t page = 4096;
    struct mapping {
        std::uintptr_t start = 0, length = 0;
    };
    std::mutex lock_;
    std::array<mapping, 4096> blocks_{};  // when all are taken, glibc maps the blocks
    std::size_t count_ = 0;
};

constinit own_mappings big_blocks;

void* allocate(std::size_t size) {
    if (size >= gr1x::cli::own_mapping_from)
        if (void* block = big_blocks.map(size)) return block;
    void* block = std::malloc(size == 0 ? 1 : size);
    // (A large block that glibc maps when all own mappings are taken lies in no heap.)
    if (block != nullptr && size < gr1x::cli::own_mapping_from) advise_heap_of(block);
    return block;
}

void release(void* block) {
    if (!big_blocks.unmap(block)) std::free(block);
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

void operator delete(void* block) noexcept { release(block); }
void operator delete(void* block, std::size_t) noexcept { release(block); }

#endif
