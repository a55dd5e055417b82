#include "core/arena.hpp"

#include <tbb/info.h>

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>

namespace gr1x::detail {

tbb::task_arena& arena_for(unsigned threads) {
    static std::mutex mutex;
    static std::map<int, std::unique_ptr<tbb::task_arena>> arenas;
    // More slots than cores get no more workers, only a warning TBB prints on stderr.
    const int cores = tbb::info::default_concurrency();
    const int slots = threads ? std::min(static_cast<int>(threads), cores) : cores;
    std::lock_guard<std::mutex> lock(mutex);
    std::unique_ptr<tbb::task_arena>& arena = arenas[slots];
    if (!arena) arena = std::make_unique<tbb::task_arena>(slots);
    return *arena;
}

}  // namespace gr1x::detail
