// The interactive game's session engine: the paper's Fig. 4 on Listing 2, deadlocks with the
// sentences that collide, the person playing the environment, and on random specs the legal
// choices checked against the spec's own formulas.

#include "support/parse_helpers.hpp"
#include "support/random_spec.hpp"

#include <gr1x/error.hpp>
#include <gr1x/parse.hpp>
#include <gr1x/play.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <set>

using namespace gr1x;
using gr1x::test::parse_ok;

namespace {

struct robot_spec {
    parse_result parsed;
    std::uint32_t location = 0;
    std::int64_t at(const std::string& region) const {
        const workspace& map = *parsed.workspace;
        return map.locations_of(*map.find_region(region)).front();
    }
    std::uint32_t var(const std::string& name) const { return *parsed.spec->find_variable(name); }
};

robot_spec load(const std::string& name) {
    robot_spec r{parse_file(std::string(GR1X_SPECS_DIR) + "/paper/" + name, input_format::ltlmop)};
    REQUIRE(r.parsed.spec);
    r.location = *r.parsed.location_variable;
    return r;
}

std::set<std::int64_t> as_set(const std::vector<std::int64_t>& v) { return {v.begin(), v.end()}; }

// The person's draft that stays and keeps every value, with `var` set to `value`.
valuation draft_with(const play_session& p, std::uint32_t var, std::int64_t value) {
    valuation d = p.opponent_move() ? *p.opponent_move() : p.state();
    d[var] = value;
    return d;
}

std::string text_of(const spec& s, const std::vector<conjunct_ref>& refs) {
    std::string out;
    for (const conjunct_ref& r : refs) out += s[r.in][r.index].text + "\n";
    return out;
}

}  // namespace

TEST_CASE("Listing 2: three steps reproduce Fig. 4, then the play goes round", "[play]") {
    const robot_spec r = load("listing2_unrealizable.spec");
    auto game = std::make_shared<const play_game>(*r.parsed.spec, play_options{.init = init_mode::all});
    REQUIRE(game->person() == player::sys);
    play_session p(game);
    const spec& s = game->spec();
    const std::uint32_t fire = r.var("fire"), person = r.var("person"), loc = r.location;
    const std::int64_t deck = r.at("deck"), bedroom = r.at("bedroom"), kitchen = r.at("kitchen"), living = r.at("living");

    // (a) In the deck, the environment turns `person` on: the kitchen is forbidden.
    CHECK(p.state()[loc] == deck);
    REQUIRE(p.opponent_move());
    CHECK((*p.opponent_move())[person] == 1);
    CHECK((*p.opponent_move())[fire] == 0);
    CHECK(as_set(p.allowed_values(loc, draft_with(p, loc, deck))) == std::set<std::int64_t>{deck, bedroom});
    REQUIRE(p.blocked_goal());
    CHECK(s[section::sys_liveness][*p.blocked_goal()].text == "Visit porch");
    const std::vector<conjunct_ref> why = p.violations(draft_with(p, loc, kitchen));
    CHECK(text_of(s, why) == "If you are sensing person then do not kitchen\n");
    CHECK_FALSE(p.choose(draft_with(p, loc, kitchen)));
    CHECK(p.step() == 0);

    // (b) In the bedroom, fire on and person off: the living room is forbidden.
    REQUIRE(p.choose(draft_with(p, loc, bedroom)));
    CHECK(p.state()[loc] == bedroom);
    CHECK((*p.opponent_move())[fire] == 1);
    CHECK((*p.opponent_move())[person] == 0);
    CHECK(as_set(p.allowed_values(loc, draft_with(p, loc, bedroom))) == std::set<std::int64_t>{deck, bedroom});
    CHECK(text_of(s, p.violations(draft_with(p, loc, living))).find("do not living") != std::string::npos);

    // (c) Back in the deck, person on again.
    REQUIRE(p.choose(draft_with(p, loc, deck)));
    CHECK(p.state()[loc] == deck);
    CHECK((*p.opponent_move())[person] == 1);
    CHECK(p.status() == play_status::ongoing);

    // Radio is forbidden outright, whatever the destination.
    CHECK(p.allowed_values(loc, draft_with(p, r.var("radio"), 1)).empty());
    CHECK(text_of(s, p.violations(draft_with(p, r.var("radio"), 1))) == "Always do not radio\n");

    // Into the bedroom again: the situation of step 1 is back, and the porch was never reached.
    REQUIRE(p.choose(draft_with(p, loc, bedroom)));
    CHECK(p.status() == play_status::livelock);
    CHECK(p.cycle_start() == 1);
    REQUIRE(p.unmet_goals() == std::vector<std::uint32_t>{0});
    CHECK(p.legal_choices().empty());
    CHECK_FALSE(p.choose(draft_with(p, loc, deck)));

    REQUIRE(p.undo());
    CHECK(p.step() == 2);
    CHECK(p.status() == play_status::ongoing);
    p.restart();
    CHECK(p.step() == 0);
    CHECK_FALSE(p.undo());
}

TEST_CASE("Example 2: whatever the robot does, it ends in a deadlock with the colliding sentences", "[play]") {
    const robot_spec r = load("example2_firefighting.spec");
    auto game = std::make_shared<const play_game>(*r.parsed.spec, play_options{.init = init_mode::all});
    REQUIRE(game->person() == player::sys);
    std::mt19937_64 random(7);
    for (int play = 0; play < 20; ++play) {
        play_session p(game);
        for (int step = 0; step < 200 && p.status() == play_status::ongoing; ++step) {
            const std::vector<valuation> legal = p.legal_choices();
            REQUIRE(!legal.empty());
            REQUIRE(p.choose(legal[random() % legal.size()]));
        }
        // The environment forces a deadlock: the robot never gets round a cycle.
        REQUIRE(p.status() == play_status::deadlock);
        const std::vector<conjunct_ref> blocking = p.blocking();
        REQUIRE(!blocking.empty());
        for (const conjunct_ref& c : blocking) CHECK(c.in == section::sys_trans);
        const std::string text = text_of(game->spec(), blocking);
        CHECK(text.find("radio") != std::string::npos);
        CHECK(p.legal_choices().empty());
    }
}

TEST_CASE("a realizable spec: the person plays the environment against the strategy", "[play]") {
    const spec s = parse_ok("[INPUT]\nrequest\n[OUTPUT]\ngrant\n[ENV_TRANS]\nrequest -> !request'\n[SYS_TRANS]\ngrant' <-> request\n"
                            "[ENV_LIVENESS]\nrequest\n[SYS_LIVENESS]\ngrant\n",
                            input_format::structuredslugs);
    auto game = std::make_shared<const play_game>(s, play_options{.init = init_mode::ae});
    REQUIRE(game->person() == player::env);
    play_session p(game);
    CHECK_FALSE(p.opponent_move());
    const std::uint32_t request = *s.find_variable("request"), grant = *s.find_variable("grant");
    valuation raise = p.state();
    raise[request] = 1;
    if (p.state()[request] == 1) {
        CHECK(p.violations(raise).size() == 1);
        CHECK_FALSE(p.choose(raise));
        raise[request] = 0;
    }
    REQUIRE(p.choose(raise));
    // The strategy answered by its own rule: grant' <-> request.
    CHECK(p.state()[grant] == p.history()[0][request]);
    valuation again = p.state();
    if (p.state()[request] == 1) {
        CHECK(s[section::env_trans][p.violations(again).at(0).index].text == "request -> !request'");
        again[request] = 0;
    }
    REQUIRE(p.choose(again));
    CHECK(p.blocked_goal() == std::nullopt);
}

TEST_CASE("random specs: the legal choices are exactly the steps the spec allows", "[play][random]") {
    std::size_t as_robot = 0, as_environment = 0, livelocks = 0, deadlocks = 0, unplayable = 0;
    for (std::uint64_t seed = 1; seed <= 300; ++seed) {
        const test::random_spec r = test::make_random_spec(seed);
        const spec s = parse_ok(r.text, r.format);
        const init_mode mode = seed % 2 ? init_mode::all : init_mode::ae;
        INFO("seed " << seed << "\n" << r.text);
        std::shared_ptr<const play_game> game;
        try {
            game = std::make_shared<const play_game>(s, play_options{.init = mode, .threads = 1});
        } catch (const usage_error&) {
            ++unplayable;  // no initial state at all
            continue;
        }
        const player person = game->person();
        (person == player::sys ? as_robot : as_environment)++;
        const section safety = person == player::sys ? section::sys_trans : section::env_trans;
        std::mt19937_64 random(seed);
        play_session p(game);
        for (int step = 0; step < 12 && p.status() == play_status::ongoing; ++step) {
            const valuation base = p.opponent_move() ? *p.opponent_move() : p.state();
            const std::vector<valuation> legal = p.legal_choices();
            // Every valuation of the person's variables is legal exactly when no conjunct of the
            // person's safety forbids it.
            std::vector<std::uint32_t> mine;
            for (std::uint32_t v = 0; v < s.variables.size(); ++v)
                if (s.variables[v].owner == person) mine.push_back(v);
            std::function<void(std::size_t, valuation&)> all = [&](std::size_t k, valuation& d) {
                if (k == mine.size()) {
                    const bool listed = std::any_of(legal.begin(), legal.end(), [&](const valuation& c) {
                        return std::all_of(mine.begin(), mine.end(), [&](std::uint32_t v) { return c[v] == d[v]; });
                    });
                    CHECK(listed == p.violations(d).empty());
                    return;
                }
                const variable& x = s.variables[mine[k]];
                for (std::int64_t value = x.low; value <= x.high; ++value) {
                    d[mine[k]] = value;
                    all(k + 1, d);
                }
            };
            valuation d = base;
            all(0, d);
            REQUIRE(!legal.empty());
            for (const valuation& c : legal) CHECK(game->violated(safety, p.state(), c).empty());
            REQUIRE(p.choose(legal[random() % legal.size()]));
        }
        if (p.status() == play_status::deadlock) {
            ++deadlocks;
            CHECK(p.legal_choices().empty());
        }
        if (p.status() == play_status::livelock) {
            ++livelocks;
            // Round a cycle of a winning machine: the counterstrategy keeps a robot goal from
            // recurring; against the strategy the environment misses an assumption or every
            // robot goal recurs.
            const std::vector<std::uint32_t> unmet = p.unmet_goals();
            if (person == player::sys) CHECK(!unmet.empty());
            if (person == player::env && unmet.empty()) {
                const std::vector<valuation> h = p.history();
                const auto goals = static_cast<std::uint32_t>(std::max<std::size_t>(s[section::sys_liveness].size(), 1));
                for (std::uint32_t j = 0; j < goals; ++j) {
                    bool met = false;
                    for (std::size_t k = p.cycle_start(); k < p.step(); ++k) met = met || game->meets(player::sys, j, h[k], h[k + 1]);
                    CHECK(met);
                }
            }
        }
    }
    CHECK(as_robot > 60);
    CHECK(as_environment > 60);
    CHECK(livelocks > 30);
    CHECK(deadlocks > 10);
    CHECK(unplayable < 100);
}
