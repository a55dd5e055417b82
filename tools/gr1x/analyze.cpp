// gr1x analyze: why a spec cannot be implemented, in terms of its sentences (CONTRACT §5).

#include "commands.hpp"
#include "common.hpp"
#include "sentences.hpp"

#include <gr1x/analyze.hpp>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <set>

namespace gr1x::cli {
namespace {

using json = nlohmann::ordered_json;

struct analyze_command_options : common_options {
    bool no_core = false;
    bool no_explanation = false;
};

std::string category(const finding& f) {
    const std::string who = f.who == player::sys ? "system" : "environment";
    switch (f.code) {
        case finding_code::trivial_strategy: return "trivial strategy (environment unsatisfiable)";
        case finding_code::init_unsat: return who + " unsatisfiable (initial condition)";
        case finding_code::trans_unsat: return who + " unsatisfiable (safety, single step)";
        case finding_code::trans_unsat_multistep: return who + " unsatisfiable (safety: deadlock in every play)";
        case finding_code::goal_unsat: return who + " unsatisfiable (liveness)";
        case finding_code::goal_trans_unsat: return who + " unsatisfiable (liveness under safety)";
        case finding_code::safety_unrealizable: return who + " unrealizable (deadlock)";
        case finding_code::goal_unrealizable: return who + " unrealizable (livelock)";
    }
    return who;
}

json explanation_json(const loaded_spec& l, const explanation& e) {
    json out = json::object();
    auto states = [&](const std::vector<valuation>& list, bool inputs_only) {
        json a = json::array();
        for (const valuation& v : list) a.push_back(describe(l, v, inputs_only));
        return a;
    };
    if (!e.play.empty()) {
        out["kind"] = "deadlock";
        out["play"] = states(e.play, false);
        out["final_inputs"] = describe(l, e.final_inputs, true);
        out["blocking"] = sentences_json(sentences_of(l.spec, e.blocking));
    } else if (!e.trap.empty()) {
        out["kind"] = "livelock";
        out["trap"] = states(e.trap, false);
        out["recurring_inputs"] = states(e.recurring_inputs, true);
        out["unreached_goal"] = e.unreached_goal ? json(*e.unreached_goal) : json(nullptr);
    }
    return out;
}

std::string explanation_text(const loaded_spec& l, const explanation& e) {
    std::string out;
    if (!e.play.empty()) {
        out += "  how the environment forces it:\n";
        for (std::size_t k = 0; k < e.play.size(); ++k) out += fmt::format("    step {}: {}\n", k, describe(l, e.play[k]));
        out += fmt::format("    then the environment sets: {}\n", describe(l, e.final_inputs, true));
        out += "    and the robot has no legal move, because of:\n";
        for (const sentence& s : sentences_of(l.spec, e.blocking)) out += fmt::format("      {}:{}: {}\n", s.file, s.line, s.text);
    } else if (!e.trap.empty()) {
        out += "  how the environment wins: it keeps the robot in\n";
        for (const valuation& v : e.trap) out += "    " + describe(l, v) + "\n";
        out += "  while its inputs keep coming back to\n";
        for (const valuation& v : e.recurring_inputs) out += "    " + describe(l, v, true) + "\n";
        if (e.unreached_goal)
            out += fmt::format("  and \"{}\" is never achieved\n", l.spec[section::sys_liveness][*e.unreached_goal].text);
    }
    return out;
}

int run_analyze(const analyze_command_options& o) {
    const auto start = std::chrono::steady_clock::now();
    const loaded_spec loaded = load_spec(o);
    const analysis a = [&] {
        progress_line line(!o.quiet, "analyzing");  // gone before the result is written
        return analyze(loaded.spec, {.init = o.init_mode(loaded.format),
                                     .threads = o.threads,
                                     .cores = !o.no_core,
                                     .explanations = !o.no_explanation,
                                     .max_states = o.max_states,
                                     .max_memory_bytes = o.max_memory_mib << 20,
                                     .drop_unread_variables = !o.all_variables,
                                     .progress = [&](const analyze_progress& p) {
                                         line.show(fmt::format("analyzing {} (game {}): {}", p.check, p.games,
                                                               build_progress_text(p.building)));
                                     }});
    }();
    std::string result;
    if (o.json) {
        json findings = json::array();
        for (const finding& f : a.findings) {
            json j = {{"code", finding_code_name(f.code)},
                      {"player", f.who == player::sys ? "sys" : "env"},
                      {"goal", f.goal ? json(*f.goal) : json(nullptr)},
                      {"method", finding_method_name(f.method)},
                      {"message", f.message},
                      {"category", category(f)},
                      {"sentences", sentences_json(sentences_of(loaded.spec, f.blamed))}};
            if (f.core) j["core"] = sentences_json(sentences_of(loaded.spec, *f.core));
            if (f.explanation) j["explanation"] = explanation_json(loaded, *f.explanation);
            findings.push_back(std::move(j));
        }
        json out = {{"synthesizable", a.synthesizable}, {"trivial", a.trivial},
                    {"init", init_mode_name(o.init_mode(loaded.format))}, {"findings", findings},
                    {"games_solved", a.games_solved}, {"seconds", seconds_since(start)}};
        result = out.dump(1) + "\n";
    } else {
        result = a.synthesizable ? (a.trivial ? "SYNTHESIZABLE (trivial)\n" : "SYNTHESIZABLE\n") : "UNSYNTHESIZABLE\n";
        for (const finding& f : a.findings) {
            result += fmt::format("{}: {}: {}\n", o.spec_path, category(f), f.message);
            for (const sentence& s : sentences_of(loaded.spec, f.blamed))
                result += fmt::format("  {}:{}: {}\n", s.file, s.line, s.text);
            if (f.core) {
                result += "  the fewest of these that still fail together:\n";
                for (const sentence& s : sentences_of(loaded.spec, *f.core))
                    result += fmt::format("    {}:{}: {}\n", s.file, s.line, s.text);
            }
            if (f.explanation) result += explanation_text(loaded, *f.explanation);
        }
        if (a.findings.empty() && !o.quiet) result += "no problems found\n";
    }
    write_output(o, result);
    return a.synthesizable ? exit_realizable : exit_unrealizable;
}

}  // namespace

void add_analyze_command(CLI::App& app, std::function<int()>& run) {
    auto o = std::make_shared<analyze_command_options>();
    CLI::App* cmd = app.add_subcommand("analyze", "explain why a spec cannot be implemented (Algorithm 1 of Raman & "
                                                  "Kress-Gazit, made exact); exit code 10 synthesizable, 20 not");
    o->add_to(*cmd, true);
    cmd->add_flag("--no-core", o->no_core, "do not search for a minimal core of sentences (one solve per sentence)");
    cmd->add_flag("--no-explanation", o->no_explanation, "do not compute the forcing play or the livelock trap");
    cmd->callback([o, &run] { run = [o] { return run_analyze(*o); }; });
}

}  // namespace gr1x::cli
