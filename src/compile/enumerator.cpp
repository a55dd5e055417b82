#include "compile/enumerator.hpp"

#include <gr1x/error.hpp>

#include <algorithm>
#include <numeric>

namespace gr1x::detail {
namespace {

constexpr std::uint32_t residual_true = 0;
constexpr std::uint32_t residual_false = 1;

// Caches are dropped wholesale once they hold this much; they only speed things up.
constexpr std::size_t max_residuals = 1 << 20;
constexpr std::size_t max_cached_words = std::size_t{1} << 23;
// Components with at most this many open bits are searched directly, larger ones by
// specializing (see solutions_of).
constexpr std::uint32_t small_search_bits = 12;
// The whole-answer cache must hit at least as often as it misses to stay on.
constexpr std::size_t answer_trial = 4096;

std::uint64_t mix(std::uint64_t h, std::uint64_t x) { return (h ^ x) * 0x100000001b3ULL + 0x9e3779b97f4a7c15ULL; }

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

std::size_t section_solver::workspace::ids_hash::operator()(const std::vector<std::uint32_t>& ids) const {
    std::uint64_t h = ids.size();
    for (std::uint32_t id : ids) h = mix(h, id);
    return h;
}

std::uint32_t section_solver::workspace::intern(program&& p) {
    if (p.is_constant()) return p.code[0].value != 0 ? residual_true : residual_false;
    auto [it, inserted] = residual_ids.try_emplace(p.code, static_cast<std::uint32_t>(residuals.size()));
    if (inserted) residuals.push_back(std::move(p));
    return it->second;
}

void section_solver::workspace::trim() {
    if (residuals.size() < max_residuals && cached_words < max_cached_words) return;
    // Residual ids change, so everything that refers to them goes too (prepare() runs again
    // before the next solve, see section_solver::prepare).
    residuals.resize(2);
    residual_ids.clear();
    for (residual_cache& c : by_known_values) c.clear();
    component_solutions.clear();
    answers.clear();
    cached_words = 0;
}

std::uint32_t section_solver::find(std::vector<std::uint32_t>& parent, std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
}

section_solver::section_solver(std::vector<program> conjuncts, std::vector<slot_id> free_slots,
                               const std::vector<slot_id>& late_slots, const state_layout& layout)
    : answer_key_({}, layout),
      free_slots_(std::move(free_slots)),
      layout_(layout),
      num_vars_(static_cast<std::uint32_t>(layout.variables.size())) {
    free_index_of_slot_.assign(2 * std::size_t{num_vars_}, -1);
    for (std::size_t k = 0; k < free_slots_.size(); ++k) free_index_of_slot_[free_slots_[k]] = static_cast<std::int32_t>(k);
    std::vector<slot_id> all_known;
    for (program& p : conjuncts) {
        std::vector<slot_id> known;
        for (slot_id s : p.support)
            if (free_index_of_slot_[s] < 0) known.push_back(s);
        const bool late = std::any_of(known.begin(), known.end(), [&](slot_id s) {
            return std::find(late_slots.begin(), late_slots.end(), s) != late_slots.end();
        });
        (late ? late_ : early_).push_back(static_cast<std::uint32_t>(conjuncts_.size()));
        all_known.insert(all_known.end(), known.begin(), known.end());
        conjuncts_.push_back({std::move(p), key_layout(known, layout_), late});
    }
    std::sort(all_known.begin(), all_known.end());
    all_known.erase(std::unique(all_known.begin(), all_known.end()), all_known.end());
    answer_key_ = key_layout(all_known, layout_);
}

std::unique_ptr<section_solver::workspace> section_solver::make_workspace() const {
    auto ws = std::make_unique<workspace>();
    for (const conjunct_info& c : conjuncts_) ws->by_known_values.emplace_back(c.key.bits());
    ws->domain_values.resize(free_slots_.size());
    ws->union_find.resize(free_slots_.size());
    ws->early_union_find.resize(free_slots_.size());
    ws->component_of_root.resize(free_slots_.size());
    return ws;
}

std::uint32_t section_solver::residual_of(workspace& ws, std::uint32_t c, std::span<const interval> slots) const {
    const conjunct_info& info = conjuncts_[c];
    if (!info.key.fits()) return ws.intern(specialize(info.code, slots));
    const std::uint64_t key = info.key.key(slots);
    residual_cache& cache = ws.by_known_values[c];
    std::uint32_t id = cache.find(key);
    if (id == residual_cache::absent) {
        id = ws.intern(specialize(info.code, slots));
        cache.insert(key, id);
    }
    return id;
}

// Joins, in `parent`, the free slots that one of `residuals` reads together.
void section_solver::unite(const workspace& ws, std::span<const std::uint32_t> residuals,
                           std::vector<std::uint32_t>& parent) const {
    for (std::uint32_t r : residuals) {
        const std::vector<slot_id>& support = ws.residuals[r].support;
        for (slot_id s : support)
            if (free_index_of_slot_[s] < 0) throw internal_error("a residual reads a slot that is neither known nor free");
        const std::uint32_t first = find(parent, static_cast<std::uint32_t>(free_index_of_slot_[support[0]]));
        for (slot_id s : support) parent[find(parent, static_cast<std::uint32_t>(free_index_of_slot_[s]))] = first;
    }
}

void section_solver::prepare(workspace& ws, std::span<const interval> slots) const {
    ws.trim();
    ws.early_false = false;
    ws.early_active.clear();
    for (std::uint32_t c : early_) {
        const std::uint32_t r = residual_of(ws, c, slots);
        if (r == residual_false) ws.early_false = true;
        if (r != residual_true) ws.early_active.push_back(r);
    }
    std::sort(ws.early_active.begin(), ws.early_active.end());
    ws.early_active.erase(std::unique(ws.early_active.begin(), ws.early_active.end()), ws.early_active.end());
    if (ws.early_false) return;
    std::iota(ws.early_union_find.begin(), ws.early_union_find.end(), 0U);
    unite(ws, ws.early_active, ws.early_union_find);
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
// picks and `prefix` (the first part varies slowest).
void section_solver::append_product(std::span<const std::span<const std::uint64_t>> parts,
                                    std::span<const std::uint64_t> prefix, std::vector<std::uint64_t>& out) const {
    const std::uint32_t w = layout_.words;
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
    // touching[k]: the residuals that read vars[k].
    std::vector<std::vector<const program*>> touching(n);
    for (std::uint32_t r : ids)
        for (std::size_t k = 0; k < n; ++k)
            if (std::binary_search(ws.residuals[r].support.begin(), ws.residuals[r].support.end(), vars[k]))
                touching[k].push_back(&ws.residuals[r]);
    std::vector<interval> domain(n);
    for (std::size_t k = 0; k < n; ++k) domain[k] = slots[vars[k]];
    const std::uint32_t w = layout_.words;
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
            for (const program* p : touching[k])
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

// Groups residuals that (transitively) share a free slot.
std::vector<std::vector<std::uint32_t>> section_solver::components_of(const workspace& ws,
                                                                      const std::vector<std::uint32_t>& ids) const {
    std::vector<std::uint32_t> parent(ids.size());
    std::iota(parent.begin(), parent.end(), 0U);
    std::vector<std::int64_t> holder(2 * std::size_t{num_vars_}, -1);  // per slot: a residual that reads it
    for (std::uint32_t r = 0; r < ids.size(); ++r)
        for (slot_id s : ws.residuals[ids[r]].support) {
            if (holder[s] < 0)
                holder[s] = r;
            else
                parent[find(parent, r)] = find(parent, static_cast<std::uint32_t>(holder[s]));
        }
    std::vector<std::vector<std::uint32_t>> groups;
    std::vector<std::int64_t> group_of(ids.size(), -1);
    for (std::uint32_t r = 0; r < ids.size(); ++r) {
        const std::uint32_t root = find(parent, r);
        if (group_of[root] < 0) {
            group_of[root] = static_cast<std::int64_t>(groups.size());
            groups.emplace_back();
        }
        groups[static_cast<std::size_t>(group_of[root])].push_back(ids[r]);
    }
    return groups;
}

// The solutions of the free slots that the residuals `ids` read (sorted, distinct, connected
// through shared slots), memoized by `ids`. Few open bits are searched directly (search());
// otherwise it branches on the slot most residuals read,
// narrowing integer domains by halves while interval evaluation prunes, and specializes the
// residuals to each value. Specialized residuals that coincide (as after different bits of
// an adder that give the same partial sum) hit the memo, which keeps bit-level arithmetic
// from blowing up into a search over all its bit patterns.
const std::vector<std::uint64_t>& section_solver::solutions_of(workspace& ws, std::span<interval> slots,
                                                               const std::vector<std::uint32_t>& ids) const {
    if (auto it = ws.component_solutions.find(ids); it != ws.component_solutions.end()) return it->second;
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
        ws.cached_words += result.size();
        return ws.component_solutions.emplace(ids, std::move(result)).first->second;
    }
    // Branch on the slot the largest residual loads first: programs compute in dependency
    // order, so this follows the formula's own order (for an adder, the innermost sum first,
    // after which specialized residuals of equal partial sums coincide).
    const program& largest = ws.residuals[*std::max_element(ids.begin(), ids.end(), [&](std::uint32_t a, std::uint32_t b) {
        return ws.residuals[a].code.size() < ws.residuals[b].code.size();
    })];
    const slot_id v = std::find_if(largest.code.begin(), largest.code.end(), [](const instruction& in) {
                          return in.op == opcode::load;
                      })->a;
    std::vector<std::uint32_t> touching, rest;
    for (std::uint32_t r : ids) (reads(r, v) ? touching : rest).push_back(r);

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
        std::vector<bool> covered(vars.size(), false);
        for (const std::vector<std::uint32_t>& group : components_of(ws, next)) {
            for (std::uint32_t r : group)
                for (slot_id s : ws.residuals[r].support)
                    covered[static_cast<std::size_t>(std::lower_bound(vars.begin(), vars.end(), s) - vars.begin())] = true;
            const std::vector<std::uint64_t>& sub = solutions_of(ws, slots, group);
            if (sub.empty()) return;
            parts.push_back(sub);
        }
        for (std::size_t k = 0; k < vars.size(); ++k)
            if (!covered[k] && vars[k] != v) parts.push_back(all_values(ws, static_cast<std::uint32_t>(free_index_of_slot_[vars[k]])));
        std::vector<std::uint64_t> prefix(w, 0);
        layout_.store(prefix, v % num_vars_, x);
        append_product(parts, prefix, result);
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
    ws.cached_words += result.size();
    return ws.component_solutions.emplace(ids, std::move(result)).first->second;
}

void section_solver::solve(workspace& ws, std::span<interval> slots, std::vector<std::uint64_t>& out) const {
    if (ws.early_false) return;
    if (!answer_key_.fits() || !ws.answers_on) {
        solve_uncached(ws, slots, out);
        return;
    }
    const std::uint64_t key = answer_key_.key(slots);
    if (auto it = ws.answers.find(key); it != ws.answers.end()) {
        ++ws.answer_hits;
        out.insert(out.end(), it->second.begin(), it->second.end());
        return;
    }
    const std::size_t first = out.size();
    solve_uncached(ws, slots, out);
    ws.answers.emplace(key, std::vector<std::uint64_t>(out.begin() + static_cast<std::ptrdiff_t>(first), out.end()));
    ws.cached_words += out.size() - first;
    if (++ws.answer_misses == answer_trial && ws.answer_hits < ws.answer_misses) {
        ws.answers_on = false;
        ws.answers.clear();
    }
}

void section_solver::solve_uncached(workspace& ws, std::span<interval> slots, std::vector<std::uint64_t>& out) const {
    ws.active.assign(ws.early_active.begin(), ws.early_active.end());
    const std::size_t early_count = ws.active.size();
    for (std::uint32_t c : late_) {
        const std::uint32_t r = residual_of(ws, c, slots);
        if (r == residual_false) return;
        if (r != residual_true) ws.active.push_back(r);
    }
    ws.union_find.assign(ws.early_union_find.begin(), ws.early_union_find.end());
    if (ws.active.size() > early_count) {
        unite(ws, std::span(ws.active).subspan(early_count), ws.union_find);
        std::sort(ws.active.begin(), ws.active.end());
        ws.active.erase(std::unique(ws.active.begin(), ws.active.end()), ws.active.end());
    }

    // Free slots that share a residual belong to one group.
    const std::uint32_t nfree = static_cast<std::uint32_t>(free_slots_.size());
    std::fill(ws.component_of_root.begin(), ws.component_of_root.end(), -1);
    std::size_t ncomp = 0;
    for (std::uint32_t k = 0; k < nfree; ++k) {
        const std::uint32_t root = find(ws.union_find, k);
        if (ws.component_of_root[root] < 0) {
            ws.component_of_root[root] = static_cast<std::int32_t>(ncomp);
            if (ws.components.size() <= ncomp) ws.components.emplace_back();
            ws.components[ncomp].vars.clear();
            ws.components[ncomp].residuals.clear();
            ++ncomp;
        }
        ws.components[static_cast<std::size_t>(ws.component_of_root[root])].vars.push_back(free_slots_[k]);
    }
    for (std::uint32_t r : ws.active) {
        const std::uint32_t root = find(ws.union_find, static_cast<std::uint32_t>(free_index_of_slot_[ws.residuals[r].support[0]]));
        ws.components[static_cast<std::size_t>(ws.component_of_root[root])].residuals.push_back(r);
    }

    // Solutions of each group; an unconstrained slot takes every value of its domain.
    ws.parts.clear();
    for (std::size_t c = 0; c < ncomp; ++c) {
        const component& comp = ws.components[c];
        if (comp.residuals.empty()) {
            ws.parts.push_back(all_values(ws, static_cast<std::uint32_t>(free_index_of_slot_[comp.vars[0]])));
            continue;
        }
        const std::vector<std::uint64_t>& solutions = solutions_of(ws, slots, comp.residuals);
        if (solutions.empty()) return;
        ws.parts.push_back(solutions);
    }
    const std::vector<std::uint64_t> nothing(layout_.words, 0);
    append_product(ws.parts, nothing, out);
}

}  // namespace gr1x::detail
