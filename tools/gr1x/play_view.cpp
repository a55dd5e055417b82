#include "play_view.hpp"

#include "sentences.hpp"

#include <gr1x/error.hpp>

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <sstream>

namespace gr1x::cli {
namespace {

const variable& var_of(const play_setup& s, std::uint32_t v) { return s.game->spec().variables[v]; }

bool is_location(const play_setup& s, std::uint32_t v) { return s.loaded.workspace && s.loaded.location_variable == v; }

json value_json(const play_setup& s, std::uint32_t v, std::int64_t value) {
    if (var_of(s, v).type == expr_type::boolean) return value != 0;
    return value;
}

json valuation_json(const play_setup& s, const valuation& values, bool inputs_only = false) {
    json out = json::object();
    for (std::uint32_t v = 0; v < values.size(); ++v)
        if (!inputs_only || var_of(s, v).owner == player::env) out[var_of(s, v).name] = value_json(s, v, values[v]);
    return out;
}

std::string value_text(const play_setup& s, std::uint32_t v, std::int64_t value) {
    if (is_location(s, v)) return s.loaded.workspace->location_label(static_cast<std::uint32_t>(value));
    if (var_of(s, v).type == expr_type::boolean) return value ? "on" : "off";
    return std::to_string(value);
}

json sentences(const play_setup& s, const std::vector<conjunct_ref>& refs) {
    return sentences_json(sentences_of(s.game->spec(), refs));
}

// "  line 31: If you are sensing person then do not kitchen", one line per sentence.
std::string sentence_lines(const json& list) {
    std::string out;
    for (const json& x : list) out += fmt::format("  line {}: {}\n", x["line"].get<unsigned>(), x["text"].get<std::string>());
    return out;
}

section goal_section(player p) { return p == player::env ? section::env_liveness : section::sys_liveness; }

// The sentence of goal `goal` of `p`, or null for the implicit goal `true`.
json goal_json(const play_setup& s, player p, std::uint32_t goal) {
    if (goal >= s.game->spec()[goal_section(p)].size()) return nullptr;
    return sentences(s, {{goal_section(p), goal}}).at(0);
}

std::vector<conjunct_ref> goal_refs(const play_setup& s, player p, const std::vector<std::uint32_t>& goals) {
    std::vector<conjunct_ref> out;
    for (std::uint32_t g : goals)
        if (g < s.game->spec()[goal_section(p)].size()) out.push_back({goal_section(p), g});
    return out;
}

std::string_view status_name(play_status st) {
    switch (st) {
        case play_status::ongoing: return "ongoing";
        case play_status::deadlock: return "deadlock";
        case play_status::livelock: return "livelock";
    }
    return "ongoing";
}

std::uint32_t find_variable(const play_setup& s, const std::string& name) {
    const std::optional<std::uint32_t> v = s.game->spec().find_variable(name);
    if (!v) throw bad_request{400, "no variable named '" + name + "'"};
    if (var_of(s, *v).owner != s.game->person())
        throw bad_request{400, fmt::format("'{}' belongs to the {}; you play the {}", name,
                                           var_of(s, *v).owner == player::env ? "environment" : "robot",
                                           s.game->person() == player::env ? "environment" : "robot")};
    return *v;
}

// A location named by its piece ("p3") or by a region: the region's first location the draft
// leaves open, else its first location (which is then shown as illegal).
std::int64_t location_named(const play_setup& s, const play_state& p, const std::string& name) {
    const workspace& map = *s.loaded.workspace;
    for (std::uint32_t k = 0; k < map.locations.size(); ++k)
        if (map.locations[k].name == name) return k;
    const std::optional<std::uint32_t> r = map.find_region(name);
    if (!r || map.regions[*r].boundary || map.regions[*r].obstacle) throw bad_request{400, "no region named '" + name + "'"};
    const std::vector<std::uint32_t> pieces = map.locations_of(*r);
    if (pieces.empty()) throw bad_request{400, "region '" + name + "' has no location the robot can be in"};
    const std::vector<std::int64_t> open = p.session.allowed_values(*s.loaded.location_variable, p.draft);
    for (std::uint32_t k : pieces)
        if (std::find(open.begin(), open.end(), k) != open.end()) return k;
    return pieces.front();
}

std::int64_t checked_value(const play_setup& s, std::uint32_t v, std::int64_t value) {
    const variable& x = var_of(s, v);
    if (value < x.low || value > x.high)
        throw bad_request{400, fmt::format("{} = {} is outside its domain {}..{}", x.name, value, x.low, x.high)};
    return value;
}

// One entry of a request's "values".
std::int64_t value_from_json(const play_setup& s, const play_state& p, std::uint32_t v, const json& j) {
    if (j.is_boolean()) {
        if (var_of(s, v).type != expr_type::boolean) throw bad_request{400, var_of(s, v).name + " is an integer, not a Boolean"};
        return j.get<bool>();
    }
    if (j.is_number_integer()) return checked_value(s, v, j.get<std::int64_t>());
    if (j.is_string() && is_location(s, v)) return location_named(s, p, j.get<std::string>());
    throw bad_request{400, "the value of " + var_of(s, v).name + " must be " +
                               (var_of(s, v).type == expr_type::boolean ? "true or false" : "an integer")};
}

// Plays the draft, or says why it cannot be played.
void play_draft(const play_setup& s, play_state& p) {
    if (p.session.status() != play_status::ongoing)
        throw bad_request{409, "the play has ended (" + std::string(status_name(p.session.status())) + "): undo or restart"};
    const std::vector<conjunct_ref> broken = p.session.violations(p.draft);
    if (!p.session.choose(p.draft)) {
        bad_request e{422, "invalid move: it violates the sentences listed"};
        e.details["violations"] = sentences(s, broken);
        throw e;
    }
    p.reset_draft();
}

}  // namespace

play_setup load_play(const common_options& o) {
    loaded_spec loaded = load_spec(o);
    play_options options{.init = o.init_mode(loaded.format),
                         .threads = o.threads,
                         .max_states = o.max_states,
                         .max_memory_bytes = o.max_memory_mib << 20,
                         .on_the_fly = o.on_the_fly};
    std::shared_ptr<const play_game> game;
    try {
        game = std::make_shared<const play_game>(loaded.spec, options);
    } catch (const usage_error& e) {
        throw failure{exit_usage, std::string("gr1x: error: ") + e.what()};
    }
    return {std::move(loaded), std::move(game)};
}

void play_state::reset_draft() {
    const std::optional<valuation> move = session.opponent_move();
    draft = session.state();
    // The person playing the environment starts from the inputs it has now.
    if (move) draft = *move;
}

json game_json(const play_setup& s) {
    const spec& sp = s.game->spec();
    json vars = json::array();
    for (std::uint32_t v = 0; v < sp.variables.size(); ++v) {
        const variable& x = sp.variables[v];
        json j = {{"name", x.name}, {"owner", x.owner == player::env ? "env" : "sys"},
                  {"type", x.type == expr_type::boolean ? "boolean" : "integer"}, {"low", x.low}, {"high", x.high}};
        if (is_location(s, v)) j["location"] = true;
        vars.push_back(std::move(j));
    }
    json goals = json::array();
    for (std::uint32_t g = 0; g < sp[goal_section(s.game->person())].size(); ++g) goals.push_back(goal_json(s, s.game->person(), g));
    json out = {{"person", s.game->person() == player::env ? "env" : "sys"},
                {"realizable", s.game->realizable()},
                {"init", s.game->init() == init_mode::all ? "all" : "ae"},
                {"variables", std::move(vars)},
                {"goals", std::move(goals)},
                {"map", nullptr}};
    if (s.loaded.workspace) {
        const workspace& map = *s.loaded.workspace;
        auto ring = [](const std::vector<map_point>& pts) {
            json r = json::array();
            for (const map_point& q : pts) r.push_back({q.x, q.y});
            return r;
        };
        json locations = json::array();
        for (std::uint32_t k = 0; k < map.locations.size(); ++k) {
            const map_location& at = map.locations[k];
            json regions = json::array();
            std::uint32_t color = 0xe0e0e0;
            for (std::uint32_t r : at.regions) {
                regions.push_back(map.regions[r].name);
                color = map.regions[r].color;
            }
            json holes = json::array();
            for (const auto& h : at.shape.holes) holes.push_back(ring(h));
            locations.push_back({{"index", k}, {"name", at.name}, {"label", map.location_label(k)}, {"regions", regions},
                                 {"color", fmt::format("#{:06x}", color)}, {"outer", ring(at.shape.outer)}, {"holes", holes}});
        }
        out["map"] = {{"variable", sp.variables[*s.loaded.location_variable].name}, {"locations", std::move(locations)}};
    }
    return out;
}

json state_json(const play_setup& s, const play_state& p) {
    const play_session& session = p.session;
    const player person = s.game->person();
    json allowed = json::object();
    for (std::uint32_t v = 0; v < s.game->spec().variables.size(); ++v)
        if (var_of(s, v).owner == person) allowed[var_of(s, v).name] = session.allowed_values(v, p.draft);
    json history = json::array();
    for (const valuation& v : session.history()) history.push_back(valuation_json(s, v));
    const std::optional<valuation> move = session.opponent_move();
    const std::optional<std::uint32_t> goal = session.blocked_goal();
    json out = {{"step", session.step()},
                {"status", status_name(session.status())},
                {"state", valuation_json(s, session.state())},
                {"opponent_move", move ? valuation_json(s, *move, true) : json(nullptr)},
                {"draft", valuation_json(s, p.draft)},
                {"violations", session.status() == play_status::ongoing ? sentences(s, session.violations(p.draft)) : json::array()},
                {"allowed", std::move(allowed)},
                {"goal", goal ? goal_json(s, person, *goal) : json(nullptr)},
                {"blocking", sentences(s, session.blocking())},
                {"cycle_start", session.status() == play_status::livelock ? json(session.cycle_start()) : json(nullptr)},
                {"unmet_goals", sentences(s, goal_refs(s, person, session.unmet_goals()))},
                {"history", std::move(history)}};
    return out;
}

json handle_request(const play_setup& s, play_state& p, const json& request) {
    if (!request.is_object() || !request.contains("op") || !request["op"].is_string())
        throw bad_request{400, "a request is a JSON object with a string \"op\""};
    const std::string op = request["op"].get<std::string>();
    if (request.contains("step")) {
        if (!request["step"].is_number_unsigned()) throw bad_request{400, "\"step\" must be a step number"};
        if (request["step"].get<std::size_t>() != p.session.step())
            throw bad_request{409, fmt::format("out of turn: the play is at step {}, not {}", p.session.step(),
                                               request["step"].get<std::size_t>())};
    }
    if (op == "state") return state_json(s, p);
    if (op == "undo") {
        if (!p.session.undo()) throw bad_request{409, "nothing to undo: the play is at its start"};
        p.reset_draft();
        return state_json(s, p);
    }
    if (op == "restart") {
        p.session.restart();
        p.reset_draft();
        return state_json(s, p);
    }
    if (op != "check" && op != "choose") throw bad_request{400, "unknown op '" + op + "' (state, check, choose, undo, restart)"};
    valuation draft = p.draft;
    if (request.contains("values")) {
        if (!request["values"].is_object()) throw bad_request{400, "\"values\" must be an object of variable: value"};
        for (const auto& [name, value] : request["values"].items()) {
            const std::uint32_t v = find_variable(s, name);
            draft[v] = value_from_json(s, p, v, value);
        }
    }
    const valuation before = p.draft;
    p.draft = draft;
    if (op == "choose") {
        try {
            play_draft(s, p);
        } catch (const bad_request&) {
            p.draft = before;
            throw;
        }
    }
    return state_json(s, p);
}

std::string apply_command(const play_setup& s, play_state& p, const std::string& line) {
    std::istringstream in(line);
    std::string word;
    in >> word;
    std::vector<std::string> args;
    for (std::string a; in >> a;) args.push_back(a);
    auto need = [&](std::size_t n, const char* usage) {
        if (args.size() != n) throw bad_request{400, std::string("usage: ") + usage};
    };
    if (word.empty()) return "";
    if (word == "help" || word == "?") return command_help();
    if (word == "undo") {
        need(0, "undo");
        if (!p.session.undo()) return "Nothing to undo.";
        p.reset_draft();
        return "";
    }
    if (word == "restart") {
        need(0, "restart");
        p.session.restart();
        p.reset_draft();
        return "";
    }
    if (word == "go") {
        need(0, "go");
        try {
            play_draft(s, p);
        } catch (const bad_request& e) {
            if (e.status != 422) return e.message;
            std::string out = "Invalid move because it violates:\n" + sentence_lines(e.details["violations"]);
            out.pop_back();  // the caller ends the message
            return out;
        }
        return "";
    }
    if (word == "stay") {
        need(0, "stay");
        if (!s.loaded.workspace) throw bad_request{400, "this spec has no map"};
        p.draft[*s.loaded.location_variable] = p.session.state()[*s.loaded.location_variable];
        return "";
    }
    if (word == "move") {
        need(1, "move REGION");
        if (!s.loaded.workspace) throw bad_request{400, "this spec has no map: use set VARIABLE VALUE"};
        if (s.game->person() != player::sys) throw bad_request{400, "you play the environment: the robot moves itself"};
        p.draft[*s.loaded.location_variable] = location_named(s, p, args[0]);
        return "";
    }
    if (word == "toggle") {
        need(1, "toggle NAME");
        const std::uint32_t v = find_variable(s, args[0]);
        if (var_of(s, v).type != expr_type::boolean) throw bad_request{400, args[0] + " is not a Boolean: use set"};
        p.draft[v] = !p.draft[v];
        return "";
    }
    if (word == "set") {
        need(2, "set NAME VALUE");
        const std::uint32_t v = find_variable(s, args[0]);
        const std::string& text = args[1];
        if (is_location(s, v) && !text.empty() && !std::isdigit(static_cast<unsigned char>(text[0]))) {
            p.draft[v] = location_named(s, p, text);
        } else if (text == "on" || text == "true" || text == "off" || text == "false") {
            if (var_of(s, v).type != expr_type::boolean) throw bad_request{400, args[0] + " is an integer"};
            p.draft[v] = text == "on" || text == "true";
        } else {
            std::size_t used = 0;
            std::int64_t value = 0;
            try {
                value = std::stoll(text, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used != text.size() || text.empty()) throw bad_request{400, "not a value: '" + text + "'"};
            p.draft[v] = checked_value(s, v, value);
        }
        return "";
    }
    throw bad_request{400, "unknown command '" + word + "' (type help)"};
}

std::string screen(const play_setup& s, const play_state& p) {
    const play_session& session = p.session;
    const player person = s.game->person();
    const bool robot = person == player::sys;
    const spec& sp = s.game->spec();
    std::string out = fmt::format("== Step {} == you play the {} against the {}'s {}\n", session.step(),
                                  robot ? "robot" : "environment", robot ? "environment" : "robot",
                                  robot ? "counterstrategy" : "strategy");
    if (const std::optional<std::uint32_t> goal = session.blocked_goal()) {
        const json g = goal_json(s, person, *goal);
        if (!g.is_null()) out += fmt::format("Your goal: {} (line {})\n", g["text"].get<std::string>(), g["line"].get<unsigned>());
    }
    auto list = [&](player owner, const valuation& v) {
        std::string line;
        for (std::uint32_t var = 0; var < sp.variables.size(); ++var)
            if (sp.variables[var].owner == owner && !is_location(s, var))
                line += fmt::format("{}{}={}", line.empty() ? "" : "  ", sp.variables[var].name, value_text(s, var, v[var]));
        return line.empty() ? std::string("(none)") : line;
    };
    const valuation& now = session.state();
    if (s.loaded.workspace) out += "Location: " + value_text(s, *s.loaded.location_variable, now[*s.loaded.location_variable]) + "\n";
    out += "Sensors: " + list(player::env, now) + "\n";
    out += "Actions: " + list(player::sys, now) + "\n";
    if (const std::optional<valuation> move = session.opponent_move()) out += "The environment now sets: " + list(player::env, *move) + "\n";

    switch (session.status()) {
        case play_status::deadlock: {
            out += robot ? "Checkmate: no possible system moves. These sentences leave the robot no legal reply:\n"
                         : "The environment has no legal move left. These sentences leave it none:\n";
            return out + sentence_lines(sentences(s, session.blocking())) + "Type undo or restart.\n";
        }
        case play_status::livelock: {
            out += fmt::format("Livelock: the play is back where it was at step {}, and it can go round this cycle forever:\n",
                               session.cycle_start());
            const std::vector<valuation> states = session.history();
            for (std::size_t k = session.cycle_start(); k <= session.step(); ++k)
                out += fmt::format("  step {}: {}\n", k, describe(s.loaded, states[k]));
            const json unmet = sentences(s, goal_refs(s, person, session.unmet_goals()));
            out += unmet.empty() ? "Along it every one of your goals is met, but not every goal of the other side fails.\n"
                                 : "Along it you never reach:\n";
            return out + sentence_lines(unmet) + "Type undo or restart.\n";
        }
        case play_status::ongoing: break;
    }
    std::string choice;
    for (std::uint32_t var = 0; var < sp.variables.size(); ++var) {
        if (sp.variables[var].owner != person) continue;
        if (is_location(s, var)) {
            const bool stays = p.draft[var] == now[var];
            choice = (stays ? "stay in " : "move to ") + value_text(s, var, p.draft[var]) + (choice.empty() ? "" : "; ") + choice;
        } else {
            choice += fmt::format("{}{}={}", choice.empty() ? "" : "  ", sp.variables[var].name, value_text(s, var, p.draft[var]));
        }
    }
    out += "Your choice: " + (choice.empty() ? std::string("(nothing to choose)") : choice) + "\n";
    if (s.loaded.workspace && robot) {
        std::string open;
        for (std::int64_t k : session.allowed_values(*s.loaded.location_variable, p.draft))
            open += (open.empty() ? "" : ", ") + value_text(s, *s.loaded.location_variable, k);
        out += "You may move to: " + (open.empty() ? std::string("nowhere, with these actions") : open) + "\n";
    }
    const std::vector<conjunct_ref> broken = session.violations(p.draft);
    if (!broken.empty()) {
        out += "Invalid move because it violates:\n" + sentence_lines(sentences(s, broken));
    }
    return out;
}

std::string command_help() {
    return "Commands:\n"
           "  move REGION     choose where the robot goes (a region, or a location such as p3)\n"
           "  stay            stay where the robot is\n"
           "  toggle NAME     flip a Boolean you control (an action, or a sensor when you play the environment)\n"
           "  set NAME VALUE  set a variable you control (on/off, true/false, a number)\n"
           "  go              play your choice; the other side answers\n"
           "  undo            take the last step back\n"
           "  restart         start the play again\n"
           "  help            this text\n"
           "  quit            end the game";
}

}  // namespace gr1x::cli
