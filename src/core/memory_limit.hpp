#pragma once
// The memory limit compile() and solve() apply when the caller sets none: 3/4 of the RAM, which
// leaves the rest of the machine room and stops gr1x with a limit_error before the kernel's
// out-of-memory killer would.

#include <unistd.h>

#include <cstdint>

namespace gr1x::detail {

inline std::uint64_t memory_limit(std::uint64_t requested) {
    if (requested != 0) return requested;
    const long pages = sysconf(_SC_PHYS_PAGES);
    const long page_size = sysconf(_SC_PAGE_SIZE);
    const std::uint64_t ram = pages > 0 && page_size > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size)
                                                         : std::uint64_t{8} << 30;
    return ram / 4 * 3;
}

}  // namespace gr1x::detail
