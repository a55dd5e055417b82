// gr1c's .spc format as an output of gr1x convert (reference/peers.md §2). gr1c compares a
// variable only with a number, its domains start at 0 and its goals see one state, so:
// integers are written shifted to start at 0; other comparisons are expanded over the values
// of their variables; a goal over the next state only is written over the current state
// (GF p(s') and GF p(s) agree on every infinite play); a goal over a whole step gets a
// system variable that SYSTRANS sets to the goal's value on each step.

#include <gr1x/error.hpp>

#include "convert/comparison.hpp"
#include "convert/spc_writer.hpp"

#include <array>
#include <cctype>
#include <functional>
#include <initializer_list>
#include <limits>
#include <map>
#include <set>
#include <vector>

namespace gr1x::detail {
namespace {

using mention = std::pair<std::uint32_t, bool>;  // (variable, next)

constexpr std::int64_t max_number = std::numeric_limits<std::int32_t>::max();  // gr1c numbers are C ints

// Names every gr1c scanner version reads: a letter first (older scanners reject '_').
bool is_gr1c_name(std::string_view n) {
    if (n.empty() || !std::isalpha(static_cast<unsigned char>(n.front())) || n == "True" || n == "False") return false;
    for (char c : n)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.') return false;
    return true;
}

// Joins the pieces; `"(" + f()` with a temporary trips a false -Wrestrict in GCC 12.
std::string cat(std::initializer_list<std::string_view> parts) {
    std::string out;
    for (std::string_view p : parts) out += p;
    return out;
}

std::string one_line(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r') c = ' ';
    return text;
}

class spc_writer {
public:
    spc_writer(const spec& s, const spec_write_options& o) : s_(s), header_(o.header) {
        for (const variable& v : s.variables) {
            if (!is_gr1c_name(v.name))
                throw usage_error("variable '" + v.name +
                                  "' cannot be written for gr1c, whose names are letters, digits, "
                                  "'_' and '.', starting with a letter (and not True or False)");
            if (v.high - v.low > max_number)
                throw usage_error("integer '" + v.name + "' has more values than gr1c's int numbers can count");
            used_.insert(v.name);
        }
    }

    std::string write() {
        // Goals first: they may add variables and SYSTRANS sentences.
        std::array<std::string, section_count> bodies;
        for (section sec : {section::env_liveness, section::sys_liveness}) bodies[index(sec)] = goals(sec);
        if (s_.variables.empty() && step_goals_.empty()) extra_.push_back(fresh("unused"));
        for (section sec : {section::env_init, section::sys_init, section::env_trans, section::sys_trans})
            bodies[index(sec)] = sentences(sec);
        for (const auto& [aux, goal] : step_goals_)
            bodies[index(section::sys_trans)] +=
                sentence(section::sys_trans, bodies[index(section::sys_trans)].empty(),
                         "gr1x: " + aux + "' is the step goal '" + one_line(goal->text) + "'",
                         cat({"(", aux, "' <-> ", text(goal->formula, false), ")"}));

        std::string out;
        for (const std::string& line : header_) out += "# " + line + "\n";
        for (const variable& v : s_.variables)
            if (v.type == expr_type::integer && v.low != 0)
                out += "# " + v.name + " is written minus " + std::to_string(v.low) + ": gr1c's domains start at 0\n";
        if (sys_init_reads_inputs())
            out += "# SYSINIT mentions environment variables: gr1c reads this file only with -n ALL_INIT\n";
        for (player p : {player::env, player::sys}) {
            out += p == player::env ? "ENV:" : "SYS:";
            for (const variable& v : s_.variables)
                if (v.owner == p)
                    out += " " + v.name +
                           (v.type == expr_type::integer ? " [0," + std::to_string(v.high - v.low) + "]" : "");
            if (p == player::sys)
                for (const std::string& name : extra_) out += " " + name;
            out += ";\n";
        }
        for (section sec : {section::env_init, section::env_trans, section::env_liveness, section::sys_init,
                            section::sys_trans, section::sys_liveness}) {
            out += '\n';
            out += keyword(sec);
            out += bodies[index(sec)].empty() ? ";\n" : "\n" + bodies[index(sec)] + ";\n";
        }
        return out;
    }

private:
    static std::size_t index(section sec) { return static_cast<std::size_t>(sec); }

    static std::string_view keyword(section sec) {
        static constexpr std::array<std::string_view, section_count> names = {
            "ENVINIT:", "SYSINIT:", "ENVTRANS:", "SYSTRANS:", "ENVGOAL:", "SYSGOAL:"};
        return names[index(sec)];
    }

    std::string fresh(const std::string& base) {
        std::string name = base;
        for (int k = 1; used_.count(name); ++k) name = base + "_" + std::to_string(k);
        used_.insert(name);
        return name;
    }

    // One sentence with its provenance comment; INIT formulas are joined by '&', TRANS
    // sentences are `[] f` and goals `[]<> f`, as gr1c separates them.
    static std::string sentence(section sec, bool first, const std::string& comment, const std::string& formula) {
        const bool init = sec == section::env_init || sec == section::sys_init;
        const bool goal = sec == section::env_liveness || sec == section::sys_liveness;
        return "  # " + comment + "\n  " + (first ? "" : "& ") + (init ? "" : goal ? "[]<>" : "[]") + formula + "\n";
    }

    static std::string provenance(const conjunct& c) {
        return (c.where.line ? "line " + std::to_string(c.where.line) + ": " : std::string()) + one_line(c.text);
    }

    std::string sentences(section sec) {
        std::string out;
        for (const conjunct& c : s_[sec]) out += sentence(sec, out.empty(), provenance(c), text(c.formula, false));
        return out;
    }

    std::string goals(section sec) {
        std::string out;
        for (const conjunct& c : s_[sec]) {
            bool current = false, next = false;
            for (const auto& [v, n] : mentions(c.formula)) (n ? next : current) = true;
            std::string formula;
            if (current && next) {
                const std::string aux = fresh(sec == section::env_liveness ? "env_step_goal" : "sys_step_goal");
                extra_.push_back(aux);
                step_goals_.emplace_back(aux, &c);
                formula = aux;
            } else {
                formula = text(c.formula, next);
            }
            out += sentence(sec, out.empty(), provenance(c), formula);
        }
        return out;
    }

    bool sys_init_reads_inputs() const {
        for (const conjunct& c : s_[section::sys_init])
            for (const auto& [v, n] : mentions(c.formula))
                if (s_.variables[v].owner == player::env) return true;
        return false;
    }

    std::set<mention> mentions(expr_id id) const {
        std::set<mention> out;
        std::set<expr_id> seen;
        std::function<void(expr_id)> visit = [&](expr_id e) {
            if (!seen.insert(e).second) return;
            const expr_node& n = s_.exprs[e];
            if (n.op == expr_op::variable) out.insert({n.var, n.next});
            if (n.op == expr_op::constant || n.op == expr_op::variable) return;
            visit(n.lhs);
            if (n.op != expr_op::negation) visit(n.rhs);
        };
        visit(id);
        return out;
    }

    std::string name(std::uint32_t var, bool next, bool drop_primes) const {
        return s_.variables[var].name + (next && !drop_primes ? "'" : "");
    }

    // Fully parenthesised, so that gr1c's flat '&'/'|' precedence cannot regroup anything.
    std::string text(expr_id id, bool drop_primes) {
        auto [it, inserted] = memo_.try_emplace({id, drop_primes});
        if (!inserted) return it->second;
        const expr_node& n = s_.exprs[id];
        std::string out;
        switch (n.op) {
            case expr_op::constant: out = n.value ? "True" : "False"; break;
            case expr_op::variable: out = name(n.var, n.next, drop_primes); break;
            case expr_op::negation: {
                // The store keeps a <-> b as !(a ^ b).
                const expr_node& inner = s_.exprs[n.lhs];
                out = inner.op == expr_op::exclusive_or ? binary(inner, " <-> ", drop_primes)
                                                        : cat({"!", text(n.lhs, drop_primes)});
                break;
            }
            case expr_op::conjunction: out = binary(n, " & ", drop_primes); break;
            case expr_op::disjunction: out = binary(n, " | ", drop_primes); break;
            case expr_op::exclusive_or: out = cat({"!", binary(n, " <-> ", drop_primes)}); break;
            case expr_op::equal:
            case expr_op::less:
            case expr_op::less_equal: out = comparison(id, drop_primes); break;
            case expr_op::sum: throw internal_error("an integer term outside a comparison");
        }
        return it->second = std::move(out);  // map iterators survive the insertions above
    }

    std::string binary(const expr_node& n, const char* op, bool drop_primes) {
        return cat({"(", text(n.lhs, drop_primes), op, text(n.rhs, drop_primes), ")"});
    }

    // `x op k` is written as gr1c's own comparison; anything else (two variables, sums, a
    // constant below the shifted domain) as the values that satisfy it.
    std::string comparison(expr_id id, bool drop_primes) {
        const expr_node& n = s_.exprs[id];
        const expr_node& a = s_.exprs[n.lhs];
        const expr_node& b = s_.exprs[n.rhs];
        const bool var_left = a.op == expr_op::variable && b.op == expr_op::constant;
        if (var_left || (a.op == expr_op::constant && b.op == expr_op::variable)) {
            const expr_node& v = var_left ? a : b;
            const std::int64_t k = (var_left ? b : a).value - s_.variables[v.var].low;
            const char* op = n.op == expr_op::equal  ? " = "
                             : n.op == expr_op::less ? (var_left ? " < " : " > ")
                                                     : (var_left ? " <= " : " >= ");
            if (k >= 0 && k <= max_number)
                return cat({"(", name(v.var, v.next, drop_primes), op, std::to_string(k), ")"});
        }
        return expand(id, drop_primes);
    }

    std::string expand(expr_id id, bool drop_primes) {
        const comparison_cases cases = expand_comparison(s_, id, "for gr1c");
        if (cases.satisfying == 0) return "False";
        if (cases.satisfying == cases.combinations) return "True";
        std::string out;
        for (const comparison_case& c : cases.holds) {
            std::vector<std::string> terms;
            const auto term = [&](const integer_mention& m, const char* op, std::int64_t x) {
                terms.push_back(cat({name(m.first, m.second, drop_primes), op, std::to_string(x - s_.variables[m.first].low)}));
            };
            for (const auto& [key, x] : c.values)
                if (key != *cases.inner) term(key, " = ", x);
            const variable& inner = s_.variables[cases.inner->first];
            if (c.low == c.high) {
                term(*cases.inner, " = ", c.low);
            } else {
                if (c.low > inner.low) term(*cases.inner, " >= ", c.low);
                if (c.high < inner.high) term(*cases.inner, " <= ", c.high);
            }
            std::string joined;
            for (const std::string& t : terms) joined += (joined.empty() ? "" : " & ") + t;
            out += cat({out.empty() ? "" : " | ", terms.size() > 1 ? cat({"(", joined, ")"}) : joined});
        }
        return cat({"(", out, ")"});
    }

    const spec& s_;
    std::vector<std::string> header_;
    std::set<std::string> used_;
    std::vector<std::string> extra_;  // system variables added for gr1c
    std::vector<std::pair<std::string, const conjunct*>> step_goals_;
    std::map<std::pair<expr_id, bool>, std::string> memo_;
};

}  // namespace

std::string write_spc(const spec& s, const spec_write_options& options) { return spc_writer(s, options).write(); }

}  // namespace gr1x::detail
