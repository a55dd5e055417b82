#pragma once
// Shared machinery of the line-oriented slugs front ends: splitting into lines, the
// section structure, variable bookkeeping and the per-section variable rules.

#include <gr1x/parse.hpp>
#include <gr1x/spec.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace gr1x::detail {

/// Which variables each section may mention (slugs.md §1.4), and that rule in words.
bool section_allows(section in, player owner, bool next);
std::string_view section_allows_description(section in);

/// One input line, trimmed; `column` is the 1-based column of the first kept character.
struct source_line {
    std::string_view text;
    std::uint32_t number = 0;
    std::uint32_t column = 1;
};

std::vector<source_line> split_lines(std::string_view text);

/// Raised inside a front end to abandon the current line; caught per line and turned into a
/// diagnostic, never leaves the parser.
struct line_error {
    std::uint32_t column;
    std::string message;
};

/// The spec under construction plus what the front ends need to fill it.
class spec_builder {
public:
    explicit spec_builder(std::string file) : file_(std::move(file)) {}

    expr_store& exprs() { return spec_.exprs; }
    const gr1x::spec& spec() const { return spec_; }

    void error(std::uint32_t line, std::uint32_t column, std::string message);
    void declare(variable v);
    /// The variable called `name`, or a line_error at `column` when it is unknown or may not
    /// appear (with `next` as given) in section `in`.
    std::uint32_t reference(std::string_view name, bool next, section in, std::uint32_t column) const;
    void add(section in, expr_id formula, const source_line& line);
    parse_result finish();

    source_location at(std::uint32_t line, std::uint32_t column) const { return {file_, line, column}; }

private:
    std::string file_;
    gr1x::spec spec_;
    std::vector<diagnostic> errors_;
    std::unordered_map<std::string, std::uint32_t> names_;
};

/// What a front end plugs into the common section reader.
struct front_end {
    /// Declares the variable on `line` in an [INPUT] (env) or [OUTPUT] (sys) section.
    std::function<void(player owner, const source_line& line)> declare;
    /// Parses one formula line of a property section.
    std::function<expr_id(section in, const source_line& line)> formula;
    /// Section headers that slugs knows for special options but this front end does not handle.
    std::vector<std::string_view> unsupported_headers;
};

/// Reads the slugs section structure: declarations first (sections may come in any order),
/// then every formula line. Errors in one line do not stop the others.
void read_sections(std::string_view text, spec_builder& builder, const front_end& fe);

}  // namespace gr1x::detail
