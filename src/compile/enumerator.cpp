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
constexpr std::size_t max_cached_words = std::size_t{1} << 25;

std::uint64_t mix(std::uint64_t h, std::uint64_t x) { return (h ^ x) * 0x100000001b3ULL + 0x9e3779b97f4a7c15ULL; }

std::uint32_t bit_width_of(const state_layout& layout, slot_id slot, std::uint32_t num_vars) {
    return layout.fields[slot % num_vars].width;
}

}  // namespace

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
    residuals.resize(2);
    residual_ids.clear();
    for (auto& m : by_known_values) m.clear();
    component_solutions.clear();
    cached_words = 0;
}

std::uint32_t section_solver::workspace::find(std::uint32_t x) {
    while (union_find[x] != x) x = union_find[x] = union_find[union_find[x]];
    return x;
}

section_solver::section_solver(std::vector<program> conjuncts, std::vector<slot_id> free_slots, const state_layout& layout)
    : free_slots_(std::move(free_slots)), layout_(layout), num_vars_(static_cast<std::uint32_t>(layout.variables.size())) {
    free_index_of_slot_.assign(2 * std::size_t{num_vars_}, -1);
    for (std::size_t k = 0; k < free_slots_.size(); ++k) free_index_of_slot_[free_slots_[k]] = static_cast<std::int32_t>(k);
    for (program& p : conjuncts) {
        conjunct_info info{.code = std::move(p), .known_support = {}, .cacheable = true};
        std::uint32_t bits = 0;
        for (slot_id s : info.code.support) {
            if (free_index_of_slot_[s] >= 0) continue;
            info.known_support.push_back(s);
            bits += bit_width_of(layout_, s, num_vars_);
        }
        info.cacheable = bits <= 64;
        conjuncts_.push_back(std::move(info));
    }
}

std::unique_ptr<section_solver::workspace> section_solver::make_workspace() const {
    auto ws = std::make_unique<workspace>();
    ws->by_known_values.resize(conjuncts_.size());
    ws->domain_values.resize(free_slots_.size());
    ws->union_find.resize(free_slots_.size());
    ws->component_of_root.resize(free_slots_.size());
    return ws;
}

std::uint32_t section_solver::residual_of(workspace& ws, std::uint32_t c, std::span<const interval> slots) const {
    const conjunct_info& info = conjuncts_[c];
    if (!info.cacheable) return ws.intern(specialize(info.code, slots));
    std::uint64_t key = 0;
    for (slot_id s : info.known_support) {
        const state_layout::field& f = layout_.fields[s % num_vars_];
        key = (f.width == 64 ? 0 : key << f.width) | static_cast<std::uint64_t>(slots[s].low - f.low);
    }
    auto& cache = ws.by_known_values[c];
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    const std::uint32_t id = ws.intern(specialize(info.code, slots));
    cache.emplace(key, id);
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

void section_solver::solve_component(workspace& ws, std::span<interval> slots, const component& comp,
                                     std::vector<std::uint64_t>& solutions) const {
    const std::size_t n = comp.vars.size();
    // touching[k]: the residuals that read comp.vars[k].
    std::vector<std::vector<const program*>> touching(n);
    for (std::uint32_t r : comp.residuals) {
        const program& p = ws.residuals[r];
        for (std::size_t k = 0; k < n; ++k)
            if (std::binary_search(p.support.begin(), p.support.end(), comp.vars[k])) touching[k].push_back(&p);
    }
    std::vector<interval> domain(n);
    for (std::size_t k = 0; k < n; ++k) domain[k] = slots[comp.vars[k]];
    const std::uint32_t w = layout_.words;

    // Narrows slot k to [lo, hi]; prunes when a residual is decided false; splits until single values.
    auto narrow = [&](auto& self, std::size_t k, std::int64_t lo, std::int64_t hi) -> void {
        if (k == n) {
            const std::size_t at = solutions.size();
            solutions.resize(at + w, 0);
            for (std::size_t j = 0; j < n; ++j)
                layout_.store(std::span(solutions).subspan(at, w), comp.vars[j] % num_vars_, slots[comp.vars[j]].low);
            return;
        }
        slots[comp.vars[k]] = {lo, hi};
        if (interval{lo, hi} != domain[k])
            for (const program* p : touching[k])
                if (ws.eval.evaluate(*p, slots) == bool_false) return;
        if (lo == hi) {
            if (k + 1 < n) {
                self(self, k + 1, domain[k + 1].low, domain[k + 1].high);
                slots[comp.vars[k + 1]] = domain[k + 1];
            } else {
                self(self, k + 1, 0, 0);
            }
            return;
        }
        const std::int64_t mid = lo + (hi - lo) / 2;
        self(self, k, lo, mid);
        self(self, k, mid + 1, hi);
    };
    narrow(narrow, 0, domain[0].low, domain[0].high);
    slots[comp.vars[0]] = domain[0];
}

void section_solver::solve(workspace& ws, std::span<interval> slots, std::vector<std::uint64_t>& out) const {
    ws.trim();
    ws.active.clear();
    for (std::uint32_t c = 0; c < conjuncts_.size(); ++c) {
        const std::uint32_t r = residual_of(ws, c, slots);
        if (r == residual_false) return;
        if (r != residual_true) ws.active.push_back(r);
    }
    std::sort(ws.active.begin(), ws.active.end());
    ws.active.erase(std::unique(ws.active.begin(), ws.active.end()), ws.active.end());

    // Free slots that share a residual belong to one group.
    const std::uint32_t nfree = static_cast<std::uint32_t>(free_slots_.size());
    std::iota(ws.union_find.begin(), ws.union_find.end(), 0U);
    for (std::uint32_t r : ws.active) {
        const std::vector<slot_id>& support = ws.residuals[r].support;
        for (slot_id s : support)
            if (free_index_of_slot_[s] < 0) throw internal_error("a residual reads a slot that is neither known nor free");
        const std::uint32_t first = ws.find(static_cast<std::uint32_t>(free_index_of_slot_[support[0]]));
        for (slot_id s : support) ws.union_find[ws.find(static_cast<std::uint32_t>(free_index_of_slot_[s]))] = first;
    }
    std::fill(ws.component_of_root.begin(), ws.component_of_root.end(), -1);
    std::size_t ncomp = 0;
    for (std::uint32_t k = 0; k < nfree; ++k) {
        const std::uint32_t root = ws.find(k);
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
        const std::uint32_t root = ws.find(static_cast<std::uint32_t>(free_index_of_slot_[ws.residuals[r].support[0]]));
        ws.components[static_cast<std::size_t>(ws.component_of_root[root])].residuals.push_back(r);
    }

    // Solutions of each group; an unconstrained slot takes every value of its domain.
    const std::uint32_t w = layout_.words;
    ws.parts.clear();
    for (std::size_t c = 0; c < ncomp; ++c) {
        const component& comp = ws.components[c];
        if (comp.residuals.empty()) {
            ws.parts.push_back(all_values(ws, static_cast<std::uint32_t>(free_index_of_slot_[comp.vars[0]])));
            continue;
        }
        auto it = ws.component_solutions.find(comp.residuals);
        if (it == ws.component_solutions.end()) {
            std::vector<std::uint64_t> solutions;
            solve_component(ws, slots, comp, solutions);
            ws.cached_words += solutions.size();
            it = ws.component_solutions.emplace(comp.residuals, std::move(solutions)).first;
        }
        if (it->second.empty()) return;
        ws.parts.push_back(it->second);
    }

    // The product, first group varying slowest.
    if (nfree == 0) {
        out.insert(out.end(), w, 0);
        return;
    }
    ws.combined.assign(w * (ncomp + 1), 0);
    auto product = [&](auto& self, std::size_t c) -> void {
        std::uint64_t* acc = ws.combined.data() + c * w;
        if (c == ncomp) {
            out.insert(out.end(), acc, acc + w);
            return;
        }
        const std::span<const std::uint64_t> part = ws.parts[c];
        std::uint64_t* next = acc + w;
        for (std::size_t at = 0; at < part.size(); at += w) {
            for (std::uint32_t k = 0; k < w; ++k) next[k] = acc[k] | part[at + k];
            self(self, c + 1);
        }
    };
    product(product, 0);
}

}  // namespace gr1x::detail
