#include "commands.hpp"
#include "serve.hpp"

#include <fmt/core.h>

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

namespace gr1x::cli {

void add_serve_subcommand(CLI::App& app, std::function<int()>& run, std::function<int(const serve_options&)> body) {
    auto o = std::make_shared<serve_options>();
    CLI::App* cmd = app.add_subcommand("serve", "play the game of 'gr1x play' in a browser, on the region map when the spec has one");
    o->add_game_options(*cmd);
    o->add_on_the_fly(*cmd, "play against the machine of check --on-the-fly's local solution");
    cmd->add_option("--host", o->host, "address to listen on")->capture_default_str();
    cmd->add_option("--port", o->port, "port to listen on; 0 picks a free one (the URL is printed)")
        ->capture_default_str()
        ->check(CLI::Range(0, 65535));
    cmd->add_option("--max-sessions", o->max_sessions, "sessions open at once; more are refused with HTTP 503")
        ->capture_default_str()
        ->check(CLI::Range(1, 100000));
    cmd->callback([o, body, &run] { run = [o, body] { return body(*o); }; });
}

void add_serve_command(CLI::App& app, std::function<int()>& run, char** argv) {
    // The options are checked here; the same command line then goes to gr1x-serve.
    add_serve_subcommand(app, run, [argv](const serve_options&) -> int {
        std::error_code error;
        const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
        const std::string helper = (error ? std::filesystem::path(argv[0]) : self).parent_path() / "gr1x-serve";
        std::vector<char*> args{const_cast<char*>(helper.c_str())};
        for (char** a = argv + 1; *a; ++a) args.push_back(*a);
        args.push_back(nullptr);
        execv(helper.c_str(), args.data());
        throw failure{exit_internal, fmt::format("gr1x: error: cannot run {} ({}); gr1x serve needs it installed beside gr1x",
                                                 helper, std::strerror(errno))};
    });
}

}  // namespace gr1x::cli
