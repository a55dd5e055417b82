#include <gr1x/diagnostic.hpp>
#include <gr1x/spec.hpp>

namespace gr1x {

std::string to_string(const diagnostic& d) {
    const std::string kind = d.level == diagnostic::severity::error ? "error: " : "warning: ";
    // Problems with the file as a whole (it cannot be read) have no line to point at.
    if (d.where.line == 0) return d.where.file + ": " + kind + d.message;
    return d.where.file + ":" + std::to_string(d.where.line) + ":" + std::to_string(d.where.column) + ": " + kind +
           d.message;
}

std::string_view section_name(section s) {
    switch (s) {
        case section::env_init: return "ENV_INIT";
        case section::sys_init: return "SYS_INIT";
        case section::env_trans: return "ENV_TRANS";
        case section::sys_trans: return "SYS_TRANS";
        case section::env_liveness: return "ENV_LIVENESS";
        case section::sys_liveness: return "SYS_LIVENESS";
    }
    return "?";
}

std::optional<std::uint32_t> spec::find_variable(std::string_view name) const {
    for (std::uint32_t v = 0; v < variables.size(); ++v)
        if (variables[v].name == name) return v;
    return std::nullopt;
}

std::vector<std::string> spec::names_of(player p) const {
    std::vector<std::string> names;
    for (const variable& v : variables)
        if (v.owner == p) names.push_back(v.name);
    return names;
}

}  // namespace gr1x
