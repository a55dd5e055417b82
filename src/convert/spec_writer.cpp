#include <gr1x/error.hpp>
#include <gr1x/spec_writer.hpp>

#include "convert/spc_writer.hpp"
#include "parse/front_ends.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace gr1x {
namespace {

struct integer_bits {
    std::vector<std::string> names;  ///< bit names, in the order `weight` gives
    bool most_significant_first = false;
    std::uint32_t count() const { return static_cast<std::uint32_t>(names.size()); }
};

std::uint32_t bits_for(std::uint64_t domain) {
    std::uint32_t bits = 0;
    while ((std::uint64_t{1} << bits) < domain) ++bits;
    return bits;
}

// A comparison over integers, written in slugsin as a circuit over the integers' stored bits:
// ripple-carry sums and a comparator. A gate read more than once (a carry, a half sum, a bit of
// a sum) is a slot of one `$` buffer, so it is written once, as slugs' own structuredslugs
// compiler does. Spelling out the values for which the comparison holds grows
// with the product of the domains instead (`moving_obstacle_96x96`: 20 MB of slugsin).
class comparison_circuit {
public:
    /// A bit: a constant, a literal, a `? k` reference or the negation of one of those; or a
    /// formula over those (`compound`), written where it is read unless it is stored as a slot.
    struct bit {
        std::string text;
        bool compound;
        bool operator==(const bit& o) const { return text == o.text; }
    };
    using number = std::vector<bit>;  ///< least significant bit first

    static bit literal(std::string text) { return {std::move(text), false}; }

    static inline const bit zero{"0", false}, one{"1", false};

    static number constant(std::uint64_t value) {
        number out;
        for (; value; value >>= 1) out.push_back(value & 1 ? one : zero);
        return out;
    }

    bit negate(const bit& a) {
        if (a == zero || a == one) return a == zero ? one : zero;
        return {a.text.starts_with("! ") ? a.text.substr(2) : "! " + a.text, a.compound};
    }
    bit conjoin(const bit& a, const bit& b) {
        if (a == zero || b == zero) return zero;
        if (a == one || a == b) return b;
        if (b == one) return a;
        return gate("& ", a, b);
    }
    bit disjoin(const bit& a, const bit& b) {
        if (a == one || b == one) return one;
        if (a == zero || a == b) return b;
        if (b == zero) return a;
        return gate("| ", a, b);
    }
    bit differ(const bit& a, const bit& b) {
        if (a == zero || b == zero) return a == zero ? b : a;
        if (a == one || b == one) return negate(a == one ? b : a);
        if (a == b) return zero;
        return gate("^ ", a, b);
    }

    number add(const number& a, const number& b) {
        number out;
        bit carry = zero;
        for (std::size_t k = 0; k < std::max(a.size(), b.size()); ++k) {
            const bit x = at(a, k), y = at(b, k), half = shared(differ(x, y));
            out.push_back(shared(differ(half, carry)));
            carry = shared(disjoin(conjoin(x, y), conjoin(carry, half)));
        }
        if (carry != zero) out.push_back(carry);
        return out;
    }

    bit equal(const number& a, const number& b) {
        bit all = one;
        for (std::size_t k = 0; k < std::max(a.size(), b.size()); ++k) all = conjoin(all, negate(differ(at(a, k), at(b, k))));
        return all;
    }
    bit less(const number& a, const number& b) {
        bit below = zero;  // a < b on the bits below k
        for (std::size_t k = 0; k < std::max(a.size(), b.size()); ++k) {
            const bit x = at(a, k), y = at(b, k);
            below = disjoin(conjoin(negate(x), y), conjoin(negate(differ(x, y)), below));
        }
        return below;
    }

    /// The formula of `result`, inside the buffer of the gates it reads.
    std::string formula(const bit& result) const {
        if (slots_.empty()) return result.text;
        std::string out = "$ " + std::to_string(slots_.size() + 1);
        for (const std::string& slot : slots_) out += " " + slot;
        return out + " " + result.text;
    }

private:
    static bit at(const number& n, std::size_t k) { return k < n.size() ? n[k] : zero; }

    bit gate(const char* op, const bit& a, const bit& b) { return {op + a.text + " " + b.text, true}; }

    // A bit that is read more than once, as a slot.
    bit shared(const bit& a) {
        if (!a.compound) return a;
        slots_.push_back(a.text);
        return literal("? " + std::to_string(slots_.size() - 1));
    }

    std::vector<std::string> slots_;
};

class writer {
public:
    writer(const spec& s, input_format to, const spec_write_options& o)
        : s_(s), slugsin_(to == input_format::slugsin), header_(o.header) {
        if (to != input_format::slugsin && to != input_format::structuredslugs)
            throw usage_error("specs can be written as slugsin, structuredslugs or spc only");
        for (std::uint32_t v = 0; v < s.variables.size(); ++v) {
            const variable& var = s.variables[v];
            if (var.type != expr_type::integer || !slugsin_) continue;
            integer_bits b;
            const std::uint32_t n = bits_for(var.domain_size());
            b.most_significant_first = o.region_variable == v;
            for (std::uint32_t k = 0; k < n; ++k)
                b.names.push_back(b.most_significant_first ? "bit" + std::to_string(k)
                                  : k == 0 ? var.name + "@0." + std::to_string(var.low) + "." + std::to_string(var.high)
                                           : var.name + "@" + std::to_string(k));
            bits_[v] = std::move(b);
        }
    }

    std::string write() {
        std::string out;
        for (const std::string& line : header_) out += "# " + line + "\n";
        for (player p : {player::env, player::sys}) {
            out += p == player::env ? "[INPUT]\n" : "\n[OUTPUT]\n";
            for (std::uint32_t v = 0; v < s_.variables.size(); ++v) {
                const variable& var = s_.variables[v];
                if (var.owner != p) continue;
                if (var.type == expr_type::boolean) {
                    out += var.name + "\n";
                } else if (!slugsin_) {
                    out += var.name + ":" + std::to_string(var.low) + "..." + std::to_string(var.high) + "\n";
                } else {
                    for (const std::string& bit : bits_.at(v).names) out += bit + "\n";
                }
            }
        }
        for (section sec : all_sections) {
            out += "\n[" + std::string(section_name(sec)) + "]\n";
            if (slugsin_) out += range_constraints(sec);
            for (const conjunct& c : s_[sec]) {
                out += "# " + (c.where.line ? "line " + std::to_string(c.where.line) + ": " : std::string()) + c.text + "\n";
                out += text(c.formula) + "\n";
            }
        }
        return out;
    }

private:
    // slugs' range constraints for integers whose range is not a power of two: inputs in
    // ENV_INIT (current) and ENV_TRANS (next), outputs in SYS_INIT and SYS_TRANS.
    std::string range_constraints(section sec) {
        const bool init = sec == section::env_init || sec == section::sys_init;
        const bool trans = sec == section::env_trans || sec == section::sys_trans;
        if (!init && !trans) return "";
        const player owner = sec == section::env_init || sec == section::env_trans ? player::env : player::sys;
        std::string out;
        for (const auto& [v, b] : bits_) {
            const variable& var = s_.variables[v];
            if (var.owner != owner || var.domain_size() == (std::uint64_t{1} << b.count())) continue;
            comparison_circuit c;
            const comparison_circuit::bit over = c.less(comparison_circuit::constant(static_cast<std::uint64_t>(var.high - var.low)), stored(v, trans));
            out += "## Variable limits: " + std::to_string(var.low) + "<=" + var.name + (trans ? "'" : "") + "<=" +
                   std::to_string(var.high) + "\n" + c.formula(c.negate(over)) + "\n";
        }
        return out;
    }

    // slugsin: the bits of the value stored for integer `v` (its value less its lower bound).
    comparison_circuit::number stored(std::uint32_t v, bool next) const {
        const integer_bits& b = bits_.at(v);
        comparison_circuit::number out(b.count(), comparison_circuit::zero);
        for (std::uint32_t k = 0; k < b.count(); ++k)
            out[b.most_significant_first ? b.count() - 1 - k : k] = comparison_circuit::literal(b.names[k] + (next ? "'" : ""));
        return out;
    }

    std::string text(expr_id id) {
        if (auto it = memo_.find(id); it != memo_.end()) return it->second;
        const expr_node& n = s_.exprs[id];
        std::string out;
        const bool comparison = n.op == expr_op::equal || n.op == expr_op::less || n.op == expr_op::less_equal;
        if (slugsin_ && comparison) {
            out = comparison_formula(id);
        } else if (slugsin_) {
            switch (n.op) {
                case expr_op::constant: out = n.value ? "1" : "0"; break;
                case expr_op::variable: out = s_.variables[n.var].name + (n.next ? "'" : ""); break;
                case expr_op::negation: out = "! " + text(n.lhs); break;
                case expr_op::conjunction: out = "& " + text(n.lhs) + " " + text(n.rhs); break;
                case expr_op::disjunction: out = "| " + text(n.lhs) + " " + text(n.rhs); break;
                case expr_op::exclusive_or: out = "^ " + text(n.lhs) + " " + text(n.rhs); break;
                default: throw internal_error("an integer term outside a comparison");
            }
        } else {
            static const std::map<expr_op, const char*> infix = {
                {expr_op::conjunction, " & "}, {expr_op::disjunction, " | "}, {expr_op::exclusive_or, " ^ "},
                {expr_op::sum, " + "},         {expr_op::equal, " = "},       {expr_op::less, " < "},
                {expr_op::less_equal, " <= "}};
            switch (n.op) {
                case expr_op::constant:
                    out = n.type == expr_type::integer ? std::to_string(n.value) : n.value ? "TRUE" : "FALSE";
                    break;
                case expr_op::variable: out = s_.variables[n.var].name + (n.next ? "'" : ""); break;
                case expr_op::negation: out = "!" + text(n.lhs); break;
                default:
                    out = outside_domain(n) ? "FALSE" : "(" + text(n.lhs) + infix.at(n.op) + text(n.rhs) + ")";
                    break;
            }
        }
        return memo_[id] = out;
    }

    // Whether n equates a variable with a constant outside its range (gr1c allows that: it is
    // false), which structuredslugs rejects as a typo.
    bool outside_domain(const expr_node& n) const {
        if (n.op != expr_op::equal) return false;
        const expr_node &l = s_.exprs[n.lhs], &r = s_.exprs[n.rhs];
        const expr_node& var = l.op == expr_op::variable ? l : r;
        const expr_node& constant = l.op == expr_op::variable ? r : l;
        if (var.op != expr_op::variable || constant.op != expr_op::constant) return false;
        const variable& v = s_.variables[var.var];
        return constant.value < v.low || constant.value > v.high;
    }

    // A comparison over integers, in slugsin. Both sides become sums of stored values, which
    // are never negative; the constants, and the variables' lower bounds, net out to one
    // number that is added to the side where it is positive.
    std::string comparison_formula(expr_id id) {
        const expr_node& n = s_.exprs[id];
        comparison_circuit c;
        std::int64_t surplus = 0;  // of the left side's constants over the right side's
        comparison_circuit::number lhs = stored_sum(c, n.lhs, surplus, 1), rhs = stored_sum(c, n.rhs, surplus, -1);
        comparison_circuit::number& larger = surplus > 0 ? lhs : rhs;
        larger = c.add(larger, comparison_circuit::constant(static_cast<std::uint64_t>(surplus > 0 ? surplus : -surplus)));
        switch (n.op) {
            case expr_op::equal: return c.formula(c.equal(lhs, rhs));
            case expr_op::less: return c.formula(c.less(lhs, rhs));
            default: return c.formula(c.negate(c.less(rhs, lhs)));
        }
    }

    comparison_circuit::number stored_sum(comparison_circuit& c, expr_id id, std::int64_t& surplus, int sign) const {
        const expr_node& n = s_.exprs[id];
        switch (n.op) {
            case expr_op::constant: surplus += sign * n.value; return {};
            case expr_op::variable: surplus += sign * s_.variables[n.var].low; return stored(n.var, n.next);
            case expr_op::sum: return c.add(stored_sum(c, n.lhs, surplus, sign), stored_sum(c, n.rhs, surplus, sign));
            default: throw internal_error("a Boolean term inside a comparison");
        }
    }

    const spec& s_;
    bool slugsin_;
    std::vector<std::string> header_;
    std::map<std::uint32_t, integer_bits> bits_;
    std::map<expr_id, std::string> memo_;
};

}  // namespace

std::string write_spec(const spec& s, input_format to, const spec_write_options& options) {
    if (to == input_format::spc) return detail::write_spc(s, options);
    if (to == input_format::structuredslugs)
        for (const variable& v : s.variables)
            if (!detail::is_structuredslugs_name(v.name))
                throw usage_error("variable '" + v.name + "' cannot be written as structuredslugs, whose names are letters, digits, "
                                  "'_' and '.', not starting with a digit, and none of its keywords (X, F, G, U, W, next, TRUE, FALSE, ...)");
    return writer(s, to, options).write();
}

}  // namespace gr1x
