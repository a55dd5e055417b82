// gr1x generate: a member of a scalable benchmark family, in any format gr1x writes. One
// subcommand per family, its options generated from the family's parameter table, so that
// --help is always true.

#include "commands.hpp"
#include "common.hpp"

#include <gr1x/generate.hpp>
#include <gr1x/spec_writer.hpp>

#include <fmt/core.h>

#include <filesystem>
#include <map>
#include <memory>
#include <vector>

namespace gr1x::cli {
namespace {

struct generate_options : common_options {
    const family_info* family = nullptr;
    std::map<std::string, std::int64_t> values;
    std::string to = "structuredslugs";
};

std::string describe(const family_parameter& p) {
    if (p.flag) return fmt::format("[--{}]", p.name);
    return fmt::format("--{} N ({}..{}, default {})", p.name, p.min, p.max, p.default_value);
}

// The parameters as a command line, for the header of the files written.
std::string command_line(const generate_options& o) {
    std::string line = "gr1x generate " + o.family->name;
    for (const family_parameter& p : o.family->parameters) {
        const std::int64_t v = o.values.at(p.name);
        if (!p.flag) line += fmt::format(" --{} {}", p.name, v);
        else if (v) line += " --" + p.name;
    }
    return line;
}

int run_generate(const generate_options& o) {
    // An LTLMoP map goes beside the .spec under the same stem, and the .spec names it relatively.
    std::filesystem::path regions = "map.regions";
    if (o.to == "ltlmop") {
        if (o.output.empty())
            throw failure{exit_usage, "gr1x: error: --to ltlmop writes two files (X.spec and X.regions): give -o X.spec"};
        regions = std::filesystem::path(o.output).replace_extension(".regions");
        if (regions == std::filesystem::path(o.output))
            throw failure{exit_usage, "gr1x: error: -o names the .spec file; its map is written beside it as .regions"};
    }
    generated_spec g;
    try {
        g = generate(o.family->name, o.values, regions.filename().string());
    } catch (const usage_error& e) {
        throw failure{exit_usage, fmt::format("gr1x: error: {}", e.what())};
    }
    if (o.to == "structuredslugs") {
        write_output(o, g.structuredslugs);
    } else if (o.to == "ltlmop") {
        write_output(o, *g.ltlmop_spec);
        generate_options map = o;
        map.output = regions.string();
        write_output(map, *g.ltlmop_regions);
    } else {
        // Every other format is read back from the structuredslugs text by gr1x's own parser.
        parse_result parsed = parse_string(g.structuredslugs, input_format::structuredslugs, o.family->name + ".structuredslugs");
        if (!parsed.spec)
            throw failure{exit_internal, "gr1x: internal error: the generated spec does not parse: " +
                                             to_string(parsed.errors.front())};
        const spec_write_options options{.header = {command_line(o) + " (" + o.to + ")"}};
        write_output(o, write_spec(*parsed.spec, *format_from_name(o.to), options));
    }
    return exit_ok;
}

}  // namespace

void add_generate_command(CLI::App& app, std::function<int()>& run) {
    CLI::App* cmd = app.add_subcommand("generate", "write a member of a scalable benchmark family; exit code 0");
    // Without a known family the command names the families instead of CLI11's bare "a
    // subcommand is required".
    cmd->require_subcommand(0, 1);
    cmd->callback([cmd, &run] {
        const std::vector<std::string> extras = cmd->remaining();
        const bool chosen = !cmd->get_subcommands().empty();
        if (chosen && extras.empty()) return;
        std::string names;
        for (const family_info& f : families()) names += (names.empty() ? "" : ", ") + f.name;
        const std::string message =
            chosen          ? fmt::format("gr1x: error: unexpected argument '{}'", extras.front())
            : extras.empty() ? "gr1x: error: name a family: " + names
                             : fmt::format("gr1x: error: unknown family '{}'; the families are {}", extras.front(), names);
        run = [message]() -> int { throw failure{exit_usage, message}; };
    });
    std::string footer = "Families and their parameters ('gr1x generate FAMILY --help' for more):";
    for (const family_info& f : families()) {
        footer += fmt::format("\n  {}{}", f.name, f.robot ? " (robot: also --to ltlmop)" : "");
        for (const family_parameter& p : f.parameters) footer += " " + describe(p);
    }
    cmd->footer(footer);
    for (const family_info& f : families()) {
        auto o = std::make_shared<generate_options>();
        o->family = &f;
        CLI::App* sub = cmd->add_subcommand(f.name, f.help);
        for (const family_parameter& p : f.parameters) {
            std::int64_t& value = o->values[p.name];  // std::map keeps the reference valid
            value = p.default_value;
            if (p.flag) {
                sub->add_flag_callback("--" + p.name, [&value] { value = 1; }, p.help);
            } else {
                sub->add_option("--" + p.name, value, p.help)
                    ->default_val(p.default_value)
                    ->check(CLI::Range(p.min, p.max));
            }
        }
        std::vector<std::string> formats = {"structuredslugs", "slugsin", "spc"};
        if (f.robot) formats.push_back("ltlmop");
        sub->add_option("--to", o->to, f.robot ? "the format to write; ltlmop writes X.spec and X.regions (needs -o X.spec)"
                                               : "the format to write")
            ->default_val("structuredslugs")
            ->check(CLI::IsMember(formats));
        sub->add_option("-o,--output", o->output, "write to this file (atomically) instead of stdout");
        sub->callback([o, &run] { run = [o] { return run_generate(*o); }; });
    }
    cmd->allow_extras();  // after the families, which would inherit it
}

}  // namespace gr1x::cli
