#include "parse/front_ends.hpp"

#include <gr1x/error.hpp>
#include <gr1x/parse.hpp>

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace gr1x {
namespace {

struct format_entry {
    input_format format;
    std::string_view name;
    std::string_view extension;
};
constexpr std::array<format_entry, 4> formats = {{
    {input_format::slugsin, "slugsin", ".slugsin"},
    {input_format::structuredslugs, "structuredslugs", ".structuredslugs"},
    {input_format::ltlmop, "ltlmop", ".spec"},
    {input_format::spc, "spc", ".spc"},
}};

parse_result file_error(const std::string& path, std::string message) {
    parse_result r;
    r.errors.push_back(diagnostic{source_location{path, 0, 0}, std::move(message)});
    return r;
}

}  // namespace

std::string_view format_name(input_format f) {
    for (const format_entry& e : formats)
        if (e.format == f) return e.name;
    return "?";
}

init_mode default_init(input_format f) { return f == input_format::ltlmop ? init_mode::all : init_mode::ae; }

std::optional<input_format> format_from_name(std::string_view name) {
    for (const format_entry& e : formats)
        if (e.name == name) return e.format;
    return std::nullopt;
}

std::optional<input_format> format_from_path(std::string_view path) {
    for (const format_entry& e : formats)
        if (path.size() >= e.extension.size() && path.substr(path.size() - e.extension.size()) == e.extension)
            return e.format;
    return std::nullopt;
}

parse_result parse_string(std::string_view text, input_format format, std::string file_name) {
    if (text.find('\0') != std::string_view::npos) {
        parse_result r;
        r.errors.push_back(diagnostic{source_location{file_name, 1, 1}, "the file contains NUL bytes; it is not a text specification"});
        return r;
    }
    switch (format) {
        case input_format::slugsin: return detail::parse_slugsin(text, std::move(file_name));
        case input_format::structuredslugs: return detail::parse_structuredslugs(text, std::move(file_name));
        case input_format::ltlmop: return detail::parse_ltlmop(text, std::move(file_name));
        case input_format::spc: return detail::parse_spc(text, std::move(file_name));
    }
    throw usage_error("unknown input format");
}

parse_result parse_file(const std::string& path, input_format format) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return file_error(path, "this is a directory, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) return file_error(path, std::string("cannot read the file: ") + std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) return file_error(path, "reading the file failed");
    return parse_string(text.str(), format, path);
}

}  // namespace gr1x
