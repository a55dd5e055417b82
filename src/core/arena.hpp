#pragma once
// Where the library's parallel loops run.
//
// The TBB arena for a requested number of threads is made once per thread count and kept:
// creating one per call leaks a little memory and time with oneTBB 2021.8 (a known oneTBB
// issue), which adds up for callers that solve many small games.
//
// TBB's first use in a process costs the calling thread about 3.5 ms (it loads libtbbmalloc,
// looks for an IRML server and starts its market; bench/README.md), more than a game of a few
// thousand edges takes to build and solve. So one-thread runs and small games go through
// `serially`: the calling thread runs them with every parallel loop of the library as a plain
// loop, and TBB is not touched at all.

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cstddef>
#include <utility>

namespace gr1x::detail {

/// The arena with `threads` slots, at most the number of cores; 0 = all cores.
tbb::task_arena& arena_for(unsigned threads);

/// True on a thread while it runs work given to `serially`.
inline thread_local bool in_serial_run = false;

/// Runs f() on the calling thread with in_serial_run set.
template <class F>
decltype(auto) serially(F&& f) {
    struct restore {
        bool was = std::exchange(in_serial_run, true);
        ~restore() { in_serial_run = was; }
    } scope;
    return std::forward<F>(f)();
}

/// Runs f() serially when `serial`, else in arena_for(threads).
template <class F>
decltype(auto) run_with(unsigned threads, bool serial, F&& f) {
    if (serial) return serially(std::forward<F>(f));
    return arena_for(threads).execute(std::forward<F>(f));
}

/// The threads a loop started now can use: 1 in a serial run, else the current arena's.
inline int concurrency() { return in_serial_run ? 1 : tbb::this_task_arena::max_concurrency(); }

/// f(i) for every i in [0, n): a plain loop in a serial run, else tbb::parallel_for.
template <class F>
void for_each_index(std::size_t n, F&& f) {
    if (in_serial_run) {
        for (std::size_t i = 0; i < n; ++i) f(i);
        return;
    }
    tbb::parallel_for(std::size_t{0}, n, f);
}

/// f(i) for every i in [0, n) as parallel tasks. When the tasks alone fill the threads, each
/// runs on one thread with its loops plain: splitting them further, with atomics, only slows
/// them down (gridworld_40's two goals on 2 threads: solve 0.25 -> 0.20 s).
template <class F>
void for_each_task(std::size_t n, F&& f) {
    const bool tasks_fill_threads = n >= static_cast<std::size_t>(concurrency());
    for_each_index(n, [&](std::size_t i) {
        if (tasks_fill_threads)
            serially([&] { f(i); });
        else
            f(i);
    });
}

}  // namespace gr1x::detail
