#include "solve/attractor.hpp"

#include "core/arena.hpp"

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
    static bool contains(const std::uint64_t* words, std::size_t i) { return bit_set::contains(words, i); }
    static bool claim(std::uint64_t* words, std::size_t i) {
        if (bit_set::contains(words, i)) return false;
        bit_set::insert(words, i);
        return true;
    }
    static bool contains(const bit_set& s, std::size_t i) { return contains(s.words().data(), i); }
    static bool claim(bit_set& s, std::size_t i) { return claim(s.words().data(), i); }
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
    static bool contains(const std::uint64_t* words, std::size_t i) {
        auto& word = const_cast<std::uint64_t&>(words[i >> 6]);
        return (std::atomic_ref<std::uint64_t>(word).load(std::memory_order_relaxed) >> (i & 63)) & 1U;
    }
    static bool claim(std::uint64_t* words, std::size_t i) {
        const std::uint64_t bit = std::uint64_t{1} << (i & 63);
        return (std::atomic_ref<std::uint64_t>(words[i >> 6]).fetch_or(bit, std::memory_order_relaxed) & bit) == 0;
    }
    static bool contains(const bit_set& s, std::size_t i) { return contains(s.words().data(), i); }
    static bool claim(bit_set& s, std::size_t i) { return claim(s.words().data(), i); }
};

// Calls f(numbers) with the numbers at their width.
template <class F>
decltype(auto) with_width(narrow_numbers& n, F&& f) {
    if (!n.n8.empty()) return f(n.n8.data());
    if (!n.n16.empty()) return f(n.n16.data());
    return f(n.n32.data());
}

// The numbers as Number: the width with_width found in numbers made alike.
template <class Number, class Numbers>
auto* numbers_of(Numbers& n) {
    if constexpr (sizeof(Number) == 1) return n.n8.data();
    else if constexpr (sizeof(Number) == 2) return n.n16.data();
    else return n.n32.data();
}

// Sweeps scratch.frontier level by level. visit(policy, t, level, out) inspects the
// predecessors of a state t that joined at `level` and appends the states that join next.
// Returns the number of levels swept.
template <class Visit>
std::uint32_t sweep_levels(const game& g, sweep_scratch& scratch, sweep_stats& stats, Visit&& visit) {
    std::uint64_t visits = 0;
    std::uint32_t level = 0;
    for (; !scratch.frontier.empty(); ++level) {
        scratch.next.clear();
        for (node_id t : scratch.frontier) visits += g.predecessors(t).size();
        if (scratch.frontier.size() >= parallel_level && concurrency() > 1) {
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
    return level;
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
    if (words * 64 < 4 * parallel_level || concurrency() == 1) {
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

scratch_pool::scratch_pool(const game& g)
    : counters_(std::max(g.num_states(), g.num_choices())), bytes_(detail::counter_bytes(g)) {}

narrow_numbers::narrow_numbers(std::size_t size, std::uint32_t bytes) {
    if (bytes == 1)
        n8.resize(size);
    else if (bytes == 2)
        n16.resize(size);
    else
        n32.resize(size);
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
    for (node_id c = first_choice; c < g.num_nodes(); ++c) {
        const auto replies = static_cast<std::uint32_t>(g.replies(c).size());
        counter[c - first_choice] = static_cast<Counter>(replies);
        if (replies == 0)
            for (node_id s : g.owners(c))
                if (sequential::claim(lose, s)) {
                    scratch.frontier.push_back(s);
                    if (!level.empty()) level[s] = 0;
                }
    }
    std::sort(scratch.frontier.begin(), scratch.frontier.end());
    sweep_levels(g, scratch, stats, [&](auto policy, node_id t, std::uint32_t round, std::vector<node_id>& out) {
        using P = decltype(policy);
        for (node_id c : g.predecessors(t))
            if (P::decrement_to_zero(counter[c - first_choice]))
                for (node_id s : g.owners(c)) {
                    if (!P::claim(lose, s)) continue;
                    if (!level.empty()) level[s] = round + 1;
                    out.push_back(s);
                }
    });
    std::fill(counter, counter + g.num_choices(), Counter{0});  // back to the pool as it came
    return lose;
}

template <class Counter>
bit_set goal_attractor_with(const game& g, const bit_set& z, const bit_set& goal, std::vector<std::uint32_t>& rank,
                            sweep_scratch& scratch, sweep_stats& stats, Counter* counter) {
    const node_id first_choice = g.num_states();
    bit_set reached(g.num_states());
    bit_set good_choice(g.num_choices());
    std::fill(rank.begin(), rank.end(), no_rank);
    scratch.frontier.clear();
    std::uint64_t visits = mark_goal_choices(g, goal, z, good_choice);
    z.for_each([&](std::size_t s) {
        std::uint32_t pending = 0;
        for (node_id c : g.choices(static_cast<node_id>(s))) pending += !good_choice.contains(c - first_choice);
        visits += g.choices(static_cast<node_id>(s)).size();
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
        // In locals, as in the trap's derive: the 8-bit counters' stores may alias anything.
        std::uint64_t* const good = good_choice.words().data();
        std::uint64_t* const joined = reached.words().data();
        const std::uint64_t* const in_z = z.words().data();
        Counter* const counts = counter;
        const node_id choice_base = first_choice;
        for (node_id c : g.predecessors(t)) {
            const node_id k = c - choice_base;
            // Most replies lead into a choice already counted; skip them before the owners'
            // lookup, which reads at random.
            if (P::contains(good, k) || !P::claim(good, k)) continue;
            for (node_id s : g.owners(c)) {
                if (!bit_set::contains(in_z, s) || P::contains(joined, s)) continue;
                if (P::decrement_to_zero(counts[s]) && P::claim(joined, s)) {
                    if (!rank.empty()) rank[s] = level + 1;
                    out.push_back(s);
                }
            }
        }
    });
    std::fill(counter, counter + g.num_states(), Counter{0});  // back to the pool as it came
    return reached;
}

}  // namespace

bit_set by_target(const game& g, const bit_set& replies) {
    const auto edges = g.replies_by_target();
    bit_set out(edges.size());
    auto fill = [&](std::size_t from, std::size_t to) {
        for (std::size_t w = from; w != to; ++w) {
            std::uint64_t bits = 0;
            const std::size_t end = std::min(edges.size(), (w + 1) * 64);
            for (std::size_t k = w * 64; k < end; ++k)
                bits |= std::uint64_t{replies.contains(edges[k])} << (k & 63);
            out.words()[w] = bits;
        }
    };
    if (concurrency() == 1) {
        fill(0, out.words().size());
        return out;
    }
    // Whole words per task, so that no two tasks write the same word.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, out.words().size(), 1024),
                      [&](const auto& r) { fill(r.begin(), r.end()); });
    return out;
}

bit_set deadlock_losing(const game& g, std::vector<std::uint32_t>& level, sweep_scratch& scratch, sweep_stats& stats) {
    return with_width(scratch.counters, [&](auto* counter) { return deadlock_losing_with(g, level, scratch, stats, counter); });
}

assumption_trap::assumption_trap(const game& g, const bit_set& z, const bit_set& assumption,
                                 const bit_set& assumption_by_target, scratch_pool& pool)
    : g_(g),
      z_(z),
      assumption_(assumption),
      assumption_by_target_(assumption_by_target),
      pool_(pool),
      trap_(g.num_states()),
      witness_(g.num_states(), pool.counter_bytes()) {}

const bit_set& assumption_trap::update(const bit_set& open, const bit_set& fresh, const bit_set& turned_good,
                                       const bit_set& good_choice, std::vector<std::uint32_t>& level,
                                       sweep_stats& stats) {
    // Isolated: while this round waits for its own parallel loops, its thread must not start
    // another goal's round, which would lease another scratch (a counter per choice) at once.
    // (A serial run has nothing to isolate from, and must not start TBB.)
    auto round = [&] {
        auto scratch = pool_.acquire();
        with_width(scratch->counters, [&](auto* counter) {
            using Counter = std::remove_pointer_t<decltype(counter)>;
            Counter* witness = numbers_of<Counter>(witness_);
            const bit_set candidates = drop_invalid(open, fresh, turned_good, witness, *scratch, stats);
            derive(candidates, good_choice, level, *scratch, stats, counter, witness);
        });
    };
    if (in_serial_run)
        round();
    else
        tbb::this_task_arena::isolate(round);
    return trap_;
}

// Removes from the trap the states that joined Y, those whose witness turned good, and then
// those whose witness relies on a removed state; returns the removed states still open. Once
// more than half of the trap goes (on a game without locality nearly every state relies on
// nearly every other), deriving it anew costs less than following the drops: then it empties
// the trap and returns all of `open`, as in the first round.
template <class Counter>
bit_set assumption_trap::drop_invalid(const bit_set& open, const bit_set& fresh, const bit_set& turned_good,
                                      const Counter* witness, sweep_scratch& scratch, sweep_stats& stats) {
    if (!started_) {
        started_ = true;
        return open;
    }
    auto put_there_by = [&](node_id s, node_id c) { return trap_.contains(s) && g_.choices(s)[witness[s]] == c; };
    const std::size_t most = trap_.count() / 2;
    std::atomic<std::size_t> count{0};
    bit_set dropped(g_.num_states());
    scratch.frontier.clear();
    fresh.for_each([&](std::size_t t) {
        if (trap_.contains(t) && sequential::claim(dropped, t)) scratch.frontier.push_back(static_cast<node_id>(t));
    });
    std::uint64_t visits = 0;
    turned_good.for_each([&](std::size_t k) {
        const node_id c = g_.num_states() + static_cast<node_id>(k);
        for (node_id s : g_.owners(c))
            if (put_there_by(s, c) && sequential::claim(dropped, s)) scratch.frontier.push_back(s);
        visits += g_.owners(c).size();
    });
    std::sort(scratch.frontier.begin(), scratch.frontier.end());
    stats.edge_visits += visits;
    count = scratch.frontier.size();
    sweep_levels(g_, scratch, stats, [&](auto policy, node_id t, std::uint32_t, std::vector<node_id>& out) {
        using P = decltype(policy);
        if (count.load(std::memory_order_relaxed) > most) return;
        const auto choices = g_.predecessors(t);
        const std::uint32_t offset = g_.predecessor_offset(t);
        for (std::size_t k = 0; k < choices.size(); ++k) {
            if (assumption_by_target_.contains(offset + k)) continue;  // a reply the witness need not keep in C
            for (node_id s : g_.owners(choices[k]))
                if (put_there_by(s, choices[k]) && P::claim(dropped, s)) {
                    count.fetch_add(1, std::memory_order_relaxed);
                    out.push_back(s);
                }
        }
    });
    if (count.load() > most) {
        trap_ = bit_set(g_.num_states());
        return open;
    }
    trap_ -= dropped;
    dropped &= open;
    return dropped;
}

template <class Counter>
void assumption_trap::derive(const bit_set& candidates, const bit_set& good_choice, std::vector<std::uint32_t>& level,
                             sweep_scratch& scratch, sweep_stats& stats, Counter* counter, Counter* witness) {
    const node_id first_choice = g_.num_states();
    const std::uint32_t base = next_level_;
    // A choice of a candidate without a good reply counts the replies that keep the play in Z
    // without satisfying the assumption and do not enter the trap kept. Every other counter is
    // 0, which the sweep neither decrements nor lets fire: the choice cannot let the environment
    // win (a good reply, or no state among the candidates that is not seeded already), or it
    // has fired already. One counter per edge is all the sweep reads at random.
    for_each_in_parallel(candidates, scratch, stats, [&](node_id s, std::vector<node_id>& seeds) {
        // The arrays' addresses in locals: a store through an 8-bit counter may alias anything,
        // so the compiler would load them again after each one (patrol_96 on 1 thread: 103.0 ->
        // 99.3 ms, perf stat -r 15).
        const std::uint32_t* const row = g_.out_offsets();
        const node_id* const column = g_.out_targets();
        const std::uint64_t* const good = good_choice.words().data();
        const std::uint64_t* const assumed = assumption_.words().data();
        const std::uint64_t* const in_z = z_.words().data();
        const std::uint64_t* const in_trap = trap_.words().data();
        Counter* const counts = counter - first_choice;
        std::uint64_t visits = 0;
        const auto choices = g_.choices(s);
        for (std::uint32_t at = 0; at < choices.size(); ++at) {
            const node_id c = choices[at];
            ++visits;
            if (bit_set::contains(good, c - first_choice)) continue;
            const std::uint32_t begin = row[c], end = row[c + 1];
            visits += end - begin;
            std::uint32_t pending = 0;
            for (std::uint32_t e = begin; e < end; ++e)
                pending += !bit_set::contains(assumed, e) && bit_set::contains(in_z, column[e]) && !bit_set::contains(in_trap, column[e]);
            // Atomic: the other candidates that have the choice store the same count.
            std::atomic_ref<Counter>(counts[c]).store(static_cast<Counter>(pending), std::memory_order_relaxed);
            if (pending == 0) {
                witness[s] = static_cast<Counter>(at);
                if (!level.empty()) level[s] = base;
                seeds.push_back(s);
                break;
            }
        }
        return visits;
    });
    // Only now: the counts above must see the trap kept, without this round's seeds.
    for (node_id s : scratch.frontier) trap_.insert(s);
    const std::uint32_t levels =
        sweep_levels(g_, scratch, stats, [&](auto policy, node_id t, std::uint32_t round, std::vector<node_id>& out) {
            using P = decltype(policy);
            const auto choices = g_.predecessors(t);
            const std::uint32_t offset = g_.predecessor_offset(t);
            // In locals, as above: the counters' stores may alias.
            const std::uint64_t* const assumed = assumption_by_target_.words().data();
            Counter* const counts = counter - first_choice;
            for (std::size_t k = 0; k < choices.size(); ++k) {
                // The assumption's bits are read front to back, the counters at random.
                if (bit_set::contains(assumed, offset + k)) continue;
                Counter& pending = counts[choices[k]];
                if (P::load(pending) == 0 || !P::decrement_to_zero(pending)) continue;
                // Of the choice's states, those the round looks at that are not in the trap yet.
                for (node_id s : g_.owners(choices[k])) {
                    if (!candidates.contains(s) || !P::claim(trap_, s)) continue;
                    const auto own = g_.choices(s);
                    witness[s] = static_cast<Counter>(std::find(own.begin(), own.end(), choices[k]) - own.begin());
                    if (!level.empty()) level[s] = base + round + 1;
                    out.push_back(s);
                }
            }
        });
    next_level_ = base + levels + 1;
    // The scratch goes back to the pool with every counter 0: the candidates' choices, or all
    // of them at once where the candidates have many (arbiter_7: most choices, at random).
    const std::uint64_t candidate_choices = candidates.count() * std::uint64_t{g_.num_choice_edges()} / std::max(1U, g_.num_states());
    if (4 * candidate_choices >= g_.num_choices()) {
        std::fill(counter, counter + g_.num_choices(), Counter{0});
        return;
    }
    for_each_in_parallel(candidates, scratch, stats, [&](node_id s, std::vector<node_id>&) {
        Counter* const counts = counter - first_choice;  // in a local, as above
        for (node_id c : g_.choices(s)) std::atomic_ref<Counter>(counts[c]).store(0, std::memory_order_relaxed);
        return std::uint64_t{0};
    });
}

std::uint64_t mark_good(const game& g, const bit_set& fresh, bit_set& good_choice, bit_set& turned_good) {
    const node_id first_choice = g.num_states();
    std::uint64_t visits = 0;
    fresh.for_each([&](std::size_t t) {
        const auto preds = g.predecessors(static_cast<node_id>(t));
        visits += preds.size();
        for (node_id c : preds)
            if (sequential::claim(good_choice, c - first_choice)) turned_good.insert(c - first_choice);
    });
    return visits;
}

std::uint64_t mark_goal_choices(const game& g, const bit_set& goal, const bit_set& z, bit_set& good_choice) {
    std::uint64_t visits = 0;
    for (node_id c = g.num_states(); c < g.num_nodes(); ++c) {
        const auto targets = g.replies(c);
        visits += targets.size();
        for (std::uint32_t k = 0; k < targets.size(); ++k)
            if (goal.contains(g.reply_edge(c, k)) && z.contains(targets[k])) {
                good_choice.insert(c - g.num_states());
                break;
            }
    }
    return visits;
}

bit_set goal_attractor(const game& g, const bit_set& z, const bit_set& goal, std::vector<std::uint32_t>& rank,
                       sweep_scratch& scratch, sweep_stats& stats) {
    return with_width(scratch.counters, [&](auto* counter) { return goal_attractor_with(g, z, goal, rank, scratch, stats, counter); });
}

}  // namespace gr1x::detail
