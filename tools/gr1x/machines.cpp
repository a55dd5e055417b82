// gr1x synth, gr1x counter and gr1x verify: strategies and counterstrategies, and their
// independent check (CONTRACT §3-4).

#include "commands.hpp"
#include "common.hpp"

#include <gr1x/strategy.hpp>
#include <gr1x/strategy_io.hpp>
#include <gr1x/verify.hpp>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>
#include <sstream>

namespace gr1x::cli {
namespace {

struct machine_options : common_options {
    std::string output_format = "json";
};

std::vector<std::string> format_names(const std::vector<machine_format>& formats) {
    std::vector<std::string> out;
    for (machine_format f : formats) out.emplace_back(machine_format_name(f));
    return out;
}

void add_output_format(CLI::App& cmd, machine_options& o, const std::vector<machine_format>& formats) {
    cmd.add_option("--output-format", o.output_format, "how to write it")
        ->check(CLI::IsMember(format_names(formats)))
        ->default_val("json");
}

// What synth or counter says when the verdict allows no machine of the kind asked for.
int no_machine(const machine_options& o, bool realizable) {
    if (!o.quiet)
        std::cerr << (realizable ? "gr1x: REALIZABLE: there is no counterstrategy ('gr1x synth' writes a strategy)\n"
                                 : "gr1x: UNREALIZABLE: there is no strategy ('gr1x counter' shows how the environment wins)\n");
    return realizable ? exit_realizable : exit_unrealizable;
}

// synth (want_strategy) or counter: solves, then writes the machine the verdict allows.
int run_machine(const machine_options& o, bool want_strategy) {
    const loaded_spec loaded = load_spec(o);
    const init_mode mode = o.init_mode(loaded.format);
    auto emit = [&](const auto& m, const char* kind) {
        write_output(o, write(m, *machine_format_from_name(o.output_format)));
        if (!o.quiet)
            std::cerr << fmt::format("gr1x: {} with {} nodes ({} before merging nodes of equal behaviour)\n", kind,
                                     m.nodes.size(), m.nodes_before_reduction);
    };
    double seconds = 0;
    if (o.on_the_fly) {
        const on_the_fly_options wanted{.init = mode, .want_strategy = want_strategy, .want_counterstrategy = !want_strategy};
        if (const std::optional<on_the_fly_result> r = explore_safety_spec(loaded, o, wanted, seconds)) {
            if (r->realizable != want_strategy) return no_machine(o, r->realizable);
            if (want_strategy)
                emit(r->machine, "strategy");
            else
                emit(r->counter, "counterstrategy");
            return want_strategy ? exit_realizable : exit_unrealizable;
        }
        say_whole_game_needed(o);
    }
    const game g = build_game(loaded, o, seconds);
    const solve_result r =
        solve_game(g, o, {.init = mode, .record_ranks = want_strategy, .record_counter_data = !want_strategy}, seconds);
    const int verdict = r.realizable ? exit_realizable : exit_unrealizable;
    if (r.realizable != want_strategy) return no_machine(o, r.realizable);
    const std::uint64_t limit = o.max_memory_mib << 20;
    note_work(want_strategy ? "extracting the strategy" : "extracting the counterstrategy");
    if (want_strategy)
        emit(extract_strategy(loaded.spec, g, r, mode, limit), "strategy");
    else
        emit(extract_counterstrategy(loaded.spec, g, r, mode, limit), "counterstrategy");
    return verdict;
}

struct verify_options : common_options {
    std::string machine_path;
};

int run_verify(const verify_options& o) {
    const loaded_spec loaded = load_spec(o);
    std::ifstream in(o.machine_path, std::ios::binary);
    if (!in) throw failure{exit_bad_input, o.machine_path + ": error: cannot read the file"};
    std::stringstream text;
    text << in.rdbuf();
    const machine_file file = read_machine_json(text.str(), loaded.spec);
    if (file.syntax_error) throw failure{exit_bad_input, o.machine_path + ": error: " + file.error};
    note_work("verifying");
    verdict v{false, file.error, std::nullopt};
    std::string kind = "machine";
    if (const auto* s = std::get_if<strategy>(&file.machine)) {
        v = verify(loaded.spec, *s, o.init.empty() ? s->init : o.init_mode(loaded.format));
        kind = "strategy";
    } else if (const auto* c = std::get_if<counterstrategy>(&file.machine)) {
        v = verify(loaded.spec, *c, o.init.empty() ? c->init : o.init_mode(loaded.format));
        kind = "counterstrategy";
    }
    std::string result;
    if (o.json) {
        nlohmann::ordered_json j = {{"correct", v.correct}, {"kind", kind}, {"reason", v.reason}};
        j["node"] = v.node ? nlohmann::ordered_json(*v.node) : nullptr;
        result = j.dump() + "\n";
    } else {
        result = v.correct ? "CORRECT " + kind + "\n" : "INCORRECT " + kind + ": " + v.reason + "\n";
    }
    write_output(o, result);
    return v.correct ? exit_ok : exit_verify_failed;
}

void add_machine_command(CLI::App& app, std::function<int()>& run, const char* name, const char* description,
                         bool want_strategy, const std::vector<machine_format>& formats) {
    auto o = std::make_shared<machine_options>();
    CLI::App* cmd = app.add_subcommand(name, description);
    o->add_to(*cmd, false);
    add_output_format(*cmd, *o, formats);
    o->add_on_the_fly(*cmd, fmt::format("the {} of check --on-the-fly's local solution", want_strategy ? "strategy" : "counterstrategy"));
    cmd->callback([o, want_strategy, &run] { run = [o, want_strategy] { return run_machine(*o, want_strategy); }; });
}

}  // namespace

void add_machine_commands(CLI::App& app, std::function<int()>& run) {
    add_machine_command(app, run, "synth", "write a winning strategy of the system; exit code 10, or 20 when there is none",
                        true, strategy_formats());
    add_machine_command(app, run, "counter",
                        "write the environment's winning counterstrategy; exit code 20, or 10 when the spec is realizable",
                        false, counterstrategy_formats());

    auto check = std::make_shared<verify_options>();
    CLI::App* v = app.add_subcommand("verify", "check a strategy or counterstrategy file (gr1x json) against the spec, "
                                               "independently of the solver; exit code 0 correct, 5 not");
    add_spec_options(*v, check->spec_path, check->format);
    v->add_option("FILE", check->machine_path, "the strategy or counterstrategy, as written by synth or counter")->required();
    v->add_option("--init", check->init, "initial-state semantics to check against; default: the file's")
        ->check(CLI::IsMember({"ae", "all"}));
    v->add_flag("--json", check->json, "print the result as one JSON object");
    v->add_option("-o,--output", check->output, "write the result to this file (atomically) instead of stdout");
    check->add_time_limit(*v);
    v->callback([check, &run] { run = [check] { return run_verify(*check); }; });
}

}  // namespace gr1x::cli
