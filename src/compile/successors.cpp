#include "compile/successors.hpp"

#include "core/memory_limit.hpp"

#include <gr1x/error.hpp>

#include <string>

namespace gr1x::detail {

successors::successors(const compiled_spec& c, const compile_options& options)
    : c_(c),
      max_states_(options.max_states),
      table_(c_.layout.words),
      expander_(c_, 0, options.reuse_replies, exploring_templates, options.max_memory_bytes),
      packed_(c_.layout.words) {
    // The solver checks the memory as it expands; the initial states come before.
    const std::uint64_t limit = memory_limit(options.max_memory_bytes);
    add_initial_states(
        c_, options.max_memory_bytes, initial_, [this](std::span<const std::uint64_t> state) { return insert(state, hash_state(state)); },
        [&] {
            if (memory_bytes() + 4 * initial_.states.size() > limit)
                throw limit_error("memory limit reached: the initial states need more than " + std::to_string(limit >> 20) +
                                  " MiB; " + std::to_string(table_.size()) + " states discovered");
        });
}

node_id successors::insert(std::span<const std::uint64_t> state, std::uint64_t hash) {
    const node_id id = table_.insert(state, hash);
    if (max_states_ != 0 && table_.size() > max_states_)
        throw limit_error("state limit reached: more than " + std::to_string(max_states_) + " states discovered (--max-states)");
    return id;
}

std::uint32_t successors::choice_without_replies() {
    if (without_replies_ == ~std::uint32_t{0}) {
        without_replies_ = static_cast<std::uint32_t>(replies_.size());
        replies_.push_back({0, 0});
    }
    return without_replies_;
}

std::span<const std::uint32_t> successors::expand(node_id s) {
    const std::uint32_t w = c_.layout.words;
    const std::span<const std::uint64_t> state = table_.state(s);
    packed_.assign(state.begin(), state.end());
    batch_.clear();
    batch_.state_count = 1;
    batch_.packed = packed_;
    expander_.expand(batch_);
    state_choices_.clear();
    moves_ += batch_.choice_counts[0];
    std::size_t listing = 0, reply = 0;
    for (const std::uint32_t tmpl : batch_.choice_templates) {
        // A copy of a template is the choice that made it, which is stored: the expander's
        // batches of one state come in the order it made them.
        if (copies_template(tmpl)) {
            state_choices_.push_back(template_choices_[tmpl / 2]);
            continue;
        }
        const std::uint32_t count = batch_.reply_counts[listing++];
        if (count == 0 && tmpl == no_template) {
            state_choices_.push_back(choice_without_replies());
            continue;
        }
        const std::uint32_t begin = static_cast<std::uint32_t>(targets_.size());
        if (std::uint64_t{begin} + count >= ~std::uint32_t{0})
            throw limit_error("edge limit reached: more than 2^32 replies stored; " + std::to_string(table_.size()) +
                              " states discovered");
        for (std::uint32_t r = 0; r < count; ++r, ++reply) {
            // Hide the table's cache misses: start loading a few replies ahead.
            if (reply + state_table::prefetch_distance < batch_.target_hashes.size())
                table_.prefetch(batch_.target_hashes[reply + state_table::prefetch_distance]);
            targets_.push_back(insert(std::span(batch_.targets.data() + reply * w, w), batch_.target_hashes[reply]));
        }
        const auto choice = static_cast<std::uint32_t>(replies_.size());
        if (tmpl != no_template) {
            if (template_choices_.size() <= tmpl / 2) template_choices_.resize(tmpl / 2 + 1);
            template_choices_[tmpl / 2] = choice;
        }
        replies_.push_back({begin, static_cast<std::uint32_t>(targets_.size())});
        state_choices_.push_back(choice);
    }
    return state_choices_;
}

std::uint64_t successors::memory_bytes() const {
    return table_.memory_bytes() + sizeof(node_id) * targets_.capacity() + sizeof(range) * replies_.capacity() +
           4 * (template_choices_.capacity() + state_choices_.capacity()) + batch_.memory_bytes();
}

}  // namespace gr1x::detail
