#include <gr1x/error.hpp>
#include <gr1x/game.hpp>

#include "core/populate.hpp"
#include "core/release.hpp"

#include <algorithm>
#include <bit>
#include <numeric>
#include <utility>

namespace gr1x {
namespace {

void require(bool ok, const char* what) {
    if (!ok) throw usage_error(std::string("inconsistent game parts: ") + what);
}

bool is_offset_table(const std::vector<std::uint32_t>& begin, std::size_t total) {
    if (begin.empty() || begin.front() != 0 || begin.back() != total) return false;
    for (std::size_t k = 1; k < begin.size(); ++k)
        if (begin[k] < begin[k - 1]) return false;
    return true;
}

}  // namespace

state_layout::state_layout(std::vector<variable> vars) : variables(std::move(vars)) {
    std::uint32_t word = 0;
    std::uint32_t used = 0;
    for (const variable& v : variables) {
        const auto width = static_cast<std::uint32_t>(std::bit_width(static_cast<std::uint64_t>(v.high - v.low)));
        if (used + width > 64) {
            ++word;
            used = 0;
        }
        fields.push_back({word, used, width, v.low});
        used += width;
    }
    stored.assign(variables.size(), true);
    words = word + 1;
}

game::game(game_parts&& p) : layout_(std::move(p.layout)) {
    require(p.choice_begin.size() >= 1 && p.reply_begin.size() >= 1, "offset tables are empty");
    const std::size_t states = p.choice_begin.size() - 1;
    const std::size_t choices = p.reply_begin.size() - 1;
    const std::size_t replies = p.reply_target.size();
    const std::size_t choice_edges = p.state_choices.empty() ? choices : p.state_choices.size();
    require(states + choices < (std::size_t{1} << 32) && choice_edges + replies < (std::size_t{1} << 32),
            "more than 2^32 nodes or edges");
    require(is_offset_table(p.choice_begin, choice_edges), "choice_begin");
    require(is_offset_table(p.reply_begin, replies), "reply_begin");
    for (std::uint32_t c : p.state_choices) require(c < choices, "state choice out of range");
    require(p.packed_states.size() == states * layout_.words, "packed_states size");
    for (node_id t : p.reply_target) require(t < states, "reply target out of range");
    for (node_id s : p.initial.states) require(s < states, "initial state out of range");
    require(is_offset_table(p.initial.group_begin, p.initial.states.size()), "initial group_begin");
    for (const auto* goals : {&p.env_goals, &p.sys_goals})
        for (const bit_set& goal : *goals) require(goal.size() == replies, "goal size");

    num_states_ = static_cast<std::uint32_t>(states);
    num_choices_ = static_cast<std::uint32_t>(choices);
    num_replies_ = static_cast<std::uint32_t>(replies);
    packed_states_ = std::move(p.packed_states);
    initial_ = std::move(p.initial);
    env_goals_ = std::move(p.env_goals);
    sys_goals_ = std::move(p.sys_goals);
    build_choice_edges(p);
    build_graph(p);
}

// The state -> choice edges as node ids, and backward, the states of each choice (a counting
// sort by choice, in state order).
void game::build_choice_edges(game_parts& p) {
    choice_begin_ = std::move(p.choice_begin);
    if (p.state_choices.empty()) {
        p.state_choices.resize(num_choices_);
        std::iota(p.state_choices.begin(), p.state_choices.end(), 0U);
    }
    choice_nodes_ = std::move(p.state_choices);
    for (node_id& c : choice_nodes_) c += num_states_;
    detail::reserve_mapped(owner_begin_, std::size_t{num_choices_} + 1);
    owner_begin_.assign(std::size_t{num_choices_} + 1, 0);
    for (node_id c : choice_nodes_) ++owner_begin_[c - num_states_ + 1];
    for (std::uint32_t k = 0; k < num_choices_; ++k) owner_begin_[k + 1] += owner_begin_[k];
    detail::reserve_mapped(owner_nodes_, choice_nodes_.size());
    owner_nodes_.resize(choice_nodes_.size());
    std::vector<std::uint32_t> cursor(owner_begin_.begin(), owner_begin_.end() - 1);
    for (node_id s = 0; s < num_states_; ++s)
        for (std::uint32_t e = choice_begin_[s]; e < choice_begin_[s + 1]; ++e) {
            const std::uint32_t k = choice_nodes_[e] - num_states_;
            // The sweeps count a state's choices: one listed twice would never be counted down.
            require(cursor[k] == owner_begin_[k] || owner_nodes_[cursor[k] - 1] != s, "a choice repeated in a state");
            owner_nodes_[cursor[k]++] = s;
        }
}

// The parts are already in CSR order: choice c's replies go to its targets. The backward
// arrays list, per node, the sources and reply ids of its in-edges in forward order, as
// Boost's own constructor does.
void game::build_graph(game_parts& p) {
    const std::uint32_t nodes = num_nodes();
    auto& f = graph_.m_forward;
    detail::reserve_mapped(f.m_rowstart, std::size_t{nodes} + 1);
    f.m_rowstart.assign(std::size_t{num_states_} + 1, 0);  // states have no reply edges
    f.m_rowstart.insert(f.m_rowstart.end(), p.reply_begin.begin() + 1, p.reply_begin.end());
    detail::release(p.reply_begin);  // before the backward arrays
    f.m_column = std::move(p.reply_target);

    // Counting sort by target, in forward order; m_rowstart[t] serves as t's write cursor and is
    // shifted back afterwards, so no cursor array is needed.
    auto& b = graph_.m_backward;
    detail::reserve_mapped(b.m_rowstart, std::size_t{nodes} + 1);
    b.m_rowstart.assign(std::size_t{nodes} + 1, 0);
    for (node_id t : f.m_column) ++b.m_rowstart[t];
    std::uint32_t sum = 0;
    for (std::uint32_t n = 0; n <= nodes; ++n) sum = std::exchange(b.m_rowstart[n], sum) + sum;
    detail::reserve_mapped(b.m_column, f.m_column.size());
    b.m_column.resize(f.m_column.size());
    detail::reserve_mapped(b.m_edge_properties, f.m_column.size());
    b.m_edge_properties.resize(f.m_column.size());
    for (node_id c = num_states_; c < nodes; ++c)
        for (reply_id e = f.m_rowstart[c]; e < f.m_rowstart[c + 1]; ++e) {
            const std::uint32_t at = b.m_rowstart[f.m_column[e]]++;
            b.m_column[at] = c;
            b.m_edge_properties[at] = e;
        }
    // Each cursor now points at the next row's start: shift them back by one row.
    for (std::uint32_t n = nodes; n > 0; --n) b.m_rowstart[n] = b.m_rowstart[n - 1];
    b.m_rowstart[0] = 0;
}

std::span<const node_id> game::predecessors(node_id t) const {
    const auto& b = graph_.m_backward;
    return std::span<const node_id>(b.m_column).subspan(b.m_rowstart[t], b.m_rowstart[t + 1] - b.m_rowstart[t]);
}

std::span<const reply_id> game::predecessor_edges(node_id t) const {
    const auto& b = graph_.m_backward;
    return std::span<const reply_id>(b.m_edge_properties)
        .subspan(b.m_rowstart[t], b.m_rowstart[t + 1] - b.m_rowstart[t]);
}

std::span<const reply_id> game::replies_by_target() const { return graph_.m_backward.m_edge_properties; }

std::size_t game::memory_bytes() const {
    auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
    std::size_t total = bytes(packed_states_) + bytes(choice_begin_) + bytes(choice_nodes_) + bytes(owner_begin_) +
                        bytes(owner_nodes_) +
                        bytes(graph_.m_forward.m_rowstart) + bytes(graph_.m_forward.m_column) +
                        bytes(graph_.m_backward.m_rowstart) + bytes(graph_.m_backward.m_column) +
                        bytes(graph_.m_backward.m_edge_properties) + bytes(initial_.states) + bytes(initial_.group_begin);
    for (const auto* goals : {&env_goals_, &sys_goals_})
        for (const bit_set& goal : *goals) total += goal.words().size() * sizeof(std::uint64_t);
    return total;
}

}  // namespace gr1x
