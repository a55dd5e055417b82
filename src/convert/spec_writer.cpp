#include <gr1x/error.hpp>
#include <gr1x/spec_writer.hpp>

#include "convert/comparison.hpp"
#include "convert/spc_writer.hpp"
#include "parse/front_ends.hpp"

#include <functional>
#include <map>
#include <set>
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
            std::string any;
            for (std::int64_t x = var.low; x <= var.high; ++x) any = any.empty() ? code(v, x, trans) : "| " + code(v, x, trans) + " " + any;
            out += "## Variable limits: " + std::to_string(var.low) + "<=" + var.name + (trans ? "'" : "") + "<=" +
                   std::to_string(var.high) + "\n" + any + "\n";
        }
        return out;
    }

    // slugsin: the conjunction of bit literals that says integer `v` has value `x`.
    std::string code(std::uint32_t v, std::int64_t x, bool next) const {
        const integer_bits& b = bits_.at(v);
        const auto stored = static_cast<std::uint64_t>(x - s_.variables[v].low);
        std::string out = "1";
        for (std::uint32_t k = 0; k < b.count(); ++k) {
            const std::uint32_t weight = b.most_significant_first ? b.count() - 1 - k : k;
            const std::string literal = ((stored >> weight) & 1U ? "" : "! ") + b.names[k] + (next ? "'" : "");
            out = k == 0 ? literal : "& " + literal + " " + out;
        }
        return out;
    }

    std::string text(expr_id id) {
        if (auto it = memo_.find(id); it != memo_.end()) return it->second;
        const expr_node& n = s_.exprs[id];
        std::string out;
        const bool comparison = n.op == expr_op::equal || n.op == expr_op::less || n.op == expr_op::less_equal;
        if (slugsin_ && comparison) {
            out = expand_comparison(id);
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

    // A comparison over integers, in slugsin: the disjunction, over the values of its integer
    // variables that satisfy it, of their codes.
    std::string expand_comparison(expr_id id) {
        std::string out = "0";
        for (const detail::integer_values& values : detail::expand_comparison(s_, id, "in slugsin; write structuredslugs instead").holds) {
            std::string term = "1";
            for (const auto& [key, x] : values) term = "& " + code(key.first, x, key.second) + " " + term;
            out = "| " + term + " " + out;
        }
        return out;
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
