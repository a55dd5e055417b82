// The gr1x command-line tool: a thin layer over the library (parse, compile, solve, report).

#include "commands.hpp"
#include "common.hpp"

#include <algorithm>
#include <functional>
#include <iterator>
#include <string_view>
#include <vector>

int main(int argc, char** argv) {
    CLI::App app{"gr1x: explicit-state GR(1) synthesis for robot specifications", "gr1x"};
    app.require_subcommand(1, 1);
    app.footer(
        "Exit codes: 10 realizable (analyze: synthesizable), 20 unrealizable, 0 success without a verdict (convert, generate; verify: correct), 1 bad input "
        "(FILE:LINE:COL: error: ...), 2 bad usage, 3 resource limit reached, 4 internal error, 5 verify: incorrect.\n"
        "Run 'gr1x COMMAND --help' for the options of a command.");
    std::function<int()> run;
    // The commands in groups, by the names each group registers. When the command line starts
    // with one of them, only its group is registered: building every command's options costs
    // about 0.5 ms, a tenth of a small spec's whole run. Otherwise all are, for the top-level
    // --help and errors.
    const struct {
        std::vector<std::string_view> names;
        std::function<void()> add;
    } groups[] = {
        {{"check"}, [&] { gr1x::cli::add_check_command(app, run); }},
        {{"synth", "counter", "verify"}, [&] { gr1x::cli::add_machine_commands(app, run); }},
        {{"analyze"}, [&] { gr1x::cli::add_analyze_command(app, run); }},
        {{"convert"}, [&] { gr1x::cli::add_convert_command(app, run); }},
        {{"generate"}, [&] { gr1x::cli::add_generate_command(app, run); }},
        {{"play"}, [&] { gr1x::cli::add_play_command(app, run); }},
        {{"serve"}, [&] { gr1x::cli::add_serve_command(app, run, argv); }},
    };
    const std::string_view first = argc > 1 ? argv[1] : "";
    const auto named = std::find_if(std::begin(groups), std::end(groups),
                                    [&](const auto& group) { return std::ranges::find(group.names, first) != group.names.end(); });
    if (named != std::end(groups)) {
        named->add();
    } else {
        for (const auto& group : groups) group.add();
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? gr1x::cli::exit_ok : gr1x::cli::exit_usage;
    }
    return gr1x::cli::run_command(run);
}
