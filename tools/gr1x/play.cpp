// gr1x play: the interactive game in the terminal (paper §VI). Typed commands, a recorded
// script (--script FILE, echoed into a transcript) or JSON lines (--json) drive one session.

#include "commands.hpp"
#include "common.hpp"
#include "play_view.hpp"

#include <fmt/core.h>

#include <unistd.h>

#include <fstream>
#include <iostream>

namespace gr1x::cli {
namespace {

struct play_command_options : common_options {
    std::string script;
};

// JSON lines: every request line gets one reply line; the first line describes the game.
int run_json(const play_setup& setup, play_state& p, std::istream& in) {
    std::cout << json{{"ok", true}, {"game", game_json(setup)}, {"state", state_json(setup, p)}}.dump() << std::endl;
    for (std::string line; std::getline(in, line);) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        json reply;
        try {
            const json request = json::parse(line);
            reply = {{"ok", true}, {"state", handle_request(setup, p, request)}};
        } catch (const json::exception& e) {
            reply = {{"ok", false}, {"status", 400}, {"error", std::string("malformed JSON: ") + e.what()}};
        } catch (const bad_request& e) {
            reply = {{"ok", false}, {"status", e.status}, {"error", e.message}};
            for (const auto& [k, v] : e.details.items()) reply[k] = v;
            reply["state"] = state_json(setup, p);
        }
        std::cout << reply.dump() << std::endl;
    }
    return exit_ok;
}

// Typed commands, from the terminal or a script. A script line that cannot be understood is
// bad input (FILE:LINE:COL); typed at the terminal it is only reported.
int run_text(const play_setup& setup, play_state& p, std::istream& in, const std::string& script) {
    const bool prompt = script.empty() && isatty(STDIN_FILENO);
    std::cout << screen(setup, p);
    if (prompt) std::cout << "Type help for the commands.\n";
    std::uint32_t line_number = 0;
    for (std::string line;;) {
        if (prompt) std::cout << "> " << std::flush;
        if (!std::getline(in, line)) break;
        ++line_number;
        const std::size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        if (!script.empty()) std::cout << "> " << line.substr(first) << "\n";
        if (line.compare(first, 4, "quit") == 0) break;
        try {
            const std::string said = apply_command(setup, p, line);
            if (!said.empty()) std::cout << said << "\n";
            if (line.compare(first, 4, "help") != 0) std::cout << screen(setup, p);
        } catch (const bad_request& e) {
            if (!script.empty())
                throw failure{exit_bad_input, fmt::format("{}:{}:{}: error: {}", script, line_number, first + 1, e.message)};
            std::cout << "error: " << e.message << "\n";
        }
    }
    return exit_ok;
}

int run_play(const play_command_options& o) {
    std::ifstream file;
    if (!o.script.empty()) {
        file.open(o.script, std::ios::binary);
        if (!file) throw failure{exit_bad_input, o.script + ": error: cannot read the script"};
    }
    const play_setup setup = load_play(o);
    play_state p(setup.game);
    std::istream& in = o.script.empty() ? std::cin : file;
    return o.json ? run_json(setup, p, in) : run_text(setup, p, in, o.script);
}

}  // namespace

void add_play_command(CLI::App& app, std::function<int()>& run) {
    auto o = std::make_shared<play_command_options>();
    CLI::App* cmd = app.add_subcommand(
        "play", "play the robot against the environment's counterstrategy (or, for a realizable spec, the environment "
                "against the robot's strategy) in the terminal; exit code 0 (1: a script line it cannot read, 2: nothing to play)");
    o->add_game_options(*cmd);
    o->add_on_the_fly(*cmd, "play against the machine of check --on-the-fly's local solution");
    cmd->add_flag("--json", o->json, "speak JSON lines on stdin/stdout instead of text (see below)");
    cmd->add_option("--script", o->script, "read the commands from this file and print the transcript (one command per "
                                           "line, # comments); with --json, JSON request lines");
    cmd->footer(command_help() +
                "\n\n--json speaks JSON lines: the first output line is {\"ok\",\"game\",\"state\"}; then each input line "
                "{\"op\": \"state\"|\"check\"|\"choose\"|\"undo\"|\"restart\", \"values\": {NAME: VALUE}, \"step\": N} "
                "gets one reply {\"ok\": true, \"state\": ...} or {\"ok\": false, \"status\", \"error\", ...}.");
    cmd->callback([o, &run] { run = [o] { return run_play(*o); }; });
}

}  // namespace gr1x::cli
