// The gr1x executables' global operator new. It asks for transparent huge pages (madvise: where
// the kernel's THP mode is "madvise", as on the VM of bench/README.md, it gives them only on
// request) for all the memory new hands out, and it keeps the heap under the cap of cap_heap.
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
// The cap makes --max-memory hold for all the memory the work takes: the library stops where its
// estimate of the game, or of the solver's and the machines' memory, passes the limit, but the
// buffers of the batches being expanded, or of one state with millions of successors, come on top.
// Under --max-memory 1024 a spec of 2^24 initial states with as many successors each held 1.6 GiB
// at the peak (1.09 GiB with the cap), and the spec of the CLI test whose first state has 2^22
// successors 258 MiB under --max-memory 128 on two threads (197 MiB).
//
// A process-wide policy, so it lives in the executables and not in the library. Sanitizer
// builds keep their own allocator, which checks that new and delete are paired.

#include "allocator.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <malloc.h>
#include <mutex>
#include <new>

namespace {

constinit std::atomic<std::uint64_t> heap_cap{~std::uint64_t{0}};
constinit std::atomic<bool> cap_reached{false};

}  // namespace

void gr1x::cli::cap_heap(std::uint64_t bytes) { heap_cap.store(bytes, std::memory_order_relaxed); }
bool gr1x::cli::heap_cap_reached() { return cap_reached.load(std::memory_order_relaxed); }

#if !defined(__SANITIZE_ADDRESS__)

namespace {

// The bytes of the blocks handed out and not yet taken back, less what the threads have not
// added yet: each thread adds its small blocks a MiB at a time, so that they do not all write
// one cache line at every new and delete.
constinit std::atomic<std::int64_t> heap_bytes{0};
constexpr std::int64_t add_every = std::int64_t{1} << 20;
thread_local constinit std::int64_t unadded_bytes = 0;

// Once a block is refused the run unwinds, and destructors may still allocate (nlohmann::json's
// frees a tree with a stack of its own, and a bad_alloc there would end the process with
// std::terminate: synth --max-memory 200 on gridworld_40 did, writing the strategy). They take
// from this reserve beyond the cap.
constexpr std::uint64_t unwinding_reserve = std::uint64_t{64} << 20;

// Counts a block of `bytes` in; false (and the block is not counted) when it would pass the cap.
bool count_in(std::size_t bytes) {
    unadded_bytes += static_cast<std::int64_t>(bytes);
    if (unadded_bytes < add_every) return true;
    const std::int64_t held = heap_bytes.fetch_add(unadded_bytes, std::memory_order_relaxed) + unadded_bytes;
    unadded_bytes = 0;
    const std::uint64_t cap = heap_cap.load(std::memory_order_relaxed) +
                              (cap_reached.load(std::memory_order_relaxed) ? unwinding_reserve : 0);
    if (held <= 0 || static_cast<std::uint64_t>(held) <= cap) return true;
    heap_bytes.fetch_sub(static_cast<std::int64_t>(bytes), std::memory_order_relaxed);
    cap_reached.store(true, std::memory_order_relaxed);
    return false;
}

void count_out(std::size_t bytes) {
    unadded_bytes -= static_cast<std::int64_t>(bytes);
    if (unadded_bytes > -add_every) return;
    heap_bytes.fetch_add(unadded_bytes, std::memory_order_relaxed);
    unadded_bytes = 0;
}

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

    /// Unmaps `block` if it was mapped here: its length then, else 0.
    std::uintptr_t unmap(void* block) {
        if (align_down(address(block), huge_page) != address(block)) return 0;
        const std::scoped_lock hold(lock_);
        for (std::size_t k = 0; k < count_; ++k) {
            if (blocks_[k].start != address(block)) continue;
            const std::uintptr_t length = blocks_[k].length;
            munmap(block, length);
            blocks_[k] = blocks_[--count_];
            return length;
        }
        return 0;
    }

    static constexpr std::uintptr_t page = 4096;

private:
    struct mapping {
        std::uintptr_t start = 0, length = 0;
    };
    std::mutex lock_;
    std::array<mapping, 4096> blocks_{};  // when all are taken, glibc maps the blocks
    std::size_t count_ = 0;
};

constinit own_mappings big_blocks;

// nullptr when the block would pass the cap, or memory ran out.
void* allocate(std::size_t size) {
    if (size >= gr1x::cli::own_mapping_from) {
        const std::uintptr_t length = align_up(size, own_mappings::page);
        if (!count_in(length)) return nullptr;
        if (void* block = big_blocks.map(length)) return block;
        count_out(length);
    }
    void* block = std::malloc(size == 0 ? 1 : size);
    if (block == nullptr) return nullptr;
    if (!count_in(malloc_usable_size(block))) {
        std::free(block);
        return nullptr;
    }
    // (A large block that glibc maps when all own mappings are taken lies in no heap.)
    if (size < gr1x::cli::own_mapping_from) advise_heap_of(block);
    return block;
}

void release(void* block) {
    if (block == nullptr) return;
    if (const std::uintptr_t length = big_blocks.unmap(block)) {
        count_out(length);
        return;
    }
    count_out(malloc_usable_size(block));
    std::free(block);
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
