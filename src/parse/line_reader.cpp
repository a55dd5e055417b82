#include "parse/line_reader.hpp"

#include <algorithm>
#include <array>
#include <tuple>

namespace gr1x::detail {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

struct header {
    std::string_view name;
    std::optional<section> property;  // empty for variable sections
    player owner;
};

constexpr std::array<header, 8> headers = {{
    {"[INPUT]", std::nullopt, player::env},
    {"[OUTPUT]", std::nullopt, player::sys},
    {"[ENV_INIT]", section::env_init, player::env},
    {"[SYS_INIT]", section::sys_init, player::sys},
    {"[ENV_TRANS]", section::env_trans, player::env},
    {"[SYS_TRANS]", section::sys_trans, player::sys},
    {"[ENV_LIVENESS]", section::env_liveness, player::env},
    {"[SYS_LIVENESS]", section::sys_liveness, player::sys},
}};

}  // namespace

bool section_allows(section in, player owner, bool next) {
    switch (in) {
        case section::env_init: return owner == player::env && !next;
        case section::sys_init: return !next;
        case section::env_trans: return owner == player::env || !next;
        default: return true;
    }
}

std::string_view section_allows_description(section in) {
    switch (in) {
        case section::env_init: return "only current inputs";
        case section::sys_init: return "only current inputs and outputs";
        case section::env_trans: return "current inputs and outputs and next inputs";
        default: return "any variable";
    }
}

std::vector<source_line> split_lines(std::string_view text) {
    std::vector<source_line> lines;
    std::uint32_t number = 0;
    std::size_t pos = 0;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        std::string_view raw = text.substr(pos, end - pos);
        ++number;
        std::size_t first = 0;
        while (first < raw.size() && is_blank(raw[first])) ++first;
        std::size_t last = raw.size();
        while (last > first && is_blank(raw[last - 1])) --last;
        lines.push_back({raw.substr(first, last - first), number, static_cast<std::uint32_t>(first + 1)});
        pos = end + 1;
    }
    return lines;
}

void spec_builder::error(std::uint32_t line, std::uint32_t column, std::string message) {
    errors_.push_back({at(line, column), std::move(message)});
}

void spec_builder::declare(variable v) {
    auto [it, inserted] = names_.try_emplace(v.name, static_cast<std::uint32_t>(spec_.variables.size()));
    if (!inserted) {
        const variable& first = spec_.variables[it->second];
        error(v.declared.line, v.declared.column,
              "duplicate variable '" + v.name + "' (first declared at line " + std::to_string(first.declared.line) + ")");
        return;
    }
    spec_.variables.push_back(std::move(v));
}

std::uint32_t spec_builder::reference(std::string_view name, bool next, section in, std::uint32_t column) const {
    auto it = names_.find(std::string(name));
    std::string shown = std::string(name) + (next ? "'" : "");
    if (it == names_.end()) throw line_error{column, "unknown variable '" + std::string(name) + "'"};
    const variable& v = spec_.variables[it->second];
    if (!section_allows(in, v.owner, next))
        throw line_error{column, std::string(next ? "next " : "") + (v.owner == player::env ? "input" : "output") +
                                     " '" + shown + "' is not allowed in [" + std::string(section_name(in)) +
                                     "], which may mention " + std::string(section_allows_description(in))};
    return it->second;
}

void spec_builder::add(section in, expr_id formula, const source_line& line) {
    spec_[in].push_back({formula, at(line.number, line.column), std::string(line.text)});
}

parse_result spec_builder::finish() {
    parse_result r;
    std::stable_sort(errors_.begin(), errors_.end(), [](const diagnostic& a, const diagnostic& b) {
        return std::tie(a.where.line, a.where.column) < std::tie(b.where.line, b.where.column);
    });
    r.errors = std::move(errors_);
    if (r.errors.empty()) r.spec = std::move(spec_);
    return r;
}

void read_sections(std::string_view text, spec_builder& builder, const front_end& fe) {
    const std::vector<source_line> lines = split_lines(text);
    struct formula_line {
        section in;
        const source_line* line;
    };
    std::vector<formula_line> formulas;
    const header* current = nullptr;
    bool skipping = false;  // inside a section already reported as unknown
    bool any_content = false;
    for (const source_line& line : lines) {
        if (line.text.empty() || line.text.front() == '#') continue;
        any_content = true;
        if (line.text.front() == '[') {
            auto h = std::find_if(headers.begin(), headers.end(), [&](const header& c) { return c.name == line.text; });
            skipping = h == headers.end();
            if (h != headers.end()) {
                current = &*h;
            } else {
                bool special = std::find(fe.unsupported_headers.begin(), fe.unsupported_headers.end(), line.text) !=
                               fe.unsupported_headers.end();
                builder.error(line.number, line.column,
                              special ? "section " + std::string(line.text) +
                                            " belongs to a special slugs option and is not supported"
                                      : "unknown section header '" + std::string(line.text) + "'");
                current = nullptr;
            }
            continue;
        }
        if (current == nullptr) {
            if (!skipping) builder.error(line.number, line.column, "this line comes before the first section header");
            continue;
        }
        if (current->property) {
            formulas.push_back({*current->property, &line});
        } else {
            try {
                fe.declare(current->owner, line);
            } catch (const line_error& e) {
                builder.error(line.number, e.column, e.message);
            }
        }
    }
    if (!any_content) builder.error(1, 1, "the file is empty: expected slugs sections such as [INPUT]");
    for (const formula_line& f : formulas) {
        try {
            builder.add(f.in, fe.formula(f.in, *f.line), *f.line);
        } catch (const line_error& e) {
            builder.error(f.line->number, e.column, e.message);
        }
    }
}

}  // namespace gr1x::detail
