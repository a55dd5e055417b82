// Seeded random specifications for the differential tests. See random_spec.hpp.

#include "support/random_spec.hpp"

#include <algorithm>
#include <cstdlib>
#include <random>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace gr1x::test {

std::int64_t random_term::evaluate(std::span<const std::int64_t> cur, std::span<const std::int64_t> next_values) const {
    switch (k) {
        case kind::constant: return value;
        case kind::variable: return next ? next_values[var] : cur[var];
        case kind::sum: return lhs->evaluate(cur, next_values) + rhs->evaluate(cur, next_values);
    }
    throw std::logic_error("random_term: unknown kind");
}

bool random_term::constant_only() const {
    switch (k) {
        case kind::constant: return true;
        case kind::variable: return false;
        case kind::sum: return lhs->constant_only() && rhs->constant_only();
    }
    return false;
}

bool random_formula::evaluate(std::span<const std::int64_t> cur, std::span<const std::int64_t> next_values) const {
    auto sub = [&](std::size_t i) { return operands[i]->evaluate(cur, next_values); };
    switch (k) {
        case kind::constant: return value;
        case kind::variable: return (next ? next_values[var] : cur[var]) != 0;
        case kind::negation: return !sub(0);
        case kind::conjunction: return sub(0) && sub(1);
        case kind::disjunction: return sub(0) || sub(1);
        case kind::exclusive_or: return sub(0) != sub(1);
        case kind::implication: return !sub(0) || sub(1);
        case kind::equivalence: return sub(0) == sub(1);
        case kind::next_of: return sub(0);
        case kind::buffer: return operands.back()->evaluate(cur, next_values);
        case kind::recall: return sub(0);
        case kind::comparison: {
            const std::int64_t a = left->evaluate(cur, next_values);
            const std::int64_t b = right->evaluate(cur, next_values);
            switch (rel) {
                case relation::eq: return a == b;
                case relation::ne: return a != b;
                case relation::lt: return a < b;
                case relation::le: return a <= b;
                case relation::gt: return a > b;
                case relation::ge: return a >= b;
            }
        }
    }
    throw std::logic_error("random_formula: unknown kind");
}

namespace {

using formula_ptr = std::shared_ptr<const random_formula>;
using term_ptr = std::shared_ptr<const random_term>;
using fkind = random_formula::kind;

// Which variables a section may mention (slugs.md §1.4).
struct scope {
    bool cur_inputs = false, cur_outputs = false, next_inputs = false, next_outputs = false;
};

scope section_scope(section s) {
    switch (s) {
        case section::env_init: return {true, false, false, false};
        case section::sys_init: return {true, true, false, false};
        case section::env_trans: return {true, true, true, false};
        default: return {true, true, true, true};
    }
}

struct context {
    scope sc;
    bool prefix = false;   // slugsin dialect: Booleans only, buffers, no comparison / next operator
    bool in_next = false;  // inside X(...): every variable is a next value, printed unprimed
    std::vector<formula_ptr> pool;  // buffer elements `? k` may recall
};

struct var_ref {
    std::uint32_t var;
    bool next;
};

class generator {
public:
    generator(std::uint64_t seed, input_format format) : rng_(seed), format_(format) {}

    random_spec run(std::uint64_t seed) {
        random_spec out;
        out.seed = seed;
        out.format = format_;
        structured_ = format_ == input_format::structuredslugs;
        declare_variables();
        out.variables = vars_;

        // Per-spec style knobs.
        minimal_parens_ = chance(0.5);
        const double constant_line = chance(0.5) ? 0.06 : 0.15;
        const double raw_prefix_line = structured_ ? 0.12 : 1.0;

        for (section s : all_sections) {
            const bool liveness = s == section::env_liveness || s == section::sys_liveness;
            const bool init = s == section::env_init || s == section::sys_init;
            // Fewer init lines keep more specs with satisfiable, roomy initial conditions.
            const std::uint64_t r = below(20);
            const std::size_t lines = init ? (r < 9 ? 0 : r < 16 ? 1 : r < 19 ? 2 : 3) : static_cast<std::size_t>(r % 4);
            for (std::size_t l = 0; l < lines; ++l) {
                context ctx;
                ctx.sc = section_scope(s);
                if (liveness) {
                    // Goals over the current state only, the next state only, or the whole step.
                    switch (below(3)) {
                        case 0: ctx.sc.next_inputs = ctx.sc.next_outputs = false; break;
                        case 1: ctx.sc.cur_inputs = ctx.sc.cur_outputs = false; break;
                        default: break;
                    }
                }
                ctx.prefix = chance(raw_prefix_line);
                formula_ptr f;
                const bool nothing_to_mention = candidates(ctx, false).empty() && candidates(ctx, true).empty();
                if (nothing_to_mention) {
                    f = constant(chance(0.8));
                } else if (chance(constant_line)) {
                    f = constant(chance(liveness ? 0.4 : init ? 0.7 : 0.55));
                } else {
                    f = boolean(static_cast<int>(1 + below(init ? 2 : 3)), ctx);
                }
                out.sections[static_cast<std::size_t>(s)].push_back(f);
                lines_[static_cast<std::size_t>(s)].push_back(ctx.prefix ? prefix(*f) : infix_line(*f));
            }
        }
        out.text = layout(seed);
        return out;
    }

private:
    // ---------------------------------------------------------------- randomness
    std::uint64_t below(std::uint64_t n) { return rng_() % n; }
    bool chance(double p) { return static_cast<double>(rng_() >> 11) * 0x1.0p-53 < p; }
    template <class T>
    const T& pick(const std::vector<T>& v) {
        return v[below(v.size())];
    }

    // ---------------------------------------------------------------- variables
    void declare_variables() {
        auto count = [&] {
            const std::uint64_t r = below(20);
            return static_cast<std::size_t>(r < 3 ? 0 : r < 8 ? 1 : r < 14 ? 2 : 3);
        };
        const std::size_t inputs = count();
        const std::size_t outputs = count();
        std::vector<random_variable> in, out;
        const char* input_names[] = {"e0", "req_1", "x.2"};
        const char* output_names[] = {"s0", "grant_1", "y.2"};
        for (std::size_t k = 0; k < inputs; ++k) in.push_back(make_variable(input_names[k], true));
        for (std::size_t k = 0; k < outputs; ++k) out.push_back(make_variable(output_names[k], false));
        outputs_first_ = chance(0.2);
        if (outputs_first_) std::swap(in, out);
        vars_ = in;
        vars_.insert(vars_.end(), out.begin(), out.end());
        // At most 256 valuations: shrink the largest domain until it fits.
        auto total = [&] {
            std::uint64_t t = 1;
            for (const random_variable& v : vars_) t *= static_cast<std::uint64_t>(v.high - v.low + 1);
            return t;
        };
        while (total() > 256) {
            auto largest = std::max_element(vars_.begin(), vars_.end(), [](const auto& a, const auto& b) {
                return a.high - a.low < b.high - b.low;
            });
            --largest->high;
        }
    }

    random_variable make_variable(const char* name, bool input) {
        random_variable v;
        v.name = name;
        v.input = input;
        if (structured_ && chance(0.45)) {
            v.integer = true;
            v.low = static_cast<std::int64_t>(below(3));
            const std::uint64_t r = below(20);
            const std::int64_t size = r == 0 ? 1 : r < 5 ? 2 : r < 15 ? 3 : 4;
            v.high = v.low + size - 1;
        }
        return v;
    }

    bool allowed(const context& ctx, const random_variable& v, bool next) const {
        if (ctx.in_next && !next) return false;
        if (v.input) return next ? ctx.sc.next_inputs : ctx.sc.cur_inputs;
        return next ? ctx.sc.next_outputs : ctx.sc.cur_outputs;
    }

    std::vector<var_ref> candidates(const context& ctx, bool integer) const {
        std::vector<var_ref> c;
        for (std::uint32_t v = 0; v < vars_.size(); ++v) {
            if (vars_[v].integer != integer) continue;
            for (bool next : {false, true})
                if (allowed(ctx, vars_[v], next)) c.push_back({v, next});
        }
        return c;
    }

    // ---------------------------------------------------------------- formulas
    static formula_ptr constant(bool value) {
        auto f = std::make_shared<random_formula>();
        f->k = fkind::constant;
        f->value = value;
        return f;
    }

    static formula_ptr node(fkind k, std::vector<formula_ptr> operands) {
        auto f = std::make_shared<random_formula>();
        f->k = k;
        f->operands = std::move(operands);
        return f;
    }

    formula_ptr boolean(int depth, const context& ctx) {
        if (depth <= 0 || chance(0.2)) return leaf(ctx);
        const bool can_next = !ctx.prefix && !ctx.in_next && (ctx.sc.next_inputs || ctx.sc.next_outputs);
        struct option {
            fkind k;
            int weight;
        };
        std::vector<option> options = {{fkind::negation, 12},    {fkind::conjunction, 22}, {fkind::disjunction, 18},
                                       {fkind::exclusive_or, 8}, {fkind::implication, 16}, {fkind::equivalence, 10}};
        if (can_next) options.push_back({fkind::next_of, 10});
        if (ctx.prefix) options.push_back({fkind::buffer, 10});  // nested buffers too
        int sum = 0;
        for (const option& o : options) sum += o.weight;
        int r = static_cast<int>(below(static_cast<std::uint64_t>(sum)));
        fkind k = options.front().k;
        for (const option& o : options) {
            if (r < o.weight) {
                k = o.k;
                break;
            }
            r -= o.weight;
        }
        switch (k) {
            case fkind::negation: return node(k, {boolean(depth - 1, ctx)});
            case fkind::next_of: {
                context inner = ctx;
                inner.in_next = true;
                return node(k, {boolean(depth - 1, inner)});
            }
            case fkind::buffer: {
                const std::size_t n = 1 + below(3);
                std::vector<formula_ptr> elements;
                for (std::size_t e = 0; e < n; ++e) {
                    context inner = ctx;
                    inner.pool = elements;  // `? k` sees the elements parsed before this one
                    elements.push_back(boolean(depth - 1, inner));
                }
                return node(k, std::move(elements));
            }
            default: return node(k, {boolean(depth - 1, ctx), boolean(depth - 1, ctx)});
        }
    }

    formula_ptr leaf(const context& ctx) {
        if (!ctx.pool.empty() && chance(0.4)) {
            auto f = std::make_shared<random_formula>();
            f->k = fkind::recall;
            f->recall_index = below(ctx.pool.size());
            f->operands = {ctx.pool[f->recall_index]};
            return f;
        }
        const std::vector<var_ref> bools = candidates(ctx, false);
        const std::vector<var_ref> ints = ctx.prefix ? std::vector<var_ref>{} : candidates(ctx, true);
        if (!ints.empty() && (bools.empty() || chance(0.45))) return comparison(ints);
        if (!bools.empty() && !chance(0.05)) {
            const var_ref v = pick(bools);
            auto f = std::make_shared<random_formula>();
            f->k = fkind::variable;
            f->var = v.var;
            f->next = v.next;
            return f;
        }
        // No variable may appear here (e.g. ENV_INIT without inputs): mostly `true`, so that
        // such sections are not unsatisfiable half of the time.
        return constant(chance(bools.empty() && ints.empty() ? 0.75 : 0.5));
    }

    term_ptr term_constant(std::int64_t value) {
        auto t = std::make_shared<random_term>();
        t->k = random_term::kind::constant;
        t->value = value;
        return t;
    }
    term_ptr term_variable(const var_ref& v) {
        auto t = std::make_shared<random_term>();
        t->k = random_term::kind::variable;
        t->var = v.var;
        t->next = v.next;
        return t;
    }
    term_ptr term(const std::vector<var_ref>& ints, int depth) {
        const std::uint64_t r = below(10);
        if (r < 5 || depth <= 0) return term_variable(pick(ints));
        if (r < 7) return term_constant(static_cast<std::int64_t>(below(5)));
        auto t = std::make_shared<random_term>();
        t->k = random_term::kind::sum;
        t->lhs = term(ints, depth - 1);
        t->rhs = chance(0.6) ? term_constant(static_cast<std::int64_t>(below(3))) : term(ints, depth - 1);
        return t;
    }

    formula_ptr comparison(const std::vector<var_ref>& ints) {
        using rel = random_formula::relation;
        auto f = std::make_shared<random_formula>();
        f->k = fkind::comparison;
        f->rel = static_cast<rel>(below(6));
        f->left = term(ints, 2);
        f->right = term(ints, 2);
        if (f->left->constant_only() && f->right->constant_only()) f->left = term_variable(pick(ints));
        // The parser rejects `x = 7` when 7 is outside x's range (a typo there): keep constants
        // compared for (in)equality with a plain variable inside its range.
        if (f->rel == rel::eq || f->rel == rel::ne) {
            auto in_range = [&](const term_ptr& var) {
                const random_variable& v = vars_[var->var];
                return term_constant(v.low + static_cast<std::int64_t>(below(static_cast<std::uint64_t>(v.high - v.low + 1))));
            };
            if (f->left->k == random_term::kind::variable && f->right->constant_only()) f->right = in_range(f->left);
            if (f->right->k == random_term::kind::variable && f->left->constant_only()) f->left = in_range(f->right);
        }
        return f;
    }

    // ---------------------------------------------------------------- printing
    std::string variable_name(std::uint32_t var, bool next, bool in_next) const {
        return vars_[var].name + (next && !in_next ? "'" : "");
    }

    std::string prefix(const random_formula& f) {
        switch (f.k) {
            case fkind::constant: return f.value ? "1" : "0";
            case fkind::variable: return variable_name(f.var, f.next, false);
            case fkind::negation: return "! " + prefix(*f.operands[0]);
            case fkind::conjunction: return "& " + prefix(*f.operands[0]) + " " + prefix(*f.operands[1]);
            case fkind::disjunction: return "| " + prefix(*f.operands[0]) + " " + prefix(*f.operands[1]);
            case fkind::exclusive_or: return "^ " + prefix(*f.operands[0]) + " " + prefix(*f.operands[1]);
            case fkind::implication: return "| ! " + prefix(*f.operands[0]) + " " + prefix(*f.operands[1]);
            case fkind::equivalence:
                return (chance(0.5) ? "! ^ " : "^ ! ") + prefix(*f.operands[0]) + " " + prefix(*f.operands[1]);
            case fkind::buffer: {
                std::string s = "$ " + std::to_string(f.operands.size());
                for (const formula_ptr& e : f.operands) s += " " + prefix(*e);
                return s;
            }
            case fkind::recall: return "? " + std::to_string(f.recall_index);
            case fkind::comparison:
            case fkind::next_of: break;
        }
        throw std::logic_error("random_spec: no prefix form for comparisons and next operators");
    }

    // Binding strength in the infix grammar (slugs.md §2.4): loosest first; comparisons,
    // negations, next operators and atoms bind tightest.
    static int level(const random_formula& f) {
        switch (f.k) {
            case fkind::equivalence: return 1;
            case fkind::implication: return 2;
            case fkind::exclusive_or: return 3;
            case fkind::disjunction: return 4;
            case fkind::conjunction: return 5;
            default: return 9;
        }
    }

    std::string infix_line(const random_formula& f) { return infix(f, false); }

    // A sub-formula where the grammar needs at least `min_level`.
    std::string operand(const random_formula& f, int min_level, bool in_next, bool brackets_ok) {
        const random_formula* g = &f;
        while (g->k == fkind::buffer || g->k == fkind::recall) g = g->k == fkind::buffer ? g->operands.back().get() : g->operands[0].get();
        const std::string s = infix(*g, in_next);
        const int lv = level(*g);
        const bool parens = minimal_parens_ ? lv < min_level || chance(0.05)
                                            : lv < 9 || g->k == fkind::comparison || g->k == fkind::negation;
        if (!parens) return s;
        // A line starting with '[' would be a section header, so brackets only where a line cannot start.
        if (brackets_ok && chance(0.2)) return "[" + s + "]";
        return "(" + s + ")";
    }

    std::string term_text(const random_term& t, bool in_next, bool top) {
        switch (t.k) {
            case random_term::kind::constant: return std::to_string(t.value);
            case random_term::kind::variable: return variable_name(t.var, t.next, in_next);
            case random_term::kind::sum: {
                // `+` is right-recursive in the grammar; a sum on the left needs brackets.
                std::string l = term_text(*t.lhs, in_next, false);
                if (t.lhs->k == random_term::kind::sum) l = "(" + l + ")";
                std::string s = l + " + " + term_text(*t.rhs, in_next, false);
                if (!top || (!minimal_parens_ && chance(0.5)) || chance(0.1)) s = "(" + s + ")";
                return s;
            }
        }
        throw std::logic_error("random_term: unknown kind");
    }

    std::string infix(const random_formula& f, bool in_next) {
        auto binary = [&](const std::vector<std::string_view>& spellings) {
            const int lv = level(f);
            return operand(*f.operands[0], lv, in_next, false) + " " + std::string(spellings[below(spellings.size())]) +
                   " " + operand(*f.operands[1], lv + 1, in_next, true);
        };
        switch (f.k) {
            case fkind::constant: return f.value ? "TRUE" : "FALSE";
            case fkind::variable: return variable_name(f.var, f.next, in_next);
            case fkind::negation: {
                const std::string op = chance(0.8) ? "!" : "~";
                return op + (chance(0.5) ? " " : "") + operand(*f.operands[0], 9, in_next, true);
            }
            case fkind::conjunction: return binary({"&", "&", "&&", "/\\"});
            case fkind::disjunction: return binary({"|", "|", "||", "\\/"});
            case fkind::exclusive_or: return binary({"^"});
            case fkind::implication: return binary({"->", "->", "-->"});
            case fkind::equivalence: return binary({"<->", "<->", "<-->"});
            case fkind::next_of: {
                const random_formula& inner = *f.operands[0];
                if (chance(0.5)) return "next(" + infix(inner, true) + ")";
                return "X " + operand(inner, 9, true, true);
            }
            case fkind::comparison: {
                static const char* relations[] = {"=", "!=", "<", "<=", ">", ">="};
                return term_text(*f.left, in_next, true) + " " + relations[static_cast<int>(f.rel)] + " " +
                       term_text(*f.right, in_next, true);
            }
            case fkind::buffer: return infix(*f.operands.back(), in_next);
            case fkind::recall: return infix(*f.operands[0], in_next);
        }
        throw std::logic_error("random_formula: unknown kind");
    }

    // ---------------------------------------------------------------- the file
    std::string declaration(const random_variable& v) {
        if (!v.integer) return v.name;
        static const char* shapes[] = {"%n:%l...%h", "%n: %l...%h", "%n : %l ... %h"};
        std::string s = shapes[below(3)];
        auto replace = [&](std::string_view key, const std::string& by) { s.replace(s.find(key), key.size(), by); };
        replace("%n", v.name);
        replace("%l", std::to_string(v.low));
        replace("%h", std::to_string(v.high));
        return s;
    }

    static std::string header(section s) {
        std::string h = "[";
        h += section_name(s);
        h += ']';
        return h;
    }

    std::string layout(std::uint64_t seed) {
        const std::string eol = chance(0.05) ? "\r\n" : "\n";
        std::string text = "# random " + std::string(format_name(format_)) + " spec, seed " + std::to_string(seed) + eol;
        auto line = [&](const std::string& l) {
            if (chance(0.04)) text += "# a comment line" + eol;
            if (chance(0.04)) text += eol;
            text += (chance(0.05) ? "  " : "") + l + (chance(0.03) ? " \t" : "") + eol;
        };
        auto variable_section = [&](bool inputs) {
            std::vector<std::string> decls;
            for (const random_variable& v : vars_)
                if (v.input == inputs) decls.push_back(declaration(v));
            if (decls.empty() && chance(0.5)) return;
            line(inputs ? "[INPUT]" : "[OUTPUT]");
            for (const std::string& d : decls) line(d);
        };
        const bool variables_last = chance(0.05);
        auto variables = [&] {
            variable_section(!outputs_first_);
            variable_section(outputs_first_);
        };
        if (!variables_last) variables();

        std::vector<section> order(all_sections.begin(), all_sections.end());
        if (chance(0.3)) std::shuffle(order.begin(), order.end(), rng_);
        std::vector<std::pair<section, std::vector<std::string>>> tail;  // second halves of split sections
        for (section s : order) {
            const std::vector<std::string>& ls = lines_[static_cast<std::size_t>(s)];
            if (ls.empty() && chance(0.4)) continue;
            std::size_t split = ls.size();
            if (ls.size() >= 2 && chance(0.15)) split = 1 + below(ls.size() - 1);
            line(header(s));
            for (std::size_t k = 0; k < split; ++k) line(ls[k]);
            if (split < ls.size()) tail.push_back({s, std::vector<std::string>(ls.begin() + static_cast<std::ptrdiff_t>(split), ls.end())});
        }
        // A section may come again later; its lines keep their order in the file.
        for (const auto& [s, ls] : tail) {
            line(header(s));
            for (const std::string& l : ls) line(l);
        }
        if (variables_last) variables();
        if (text.find('[') == std::string::npos) line("[INPUT]");  // an empty file is an error
        return text;
    }

    std::mt19937_64 rng_;
    input_format format_;
    bool structured_ = false;
    bool minimal_parens_ = true;
    bool outputs_first_ = false;
    std::vector<random_variable> vars_;
    std::array<std::vector<std::string>, section_count> lines_;
};

}  // namespace

random_spec make_random_spec(std::uint64_t seed, input_format format) { return generator(seed, format).run(seed); }

random_spec make_random_spec(std::uint64_t seed) {
    std::mt19937_64 pick(seed ^ 0x5eed5eed5eed5eedULL);
    return make_random_spec(seed, pick() % 2 == 0 ? input_format::slugsin : input_format::structuredslugs);
}

std::string describe(const random_spec& r) {
    std::ostringstream s;
    s << "seed " << r.seed << " (" << format_name(r.format) << "; reproduce with make_random_spec(" << r.seed
      << "))\n----- spec text -----\n"
      << r.text << "----- end of spec -----";
    return s.str();
}

std::uint64_t seed_setting(const char* name, std::uint64_t fallback) {
    const char* text = std::getenv(name);
    if (text == nullptr || *text == '\0') return fallback;
    return std::strtoull(text, nullptr, 10);
}

}  // namespace gr1x::test
