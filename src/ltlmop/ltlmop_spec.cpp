// LTLMoP .spec files (reference/ltlmop.md §a.2): the settings name the propositions and the
// region map; the Spec text is structured English (or LTL, `parser: ltl`). The robot's location
// becomes one sys integer variable over the map's decomposed locations, and the map's topology
// becomes one safety conjunct per location.

#include "ltlmop/jtlv_ltl.hpp"
#include "ltlmop/locations.hpp"
#include "ltlmop/sectioned_text.hpp"
#include "ltlmop/structured_english.hpp"
#include "parse/front_ends.hpp"

#include <gr1x/workspace.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>

namespace gr1x::detail {
namespace {

struct proposition {
    std::string name;
    bool enabled = true;
    text_line declared;
    std::string list;  ///< "Sensors", "Actions" or "Customs"
};

class spec_reader {
public:
    spec_reader(const sectioned_text& text, std::string file) : text_(text), file_(std::move(file)) { vocabulary_.file = file_; }

    parse_result read() {
        read_propositions("Sensors", true);
        read_propositions("Actions", true);
        read_propositions("Customs", false);
        const std::optional<option> parser_option = compile_option("parser");
        const std::string parser = parser_option ? parser_option->value : "structured";
        const text_header* spec_text = text_.find("", "Spec");
        if (!spec_text) error({file_, 1, 1}, "the file has no 'Spec:' header, so it holds no specification");
        if (parser == "slurp")
            error(parser_option->where, "this spec is written for LTLMoP's SLURP natural-language parser ('parser: slurp'), "
                                        "which is not public; gr1x reads 'parser: structured' and 'parser: ltl' specs");
        else if (parser != "structured" && parser != "ltl")
            error(parser_option->where, "unknown parser '" + parser + "' (expected structured or ltl)");
        if (!result_.errors.empty()) return std::move(result_);

        std::vector<spec_sentence_line> lines;
        for (const text_line& l : spec_text->data) lines.push_back({l, l.line - spec_text->line});
        const std::vector<derived_region> derived = parser == "structured" ? find_locative_phrases(lines) : std::vector<derived_region>{};
        if (!read_map(derived)) return std::move(result_);
        declare_variables();
        if (!result_.errors.empty()) return std::move(result_);

        const std::vector<std::vector<std::uint32_t>> neighbours = neighbours_of(*result_.workspace);
        std::vector<diagnostic> errors = parser == "ltl" ? translate_jtlv_ltl(lines, vocabulary_, neighbours, {file_, spec_text->line, 1}, spec_)
                                                         : translate_structured_english(lines, vocabulary_, spec_, result_.warnings);
        explain_disabled(errors, lines);
        for (diagnostic& d : errors) result_.errors.push_back(std::move(d));
        check_sections();
        if (!result_.errors.empty()) return std::move(result_);
        add_topology(neighbours);
        result_.spec = std::move(spec_);
        return std::move(result_);
    }

private:
    source_location at(const text_header* h) const { return {file_, h ? h->line : 1, 1}; }
    void error(source_location where, std::string message) { result_.errors.push_back({std::move(where), std::move(message)}); }

    // `name, 1` (enabled) or `name, 0` in Sensors and Actions; bare names in Customs.
    void read_propositions(const char* list, bool flagged) {
        const text_header* h = text_.find("", list);
        if (!h) return;
        for (const text_line& l : h->data) {
            std::string name = l.text, flag = "1";
            if (const auto comma = l.text.find(','); flagged && comma != std::string::npos) {
                name = l.text.substr(0, comma);
                flag = l.text.substr(comma + 1);
                flag.erase(0, flag.find_first_not_of(" \t"));
                while (!name.empty() && (name.back() == ' ' || name.back() == '\t')) name.pop_back();
            }
            if (flag != "0" && flag != "1") {
                error({file_, l.line, l.column}, "expected 'name, 1' (enabled) or 'name, 0' (disabled), found '" + l.text + "'");
                continue;
            }
            // Names become variables in LTL formulas and in every format convert writes.
            const bool identifier = !name.empty() && !std::isdigit(static_cast<unsigned char>(name.front())) &&
                                    std::all_of(name.begin(), name.end(), [](unsigned char ch) { return std::isalnum(ch) || ch == '_'; });
            if (!identifier) {
                error({file_, l.line, l.column}, "'" + name + "' is not a proposition name: expected letters, digits and '_', not starting with a digit");
                continue;
            }
            propositions_.push_back({name, flag == "1", l, list});
        }
    }

    struct option {
        std::string value;  ///< lower-cased, as LTLMoP reads it
        source_location where;
    };
    std::optional<option> compile_option(std::string_view key) const {
        const text_header* h = text_.find("", "CompileOptions");
        if (!h) return std::nullopt;
        for (const text_line& l : h->data) {
            const auto colon = l.text.find(':');
            if (colon == std::string::npos || l.text.substr(0, colon) != key) continue;
            std::string value = l.text.substr(colon + 1);
            value.erase(0, value.find_first_not_of(" \t"));
            std::transform(value.begin(), value.end(), value.begin(), [](unsigned char c) { return std::tolower(c); });
            return option{value, {file_, l.line, l.column}};
        }
        return std::nullopt;
    }

    bool read_map(const std::vector<derived_region>& derived) {
        const text_header* h = text_.find("", "RegionFile");
        if (!h || h->data.empty()) {
            error(at(h), "the spec names no region file (a 'RegionFile:' header followed by the path of a .regions file)");
            return false;
        }
        const std::filesystem::path path = std::filesystem::path(file_).parent_path() / h->data.front().text;
        map_file_ = path.lexically_normal().string();
        workspace_result map = read_workspace_file(map_file_, derived);
        for (diagnostic& w : map.warnings) result_.warnings.push_back(std::move(w));
        if (!map.workspace) {
            error({file_, h->data.front().line, h->data.front().column},
                  "the region file '" + path.string() + "' cannot be used:");
            for (diagnostic& e : map.errors) result_.errors.push_back(std::move(e));
            return false;
        }
        if (map.workspace->locations.empty()) {
            error({file_, h->data.front().line, h->data.front().column}, "the region map has no locations for the robot");
            return false;
        }
        result_.workspace = std::move(map.workspace);
        return true;
    }

    // Enabled sensors (env), then enabled actions and customs (sys), then the location.
    void declare_variables() {
        std::map<std::string, const proposition*> seen;
        auto declare = [&](const proposition& p, player owner) {
            if (auto [it, fresh] = seen.try_emplace(p.name, &p); !fresh) {
                error({file_, p.declared.line, p.declared.column},
                      "'" + p.name + "' is already declared (line " + std::to_string(it->second->declared.line) + ")");
                return;
            }
            if (!p.enabled) return;
            (owner == player::env ? vocabulary_.sensors : vocabulary_.robot_props).push_back(static_cast<std::uint32_t>(spec_.variables.size()));
            spec_.variables.push_back({p.name, owner, expr_type::boolean, 0, 1, {file_, p.declared.line, p.declared.column}});
        };
        for (const proposition& p : propositions_)
            if (p.list == "Sensors") declare(p, player::env);
        for (const proposition& p : propositions_)
            if (p.list != "Sensors") declare(p, player::sys);
        std::string name = "location";
        while (seen.count(name)) name += "_";
        const workspace& map = *result_.workspace;
        vocabulary_.location_variable = static_cast<std::uint32_t>(spec_.variables.size());
        result_.location_variable = vocabulary_.location_variable;
        spec_.variables.push_back({name, player::sys, expr_type::integer, 0,
                                   static_cast<std::int64_t>(map.locations.size()) - 1, {file_, 0, 0}});
        for (std::uint32_t r = 0; r < map.regions.size(); ++r)
            if (!map.regions[r].boundary && !map.regions[r].obstacle)
                vocabulary_.regions.push_back({map.regions[r].name, map.locations_of(r)});
    }

    // A sentence that fails because it names a disabled proposition says so.
    void explain_disabled(std::vector<diagnostic>& errors, const std::vector<spec_sentence_line>& lines) const {
        for (diagnostic& d : errors)
            for (const spec_sentence_line& l : lines) {
                if (l.line.line != d.where.line) continue;
                for (const proposition& p : propositions_)
                    if (!p.enabled && contains_word(l.line.text, p.name))
                        d.message = "cannot read \"" + l.line.text + "\": '" + p.name + "' is disabled in this spec (" +
                                    p.list + ", line " + std::to_string(p.declared.line) + ": '" + p.declared.text +
                                    "'); enable it with ', 1' to use it";
            }
    }

    static bool contains_word(const std::string& text, const std::string& word) {
        auto is_word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
        for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
            const bool left = at == 0 || !is_word(text[at - 1]);
            const bool right = at + word.size() == text.size() || !is_word(text[at + word.size()]);
            if (left && right) return true;
        }
        return false;
    }

    // Each conjunct must respect the GR(1) section rules (e.g. no next robot value in an
    // environment safety); the grammar should never produce such a conjunct, so this is a guard.
    void check_sections() {
        for (section sec : all_sections)
            for (const conjunct& c : spec_[sec]) {
                std::vector<expr_id> stack = {c.formula};
                while (!stack.empty()) {
                    const expr_node& n = spec_.exprs[stack.back()];
                    stack.pop_back();
                    if (n.op == expr_op::variable && !section_allows(sec, spec_.variables[n.var].owner, n.next)) {
                        error(c.where, "'" + c.text + "' puts " + (n.next ? "the next value of " : "") + "'" +
                                           spec_.variables[n.var].name + "' into " + std::string(section_name(sec)) +
                                           ", which may mention " + std::string(section_allows_description(sec)));
                        break;
                    }
                    if (n.op != expr_op::constant && n.op != expr_op::variable) {
                        stack.push_back(n.lhs);
                        if (n.op != expr_op::negation) stack.push_back(n.rhs);
                    }
                }
            }
    }

    static std::vector<std::vector<std::uint32_t>> neighbours_of(const workspace& map) {
        std::vector<std::vector<std::uint32_t>> out(map.locations.size());
        for (const auto& [a, b] : map.adjacent) {
            out[a].push_back(b);
            out[b].push_back(a);
        }
        for (auto& n : out) std::sort(n.begin(), n.end());
        return out;
    }

    // LTLMoP's topology (§b.6): from each location the robot stays or moves to a neighbour.
    void add_topology(const std::vector<std::vector<std::uint32_t>>& neighbours) {
        const workspace& map = *result_.workspace;
        const std::uint32_t var = vocabulary_.location_variable;
        const source_location where{map_file_, 0, 0};
        for (std::uint32_t k = 0; k < neighbours.size(); ++k) {
            std::vector<std::uint32_t> reachable = neighbours[k];
            reachable.push_back(k);
            std::string text = "topology: from " + map.location_label(k) + " stay";
            for (std::uint32_t j : neighbours[k]) text += (j == neighbours[k].front() ? " or move to " : ", ") + map.location_label(j);
            spec_[section::sys_trans].push_back(
                {spec_.exprs.implication(at_location(spec_, var, k, false), at_any_location(spec_, var, reachable, true)), where, text});
        }
    }

    const sectioned_text& text_;
    std::string file_;
    std::string map_file_;  ///< the region file, as found from the spec's folder
    parse_result result_;
    spec spec_;
    english_vocabulary vocabulary_;
    std::vector<proposition> propositions_;
};

}  // namespace

parse_result parse_ltlmop(std::string_view text, std::string file) {
    sectioned_text_result sections = read_sectioned_text(text, file);
    if (!sections.text) {
        parse_result r;
        r.errors.push_back(*sections.error);
        return r;
    }
    parse_result r = spec_reader(*sections.text, std::move(file)).read();
    for (diagnostic& w : r.warnings) w.level = diagnostic::severity::warning;
    return r;
}

}  // namespace gr1x::detail
