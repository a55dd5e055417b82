#include "compile/chunked_vector.hpp"
#include "compile/compiled_spec.hpp"
#include "compile/enumerator.hpp"
#include "compile/expander.hpp"
#include "compile/id_by_key.hpp"
#include "compile/program.hpp"
#include "compile/state_table.hpp"
#include "core/arena.hpp"
#include "core/memory_limit.hpp"
#include "core/release.hpp"

#include <gr1x/compile.hpp>
#include <gr1x/error.hpp>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_pipeline.h>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <numeric>
#include <optional>
#include <string>
#include <thread>
#include <utility>

namespace gr1x {
namespace {

using detail::compiled_spec;
using detail::copies_template;
using detail::expander;
using detail::expansion;
using detail::no_template;
using detail::goal_program;
using detail::interval;
using detail::program;

// Choice ids by a hash of their replies: open addressing over the hashes, which several
// choices may share; find() asks `same` about each candidate. (std::unordered_multimap, with
// 48 bytes and a malloc per choice: lift_12 took 14 % longer.)
class choice_index {
public:
    static constexpr std::uint32_t absent = ~std::uint32_t{0};

    template <class Same>
    std::uint32_t find(std::uint64_t hash, Same&& same) const {
        if (ids_.empty()) return absent;
        for (std::size_t i = slot_of(hash); ids_[i] != absent; i = (i + 1) & (ids_.size() - 1))
            if (hashes_[i] == hash && same(ids_[i])) return ids_[i];
        return absent;
    }

    void insert(std::uint64_t hash, std::uint32_t id) {
        if (2 * (count_ + 1) > ids_.size()) grow();
        place(hash, id);
        ++count_;
    }

    std::uint64_t memory_bytes() const { return 12 * ids_.capacity(); }

    void release() {
        detail::release(ids_);
        detail::release(hashes_);
        count_ = 0;
    }

private:
    // The hash's high bits, spread (Fibonacci hashing): the low bits of detail::mix's products
    // depend on the low bits of the targets alone.
    std::size_t slot_of(std::uint64_t hash) const { return static_cast<std::size_t>((hash * 0x9e3779b97f4a7c15ULL) >> shift_); }

    void place(std::uint64_t hash, std::uint32_t id) {
        std::size_t i = slot_of(hash);
        while (ids_[i] != absent) i = (i + 1) & (ids_.size() - 1);
        ids_[i] = id;
        hashes_[i] = hash;
    }

    void grow() {
        std::vector<std::uint32_t> ids(std::max<std::size_t>(1024, 2 * ids_.size()), absent);
        std::vector<std::uint64_t> hashes(ids.size());
        ids.swap(ids_);
        hashes.swap(hashes_);
        shift_ = 64 - static_cast<std::uint32_t>(std::countr_zero(ids_.size()));
        for (std::size_t i = 0; i < ids.size(); ++i)
            if (ids[i] != absent) place(hashes[i], ids[i]);
    }

    std::vector<std::uint32_t> ids_;
    std::vector<std::uint64_t> hashes_;  // parallel to ids_
    std::size_t count_ = 0;
    std::uint32_t shift_ = 64;
};

// glibc keeps freed blocks of the heap mapped (the 4 MiB chunks of the reply array among them,
// once its dynamic mmap threshold has grown past them); give them back before the graph's
// arrays are allocated, where the peak comes. Not for a small game: there the freed blocks
// serve the graph's arrays, whose pages are then not fresh (where a page's first write is
// slow, bench/README.md: lift_8 32.0 -> 30.9 ms), and the peak moves by less than a MiB.
constexpr std::uint64_t trim_from_edges = std::uint64_t{1} << 20;

void release_freed_memory() {
#ifdef __GLIBC__
    malloc_trim(0);
#endif
}

class builder {
public:
    builder(const spec& s, const compile_options& o)
        : c_(s, o.drop_unread_variables),
          options_(o),
          table_(c_.layout.words),
          serial_expert_(std::in_place, c_, next_expander_++, o.reuse_replies, detail::builder_templates, o.max_memory_bytes) {
        memory_limit_ = detail::memory_limit(o.max_memory_bytes);
        parts_.layout = c_.layout;
        parts_.choice_begin = {0};
        parts_.reply_begin = {0};
        step_bits_.resize(c_.step_goal_programs.size());
        ring_.resize(1);
        ring_bytes_.resize(1);
    }

    game build() {
        detail::add_initial_states(
            c_, options_.max_memory_bytes, parts_.initial, [this](std::span<const std::uint64_t> state) { return insert(state); },
            [this] { check_memory(); });
        std::uint32_t level_begin = 0;
        while (level_begin < table_.size()) {
            const std::uint32_t level_end = table_.size();
            expand_level(level_begin, level_end);
            level_begin = level_end;
        }
        report_progress(true);
        return finish();
    }

private:
    // A batch has 64 states, fewer where states have many replies (the first has one, and each
    // is sized by the replies per state of the last): its buffers (16 bytes and more per reply)
    // then stay near a MiB instead of growing with the replies of 64 states (analyze's games
    // with a player free have up to a million replies per state: 1 GiB a batch). Buffers grown
    // past max_kept_batch_bytes by a state with that many are freed before the next batch.
    static constexpr std::uint32_t batch_states = 64;
    static constexpr std::uint64_t batch_replies = std::uint64_t{1} << 16;
    static constexpr std::uint64_t max_kept_batch_bytes = std::uint64_t{64} << 20;
    static constexpr std::size_t check_memory_every = std::size_t{1} << 16;  // replies merged

    node_id insert(std::span<const std::uint64_t> state) { return insert(state, detail::hash_state(state)); }
    node_id insert(std::span<const std::uint64_t> state, std::uint64_t hash) {
        const node_id id = table_.insert(state, hash);
        if (options_.max_states != 0 && table_.size() > options_.max_states)
            throw limit_error("state limit reached: more than " + std::to_string(options_.max_states) +
                              " states (--max-states); " + std::to_string(expanded_) + " states expanded, " +
                              std::to_string(edges_built()) + " edges built");
        return id;
    }

    void expand_level(std::uint32_t begin, std::uint32_t end) {
        // Workers read a copy of the level: the table grows (and moves) while they run.
        frontier_ = table_.copy_states(begin, end);
        const std::uint32_t w = c_.layout.words;
        auto batch = [&](expansion& e, std::uint32_t first, std::uint32_t count) -> expansion* {
            if (e.memory_bytes() > max_kept_batch_bytes) e = expansion{};
            e.clear();
            e.state_count = count;
            e.packed = std::span<const std::uint64_t>(frontier_).subspan(std::size_t{first - begin} * w, std::size_t{count} * w);
            return &e;
        };
        std::uint32_t first = begin;
        while (first < end && !pipeline_pays(end - first)) {
            const std::uint32_t count = std::min(next_batch_states_.load(std::memory_order_relaxed), end - first);
            own_expander().expand(*batch(ring_[0], first, count));
            merge(ring_[0]);
            first += count;
        }
        if (first >= end) return;
        parallel_ = true;
        detail::arena_for(options_.threads).execute([&] { expand_in_pipeline(first, end, batch); });
    }

    // Whether to hand the rest of a level, `left` states, to the pipeline (a level can switch
    // halfway: the game is the same either way). Not while the game is small (small_game_edges),
    // nor for what fits in one batch: there a pipeline costs more than it saves. What counts is
    // the replies enumerated and the choices: a template's copy saves the replies but not the
    // move (its enumeration, the template's lookup and its state -> choice edge; lift_11, 1.9 M
    // choices of which 97 % copies, stayed on one thread: 146 ms, 119 ms with the pipeline).
    bool pipeline_pays(std::uint32_t left) const {
        return options_.threads != 1 && left > batch_states && enumerated_ >= options_.serial_below_edges;
    }

    // The calling thread's expander. It goes on into the pipeline, with its templates and
    // caches, instead of idling beside a new one there (gridworld_28: 74.6 -> 64.4 MiB peak).
    expander& own_expander() { return experts_ ? experts_->local() : *serial_expert_; }

    template <class Batch>
    void expand_in_pipeline(std::uint32_t begin, std::uint32_t end, Batch& batch) {
        if (!experts_) {
            experts_.emplace([this] {
                if (!serial_expert_ || std::this_thread::get_id() != builder_thread_)
                    return expander(c_, next_expander_++, options_.reuse_replies, detail::builder_templates, options_.max_memory_bytes);
                expander own = std::move(*serial_expert_);
                serial_expert_.reset();
                return own;
            });
        }
        ring_.resize(std::max(ring_.size(), 2 * static_cast<std::size_t>(tbb::this_task_arena::max_concurrency())));
        ring_bytes_.resize(ring_.size());
        // At most ring_.size() batches are in flight and they finish in order, so batch k can
        // reuse the buffers of batch k - ring_.size().
        std::uint32_t next = begin;
        std::size_t batches = 0;
        tbb::parallel_pipeline(
            ring_.size(),
            tbb::make_filter<void, expansion*>(tbb::filter_mode::serial_in_order,
                                               [&](tbb::flow_control& fc) -> expansion* {
                                                   if (next >= end) {
                                                       fc.stop();
                                                       return nullptr;
                                                   }
                                                   const std::uint32_t count =
                                                       std::min(next_batch_states_.load(std::memory_order_relaxed), end - next);
                                                   expansion* e = batch(ring_[batches++ % ring_.size()], next, count);
                                                   next += count;
                                                   return e;
                                               }) &
                tbb::make_filter<expansion*, expansion*>(tbb::filter_mode::parallel,
                                                         [&](expansion* e) {
                                                             experts_->local().expand(*e);
                                                             return e;
                                                         }) &
                tbb::make_filter<expansion*, void>(tbb::filter_mode::serial_in_order, [&](expansion* e) { merge(*e); }));
    }

    void merge(const expansion& e) {
        const std::uint32_t w = c_.layout.words;
        const bool dedupe = c_.drops_variables();
        std::size_t choice = 0, listing = 0, reply = 0, bit = 0;  // listing: choices that list their replies
        const std::size_t nbits = step_bits_.size();
        if (templates_.size() <= e.expander) templates_.resize(e.expander + 1);
        // An expander's batches are merged in the order it made them, so the choice that makes a
        // template is merged before every choice that copies it, also once the expander has
        // started its templates anew and hands out the same ids again.
        std::vector<std::uint32_t>& templates = templates_[e.expander];
        for (std::uint32_t k = 0; k < e.state_count; ++k) {
            for (std::uint32_t ch = 0; ch < e.choice_counts[k]; ++ch, ++choice) {
                const std::uint32_t tmpl = e.choice_templates[choice];
                if (copies_template(tmpl)) {
                    // The same replies as the template's choice: where choices are shared that
                    // one, as a lookup of its replies would find.
                    const std::uint32_t made = templates[tmpl / 2];
                    ++enumerated_;
                    add_to_state(share_ ? note_shared(made) : copy_choice(made));
                    continue;
                }
                const std::uint32_t replies = e.reply_counts[listing++];
                check_edge_capacity(replies);
                enumerated_ += replies + 1;
                ++serial_;
                const std::size_t begin = reply_targets_.size();
                std::uint64_t hash = 0;  // of the replies kept, for shared_choice
                for (std::uint32_t r = 0; r < replies; ++r, ++reply, bit += nbits) {
                    // Hide the table's cache misses: start loading a few replies ahead.
                    if (reply + detail::state_table::prefetch_distance < e.target_hashes.size())
                        table_.prefetch(e.target_hashes[reply + detail::state_table::prefetch_distance]);
                    const node_id t = insert(std::span(e.targets.data() + reply * w, w), e.target_hashes[reply]);
                    // One batch can hold millions of replies: the game can pass the limit far
                    // before the batch is merged (a state with 2^22 successors, each new, on one
                    // thread under a limit of 256 MiB: 302 MiB at the peak, 286 MiB checking here).
                    if (reply % check_memory_every == check_memory_every - 1) check_memory();
                    // Without the dropped variables, different replies can reach the same state.
                    if (dedupe) {
                        if (last_serial_.size() <= t) {
                            last_serial_.resize(std::max<std::size_t>(t + 1, 2 * last_serial_.size()), 0);
                            last_reply_.resize(last_serial_.size());
                        }
                        if (last_serial_[t] == serial_ && meets_goals_of(last_reply_[t], e.step_goal_bits, bit)) continue;
                        last_serial_[t] = serial_;
                        last_reply_[t] = static_cast<std::uint32_t>(reply_targets_.size());
                    }
                    reply_targets_.push_back(t);
                    std::uint64_t goals = 0;  // the step goals met, folded into 64 bits
                    for (std::size_t g = 0; g < nbits; ++g) {
                        step_bits_[g].push_back(e.step_goal_bits[bit + g]);
                        goals ^= std::uint64_t{e.step_goal_bits[bit + g]} << (g % 64);
                    }
                    hash = detail::mix(detail::mix(hash, t), goals);
                }
                const std::uint32_t id = share_ ? shared_choice(begin, hash) : new_choice();
                if (tmpl != no_template) {
                    if (templates.size() <= tmpl / 2) templates.resize(tmpl / 2 + 1);
                    templates[tmpl / 2] = id;
                }
                add_to_state(id);
            }
            parts_.choice_begin.push_back(static_cast<std::uint32_t>(state_choices_.size()));
            ++expanded_;
        }
        const std::uint64_t replies_per_state = std::max<std::uint64_t>(1, e.target_hashes.size() / std::max(1U, e.state_count));
        const std::uint64_t states = std::clamp<std::uint64_t>(batch_replies / replies_per_state, 1, batch_states);
        next_batch_states_.store(static_cast<std::uint32_t>(states), std::memory_order_relaxed);
        ring_bytes_[static_cast<std::size_t>(&e - ring_.data())] = e.memory_bytes();
        check_memory();
        report_progress(false);
    }

    // Whether the reply whose step goal bits start at bits[from] meets the same goals as reply r
    // kept. Only where goals read variables the states leave out can replies to one state differ.
    bool meets_goals_of(std::size_t r, const std::vector<bool>& bits, std::size_t from) const {
        if (!c_.replies_differ_in_goals) return true;
        for (std::size_t g = 0; g < step_bits_.size(); ++g)
            if (step_bits_[g][r] != bits[from + g]) return false;
        return true;
    }

    // A choice of the replies added since the last one was made.
    std::uint32_t new_choice() {
        parts_.reply_begin.push_back(static_cast<std::uint32_t>(reply_targets_.size()));
        listed_by_.push_back(0);
        return static_cast<std::uint32_t>(parts_.reply_begin.size() - 2);
    }

    // A new choice with the replies of choice `from`.
    std::uint32_t copy_choice(std::uint32_t from) {
        const std::uint32_t begin = parts_.reply_begin[from], end = parts_.reply_begin[from + 1];
        check_edge_capacity(end - begin);
        for (std::uint32_t r = begin; r < end; ++r) {
            reply_targets_.push_back(reply_targets_[r]);
            for (std::vector<bool>& bits : step_bits_) bits.push_back(bits[r]);
        }
        return new_choice();
    }

    // The choice whose replies (targets and goals) are those added from `begin` on: an earlier
    // one with the same, whose replies are then taken back, or a new one. Choices are found by a
    // hash of their replies and compared exactly, in the order of the merge, so the game does not
    // depend on the threads, nor on which choices the expanders' templates caught.
    std::uint32_t shared_choice(std::size_t begin, std::uint64_t hash) {
        const std::uint32_t known = choice_by_replies_.find(hash, [&](std::uint32_t c) { return same_replies(c, begin); });
        if (known != choice_index::absent) {
            reply_targets_.truncate(begin);
            for (std::vector<bool>& bits : step_bits_) bits.resize(begin);
            return note_shared(known);
        }
        const std::uint32_t id = new_choice();
        choice_by_replies_.insert(hash, id);
        note_lookup(false);
        return id;
    }

    bool same_replies(std::uint32_t c, std::size_t begin) const {
        const std::uint32_t from = parts_.reply_begin[c], to = parts_.reply_begin[c + 1];
        if (to - from != reply_targets_.size() - begin) return false;
        for (std::size_t k = 0; k < to - from; ++k) {
            if (reply_targets_[from + k] != reply_targets_[begin + k]) return false;
            for (const std::vector<bool>& bits : step_bits_)
                if (bits[from + k] != bits[begin + k]) return false;
        }
        return true;
    }

    std::uint32_t note_shared(std::uint32_t c) {
        note_lookup(true);
        return c;
    }

    // Sharing stays on where at least one choice in min_shared_part of a trial is shared: the
    // lookups cost time and the table memory (arbiter_7 shares none).
    void note_lookup(bool shared) {
        shared_ += shared;
        if (++lookups_ != share_trial || shared_ * min_shared_part >= share_trial) return;
        share_ = false;
        choice_by_replies_.release();
    }

    // Lists choice c among the choices of the state being merged, once.
    void add_to_state(std::uint32_t c) {
        const std::uint64_t state = expanded_ + 1;
        if (listed_by_[c] == state) return;
        listed_by_[c] = static_cast<std::uint32_t>(state);
        state_choices_.push_back(c);
    }

    std::uint64_t edges_built() const { return reply_targets_.size() + state_choices_.size(); }

    void check_edge_capacity(std::uint64_t replies) const {
        const std::uint64_t edges = reply_targets_.size() + std::max<std::uint64_t>(state_choices_.size(), parts_.reply_begin.size()) + replies + 1;
        if (edges + table_.size() >= (std::uint64_t{1} << 32) - 1)
            throw limit_error("edge limit reached: the game has more than 2^32 nodes and edges; " +
                              std::to_string(table_.size()) + " states built");
    }

    std::uint64_t estimated_bytes() const {
        const std::uint64_t states = table_.size();
        const std::uint64_t choices = parts_.reply_begin.size();
        const std::uint64_t replies = reply_targets_.size();
        const std::uint64_t choice_edges = state_choices_.size();
        // The peak comes when the graph is built: its 12 bytes per reply edge, 8 per state ->
        // choice edge (the choice, and backward the state), 8 per node (two row starts) and 4 per
        // choice (where its states start), the builder's offset tables and the packed states; the
        // index of states is gone by then. Until then the batches' buffers (as big as when each
        // was last merged), the templates, the table of shared choices, the level's copy and the
        // merge's marks per choice count too.
        const std::uint64_t batches = std::accumulate(ring_bytes_.begin(), ring_bytes_.end(), std::uint64_t{0});
        std::uint64_t templates = 0;
        for (const auto& t : templates_) templates += sizeof(std::uint32_t) * t.capacity();
        const std::uint64_t sharing = choice_by_replies_.memory_bytes() + sizeof(std::uint32_t) * listed_by_.capacity();
        return table_.memory_bytes() + 4 * (states + choices) + replies * step_bits_.size() / 8 + 12 * replies +
               8 * choice_edges + 8 * (states + choices) + 4 * choices + batches + templates + sharing + 8 * frontier_.capacity();
    }

    void check_memory() const {
        if (estimated_bytes() > memory_limit_)
            throw limit_error("memory limit reached: the game would need more than " + std::to_string(memory_limit_ >> 20) +
                              " MiB; " + std::to_string(table_.size()) + " states built, " + std::to_string(expanded_) +
                              " expanded");
    }

    void report_progress(bool force) {
        if (!options_.progress) return;
        const auto now = std::chrono::steady_clock::now();
        if (!force && now - last_progress_ < std::chrono::milliseconds(250)) return;
        last_progress_ = now;
        options_.progress({table_.size(), expanded_, edges_built()});
    }

    game finish() {
        drop_scratch();
        const std::size_t replies = reply_targets_.size();
        parts_.packed_states = table_.release_states();
        const std::uint32_t states = static_cast<std::uint32_t>(parts_.choice_begin.size() - 1);
        std::size_t step_index = 0;
        for (int p = 0; p < 2; ++p) {
            auto& out = p == 0 ? parts_.env_goals : parts_.sys_goals;
            for (const goal_program& g : c_.goals[p]) {
                if (g.kind == goal_program::reads::step) {
                    out.push_back(to_bit_set(std::exchange(step_bits_[step_index++], {})));
                    continue;
                }
                if (g.kind == goal_program::reads::nothing) {
                    out.emplace_back(replies, g.code.is_constant(true));
                    continue;
                }
                // The others read the target (see compiled_spec).
                const bit_set holds = on_next_state(g.code, states);
                bit_set edges(replies);
                for (std::size_t r = 0; r < replies; ++r)
                    if (holds.contains(reply_targets_[r])) edges.insert(r);
                out.push_back(std::move(edges));
            }
        }
        parts_.state_choices = std::move(state_choices_);
        const std::uint64_t edges = edges_built();
        reply_targets_.move_into(parts_.reply_target);
        if (edges >= trim_from_edges) release_freed_memory();
        return game(std::move(parts_));
    }

    // The expanders' caches, the batches and the merge's scratch are not needed once every state
    // is expanded: freed before the goals' bit sets and the graph's arrays are allocated (and
    // before the trim), they keep the peak down (gridworld_28: 17.2 -> 16.6 bytes per edge).
    void drop_scratch() {
        experts_.reset();
        serial_expert_.reset();
        detail::release(ring_);
        detail::release(ring_bytes_);
        detail::release(frontier_);
        detail::release(last_serial_);
        detail::release(last_reply_);
        detail::release(templates_);
        choice_by_replies_.release();
        detail::release(listed_by_);
    }

    // The goal over next values evaluated on every state.
    bit_set on_next_state(const program& code, std::uint32_t states) const {
        bit_set holds(states);
        const std::uint32_t w = c_.layout.words;
        auto evaluate = [&](std::uint32_t from_word, std::uint32_t to_word) {
            std::vector<interval> slots = c_.domains;
            detail::evaluator eval;
            for (std::uint32_t word = from_word; word != to_word; ++word)
                for (std::uint32_t s = word * 64; s < std::min(states, word * 64 + 64); ++s) {
                    const std::span<const std::uint64_t> packed(parts_.packed_states.data() + std::size_t{s} * w, w);
                    c_.load(slots, packed, c_.n, c_.inputs);
                    c_.load(slots, packed, c_.n, c_.outputs);
                    if (eval.evaluate(code, slots) == detail::bool_true) holds.insert(s);
                }
        };
        const std::uint32_t words = (states + 63) / 64;
        if (!parallel_) {
            evaluate(0, words);
            return holds;
        }
        // Word-aligned ranges: each task writes its own words of the bitset.
        detail::arena_for(options_.threads).execute([&] {
            tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, words), [&](const auto& r) { evaluate(r.begin(), r.end()); });
        });
        return holds;
    }

    static bit_set to_bit_set(const std::vector<bool>& bits) {
        bit_set out(bits.size());
        for (std::size_t i = 0; i < bits.size(); ++i)
            if (bits[i]) out.insert(i);
        return out;
    }

    compiled_spec c_;
    std::atomic<std::uint32_t> next_expander_ = 0;  // numbers the expanders
    const compile_options& options_;
    detail::state_table table_;
    std::optional<expander> serial_expert_;                           // expands on the calling thread, until experts_ take it
    std::thread::id builder_thread_ = std::this_thread::get_id();
    std::optional<tbb::enumerable_thread_specific<expander>> experts_;  // made when a level is expanded in parallel
    bool parallel_ = false;                                           // whether one was
    game_parts parts_;
    std::vector<std::vector<bool>> step_bits_;
    std::vector<std::uint64_t> frontier_;
    std::vector<expansion> ring_;
    std::vector<std::uint64_t> ring_bytes_;  // parallel to ring_: its buffers' bytes when last merged
    std::atomic<std::uint32_t> next_batch_states_ = 1;  // read by the pipeline's first stage
    detail::chunked_vector<node_id> reply_targets_;  // per reply edge
    std::uint32_t serial_ = 0;               // numbers the choices, for reply deduplication
    std::vector<std::uint32_t> last_serial_;  // per state: the last choice that reached it
    std::vector<std::uint32_t> last_reply_;   // per state: that choice's reply to it
    std::vector<std::vector<std::uint32_t>> templates_;  // per expander: the choice of each template
    std::vector<std::uint32_t> state_choices_;           // per state -> choice edge: the choice
    std::vector<std::uint32_t> listed_by_;               // per choice: 1 + the last state that lists it
    choice_index choice_by_replies_;
    bool share_ = true;              // whether choices with the same replies are shared
    std::uint64_t lookups_ = 0, shared_ = 0;  // of choices, in the sharing trial
    std::uint64_t enumerated_ = 0;  // replies enumerated (not copied from templates), and choices
    static constexpr std::uint64_t share_trial = std::uint64_t{1} << 16;
    static constexpr std::uint64_t min_shared_part = 8;
    std::uint64_t expanded_ = 0;
    std::uint64_t memory_limit_ = 0;
    std::chrono::steady_clock::time_point last_progress_ = std::chrono::steady_clock::now();
};

}  // namespace

game compile(const spec& s, const compile_options& options) {
    return builder(s, options).build();
}

std::uint64_t default_max_memory_bytes() { return detail::memory_limit(0); }

}  // namespace gr1x
