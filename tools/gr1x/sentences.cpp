#include "sentences.hpp"

#include <set>
#include <utility>

namespace gr1x::cli {

std::vector<sentence> sentences_of(const spec& s, const std::vector<conjunct_ref>& refs) {
    std::vector<sentence> out;
    std::set<std::pair<std::string, std::uint32_t>> seen;
    for (const conjunct_ref& r : refs) {
        const conjunct& c = s[r.in][r.index];
        const bool topology = c.where.line == 0 && c.text.starts_with("topology:");
        if (!seen.insert({c.where.file, topology ? 0 : c.where.line}).second && (topology || c.where.line != 0)) continue;
        out.push_back({c.where.file, c.where.line, topology ? "(topology)" : c.text, c.spec_line});
    }
    return out;
}

nlohmann::ordered_json sentences_json(const std::vector<sentence>& list) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const sentence& s : list) {
        nlohmann::ordered_json j = {{"file", s.file}, {"line", s.line}, {"text", s.text}};
        if (s.spec_line) j["spec_line"] = s.spec_line;
        out.push_back(std::move(j));
    }
    return out;
}

std::string describe(const loaded_spec& l, const valuation& v, bool inputs_only) {
    std::string out;
    for (std::uint32_t var = 0; var < l.spec.variables.size() && var < v.size(); ++var) {
        const variable& x = l.spec.variables[var];
        if (inputs_only && x.owner != player::env) continue;
        std::string item;
        if (l.location_variable == var && l.workspace)
            item = "in " + l.workspace->location_label(static_cast<std::uint32_t>(v[var]));
        else if (x.type == expr_type::integer)
            item = x.name + "=" + std::to_string(v[var]);
        else if (v[var] != 0)
            item = x.name;
        if (!item.empty()) out += (out.empty() ? "" : ", ") + item;
    }
    return out.empty() ? "(nothing true)" : out;
}

}  // namespace gr1x::cli
