#include "ltlmop/jtlv_ltl.hpp"

#include "ltlmop/locations.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <string_view>

namespace gr1x::detail {
namespace {

struct token {
    std::string text;  ///< an identifier, or one of [] <> ( ) ! & | -> <-> =
    std::uint32_t column = 0;
};

struct ltl_error {
    std::uint32_t column;
    std::string message;
};

bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '$'; }

std::vector<token> tokenize(const text_line& line) {
    static constexpr std::string_view symbols[] = {"<->", "[]", "<>", "->", "(", ")", "!", "&", "|", "="};
    std::vector<token> out;
    const std::string& t = line.text;
    for (std::size_t k = 0; k < t.size();) {
        const auto column = static_cast<std::uint32_t>(line.column + k);
        if (std::isspace(static_cast<unsigned char>(t[k]))) {
            ++k;
            continue;
        }
        if (is_name_char(t[k])) {
            std::size_t end = k;
            while (end < t.size() && is_name_char(t[end])) ++end;
            out.push_back({t.substr(k, end - k), column});
            k = end;
            continue;
        }
        bool matched = false;
        for (std::string_view sym : symbols)
            if (std::string_view(t).substr(k, sym.size()) == sym) {
                out.push_back({std::string(sym), column});
                k += sym.size();
                matched = true;
                break;
            }
        if (!matched) throw ltl_error{column, std::string("unexpected character '") + t[k] + "'"};
    }
    return out;
}

enum class temporal { none, always, always_eventually };

// Recursive descent over one line: <-> and -> lowest, then | and &, then = (Boolean
// equality, as JTLV writes it), then the unary operators.
class line_parser {
public:
    line_parser(std::vector<token> tokens, std::uint32_t end_column, const english_vocabulary& v,
                std::uint32_t location_count, spec& s)
        : tokens_(std::move(tokens)), end_column_(end_column), v_(v), location_count_(location_count), s_(s) {}

    // The whole line: an optional leading [] or []<>, then a formula without temporal operators.
    std::pair<temporal, expr_id> line() {
        temporal t = temporal::none;
        if (accept("[]")) t = accept("<>") ? temporal::always_eventually : temporal::always;
        const expr_id f = formula();
        accept("&");  // LTLMoP's generated files end conjunct lines with '&'
        if (pos_ < tokens_.size()) throw ltl_error{tokens_[pos_].column, "unexpected '" + tokens_[pos_].text + "'"};
        return {t, f};
    }

private:
    expr_id formula() {
        expr_id lhs = implication();
        while (accept("<->")) lhs = s_.exprs.equivalence(lhs, implication());
        return lhs;
    }
    expr_id implication() {
        const expr_id lhs = disjunction();
        return accept("->") ? s_.exprs.implication(lhs, implication()) : lhs;
    }
    expr_id disjunction() {
        expr_id lhs = conjunction();
        while (accept("|")) lhs = s_.exprs.disjunction(lhs, conjunction());
        return lhs;
    }
    expr_id conjunction() {
        expr_id lhs = equality();
        // A trailing '&' ends the line rather than starting another conjunct.
        while (pos_ + 1 < tokens_.size() && accept("&")) lhs = s_.exprs.conjunction(lhs, equality());
        return lhs;
    }
    expr_id equality() {
        const expr_id lhs = unary();
        return accept("=") ? s_.exprs.equivalence(lhs, unary()) : lhs;
    }
    expr_id unary() {
        const token& t = peek();
        if (accept("!")) return s_.exprs.negation(unary());
        if (t.text == "[]" || t.text == "<>")
            throw ltl_error{t.column, "a temporal operator inside a formula is not GR(1): only a leading [] or []<> is"};
        if (accept("(")) {
            const expr_id inner = formula();
            expect(")");
            return inner;
        }
        if (t.text == "next") {
            const std::uint32_t column = t.column;
            ++pos_;
            if (next_) throw ltl_error{column, "next inside next reaches two steps ahead, which GR(1) cannot say"};
            expect("(");
            next_ = true;
            const expr_id inner = formula();
            next_ = false;
            expect(")");
            return inner;
        }
        return atom();
    }

    expr_id atom() {
        const token t = peek();
        if (!is_name_char(t.text.front())) throw ltl_error{t.column, "expected a proposition, found '" + t.text + "'"};
        ++pos_;
        if (t.text == "TRUE" || t.text == "true") return s_.exprs.boolean(true);
        if (t.text == "FALSE" || t.text == "false") return s_.exprs.boolean(false);
        std::string_view name = t.text;
        const bool env = name.starts_with("e.");
        const bool sys = name.starts_with("s.");
        if (env || sys) name.remove_prefix(2);
        auto prop = [&](const std::vector<std::uint32_t>& vars) -> std::optional<expr_id> {
            for (std::uint32_t var : vars)
                if (s_.variables[var].name == name) return s_.exprs.variable(var, expr_type::boolean, next_);
            return std::nullopt;
        };
        if (!sys)
            if (auto f = prop(v_.sensors)) return *f;
        if (!env) {
            if (auto f = prop(v_.robot_props)) return *f;
            for (const auto& region : v_.regions)
                if (region.name == name) return at_any_location(s_, v_.location_variable, region.locations, next_);
            if (name.starts_with("bit")) return location_bit(name.substr(3), t.column);
        }
        throw ltl_error{t.column, "'" + t.text + "' is not a sensor (e.name), robot proposition or region (s.name) of this spec"};
    }

    // s.bitI: LTLMoP's location code bit I.
    expr_id location_bit(std::string_view digits, std::uint32_t column) {
        std::uint32_t bit = 0;
        for (char c : digits) {
            if (!std::isdigit(static_cast<unsigned char>(c))) throw ltl_error{column, "unknown name 's.bit" + std::string(digits) + "'"};
            bit = bit * 10 + static_cast<std::uint32_t>(c - '0');
        }
        if (digits.empty() || bit >= location_bits(location_count_))
            throw ltl_error{column, "the map's " + std::to_string(location_count_) + " locations have " +
                                        std::to_string(location_bits(location_count_)) + " region bits; 's.bit" +
                                        std::string(digits) + "' is not one of them"};
        return at_any_location(s_, v_.location_variable, locations_with_bit(location_count_, bit), next_);
    }

    const token& peek() const {
        if (pos_ >= tokens_.size()) throw ltl_error{end_column_, "the formula ends too early"};
        return tokens_[pos_];
    }
    bool accept(std::string_view text) {
        if (pos_ < tokens_.size() && tokens_[pos_].text == text) return ++pos_, true;
        return false;
    }
    void expect(std::string_view text) {
        if (!accept(text)) throw ltl_error{peek().column, "expected '" + std::string(text) + "', found '" + peek().text + "'"};
    }

    std::vector<token> tokens_;
    std::uint32_t end_column_;
    const english_vocabulary& v_;
    std::uint32_t location_count_;
    spec& s_;
    std::size_t pos_ = 0;
    bool next_ = false;
};

bool is_dash_line(const std::string& text) { return !text.empty() && text.find_first_not_of('-') == std::string::npos; }

// The sensors sbit0, sbit1, ... move like the robot would on the map: LTLMoP's
// FOLLOW_SENSOR_CONSTRAINTS, for a target the robot follows.
std::vector<expr_id> follow_constraints(const std::vector<std::vector<std::uint32_t>>& neighbours, const english_vocabulary& v,
                                        spec& s, std::uint32_t column) {
    const auto count = static_cast<std::uint32_t>(neighbours.size());
    std::vector<std::uint32_t> bits;
    for (std::uint32_t b = 0; b < location_bits(count); ++b) {
        const std::string name = "sbit" + std::to_string(b);
        auto it = std::find_if(v.sensors.begin(), v.sensors.end(), [&](std::uint32_t var) { return s.variables[var].name == name; });
        if (it == v.sensors.end())
            throw ltl_error{column, "FOLLOW_SENSOR_CONSTRAINTS needs the enabled sensors sbit0 ... sbit" +
                                        std::to_string(location_bits(count) - 1) + " (one per region bit); '" + name +
                                        "' is missing"};
        bits.push_back(*it);
    }
    auto code = [&](std::uint32_t k, bool next) {
        expr_id f = s.exprs.boolean(true);
        for (std::uint32_t b = 0; b < bits.size(); ++b) {
            const expr_id bit = s.exprs.variable(bits[b], expr_type::boolean, next);
            const bool set = (k >> (bits.size() - 1 - b)) & 1U;
            f = s.exprs.conjunction(f, set ? bit : s.exprs.negation(bit));
        }
        return f;
    };
    std::vector<expr_id> out;
    expr_id valid = s.exprs.boolean(false);
    for (std::uint32_t k = 0; k < count; ++k) {
        expr_id reachable = code(k, true);
        for (std::uint32_t j : neighbours[k]) reachable = s.exprs.disjunction(reachable, code(j, true));
        out.push_back(s.exprs.implication(code(k, false), reachable));
        valid = s.exprs.disjunction(valid, code(k, true));
    }
    out.push_back(valid);
    return out;
}

}  // namespace

std::vector<diagnostic> translate_jtlv_ltl(const std::vector<spec_sentence_line>& lines, const english_vocabulary& vocabulary,
                                           const std::vector<std::vector<std::uint32_t>>& neighbours,
                                           const source_location& spec_header, spec& s) {
    const std::string& file = spec_header.file;
    std::vector<diagnostic> errors;
    bool guarantees = false, split = false;
    for (const spec_sentence_line& l : lines) {
        std::string text = l.line.text.substr(0, l.line.text.find('#'));
        while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
        if (text.empty()) continue;
        const source_location where{file, l.line.line, l.line.column};
        if (is_dash_line(text)) {
            if (!split) guarantees = split = true;
            continue;
        }
        const player p = guarantees ? player::sys : player::env;
        auto add = [&](section sec, expr_id f) { s[sec].push_back({f, where, text, l.spec_line}); };
        try {
            if (text == "FOLLOW_SENSOR_CONSTRAINTS") {
                if (p != player::env) throw ltl_error{l.line.column, "FOLLOW_SENSOR_CONSTRAINTS belongs to the assumptions, above the '--' line"};
                for (expr_id f : follow_constraints(neighbours, vocabulary, s, l.line.column)) add(section::env_trans, f);
                continue;
            }
            line_parser parser(tokenize({l.line.line, l.line.column, text}),
                               static_cast<std::uint32_t>(l.line.column + text.size()), vocabulary,
                               static_cast<std::uint32_t>(neighbours.size()), s);
            const auto [t, f] = parser.line();
            const bool env = p == player::env;
            add(t == temporal::none ? (env ? section::env_init : section::sys_init)
                : t == temporal::always ? (env ? section::env_trans : section::sys_trans)
                                        : (env ? section::env_liveness : section::sys_liveness),
                f);
        } catch (const ltl_error& e) {
            errors.push_back({{file, l.line.line, e.column}, e.message});
        }
    }
    if (!split && errors.empty())
        errors.push_back({lines.empty() ? spec_header : source_location{file, lines.front().line.line, 1},
                          "an LTL spec needs a line of dashes ('--') between the assumptions and the guarantees"});
    return errors;
}

}  // namespace gr1x::detail
