// The gr1c front end: gr1c's .spc format (reference/peers.md §2). Sections end with ';' and
// may span lines, so unlike the slugs front ends this one tokenizes the whole file first.
//
// Conjuncts: a TRANS section gives one conjunct per `[]` sentence and a GOAL section one goal
// per `[]<>` sentence, the units gr1c itself keeps apart (`& []` and `& []<>` separate them);
// an INIT section is one conjunct. A conjunct's text is its formula without the `[]`/`[]<>`,
// comments removed and blanks collapsed.

#include "parse/front_ends.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <limits>
#include <optional>
#include <unordered_map>
#include <vector>

namespace gr1x::detail {
namespace {

enum class kind { name, number, keyword, op, bad, end };

struct token {
    kind k;
    std::string_view text;
    std::uint32_t line;
    std::uint32_t column;
    std::size_t offset;  // into the file, to tell adjacent tokens from separated ones
    bool line_start;     // first token of its line: gr1c reads section keywords only there
};

struct keyword_info {
    std::string_view text;
    std::optional<section> property;  // empty for the variable declarations
    player owner;
};

constexpr std::array<keyword_info, 8> keywords = {{
    {"ENV:", std::nullopt, player::env},
    {"SYS:", std::nullopt, player::sys},
    {"ENVINIT:", section::env_init, player::env},
    {"ENVTRANS:", section::env_trans, player::env},
    {"ENVGOAL:", section::env_liveness, player::env},
    {"SYSINIT:", section::sys_init, player::sys},
    {"SYSTRANS:", section::sys_trans, player::sys},
    {"SYSGOAL:", section::sys_liveness, player::sys},
}};

const keyword_info& keyword_of(const token& t) {
    return *std::find_if(keywords.begin(), keywords.end(), [&](const keyword_info& k) { return k.text == t.text; });
}

std::string_view keyword_name(section s) {
    for (const keyword_info& k : keywords)
        if (k.property == s) return k.text.substr(0, k.text.size() - 1);
    return "?";
}

// Longest first, so that "[]<>" is not read as "[]" and "<>".
constexpr std::array<std::string_view, 21> operators = {
    "[]<>", "<->", "[]", "<>", "<=", ">=", "!=", "->", "(", ")", "&", "|", "!", "=", "'", ";", ",", "<", ">", "[", "]"};

bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

std::vector<token> tokenize(std::string_view t) {
    std::vector<token> out;
    std::uint32_t line = 1;
    std::size_t line_begin = 0;
    bool line_start = true;
    std::size_t i = 0;
    auto push = [&](kind k, std::size_t end) {
        out.push_back({k, t.substr(i, end - i), line, static_cast<std::uint32_t>(i - line_begin + 1), i, line_start});
        line_start = false;
        i = end;
    };
    while (i < t.size()) {
        const char c = t[i];
        std::size_t j = i + 1;
        if (c == '\n') {
            ++line;
            line_begin = ++i;
            line_start = true;
        } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            ++i;
        } else if (c == '#') {
            while (i < t.size() && t[i] != '\n') ++i;
        } else if (name_start(c)) {
            while (j < t.size() && name_char(t[j])) ++j;
            const bool keyword = j < t.size() && t[j] == ':' &&
                                 std::any_of(keywords.begin(), keywords.end(),
                                             [&](const keyword_info& k) { return k.text == t.substr(i, j + 1 - i); });
            push(keyword ? kind::keyword : kind::name, keyword ? j + 1 : j);
        } else if (is_digit(c)) {
            while (j < t.size() && is_digit(t[j])) ++j;
            // gr1c's scanner takes "2.5" as a number and truncates it; here it is an error.
            const bool fraction = j + 1 < t.size() && t[j] == '.' && is_digit(t[j + 1]);
            if (fraction)
                for (++j; j < t.size() && is_digit(t[j]);) ++j;
            push(fraction ? kind::bad : kind::number, j);
        } else {
            auto op = std::find_if(operators.begin(), operators.end(),
                                   [&](std::string_view o) { return t.substr(i, o.size()) == o; });
            push(op == operators.end() ? kind::bad : kind::op, op == operators.end() ? j : i + op->size());
        }
    }
    out.push_back({kind::end, {}, line, static_cast<std::uint32_t>(i - line_begin + 1), i, line_start});
    return out;
}

bool is(const token& t, std::string_view op) { return t.k == kind::op && t.text == op; }
bool is_temporal(const token& t) { return is(t, "[]") || is(t, "[]<>") || is(t, "<>"); }
bool is_comparison(const token& t) {
    return is(t, "=") || is(t, "!=") || is(t, "<") || is(t, "<=") || is(t, ">") || is(t, ">=");
}

// Builds the string step by step: `"'" + std::string(...)` trips a false -Wrestrict in GCC 12.
std::string quote(std::string_view text) {
    std::string out = "'";
    out += text;
    out += '\'';
    return out;
}

std::string describe(const token& t) {
    if (t.k == kind::end) return "the end of the file";
    if (t.k == kind::keyword) return quote(t.text) + " (the next section)";
    return quote(t.text);
}

struct spc_error {
    const token* at;
    std::string message;
};

// Bad tokens get a message of their own wherever they turn up.
[[noreturn]] void unexpected(const token& t, std::string_view wanted) {
    if (t.k == kind::bad && is_digit(t.text.front()))
        throw spc_error{&t,
                        "the number " + std::string(t.text) + " is not an integer (gr1c would silently truncate it)"};
    if (t.k == kind::bad && std::string_view("+-*/").find(t.text.front()) != std::string_view::npos)
        throw spc_error{&t, "arithmetic ('" + std::string(t.text) +
                                "') is not part of gr1c's format: a comparison is a "
                                "variable against a number, as in x <= 3"};
    if (t.k == kind::bad) throw spc_error{&t, "unexpected character '" + std::string(t.text) + "'"};
    throw spc_error{&t, "expected " + std::string(wanted) + ", found " + describe(t)};
}

// gr1c numbers are C ints.
std::int64_t number_value(const token& t) {
    std::int64_t value = 0;
    auto [p, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), value);
    if (ec != std::errc() || value > std::numeric_limits<std::int32_t>::max())
        throw spc_error{&t, "the number " + std::string(t.text) + " is too large"};
    return value;
}

// A section's body: tokens [pos, end); reading past the end yields the token that closed it.
struct cursor {
    const std::vector<token>& tokens;
    std::size_t pos;
    std::size_t end;

    const token& peek() const { return tokens[std::min(pos, end)]; }
    bool at_end() const { return pos >= end; }
    const token& next() {
        const token& t = peek();
        if (pos < end) ++pos;
        return t;
    }
    // Whether the next token of the body is `op` (never the token that closed the body).
    bool sees(std::string_view op) const { return !at_end() && is(peek(), op); }
    bool accept(std::string_view op) {
        if (!sees(op)) return false;
        next();
        return true;
    }
    const token& expect(std::string_view op) {
        if (!sees(op)) unexpected(peek(), quote(op));
        return next();
    }
};

std::string_view allowed_description(section in) {
    switch (in) {
        case section::env_init: return "only unprimed environment variables";
        case section::env_trans: return "unprimed variables and primed environment variables";
        case section::sys_trans: return "any variable";
        default: return "only unprimed variables";
    }
}

// One formula, by gr1c's precedence (peers.md §2.4): '<->' loosest, then '->', then '&' and
// '|' together, all left-associative; '!' applies to the operand right after it.
class formula_parser {
public:
    formula_parser(cursor c, section in, spec_builder& b,
                   const std::unordered_map<std::string_view, std::uint32_t>& names, std::vector<diagnostic>& warnings)
        : c_(c), in_(in), b_(b), names_(names), warnings_(warnings) {}

    expr_id parse() {
        if (c_.at_end()) unexpected(c_.peek(), "a formula");
        const expr_id f = equivalence();
        if (!c_.at_end()) unexpected(c_.peek(), "an operator or the end of the formula");
        return f;
    }

private:
    static constexpr int max_depth = 256;

    void warn(const token& t, std::string message) {
        warnings_.push_back({b_.at(t.line, t.column), std::move(message), diagnostic::severity::warning});
    }

    // gr1py (and most readers) would group these differently, so say how gr1c reads them.
    expr_id equivalence() {
        expr_id l = implication();
        while (c_.sees("<->")) {
            if (arrow_)
                warn(c_.peek(),
                     "gr1c reads 'a -> b <-> c' as '(a -> b) <-> c', gr1py as 'a -> (b <-> c)'; add parentheses");
            c_.next();
            l = b_.exprs().equivalence(l, implication());
        }
        return l;
    }
    expr_id implication() {
        expr_id l = junction();
        arrow_ = false;
        while (c_.sees("->")) {
            if (arrow_)
                warn(c_.peek(),
                     "gr1c reads 'a -> b -> c' as '(a -> b) -> c', gr1py as 'a -> (b -> c)'; add parentheses");
            c_.next();
            const expr_id r = junction();
            l = b_.exprs().implication(l, r);
            arrow_ = true;
        }
        return l;
    }
    expr_id junction() {
        expr_id l = unary();
        bool saw_or = false;
        for (;;) {
            if (c_.sees("&")) {
                if (saw_or)
                    warn(c_.peek(),
                         "gr1c reads 'a | b & c' as '(a | b) & c' ('&' and '|' bind equally, left to right), "
                         "gr1py as 'a | (b & c)'; add parentheses");
                c_.next();
                l = b_.exprs().conjunction(l, unary());
            } else if (c_.sees("|")) {
                saw_or = true;
                c_.next();
                l = b_.exprs().disjunction(l, unary());
            } else {
                return l;
            }
        }
    }
    expr_id unary() {
        if (++depth_ > max_depth) throw spc_error{&c_.peek(), "the formula is nested too deeply"};
        const expr_id f = c_.accept("!") ? b_.exprs().negation(unary()) : atom();
        --depth_;
        return f;
    }
    expr_id atom() {
        const token& t = c_.next();
        if (t.k == kind::name && (t.text == "True" || t.text == "False")) return b_.exprs().boolean(t.text == "True");
        if (is(t, "(")) {
            const expr_id f = equivalence();
            arrow_ = false;  // the parentheses settle any grouping inside
            c_.expect(")");
            return f;
        }
        if (t.k == kind::name) return variable(t);
        if (t.k == kind::number)
            throw spc_error{&t, "a number may only follow a comparison, as in x = " + std::string(t.text)};
        if (is_temporal(t))
            throw spc_error{&t, quote(t.text) +
                                    " may only start a sentence of a TRANS or GOAL section, "
                                    "after ':' or '&'"};
        unexpected(t, "a formula");
    }

    expr_id variable(const token& t) {
        auto it = names_.find(t.text);
        if (it == names_.end()) throw spc_error{&t, "unknown variable '" + std::string(t.text) + "'"};
        const gr1x::variable& v = b_.spec().variables[it->second];
        const bool next = c_.accept("'");
        const std::string shown = std::string(t.text) + (next ? "'" : "");
        const bool trans = in_ == section::env_trans || in_ == section::sys_trans;
        if ((next && !trans) || !section_allows(in_, v.owner, next))
            throw spc_error{&t, (v.owner == player::env ? "environment" : "system") + std::string(" variable '") +
                                    shown + "' is not allowed in " + std::string(keyword_name(in_)) +
                                    ", which may mention " + std::string(allowed_description(in_))};
        if (in_ == section::sys_init && v.owner == player::env && !warned_sys_init_) {
            warned_sys_init_ = true;
            warn(t, "gr1c accepts environment variable '" + shown + "' in SYSINIT only with -n ALL_INIT");
        }
        const bool integer = v.type == expr_type::integer;
        expr_store& e = b_.exprs();
        const expr_id var = e.variable(it->second, v.type, next);
        if (c_.at_end() || !is_comparison(c_.peek())) {
            if (integer)
                throw spc_error{
                    &t, "integer variable '" + shown + "' must be compared with a number, as in " + shown + " = 0"};
            return var;
        }
        const token& op = c_.next();
        if (!integer)
            throw spc_error{&op, "'" + shown +
                                     "' is Boolean: gr1c compares only integer variables with numbers; write " + shown +
                                     " or !" + shown};
        const token& n = c_.next();
        if (n.k == kind::name)
            throw spc_error{&n, "gr1c compares a variable only with a number, not with another variable"};
        if (n.k != kind::number) unexpected(n, "a number after '" + std::string(op.text) + "'");
        // Numbers outside the domain are fine: `x = 9` is simply false, as in gr1c.
        const expr_id k = e.integer(number_value(n));
        if (op.text == "=") return e.equal(var, k);
        if (op.text == "!=") return e.negation(e.equal(var, k));
        if (op.text == "<") return e.less(var, k);
        if (op.text == "<=") return e.less_equal(var, k);
        if (op.text == ">") return e.less(k, var);
        return e.less_equal(k, var);
    }

    cursor c_;
    section in_;
    spec_builder& b_;
    const std::unordered_map<std::string_view, std::uint32_t>& names_;
    std::vector<diagnostic>& warnings_;
    int depth_ = 0;
    bool arrow_ = false;  // the implication just parsed had a top-level '->'
    bool warned_sys_init_ = false;
};

class reader {
public:
    reader(std::string_view text, spec_builder& b) : tokens_(tokenize(text)), b_(b) {}

    std::vector<diagnostic> run() {
        split_sections();
        // gr1c checks variables after parsing, so declarations may follow their use.
        bool declaration_errors = false;
        for (const body& s : bodies_)
            if (!keyword_of(*s.keyword).property) declaration_errors |= !guarded([&] { declare(s); });
        if (b_.spec().variables.empty() && !declaration_errors) {
            auto first = std::find_if(bodies_.begin(), bodies_.end(),
                                      [](const body& s) { return !keyword_of(*s.keyword).property; });
            const token& at = first != bodies_.end() ? *first->keyword : tokens_.front();
            b_.error(at.line, at.column,
                     "no variables declared: gr1c needs at least one variable after 'ENV:' or 'SYS:'");
        }
        for (std::uint32_t v = 0; v < b_.spec().variables.size(); ++v) names_.emplace(b_.spec().variables[v].name, v);
        std::array<const token*, section_count> seen{};
        for (const body& s : bodies_) {
            const std::optional<section> in = keyword_of(*s.keyword).property;
            if (!in) continue;
            if (*in == section::env_init || *in == section::sys_init) {
                const token*& first = seen[static_cast<std::size_t>(*in)];
                if (first) {
                    b_.error(s.keyword->line, s.keyword->column,
                             "duplicate " + std::string(keyword_name(*in)) + " section (the first is at line " +
                                 std::to_string(first->line) + ")");
                    continue;
                }
                first = s.keyword;
                if (s.begin < s.end) guarded([&] { add(*in, s.begin, s.end); });
            } else {
                read_sentences(*in, s);
            }
        }
        return std::move(warnings_);
    }

private:
    struct body {
        const token* keyword;
        std::size_t begin;  // tokens [begin, end) after the keyword; tokens_[end] closed it
        std::size_t end;
    };

    // Runs one unit of work, turning its error into a diagnostic; false when it failed.
    template <class F>
    bool guarded(F&& work) {
        try {
            work();
            return true;
        } catch (const spc_error& e) {
            b_.error(e.at->line, e.at->column, e.message);
            return false;
        }
    }

    // Each keyword opens a section that ';' closes. A missing ';' is reported where the next
    // section begins, and that section is still read.
    void split_sections() {
        std::size_t i = 0;
        while (tokens_[i].k != kind::end) {
            const token& k = tokens_[i];
            if (k.k != kind::keyword) {
                guarded([&] { unexpected(k, "a section keyword such as 'ENV:', 'SYSTRANS:' or 'SYSGOAL:'"); });
                // Resume after the next ';' or at the next keyword.
                while (tokens_[i].k != kind::end && tokens_[i].k != kind::keyword)
                    if (is(tokens_[i++], ";")) break;
                continue;
            }
            if (!k.line_start)
                warnings_.push_back({b_.at(k.line, k.column),
                                     "gr1c accepts '" + std::string(k.text) + "' only at the start of a line",
                                     diagnostic::severity::warning});
            std::size_t j = i + 1;
            while (tokens_[j].k != kind::end && tokens_[j].k != kind::keyword && !is(tokens_[j], ";")) ++j;
            if (!is(tokens_[j], ";"))
                b_.error(tokens_[j].line, tokens_[j].column,
                         "expected ';' to end the " + std::string(k.text.substr(0, k.text.size() - 1)) +
                             " section of line " + std::to_string(k.line) + ", found " + describe(tokens_[j]));
            bodies_.push_back({&k, i + 1, j});
            i = is(tokens_[j], ";") ? j + 1 : j;
        }
    }

    // `ENV: a b [0,5] c;`: Booleans, and integers with a domain [0,n]. A variable with a bad
    // domain is still declared (as an integer), so that its uses raise no further errors.
    void declare(const body& s) {
        cursor c{tokens_, s.begin, s.end};
        const player owner = keyword_of(*s.keyword).owner;
        while (!c.at_end()) {
            const token& t = c.next();
            if (t.k != kind::name) unexpected(t, "a variable name");
            if (t.text == "True" || t.text == "False")
                throw spc_error{&t, quote(t.text) + " is a constant, not a variable name"};
            variable v{.name = std::string(t.text), .owner = owner, .declared = b_.at(t.line, t.column)};
            std::optional<spc_error> bad_domain;
            if (c.accept("[")) {
                v.type = expr_type::integer;
                try {
                    v.high = domain_bound(c, false, v.name);
                } catch (const spc_error& e) {
                    bad_domain = e;
                }
            }
            b_.declare(std::move(v));
            if (bad_domain) throw *bad_domain;
        }
    }

    // The rest of `[0,n]` after '['; returns n.
    static std::int64_t domain_bound(cursor& c, bool upper, const std::string& name) {
        const token& t = c.next();
        if (t.k != kind::number)
            unexpected(t, "a number, the " + std::string(upper ? "upper" : "lower") + " bound of the domain of '" +
                              name + "'");
        const std::int64_t value = number_value(t);
        if (!upper && value != 0)
            throw spc_error{&t, "the lower bound of '" + name + "' must be 0: gr1c's integer domains are [0,n]"};
        c.expect(upper ? "]" : ",");
        return upper ? value : domain_bound(c, true, name);
    }

    // `[] t1 & [] t2` or `[]<> g1 & []<> g2`: each sentence is read on its own, so that an
    // error in one does not hide errors in the others.
    void read_sentences(section in, const body& s) {
        const bool goal = in == section::env_liveness || in == section::sys_liveness;
        const std::string_view box = goal ? "[]<>" : "[]";
        std::size_t i = s.begin;
        while (i < s.end) {
            std::size_t j = i + 1;
            while (j < s.end && !(is(tokens_[j], "&") && j + 1 < s.end && is_temporal(tokens_[j + 1]))) ++j;
            guarded([&] {
                const token& t = tokens_[i];
                if (goal && is(t, "<>"))
                    throw spc_error{&t,
                                    "'<>' is a reachability goal of 'gr1c rg', which gr1x does not read; a GR(1) goal "
                                    "is written '[]<>'"};
                if (!is(t, box))
                    unexpected(t, quote(box) + " to begin the " + std::string(goal ? "goal" : "sentence") + " in " +
                                      std::string(keyword_name(in)));
                add(in, i + 1, j);
            });
            i = j + 1;  // past the '&'
        }
    }

    void add(section in, std::size_t begin, std::size_t end) {
        const expr_id f = formula_parser(cursor{tokens_, begin, end}, in, b_, names_, warnings_).parse();
        std::string text;
        for (std::size_t k = begin; k < end; ++k) {
            if (k > begin && tokens_[k].offset > tokens_[k - 1].offset + tokens_[k - 1].text.size()) text += ' ';
            text += tokens_[k].text;
        }
        b_.add(in, f, source_line{text, tokens_[begin].line, tokens_[begin].column});
    }

    std::vector<token> tokens_;
    spec_builder& b_;
    std::vector<body> bodies_;
    std::unordered_map<std::string_view, std::uint32_t> names_;
    std::vector<diagnostic> warnings_;
};

}  // namespace

parse_result parse_spc(std::string_view text, std::string file) {
    spec_builder b(std::move(file));
    std::vector<diagnostic> warnings = reader(text, b).run();
    parse_result r = b.finish();
    r.warnings = std::move(warnings);
    return r;
}

}  // namespace gr1x::detail
