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

int run_check(const check_options& o) {
    const loaded_spec loaded = load_spec(o);
    double compile_seconds = 0;
    const game g = build_game(loaded, o, compile_seconds);
    const init_mode mode = o.init_mode(loaded.format);
    double solve_seconds = 0;
    const solve_result r =
        solve_game(g, o, {.init = mode, .stop_early = !o.no_early_stop, .record_ranks = false}, solve_seconds);

    std::string text;
    if (o.json) {
        nlohmann::ordered_json j;
        j["realizable"] = r.realizable;
        j["init"] = init_mode_name(mode);
        j["format"] = format_name(loaded.format);
        j["inputs"] = loaded.spec.names_of(player::env);
        j["outputs"] = loaded.spec.names_of(player::sys);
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
    cmd->callback([o, &run] { run = [o] { return run_check(*o); }; });
}

}  // namespace gr1x::cli
