#pragma once
/// \file
/// Front ends: read a specification file into the IR. Parsers never print and never throw
/// on bad input; they return every diagnostic they found instead.

#include <gr1x/diagnostic.hpp>
#include <gr1x/solve.hpp>
#include <gr1x/spec.hpp>
#include <gr1x/workspace.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gr1x {

/// slugs' two formats, LTLMoP's .spec files (structured English or LTL over a region map),
/// and gr1c's .spc.
enum class input_format { slugsin, structuredslugs, ltlmop, spc };

/// The format's command-line name ("slugsin", ...).
std::string_view format_name(input_format f);
/// Looks a format up by its command-line name.
std::optional<input_format> format_from_name(std::string_view name);
/// Chooses the format from a file name's extension, as CONTRACT §1 lists them.
std::optional<input_format> format_from_path(std::string_view path);

struct parse_result {
    std::optional<gr1x::spec> spec;  ///< present exactly when `errors` is empty
    std::vector<diagnostic> errors;
    std::vector<diagnostic> warnings;  ///< also when the spec was read
    /// ltlmop only: the decomposed region map, and the sys integer variable that holds the
    /// robot's location (an index into workspace->locations).
    std::optional<gr1x::workspace> workspace;
    std::optional<std::uint32_t> location_variable;
};

/// The initial-state semantics the format's own tools use (CONTRACT §2): `all` for ltlmop,
/// `ae` for the slugs formats.
init_mode default_init(input_format f);

/// Parses `text` as if read from `file_name` (used in diagnostics and source locations; an
/// ltlmop spec's RegionFile is looked up relative to the folder of `file_name`).
parse_result parse_string(std::string_view text, input_format format, std::string file_name);

/// Reads and parses a file; an unreadable file is reported as a diagnostic at line 0.
parse_result parse_file(const std::string& path, input_format format);

}  // namespace gr1x
