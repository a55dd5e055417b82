// The gr1x executables' global operator new: blocks of 2 MiB and more start on a 2 MiB boundary
// and ask for transparent huge pages (madvise: where the kernel's THP mode is "madvise", as on
// the VM of bench/README.md, it gives them only on request).
// The game's big arrays are written once, front to back, right after they are allocated, and
// where the first touch of a 4 KiB page is expensive (on the 2-core VM of bench/README.md, about
// 15 microseconds a page) those faults cost more than the work: with huge pages,
// example_outermost_fixed_point_unrealizability (0.8 M edges) took 90 -> 59 ms and 4 400 -> 2 100
// page faults, gridworld_40 (15 M edges) 2.41 -> 1.92 s. Only the whole 2 MiB ranges inside a
// block are advised, so its tail is never rounded up to a huge page.
//
// A process-wide policy, so it lives in the executables and not in the library. Sanitizer
// builds keep their own allocator, which checks that new and delete are paired.

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>

#if !defined(__SANITIZE_ADDRESS__)

namespace {

constexpr std::size_t huge_page = std::size_t{2} << 20;

void* allocate(std::size_t size) {
    if (size < huge_page) return std::malloc(size == 0 ? 1 : size);
    void* block = nullptr;
    if (posix_memalign(&block, huge_page, size) != 0) return nullptr;
    madvise(block, size & ~(huge_page - 1), MADV_HUGEPAGE);  // only a hint: failure changes nothing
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
