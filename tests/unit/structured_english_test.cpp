// LTLMoP's structured English (reference/ltlmop.md §b): every verified row of the tables in
// §b.3 as sentence -> section and formula, the error classes, goal indices and the
// firefighting spec's line map (§b.7). Expected formulas are built in the same expr_store, which
// hash-conses them, so equal formulas have equal ids.

#include "ltlmop/structured_english.hpp"

#include <gr1x/gr1x.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace gr1x;
using namespace gr1x::detail;

namespace {

// Six rooms, one location each; three sensors and four robot propositions.
struct english_fixture {
    spec s;
    english_vocabulary v;
    std::vector<diagnostic> warnings;

    english_fixture() {
        for (const char* n : {"person", "fire", "hazardous_item"}) declare(n, player::env, v.sensors);
        for (const char* n : {"radio", "pick_up", "drop", "carrying_item"}) declare(n, player::sys, v.robot_props);
        v.location_variable = static_cast<std::uint32_t>(s.variables.size());
        s.variables.push_back({"location", player::sys, expr_type::integer, 0, 5, {}});
        std::uint32_t k = 0;
        for (const char* r : {"porch", "living", "kitchen", "deck", "dining", "bedroom"}) v.regions.push_back({r, {k++}});
        v.file = "test.spec";
    }
    void declare(const char* name, player owner, std::vector<std::uint32_t>& list) {
        list.push_back(static_cast<std::uint32_t>(s.variables.size()));
        s.variables.push_back({name, owner, expr_type::boolean, 0, 1, {}});
    }

    expr_id value(const std::string& name, bool next) {
        for (const auto& r : v.regions)
            if (r.name == name) {
                expr_id any = s.exprs.boolean(false);
                for (std::uint32_t k : r.locations)
                    any = s.exprs.disjunction(any, s.exprs.equal(s.exprs.variable(v.location_variable, expr_type::integer, next),
                                                                 s.exprs.integer(k)));
                return any;
            }
        const auto var = s.find_variable(name);
        REQUIRE(var);
        return s.exprs.variable(*var, expr_type::boolean, next);
    }
    expr_id now(const std::string& name) { return value(name, false); }
    expr_id next(const std::string& name) { return value(name, true); }
    expr_id stay() {
        return s.exprs.equal(s.exprs.variable(v.location_variable, expr_type::integer, true),
                             s.exprs.variable(v.location_variable, expr_type::integer, false));
    }
    expr_id no(expr_id a) { return s.exprs.negation(a); }
    expr_id both(expr_id a, expr_id b) { return s.exprs.conjunction(a, b); }
    expr_id either(expr_id a, expr_id b) { return s.exprs.disjunction(a, b); }
    expr_id implies(expr_id a, expr_id b) { return s.exprs.implication(a, b); }
    expr_id iff(expr_id a, expr_id b) { return s.exprs.equivalence(a, b); }

    // Reads the sentences as lines 1, 2, ... of a Spec text, after clearing the sections.
    std::vector<diagnostic> read(const std::vector<std::string>& sentences) {
        for (auto& sec : s.sections) sec.clear();
        warnings.clear();
        std::vector<spec_sentence_line> lines;
        std::uint32_t n = 0;
        for (const std::string& t : sentences) {
            ++n;
            lines.push_back({{n + 40, 1, t}, n});
        }
        return translate_structured_english(lines, v, s, warnings);
    }

    std::size_t conjunct_count() const {
        std::size_t n = 0;
        for (const auto& sec : s.sections) n += sec.size();
        return n;
    }

    // The one conjunct that `sentence` makes (after the sentences of `before`).
    std::pair<section, expr_id> only(const std::string& sentence, std::vector<std::string> before = {}) {
        before.push_back(sentence);
        const std::vector<diagnostic> errors = read(before);
        INFO(sentence << (errors.empty() ? "" : ": " + errors[0].message));
        REQUIRE(errors.empty());
        REQUIRE(conjunct_count() == 1);
        for (section sec : all_sections)
            if (!s[sec].empty()) return {sec, s[sec][0].formula};
        return {};
    }

    // The message of the single error that `sentence` gives.
    std::string error(const std::string& sentence, std::vector<std::string> before = {}) {
        before.push_back(sentence);
        const std::vector<diagnostic> errors = read(before);
        INFO(sentence);
        REQUIRE(errors.size() == 1);
        CHECK(errors[0].where.line == 40 + before.size());
        CHECK(errors[0].where.file == "test.spec");
        CHECK(errors[0].message.find("\"" + sentence + "\"") != std::string::npos);
        return errors[0].message;
    }

    std::vector<expr_id> formulas(section sec) const {
        std::vector<expr_id> out;
        for (const conjunct& c : s[sec]) out.push_back(c.formula);
        return out;
    }
};

using sf = std::pair<section, expr_id>;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("english: initial conditions", "[english]") {
    english_fixture f;
    CHECK(f.only("Env starts with false") ==
          sf{section::env_init, f.both(f.both(f.no(f.now("person")), f.no(f.now("fire"))), f.no(f.now("hazardous_item")))});
    CHECK(f.only("Environment starts with true") ==
          sf{section::env_init, f.both(f.both(f.now("person"), f.now("fire")), f.now("hazardous_item"))});
    CHECK(f.only("Env starts with person and not fire") == sf{section::env_init, f.both(f.now("person"), f.no(f.now("fire")))});
    const expr_id all_off = f.both(f.both(f.both(f.no(f.now("radio")), f.no(f.now("pick_up"))), f.no(f.now("drop"))),
                                   f.no(f.now("carrying_item")));
    CHECK(f.only("Robot starts with false") == sf{section::sys_init, all_off});
    CHECK(f.only("Robot starts with radio and not drop") == sf{section::sys_init, f.both(f.now("radio"), f.no(f.now("drop")))});
    CHECK(f.only("Robot starts in porch") == sf{section::sys_init, f.now("porch")});
    CHECK(f.only("You start in porch or deck") == sf{section::sys_init, f.either(f.now("porch"), f.now("deck"))});
    CHECK(f.only("Robot starts in any rooms", {"Group rooms is porch, deck"}) ==
          sf{section::sys_init, f.either(f.now("porch"), f.now("deck"))});
    CHECK(f.only("Robot starts in all rooms", {"Group rooms is porch, deck"}) ==
          sf{section::sys_init, f.both(f.now("porch"), f.now("deck"))});

    // Both parts of `starts in R with ...`, regions not included in `false`.
    REQUIRE(f.read({"Robot starts in porch with false"}).empty());
    CHECK(f.formulas(section::sys_init) == std::vector<expr_id>{f.now("porch"), all_off});

    // Nothing to say when there are no sensors (HEAD).
    english_fixture none;
    none.v.sensors.clear();
    REQUIRE(none.read({"Env starts with false"}).empty());
    CHECK(none.conjunct_count() == 0);
}

TEST_CASE("english: plain safety takes the section of its first proposition, all next-step", "[english]") {
    english_fixture f;
    CHECK(f.only("Always porch") == sf{section::sys_trans, f.next("porch")});
    CHECK(f.only("Always not porch") == sf{section::sys_trans, f.no(f.next("porch"))});
    CHECK(f.only("Do radio") == sf{section::sys_trans, f.next("radio")});
    CHECK(f.only("Do not radio") == sf{section::sys_trans, f.no(f.next("radio"))});
    CHECK(f.only("Always radio or pick_up") == sf{section::sys_trans, f.either(f.next("radio"), f.next("pick_up"))});
    CHECK(f.only("Always (porch or deck or kitchen)") ==
          sf{section::sys_trans, f.either(f.either(f.next("porch"), f.next("deck")), f.next("kitchen"))});
    CHECK(f.only("Always person") == sf{section::env_trans, f.next("person")});
    CHECK(f.only("Sense person") == sf{section::env_trans, f.next("person")});
    CHECK(f.only("Always person and not person") == sf{section::env_trans, f.both(f.next("person"), f.no(f.next("person")))});
    CHECK(f.only("Always not (person and fire)") == sf{section::env_trans, f.no(f.both(f.next("person"), f.next("fire")))});
    CHECK(f.only("Always person iff fire") == sf{section::env_trans, f.iff(f.next("person"), f.next("fire"))});
    CHECK(f.only("Always radio implies not drop") == sf{section::sys_trans, f.implies(f.next("radio"), f.no(f.next("drop")))});
    CHECK(f.only("Always TRUE") == sf{section::sys_trans, f.s.exprs.boolean(true)});
}

TEST_CASE("english: the paper's wordings that HEAD rejects, and a final period", "[english]") {
    english_fixture f;
    CHECK(f.only("Always do not radio") == sf{section::sys_trans, f.no(f.next("radio"))});
    CHECK(f.only("Always do not (fire and person)") == sf{section::env_trans, f.no(f.both(f.next("fire"), f.next("person")))});
    CHECK(f.only("Sense person and do not sense person") == sf{section::env_trans, f.both(f.next("person"), f.no(f.next("person")))});
    CHECK(f.only("If you were in porch then do not person and do person") ==
          sf{section::env_trans, f.implies(f.now("porch"), f.both(f.no(f.next("person")), f.next("person")))});
    CHECK(f.only("Go to porch.") == sf{section::sys_liveness, f.now("porch")});
    CHECK(f.only("ALWAYS NOT porch") == sf{section::sys_trans, f.no(f.next("porch"))});
}

TEST_CASE("english: plain liveness reads the current step", "[english]") {
    english_fixture f;
    for (const char* s : {"Visit porch", "Go to porch", "Infinitely often porch"})
        CHECK(f.only(s) == sf{section::sys_liveness, f.now("porch")});
    CHECK(f.only("Infinitely often do radio") == sf{section::sys_liveness, f.now("radio")});
    CHECK(f.only("Visit porch and radio") == sf{section::sys_liveness, f.both(f.now("porch"), f.now("radio"))});
    CHECK(f.only("Infinitely often person") == sf{section::env_liveness, f.now("person")});
    CHECK(f.only("Infinitely often sense fire") == sf{section::env_liveness, f.now("fire")});
    CHECK(f.only("Visit not person") == sf{section::env_liveness, f.no(f.now("person"))});
    // Mixing is allowed in goals; the first proposition decides.
    CHECK(f.only("Visit person and porch") == sf{section::env_liveness, f.both(f.now("person"), f.now("porch"))});

    for (const char* s : {"Go to porch and stay there", "Go to porch and stay"}) {
        INFO(s);
        REQUIRE(f.read({s}).empty());
        CHECK(f.formulas(section::sys_liveness) == std::vector<expr_id>{f.now("porch")});
        CHECK(f.formulas(section::sys_trans) == std::vector<expr_id>{f.implies(f.now("porch"), f.stay())});
    }
}

TEST_CASE("english: conditionals and the tense rules", "[english]") {
    english_fixture f;
    // Env safety reads the robot's current value whatever the tense; the present one warns.
    CHECK(f.only("If you were in porch then do not person") == sf{section::env_trans, f.implies(f.now("porch"), f.no(f.next("person")))});
    CHECK(f.warnings.empty());
    CHECK(f.only("If you are in porch then do not person") == sf{section::env_trans, f.implies(f.now("porch"), f.no(f.next("person")))});
    REQUIRE(f.warnings.size() == 1);
    CHECK(f.warnings[0].where.line == 41);
    CHECK(contains(f.warnings[0].message, "current value"));
    CHECK(f.only("If you are in porch then do radio") == sf{section::sys_trans, f.implies(f.next("porch"), f.next("radio"))});
    CHECK(f.only("If you were in porch then do radio") == sf{section::sys_trans, f.implies(f.now("porch"), f.next("radio"))});

    CHECK(f.only("If you are sensing person then do porch") == sf{section::sys_trans, f.implies(f.next("person"), f.next("porch"))});
    CHECK(f.only("If you sensed person then do radio") == sf{section::sys_trans, f.implies(f.now("person"), f.next("radio"))});
    CHECK(f.only("If you were sensing person then do radio") == sf{section::sys_trans, f.implies(f.now("person"), f.next("radio"))});
    CHECK(f.only("If you did not activate carrying_item then always not porch") ==
          sf{section::sys_trans, f.implies(f.no(f.now("carrying_item")), f.no(f.next("porch")))});
    CHECK(f.only("If you activated radio then do not fire") == sf{section::env_trans, f.implies(f.now("radio"), f.no(f.next("fire")))});
    CHECK(f.only("If you are sensing person then do not fire") ==
          sf{section::env_trans, f.implies(f.next("person"), f.no(f.next("fire")))});
    CHECK(f.only("If you are sensing person and you were in porch then do radio") ==
          sf{section::sys_trans, f.implies(f.both(f.next("person"), f.now("porch")), f.next("radio"))});
    CHECK(f.only("If you are sensing person or fire then do radio") ==
          sf{section::sys_trans, f.implies(f.either(f.next("person"), f.next("fire")), f.next("radio"))});
    CHECK(f.only("Do pick_up if and only if you are sensing hazardous_item and you are not activating carrying_item") ==
          sf{section::sys_trans, f.iff(f.both(f.next("hazardous_item"), f.no(f.next("carrying_item"))), f.next("pick_up"))});
    CHECK(f.only("Do radio if and only if you were in porch") == sf{section::sys_trans, f.iff(f.now("porch"), f.next("radio"))});
    CHECK(f.only("Do radio unless you are sensing fire") == sf{section::sys_trans, f.either(f.next("radio"), f.next("fire"))});
    CHECK(f.only("If you are activating radio or you were activating radio then stay there") ==
          sf{section::sys_trans, f.implies(f.either(f.next("radio"), f.now("radio")), f.stay())});
    CHECK(f.only("If you are in porch then stay there") == sf{section::sys_trans, f.implies(f.next("porch"), f.stay())});
    CHECK(f.only("If you are not activating carrying_item and you are not activating radio then visit porch") ==
          sf{section::sys_liveness, f.implies(f.both(f.no(f.now("carrying_item")), f.no(f.now("radio"))), f.now("porch"))});
    CHECK(f.only("If you are in porch then infinitely often person") ==
          sf{section::env_liveness, f.implies(f.now("porch"), f.now("person"))});
    CHECK(f.only("If start of person then do radio") ==
          sf{section::sys_trans, f.implies(f.both(f.no(f.now("person")), f.next("person")), f.next("radio"))});
    CHECK(f.only("If end of person then do radio") ==
          sf{section::sys_trans, f.implies(f.both(f.now("person"), f.no(f.next("person"))), f.next("radio"))});
    CHECK(f.only("If you were in porch or you were in deck then do not fire") ==
          sf{section::env_trans, f.implies(f.either(f.now("porch"), f.now("deck")), f.no(f.next("fire")))});
    CHECK(f.only("If you are in any rooms then do radio", {"Group rooms is porch, deck"}) ==
          sf{section::sys_trans, f.implies(f.either(f.next("porch"), f.next("deck")), f.next("radio"))});
    CHECK(f.only("If you are in all rooms then do radio", {"Group rooms is porch, deck"}) ==
          sf{section::sys_trans, f.implies(f.both(f.next("porch"), f.next("deck")), f.next("radio"))});

    // Bare text before any phrase is current; `and` binds before `or`; a tense phrase followed
    // by an edge phrase adds nothing.
    CHECK(f.only("If radio and not drop then do pick_up") ==
          sf{section::sys_trans, f.implies(f.both(f.now("radio"), f.no(f.now("drop"))), f.next("pick_up"))});
    CHECK(f.only("Do radio if and only if start of person and you are not activating drop or end of fire") ==
          sf{section::sys_trans,
             f.iff(f.either(f.both(f.both(f.no(f.now("person")), f.next("person")), f.no(f.next("drop"))),
                            f.both(f.now("fire"), f.no(f.next("fire")))),
                   f.next("radio"))});
    CHECK(f.only("If you were activating start of drop then stay there") ==
          sf{section::sys_trans, f.implies(f.both(f.no(f.now("drop")), f.next("drop")), f.stay())});
    CHECK(f.only("If you are not activating radio and pick_up then do drop") ==
          sf{section::sys_trans, f.implies(f.no(f.both(f.next("radio"), f.next("pick_up"))), f.next("drop"))});

    // `go to R and stay there` under a condition: a liveness-type (current) condition on both.
    REQUIRE(f.read({"If you are sensing fire then go to porch and stay there"}).empty());
    CHECK(f.formulas(section::sys_trans) == std::vector<expr_id>{f.implies(f.now("fire"), f.implies(f.now("porch"), f.stay()))});
    CHECK(f.formulas(section::sys_liveness) == std::vector<expr_id>{f.implies(f.now("fire"), f.now("porch"))});
}

TEST_CASE("english: groups and quantifiers", "[english]") {
    english_fixture f;
    const std::string rooms = "Group rooms is porch, deck";
    REQUIRE(f.read({rooms, "Always not all rooms"}).empty());
    CHECK(f.formulas(section::sys_trans) == std::vector<expr_id>{f.no(f.next("porch")), f.no(f.next("deck"))});
    CHECK(f.only("Go to any rooms", {rooms}) == sf{section::sys_liveness, f.either(f.now("porch"), f.now("deck"))});
    CHECK(f.only("Visit any room", {rooms}) == sf{section::sys_liveness, f.either(f.now("porch"), f.now("deck"))});  // singular alias
    REQUIRE(f.read({rooms, "If you are sensing fire then visit all rooms"}).empty());
    CHECK(f.formulas(section::sys_liveness) ==
          std::vector<expr_id>{f.implies(f.now("fire"), f.now("porch")), f.implies(f.now("fire"), f.now("deck"))});
    // In set/reset events the group is substituted in place.
    REQUIRE(f.read({rooms, "radio is set on any rooms and reset on false"}).empty());
    CHECK(f.s[section::sys_trans].at(0).formula ==
          f.implies(f.both(f.either(f.now("porch"), f.now("deck")), f.no(f.s.exprs.boolean(false))), f.next("radio")));

    // An empty group is FALSE.
    CHECK(f.only("Visit all nothing", {"Group nothing is empty"}) == sf{section::sys_liveness, f.s.exprs.boolean(false)});
    CHECK(f.only("If you are in any nothing then do radio", {"Group nothing is empty"}) ==
          sf{section::sys_trans, f.implies(f.s.exprs.boolean(false), f.next("radio"))});

    // Visit all rooms: one goal per member, all with the sentence's spec_line.
    REQUIRE(f.read({"Group rooms is living, bedroom, deck, kitchen, dining", "Visit porch", "visit all rooms"}).empty());
    const auto& goals = f.s[section::sys_liveness];
    REQUIRE(goals.size() == 6);
    CHECK(goals[0].spec_line == 2);
    for (std::size_t k = 1; k < 6; ++k) {
        CHECK(goals[k].spec_line == 3);
        CHECK(goals[k].text == "visit all rooms");
        CHECK(goals[k].where.line == 43);
    }
    CHECK(goals[1].formula == f.now("living"));
    CHECK(goals[5].formula == f.now("dining"));
}

TEST_CASE("english: set/reset, toggle and after-each-time macros", "[english]") {
    english_fixture f;
    REQUIRE(f.read({"carrying_item is set on pick_up and reset on drop"}).empty());
    const expr_id p = f.now("carrying_item"), p1 = f.next("carrying_item"), on = f.now("pick_up"), off = f.now("drop");
    CHECK(f.formulas(section::sys_trans) ==
          std::vector<expr_id>{f.implies(f.both(on, f.no(off)), p1), f.implies(off, f.no(p1)), f.implies(f.both(p, f.no(off)), p1),
                               f.implies(f.both(f.no(p), f.no(on)), f.no(p1))});
    for (const conjunct& c : f.s[section::sys_trans]) CHECK(c.spec_line == 1);

    // Sensors in events are next-step.
    REQUIRE(f.read({"radio is set on person and reset on false"}).empty());
    CHECK(f.s[section::sys_trans].at(0).formula == f.implies(f.both(f.next("person"), f.no(f.s.exprs.boolean(false))), f.next("radio")));

    REQUIRE(f.read({"radio is toggled when end of person"}).empty());
    const expr_id r = f.now("radio"), r1 = f.next("radio"), ev = f.both(f.now("person"), f.no(f.next("person")));
    CHECK(f.formulas(section::sys_trans) ==
          std::vector<expr_id>{f.implies(f.both(r, ev), f.no(r1)), f.implies(f.both(f.no(r), ev), r1),
                               f.implies(f.both(r, f.no(ev)), r1), f.implies(f.both(f.no(r), f.no(ev)), f.no(r1))});

    const std::size_t variables = f.s.variables.size();
    REQUIRE(f.read({"After each time you are sensing person, visit porch"}).empty());
    REQUIRE(f.s.variables.size() == variables + 1);
    const variable& m = f.s.variables.back();
    CHECK(m.name == "m_you_are_sensing_person");
    CHECK(m.owner == player::sys);
    CHECK(m.type == expr_type::boolean);
    const auto mi = static_cast<std::uint32_t>(variables);
    const expr_id m0 = f.s.exprs.variable(mi, expr_type::boolean, false), m1 = f.s.exprs.variable(mi, expr_type::boolean, true);
    CHECK(f.formulas(section::sys_trans) ==
          std::vector<expr_id>{f.iff(m1, f.both(f.either(f.next("person"), m0), f.no(f.next("porch")))),
                               f.implies(f.both(f.no(m0), m1), f.stay())});
    CHECK(f.formulas(section::sys_liveness) == std::vector<expr_id>{f.implies(m0, f.now("porch"))});
    // A second memory on the same event gets a fresh name.
    REQUIRE(f.read({"After each time you are sensing person, visit deck"}).empty());
    CHECK(f.s.variables.back().name == "m_you_are_sensing_person_2");
}

TEST_CASE("english: errors name the problem", "[english]") {
    english_fixture f;
    // Mixing env and robot propositions in a safety requirement (ERROR 3).
    CHECK(contains(f.error("Always radio or person"), "mix"));
    CHECK(contains(f.error("If you were in porch then do radio or person"), "'person'"));
    // Unknown words, with a suggestion (ERROR 2/4/8/9).
    CHECK(contains(f.error("Visit kitchn"), "'kitchn' is not a sensor, action, custom proposition or region (did you mean 'kitchen'?)"));
    CHECK(contains(f.error("Always not Porch"), "did you mean 'porch'?"));
    CHECK(contains(f.error("If you are sensing persn then do radio"), "did you mean 'person'?"));
    CHECK(contains(f.error("radio is set on pick_up and reset on dorp"), "did you mean 'drop'?"));
    CHECK(contains(f.error("Visit xyzzy"), "'xyzzy' is not a sensor"));
    CHECK(!contains(f.error("Visit xyzzy"), "did you mean"));
    // A disabled proposition is simply unknown here.
    CHECK(contains(f.error("Always not extinguish"), "'extinguish' is not"));
    // Init: wrong kind, undefined group (ERROR 1).
    CHECK(contains(f.error("Env starts with radio"), "'radio' is a robot proposition, but only sensors"));
    CHECK(contains(f.error("Robot starts with porch"), "'porch' is a region"));
    CHECK(contains(f.error("Robot starts in radio"), "only regions"));
    CHECK(contains(f.error("Robot starts in any floors"), "'floors' is not a group"));
    CHECK(contains(f.error("Visit rooms", {"Group rooms is porch, deck"}), "'rooms' is a group"));
    // The condition cannot be read (ERROR 6).
    CHECK(contains(f.error("If you are in porch you were in deck then do radio"), "needs 'and' or 'or' before 'you were in'"));
    CHECK(contains(f.error("If you are in porch do radio"), "'then'"));
    // Edges (ERROR 8): one proposition, not in goals, sensors only in env safety.
    CHECK(contains(f.error("If start of person and fire then do radio"), "single proposition"));
    CHECK(contains(f.error("If start of person then visit porch"), "cannot guard a goal"));
    CHECK(contains(f.error("If start of radio then do not person"), "takes a sensor"));
    // Set/reset of a sensor or a region (ERROR 11/12).
    CHECK(contains(f.error("person is set on radio and reset on drop"), "'person' is a sensor; only a robot proposition"));
    CHECK(contains(f.error("porch is toggled when person"), "'porch' is a region"));
    // Unresolvable requirement; ANY in safety (ERROR 13).
    CHECK(contains(f.error("If person then radio"), "the requirement 'radio' is not"));
    CHECK(contains(f.error("Always any rooms", {"Group rooms is porch, deck"}), "'any' cannot be used in a safety"));
    // Stay-there misuse (ERROR 14/15).
    CHECK(contains(f.error("Go to person and stay there"), "needs a robot goal"));
    CHECK(contains(f.error("Go to porch and stay there if and only if you are sensing person"), "'if and only if'"));
    CHECK(contains(f.error("Visit porch and stay home"), "'and stay there'"));
    // Unknown sentence forms name the closest ones (ERROR 16).
    const std::string vist = f.error("Vist porch");
    CHECK(contains(vist, "closest forms are \"Visit ...\""));
    CHECK(contains(f.error("Go porch"), "closest forms are \"Go to R [and stay there]\""));
    CHECK(contains(f.error("radio is set to pick_up"), "closest forms are \"P is set on ... and reset on ...\""));
    CHECK(contains(f.error("Robot begins in porch"), "\"Robot starts in R [with ...]\""));
    // Leftovers, characters, parentheses.
    CHECK(contains(f.error("Always porch radio"), "unexpected 'radio'"));
    CHECK(contains(f.error("Always porch & radio"), "unexpected character '&'"));
    CHECK(contains(f.error("Always (porch or deck"), "')' is missing"));
    CHECK(contains(f.error("Always not"), "ends where a proposition or region is expected"));
    CHECK(contains(f.error("Group porch is deck"), "'porch' is already a region"));
    CHECK(contains(f.error("Group rooms is porch, kitchn"), "did you mean 'kitchen'?"));
}

TEST_CASE("english: a failed sentence adds nothing and the others are still read", "[english]") {
    english_fixture f;
    const std::size_t variables = f.s.variables.size();
    const std::vector<diagnostic> errors =
        f.read({"# a comment", "", "Visit porch", "Robot starts in porch with person", "After each time person, visit kitchn", "Always deck"});
    REQUIRE(errors.size() == 2);
    CHECK(errors[0].where.line == 44);
    CHECK(errors[0].where.column == 1);
    CHECK(errors[1].where.line == 45);
    CHECK(f.s[section::sys_init].empty());
    CHECK(f.s.variables.size() == variables);
    CHECK(f.formulas(section::sys_liveness) == std::vector<expr_id>{f.now("porch")});
    CHECK(f.formulas(section::sys_trans) == std::vector<expr_id>{f.next("deck")});
    CHECK(f.s[section::sys_trans][0].spec_line == 6);
    CHECK(f.s[section::sys_trans][0].text == "Always deck");
}

TEST_CASE("english: locative phrases", "[english]") {
    const auto at = [](std::vector<std::string> texts) {
        std::vector<spec_sentence_line> lines;
        std::uint32_t n = 0;
        for (std::string& t : texts) lines.push_back({{++n, 1, std::move(t)}, n});
        return lines;
    };
    const std::vector<derived_region> found = find_locative_phrases(
        at({"Always not within 40 of porch", "# Visit near living", "Do radio if and only if you are in between porch and deck",
            "Group spots is near deck, between porch and deck", "Visit near deck", "Always not within 2.5 from porch"}));
    REQUIRE(found.size() == 4);
    CHECK(found[0].type == derived_region::kind::near);
    CHECK(found[0].first == "porch");
    CHECK(found[0].distance == 40);
    CHECK(found[1].type == derived_region::kind::between);
    CHECK(found[1].first == "porch");
    CHECK(found[1].second == "deck");
    CHECK(found[2].type == derived_region::kind::near);
    CHECK(found[2].first == "deck");
    CHECK(found[2].distance == 50);
    CHECK(found[3].distance == 2.5);

    // The sentences then use the derived regions by their names.
    english_fixture f;
    for (const derived_region& d : found) f.v.regions.push_back({d.name(), {static_cast<std::uint32_t>(f.v.regions.size() - 6)}});
    CHECK(f.only("Always not within 40 of porch") == sf{section::sys_trans, f.no(f.next(found[0].name()))});
    CHECK(f.only("Do radio if and only if you are in between porch and deck") ==
          sf{section::sys_trans, f.iff(f.next(found[1].name()), f.next("radio"))});
    CHECK(f.only("Visit near deck") == sf{section::sys_liveness, f.now(found[2].name())});
    CHECK(f.only("Visit any spots", {"Group spots is near deck, between porch and deck"}) ==
          sf{section::sys_liveness, f.either(f.now(found[2].name()), f.now(found[1].name()))});
    CHECK(contains(f.error("Visit near kitchn"), "'near kitchn' is not a region of the map"));
}

namespace {
// The Spec text of corpus/ltlmop/firefighting/firefighting.spec, as written.
const char* const firefighting_text = R"(# Initial conditions
Env starts with false
Robot starts in porch with false

# Assumptions about the environment
If you were in porch then do not hazardous_item
If you were in porch then do not person

# Define robot safety including how to pick up
Do pick_up if and only if you are sensing hazardous_item and you are not activating carrying_item
If you are activating pick_up then stay there
carrying_item is set on pick_up and reset on drop
Do drop if and only if you are in porch and you are activating carrying_item

If you did not activate carrying_item then always not porch

# Define when and how to radio
Do radio if and only if you are sensing person
If you are activating radio or you were activating radio then stay there

# Patrol goals
Group rooms is living, bedroom, deck, kitchen, dining
If you are not activating carrying_item and you are not activating radio then visit all rooms
if you are activating carrying_item and you are not activating radio then visit porch)";
}  // namespace

TEST_CASE("english: the firefighting spec gives LTLMoP's line map", "[english]") {
    english_fixture f;
    // As in firefighting.spec: fire is disabled, so it is no variable the sentences may use.
    f.v.sensors = {static_cast<std::uint32_t>(*f.s.find_variable("person")), static_cast<std::uint32_t>(*f.s.find_variable("hazardous_item"))};
    std::vector<std::string> sentences;
    std::istringstream in(firefighting_text);
    for (std::string l; std::getline(in, l);) sentences.push_back(l);
    const std::vector<diagnostic> errors = f.read(sentences);
    for (const diagnostic& d : errors) FAIL(to_string(d));
    CHECK(f.warnings.empty());

    const auto lines = [&](section sec) {
        std::vector<std::uint32_t> out;
        for (const conjunct& c : f.s[sec]) out.push_back(c.spec_line);
        return out;
    };
    const auto distinct = [&](section sec) {
        std::vector<std::uint32_t> out = lines(sec);
        out.erase(std::unique(out.begin(), out.end()), out.end());
        return out;
    };
    using lv = std::vector<std::uint32_t>;
    CHECK(distinct(section::env_init) == lv{2});
    CHECK(distinct(section::sys_init) == lv{3});
    CHECK(distinct(section::env_trans) == lv{6, 7});
    CHECK(distinct(section::sys_trans) == lv{10, 11, 12, 13, 15, 18, 19});
    CHECK(lines(section::sys_trans).size() == 10);  // set/reset makes four
    CHECK(lines(section::sys_liveness) == lv{23, 23, 23, 23, 23, 24});
    CHECK(f.s[section::env_liveness].empty());

    // Without the map's topology the robot may jump anywhere; the spec must still be realizable.
    const solve_result r = solve(compile(f.s), {.init = init_mode::all});
    CHECK(r.realizable);
}

TEST_CASE("english: the corpus's structured specs read without errors", "[english]") {
    // The sentence forms the corpus uses, over this fixture's names.
    english_fixture f;
    const std::vector<diagnostic> errors = f.read({
        "Environment starts with not person and not fire",
        "robot starts in any Corner with false",
        "group Corners is porch,deck,kitchen",
        "robot starts in any Corner with radio and not drop",
        "radio is set on ((drop and porch and person) or (not drop and deck and fire)) and reset on (hazardous_item)",
        "pick_up is toggled on end of radio",
        "if you are sensing (person and radio) then stay there",
        "if you were activating start of carrying_item then stay there",
        "infinitely often delivered and radio",
        "do drop if and only if radio and not pick_up",
        "if radio then do drop",
        "If you are not activating radio then go to porch and stay there",
        "If you are not activating drop and you are activating radio then go to any Corners",
        "do pick_up if and only if start of radio and you are not activating drop or start of drop and you are not activating drop",
        "if you are not sensing person or fire and you are not activating radio then visit kitchen",
    });
    REQUIRE(errors.size() == 2);
    CHECK(contains(errors[0].message, "'Corner' is not a group"));  // used before its definition
    CHECK(contains(errors[1].message, "'delivered'"));
}
