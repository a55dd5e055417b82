#pragma once
// Enumerates the assignments of a set of "free" slots that satisfy a conjunction, given
// known values for the other slots: the legal environment moves x' of a state, the legal
// system replies y' of a state and move, or the initial inputs and outputs.
//
// Every conjunct is specialized to the known slots, the residual being looked up in a cache
// keyed by the known values it reads. prepare() does that once per state for the values other
// than the "late" slots (for the replies: the next inputs); solve() then specializes the
// residuals of the conjuncts that read late slots to the late values, keyed by the residual
// and those values, so that states whose residuals coincide share the work. The answer for a
// set of residuals is cached. Otherwise the residuals fall apart into groups that share no
// free slot; each group is solved separately and memoized (see solutions_of), and the
// solutions are the product of the groups' solutions. Where each late residual reads the free
// slots of one small group of the early residuals, solve() filters that group's solutions,
// found once per prepare(), instead (see filter_early).

#include "compile/id_by_key.hpp"
#include "compile/program.hpp"
#include "compile/words_by_ids.hpp"

#include <gr1x/game.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

namespace gr1x::detail {

/// Folds x into the hash h (the memo tables' hash step).
inline std::uint64_t mix(std::uint64_t h, std::uint64_t x) { return (h ^ x) * 0x100000001b3ULL + 0x9e3779b97f4a7c15ULL; }

/// A memo key for residual `id` specialized to the values, in `slots`, of the slots of
/// `support` that `known` accepts: those values packed into the low 32 bits (each as value -
/// low), `id` above them; nullopt when the values need more than 32 bits.
template <class Known>
std::optional<std::uint64_t> values_key(std::uint32_t id, const std::vector<slot_id>& support, std::span<const interval> slots,
                                        const state_layout& layout, Known&& known) {
    std::uint64_t key = 0;
    std::uint32_t bits = 0;
    for (slot_id s : support) {
        if (!known(s)) continue;
        const state_layout::field& f = layout.fields[s % layout.variables.size()];
        if (bits + f.width > 32) return std::nullopt;
        key |= static_cast<std::uint64_t>(slots[s].low - f.low) << bits;
        bits += f.width;
    }
    return key | std::uint64_t{id} << 32;
}

/// Packs the values of some slots into one number, each as (value - low) at its own shift.
class key_layout {
public:
    key_layout(const std::vector<slot_id>& slots, const state_layout& layout);
    /// Whether the key fits 64 bits; otherwise it must not be used.
    bool fits() const { return bits_ <= 64; }
    std::uint32_t bits() const { return bits_; }
    std::uint64_t key(std::span<const interval> slots) const {
        std::uint64_t k = 0;
        for (const field& f : fields_) k |= static_cast<std::uint64_t>(slots[f.slot].low - f.low) << f.shift;
        return k;
    }

private:
    struct field {
        slot_id slot;
        std::uint32_t shift;
        std::int64_t low;
    };
    std::vector<field> fields_;
    std::uint32_t bits_ = 0;
};

/// Residual ids by the known values a conjunct reads: a direct table when those values span
/// few bits, a hash map otherwise.
class residual_cache {
public:
    explicit residual_cache(std::uint32_t key_bits);
    static constexpr std::uint32_t absent = ~std::uint32_t{0};
    std::uint32_t find(std::uint64_t key) const;
    void insert(std::uint64_t key, std::uint32_t id);
    void clear();

    /// The id stored for the known values `layout` packs from `slots`, made by make() and
    /// stored when absent; make() alone where the values do not fit a key.
    template <class Make>
    std::uint32_t find_or_make(const key_layout& layout, std::span<const interval> slots, Make&& make) {
        if (!layout.fits()) return make();
        const std::uint64_t key = layout.key(slots);
        std::uint32_t id = find(key);
        if (id == absent) {
            id = make();
            insert(key, id);
        }
        return id;
    }

private:
    static constexpr std::uint32_t max_table_bits = 12;
    std::vector<std::uint32_t> table_;
    std::unordered_map<std::uint64_t, std::uint32_t> map_;
};

class section_solver {
public:
    /// `free_slots` in the order their solutions are enumerated (ascending values, the first
    /// slot varying slowest); `late_slots` are known slots that change between calls of solve()
    /// without a new prepare(); `layout` packs the solutions.
    section_solver(std::vector<program> conjuncts, std::vector<slot_id> free_slots, const std::vector<slot_id>& late_slots,
                   const state_layout& layout);

    /// Caches and scratch space of one thread.
    class workspace {
    public:
        std::uint32_t intern(program&& p);
        /// Drops every cache once they hold too much; they only speed things up.
        void trim();
        /// How often trim() dropped the caches: residual ids from before are void.
        std::uint64_t trims = 0;

        struct code_hash {
            std::size_t operator()(const std::vector<instruction>& code) const;
        };

        evaluator eval;
        std::vector<program> residuals{program{{{.value = 1}}, {}}, program{{{.value = 0}}, {}}};  // ids 0, 1
        std::unordered_map<std::vector<instruction>, std::uint32_t, code_hash> residual_ids;
        std::vector<residual_cache> by_known_values;  // per conjunct
        words_by_ids component_solutions;
        // Whole answers by the set of residuals they came from; switched off when it rarely hits.
        words_by_ids answers;
        std::size_t answer_hits = 0, answer_misses = 0;
        bool answers_on = true;
        std::vector<std::vector<std::uint64_t>> domain_values;  // per free slot, built on first use
        std::uint64_t max_words = 0;  // of solutions in one output vector (make_workspace)

        // What prepare() found: the residuals of the conjuncts that read no late slot, and (per
        // late conjunct) the residual left for solve() to specialize to the late values.
        bool early_false = false;
        std::vector<std::uint32_t> early_active;
        std::vector<std::uint32_t> late_partial;
        // Residual ids by (partial residual id, packed late values).
        id_by_key by_late_values{2};

        // The groups of the early residuals alone, for solve() to filter (filter_early), found
        // on first use after prepare(): per slot the group that may be filtered there (-1:
        // none), and, once a move needs them, the groups' solutions and the slots' values that
        // nothing reads.
        bool early_groups_known = false, early_parts_known = false, early_solvable = false;
        std::vector<std::vector<std::uint32_t>> early_groups;
        std::vector<std::vector<slot_id>> early_group_slots;
        std::vector<std::int32_t> early_group_of_slot;
        std::vector<std::span<const std::uint64_t>> early_parts;
        // Filtering stays on when it was usable at least as often as not in its trial.
        std::size_t filter_uses = 0, filter_misses = 0;
        bool filter_on = true;
        bool note_filtering(bool used);

        // Scratch reused across calls.
        std::vector<std::uint32_t> active, late_active;
        std::vector<std::int32_t> slot_holder;  // per slot, -1 between uses of group()
        std::vector<std::uint8_t> slot_read;    // per slot, 0 between uses of collect_parts()
        std::vector<std::vector<std::uint32_t>> groups;
        std::vector<std::uint32_t> group_parent;  // group()'s
        std::vector<std::pair<slot_id, std::uint32_t>> group_order;
        std::vector<std::int32_t> group_of;
        std::vector<std::span<const std::uint64_t>> parts;
        std::vector<std::int32_t> late_groups;
        std::vector<interval> saved;
        std::vector<std::vector<std::uint64_t>> filtered;  // per early group
    };
    /// A workspace whose enumerations stop with limit_error before their solutions would take
    /// more than half of `max_memory_bytes` (0: of detail::memory_limit's default), the other
    /// half being room for the vector they grow in to double.
    std::unique_ptr<workspace> make_workspace(std::uint64_t max_memory_bytes = 0) const;

    /// Specializes the conjuncts to the known slots other than the late ones, which must hold
    /// their whole domain. Call it whenever any known slot other than a late one changes.
    void prepare(workspace& ws, std::span<const interval> slots) const;

    /// Whether solve() reads the late slots after this prepare(); when not, every solve() until
    /// the next prepare() gives the same solutions.
    bool reads_late_slots(const workspace& ws) const { return !ws.late_partial.empty(); }
    /// Whether a conjunct is false after this prepare() whatever the late and free slots hold:
    /// then solve() finds nothing until the next prepare().
    bool unsolvable(const workspace& ws) const { return ws.early_false; }

    /// Appends each solution to `out` as a packed partial state (layout.words words holding
    /// only the free variables). `slots` must hold single values for every slot a conjunct
    /// reads apart from the free ones, and the full domain for the free slots; it is left so.
    void solve(workspace& ws, std::span<interval> slots, std::vector<std::uint64_t>& out) const {
        if (specialize_late(ws, slots)) solve_specialized(ws, slots, out);
    }

    /// solve() in two steps: the residuals left once the late slots are known, in ws.active
    /// (false: there is no solution, and ws.active is not set), which determine the solutions;
    /// then the solutions.
    bool specialize_late(workspace& ws, std::span<const interval> slots) const;
    void solve_specialized(workspace& ws, std::span<interval> slots, std::vector<std::uint64_t>& out) const;

private:
    struct conjunct_info {
        program code;
        key_layout key;  // over the known slots it reads, late ones excepted
    };

    std::uint32_t residual_of(workspace& ws, std::uint32_t c, std::span<const interval> slots) const;
    std::uint32_t late_residual_of(workspace& ws, std::uint32_t partial, std::span<const interval> slots) const;
    static std::uint32_t find(std::vector<std::uint32_t>& parent, std::uint32_t x);
    std::span<const std::uint64_t> solutions_of(workspace& ws, std::span<interval> slots,
                                                   const std::vector<std::uint32_t>& ids) const;
    void search(workspace& ws, std::span<interval> slots, const std::vector<slot_id>& vars,
                const std::vector<std::uint32_t>& ids, std::vector<std::uint64_t>& solutions) const;
    void group(workspace& ws, const std::vector<std::uint32_t>& ids, std::vector<std::vector<std::uint32_t>>& groups) const;
    bool collect_parts(workspace& ws, std::span<interval> slots, const std::vector<std::uint32_t>& ids,
                       const std::vector<slot_id>& in_play, const std::vector<std::vector<std::uint32_t>>& groups,
                       std::vector<std::span<const std::uint64_t>>& parts) const;
    bool filter_early(workspace& ws, std::span<interval> slots, bool& solvable) const;
    void find_early_groups(workspace& ws) const;
    void append_product(const workspace& ws, std::span<const std::span<const std::uint64_t>> parts,
                        std::span<const std::uint64_t> prefix, std::vector<std::uint64_t>& out) const;
    std::span<const std::uint64_t> all_values(workspace& ws, std::uint32_t free_index) const;

    std::vector<conjunct_info> conjuncts_;
    std::vector<std::uint32_t> early_, late_;  // conjunct indices
    std::vector<slot_id> free_slots_;
    std::vector<std::int32_t> free_index_of_slot_;  // -1 when not free
    const state_layout& layout_;
    std::uint32_t num_vars_;
};

}  // namespace gr1x::detail
