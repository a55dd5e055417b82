#include "core/arena.hpp"

#include <tbb/info.h>

#include <map>
#include <memory>
#include <mutex>

namespace gr1x::detail {

tbb::task_arena& arena_for(unsigned threads) {
    static std::mutex mutex;
    static std::map<int, std::unique_ptr<tbb::task_arena>> arenas;
    const int slots = threads ? static_cast<int>(threads) : tbb::info::default_concurrency();
    std::lock_guard<std::mutex> lock(mutex);
    std::unique_ptr<tbb::task_arena>& arena = arenas[slots];
    if (!arena) arena = std::make_unique<tbb::task_arena>(slots);
    return *arena;
}

}  // namespace gr1x::detail
