#include "compile/compiled_spec.hpp"

#include <algorithm>
#include <array>
#include <span>

namespace gr1x::detail {
namespace {

// The program read on the next state: each current slot v becomes n + v.
program on_next_state(program p, std::uint32_t num_vars) {
    for (instruction& in : p.code)
        if (in.op == opcode::load) in.a += num_vars;
    for (slot_id& slot : p.support) slot += num_vars;
    return p;
}

// A goal on the current state alone is read on the next state (see compiled_spec's constructor).
goal_program classify(program code, std::uint32_t num_vars) {
    goal_program g{goal_program::reads::step, std::move(code)};
    const auto& sup = g.code.support;
    if (sup.empty()) {
        g.kind = goal_program::reads::nothing;
    } else if (sup.back() < num_vars) {
        g.code = on_next_state(std::move(g.code), num_vars);
        g.kind = goal_program::reads::target;
    } else if (sup.front() >= num_vars) {
        g.kind = goal_program::reads::target;
    }
    return g;
}

}  // namespace

compiled_spec::compiled_spec(const spec& s, bool drop_unread) : layout(s.variables), n(static_cast<std::uint32_t>(s.variables.size())) {
    for (std::uint32_t v = 0; v < n; ++v) (s.variables[v].owner == player::env ? inputs : outputs).push_back(v);
    domains.resize(2 * std::size_t{n});
    for (std::uint32_t v = 0; v < n; ++v) domains[v] = domains[n + v] = {s.variables[v].low, s.variables[v].high};
    std::array<std::vector<program>, section_count> parts;  // per section, its conjuncts split at top-level &
    for (section sec : all_sections)
        for (const conjunct& c : s[sec])
            for (expr_id part : split_conjunction(s.exprs, c.formula)) parts[static_cast<std::size_t>(sec)].push_back(compile_formula(s.exprs, part, n));
    // A variable that no formula reads is left out of the states (below) and not enumerated
    // either: its values would only repeat each valuation of the others (26 such outputs made
    // 2^26 copies of each initial state, and took 19 s for a game of 2 states).
    std::vector<bool> enumerated(n, !drop_unread);
    for (const std::vector<program>& section_parts : parts)
        for (const program& p : section_parts)
            for (slot_id slot : p.support) enumerated[slot % n] = true;
    auto slots_of = [&](const std::vector<std::uint32_t>& vars, bool next) {
        std::vector<slot_id> slots;
        for (std::uint32_t v : vars)
            if (enumerated[v]) slots.push_back(v + (next ? n : 0));
        return slots;
    };
    // Slots that some transition formula reads, and the current slots of the goals over the
    // whole step; read[v] for a current slot v means the state must remember variable v.
    std::vector<bool> read(2 * std::size_t{n}, false);
    auto note_reads = [&](const program& p) {
        for (slot_id slot : p.support) read[slot] = true;
    };
    for (section sec : {section::env_trans, section::sys_trans})
        for (const program& p : parts[static_cast<std::size_t>(sec)]) note_reads(p);
    auto solver = [&](section sec, std::vector<slot_id> free, const std::vector<slot_id>& late) {
        return std::make_unique<section_solver>(std::move(parts[static_cast<std::size_t>(sec)]), std::move(free), late, layout);
    };
    std::vector<bool> sys_init_reads(n, false);
    for (const program& p : parts[static_cast<std::size_t>(section::sys_init)])
        for (slot_id slot : p.support) sys_init_reads[slot % n] = true;
    env_init = solver(section::env_init, slots_of(inputs, false), {});
    sys_init = solver(section::sys_init, slots_of(outputs, false), {});
    env_trans = solver(section::env_trans, slots_of(inputs, true), {});
    // Replies are enumerated once per move: what reads only the state is prepared per state.
    sys_trans = solver(section::sys_trans, slots_of(outputs, true), slots_of(inputs, true));
    // A goal on the current state alone holds infinitely often on a play exactly when it holds
    // infinitely often on the next state. So every such goal is moved to the next state: then
    // a step's goals depend on the move and the reply alone, not on the state they leave, and
    // states can share choice nodes (see game.hpp). The goals on next values of variables which
    // neither the transitions nor a goal over the whole step read are evaluated on each reply
    // edge, from the step's values: the states need not hold those variables (patrol: the
    // sensors its assumption reads). Strategies read the goals from here too (stepper), so they
    // follow the same steps.
    const section liveness[2] = {section::env_liveness, section::sys_liveness};
    for (int p = 0; p < 2; ++p) {
        for (const conjunct& c : s[liveness[p]]) goals[p].push_back(classify(compile_formula(s.exprs, c.formula, n), n));
        if (goals[p].empty()) goals[p].push_back(classify(program{{{.value = 1}}, {}}, n));  // slugs' default `1`
        for (const goal_program& g : goals[p])
            if (g.kind == goal_program::reads::step)
                for (slot_id slot : g.code.support)
                    if (slot < n) read[slot] = true;
    }
    // Whether every variable of these next slots has its current value read.
    auto reads_kept = [&](std::span<const slot_id> next_slots) {
        return std::all_of(next_slots.begin(), next_slots.end(), [&](slot_id slot) { return read[slot - n]; });
    };
    for (auto& player_goals : goals)
        for (goal_program& g : player_goals) {
            if (g.kind == goal_program::reads::target && drop_unread && !reads_kept(g.code.support)) g.kind = goal_program::reads::step;
            if (g.kind != goal_program::reads::step) continue;
            step_goal_programs.push_back(g.code);
            const auto next_begin = std::lower_bound(g.code.support.begin(), g.code.support.end(), n);
            replies_differ_in_goals |= drop_unread && !reads_kept({next_begin, g.code.support.end()});
        }
    stored_mask.assign(layout.words, 0);
    group_mask.assign(layout.words, 0);
    for (std::uint32_t v = 0; v < n; ++v) {
        const bool keep = !drop_unread || read[v];
        layout.stored[v] = keep;
        if (!keep) (s.variables[v].owner == player::env ? drops_input : drops_output) = true;
        const state_layout::field& f = layout.fields[v];
        const std::uint64_t bits = f.width > 0 ? ((std::uint64_t{1} << f.width) - 1) << f.shift : 0;
        if (keep) stored_mask[f.word] |= bits;
        if (s.variables[v].owner == player::env && (keep || sys_init_reads[v])) group_mask[f.word] |= bits;
    }
}

void compiled_spec::load(std::span<interval> slots, std::span<const std::uint64_t> packed, std::uint32_t offset,
                         const std::vector<std::uint32_t>& vars) const {
    for (std::uint32_t v : vars) {
        const std::int64_t x = layout.value(packed, v);
        slots[offset + v] = {x, x};
    }
}

void compiled_spec::forget(std::span<interval> slots, std::uint32_t offset, const std::vector<std::uint32_t>& vars) const {
    for (std::uint32_t v : vars) slots[offset + v] = domains[offset + v];
}

}  // namespace gr1x::detail
