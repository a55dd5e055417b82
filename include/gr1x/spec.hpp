#pragma once
/// \file
/// The specification IR shared by every front end: variables with finite domains owned by
/// the environment or the system, and the six GR(1) sections as lists of conjuncts that
/// remember where in the input they came from.

#include <gr1x/diagnostic.hpp>
#include <gr1x/expr.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gr1x {

enum class player : std::uint8_t { env, sys };

/// A Boolean (domain 0..1) or a bounded integer variable.
struct variable {
    std::string name;
    player owner = player::env;
    expr_type type = expr_type::boolean;
    std::int64_t low = 0;
    std::int64_t high = 1;
    source_location declared;

    std::uint64_t domain_size() const { return static_cast<std::uint64_t>(high - low) + 1; }
};

enum class section : std::uint8_t { env_init, sys_init, env_trans, sys_trans, env_liveness, sys_liveness };
inline constexpr std::size_t section_count = 6;
inline constexpr std::array<section, section_count> all_sections = {
    section::env_init, section::sys_init, section::env_trans, section::sys_trans, section::env_liveness,
    section::sys_liveness};

/// The slugs header name of a section without brackets, e.g. "ENV_TRANS".
std::string_view section_name(section s);

/// One line (or sentence) of a section. Init and trans sections are the conjunction of their
/// conjuncts; each liveness conjunct is one GF-goal, a predicate over a step.
struct conjunct {
    expr_id formula = 0;
    source_location where;
    std::string text;  ///< the source text it was read from, trimmed
    /// For LTLMoP specs: the sentence's line counted from the first line after `Spec:`, as
    /// LTLMoP numbers sentences; 0 otherwise.
    std::uint32_t spec_line = 0;
};

struct spec {
    std::vector<variable> variables;  ///< declaration order
    expr_store exprs;
    std::array<std::vector<conjunct>, section_count> sections;

    std::vector<conjunct>& operator[](section s) { return sections[static_cast<std::size_t>(s)]; }
    const std::vector<conjunct>& operator[](section s) const { return sections[static_cast<std::size_t>(s)]; }

    std::optional<std::uint32_t> find_variable(std::string_view name) const;
    /// Names of the variables owned by `p`, in declaration order.
    std::vector<std::string> names_of(player p) const;
};

}  // namespace gr1x
