// The interactive game's engine: the person's legal choices are the successors of the current
// node of the machine the person plays against (a counterstrategy node lists every legal
// system reply to its one move, a strategy node one answer per legal environment move), and
// an illegal choice is explained by evaluating the person's safety conjuncts on the step.

#include <gr1x/compile.hpp>
#include <gr1x/error.hpp>
#include <gr1x/on_the_fly.hpp>
#include <gr1x/play.hpp>

#include <algorithm>
#include <set>

namespace gr1x {
namespace {

// The value of every node of `store` on the step (now, next); operands precede their users,
// so one pass in id order evaluates everything.
std::vector<std::int64_t> evaluate_all(const expr_store& store, const valuation& now, const valuation& next) {
    std::vector<std::int64_t> v(store.size());
    for (expr_id id = 0; id < store.size(); ++id) {
        const expr_node& n = store[id];
        switch (n.op) {
            case expr_op::constant: v[id] = n.value; break;
            case expr_op::variable: v[id] = (n.next ? next : now)[n.var]; break;
            case expr_op::negation: v[id] = !v[n.lhs]; break;
            case expr_op::conjunction: v[id] = v[n.lhs] && v[n.rhs]; break;
            case expr_op::disjunction: v[id] = v[n.lhs] || v[n.rhs]; break;
            case expr_op::exclusive_or: v[id] = (v[n.lhs] != 0) != (v[n.rhs] != 0); break;
            case expr_op::sum: v[id] = v[n.lhs] + v[n.rhs]; break;
            case expr_op::equal: v[id] = v[n.lhs] == v[n.rhs]; break;
            case expr_op::less: v[id] = v[n.lhs] < v[n.rhs]; break;
            case expr_op::less_equal: v[id] = v[n.lhs] <= v[n.rhs]; break;
        }
    }
    return v;
}

}  // namespace

play_game::play_game(gr1x::spec s, const play_options& options) : spec_(std::move(s)), init_(options.init) {
    const compile_options limits{.max_states = options.max_states, .max_memory_bytes = options.max_memory_bytes, .threads = options.threads};
    std::optional<on_the_fly_result> local;
    if (options.on_the_fly)
        local = solve_on_the_fly(spec_, {.init = init_, .compile = limits, .want_strategy = true, .want_counterstrategy = true});
    if (local && local->realizable) {
        strategy_ = std::move(local->machine);
    } else if (local) {
        counterstrategy_ = std::move(local->counter);
    } else {
        const game g = compile(spec_, limits);
        const solve_result solved = solve(g, {.init = init_,
                                              .threads = options.threads,
                                              .stop_early = false,
                                              .record_ranks = true,
                                              .record_counter_data = true,
                                              .max_memory_bytes = options.max_memory_bytes});
        if (solved.realizable)
            strategy_ = extract_strategy(spec_, g, solved, init_, options.max_memory_bytes);
        else
            counterstrategy_ = extract_counterstrategy(spec_, g, solved, init_, options.max_memory_bytes);
    }
    if (realizable() && std::none_of(strategy_->nodes.begin(), strategy_->nodes.end(), [](const auto& n) { return n.initial; }))
        throw usage_error("there is nothing to play: no state satisfies the initial conditions");
}

std::vector<conjunct_ref> play_game::violated(section sec, const valuation& now, const valuation& next) const {
    const std::vector<std::int64_t> v = evaluate_all(spec_.exprs, now, next);
    std::vector<conjunct_ref> out;
    for (std::uint32_t k = 0; k < spec_[sec].size(); ++k)
        if (v[spec_[sec][k].formula] == 0) out.push_back({sec, k});
    return out;
}

bool play_game::meets(player p, std::uint32_t goal, const valuation& now, const valuation& next) const {
    const section sec = p == player::env ? section::env_liveness : section::sys_liveness;
    // A player without liveness lines has the single goal `true` (as compile() builds it).
    if (spec_[sec].empty()) return goal == 0;
    return evaluate_all(spec_.exprs, now, next)[spec_[sec].at(goal).formula] != 0;
}

play_session::play_session(std::shared_ptr<const play_game> game) : game_(std::move(game)) { restart(); }

namespace {

// The parts of the machine a session walks, whichever machine it is.
template <class Machine>
std::uint32_t first_initial(const Machine& m) {
    for (std::uint32_t n = 0; n < m.nodes.size(); ++n)
        if (m.nodes[n].initial) return n;
    throw internal_error("the machine has no initial node");  // play_game rules this out
}

}  // namespace

void play_session::restart() {
    nodes_.assign(1, game_->realizable() ? first_initial(*game_->strategy()) : first_initial(*game_->counterstrategy()));
}

const valuation& play_session::values(std::uint32_t n) const {
    return game_->realizable() ? game_->strategy()->nodes[n].values : game_->counterstrategy()->nodes[n].values;
}

const std::vector<std::uint32_t>& play_session::successors(std::uint32_t n) const {
    return game_->realizable() ? game_->strategy()->nodes[n].successors : game_->counterstrategy()->nodes[n].successors;
}

const valuation& play_session::state() const { return values(nodes_.back()); }

std::vector<valuation> play_session::history() const {
    std::vector<valuation> out;
    for (std::uint32_t n : nodes_) out.push_back(values(n));
    return out;
}

std::optional<valuation> play_session::opponent_move() const {
    if (game_->realizable()) return std::nullopt;
    const counterstrategy::node& node = game_->counterstrategy()->nodes[nodes_.back()];
    if (node.deadlock || node.successors.empty()) return std::nullopt;
    valuation move = node.values;
    const valuation& next = game_->counterstrategy()->nodes[node.successors.front()].values;
    for (std::size_t v = 0; v < move.size(); ++v)
        if (game_->spec().variables[v].owner == player::env) move[v] = next[v];
    return move;
}

std::vector<valuation> play_session::legal_choices() const {
    std::vector<valuation> out;
    if (status() != play_status::ongoing) return out;
    for (std::uint32_t t : successors(nodes_.back())) out.push_back(values(t));
    return out;
}

valuation play_session::with_person_values(const valuation& base, const valuation& draft) const {
    if (draft.size() != base.size()) throw usage_error("a choice needs one value per variable");
    valuation out = base;
    for (std::size_t v = 0; v < out.size(); ++v)
        if (game_->spec().variables[v].owner == game_->person()) out[v] = draft[v];
    return out;
}

bool play_session::agrees(const valuation& choice, const valuation& draft, std::optional<std::uint32_t> except) const {
    for (std::uint32_t v = 0; v < choice.size(); ++v)
        if (v != except && game_->spec().variables[v].owner == game_->person() && choice[v] != draft.at(v)) return false;
    return true;
}

std::vector<std::int64_t> play_session::allowed_values(std::uint32_t var, const valuation& draft) const {
    std::set<std::int64_t> values;
    for (const valuation& c : legal_choices())
        if (agrees(c, draft, var)) values.insert(c[var]);
    return {values.begin(), values.end()};
}

std::vector<conjunct_ref> play_session::violations(const valuation& draft) const {
    if (game_->realizable())
        return game_->violated(section::env_trans, state(), with_person_values(state(), draft));
    const std::optional<valuation> move = opponent_move();
    return game_->violated(section::sys_trans, state(), with_person_values(move ? *move : state(), draft));
}

std::optional<std::uint32_t> play_session::successor_for(const valuation& draft) const {
    if (status() != play_status::ongoing) return std::nullopt;
    for (std::uint32_t t : successors(nodes_.back()))
        if (agrees(values(t), draft, std::nullopt)) return t;
    return std::nullopt;
}

bool play_session::choose(const valuation& draft) {
    if (draft.size() != game_->spec().variables.size()) throw usage_error("a choice needs one value per variable");
    const std::optional<std::uint32_t> next = successor_for(draft);
    if (!next) {
        // Every legal step is a successor of the machine; a choice no conjunct forbids that is
        // not one would mean the machine is incomplete.
        if (status() == play_status::ongoing && violations(draft).empty())
            throw internal_error("a legal choice is missing from the machine");
        return false;
    }
    nodes_.push_back(*next);
    return true;
}

bool play_session::undo() {
    if (nodes_.size() == 1) return false;
    nodes_.pop_back();
    return true;
}

play_status play_session::status() const {
    const std::uint32_t n = nodes_.back();
    if (game_->realizable()) {
        if (successors(n).empty()) return play_status::deadlock;
    } else {
        const counterstrategy& cs = *game_->counterstrategy();
        if (cs.nodes[n].deadlock) return play_status::deadlock;
        const auto& next = cs.nodes[n].successors;
        if (next.size() == 1 && cs.nodes[next.front()].deadlock) return play_status::deadlock;
    }
    return std::find(nodes_.begin(), nodes_.end() - 1, n) != nodes_.end() - 1 ? play_status::livelock : play_status::ongoing;
}

std::optional<std::uint32_t> play_session::blocked_goal() const {
    if (game_->realizable()) return std::nullopt;
    const std::uint32_t goal = game_->counterstrategy()->nodes[nodes_.back()].blocked_goal;
    return goal == no_goal ? std::nullopt : std::optional<std::uint32_t>(goal);
}

std::vector<conjunct_ref> play_session::blocking() const {
    if (status() != play_status::deadlock) return {};
    if (game_->realizable()) return blocking_conjuncts(game_->spec(), section::env_trans, state(), state());
    const counterstrategy& cs = *game_->counterstrategy();
    const counterstrategy::node& node = cs.nodes[nodes_.back()];
    if (node.deadlock) return blocking_conjuncts(game_->spec(), section::sys_init, state(), state());
    return blocking_conjuncts(game_->spec(), section::sys_trans, state(), cs.nodes[node.successors.front()].values);
}

std::size_t play_session::cycle_start() const {
    if (status() != play_status::livelock) return step();
    return static_cast<std::size_t>(std::find(nodes_.begin(), nodes_.end(), nodes_.back()) - nodes_.begin());
}

std::vector<std::uint32_t> play_session::unmet_goals() const {
    if (status() != play_status::livelock) return {};
    const player person = game_->person();
    const section sec = person == player::env ? section::env_liveness : section::sys_liveness;
    const auto goals = static_cast<std::uint32_t>(std::max<std::size_t>(game_->spec()[sec].size(), 1));
    const std::vector<valuation> states = history();
    std::vector<std::uint32_t> out;
    for (std::uint32_t j = 0; j < goals; ++j) {
        bool met = false;
        for (std::size_t k = cycle_start(); k < step() && !met; ++k) met = game_->meets(person, j, states[k], states[k + 1]);
        if (!met) out.push_back(j);
    }
    return out;
}

}  // namespace gr1x
