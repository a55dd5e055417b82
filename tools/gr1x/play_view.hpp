#pragma once
// What `gr1x play` and `gr1x serve` share over the library's session engine: loading and
// solving the spec once, the JSON the two speak (one request -> one reply), reading a choice
// from JSON or from a typed command, and the text screen of a step.
//
// A session is shown together with a draft: the values the person has picked so far for the
// next step (at first: stay where the robot is, keep every value). The draft is checked as
// it changes, so the page can black out what it rules out before anything is played.

#include "common.hpp"

#include <gr1x/play.hpp>

#include <nlohmann/json.hpp>

#include <memory>
#include <string>

namespace gr1x::cli {

using json = nlohmann::ordered_json;

struct play_setup {
    loaded_spec loaded;
    std::shared_ptr<const play_game> game;
};

/// Parses and solves the spec named by `o` (the counterstrategy or strategy is computed once).
play_setup load_play(const common_options& o);

/// A request that cannot be carried out: `status` is the HTTP status it gets (400 malformed,
/// 404 unknown, 409 out of turn, 422 an illegal choice); nothing has changed.
struct bad_request {
    int status;
    std::string message;
    json details = json::object();
};

/// A session with the person's draft choice for the next step.
struct play_state {
    explicit play_state(std::shared_ptr<const play_game> g) : session(std::move(g)) { reset_draft(); }
    play_session session;
    valuation draft;
    /// The draft becomes "stay, keep every value" for the current step.
    void reset_draft();
};

/// The game's description: variables (who owns them, domains), sentences of the goals, and
/// the region map (locations with their polygons and regions) when the spec has one.
json game_json(const play_setup& setup);

/// The current step: state, opponent's move, draft with its violations and the values still
/// open for each of the person's variables, end of the play (deadlock or livelock), history.
json state_json(const play_setup& setup, const play_state& p);

/// Carries out one request {"op": "state"|"check"|"choose"|"undo"|"restart", "values": {...},
/// "step": N}; `values` (check, choose) changes the draft, by variable name (a location by
/// index, piece name or region name); `step`, when given, must be the current step.
/// Returns the new state_json; throws bad_request.
json handle_request(const play_setup& setup, play_state& p, const json& request);

/// Applies a typed command line of the terminal game to `p` ("move deck", "toggle radio",
/// "set x 3", "go", "undo", "restart"); returns a message to show (empty: nothing to say).
/// Throws bad_request for a command that cannot be understood.
std::string apply_command(const play_setup& setup, play_state& p, const std::string& line);

/// The text screen of the current step.
std::string screen(const play_setup& setup, const play_state& p);

/// The help text of the terminal commands.
std::string command_help();

}  // namespace gr1x::cli
