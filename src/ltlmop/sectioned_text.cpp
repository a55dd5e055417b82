#include "ltlmop/sectioned_text.hpp"

#include <cctype>

namespace gr1x::detail {
namespace {

bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::string_view trim(std::string_view s, std::uint32_t& offset) {
    offset = 0;
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1), ++offset;
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

// `=== TITLE ===`: one or more '=', a title, one or more '='.
std::optional<std::string> section_title(std::string_view line) {
    std::uint32_t offset = 0;
    std::string_view s = trim(line, offset);
    if (s.size() < 2 || s.front() != '=' || s.back() != '=') return std::nullopt;
    while (!s.empty() && s.front() == '=') s.remove_prefix(1);
    while (!s.empty() && s.back() == '=') s.remove_suffix(1);
    std::string_view title = trim(s, offset);
    if (title.empty()) return std::nullopt;
    return std::string(title);
}

// `Word:` at column 1, followed by nothing but spaces and an optional `# comment`.
std::optional<std::string> header_name(std::string_view line) {
    std::size_t n = 0;
    while (n < line.size() && is_word_char(line[n])) ++n;
    if (n == 0 || n >= line.size() || line[n] != ':') return std::nullopt;
    std::uint32_t offset = 0;
    const std::string_view rest = trim(line.substr(n + 1), offset);
    if (!rest.empty() && rest.front() != '#') return std::nullopt;
    return std::string(line.substr(0, n));
}

}  // namespace

const text_header* sectioned_text::find(std::string_view title, std::string_view name) const {
    for (const text_section& s : sections)
        if (title.empty() || s.title == title)
            for (const text_header& h : s.headers)
                if (h.name == name) return &h;
    return nullptr;
}

sectioned_text_result read_sectioned_text(std::string_view text, const std::string& file) {
    sectioned_text out;
    out.sections.push_back({});
    std::uint32_t number = 0;
    bool any_header = false;
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        std::string_view line = text.substr(0, end);
        text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
        ++number;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (auto title = section_title(line)) {
            out.sections.push_back({*title, {}});
            continue;
        }
        if (auto name = header_name(line)) {
            out.sections.back().headers.push_back({*name, number, {}});
            any_header = true;
            continue;
        }
        std::uint32_t offset = 0;
        const std::string_view data = trim(line, offset);
        std::vector<text_header>& headers = out.sections.back().headers;
        const bool in_spec = !headers.empty() && headers.back().name == "Spec";
        if (!in_spec && (data.empty() || data.front() == '#')) continue;
        if (headers.empty())
            return {std::nullopt, diagnostic{{file, number, offset + 1}, "data before the first 'Name:' header"}};
        headers.back().data.push_back({number, offset + 1, std::string(data)});
    }
    if (!any_header) return {std::nullopt, diagnostic{{file, 1, 1}, "no 'Name:' header: this is not an LTLMoP file"}};
    for (text_section& s : out.sections)
        for (text_header& h : s.headers)
            while (!h.data.empty() && h.data.back().text.empty()) h.data.pop_back();
    return {std::move(out), std::nullopt};
}

}  // namespace gr1x::detail
