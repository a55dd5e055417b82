// gr1x::analyze on the paper's cases: the unsynthesizability categories of
// ../shared/corpus/ltlmop/unsynth_cases (README table), the paper's examples in specs/paper,
// and, on random specs, that every unsatisfiability claim is true (no cooperative run,
// checked by brute force).

#include "support/cooperative_run.hpp"
#include "support/parse_helpers.hpp"
#include "support/random_spec.hpp"

#include <gr1x/gr1x.hpp>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using namespace gr1x;

namespace {

const fs::path cases = fs::path(GR1X_SHARED_DIR) / "corpus" / "ltlmop" / "unsynth_cases";
const fs::path paper = fs::path(GR1X_SPECS_DIR) / "paper";

struct expected {
    const char* file;
    bool synthesizable;
    bool trivial;
    finding_code code;  ///< the finding that explains the failure (or, when synthesizable, the environment's)
    player who;
    std::optional<std::uint32_t> goal;
};

// The paper's category of each case (README "paper category"), as CONTRACT §5 codes.
const expected table[] = {
    {"sys_safety_unsat_single_step.spec", false, false, finding_code::trans_unsat, player::sys, {}},
    {"env_safety_unsat_single_step.spec", true, true, finding_code::trans_unsat, player::env, {}},
    {"sys_safety_unsat_multi_step.spec", false, false, finding_code::trans_unsat_multistep, player::sys, {}},
    {"sys_liveness_safety_unsat.spec", false, false, finding_code::goal_trans_unsat, player::sys, 0},
    {"env_liveness_safety_unsat.spec", true, false, finding_code::goal_trans_unsat, player::env, 0},
    {"sys_safety_unreal_single_step.spec", false, false, finding_code::safety_unrealizable, player::sys, {}},
    {"env_safety_unreal_single_step.spec", true, false, finding_code::safety_unrealizable, player::env, {}},
    {"sys_safety_unreal_multi_step.spec", false, false, finding_code::safety_unrealizable, player::sys, {}},
    {"sys_liveness_unreal.spec", false, false, finding_code::goal_unrealizable, player::sys, 0},
    {"env_liveness_unreal.spec", true, false, finding_code::goal_unrealizable, player::env, 0},
    {"paper_example2_firefighting_unreal.spec", false, false, finding_code::safety_unrealizable, player::sys, {}},
    {"paper_listing2_unsynth_counter.spec", false, false, finding_code::goal_unrealizable, player::sys, 0},
    {"paper_listing2_verbatim.spec", false, false, finding_code::goal_unrealizable, player::sys, 0},
    {"paper_trivial_env_unsat.spec", true, true, finding_code::trans_unsat, player::env, {}},
};

const finding* find(const analysis& a, finding_code code, player who) {
    for (const finding& f : a.findings)
        if (f.code == code && f.who == who) return &f;
    return nullptr;
}

std::string describe(const analysis& a) {
    std::string out = a.synthesizable ? "synthesizable" : "unsynthesizable";
    for (const finding& f : a.findings) out += "\n  " + std::string(finding_code_name(f.code)) + " " + (f.who == player::sys ? "sys" : "env") + ": " + f.message;
    return out;
}

std::set<std::uint32_t> spec_lines(const spec& s, const std::vector<conjunct_ref>& refs) {
    std::set<std::uint32_t> out;
    for (const conjunct_ref& r : refs)
        if (s[r.in][r.index].spec_line) out.insert(s[r.in][r.index].spec_line);
    return out;
}

analysis analyze_file(const fs::path& path, bool cores = false) {
    const parse_result parsed = parse_file(path.string(), input_format::ltlmop);
    REQUIRE(parsed.spec);
    return analyze(*parsed.spec, {.init = init_mode::all, .cores = cores, .explanations = false});
}

}  // namespace

TEST_CASE("the unsynthesizability cases get the paper's categories", "[analyze][corpus]") {
    if (!fs::exists(cases / "README.md")) {
        WARN("skipped: " << cases << " is not available");
        return;
    }
    for (const expected& e : table) {
        INFO(e.file);
        const analysis a = analyze_file(cases / e.file);
        INFO(describe(a));
        CHECK(a.synthesizable == e.synthesizable);
        CHECK(a.trivial == e.trivial);
        const finding* f = find(a, e.code, e.who);
        REQUIRE(f);
        CHECK(f->goal == e.goal);
    }
}

TEST_CASE("the paper's examples: findings, blamed sentences and cores", "[analyze]") {
    SECTION("Listing 1 has nothing to report about the system") {
        const analysis a = analyze_file(paper / "listing1_firefighting.spec");
        INFO(describe(a));
        CHECK(a.synthesizable);
        CHECK_FALSE(a.trivial);
        for (const finding& f : a.findings) CHECK(f.who == player::env);
    }
    SECTION("Example 2: the environment forces a safety violation; the core is the four sentences of the paper") {
        const parse_result parsed = parse_file((paper / "example2_firefighting.spec").string(), input_format::ltlmop);
        REQUIRE(parsed.spec);
        const analysis a = analyze(*parsed.spec, {.init = init_mode::all, .explanations = false});
        INFO(describe(a));
        CHECK_FALSE(a.synthesizable);
        const finding* f = find(a, finding_code::safety_unrealizable, player::sys);
        REQUIRE(f);
        REQUIRE(f->core);
        std::set<std::string> core;
        for (const conjunct_ref& r : *f->core) core.insert((*parsed.spec)[r.in][r.index].text);
        CHECK(core.count("Robot starts in porch with false"));
        CHECK(core.count("If you did not activate carrying_item then always not porch"));
        CHECK(core.count("Do radio if and only if you are sensing person"));
        CHECK(core.count("If you are activating radio or you were activating radio then stay there"));
        CHECK_FALSE(core.count("Do pick_up if and only if you are sensing hazardous_item and you are not activating carrying_item"));
        // LTLMoP flags every system init and safety sentence (paper Fig. 3).
        CHECK(spec_lines(*parsed.spec, f->blamed).size() >= 5);
    }
    SECTION("Listing 2: goal 0 is unrealizable; the core leaves out \"Always do not radio\"") {
        const parse_result parsed = parse_file((paper / "listing2_unrealizable.spec").string(), input_format::ltlmop);
        REQUIRE(parsed.spec);
        const analysis a = analyze(*parsed.spec, {.init = init_mode::all, .explanations = false});
        INFO(describe(a));
        const finding* f = find(a, finding_code::goal_unrealizable, player::sys);
        REQUIRE(f);
        CHECK(f->goal == 0);
        REQUIRE(f->core);
        std::set<std::string> core;
        for (const conjunct_ref& r : *f->core) core.insert((*parsed.spec)[r.in][r.index].text);
        CHECK(core.count("Visit porch"));
        CHECK(core.count("If you are sensing person then do not kitchen"));
        CHECK(core.count("If you are sensing fire then do not living"));
        CHECK_FALSE(core.count("Always do not radio"));
    }
}

TEST_CASE("random specs: every unsatisfiability claim has no cooperative run", "[analyze][random]") {
    std::size_t claims = 0;
    for (std::uint64_t seed = 1; seed <= 400; ++seed) {
        const test::random_spec r = test::make_random_spec(seed);
        const spec s = test::parse_ok(r.text, r.format);
        INFO("seed " << seed << "\n" << r.text);
        const analysis a = analyze(s, {.init = init_mode::all, .cores = false, .explanations = false});
        CHECK(a.synthesizable == solve(compile(s), {.init = init_mode::all}).realizable);
        for (const finding& f : a.findings) {
            const bool unsat = f.code == finding_code::init_unsat || f.code == finding_code::trans_unsat ||
                               f.code == finding_code::trans_unsat_multistep || f.code == finding_code::goal_unsat ||
                               f.code == finding_code::goal_trans_unsat;
            if (!unsat) continue;
            ++claims;
            INFO(finding_code_name(f.code) << " " << (f.who == player::sys ? "sys" : "env") << ": " << f.message);
            CHECK_FALSE(test::has_cooperative_run(s, f.who, f.goal));
        }
    }
    CHECK(claims > 50);
}

TEST_CASE("analyze numbers the games it builds and reports what each is for", "[analyze]") {
    const parse_result parsed = parse_file((paper / "example2_firefighting.spec").string(), input_format::ltlmop);
    REQUIRE(parsed.spec);
    std::vector<std::pair<std::string, std::uint32_t>> reports;  // (check, games)
    const analysis a = analyze(*parsed.spec, {.init = init_mode::all, .progress = [&](const analyze_progress& p) {
                                                  reports.emplace_back(std::string(p.check), p.games);
                                              }});
    REQUIRE_FALSE(reports.empty());
    CHECK(reports.front() == std::pair<std::string, std::uint32_t>("the spec itself", 1));
    // Each game is announced as it starts, with the next number: no number is skipped, and the
    // last is the count the analysis gives (the core's and the explanation's games included).
    for (std::size_t k = 1; k < reports.size(); ++k) {
        INFO(reports[k].first);
        CHECK(reports[k].second >= reports[k - 1].second);
        CHECK(reports[k].second <= reports[k - 1].second + 1);
    }
    CHECK(reports.back().second == a.games_solved);
    auto reported = [&](const std::string& check) {
        return std::any_of(reports.begin(), reports.end(), [&](const auto& r) { return r.first == check; });
    };
    CHECK(reported("the system's part alone"));
    CHECK(reported("the system's safety against the environment"));
    CHECK(reported("a minimal core of sentences for safety_unrealizable"));
    CHECK(reported("how the environment wins"));
}
