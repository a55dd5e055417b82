// gr1x synth, counter and verify from the command line (CONTRACT §3-4): exit codes, every
// output format, and verify's verdicts on correct and broken files.

#include "support/run_process.hpp"

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>

using gr1x::test::first_line;
using gr1x::test::read_file;
using gr1x::test::run_process;
using gr1x::test::write_temp;
using json = nlohmann::json;

namespace {

const std::string gr1x_cli = GR1X_CLI;
const std::string delivery = std::string(GR1X_SPECS_DIR) + "/slugs/delivery.structuredslugs";

// The environment raises `a` whenever it likes; the system must then raise `b` at once, and
// its goal needs `a` and `b` at the same time, which the environment can always avoid.
const char* unrealizable = "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\nb' <-> a\n[SYS_LIVENESS]\nb & a'\n";

// Winning from b = 0 only: under ae the system picks it, under all the state b = 1 is initial
// too and has no legal successor.
const char* ae_only = "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n!b\n";

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

bool have_graphviz() { return std::system("command -v dot >/dev/null 2>&1") == 0; }

}  // namespace

TEST_CASE("synth writes a strategy that verify accepts", "[cli][machines]") {
    const std::string out = "/tmp/gr1x_cli_test_strategy.json";
    auto r = run_process(gr1x_cli + " synth " + delivery + " -o " + out);
    CHECK(r.exit_code == 10);
    CHECK(r.out.empty());
    CHECK(contains(r.err, "strategy with "));
    const json m = json::parse(read_file(out));
    CHECK(m.at("type") == "strategy");
    CHECK(m.at("init") == "ae");
    CHECK(m.at("inputs") == json::array({"door_open"}));
    CHECK(m.at("outputs") == json::array({"x", "y", "carrying"}));
    REQUIRE(m.at("nodes").size() > 1);
    CHECK(m.at("nodes").size() <= m.at("nodes_before_reduction").get<std::size_t>());
    for (const char* field : {"id", "state", "initial", "goal", "rank", "successors"}) CHECK(m.at("nodes")[0].contains(field));
    CHECK(m.at("nodes")[0].at("state").at("x").is_number_integer());
    CHECK(m.at("nodes")[0].at("state").at("carrying").is_boolean());

    auto v = run_process(gr1x_cli + " verify " + delivery + " " + out);
    CHECK(v.exit_code == 0);
    CHECK(v.out == "CORRECT strategy\n");
    auto vj = run_process(gr1x_cli + " verify --json " + delivery + " " + out);
    CHECK(vj.exit_code == 0);
    CHECK(json::parse(vj.out) == json({{"correct", true}, {"kind", "strategy"}, {"reason", ""}, {"node", nullptr}}));

    // A strategy written for --init all on the same spec verifies too.
    CHECK(run_process(gr1x_cli + " synth --init all " + delivery + " -o " + out).exit_code == 10);
    CHECK(json::parse(read_file(out)).at("init") == "all");
    CHECK(run_process(gr1x_cli + " verify " + delivery + " " + out).exit_code == 0);
}

TEST_CASE("synth of an unrealizable spec exits 20 and counter explains it", "[cli][machines]") {
    const std::string spec = write_temp("machines_u.structuredslugs", unrealizable);
    auto s = run_process(gr1x_cli + " synth " + spec);
    CHECK(s.exit_code == 20);
    CHECK(s.out.empty());
    CHECK(contains(s.err, "gr1x counter"));

    const std::string out = "/tmp/gr1x_cli_test_counter.json";
    auto c = run_process(gr1x_cli + " counter " + spec + " -o " + out);
    CHECK(c.exit_code == 20);
    const json m = json::parse(read_file(out));
    CHECK(m.at("type") == "counterstrategy");
    for (const json& node : m.at("nodes")) {
        for (const char* field : {"id", "state", "initial", "deadlock", "blocked_goal", "env_goal", "successors"})
            CHECK(node.contains(field));
        CHECK(node.at("deadlock") == false);  // a livelock: the system can always move
        CHECK(node.at("blocked_goal") == 0);
    }
    auto v = run_process(gr1x_cli + " verify " + spec + " " + out);
    CHECK(v.exit_code == 0);
    CHECK(v.out == "CORRECT counterstrategy\n");

    auto realizable = run_process(gr1x_cli + " counter " + delivery);
    CHECK(realizable.exit_code == 10);
    CHECK(realizable.out.empty());
    CHECK(contains(realizable.err, "gr1x synth"));
}

TEST_CASE("synth stops with exit 3 when the strategy would not fit --max-memory", "[cli][machines]") {
    // A node per value of e, each with a successor per value: a million successors.
    const std::string spec = write_temp("copy.structuredslugs",
                                        "[INPUT]\ne:0...999\n[OUTPUT]\ny:0...999\n[ENV_INIT]\ne = 0\n[SYS_INIT]\ny = 0\n[SYS_TRANS]\ny' = e'\n");
    const auto small = run_process(gr1x_cli + " synth --max-memory 4 " + spec + " -o /dev/null");
    CHECK(small.exit_code == 3);
    CHECK(contains(small.err, "memory limit reached: the strategy would need more than"));
    CHECK(contains(small.err, "nodes built"));
    CHECK(run_process(gr1x_cli + " synth --max-memory 256 " + spec + " -o /dev/null").exit_code == 10);
}

TEST_CASE("verify rejects broken files with exit 5, the reason and the node", "[cli][machines]") {
    const std::string good = "/tmp/gr1x_cli_test_good.json";
    REQUIRE(run_process(gr1x_cli + " synth --init all " + delivery + " -o " + good).exit_code == 10);
    const json m = json::parse(read_file(good));

    json dropped = m;
    std::size_t victim = 0;
    while (dropped["nodes"][victim]["successors"].empty()) ++victim;
    dropped["nodes"][victim]["successors"].erase(0);
    auto d = run_process(gr1x_cli + " verify --json " + delivery + " " + write_temp("dropped.json", dropped.dump()));
    CHECK(d.exit_code == 5);
    const json dv = json::parse(d.out);
    CHECK(dv.at("correct") == false);
    CHECK(dv.at("node") == victim);
    CHECK(contains(dv.at("reason"), "no successor answers the legal input"));

    json not_initial = m;
    for (json& node : not_initial["nodes"]) node["initial"] = false;
    auto n = run_process(gr1x_cli + " verify " + delivery + " " + write_temp("not_initial.json", not_initial.dump()));
    CHECK(n.exit_code == 5);
    CHECK(first_line(n.out).rfind("INCORRECT strategy: no initial node for the initial state", 0) == 0);

    json teleport = m;  // a step of two cells
    teleport["nodes"][0]["successors"][0] = victim;
    for (json& node : teleport["nodes"])
        if (node["id"] == victim) node["state"]["x"] = 4, node["state"]["y"] = 3;
    auto t = run_process(gr1x_cli + " verify " + delivery + " " + write_temp("teleport.json", teleport.dump()));
    CHECK(t.exit_code == 5);
    CHECK(contains(t.out, "violates"));

    json out_of_range = m;
    out_of_range["nodes"][0]["state"]["x"] = 9;
    auto o = run_process(gr1x_cli + " verify " + delivery + " " + write_temp("range.json", out_of_range.dump()));
    CHECK(o.exit_code == 5);
    CHECK(contains(o.out, "out of its range"));

    CHECK(run_process(gr1x_cli + " verify " + delivery + " " + write_temp("garbage.json", "{nope")).exit_code == 1);
    CHECK(run_process(gr1x_cli + " verify " + delivery + " /nonexistent/machine.json").exit_code == 1);
    auto wrong_spec = run_process(gr1x_cli + " verify " + write_temp("other.structuredslugs", unrealizable) + " " + good);
    CHECK(wrong_spec.exit_code == 5);
}

TEST_CASE("verify --init overrides the semantics the file was made for", "[cli][machines]") {
    const std::string spec = write_temp("ae_only.structuredslugs", ae_only);
    const std::string out = "/tmp/gr1x_cli_test_ae_only.json";
    REQUIRE(run_process(gr1x_cli + " synth " + spec + " -o " + out).exit_code == 10);
    CHECK(run_process(gr1x_cli + " verify " + spec + " " + out).exit_code == 0);
    auto all = run_process(gr1x_cli + " verify --init all " + spec + " " + out);
    CHECK(all.exit_code == 5);
    CHECK(contains(all.out, "no initial node for the initial state"));
    // Under all the environment wins at once: b = 1 is initial and has no legal step.
    auto c = run_process(gr1x_cli + " counter --init all " + spec + " -o " + out);
    CHECK(c.exit_code == 20);
    const json m = json::parse(read_file(out));
    bool deadlock = false;
    for (const json& node : m.at("nodes")) deadlock |= node.at("deadlock").get<bool>();
    CHECK(deadlock);
    CHECK(run_process(gr1x_cli + " verify " + spec + " " + out).exit_code == 0);
}

TEST_CASE("synth and counter write every format they list", "[cli][machines][formats]") {
    auto aut = run_process(gr1x_cli + " synth --output-format aut " + delivery);
    CHECK(aut.exit_code == 10);
    CHECK(first_line(aut.out).rfind("State 0 with rank 0 -> <door_open:", 0) == 0);
    CHECK(contains(aut.out, "\tWith successors : "));

    auto slugs = run_process(gr1x_cli + " synth --output-format slugs-json " + delivery);
    CHECK(slugs.exit_code == 10);
    const json sj = json::parse(slugs.out);
    CHECK(sj.at("variables")[0] == "door_open");
    CHECK(sj.at("variables")[1] == "x@0.0.4");
    CHECK(sj.at("nodes").at("0").contains("trans"));

    auto gr1c = run_process(gr1x_cli + " synth --output-format gr1c-json " + delivery);
    CHECK(gr1c.exit_code == 10);
    const json gj = json::parse(gr1c.out);
    CHECK(gj.at("ENV")[0].at("door_open") == "boolean");
    CHECK(gj.at("SYS")[0].at("x") == json::array({0, 4}));
    CHECK(gj.at("nodes").at("0").contains("rgrad"));

    const std::string u = write_temp("formats_u.structuredslugs", unrealizable);
    auto caut = run_process(gr1x_cli + " counter --output-format aut " + u);
    CHECK(caut.exit_code == 20);
    CHECK(first_line(caut.out).rfind("State 0 with rank (", 0) == 0);
    CHECK(run_process(gr1x_cli + " counter --output-format slugs-json " + u).exit_code == 2);
    CHECK(run_process(gr1x_cli + " synth --output-format pdf " + delivery).exit_code == 2);
}

TEST_CASE("dot output renders with Graphviz", "[cli][machines][formats]") {
    const std::string u = write_temp("dot_u.structuredslugs", unrealizable);
    auto s = run_process(gr1x_cli + " synth --output-format dot " + delivery);
    auto c = run_process(gr1x_cli + " counter --output-format dot " + u);
    REQUIRE(s.exit_code == 10);
    REQUIRE(c.exit_code == 20);
    CHECK(first_line(s.out) == "digraph strategy {");
    CHECK(first_line(c.out) == "digraph counterstrategy {");
    CHECK(contains(s.out, "x=0, y=0"));
    CHECK(contains(c.out, "blocks goal 0"));
    if (!have_graphviz()) {
        WARN("skipped the rendering: Graphviz's dot is not installed");
        return;
    }
    for (const auto& [name, text] : {std::pair{"strategy", s.out}, std::pair{"counter", c.out}}) {
        auto svg = run_process("dot -Tsvg " + write_temp(std::string(name) + ".dot", text));
        INFO(svg.err);
        CHECK(svg.exit_code == 0);
        CHECK(contains(svg.out, "<svg"));
        CHECK(svg.err.empty());
    }
}
