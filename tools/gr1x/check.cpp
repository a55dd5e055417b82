// gr1x check: realizability (CONTRACT §3, §5).

#include "commands.hpp"
#include "common.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

namespace gr1x::cli {
namespace {

struct check_options : common_options {
    bool no_early_stop = false;
};

// The fields every check --json starts with.
nlohmann::ordered_json verdict_json(bool realizable, init_mode mode, const loaded_spec& loaded) {
    nlohmann::ordered_json j;
    j["realizable"] = realizable;
    j["init"] = init_mode_name(mode);
    j["format"] = format_name(loaded.format);
    j["inputs"] = loaded.spec.names_of(player::env);
    j["outputs"] = loaded.spec.names_of(player::sys);
    return j;
}

int report_on_the_fly(const check_options& o, const loaded_spec& loaded, init_mode mode, const on_the_fly_result& r,
                      double seconds) {
    std::string text;
    if (o.json) {
        nlohmann::ordered_json j = verdict_json(r.realizable, mode, loaded);
        j["solver"] = "on-the-fly";
        j["states"] = r.states;
        j["expanded_states"] = r.expanded_states;
        j["env_nodes"] = r.choices;
        j["edges"] = r.edges;
        j["initial_states"] = r.initial_states;
        j["winning_initial_states"] = nullptr;  // only those the verdict needed were decided
        j["complete"] = false;
        j["env_goals"] = r.env_goals;
        j["sys_goals"] = r.sys_goals;
        j["edge_visits"] = r.reply_visits;
        // Exploring and solving are one; the whole of it counts as the solve.
        j["seconds"] = {{"parse", loaded.parse_seconds}, {"compile", 0.0}, {"solve", seconds}};
        j["peak_rss_kib"] = peak_rss_kib();
        text = j.dump() + "\n";
    } else {
        text = r.realizable ? "REALIZABLE\n" : "UNREALIZABLE\n";
        if (!o.quiet) {
            text += fmt::format("init {}: {} initial states (on the fly: winning ones not counted)\n", init_mode_name(mode),
                                r.initial_states);
            text += fmt::format("explored: {} states discovered, {} expanded, {} env nodes, {} edges\n", r.states,
                                r.expanded_states, r.choices, r.edges);
            text += fmt::format("seconds: parse {:.3f}, exploring and solving {:.3f}\n", loaded.parse_seconds, seconds);
        }
    }
    write_output(o, text);
    return r.realizable ? exit_realizable : exit_unrealizable;
}

int run_check(const check_options& o) {
    const loaded_spec loaded = load_spec(o);
    const init_mode mode = o.init_mode(loaded.format);
    if (o.on_the_fly) {
        double seconds = 0;
        if (const std::optional<on_the_fly_result> r = explore_safety_spec(loaded, o, {.init = mode}, seconds))
            return report_on_the_fly(o, loaded, mode, *r, seconds);
        say_whole_game_needed(o);
    }
    double compile_seconds = 0;
    const game g = build_game(loaded, o, compile_seconds);
    double solve_seconds = 0;
    const solve_result r =
        solve_game(g, o, {.init = mode, .stop_early = !o.no_early_stop, .record_ranks = false}, solve_seconds);

    std::string text;
    if (o.json) {
        nlohmann::ordered_json j = verdict_json(r.realizable, mode, loaded);
        nlohmann::ordered_json dropped = nlohmann::ordered_json::array();
        for (std::size_t v = 0; v < g.layout().variables.size(); ++v)
            if (!g.layout().stored[v]) dropped.push_back(g.layout().variables[v].name);
        j["unread_variables"] = dropped;
        j["states"] = g.num_states();
        j["env_nodes"] = g.num_choices();
        j["edges"] = g.num_edges();
        j["initial_states"] = g.initial().states.size();
        // After an early stop the winning region is only an upper bound, so no count is claimed.
        j["winning_initial_states"] = r.complete ? nlohmann::ordered_json(count_winning_initial(g, r.winning)) : nullptr;
        j["complete"] = r.complete;
        j["env_goals"] = g.goals(player::env).size();
        j["sys_goals"] = g.goals(player::sys).size();
        j["outer_iterations"] = r.outer_iterations;
        j["edge_visits"] = r.edge_visits;
        j["seconds"] = {{"parse", loaded.parse_seconds}, {"compile", compile_seconds}, {"solve", solve_seconds}};
        j["peak_rss_kib"] = peak_rss_kib();
        text = j.dump() + "\n";
    } else {
        text = r.realizable ? "REALIZABLE\n" : "UNREALIZABLE\n";
        if (!o.quiet) {
            const std::string winning = r.complete ? std::to_string(count_winning_initial(g, r.winning))
                                                   : "(not counted: stopped early)";
            text += fmt::format("init {}: {} initial states, winning {}\n", init_mode_name(mode),
                                g.initial().states.size(), winning);
            text += fmt::format("game: {} states, {} env nodes, {} edges\n", g.num_states(), g.num_choices(),
                                g.num_edges());
            text += fmt::format("seconds: parse {:.3f}, compile {:.3f}, solve {:.3f}\n", loaded.parse_seconds,
                                compile_seconds, solve_seconds);
        }
    }
    write_output(o, text);
    return r.realizable ? exit_realizable : exit_unrealizable;
}

}  // namespace

void add_check_command(CLI::App& app, std::function<int()>& run) {
    auto o = std::make_shared<check_options>();
    CLI::App* cmd = app.add_subcommand("check", "decide realizability; first line REALIZABLE or UNREALIZABLE, "
                                                "exit code 10 or 20");
    o->add_to(*cmd, true);
    cmd->add_flag("--no-early-stop", o->no_early_stop,
                  "finish the fixpoint even after an initial state is lost (exact winning-state counts)");
    o->add_on_the_fly(*cmd, "decide without the whole game (JSON: solver \"on-the-fly\", states = discovered)");
    cmd->callback([o, &run] { run = [o] { return run_check(*o); }; });
}

}  // namespace gr1x::cli
