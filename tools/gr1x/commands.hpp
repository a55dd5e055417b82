#pragma once
// The subcommands of the gr1x tool; each registers itself on the application and, when the
// command line selects it, stores the function that runs it.

#include <CLI/CLI.hpp>

#include <functional>

namespace gr1x::cli {

void add_check_command(CLI::App& app, std::function<int()>& run);
void add_machine_commands(CLI::App& app, std::function<int()>& run);
void add_convert_command(CLI::App& app, std::function<int()>& run);
void add_analyze_command(CLI::App& app, std::function<int()>& run);
void add_generate_command(CLI::App& app, std::function<int()>& run);
void add_play_command(CLI::App& app, std::function<int()>& run);
/// `gr1x serve`: runs the helper gr1x-serve with the same command line (`argv` of main).
void add_serve_command(CLI::App& app, std::function<int()>& run, char** argv);

}  // namespace gr1x::cli
