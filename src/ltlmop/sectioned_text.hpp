#pragma once
// LTLMoP's "sectioned text" files (.spec, .regions; reference/ltlmop.md §a.1): `=== TITLE ===`
// section titles, `Word:` headers (optionally followed by a `# comment`), and data lines.
// Data lines are trimmed; `#` comment lines and blank lines are dropped except under the
// `Spec` header, where they are kept because sentence numbers count them.

#include <gr1x/diagnostic.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gr1x::detail {

struct text_line {
    std::uint32_t line = 0;    ///< in the file, from 1
    std::uint32_t column = 0;  ///< of the first character of `text`, from 1
    std::string text;          ///< trimmed (also of a trailing '\r')
};

struct text_header {
    std::string name;
    std::uint32_t line = 0;
    std::vector<text_line> data;  ///< trailing blank lines removed
};

struct text_section {
    std::string title;  ///< "" for the data before the first title
    std::vector<text_header> headers;
};

struct sectioned_text {
    std::vector<text_section> sections;

    /// The header `name` in the section titled `title` (any section when `title` is empty).
    const text_header* find(std::string_view title, std::string_view name) const;
};

/// Reads a sectioned text file; the error names the line of data that comes before any header,
/// or line 1 when the file has no header at all.
struct sectioned_text_result {
    std::optional<sectioned_text> text;
    std::optional<diagnostic> error;
};
sectioned_text_result read_sectioned_text(std::string_view text, const std::string& file);

}  // namespace gr1x::detail
