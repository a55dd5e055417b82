#include <gr1x/error.hpp>
#include <gr1x/game.hpp>

#include <bit>
#include <iterator>
#include <utility>

namespace gr1x {
namespace {

// Walks all edges in CSR order without materializing them: first every state -> choice
// edge (the k-th goes to choice k, since choices are numbered state by state), then every
// choice -> target edge.
class edge_walker {
public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = std::pair<std::uint32_t, std::uint32_t>;
    using difference_type = std::ptrdiff_t;
    using pointer = const value_type*;
    using reference = value_type;

    edge_walker() = default;
    edge_walker(const game_parts* p, std::uint32_t edge) : p_(p), edge_(edge) { settle(); }

    value_type operator*() const {
        const std::uint32_t states = static_cast<std::uint32_t>(p_->choice_begin.size() - 1);
        const std::uint32_t choices = static_cast<std::uint32_t>(p_->reply_begin.size() - 1);
        if (edge_ < choices) return {source_, states + edge_};
        return {states + source_, p_->reply_target[edge_ - choices]};
    }
    edge_walker& operator++() {
        ++edge_;
        settle();
        return *this;
    }
    edge_walker operator++(int) {
        edge_walker old = *this;
        ++*this;
        return old;
    }
    friend bool operator==(const edge_walker& a, const edge_walker& b) { return a.edge_ == b.edge_; }

private:
    // Moves source_ to the node whose out-edge range holds edge_.
    void settle() {
        const std::uint32_t choices = static_cast<std::uint32_t>(p_->reply_begin.size() - 1);
        if (edge_ < choices) {
            if (edge_ == 0) source_ = 0;
            while (p_->choice_begin[source_ + 1] <= edge_) ++source_;
        } else {
            if (edge_ == choices) source_ = 0;
            const std::uint32_t reply = edge_ - choices;
            if (reply < p_->reply_target.size())
                while (p_->reply_begin[source_ + 1] <= reply) ++source_;
        }
    }

    const game_parts* p_ = nullptr;
    std::uint32_t edge_ = 0;
    std::uint32_t source_ = 0;
};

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
    words = word + 1;
}

game::game(game_parts&& p) : layout_(std::move(p.layout)) {
    require(p.choice_begin.size() >= 1 && p.reply_begin.size() >= 1, "offset tables are empty");
    const std::size_t states = p.choice_begin.size() - 1;
    const std::size_t choices = p.reply_begin.size() - 1;
    const std::size_t replies = p.reply_target.size();
    require(states + choices < (std::size_t{1} << 32) && choices + replies < (std::size_t{1} << 32),
            "more than 2^32 nodes or edges");
    require(is_offset_table(p.choice_begin, choices), "choice_begin");
    require(is_offset_table(p.reply_begin, replies), "reply_begin");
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
    const auto edges = static_cast<std::uint32_t>(choices + replies);
    graph_ = graph_type(boost::edges_are_unsorted_multi_pass, edge_walker(&p, 0), edge_walker(&p, edges), num_nodes());
}

std::span<const node_id> game::predecessors(node_id t) const {
    const auto& b = graph_.m_backward;
    return std::span<const node_id>(b.m_column).subspan(b.m_rowstart[t], b.m_rowstart[t + 1] - b.m_rowstart[t]);
}

std::span<const std::uint32_t> game::predecessor_edges(node_id t) const {
    const auto& b = graph_.m_backward;
    return std::span<const std::uint32_t>(b.m_edge_properties)
        .subspan(b.m_rowstart[t], b.m_rowstart[t + 1] - b.m_rowstart[t]);
}

std::size_t game::memory_bytes() const {
    auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
    std::size_t total = bytes(packed_states_) + bytes(graph_.m_forward.m_rowstart) + bytes(graph_.m_forward.m_column) +
                        bytes(graph_.m_backward.m_rowstart) + bytes(graph_.m_backward.m_column) +
                        bytes(graph_.m_backward.m_edge_properties) + bytes(initial_.states) + bytes(initial_.group_begin);
    for (const auto* goals : {&env_goals_, &sys_goals_})
        for (const bit_set& goal : *goals) total += goal.words().size() * sizeof(std::uint64_t);
    return total;
}

}  // namespace gr1x
