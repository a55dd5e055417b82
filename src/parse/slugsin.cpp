// The slugsin front end: slugs' native format, one prefix formula per line.

#include "parse/front_ends.hpp"

#include <algorithm>
#include <charconv>
#include <optional>
#include <vector>

namespace gr1x::detail {
namespace {

struct token {
    std::string_view text;
    std::uint32_t column;
};

std::vector<token> split_tokens(const source_line& line) {
    std::vector<token> tokens;
    std::size_t i = 0;
    const std::string_view t = line.text;
    while (i < t.size()) {
        if (t[i] == ' ' || t[i] == '\t') {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j < t.size() && t[j] != ' ' && t[j] != '\t') ++j;
        tokens.push_back({t.substr(i, j - i), line.column + static_cast<std::uint32_t>(i)});
        i = j;
    }
    return tokens;
}

bool is_operator(std::string_view t) {
    return t == "!" || t == "&" || t == "|" || t == "^" || t == "$" || t == "?" || t == "0" || t == "1";
}

// Reads the tokens of one line left to right, keeping the operators that still wait for
// operands on an explicit stack, so that deep nesting (long prefix conjunctions are common)
// cannot exhaust the call stack.
class prefix_parser {
public:
    prefix_parser(const source_line& line, section in, spec_builder& b)
        : tokens_(split_tokens(line)), in_(in), b_(b), end_column_(line.column + static_cast<std::uint32_t>(line.text.size())) {}

    expr_id parse_line() {
        std::vector<frame> stack;
        for (;;) {
            std::optional<expr_id> value = read_token(stack);
            // Hand each complete operand to the operator waiting for it.
            while (value) {
                if (stack.empty()) {
                    if (pos_ < tokens_.size())
                        throw line_error{tokens_[pos_].column,
                                         "unexpected '" + std::string(tokens_[pos_].text) + "' after a complete formula"};
                    return *value;
                }
                frame& f = stack.back();
                f.operands.push_back(*value);
                value.reset();
                if (f.operands.size() == f.needed) {
                    value = reduce(f);
                    stack.pop_back();
                }
            }
        }
    }

private:
    // An operator and the operands it has so far; a '$' buffer collects its elements, which a
    // '?' in a later element of the same buffer may recall.
    struct frame {
        std::string_view op;
        std::size_t needed;
        std::vector<expr_id> operands;
    };

    const token& next_token() {
        if (pos_ >= tokens_.size()) throw line_error{end_column_, "the formula ends too early: an operand is missing"};
        return tokens_[pos_++];
    }

    std::size_t number(const token& t, std::string_view what) {
        std::size_t n = 0;
        auto [p, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), n);
        if (ec != std::errc() || p != t.text.data() + t.text.size() || n > 1000000)
            throw line_error{t.column, "expected " + std::string(what) + ", found '" + std::string(t.text) + "'"};
        return n;
    }

    // Consumes one token: an operator goes on the stack, an operand is returned.
    std::optional<expr_id> read_token(std::vector<frame>& stack) {
        const token& t = next_token();
        if (t.text == "!") {
            stack.push_back({t.text, 1, {}});
            return std::nullopt;
        }
        if (t.text == "&" || t.text == "|" || t.text == "^") {
            stack.push_back({t.text, 2, {}});
            return std::nullopt;
        }
        if (t.text == "$") {
            const std::size_t n = number(next_token(), "the size of the memory buffer after '$'");
            if (n == 0) throw line_error{t.column, "a '$' memory buffer needs at least one element"};
            stack.push_back({t.text, n, {}});
            return std::nullopt;
        }
        expr_store& e = b_.exprs();
        if (t.text == "0" || t.text == "1") return e.boolean(t.text == "1");
        if (t.text == "?") {
            // Only the innermost enclosing buffer is visible.
            auto buffer = std::find_if(stack.rbegin(), stack.rend(), [](const frame& f) { return f.op == "$"; });
            if (buffer == stack.rend()) throw line_error{t.column, "'?' recalls a memory element outside of any '$' buffer"};
            const token& index = next_token();
            const std::size_t k = number(index, "a memory element index after '?'");
            if (k >= buffer->operands.size())
                throw line_error{index.column, "'? " + std::to_string(k) + "' refers to a memory element that is not stored yet "
                                               "(only elements before the current one can be recalled)"};
            return buffer->operands[k];
        }
        const bool next = t.text.back() == '\'';
        const std::string_view name = next ? t.text.substr(0, t.text.size() - 1) : t.text;
        const std::uint32_t var = b_.reference(name, next, in_, t.column);
        if (b_.spec().variables[var].type != expr_type::boolean)
            throw line_error{t.column, "integer variable '" + std::string(name) + "' cannot be used as a Boolean"};
        return e.variable(var, expr_type::boolean, next);
    }

    expr_id reduce(const frame& f) {
        expr_store& e = b_.exprs();
        if (f.op == "!") return e.negation(f.operands[0]);
        if (f.op == "&") return e.conjunction(f.operands[0], f.operands[1]);
        if (f.op == "|") return e.disjunction(f.operands[0], f.operands[1]);
        if (f.op == "^") return e.exclusive_or(f.operands[0], f.operands[1]);
        return f.operands.back();  // a buffer's value is its last element
    }

    std::vector<token> tokens_;
    std::size_t pos_ = 0;
    section in_;
    spec_builder& b_;
    std::uint32_t end_column_;
};

void declare_boolean(spec_builder& b, player owner, const source_line& line) {
    const std::string_view name = line.text;
    for (std::size_t i = 0; i < name.size(); ++i)
        if (name[i] == ' ' || name[i] == '\t')
            throw line_error{line.column + static_cast<std::uint32_t>(i), "a variable name cannot contain blanks"};
    if (is_operator(name)) throw line_error{line.column, "'" + std::string(name) + "' is an operator, not a variable name"};
    if (name.back() == '\'')
        throw line_error{line.column, "a variable name cannot end with a prime: '" + std::string(name) +
                                          "' is how formulas refer to the next value"};
    b.declare({.name = std::string(name), .owner = owner, .declared = b.at(line.number, line.column)});
}

}  // namespace

expr_id parse_prefix_formula(const source_line& line, section in, spec_builder& builder) {
    return prefix_parser(line, in, builder).parse_line();
}

bool looks_like_prefix_formula(std::string_view text, const spec& s) {
    // slugs' compiler reads the tokens right to left with a stack; a '$' always means prefix.
    const std::vector<token> tokens = split_tokens({text, 0, 1});
    for (const token& t : tokens)
        if (t.text == "$") return true;
    int depth = 0;
    for (auto it = tokens.rbegin(); it != tokens.rend(); ++it) {
        const std::string_view t = it->text;
        if (t == "&" || t == "|" || t == "^") {
            if (depth < 2) return false;
            --depth;
        } else if (t == "!") {
            continue;
        } else if (t == "0" || t == "1") {
            ++depth;
        } else {
            const std::string_view name = t.back() == '\'' ? t.substr(0, t.size() - 1) : t;
            auto v = s.find_variable(name);
            if (!v || s.variables[*v].type != expr_type::boolean) return false;
            ++depth;
        }
    }
    return depth == 1;
}

parse_result parse_slugsin(std::string_view text, std::string file) {
    spec_builder b(std::move(file));
    front_end fe{
        .declare = [&](player owner, const source_line& line) { declare_boolean(b, owner, line); },
        .formula = [&](section in, const source_line& line) { return parse_prefix_formula(line, in, b); },
        .unsupported_headers = {"[OUTPUT_F]", "[OUTPUT_S]", "[OBSERVABLE_INPUT]", "[UNOBSERVABLE_INPUT]",
                                "[CONTROLLABLE_INPUT]", "[MOTION STATE OUTPUT]", "[MOTION CONTROLLER OUTPUT]",
                                "[OTHER OUTPUT]", "[OUTPUT_A]", "[OUTPUT_B]"},
    };
    read_sections(text, b, fe);
    return b.finish();
}

}  // namespace gr1x::detail
