// The independent checker. It reads only the spec IR: formulas are evaluated by walking the
// expression DAG, legal moves are enumerated by assigning variables one at a time and testing
// each conjunct, in three-valued logic, as they are assigned, and cycles are found with
// Boost's strongly connected components.

#include <gr1x/verify.hpp>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <tuple>

namespace gr1x {
namespace {

using values = std::vector<std::int64_t>;

// The value of a variable not assigned yet, while moves are enumerated.
constexpr std::int64_t unknown = std::numeric_limits<std::int64_t>::min();

// Evaluation of formulas on a step (now, next): two-valued, or three-valued (Kleene) where some
// variables are unknown. Each formula's subformulas are listed once in post-order, so that deep
// slugsin formulas cannot exhaust the stack and each evaluation is one pass over the list,
// shared subformulas computed once.
class evaluator {
public:
    explicit evaluator(const expr_store& e) : e_(e), memo_(e.size()), order_(e.size()), listed_(e.size(), false) {}

    bool holds(expr_id root, const values& now, const values& next) {
        for (const expr_id id : post_order(root)) memo_[id] = compute(e_[id], now, next);
        return memo_[root] != 0;
    }

    // Whether some values of the unknown variables make root hold: false only where it is false
    // whatever they are.
    bool may_hold(expr_id root, const values& now, const values& next) {
        for (const expr_id id : post_order(root)) memo_[id] = compute_partial(e_[id], now, next);
        return memo_[root] != 0;
    }

private:
    std::int64_t compute_partial(const expr_node& n, const values& now, const values& next) const {
        if (n.op == expr_op::constant || n.op == expr_op::variable) return compute(n, now, next);
        const std::int64_t a = memo_[n.lhs], b = n.op == expr_op::negation ? 0 : memo_[n.rhs];
        auto known_true = [](std::int64_t v) { return v != 0 && v != unknown; };
        switch (n.op) {
            case expr_op::conjunction:
                if (a == 0 || b == 0) return 0;
                break;
            case expr_op::disjunction:
                if (known_true(a) || known_true(b)) return 1;
                break;
            default: break;
        }
        return a == unknown || b == unknown ? unknown : compute(n, now, next);
    }

    std::int64_t compute(const expr_node& n, const values& now, const values& next) const {
        const std::int64_t a = n.op == expr_op::constant || n.op == expr_op::variable ? 0 : memo_[n.lhs];
        const std::int64_t b = n.op == expr_op::constant || n.op == expr_op::variable || n.op == expr_op::negation ? 0 : memo_[n.rhs];
        switch (n.op) {
            case expr_op::constant: return n.value;
            case expr_op::variable: return (n.next ? next : now)[n.var];
            case expr_op::negation: return a == 0;
            case expr_op::conjunction: return a != 0 && b != 0;
            case expr_op::disjunction: return a != 0 || b != 0;
            case expr_op::exclusive_or: return (a != 0) != (b != 0);
            case expr_op::sum: return a + b;
            case expr_op::equal: return a == b;
            case expr_op::less: return a < b;
            case expr_op::less_equal: return a <= b;
        }
        return 0;
    }

    // The subformulas of root, each after those it reads; made on first use.
    const std::vector<expr_id>& post_order(expr_id root) {
        std::vector<expr_id>& order = order_[root];
        if (!order.empty()) return order;
        std::vector<bool>& listed = listed_;  // all false between calls
        std::vector<std::pair<expr_id, bool>> stack = {{root, false}};
        while (!stack.empty()) {
            auto [id, ready] = stack.back();
            stack.pop_back();
            if (listed[id]) continue;
            const expr_node& n = e_[id];
            const bool leaf = n.op == expr_op::constant || n.op == expr_op::variable;
            if (!leaf && !ready) {
                stack.push_back({id, true});
                stack.push_back({n.lhs, false});
                if (n.op != expr_op::negation) stack.push_back({n.rhs, false});
                continue;
            }
            listed[id] = true;
            order.push_back(id);
        }
        for (const expr_id id : order) listed[id] = false;
        return order;
    }

    const expr_store& e_;
    std::vector<std::int64_t> memo_;
    std::vector<std::vector<expr_id>> order_;  // per formula evaluated: post_order()
    std::vector<bool> listed_;
};

// The variables a formula reads: current values in `now`, next values in `next`.
struct reads {
    std::set<std::uint32_t> now, next;
};

reads reads_of(const expr_store& e, expr_id root) {
    reads r;
    std::vector<expr_id> stack = {root};
    std::set<expr_id> seen;
    while (!stack.empty()) {
        const expr_id id = stack.back();
        stack.pop_back();
        if (!seen.insert(id).second) continue;
        const expr_node& n = e[id];
        if (n.op == expr_op::variable) (n.next ? r.next : r.now).insert(n.var);
        if (n.op != expr_op::constant && n.op != expr_op::variable) {
            stack.push_back(n.lhs);
            if (n.op != expr_op::negation) stack.push_back(n.rhs);
        }
    }
    return r;
}

class checker {
public:
    explicit checker(const spec& s) : s_(s), eval_(s.exprs) {
        for (std::uint32_t v = 0; v < s.variables.size(); ++v)
            (s.variables[v].owner == player::env ? inputs_ : outputs_).push_back(v);
        for (section sec : all_sections)
            for (const conjunct& c : s[sec]) reads_[c.formula] = reads_of(s.exprs, c.formula);
    }

    const std::vector<std::uint32_t>& inputs() const { return inputs_; }
    const std::vector<std::uint32_t>& outputs() const { return outputs_; }

    bool all_hold(section sec, const values& now, const values& next) {
        for (const conjunct& c : s_[sec])
            if (!eval_.holds(c.formula, now, next)) return false;
        return true;
    }

    // Liveness goal g of a section; an empty section is the single goal true.
    std::size_t goals(section sec) const { return std::max<std::size_t>(1, s_[sec].size()); }
    bool meets(section sec, std::size_t g, const values& now, const values& next) {
        return s_[sec].empty() || eval_.holds(s_[sec][g].formula, now, next);
    }

    // Calls f(next) for every valuation of `vars`, as next values (or current ones when
    // `current`), that makes every conjunct of `sec` hold; the other variables keep their
    // values in `now` and `next`. Those valuations depend only on the other variables the
    // section reads, so they are enumerated once per valuation of those: in a strategy most
    // nodes agree on them (cinderella_stepmother: ENV_TRANS reads no current value at all).
    void enumerate(section sec, const std::vector<std::uint32_t>& vars, bool current, const values& now, const values& next,
                   const std::function<void(const values&)>& f) {
        auto [it, fresh] = memos_.try_emplace({sec, current, vars});
        memo& m = it->second;
        if (fresh) m.depends_on = reads_besides(sec, vars, current);
        values key;
        for (std::uint32_t v : m.depends_on.now) key.push_back(now[v]);
        for (std::uint32_t v : m.depends_on.next) key.push_back(next[v]);
        auto [found, unseen] = m.found.try_emplace(std::move(key));
        valuations& found_here = found->second;
        if (unseen)
            enumerate_afresh(sec, vars, current, now, next, [&](const values& a) {
                ++found_here.count;
                for (std::uint32_t v : vars) found_here.values_of_vars.push_back(a[v]);
            });
        values a = current ? now : next;
        for (std::size_t i = 0; i < found_here.count; ++i) {
            for (std::size_t k = 0; k < vars.size(); ++k) a[vars[k]] = found_here.values_of_vars[i * vars.size() + k];
            f(a);
        }
    }

    // The projection of `a` onto `vars`.
    static values project(const values& a, const std::vector<std::uint32_t>& vars) {
        values part;
        for (std::uint32_t v : vars) part.push_back(a[v]);
        return part;
    }

    bool same(const values& a, const values& b, const std::vector<std::uint32_t>& vars) const {
        return std::all_of(vars.begin(), vars.end(), [&](std::uint32_t v) { return a[v] == b[v]; });
    }

    std::string show(const values& a, const std::vector<std::uint32_t>& vars) const {
        std::string out;
        for (std::uint32_t v : vars)
            out += (out.empty() ? "" : ", ") + s_.variables[v].name + "=" + std::to_string(a[v]);
        return "{" + out + "}";
    }

    std::optional<std::string> in_domains(const values& a) const {
        if (a.size() != s_.variables.size()) return "it gives " + std::to_string(a.size()) + " values for " +
                                                    std::to_string(s_.variables.size()) + " variables";
        for (std::size_t v = 0; v < a.size(); ++v)
            if (a[v] < s_.variables[v].low || a[v] > s_.variables[v].high)
                return "the value " + std::to_string(a[v]) + " of '" + s_.variables[v].name + "' is out of its range";
        return std::nullopt;
    }

private:
    // The variables other than `vars` (on the side `current` says) that the section reads.
    reads reads_besides(section sec, const std::vector<std::uint32_t>& vars, bool current) const {
        reads r;
        for (const conjunct& c : s_[sec]) {
            r.now.insert(reads_.at(c.formula).now.begin(), reads_.at(c.formula).now.end());
            r.next.insert(reads_.at(c.formula).next.begin(), reads_.at(c.formula).next.end());
        }
        for (std::uint32_t v : vars) (current ? r.now : r.next).erase(v);
        return r;
    }

    // What enumerate() does, without the memo. Each conjunct that reads a variable of `vars` is
    // tested after each of them is assigned, the others unknown, and the branch is cut where it
    // is false whatever they are. They are assigned last declared first: slugsin declares an
    // integer's bits from the least significant, and comparisons of such integers are settled by
    // the most significant bits (moving_obstacle 16x16_3glitches: 40 s in declaration order, 21 s
    // so, for a strategy of 157 582 nodes).
    void enumerate_afresh(section sec, const std::vector<std::uint32_t>& declared, bool current, const values& now,
                          const values& next, const std::function<void(const values&)>& f) {
        const std::vector<std::uint32_t> vars(declared.rbegin(), declared.rend());
        std::vector<std::vector<expr_id>> tests(vars.size() + 1);  // after k of vars are assigned
        for (const conjunct& c : s_[sec]) {
            const std::set<std::uint32_t>& r = current ? reads_.at(c.formula).now : reads_.at(c.formula).next;
            bool reads_vars = false;
            for (std::size_t k = 0; k < vars.size(); ++k)
                if (r.count(vars[k])) tests[k + 1].push_back(c.formula), reads_vars = true;
            if (!reads_vars) tests[0].push_back(c.formula);
        }
        values a = current ? now : next;
        for (std::uint32_t v : vars) a[v] = unknown;
        auto test = [&](std::size_t k) {
            for (expr_id f2 : tests[k])
                if (!eval_.may_hold(f2, current ? a : now, current ? next : a)) return false;
            return true;
        };
        auto assign = [&](auto& self, std::size_t k) -> void {
            if (k == vars.size()) {
                f(a);
                return;
            }
            const variable& v = s_.variables[vars[k]];
            for (std::int64_t x = v.low; x <= v.high; ++x) {
                a[vars[k]] = x;
                if (test(k + 1)) self(self, k + 1);
            }
            a[vars[k]] = unknown;
        };
        if (test(0)) assign(assign, 0);
    }

    struct valuations {
        std::size_t count = 0;
        values values_of_vars;  // one valuation after another
    };
    struct memo {
        reads depends_on;                             // what the valuations depend on
        std::map<values, valuations> found;  // by the values of those
    };

    const spec& s_;
    evaluator eval_;
    std::vector<std::uint32_t> inputs_, outputs_;
    std::map<expr_id, reads> reads_;
    std::map<std::tuple<section, bool, std::vector<std::uint32_t>>, memo> memos_;
};

verdict wrong(std::string reason, std::optional<std::uint32_t> node = std::nullopt) {
    if (node) reason = "node " + std::to_string(*node) + ": " + reason;
    return {false, std::move(reason), node};
}

// The strongly connected components of the machine's graph restricted to the edges `keep`
// accepts; calls found(members, inner edges) for each component with an edge inside it.
template <class Machine, class Keep, class Found>
std::optional<verdict> for_each_cycle(const Machine& m, Keep&& keep, Found&& found) {
    using graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
    graph gr(m.nodes.size());
    for (std::uint32_t n = 0; n < m.nodes.size(); ++n)
        for (std::uint32_t t : m.nodes[n].successors)
            if (keep(n, t)) boost::add_edge(n, t, gr);
    std::vector<int> component(m.nodes.size());
    const int count =
        boost::strong_components(gr, boost::make_iterator_property_map(component.begin(), get(boost::vertex_index, gr)));
    std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> inner(static_cast<std::size_t>(count));
    for (std::uint32_t n = 0; n < m.nodes.size(); ++n)
        for (std::uint32_t t : m.nodes[n].successors)
            if (keep(n, t) && component[n] == component[t]) inner[static_cast<std::size_t>(component[n])].push_back({n, t});
    for (const auto& edges : inner)
        if (!edges.empty())
            if (std::optional<verdict> v = found(edges)) return v;
    return std::nullopt;
}

template <class Machine>
std::optional<verdict> check_shape(checker& c, const Machine& m) {
    for (std::uint32_t n = 0; n < m.nodes.size(); ++n) {
        if (auto problem = c.in_domains(m.nodes[n].values)) return wrong(*problem, n);
        for (std::uint32_t t : m.nodes[n].successors)
            if (t >= m.nodes.size()) return wrong("successor " + std::to_string(t) + " does not exist", n);
    }
    return std::nullopt;
}

}  // namespace

verdict verify(const spec& s, const strategy& m, init_mode mode) {
    checker c(s);
    if (auto v = check_shape(c, m)) return *v;
    const values none(s.variables.size(), 0);
    // Initial nodes: legal, and covering the initial condition.
    for (std::uint32_t n = 0; n < m.nodes.size(); ++n)
        if (m.nodes[n].initial && !(c.all_hold(section::env_init, m.nodes[n].values, none) &&
                                    c.all_hold(section::sys_init, m.nodes[n].values, none)))
            return wrong("an initial node violates ENV_INIT or SYS_INIT", n);
    std::set<values> initial;
    for (const strategy::node& node : m.nodes)
        if (node.initial) initial.insert(node.values);
    std::optional<verdict> uncovered;
    c.enumerate(section::env_init, c.inputs(), true, none, none, [&](const values& x) {
        if (uncovered) return;
        bool found = false;
        c.enumerate(section::sys_init, c.outputs(), true, x, none, [&](const values& xy) {
            const bool has = initial.count(xy) > 0;
            found |= has;
            if (mode == init_mode::all && !has && !uncovered)
                uncovered = wrong("no initial node for the initial state " + c.show(xy, c.inputs()) + " " + c.show(xy, c.outputs()));
        });
        if (mode == init_mode::ae && !found && !uncovered)
            uncovered = wrong("no initial node for the allowed initial input " + c.show(x, c.inputs()));
    });
    if (uncovered) return *uncovered;
    // Every step legal; every legal environment move answered.
    for (std::uint32_t n = 0; n < m.nodes.size(); ++n) {
        const values& v = m.nodes[n].values;
        for (std::uint32_t t : m.nodes[n].successors) {
            const values& next = m.nodes[t].values;
            if (!c.all_hold(section::env_trans, v, next)) return wrong("the step to node " + std::to_string(t) + " violates ENV_TRANS", n);
            if (!c.all_hold(section::sys_trans, v, next)) return wrong("the step to node " + std::to_string(t) + " violates SYS_TRANS", n);
        }
        std::set<values> answered;
        for (std::uint32_t t : m.nodes[n].successors) answered.insert(checker::project(m.nodes[t].values, c.inputs()));
        std::optional<verdict> missing;
        c.enumerate(section::env_trans, c.inputs(), false, v, v, [&](const values& x) {
            if (!missing && !answered.count(checker::project(x, c.inputs())))
                missing = wrong("no successor answers the legal input " + c.show(x, c.inputs()), n);
        });
        if (missing) return *missing;
    }
    // No cycle that meets every assumption while missing a guarantee.
    for (std::size_t j = 0; j < c.goals(section::sys_liveness); ++j) {
        auto misses_j = [&](std::uint32_t n, std::uint32_t t) {
            return !c.meets(section::sys_liveness, j, m.nodes[n].values, m.nodes[t].values);
        };
        auto fair = [&](const auto& edges) -> std::optional<verdict> {
            for (std::size_t i = 0; i < c.goals(section::env_liveness); ++i)
                if (std::none_of(edges.begin(), edges.end(), [&](const auto& e) {
                        return c.meets(section::env_liveness, i, m.nodes[e.first].values, m.nodes[e.second].values);
                    }))
                    return std::nullopt;
            return wrong("it lies on a cycle that meets every assumption but never guarantee " + std::to_string(j),
                         edges.front().first);
        };
        if (auto v = for_each_cycle(m, misses_j, fair)) return *v;
    }
    return {};
}

verdict verify(const spec& s, const counterstrategy& m, init_mode mode) {
    checker c(s);
    if (auto v = check_shape(c, m)) return *v;
    const values none(s.variables.size(), 0);
    auto no_reply = [&](const values& now, const values& x) {
        bool any = false;
        c.enumerate(section::sys_trans, c.outputs(), false, now, x, [&](const values&) { any = true; });
        return !any;
    };
    // Initial nodes: a losing initial condition.
    std::vector<std::uint32_t> initial;
    for (std::uint32_t n = 0; n < m.nodes.size(); ++n)
        if (m.nodes[n].initial) initial.push_back(n);
    if (initial.empty()) return wrong("there is no initial node");
    for (std::uint32_t n : initial) {
        const values& v = m.nodes[n].values;
        if (!c.all_hold(section::env_init, v, none)) return wrong("an initial node violates ENV_INIT", n);
        if (m.nodes[n].deadlock) {
            bool some_output = false;
            c.enumerate(section::sys_init, c.outputs(), true, v, none, [&](const values&) { some_output = true; });
            if (some_output || mode != init_mode::ae)
                return wrong("an initial deadlock node, but SYS_INIT allows an output for its inputs", n);
        } else if (!c.all_hold(section::sys_init, v, none)) {
            return wrong("an initial node violates SYS_INIT", n);
        }
        if (mode == init_mode::ae && !c.same(v, m.nodes[initial.front()].values, c.inputs()))
            return wrong("under ae the initial nodes must share one input valuation", n);
    }
    if (mode == init_mode::ae && !m.nodes[initial.front()].deadlock) {
        std::optional<verdict> missing;
        c.enumerate(section::sys_init, c.outputs(), true, m.nodes[initial.front()].values, none, [&](const values& xy) {
            if (!missing && std::none_of(initial.begin(), initial.end(), [&](std::uint32_t n) { return m.nodes[n].values == xy; }))
                missing = wrong("the allowed initial output " + c.show(xy, c.outputs()) + " has no initial node");
        });
        if (missing) return *missing;
    }
    // One legal move per node, answered by exactly the legal replies, or leading to a deadlock.
    for (std::uint32_t n = 0; n < m.nodes.size(); ++n) {
        const counterstrategy::node& node = m.nodes[n];
        if (node.deadlock) {
            if (!node.successors.empty()) return wrong("a deadlock node has successors", n);
            continue;
        }
        if (node.successors.empty()) return wrong("the environment makes no move", n);
        const values& x = m.nodes[node.successors.front()].values;
        if (!c.all_hold(section::env_trans, node.values, x)) return wrong("its move violates ENV_TRANS", n);
        if (m.nodes[node.successors.front()].deadlock) {
            if (node.successors.size() != 1) return wrong("a deadlock successor must be the only one", n);
            if (!no_reply(node.values, x)) return wrong("its deadlock successor has a legal system reply", n);
            continue;
        }
        for (std::uint32_t t : node.successors) {
            if (m.nodes[t].deadlock) return wrong("a deadlock successor must be the only one", n);
            if (!c.same(m.nodes[t].values, x, c.inputs())) return wrong("its successors make different moves", n);
            if (!c.all_hold(section::sys_trans, node.values, m.nodes[t].values))
                return wrong("the reply of node " + std::to_string(t) + " violates SYS_TRANS", n);
        }
        std::set<values> replies;
        for (std::uint32_t t : node.successors) replies.insert(m.nodes[t].values);
        std::optional<verdict> missing;
        c.enumerate(section::sys_trans, c.outputs(), false, node.values, x, [&](const values& xy) {
            if (!missing && !replies.count(xy)) missing = wrong("the legal reply " + c.show(xy, c.outputs()) + " is missing", n);
        });
        if (missing) return *missing;
    }
    // Every infinite path meets every assumption and misses some guarantee.
    for (std::size_t i = 0; i < c.goals(section::env_liveness); ++i) {
        auto misses_i = [&](std::uint32_t n, std::uint32_t t) {
            return !c.meets(section::env_liveness, i, m.nodes[n].values, m.nodes[t].values);
        };
        auto any_cycle = [&](const auto& edges) -> std::optional<verdict> {
            return wrong("it lies on a cycle that never meets assumption " + std::to_string(i), edges.front().first);
        };
        if (auto v = for_each_cycle(m, misses_i, any_cycle)) return *v;
    }
    auto every_edge = [](std::uint32_t, std::uint32_t) { return true; };
    auto all_guarantees = [&](const auto& edges) -> std::optional<verdict> {
        for (std::size_t j = 0; j < c.goals(section::sys_liveness); ++j)
            if (std::none_of(edges.begin(), edges.end(), [&](const auto& e) {
                    return c.meets(section::sys_liveness, j, m.nodes[e.first].values, m.nodes[e.second].values);
                }))
                return std::nullopt;
        return wrong("it lies on a cycle that meets every guarantee", edges.front().first);
    };
    if (auto v = for_each_cycle(m, every_edge, all_guarantees)) return *v;
    return {};
}

}  // namespace gr1x
