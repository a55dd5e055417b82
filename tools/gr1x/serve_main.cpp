// gr1x-serve: the server of `gr1x serve`, which runs this with its own command line.

#include "serve.hpp"

int main(int argc, char** argv) {
    CLI::App app{"gr1x-serve: the server of 'gr1x serve' (run it as gr1x serve SPEC ...)", "gr1x-serve"};
    app.require_subcommand(1, 1);
    std::function<int()> run;
    gr1x::cli::add_serve_subcommand(app, run, gr1x::cli::run_serve);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? gr1x::cli::exit_ok : gr1x::cli::exit_usage;
    }
    return gr1x::cli::run_command(run);
}
