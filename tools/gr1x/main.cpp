// The gr1x command-line tool: a thin layer over the library (parse, compile, solve, report).

#include "commands.hpp"
#include "common.hpp"

int main(int argc, char** argv) {
    CLI::App app{"gr1x: explicit-state GR(1) synthesis for robot specifications", "gr1x"};
    app.require_subcommand(1, 1);
    app.footer(
        "Exit codes: 10 realizable (analyze: synthesizable), 20 unrealizable, 0 success without a verdict (convert, generate; verify: correct), 1 bad input "
        "(FILE:LINE:COL: error: ...), 2 bad usage, 3 resource limit reached, 4 internal error, 5 verify: incorrect.\n"
        "Run 'gr1x COMMAND --help' for the options of a command.");
    std::function<int()> run;
    gr1x::cli::add_check_command(app, run);
    gr1x::cli::add_machine_commands(app, run);
    gr1x::cli::add_analyze_command(app, run);
    gr1x::cli::add_convert_command(app, run);
    gr1x::cli::add_generate_command(app, run);
    gr1x::cli::add_play_command(app, run);
    gr1x::cli::add_serve_command(app, run, argv);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? gr1x::cli::exit_ok : gr1x::cli::exit_usage;
    }
    return gr1x::cli::run_command(run);
}
