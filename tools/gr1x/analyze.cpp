// gr1x analyze: why a spec cannot be implemented, in terms of its sentences (CONTRACT §5).

#include "commands.hpp"
#include "common.hpp"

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

// A blamed sentence: one per source line (a sentence may make several conjuncts); all the
// topology conjuncts of an LTLMoP map are one entry, "(topology)".
struct sentence {
    std::string file;
    std::uint32_t line = 0;
    std::string text;
    std::uint32_t spec_line = 0;
};

std::vector<sentence> sentences_of(const spec& s, const std::vector<conjunct_ref>& refs) {
    std::vector<sentence> out;
    std::set<std::pair<std::string, std::uint32_t>> seen;
    for (const conjunct_ref& r : refs) {
        const conjunct& c = s[r.in][r.index];
        const bool topology = c.where.line == 0 && c.text.starts_with("topology:");
        if (!seen.insert({c.where.file, topology ? 0 : c.where.line}).second && (topology || c.where.line != 0)) continue;
        out.push_back({c.where.file, c.where.line, topology ? "(topology)" : c.text, c.spec_line});
    }
    return out;
}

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

// "location=deck (p7), person, radio": integers with their value (locations by their
// regions), Booleans by name when true; inputs only when `inputs_only`.
std::string describe(const loaded_spec& l, const valuation& v, bool inputs_only = false) {
    std::string out;
    for (std::uint32_t var = 0; var < l.spec.variables.size() && var < v.size(); ++var) {
        const variable& x = l.spec.variables[var];
        if (inputs_only && x.owner != player::env) continue;
        std::string item;
        if (l.location_variable == var && l.workspace) {
            const map_location& at = l.workspace->locations[static_cast<std::size_t>(v[var])];
            std::string regions;
            for (std::uint32_t r : at.regions) regions += (regions.empty() ? "" : "+") + l.workspace->regions[r].name;
            item = "in " + (regions.empty() ? "free space" : regions) + " (" + at.name + ")";
        } else if (x.type == expr_type::integer) {
            item = x.name + "=" + std::to_string(v[var]);
        } else if (v[var] != 0) {
            item = x.name;
        }
        if (!item.empty()) out += (out.empty() ? "" : ", ") + item;
    }
    return out.empty() ? "(nothing true)" : out;
}

json sentences_json(const std::vector<sentence>& list) {
    json out = json::array();
    for (const sentence& s : list) {
        json j = {{"file", s.file}, {"line", s.line}, {"text", s.text}};
        if (s.spec_line) j["spec_line"] = s.spec_line;
        out.push_back(std::move(j));
    }
    return out;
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
    const analysis a = analyze(loaded.spec, {.init = o.init_mode(loaded.format),
                                             .threads = o.threads,
                                             .cores = !o.no_core,
                                             .explanations = !o.no_explanation,
                                             .max_states = o.max_states});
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
