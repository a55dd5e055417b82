// gr1x convert: a spec in slugs' formats, so that slugs and gr1x can run on the same file
// (CONTRACT §3). LTLMoP specs keep LTLMoP's region bit encoding in slugsin.

#include "commands.hpp"
#include "common.hpp"

#include <gr1x/error.hpp>
#include <gr1x/spec_writer.hpp>

#include <fmt/core.h>

namespace gr1x::cli {
namespace {

struct convert_options : common_options {
    std::string to;
};

// The header comment: where the spec came from, and which location each code stands for.
std::vector<std::string> header_of(const convert_options& o, const loaded_spec& loaded, input_format to) {
    std::vector<std::string> header = {fmt::format("{} of {}, written by gr1x convert", format_name(to), o.spec_path)};
    if (!loaded.workspace) return header;
    const workspace& map = *loaded.workspace;
    const variable& location = loaded.spec.variables[*loaded.location_variable];
    header.push_back(fmt::format("the robot's location '{}' ({}):", location.name,
                                 to == input_format::slugsin ? "LTLMoP's region bits bit0..., most significant first"
                                                             : "an integer"));
    for (std::uint32_t k = 0; k < map.locations.size(); ++k) {
        std::string regions;
        for (std::uint32_t r : map.locations[k].regions) regions += (regions.empty() ? "" : ", ") + map.regions[r].name;
        header.push_back(fmt::format("  {} = {}: {}", location.name, k, regions.empty() ? "free space" : regions) +
                         " (" + map.locations[k].name + ")");
    }
    return header;
}

int run_convert(const convert_options& o) {
    const loaded_spec loaded = load_spec(o);
    const input_format to = *format_from_name(o.to);
    spec_write_options options{.region_variable = loaded.location_variable, .header = header_of(o, loaded, to)};
    std::string text;
    try {
        text = write_spec(loaded.spec, to, options);
    } catch (const usage_error& e) {  // something the target format cannot express
        throw failure{exit_usage, fmt::format("gr1x: error: cannot write {} as {}: {}", o.spec_path, o.to, e.what())};
    }
    write_output(o, text);
    return exit_ok;
}

}  // namespace

void add_convert_command(CLI::App& app, std::function<int()>& run) {
    auto o = std::make_shared<convert_options>();
    CLI::App* cmd = app.add_subcommand("convert", "write the spec as slugsin, structuredslugs or spc (gr1c); exit code 0");
    add_spec_options(*cmd, o->spec_path, o->format);
    cmd->add_option("--to", o->to, "the format to write (slugsin: integers as bits; an LTLMoP location in LTLMoP's "
                                   "region bit encoding)")
        ->required()
        ->check(CLI::IsMember({"slugsin", "structuredslugs", "spc"}));
    cmd->add_option("-o,--output", o->output, "write the spec to this file (atomically) instead of stdout");
    cmd->add_flag("-q,--quiet", o->quiet, "print no warnings");
    cmd->callback([o, &run] { run = [o] { return run_convert(*o); }; });
}

}  // namespace gr1x::cli
