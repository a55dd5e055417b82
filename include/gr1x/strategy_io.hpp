#pragma once
/// \file
/// Writing strategies and counterstrategies in the formats the peers' users read, and reading
/// back gr1x's own JSON.
///
/// Strategy formats: `json` (gr1x's own, see the README), `aut` (JTLV/LTLMoP/slugs text),
/// `slugs-json` (slugs' --jsonOutput, integers as slugs' bits), `gr1c-json` (gr1c's JSON,
/// version 1), `dot` (Graphviz). Counterstrategy formats: `json`, `aut` (LTLMoP's), `dot`.

#include <gr1x/spec.hpp>
#include <gr1x/strategy.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace gr1x {

enum class machine_format { json, aut, slugs_json, gr1c_json, dot };

std::optional<machine_format> machine_format_from_name(std::string_view name);
std::string_view machine_format_name(machine_format f);

/// The formats each kind of machine can be written in.
const std::vector<machine_format>& strategy_formats();
const std::vector<machine_format>& counterstrategy_formats();

/// Throws usage_error for a format the machine has no writer for.
std::string write(const strategy& m, machine_format f);
std::string write(const counterstrategy& m, machine_format f);

/// A machine read back from gr1x's JSON, or why it could not be read. The variables must be
/// those of `s` (names, owners, domains).
struct machine_file {
    std::variant<std::monostate, strategy, counterstrategy> machine;
    std::string error;
    bool syntax_error = false;  ///< the text is not JSON at all
};
machine_file read_machine_json(std::string_view text, const spec& s);

}  // namespace gr1x
