#pragma once
// The TBB arena for a requested number of threads. Arenas are made once per thread count and
// kept: creating one per call leaks a little memory and time with oneTBB 2021.8 (a known
// oneTBB issue), which adds up for callers that solve many small games.

#include <tbb/task_arena.h>

namespace gr1x::detail {

/// The arena with `threads` slots, at most TBB's default concurrency (all cores); 0 = that.
tbb::task_arena& arena_for(unsigned threads);

}  // namespace gr1x::detail
