#pragma once
// Entry points of the front ends, and the slugsin prefix-formula parser that the
// structuredslugs front end reuses for lines written in slugsin syntax.

#include "parse/line_reader.hpp"

#include <string>
#include <string_view>

namespace gr1x::detail {

parse_result parse_slugsin(std::string_view text, std::string file);
parse_result parse_structuredslugs(std::string_view text, std::string file);
parse_result parse_ltlmop(std::string_view text, std::string file);
parse_result parse_spc(std::string_view text, std::string file);

/// Parses `line` as one slugsin prefix formula (slugs.md §1.3). Throws line_error.
expr_id parse_prefix_formula(const source_line& line, section in, spec_builder& builder);

/// Whether structuredslugs reads `name` as a variable's name (what convert may write there).
bool is_structuredslugs_name(std::string_view name);

/// Whether `line` is meant as a slugsin prefix formula over the spec's Boolean variables:
/// the test slugs' structured compiler applies before it tries the infix grammar.
bool looks_like_prefix_formula(std::string_view line, const spec& s);

}  // namespace gr1x::detail
