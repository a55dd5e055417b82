// The structuredslugs front end: slugs' infix format with bounded integer variables
// (slugs.md §2). Integers stay integers in the IR; a range constraint becomes the domain.

#include "parse/front_ends.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <vector>

namespace gr1x::detail {
namespace {

// Numerals above this are rejected so that sums of them cannot overflow 64 bits.
constexpr std::int64_t max_numeral = 1'000'000'000'000;

bool word_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '\'' || c == '@'; }
bool word_char(char c) { return word_start(c) || std::isdigit(static_cast<unsigned char>(c)); }

constexpr std::array<std::string_view, 9> keywords = {"X", "F", "G", "U", "W", "FALSE", "TRUE", "next",
                                                      "LEASTSIGNIFICANTBITOVERWRITES"};
bool is_keyword(std::string_view w) {
    for (std::string_view k : keywords)
        if (k == w) return true;
    return false;
}

// Whether a declared name may have character i: a prime or '@' would read as part of a formula.
bool name_char_at(std::string_view name, std::size_t i) {
    const char c = name[i];
    return c != '\'' && c != '@' && word_char(c) && (i > 0 || word_start(c));
}

// Multi-character operators first, so that the longest one matches.
constexpr std::array<std::string_view, 28> operators = {
    "<-->", "<->", "-->", "->", "<=", ">=", "!=", "<>", "[]", "()", "&&", "||", "/\\", "\\/",
    "!",    "~",   "&",   "|",  "^",  "(",  ")",  "[",  "]",  "=",  "<",  ">",  "+",   "-"};

enum class kind { word, number, op, end };

bool is_arithmetic(std::string_view op) {
    return op == "+" || op == "=" || op == "!=" || op == "<" || op == "<=" || op == ">" || op == ">=";
}

struct token {
    kind k;
    std::string_view text;
    std::uint32_t column;
};

std::vector<token> tokenize(const source_line& line) {
    std::vector<token> out;
    const std::string_view t = line.text;
    std::size_t i = 0;
    auto column = [&](std::size_t at) { return line.column + static_cast<std::uint32_t>(at); };
    while (i < t.size()) {
        const char c = t[i];
        if (c == ' ' || c == '\t') {
            ++i;
        } else if (word_start(c)) {
            std::size_t j = i + 1;
            while (j < t.size() && word_char(t[j])) ++j;
            out.push_back({kind::word, t.substr(i, j - i), column(i)});
            i = j;
        } else if (std::isdigit(static_cast<unsigned char>(c))) {
            std::size_t j = i + 1;
            while (j < t.size() && std::isdigit(static_cast<unsigned char>(t[j]))) ++j;
            out.push_back({kind::number, t.substr(i, j - i), column(i)});
            i = j;
        } else if (c == '*') {
            throw line_error{column(i), "multiplication is not supported (slugs' compiler rejects it too)"};
        } else if (c == '#') {
            throw line_error{column(i), "a comment must be on a line of its own"};
        } else {
            std::string_view op;
            for (std::string_view candidate : operators)
                if (t.substr(i, candidate.size()) == candidate) {
                    op = candidate;
                    break;
                }
            if (op.empty()) throw line_error{column(i), "unexpected character '" + std::string(1, c) + "'"};
            out.push_back({kind::op, op, column(i)});
            i += op.size();
        }
    }
    out.push_back({kind::end, {}, column(t.size())});
    return out;
}

struct integer_term {
    expr_id id;
    std::uint32_t column;
    bool is_plain_variable;
};

class infix_parser {
public:
    infix_parser(const source_line& line, section in, spec_builder& b) : tokens_(tokenize(line)), in_(in), b_(b) {}

    expr_id parse_line() {
        expr_id f = biimplication();
        if (peek().k != kind::end) unexpected(peek());
        return f;
    }

private:
    // Each level of nesting costs a few stack frames; no hand-written formula comes near this.
    static constexpr int max_depth = 256;

    const token& peek() const { return tokens_[pos_]; }
    bool accept(std::initializer_list<std::string_view> ops) {
        if (peek().k != kind::op && peek().k != kind::word) return false;
        for (std::string_view o : ops)
            if (peek().text == o) {
                ++pos_;
                return true;
            }
        return false;
    }
    [[noreturn]] void unexpected(const token& t, std::string_view wanted = {}) const {
        std::string what = t.k == kind::end ? "end of line" : "'" + std::string(t.text) + "'";
        throw line_error{t.column, "unexpected " + what + (wanted.empty() ? "" : ", expected " + std::string(wanted))};
    }
    void expect(std::string_view op) {
        if (!accept({op})) unexpected(peek(), "'" + std::string(op) + "'");
    }

    // Left-associative binary levels, loosest first, as in slugs' grammar (slugs.md §2.4).
    expr_id biimplication() {
        expr_id l = implication();
        while (accept({"<->", "<-->"})) l = b_.exprs().equivalence(l, implication());
        return l;
    }
    expr_id implication() {
        expr_id l = exclusive_or();
        while (accept({"->", "-->"})) l = b_.exprs().implication(l, exclusive_or());
        return l;
    }
    expr_id exclusive_or() {
        expr_id l = disjunction();
        while (accept({"^"})) l = b_.exprs().exclusive_or(l, disjunction());
        return l;
    }
    expr_id disjunction() {
        expr_id l = conjunction();
        while (accept({"|", "||", "\\/"})) l = b_.exprs().disjunction(l, conjunction());
        return l;
    }
    expr_id conjunction() {
        expr_id l = binary_temporal();
        while (accept({"&", "&&", "/\\"})) l = b_.exprs().conjunction(l, binary_temporal());
        return l;
    }
    expr_id binary_temporal() {
        expr_id l = unary();
        if (peek().k == kind::word && (peek().text == "U" || peek().text == "W")) temporal(peek());
        return l;
    }
    [[noreturn]] void temporal(const token& t) const {
        throw line_error{t.column, "temporal operator '" + std::string(t.text) +
                                       "' is not supported: a GR(1) section holds only Boolean and next-step formulas"};
    }

    expr_id unary() {
        if (++depth_ > max_depth) throw line_error{peek().column, "the formula is nested too deeply"};
        const token& t = peek();
        expr_id result;
        if (accept({"!", "~"})) {
            result = b_.exprs().negation(unary());
        } else if (accept({"X", "next", "()"})) {
            if (in_next_) throw line_error{t.column, "nested next operators are not supported"};
            in_next_ = true;
            result = unary();
            in_next_ = false;
        } else if (accept({"F", "G", "<>", "[]"})) {
            temporal(t);
        } else {
            result = atom();
        }
        --depth_;
        return result;
    }

    expr_id atom() {
        const token t = peek();
        if (accept({"TRUE", "FALSE"})) return b_.exprs().boolean(t.text == "TRUE");
        if (t.k == kind::op && t.text == "(") {
            // '(' opens either a Boolean bracket or an integer term of a comparison.
            const std::size_t saved = pos_;
            try {
                return comparison();
            } catch (const line_error&) {
                pos_ = saved;
            }
            ++pos_;
            expr_id f = biimplication();
            expect(")");
            return f;
        }
        if (accept({"["})) {
            expr_id f = biimplication();
            expect("]");
            return f;
        }
        if (t.k == kind::word && !is_keyword(t.text)) {
            auto [var, next] = resolve(t);
            if (b_.spec().variables[var].type == expr_type::boolean) {
                ++pos_;
                if (peek().k == kind::op && is_arithmetic(peek().text))
                    throw line_error{t.column, "Boolean variable '" + b_.spec().variables[var].name +
                                                   "' cannot be used in an integer expression"};
                return b_.exprs().variable(var, expr_type::boolean, next);
            }
            return comparison();
        }
        if (t.k == kind::number) return comparison();
        unexpected(t, "a formula");
    }

    expr_id comparison() {
        const integer_term a = sum();
        const token op = peek();
        if (!accept({"=", "!=", "<", "<=", ">", ">="}))
            unexpected(op, "a comparison operator (=, !=, <, <=, >, >=) after the integer expression");
        const integer_term c = sum();
        check_constant_in_range(a, c, op);
        check_constant_in_range(c, a, op);
        expr_store& e = b_.exprs();
        if (op.text == "=") return e.equal(a.id, c.id);
        if (op.text == "!=") return e.negation(e.equal(a.id, c.id));
        if (op.text == "<") return e.less(a.id, c.id);
        if (op.text == "<=") return e.less_equal(a.id, c.id);
        if (op.text == ">") return e.less(c.id, a.id);
        return e.less_equal(c.id, a.id);
    }

    // `x = 30` with x:0...23 can never hold; slugs would silently encode it. It is a typo.
    void check_constant_in_range(const integer_term& var, const integer_term& constant, const token& op) const {
        if (!var.is_plain_variable || (op.text != "=" && op.text != "!=")) return;
        const expr_node& c = b_.spec().exprs[constant.id];
        if (c.op != expr_op::constant || constant.is_plain_variable) return;
        const variable& v = b_.spec().variables[b_.spec().exprs[var.id].var];
        if (c.value < v.low || c.value > v.high)
            throw line_error{constant.column, std::to_string(c.value) + " is outside the range " + std::to_string(v.low) +
                                                  "..." + std::to_string(v.high) + " of '" + v.name + "'"};
    }

    integer_term sum() {
        integer_term first = integer_atom();
        if (accept({"+"})) {
            integer_term rest = sum();
            return {b_.exprs().sum(first.id, rest.id), first.column, false};
        }
        if (peek().k == kind::op && peek().text == "-")
            throw line_error{peek().column, "subtraction is not supported (slugs' compiler rejects it too); move the term "
                                            "to the other side, e.g. x' + 1 = x"};
        if (peek().k == kind::word && peek().text == "LEASTSIGNIFICANTBITOVERWRITES")
            throw line_error{peek().column, "LEASTSIGNIFICANTBITOVERWRITES depends on slugs' bit encoding and is not supported"};
        return first;
    }

    integer_term integer_atom() {
        const token t = peek();
        if (t.k == kind::number) {
            ++pos_;
            std::int64_t value = 0;
            auto [p, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), value);
            if (ec != std::errc() || p != t.text.data() + t.text.size() || value > max_numeral)
                throw line_error{t.column, "the number " + std::string(t.text) + " is too large"};
            return {b_.exprs().integer(value), t.column, false};
        }
        if (accept({"("})) {
            integer_term inner = sum();
            expect(")");
            return {inner.id, t.column, false};
        }
        if (t.k == kind::word && !is_keyword(t.text)) {
            auto [var, next] = resolve(t);
            if (b_.spec().variables[var].type != expr_type::integer)
                throw line_error{t.column, "Boolean variable '" + b_.spec().variables[var].name +
                                               "' cannot be used in an integer expression"};
            ++pos_;
            return {b_.exprs().variable(var, expr_type::integer, next), t.column, true};
        }
        unexpected(t, "an integer expression");
    }

    // A word names a variable; a trailing prime, or an enclosing next operator, asks for its next value.
    std::pair<std::uint32_t, bool> resolve(const token& t) const {
        const bool primed = t.text.back() == '\'';
        const std::string_view name = primed ? t.text.substr(0, t.text.size() - 1) : t.text;
        if (primed && in_next_)
            throw line_error{t.column, "'" + std::string(t.text) + "' is primed inside a next operator"};
        const bool next = primed || in_next_;
        return {b_.reference(name, next, in_, t.column), next};
    }

    std::vector<token> tokens_;
    std::size_t pos_ = 0;
    section in_;
    spec_builder& b_;
    bool in_next_ = false;
    int depth_ = 0;
};

std::int64_t parse_bound(std::string_view text, std::uint32_t column) {
    std::int64_t value = 0;
    auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || p != text.data() + text.size() || text.empty())
        throw line_error{column, "expected a number as range bound, found '" + std::string(text) + "'"};
    if (value < 0) throw line_error{column, "negative range bounds are not supported (slugs cannot compile them either)"};
    if (value > max_numeral) throw line_error{column, "the range bound " + std::string(text) + " is too large"};
    return value;
}

std::string_view trim(std::string_view s, std::uint32_t& column) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) {
        s.remove_prefix(1);
        ++column;
    }
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

void declare(spec_builder& b, player owner, const source_line& line) {
    std::string_view text = line.text;
    variable v;
    v.owner = owner;
    v.declared = b.at(line.number, line.column);
    const std::size_t colon = text.find(':');
    std::uint32_t name_column = line.column;
    const std::string_view name = trim(text.substr(0, colon), name_column);
    if (colon != std::string_view::npos) {
        std::uint32_t range_column = line.column + static_cast<std::uint32_t>(colon + 1);
        const std::string_view range = trim(text.substr(colon + 1), range_column);
        const std::size_t dots = range.find("...");
        if (dots == std::string_view::npos || range.find("...", dots + 3) != std::string_view::npos)
            throw line_error{range_column, "an integer variable is declared as name:low...high, e.g. x:0...7"};
        std::uint32_t low_column = range_column;
        std::uint32_t high_column = range_column + static_cast<std::uint32_t>(dots + 3);
        v.type = expr_type::integer;
        v.low = parse_bound(trim(range.substr(0, dots), low_column), low_column);
        v.high = parse_bound(trim(range.substr(dots + 3), high_column), high_column);
        if (v.low > v.high)
            throw line_error{range_column, "the range " + std::to_string(v.low) + "..." + std::to_string(v.high) + " is empty"};
    }
    if (name.empty()) throw line_error{name_column, "the variable name is missing"};
    for (std::size_t i = 0; i < name.size(); ++i)
        if (!name_char_at(name, i))
            throw line_error{name_column + static_cast<std::uint32_t>(i),
                             "invalid character '" + std::string(1, name[i]) + "' in variable name '" + std::string(name) + "'"};
    if (is_keyword(name)) throw line_error{name_column, "'" + std::string(name) + "' is a keyword, not a variable name"};
    v.name = std::string(name);
    b.declare(std::move(v));
}

}  // namespace

parse_result parse_structuredslugs(std::string_view text, std::string file) {
    spec_builder b(std::move(file));
    front_end fe{
        .declare = [&](player owner, const source_line& line) { declare(b, owner, line); },
        .formula =
            [&](section in, const source_line& line) {
                if (looks_like_prefix_formula(line.text, b.spec())) return parse_prefix_formula(line, in, b);
                return infix_parser(line, in, b).parse_line();
            },
        .unsupported_headers = {"[OBSERVABLE_INPUT]", "[UNOBSERVABLE_INPUT]", "[CONTROLLABLE_INPUT]"},
    };
    read_sections(text, b, fe);
    return b.finish();
}

bool is_structuredslugs_name(std::string_view name) {
    if (name.empty() || is_keyword(name)) return false;
    for (std::size_t i = 0; i < name.size(); ++i)
        if (!name_char_at(name, i)) return false;
    return true;
}

}  // namespace gr1x::detail
