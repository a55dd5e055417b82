// restrict_spec, minimal cores and explanations of system failures: hand-made specs, the
// paper's examples and random specs.

#include "support/parse_helpers.hpp"
#include "support/random_spec.hpp"

#include <gr1x/gr1x.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <set>
#include <string>

using namespace gr1x;
using gr1x::test::parse_ok;

namespace {

bool unrealizable(const spec& s, init_mode mode) {
    const game g = compile(s, {.threads = 1});
    return !solve(g, {.init = mode, .threads = 1, .record_ranks = false}).realizable;
}

// The spec without the conjuncts of `drop`.
spec without(const spec& s, const std::vector<conjunct_ref>& drop) {
    return restrict_spec(s, [&](conjunct_ref c) { return std::find(drop.begin(), drop.end(), c) == drop.end(); });
}

// The spec that keeps, of the candidates, only the core.
spec keeping(const spec& s, const std::vector<conjunct_ref>& candidates, const std::vector<conjunct_ref>& core) {
    std::vector<conjunct_ref> drop;
    for (conjunct_ref c : candidates)
        if (std::find(core.begin(), core.end(), c) == core.end()) drop.push_back(c);
    return without(s, drop);
}

std::vector<conjunct_ref> all_of(const spec& s, std::initializer_list<section> sections) {
    std::vector<conjunct_ref> out;
    for (section sec : sections)
        for (std::uint32_t k = 0; k < s[sec].size(); ++k) out.push_back({sec, k});
    return out;
}

std::vector<std::string> texts(const spec& s, const std::vector<conjunct_ref>& refs) {
    std::vector<std::string> out;
    for (conjunct_ref c : refs) out.push_back(s[c.in][c.index].text);
    return out;
}

parse_result parse_paper(const std::string& name) {
    parse_result p = parse_file(std::string(GR1X_SPECS_DIR) + "/paper/" + name, input_format::ltlmop);
    REQUIRE(p.spec);
    return p;
}

}  // namespace

TEST_CASE("restrict_spec keeps the accepted conjuncts in order, and the variables", "[core]") {
    const spec s = parse_ok(R"([INPUT]
a
[OUTPUT]
b
c
[SYS_INIT]
!b
!c
[SYS_TRANS]
b' -> a
c' -> b
b' | c'
[SYS_LIVENESS]
b
)",
                            input_format::structuredslugs);
    const spec r = restrict_spec(s, [](conjunct_ref c) { return c.in != section::sys_trans || c.index != 1; });
    REQUIRE(r.variables.size() == s.variables.size());
    CHECK(r.variables[1].name == "b");
    CHECK(r[section::sys_init].size() == 2);
    CHECK(r[section::sys_liveness].size() == 1);
    REQUIRE(r[section::sys_trans].size() == 2);
    CHECK(r[section::sys_trans][0].text == "b' -> a");
    CHECK(r[section::sys_trans][1].text == "b' | c'");
    CHECK(r[section::sys_trans][1].formula == s[section::sys_trans][2].formula);

    const spec none = restrict_spec(s, [](conjunct_ref) { return false; });
    for (section sec : all_sections) CHECK(none[sec].empty());
    CHECK(none.variables.size() == 3);
}

TEST_CASE("minimal_core leaves irrelevant guarantees out", "[core]") {
    // The environment keeps `a` low, and `b` must copy it, so goal `b` fails; `c` is free.
    const spec s = parse_ok(R"([INPUT]
a
[OUTPUT]
b
c
[SYS_INIT]
!c
[SYS_TRANS]
b' <-> a'
c' | !c
[SYS_LIVENESS]
c
b
)",
                            input_format::structuredslugs);
    const std::vector<conjunct_ref> candidates = all_of(s, {section::sys_init, section::sys_trans, section::sys_liveness});
    std::size_t calls = 0;
    const auto core = minimal_core(s, candidates, [&](const spec& t) {
        ++calls;
        return unrealizable(t, init_mode::ae);
    });
    CHECK(texts(s, core) == std::vector<std::string>{"b' <-> a'", "b"});
    CHECK(core == std::vector<conjunct_ref>{{section::sys_trans, 0}, {section::sys_liveness, 1}});
    // One test per sentence, and one more for `b' <-> a'`, kept before later removals.
    CHECK(calls == 5 + 1);

    // Conjuncts that are not candidates stay whatever happens.
    const auto only_goals = minimal_core(s, all_of(s, {section::sys_liveness}),
                                         [](const spec& t) { return unrealizable(t, init_mode::ae); });
    CHECK(only_goals == std::vector<conjunct_ref>{{section::sys_liveness, 1}});
}

TEST_CASE("minimal_core removes a sentence with all its conjuncts, and the topology as a whole", "[core]") {
    const parse_result p = parse_paper("example2_firefighting.spec");
    const spec& s = *p.spec;
    const std::vector<conjunct_ref> candidates = all_of(s, {section::sys_init, section::sys_trans, section::sys_liveness});
    std::vector<spec> tested;
    const auto core = minimal_core(s, candidates, [&](const spec& t) {
        tested.push_back(t);
        return unrealizable(t, init_mode::all);
    });
    REQUIRE(unrealizable(keeping(s, candidates, core), init_mode::all));
    // Each test removes whole sentences: both conjuncts of "Robot starts in porch with false"
    // or neither, and all topology conjuncts or none.
    for (const spec& t : tested) {
        const std::size_t init = t[section::sys_init].size();
        CHECK((init == 0 || init == s[section::sys_init].size()));
        std::size_t topology = 0;
        for (const conjunct& c : t[section::sys_trans]) topology += c.text.starts_with("topology:") ? 1 : 0;
        CHECK((topology == 0 || topology == 6));
    }
    // Under init `all`, dropping "Robot starts in porch with false" admits a start on the
    // porch with the radio on, which is stuck at once: two sentences suffice then.
    CHECK(texts(s, core) == std::vector<std::string>{
                                "If you did not activate carrying_item then always not porch",
                                "If you are activating radio or you were activating radio then stay there"});

    // With the initial condition kept, the radio must be forced on by the person.
    const auto safety_core = minimal_core(s, all_of(s, {section::sys_trans, section::sys_liveness}),
                                          [](const spec& t) { return unrealizable(t, init_mode::all); });
    CHECK(texts(s, safety_core) == std::vector<std::string>{
                                       "If you did not activate carrying_item then always not porch",
                                       "Do radio if and only if you are sensing person",
                                       "If you are activating radio or you were activating radio then stay there"});
}

TEST_CASE("random specs: the core fails and each of its sentences is needed", "[core][random]") {
    std::size_t checked = 0;
    for (std::uint64_t seed = 1; checked < 300 && seed < 20000; ++seed) {
        const test::random_spec r = test::make_random_spec(seed);
        const spec s = parse_ok(r.text, r.format);
        if (!unrealizable(s, init_mode::all)) continue;
        ++checked;
        INFO("seed " << seed << "\n" << r.text);
        const std::vector<conjunct_ref> candidates = all_of(s, {section::sys_init, section::sys_trans, section::sys_liveness});
        const auto fails = [](const spec& t) { return unrealizable(t, init_mode::all); };
        const auto core = minimal_core(s, candidates, fails);
        CHECK(std::is_sorted(core.begin(), core.end()));
        const spec kept = keeping(s, candidates, core);
        REQUIRE(fails(kept));
        // A sentence is a source line here (both slugs formats have one conjunct per line).
        std::map<std::uint32_t, std::vector<conjunct_ref>> sentences;
        for (conjunct_ref c : core) sentences[s[c.in][c.index].where.line].push_back(c);
        for (const auto& [line, conjuncts] : sentences) {
            INFO("without line " << line);
            std::vector<conjunct_ref> smaller;
            for (conjunct_ref c : core)
                if (std::find(conjuncts.begin(), conjuncts.end(), c) == conjuncts.end()) smaller.push_back(c);
            CHECK_FALSE(fails(keeping(s, candidates, smaller)));
        }
    }
    CHECK(checked == 300);
}

TEST_CASE("explain_system_failure: Example 2's forced deadlock", "[core]") {
    const parse_result p = parse_paper("example2_firefighting.spec");
    const spec& s = *p.spec;
    const explanation e = explain_system_failure(s, init_mode::all);
    const std::uint32_t person = *s.find_variable("person");
    const std::uint32_t location = *p.location_variable;
    auto region_names = [&](std::int64_t loc) {
        std::set<std::string> names;
        for (std::uint32_t r : p.workspace->locations.at(static_cast<std::size_t>(loc)).regions)
            names.insert(p.workspace->regions[r].name);
        return names;
    };
    // The robot starts on the porch; seeing a person there at once leaves it no reply.
    REQUIRE(e.play.size() == 1);
    CHECK(region_names(e.play[0][location]).contains("porch"));
    CHECK(e.play[0][person] == 0);
    REQUIRE(e.final_inputs.size() == s.variables.size());
    CHECK(e.final_inputs[person] == 1);
    CHECK(texts(s, e.blocking) == std::vector<std::string>{
                                      "If you did not activate carrying_item then always not porch",
                                      "Do radio if and only if you are sensing person",
                                      "If you are activating radio or you were activating radio then stay there"});
    for (conjunct_ref c : e.blocking) CHECK(c.in == section::sys_trans);
    CHECK(e.trap.empty());
    CHECK_FALSE(e.unreached_goal);
}

TEST_CASE("explain_system_failure: the shortest forcing play, the system lasting longest", "[core]") {
    // While `a` holds the counter must go up by one or two; it overflows after three steps at
    // best. A system in a hurry would jump by two.
    const spec s = parse_ok(R"([INPUT]
a
[OUTPUT]
x:0...3
[SYS_INIT]
x = 0
[SYS_TRANS]
a' -> (x' = x + 1 | x' = x + 2)
!a' -> x' = 0
)",
                            input_format::structuredslugs);
    const explanation e = explain_system_failure(s, init_mode::ae);
    REQUIRE(e.play.size() == 4);
    for (std::size_t k = 0; k < 4; ++k) CHECK(e.play[k][1] == static_cast<std::int64_t>(k));
    for (std::size_t k = 1; k < 4; ++k) CHECK(e.play[k][0] == 1);
    CHECK(e.final_inputs == valuation{1, 3});
    CHECK(e.blocking == std::vector<conjunct_ref>{{section::sys_trans, 0}});
}

TEST_CASE("explain_system_failure: an initial input without an allowed output", "[core]") {
    const spec s = parse_ok(R"([INPUT]
a
[OUTPUT]
b
c
[SYS_INIT]
b <-> a
!c
!b
)",
                            input_format::structuredslugs);
    const explanation e = explain_system_failure(s, init_mode::ae);
    CHECK(e.play.empty());
    CHECK(e.final_inputs == valuation{1, 0, 0});
    CHECK(e.blocking == std::vector<conjunct_ref>{{section::sys_init, 0}, {section::sys_init, 2}});
}

TEST_CASE("explain_system_failure: Listing 2's livelock trap", "[core]") {
    const parse_result p = parse_paper("listing2_unrealizable.spec");
    const spec& s = *p.spec;
    const explanation e = explain_system_failure(s, init_mode::all);
    CHECK(e.play.empty());
    CHECK(e.blocking.empty());
    const std::uint32_t fire = *s.find_variable("fire");
    const std::uint32_t person = *s.find_variable("person");
    const std::uint32_t location = *p.location_variable;
    std::set<std::string> visited;
    REQUIRE_FALSE(e.trap.empty());
    for (const valuation& v : e.trap) {
        std::set<std::string> names;
        for (std::uint32_t r : p.workspace->locations.at(static_cast<std::size_t>(v[location])).regions)
            names.insert(p.workspace->regions[r].name);
        CHECK((names.contains("deck") || names.contains("bedroom")));
        visited.insert(names.begin(), names.end());
    }
    CHECK(visited == std::set<std::string>{"deck", "bedroom"});
    // The environment shows fire and a person by turns (never both, as it assumes).
    std::set<std::pair<std::int64_t, std::int64_t>> inputs;
    for (const valuation& v : e.recurring_inputs) {
        inputs.insert({v[fire], v[person]});
        CHECK(v[location] == s.variables[location].low);
    }
    CHECK(inputs == std::set<std::pair<std::int64_t, std::int64_t>>{{1, 0}, {0, 1}});
    REQUIRE(e.unreached_goal);
    CHECK(*e.unreached_goal == 0);
    CHECK(s[section::sys_liveness][0].text == "Visit porch");
}

TEST_CASE("explain_system_failure: nothing to explain when the system wins", "[core]") {
    const parse_result p = parse_paper("listing1_firefighting.spec");
    REQUIRE_FALSE(unrealizable(*p.spec, init_mode::all));
    const explanation e = explain_system_failure(*p.spec, init_mode::all);
    CHECK(e.play.empty());
    CHECK(e.final_inputs.empty());
    CHECK(e.blocking.empty());
    CHECK(e.trap.empty());
    CHECK(e.recurring_inputs.empty());
    CHECK_FALSE(e.unreached_goal);
}
