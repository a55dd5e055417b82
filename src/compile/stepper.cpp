#include "compile/compiled_spec.hpp"

#include <gr1x/stepper.hpp>

namespace gr1x {

using detail::interval;

struct stepper::impl {
    explicit impl(const spec& s)
        : c(s, false),
          slots(c.domains),
          env_init(c.env_init->make_workspace()),
          sys_init(c.sys_init->make_workspace()),
          env_trans(c.env_trans->make_workspace()),
          sys_trans(c.sys_trans->make_workspace()) {}

    detail::compiled_spec c;
    std::vector<interval> slots;  // every slot at its domain between calls
    std::unique_ptr<detail::section_solver::workspace> env_init, sys_init, env_trans, sys_trans;
    detail::evaluator eval;
};

stepper::stepper(const spec& s) : impl_(std::make_unique<impl>(s)) {}
stepper::~stepper() = default;

const state_layout& stepper::layout() const { return impl_->c.layout; }

std::vector<stepper::initial_group> stepper::initial_groups() {
    impl& m = *impl_;
    const std::uint32_t w = words();
    std::vector<std::uint64_t> inputs, outputs;
    m.c.env_init->prepare(*m.env_init, m.slots);
    m.c.env_init->solve(*m.env_init, m.slots, inputs);
    std::vector<initial_group> groups;
    for (std::size_t i = 0; i < inputs.size(); i += w) {
        const std::span<const std::uint64_t> x(inputs.data() + i, w);
        m.c.load(m.slots, x, 0, m.c.inputs);
        outputs.clear();
        m.c.sys_init->prepare(*m.sys_init, m.slots);
        m.c.sys_init->solve(*m.sys_init, m.slots, outputs);
        initial_group& group = groups.emplace_back();
        group.inputs.assign(x.begin(), x.end());
        for (std::size_t o = 0; o < outputs.size(); o += w)
            for (std::uint32_t k = 0; k < w; ++k) group.states.push_back(x[k] | outputs[o + k]);
        m.c.forget(m.slots, 0, m.c.inputs);
    }
    return groups;
}

std::vector<stepper::move> stepper::moves(std::span<const std::uint64_t> state) {
    impl& m = *impl_;
    const std::uint32_t w = words();
    m.c.load(m.slots, state, 0, m.c.inputs);
    m.c.load(m.slots, state, 0, m.c.outputs);
    std::vector<std::uint64_t> inputs, outputs;
    m.c.env_trans->prepare(*m.env_trans, m.slots);
    m.c.env_trans->solve(*m.env_trans, m.slots, inputs);
    m.c.sys_trans->prepare(*m.sys_trans, m.slots);
    std::vector<move> out;
    for (std::size_t i = 0; i < inputs.size(); i += w) {
        const std::span<const std::uint64_t> x(inputs.data() + i, w);
        m.c.load(m.slots, x, m.c.n, m.c.inputs);
        outputs.clear();
        m.c.sys_trans->solve(*m.sys_trans, m.slots, outputs);
        move& mv = out.emplace_back();
        mv.inputs.assign(x.begin(), x.end());
        for (std::size_t o = 0; o < outputs.size(); o += w)
            for (std::uint32_t k = 0; k < w; ++k) mv.replies.push_back(x[k] | outputs[o + k]);
        m.c.forget(m.slots, m.c.n, m.c.inputs);
    }
    m.c.forget(m.slots, 0, m.c.inputs);
    m.c.forget(m.slots, 0, m.c.outputs);
    return out;
}

std::size_t stepper::goal_count(player p) const { return impl_->c.goals_of(p).size(); }

bool stepper::satisfies(player p, std::size_t goal, std::span<const std::uint64_t> from, std::span<const std::uint64_t> to) {
    impl& m = *impl_;
    std::vector<interval> slots = m.c.domains;
    m.c.load(slots, from, 0, m.c.inputs);
    m.c.load(slots, from, 0, m.c.outputs);
    m.c.load(slots, to, m.c.n, m.c.inputs);
    m.c.load(slots, to, m.c.n, m.c.outputs);
    return m.eval.evaluate(m.c.goals_of(p)[goal].code, slots) == detail::bool_true;
}

}  // namespace gr1x
