#include "compile/enumerator.hpp"

#include "core/memory_limit.hpp"

#include <gr1x/error.hpp>

#include <algorithm>
#include <bit>
#include <functional>
#include <iterator>
#include <numeric>

namespace gr1x::detail {
namespace {

constexpr std::uint32_t residual_true = 0;
constexpr std::uint32_t residual_false = 1;

// Caches are dropped wholesale once they hold this much; they only speed things up.
constexpr std::size_t max_residuals = 1 << 14;
constexpr std::size_t max_cached_words = std::size_t{1} << 16;
// Components with at most this many open bits are searched directly, larger ones by
// specializing (see solutions_of).
constexpr std::uint32_t small_search_bits = 12;
// The whole-answer cache must hit at least as often as it misses to stay on.
constexpr std::size_t answer_trial = 4096;
// filter_early() takes a group's early solutions when there are at most this many, and it
// must be usable at least as often as not, over this many tries, to stay on.
constexpr std::size_t max_filtered_solutions = 64;
constexpr std::size_t filter_trial = 4096;


// Bit-parallel evaluation for search(): lane i of a table is the value of a program under the
// assignment that gives vars[j] bit (k - 1 - j) of i (k = vars.size()), so the lanes run in the
// order search() enumerates (vars[0] slowest, 0 before 1). Only for programs of Boolean
// operators over Boolean slots, the shape bit-blasted specs have: one pass over the program
// decides every assignment at once.
class lane_tables {
public:
    static bool applies(const program& p) {
        return std::all_of(p.code.begin(), p.code.end(), [](const instruction& in) {
            switch (in.op) {
                case opcode::constant: return in.value == 0 || in.value == 1;
                case opcode::load:
                case opcode::negation:
                case opcode::conjunction:
                case opcode::disjunction:
                case opcode::exclusive_or: return true;
                default: return false;
            }
        });
    }

    explicit lane_tables(const std::vector<slot_id>& vars) : vars_(vars), words_(vars.size() <= 6 ? 1 : std::size_t{1} << (vars.size() - 6)) {
        const std::size_t lanes = std::size_t{1} << vars.size();
        last_mask_ = lanes >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << lanes) - 1;
        all_.assign(words_, ~std::uint64_t{0});
        all_.back() &= last_mask_;
    }

    /// ANDs the table of `p` into the running conjunction.
    void conjoin(const program& p) {
        regs_.resize(p.code.size() * words_);
        for (std::size_t i = 0; i < p.code.size(); ++i) {
            const instruction& in = p.code[i];
            std::uint64_t* out = &regs_[i * words_];
            const std::uint64_t* a = &regs_[in.a * words_];
            const std::uint64_t* b = &regs_[in.b * words_];
            switch (in.op) {
                case opcode::constant: std::fill(out, out + words_, in.value ? ~std::uint64_t{0} : 0); break;
                case opcode::load: load(in.a, out); break;
                case opcode::negation: std::transform(a, a + words_, out, [](std::uint64_t x) { return ~x; }); break;
                case opcode::conjunction: std::transform(a, a + words_, b, out, std::bit_and<>()); break;
                case opcode::disjunction: std::transform(a, a + words_, b, out, std::bit_or<>()); break;
                default: std::transform(a, a + words_, b, out, std::bit_xor<>()); break;
            }
        }
        const std::uint64_t* result = &regs_[(p.code.size() - 1) * words_];
        for (std::size_t w = 0; w < words_; ++w) all_[w] &= result[w];
    }

    /// Calls f(lane) for every lane of the conjunction that holds, in order.
    template <class F>
    void for_each_lane(F&& f) const {
        for (std::size_t w = 0; w < words_; ++w)
            for (std::uint64_t bits = all_[w]; bits != 0; bits &= bits - 1)
                f(w * 64 + static_cast<std::size_t>(std::countr_zero(bits)));
    }

private:
    // The lanes of slot s: bit b = k - 1 - j of the lane index, for s = vars[j].
    void load(slot_id s, std::uint64_t* out) const {
        static constexpr std::uint64_t low_bits[6] = {0xAAAAAAAAAAAAAAAAULL, 0xCCCCCCCCCCCCCCCCULL, 0xF0F0F0F0F0F0F0F0ULL,
                                                      0xFF00FF00FF00FF00ULL, 0xFFFF0000FFFF0000ULL, 0xFFFFFFFF00000000ULL};
        const auto j = static_cast<std::size_t>(std::lower_bound(vars_.begin(), vars_.end(), s) - vars_.begin());
        const std::size_t b = vars_.size() - 1 - j;
        for (std::size_t w = 0; w < words_; ++w) out[w] = b < 6 ? low_bits[b] : ((w >> (b - 6)) & 1U ? ~std::uint64_t{0} : 0);
    }

    const std::vector<slot_id>& vars_;
    std::size_t words_;
    std::uint64_t last_mask_ = 0;
    std::vector<std::uint64_t> all_;
    std::vector<std::uint64_t> regs_;
};

}  // namespace

key_layout::key_layout(const std::vector<slot_id>& slots, const state_layout& layout) {
    const auto n = static_cast<std::uint32_t>(layout.variables.size());
    for (slot_id s : slots) {
        const state_layout::field& f = layout.fields[s % n];
        if (bits_ + f.width <= 64) fields_.push_back({s, bits_, f.low});
        bits_ += f.width;
    }
}

residual_cache::residual_cache(std::uint32_t key_bits) {
    if (key_bits <= max_table_bits) table_.assign(std::size_t{1} << key_bits, absent);
}

std::uint32_t residual_cache::find(std::uint64_t key) const {
    if (!table_.empty()) return table_[key];
    auto it = map_.find(key);
    return it == map_.end() ? absent : it->second;
}

void residual_cache::insert(std::uint64_t key, std::uint32_t id) {
    if (!table_.empty())
        table_[key] = id;
    else
        map_.emplace(key, id);
}

void residual_cache::clear() {
    std::fill(table_.begin(), table_.end(), absent);
    map_.clear();
}

std::size_t section_solver::workspace::code_hash::operator()(const std::vector<instruction>& code) const {
    std::uint64_t h = code.size();
    for (const instruction& in : code)
        h = mix(mix(mix(h, static_cast<std::uint64_t>(in.op)), (std::uint64_t{in.a} << 32) | in.b),
                static_cast<std::uint64_t>(in.value));
    return h;
}

std::uint32_t section_solver::workspace::intern(program&& p) {
    if (p.is_constant()) return p.code[0].value != 0 ? residual_true : residual_false;
    auto [it, inserted] = residual_ids.try_emplace(p.code, static_cast<std::uint32_t>(residuals.size()));
    if (inserted) residuals.push_back(std::move(p));
    return it->second;
}

bool section_solver::workspace::note_filtering(bool used) {
    ++(used ? filter_uses : filter_misses);
    if (filter_uses + filter_misses == filter_trial && filter_uses < filter_misses) filter_on = false;
    return used;
}

void section_solver::workspace::trim() {
    if (residuals.size() < max_residuals && by_late_values.size() < max_residuals &&
        component_solutions.words() + answers.words() < max_cached_words)
        return;
    // Residual ids change, so everything that refers to them goes too (prepare() runs again
    // before the next solve, see section_solver::prepare).
    ++trims;
    residuals.resize(2);
    residual_ids.clear();
    for (residual_cache& c : by_known_values) c.clear();
    by_late_values.clear();
    component_solutions.clear();
    answers.clear();
}

std::uint32_t section_solver::find(std::vector<std::uint32_t>& parent, std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
}

section_solver::section_solver(std::vector<program> conjuncts, std::vector<slot_id> free_slots,
                               const std::vector<slot_id>& late_slots, const state_layout& layout)
    : free_slots_(std::move(free_slots)),
      layout_(layout),
      num_vars_(static_cast<std::uint32_t>(layout.variables.size())) {
    free_index_of_slot_.assign(2 * std::size_t{num_vars_}, -1);
    for (std::size_t k = 0; k < free_slots_.size(); ++k) free_index_of_slot_[free_slots_[k]] = static_cast<std::int32_t>(k);
    for (program& p : conjuncts) {
        std::vector<slot_id> early_known;
        bool late = false;
        for (slot_id s : p.support) {
            if (free_index_of_slot_[s] >= 0) continue;
            if (std::find(late_slots.begin(), late_slots.end(), s) != late_slots.end())
                late = true;
            else
                early_known.push_back(s);
        }
        (late ? late_ : early_).push_back(static_cast<std::uint32_t>(conjuncts_.size()));
        conjuncts_.push_back({std::move(p), key_layout(early_known, layout_)});
    }
}

std::unique_ptr<section_solver::workspace> section_solver::make_workspace(std::uint64_t max_memory_bytes) const {
    auto ws = std::make_unique<workspace>();
    ws->max_words = detail::memory_limit(max_memory_bytes) / 16;
    for (const conjunct_info& c : conjuncts_) ws->by_known_values.emplace_back(c.key.bits());
    ws->domain_values.resize(free_slots_.size());
    ws->slot_holder.assign(2 * std::size_t{num_vars_}, -1);
    ws->slot_read.assign(2 * std::size_t{num_vars_}, 0);
    ws->early_group_of_slot.assign(2 * std::size_t{num_vars_}, -1);
    return ws;
}

std::uint32_t section_solver::residual_of(workspace& ws, std::uint32_t c, std::span<const interval> slots) const {
    const conjunct_info& info = conjuncts_[c];
    return ws.by_known_values[c].find_or_make(info.key, slots, [&] { return ws.intern(specialize(info.code, slots)); });
}

void section_solver::prepare(workspace& ws, std::span<const interval> slots) const {
    ws.trim();
    ws.early_false = false;
    ws.early_active.clear();
    ws.late_partial.clear();
    // A late conjunct whose residual is already false is false whatever the late values are.
    // Once one conjunct is false the rest need no residuals: every solve stops at early_false
    // (networks.slugsin, where SYS_TRANS rules out most states: 16.7 -> 14.4 ms).
    auto specialize_all = [&](const std::vector<std::uint32_t>& conjuncts, std::vector<std::uint32_t>& open) {
        for (std::uint32_t c : conjuncts) {
            const std::uint32_t r = residual_of(ws, c, slots);
            if (r == residual_false) {
                ws.early_false = true;
                return;
            }
            if (r != residual_true) open.push_back(r);
        }
    };
    specialize_all(early_, ws.early_active);
    if (!ws.early_false) specialize_all(late_, ws.late_partial);
    ws.early_groups_known = false;
}

// The residual of residual `partial` once the late slots are known, keyed by both when the late
// values it reads fit 32 bits.
std::uint32_t section_solver::late_residual_of(workspace& ws, std::uint32_t partial, std::span<const interval> slots) const {
    const std::optional<std::uint64_t> key = values_key(partial, ws.residuals[partial].support, slots, layout_,
                                                        [&](slot_id s) { return free_index_of_slot_[s] < 0; });
    if (!key) return ws.intern(specialize(ws.residuals[partial], slots));
    if (const std::uint32_t known = ws.by_late_values.find(*key); known != id_by_key::absent) return known;
    const std::uint32_t id = ws.intern(specialize(ws.residuals[partial], slots));
    ws.by_late_values.insert(*key, id);
    return id;
}

std::span<const std::uint64_t> section_solver::all_values(workspace& ws, std::uint32_t free_index) const {
    std::vector<std::uint64_t>& values = ws.domain_values[free_index];
    if (values.empty()) {
        const std::uint32_t var = free_slots_[free_index] % num_vars_;
        const variable& v = layout_.variables[var];
        const std::uint32_t w = layout_.words;
        values.assign(v.domain_size() * w, 0);
        for (std::uint64_t k = 0; k < v.domain_size(); ++k)
            layout_.store(std::span(values).subspan(k * w, w), var, v.low + static_cast<std::int64_t>(k));
    }
    return values;
}

// Appends to `out`, for every way of picking one solution from each of `parts`, the OR of the
// picks and `prefix` (the first part varies slowest). Throws limit_error, before allocating,
// when `out` would hold more than ws.max_words: one step of a spec that leaves 33 output bits
// free has 2^33 replies, and bad_alloc, or the kernel, would stop it far past the limit.
void section_solver::append_product(const workspace& ws, std::span<const std::span<const std::uint64_t>> parts,
                                    std::span<const std::uint64_t> prefix, std::vector<std::uint64_t>& out) const {
    const std::uint32_t w = layout_.words;
    std::uint64_t words = w;
    for (const std::span<const std::uint64_t> part : parts) {
        const std::uint64_t solutions = part.size() / w;
        words = solutions != 0 && words > ws.max_words / solutions ? ws.max_words + 1 : words * solutions;
    }
    if (words > ws.max_words - std::min<std::uint64_t>(ws.max_words, out.size()))
        throw limit_error("memory limit reached: the valuations that one section of the spec allows at one step (the "
                          "initial states, or one state's moves, or one move's replies) need more than " +
                          std::to_string((ws.max_words * 8) >> 20) + " MiB");
    std::vector<std::uint64_t> acc(w * (parts.size() + 1), 0);
    std::copy(prefix.begin(), prefix.end(), acc.begin());
    auto step = [&](auto& self, std::size_t c) -> void {
        std::uint64_t* current = acc.data() + c * w;
        if (c == parts.size()) {
            out.insert(out.end(), current, current + w);
            return;
        }
        std::uint64_t* next = current + w;
        for (std::size_t at = 0; at < parts[c].size(); at += w) {
            for (std::uint32_t k = 0; k < w; ++k) next[k] = current[k] | parts[c][at + k];
            self(self, c + 1);
        }
    };
    step(step, 0);
}

// Enumerates the solutions of `ids` over `vars` by assigning the slots in order, narrowing
// integer domains by halves, and pruning whenever interval evaluation decides a residual
// false. Cheaper than solutions_of()'s specializing search when few bits are open.
void section_solver::search(workspace& ws, std::span<interval> slots, const std::vector<slot_id>& vars,
                            const std::vector<std::uint32_t>& ids, std::vector<std::uint64_t>& solutions) const {
    const std::size_t n = vars.size();
    const std::uint32_t w = layout_.words;
    if (std::all_of(ids.begin(), ids.end(), [&](std::uint32_t r) { return lane_tables::applies(ws.residuals[r]); })) {
        lane_tables tables(vars);
        for (std::uint32_t r : ids) tables.conjoin(ws.residuals[r]);
        tables.for_each_lane([&](std::size_t lane) {
            const std::size_t at = solutions.size();
            solutions.resize(at + w, 0);
            for (std::size_t j = 0; j < n; ++j)
                layout_.store(std::span(solutions).subspan(at, w), vars[j] % num_vars_,
                              static_cast<std::int64_t>((lane >> (n - 1 - j)) & 1U));
        });
        return;
    }
    // deciding[k]: the residuals whose last slot is vars[k]. Checking a residual only once all
    // its slots are narrowed costs less than it loses: with few open bits, pruning earlier on
    // partly known values rarely decides anything.
    std::vector<std::vector<const program*>> deciding(n);
    for (std::uint32_t r : ids)
        for (std::size_t k = 0; k < n; ++k)
            if (ws.residuals[r].support.back() == vars[k]) deciding[k].push_back(&ws.residuals[r]);
    std::vector<interval> domain(n);
    for (std::size_t k = 0; k < n; ++k) domain[k] = slots[vars[k]];
    auto narrow = [&](auto& self, std::size_t k, std::int64_t lo, std::int64_t hi) -> void {
        if (k == n) {
            const std::size_t at = solutions.size();
            solutions.resize(at + w, 0);
            for (std::size_t j = 0; j < n; ++j)
                layout_.store(std::span(solutions).subspan(at, w), vars[j] % num_vars_, slots[vars[j]].low);
            return;
        }
        slots[vars[k]] = {lo, hi};
        if (interval{lo, hi} != domain[k])
            for (const program* p : deciding[k])
                if (ws.eval.evaluate(*p, slots) == bool_false) return;
        if (lo < hi) {
            const std::int64_t mid = lo + (hi - lo) / 2;
            self(self, k, lo, mid);
            self(self, k, mid + 1, hi);
            return;
        }
        if (k + 1 < n) {
            self(self, k + 1, domain[k + 1].low, domain[k + 1].high);
            slots[vars[k + 1]] = domain[k + 1];
        } else {
            self(self, k + 1, 0, 0);
        }
    };
    narrow(narrow, 0, domain[0].low, domain[0].high);
    slots[vars[0]] = domain[0];
}

// Splits `ids` into groups of residuals that (transitively) share a slot, ordered by the
// smallest slot each reads. Not by residual ids: a workspace numbers residuals in the order it
// meets them, which differs between threads, and the groups' order is the order of the product
// of their solutions, so of the moves and replies, and so of the game's numbering.
void section_solver::group(workspace& ws, const std::vector<std::uint32_t>& ids,
                           std::vector<std::vector<std::uint32_t>>& groups) const {
    // The scratch lives in the workspace: a call per state and move allocated three arrays
    // (moving_obstacle 16x16_3glitches: 16 % of the time in here).
    std::vector<std::uint32_t>& parent = ws.group_parent;
    parent.resize(ids.size());
    std::iota(parent.begin(), parent.end(), 0U);
    for (std::uint32_t r = 0; r < ids.size(); ++r)
        for (slot_id s : ws.residuals[ids[r]].support) {
            std::int32_t& holder = ws.slot_holder[s];
            if (holder < 0)
                holder = static_cast<std::int32_t>(r);
            else
                parent[find(parent, r)] = find(parent, static_cast<std::uint32_t>(holder));
        }
    // (smallest slot, root) per group; supports are sorted, so a residual's smallest slot is its first.
    std::vector<std::pair<slot_id, std::uint32_t>>& order = ws.group_order;
    order.clear();
    std::vector<std::int32_t>& group_of = ws.group_of;
    group_of.assign(ids.size(), -1);
    for (std::uint32_t r = 0; r < ids.size(); ++r) {
        for (slot_id s : ws.residuals[ids[r]].support) ws.slot_holder[s] = -1;
        const std::uint32_t root = find(parent, r);
        const slot_id first = ws.residuals[ids[r]].support.front();
        if (group_of[root] < 0) {
            group_of[root] = static_cast<std::int32_t>(order.size());
            order.emplace_back(first, root);
        }
        slot_id& smallest = order[static_cast<std::size_t>(group_of[root])].first;
        smallest = std::min(smallest, first);
    }
    std::sort(order.begin(), order.end());
    for (std::size_t k = 0; k < order.size(); ++k) group_of[order[k].second] = static_cast<std::int32_t>(k);
    groups.resize(order.size());
    for (auto& members : groups) members.clear();
    for (std::uint32_t r = 0; r < ids.size(); ++r) groups[static_cast<std::size_t>(group_of[find(parent, r)])].push_back(ids[r]);
}

// The parts whose product is the solution set of `ids` over the slots `in_play`: the
// solutions of each of `groups` (group() of `ids`), then every value of each slot that none of
// them reads. False when some group has no solution.
bool section_solver::collect_parts(workspace& ws, std::span<interval> slots, const std::vector<std::uint32_t>& ids,
                                   const std::vector<slot_id>& in_play, const std::vector<std::vector<std::uint32_t>>& groups,
                                   std::vector<std::span<const std::uint64_t>>& parts) const {
    // The unread slots first: the scratch marks must be clear again before the recursion.
    for (std::uint32_t r : ids)
        for (slot_id s : ws.residuals[r].support) ws.slot_read[s] = 1;
    std::vector<slot_id> unread;
    for (slot_id s : in_play)
        if (!ws.slot_read[s]) unread.push_back(s);
    for (std::uint32_t r : ids)
        for (slot_id s : ws.residuals[r].support) ws.slot_read[s] = 0;
    for (const std::vector<std::uint32_t>& members : groups) {
        const std::span<const std::uint64_t> solutions = solutions_of(ws, slots, members);
        if (solutions.empty()) return false;
        parts.push_back(solutions);
    }
    for (slot_id s : unread) parts.push_back(all_values(ws, static_cast<std::uint32_t>(free_index_of_slot_[s])));
    return true;
}

// The solutions of the free slots that the residuals `ids` read (sorted, distinct, connected
// through shared slots), memoized by `ids`. Few open bits are searched directly (search());
// otherwise it branches on the slot most residuals read,
// narrowing integer domains by halves while interval evaluation prunes, and specializes the
// residuals to each value. Specialized residuals that coincide (as after different bits of
// an adder that give the same partial sum) hit the memo, which keeps bit-level arithmetic
// from blowing up into a search over all its bit patterns.
std::span<const std::uint64_t> section_solver::solutions_of(workspace& ws, std::span<interval> slots,
                                                            const std::vector<std::uint32_t>& ids) const {
    if (const auto* known = ws.component_solutions.find(ids)) return *known;
    std::vector<slot_id> vars;
    for (std::uint32_t r : ids) vars.insert(vars.end(), ws.residuals[r].support.begin(), ws.residuals[r].support.end());
    std::sort(vars.begin(), vars.end());
    auto reads = [&](std::uint32_t r, slot_id v) {
        const std::vector<slot_id>& sup = ws.residuals[r].support;
        return std::binary_search(sup.begin(), sup.end(), v);
    };
    vars.erase(std::unique(vars.begin(), vars.end()), vars.end());
    std::uint32_t bits = 0;
    for (slot_id s : vars) bits += layout_.fields[s % num_vars_].width;
    if (bits <= small_search_bits) {
        std::vector<std::uint64_t> result;
        search(ws, slots, vars, ids, result);
        return ws.component_solutions.insert(ids, result);
    }
    // Branch on the slot the largest residual loads first: programs compute in dependency
    // order, so this follows the formula's own order (for an adder, the innermost sum first,
    // after which specialized residuals of equal partial sums coincide).
    // Among residuals of equal size the smallest such slot wins, so that the choice does not
    // depend on residual ids (see group()).
    auto first_load = [&](std::uint32_t r) {
        const std::vector<instruction>& code = ws.residuals[r].code;
        return std::find_if(code.begin(), code.end(), [](const instruction& in) { return in.op == opcode::load; })->a;
    };
    const std::uint32_t largest = *std::max_element(ids.begin(), ids.end(), [&](std::uint32_t a, std::uint32_t b) {
        const std::size_t size_a = ws.residuals[a].code.size(), size_b = ws.residuals[b].code.size();
        return size_a != size_b ? size_a < size_b : first_load(a) > first_load(b);
    });
    const slot_id v = first_load(largest);
    std::vector<std::uint32_t> touching, rest;
    for (std::uint32_t r : ids) (reads(r, v) ? touching : rest).push_back(r);
    std::vector<slot_id> others;
    std::copy_if(vars.begin(), vars.end(), std::back_inserter(others), [&](slot_id s) { return s != v; });

    const std::uint32_t w = layout_.words;
    const interval domain = slots[v];
    std::vector<std::uint64_t> result;
    auto leaf = [&](std::int64_t x) {
        slots[v] = {x, x};
        std::vector<std::uint32_t> next = rest;
        for (std::uint32_t r : touching) {
            const std::uint32_t id = ws.intern(specialize(ws.residuals[r], slots));
            if (id == residual_false) return;
            if (id != residual_true) next.push_back(id);
        }
        slots[v] = domain;
        std::sort(next.begin(), next.end());
        next.erase(std::unique(next.begin(), next.end()), next.end());
        // The other slots: groups of the specialized residuals, and slots nothing reads any more.
        std::vector<std::span<const std::uint64_t>> parts;
        std::vector<std::vector<std::uint32_t>> groups;
        group(ws, next, groups);
        if (!collect_parts(ws, slots, next, others, groups, parts)) return;
        std::vector<std::uint64_t> prefix(w, 0);
        layout_.store(prefix, v % num_vars_, x);
        append_product(ws, parts, prefix, result);
    };
    auto narrow = [&](auto& self, std::int64_t lo, std::int64_t hi) -> void {
        if (lo == hi) {
            leaf(lo);
            slots[v] = domain;
            return;
        }
        if (interval{lo, hi} != domain) {
            slots[v] = {lo, hi};
            const bool refuted = std::any_of(touching.begin(), touching.end(),
                                             [&](std::uint32_t r) { return ws.eval.evaluate(ws.residuals[r], slots) == bool_false; });
            slots[v] = domain;
            if (refuted) return;
        }
        const std::int64_t mid = lo + (hi - lo) / 2;
        self(self, lo, mid);
        self(self, mid + 1, hi);
    };
    narrow(narrow, domain.low, domain.high);
    return ws.component_solutions.insert(ids, result);
}

// The groups of the early residuals and per slot the group that may be filtered there (see
// filter_early): one with few bits in all, so that search() lists its solutions directly.
void section_solver::find_early_groups(workspace& ws) const {
    for (const std::vector<slot_id>& group_slots : ws.early_group_slots)
        for (slot_id s : group_slots) ws.early_group_of_slot[s] = -1;
    group(ws, ws.early_active, ws.early_groups);
    ws.early_group_slots.resize(ws.early_groups.size());
    for (std::size_t g = 0; g < ws.early_groups.size(); ++g) {
        std::vector<slot_id>& group_slots = ws.early_group_slots[g];
        group_slots.clear();
        for (std::uint32_t r : ws.early_groups[g])
            group_slots.insert(group_slots.end(), ws.residuals[r].support.begin(), ws.residuals[r].support.end());
        std::sort(group_slots.begin(), group_slots.end());
        group_slots.erase(std::unique(group_slots.begin(), group_slots.end()), group_slots.end());
        std::uint32_t bits = 0;
        for (slot_id s : group_slots) bits += layout_.fields[s % num_vars_].width;
        if (bits <= small_search_bits)
            for (slot_id s : group_slots) ws.early_group_of_slot[s] = static_cast<std::int32_t>(g);
    }
    ws.early_groups_known = true;
    ws.early_parts_known = false;
}

// The solutions as the early residuals' solutions that the late residuals accept, where each
// late residual reads the slots of one small group of the early residuals, and that group has
// few solutions: adding the residual to the group changes neither the groups nor the order in
// which search() lists the group's solutions, so the answer is the one solve() would search
// for, and filtering a state's few early solutions, found once, costs less than searching anew
// for each move (gridworld: x' and y' within one step of x and y, 5 solutions, against the
// obstacles' next positions). Otherwise false, leaving ws.parts as it was; when true,
// `solvable` says whether there are solutions, and then ws.parts holds their parts.
bool section_solver::filter_early(workspace& ws, std::span<interval> slots, bool& solvable) const {
    if (!ws.early_groups_known) find_early_groups(ws);
    ws.late_groups.clear();
    for (std::uint32_t r : ws.late_active) {
        const std::vector<slot_id>& support = ws.residuals[r].support;
        const std::int32_t g = ws.early_group_of_slot[support.front()];
        const bool in_one_group =
            g >= 0 && std::all_of(support.begin(), support.end(), [&](slot_id s) { return ws.early_group_of_slot[s] == g; });
        if (!in_one_group) return ws.note_filtering(false);
        ws.late_groups.push_back(g);
    }
    if (!ws.early_parts_known) {
        ws.early_parts.clear();
        // In the groups find_early_groups() found (moving_obstacle 8x8_1glitches spent 28 % of
        // its time grouping, half of it grouping the same residuals again here).
        ws.early_solvable = collect_parts(ws, slots, ws.early_active, free_slots_, ws.early_groups, ws.early_parts);
        ws.early_parts_known = true;
    }
    solvable = ws.early_solvable;
    if (!solvable) return ws.note_filtering(true);
    const std::uint32_t w = layout_.words;
    for (std::int32_t g : ws.late_groups)
        if (ws.early_parts[static_cast<std::size_t>(g)].size() > max_filtered_solutions * w) return ws.note_filtering(false);
    ws.note_filtering(true);
    ws.parts.assign(ws.early_parts.begin(), ws.early_parts.end());
    ws.filtered.resize(std::max(ws.filtered.size(), ws.early_groups.size()));
    for (std::size_t g = 0; g < ws.early_groups.size(); ++g) {
        if (std::find(ws.late_groups.begin(), ws.late_groups.end(), static_cast<std::int32_t>(g)) == ws.late_groups.end()) continue;
        std::vector<std::uint64_t>& kept = ws.filtered[g];
        kept.clear();
        const std::vector<slot_id>& group_slots = ws.early_group_slots[g];
        ws.saved.clear();
        for (slot_id s : group_slots) ws.saved.push_back(slots[s]);
        for (std::size_t at = 0; at < ws.early_parts[g].size(); at += w) {
            const std::span<const std::uint64_t> solution = ws.early_parts[g].subspan(at, w);
            for (slot_id s : group_slots) {
                const std::int64_t value = layout_.value(solution, s % num_vars_);
                slots[s] = {value, value};
            }
            bool accepted = true;
            for (std::size_t k = 0; k < ws.late_active.size() && accepted; ++k)
                accepted = ws.late_groups[k] != static_cast<std::int32_t>(g) ||
                           ws.eval.evaluate(ws.residuals[ws.late_active[k]], slots) == bool_true;
            if (accepted) kept.insert(kept.end(), solution.begin(), solution.end());
        }
        for (std::size_t k = 0; k < group_slots.size(); ++k) slots[group_slots[k]] = ws.saved[k];
        solvable = !kept.empty();
        if (!solvable) return true;
        ws.parts[g] = kept;
    }
    return true;
}

bool section_solver::specialize_late(workspace& ws, std::span<const interval> slots) const {
    if (ws.early_false) return false;
    ws.late_active.clear();
    for (std::uint32_t partial : ws.late_partial) {
        const std::uint32_t r = late_residual_of(ws, partial, slots);
        if (r == residual_false) return false;
        if (r != residual_true) ws.late_active.push_back(r);
    }
    ws.active.assign(ws.early_active.begin(), ws.early_active.end());
    ws.active.insert(ws.active.end(), ws.late_active.begin(), ws.late_active.end());
    std::sort(ws.active.begin(), ws.active.end());
    ws.active.erase(std::unique(ws.active.begin(), ws.active.end()), ws.active.end());
    return true;
}

void section_solver::solve_specialized(workspace& ws, std::span<interval> slots, std::vector<std::uint64_t>& out) const {
    // The residuals determine the answer; many calls meet the same ones.
    if (ws.answers_on) {
        if (const auto* known = ws.answers.find(ws.active)) {
            ++ws.answer_hits;
            out.insert(out.end(), known->begin(), known->end());
            return;
        }
    }
    const std::size_t first = out.size();
    ws.parts.clear();
    bool solvable = false;
    if (!(ws.filter_on && filter_early(ws, slots, solvable))) {
        group(ws, ws.active, ws.groups);
        solvable = collect_parts(ws, slots, ws.active, free_slots_, ws.groups, ws.parts);
    }
    if (solvable) {
        const std::vector<std::uint64_t> nothing(layout_.words, 0);
        append_product(ws, ws.parts, nothing, out);
    }
    if (!ws.answers_on) return;
    ws.answers.insert(ws.active, std::span(out).subspan(first));
    if (++ws.answer_misses == answer_trial && ws.answer_hits < ws.answer_misses) {
        ws.answers_on = false;
        ws.answers.clear();
    }
}

}  // namespace gr1x::detail
