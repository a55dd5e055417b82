#include "solve/attractor.hpp"

#include <gr1x/solve.hpp>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <bit>
#include <type_traits>

namespace gr1x::detail {
namespace {

// How a sweep touches shared counters and sets: plainly on one thread, atomically when a
// level is split over threads.
struct sequential {
    template <class Counter>
    static Counter load(const Counter& c) {
        return c;
    }
    template <class Counter>
    static bool decrement_to_zero(Counter& c) {
        return --c == 0;
    }
    static bool contains(const bit_set& s, std::size_t i) { return s.contains(i); }
    static bool claim(bit_set& s, std::size_t i) {
        if (s.contains(i)) return false;
        s.insert(i);
        return true;
    }
};

struct concurrent {
    template <class Counter>
    static Counter load(Counter& c) {
        return std::atomic_ref<Counter>(c).load(std::memory_order_relaxed);
    }
    template <class Counter>
    static bool decrement_to_zero(Counter& c) {
        return std::atomic_ref<Counter>(c).fetch_sub(1, std::memory_order_relaxed) == 1;
    }
    static bool contains(const bit_set& s, std::size_t i) {
        auto& word = const_cast<std::uint64_t&>(s.words()[i >> 6]);
        return (std::atomic_ref<std::uint64_t>(word).load(std::memory_order_relaxed) >> (i & 63)) & 1U;
    }
    static bool claim(bit_set& s, std::size_t i) {
        const std::uint64_t bit = std::uint64_t{1} << (i & 63);
        return (std::atomic_ref<std::uint64_t>(s.words()[i >> 6]).fetch_or(bit, std::memory_order_relaxed) & bit) == 0;
    }
};

// Calls f(counter) with the scratch's counters at their width.
template <class F>
decltype(auto) with_counters(sweep_scratch& scratch, F&& f) {
    if (!scratch.counter8.empty()) return f(scratch.counter8.data());
    if (!scratch.counter16.empty()) return f(scratch.counter16.data());
    return f(scratch.counter32.data());
}

// The scratch's counters as Counter: the width with_counters found in a scratch made alike.
template <class Counter>
const Counter* counters_of(const sweep_scratch& scratch) {
    if constexpr (sizeof(Counter) == 1) return scratch.counter8.data();
    else if constexpr (sizeof(Counter) == 2) return scratch.counter16.data();
    else return scratch.counter32.data();
}

// Below this many states a level is swept on one thread.
constexpr std::size_t parallel_level = 4096;

// Sweeps scratch.frontier level by level. visit(policy, t, level, out) inspects the
// predecessors of a state t that joined at `level` and appends the states that join next.
template <class Visit>
void sweep_levels(const game& g, sweep_scratch& scratch, sweep_stats& stats, Visit&& visit) {
    std::uint64_t visits = 0;
    for (std::uint32_t level = 0; !scratch.frontier.empty(); ++level) {
        scratch.next.clear();
        for (node_id t : scratch.frontier) visits += g.predecessors(t).size();
        if (scratch.frontier.size() >= parallel_level && tbb::this_task_arena::max_concurrency() > 1) {
            tbb::enumerable_thread_specific<std::vector<node_id>> found;
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, scratch.frontier.size(), 512), [&](const auto& r) {
                std::vector<node_id>& out = found.local();
                for (std::size_t k = r.begin(); k != r.end(); ++k) visit(concurrent{}, scratch.frontier[k], level, out);
            });
            for (const std::vector<node_id>& part : found) scratch.next.insert(scratch.next.end(), part.begin(), part.end());
        } else {
            for (node_id t : scratch.frontier) visit(sequential{}, t, level, scratch.next);
        }
        // In id order the next level reads the predecessor arrays front to back: on a game with
        // no locality at all (bench/attractor_bench) the GR(1) solve took 20% less time.
        std::sort(scratch.next.begin(), scratch.next.end());
        std::swap(scratch.frontier, scratch.next);
    }
    stats.edge_visits += visits;
}

// Calls visit(s, seeds) for every member s of `members`, in parallel over word-aligned ranges
// when the set is large (so that writes to per-state bitsets by different tasks never share a
// word); collects the seeds each call appends into scratch.frontier. visit returns the number of
// edges it looked at.
template <class Visit>
void for_each_in_parallel(const bit_set& members, sweep_scratch& scratch, sweep_stats& stats, Visit&& visit) {
    scratch.frontier.clear();
    const std::size_t words = members.words().size();
    auto run = [&](std::size_t from, std::size_t to, std::vector<node_id>& seeds) {
        std::uint64_t visits = 0;
        for (std::size_t k = from; k < to; ++k)
            for (std::uint64_t w = members.words()[k]; w != 0; w &= w - 1)
                visits += visit(static_cast<node_id>(k * 64 + static_cast<std::size_t>(std::countr_zero(w))), seeds);
        stats.edge_visits += visits;
    };
    if (words * 64 < 4 * parallel_level || tbb::this_task_arena::max_concurrency() == 1) {
        run(0, words, scratch.frontier);
        return;
    }
    tbb::enumerable_thread_specific<std::vector<node_id>> found;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, words, 256),
                      [&](const auto& r) { run(r.begin(), r.end(), found.local()); });
    for (const std::vector<node_id>& part : found) scratch.frontier.insert(scratch.frontier.end(), part.begin(), part.end());
}

}  // namespace

scratch_pool::lease scratch_pool::acquire() {
    std::unique_ptr<sweep_scratch> s;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!free_.empty()) {
            s = std::move(free_.back());
            free_.pop_back();
        }
    }
    if (!s) s = std::make_unique<sweep_scratch>(counters_, bytes_);
    return lease(*this, std::move(s));
}

sweep_scratch::sweep_scratch(std::size_t counters, std::uint32_t bytes) {
    if (bytes == 1)
        counter8.resize(counters);
    else if (bytes == 2)
        counter16.resize(counters);
    else
        counter32.resize(counters);
}

void scratch_pool::give_back(std::unique_ptr<sweep_scratch> s) {
    std::lock_guard<std::mutex> lock(mutex_);
    free_.push_back(std::move(s));
}

std::uint32_t counter_bytes(const game& g) {
    std::size_t most = 0;
    for (node_id n = 0; n < g.num_nodes(); ++n) most = std::max(most, g.is_choice(n) ? g.replies(n).size() : g.choices(n).size());
    return most <= 0xff ? 1 : most <= 0xffff ? 2 : 4;
}

namespace {

template <class Counter>
bit_set deadlock_losing_with(const game& g, std::vector<std::uint32_t>& level, sweep_scratch& scratch, sweep_stats& stats,
                             Counter* counter) {
    const node_id first_choice = g.num_states();
    bit_set lose(g.num_states());
    scratch.frontier.clear();
    for (node_id s = 0; s < g.num_states(); ++s)
        for (node_id c : g.choices(s)) {
            const auto replies = static_cast<std::uint32_t>(g.replies(c).size());
            counter[c - first_choice] = static_cast<Counter>(replies);
            if (replies == 0 && sequential::claim(lose, s)) {
                scratch.frontier.push_back(s);
                if (!level.empty()) level[s] = 0;
            }
        }
    sweep_levels(g, scratch, stats, [&](auto policy, node_id t, std::uint32_t round, std::vector<node_id>& out) {
        using P = decltype(policy);
        for (node_id c : g.predecessors(t))
            if (P::decrement_to_zero(counter[c - first_choice])) {
                const node_id s = g.owner(c);
                if (!P::claim(lose, s)) continue;
                if (!level.empty()) level[s] = round + 1;
                out.push_back(s);
            }
    });
    return lose;
}

template <class Counter>
bit_set assumption_trap_with(const game& g, const bit_set& open, const bit_set& good_choice, const Counter* staying,
                             const bit_set& assumption_by_target, std::vector<std::uint32_t>& level,
                             sweep_scratch& scratch, sweep_stats& stats, Counter* counter) {
    const node_id first_choice = g.num_states();
    bit_set trap(g.num_states());
    // A choice of an open state without a good reply counts the replies that keep the play in Z
    // without satisfying the assumption. Every other counter is 0, which the sweep neither
    // decrements nor lets fire: the choice cannot let the environment win (a good reply, or an
    // owner outside `open`), or it has fired already. One counter per edge is all the sweep
    // reads at random.
    std::fill(counter, counter + g.num_choices(), Counter{0});
    for_each_in_parallel(open, scratch, stats, [&](node_id s, std::vector<node_id>& seeds) {
        std::uint64_t visits = 0;
        for (node_id c : g.choices(s)) {
            ++visits;
            if (good_choice.contains(c - first_choice)) continue;
            counter[c - first_choice] = staying[c - first_choice];
            if (staying[c - first_choice] == 0) {
                trap.insert(s);  // each task owns whole words of `trap`
                seeds.push_back(s);
                if (!level.empty()) level[s] = 0;
                break;
            }
        }
        return visits;
    });
    sweep_levels(g, scratch, stats, [&](auto policy, node_id t, std::uint32_t round, std::vector<node_id>& out) {
        using P = decltype(policy);
        const auto choices = g.predecessors(t);
        const std::uint32_t offset = g.predecessor_offset(t);
        for (std::size_t k = 0; k < choices.size(); ++k) {
            // The assumption's bits are read front to back, the counters at random.
            if (assumption_by_target.contains(offset + k)) continue;
            Counter& pending = counter[choices[k] - first_choice];
            if (P::load(pending) == 0 || !P::decrement_to_zero(pending)) continue;
            const node_id s = g.owner(choices[k]);
            if (!P::claim(trap, s)) continue;
            if (!level.empty()) level[s] = round + 1;
            out.push_back(s);
        }
    });
    return trap;
}

template <class Counter>
bit_set goal_attractor_with(const game& g, const bit_set& z, const bit_set& goal, std::vector<std::uint32_t>& rank,
                            sweep_scratch& scratch, sweep_stats& stats, Counter* counter) {
    const node_id first_choice = g.num_states();
    bit_set reached(g.num_states());
    bit_set good_choice(g.num_choices());
    std::fill(rank.begin(), rank.end(), no_rank);
    scratch.frontier.clear();
    std::uint64_t visits = 0;
    z.for_each([&](std::size_t s) {
        std::uint32_t pending = 0;
        for (node_id c : g.choices(static_cast<node_id>(s))) {
            const auto targets = g.replies(c);
            visits += targets.size();
            bool good = false;
            for (std::uint32_t k = 0; k < targets.size() && !good; ++k)
                good = goal.contains(g.reply_edge(c, k)) && z.contains(targets[k]);
            if (good)
                good_choice.insert(c - first_choice);
            else
                ++pending;
        }
        counter[s] = static_cast<Counter>(pending);
        if (pending == 0) {
            reached.insert(s);
            if (!rank.empty()) rank[s] = 0;
            scratch.frontier.push_back(static_cast<node_id>(s));
        }
    });
    stats.edge_visits += visits;
    sweep_levels(g, scratch, stats, [&](auto policy, node_id t, std::uint32_t level, std::vector<node_id>& out) {
        using P = decltype(policy);
        for (node_id c : g.predecessors(t)) {
            const node_id s = g.owner(c);
            if (!z.contains(s) || P::contains(reached, s) || !P::claim(good_choice, c - first_choice)) continue;
            if (P::decrement_to_zero(counter[s]) && P::claim(reached, s)) {
                if (!rank.empty()) rank[s] = level + 1;
                out.push_back(s);
            }
        }
    });
    return reached;
}

}  // namespace

bit_set by_target(const game& g, const bit_set& replies) {
    const auto edges = g.replies_by_target();
    bit_set out(edges.size());
    // Whole words per task, so that no two tasks write the same word.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, out.words().size(), 1024), [&](const auto& r) {
        for (std::size_t w = r.begin(); w != r.end(); ++w) {
            std::uint64_t bits = 0;
            const std::size_t end = std::min(edges.size(), (w + 1) * 64);
            for (std::size_t k = w * 64; k < end; ++k)
                bits |= std::uint64_t{replies.contains(g.as_reply(edges[k]))} << (k & 63);
            out.words()[w] = bits;
        }
    });
    return out;
}

bit_set deadlock_losing(const game& g, std::vector<std::uint32_t>& level, sweep_scratch& scratch, sweep_stats& stats) {
    return with_counters(scratch, [&](auto* counter) { return deadlock_losing_with(g, level, scratch, stats, counter); });
}

void count_staying(const game& g, const bit_set& z, const bit_set& assumption, sweep_scratch& staying,
                   sweep_stats& stats) {
    const node_id first_choice = g.num_states();
    with_counters(staying, [&](auto* counter) {
        for_each_in_parallel(z, staying, stats, [&](node_id s, std::vector<node_id>&) {
            std::uint64_t visits = 0;
            for (node_id c : g.choices(s)) {
                const auto targets = g.replies(c);
                const reply_id first = g.reply_edge(c, 0);
                visits += targets.size();
                std::uint32_t count = 0;
                for (std::uint32_t k = 0; k < targets.size(); ++k)
                    count += !assumption.contains(first + k) && z.contains(targets[k]);
                counter[c - first_choice] = static_cast<std::remove_pointer_t<decltype(counter)>>(count);
            }
            return visits;
        });
    });
}

bit_set assumption_trap(const game& g, const bit_set& open, const bit_set& good_choice, const sweep_scratch& staying,
                        const bit_set& assumption_by_target, std::vector<std::uint32_t>& level,
                        sweep_scratch& scratch, sweep_stats& stats) {
    return with_counters(scratch, [&](auto* counter) {
        using Counter = std::remove_pointer_t<decltype(counter)>;
        return assumption_trap_with(g, open, good_choice, counters_of<Counter>(staying), assumption_by_target, level,
                                    scratch, stats, counter);
    });
}

bit_set goal_attractor(const game& g, const bit_set& z, const bit_set& goal, std::vector<std::uint32_t>& rank,
                       sweep_scratch& scratch, sweep_stats& stats) {
    return with_counters(scratch, [&](auto* counter) { return goal_attractor_with(g, z, goal, rank, scratch, stats, counter); });
}

}  // namespace gr1x::detail
