// Region maps (LTLMoP .regions files): reading both formats, the decomposition into locations
// with LTLMoP's piece numbers, adjacency, derived regions, and bad input. The corpus tests
// compare the numbering with the RegionMapping that LTLMoP stored in the example specs.

#include <gr1x/workspace.hpp>

#include "ltlmop/sectioned_text.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace gr1x;
namespace fs = std::filesystem;

namespace {

// A legacy (tab-separated) region file with the given region lines and optional extra sections.
std::string legacy_map(const std::vector<std::string>& regions, const std::string& more = "") {
    std::string text = "# test map\n\nRegions: # Name, Type, Pos X, Pos Y, Width, Height, R, G, B, Vertices\n";
    for (const std::string& r : regions) text += r + "\n";
    return text + "\n" + more;
}

workspace read_ok(const std::string& text, const std::vector<derived_region>& derived = {}) {
    workspace_result r = read_workspace(text, "test.regions", derived);
    INFO((r.errors.empty() ? "" : to_string(r.errors.front())));
    REQUIRE(r.errors.empty());
    REQUIRE(r.workspace);
    return std::move(*r.workspace);
}

diagnostic read_error(const std::string& text, const std::vector<derived_region>& derived = {}) {
    workspace_result r = read_workspace(text, "test.regions", derived);
    REQUIRE_FALSE(r.workspace);
    REQUIRE_FALSE(r.errors.empty());
    return r.errors.front();
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The piece names of region `name`, in location order.
std::vector<std::string> pieces(const workspace& ws, const std::string& name) {
    const auto r = ws.find_region(name);
    REQUIRE(r);
    std::vector<std::string> out;
    for (std::uint32_t l : ws.locations_of(*r)) out.push_back(ws.locations[l].name);
    return out;
}

std::vector<std::string> free_space(const workspace& ws) {
    std::vector<std::string> out;
    for (const map_location& l : ws.locations)
        if (l.regions.empty()) out.push_back(l.name);
    return out;
}

bool adjacent(const workspace& ws, const std::string& a, const std::string& b) {
    for (const auto& [i, j] : ws.adjacent)
        if ((ws.locations[i].name == a && ws.locations[j].name == b) || (ws.locations[i].name == b && ws.locations[j].name == a))
            return true;
    return false;
}

// Region pairs (by name, sorted) that have adjacent pieces.
std::set<std::pair<std::string, std::string>> region_graph(const workspace& ws) {
    std::set<std::pair<std::string, std::string>> out;
    for (const auto& [i, j] : ws.adjacent)
        for (std::uint32_t a : ws.locations[i].regions)
            for (std::uint32_t b : ws.locations[j].regions)
                if (a != b) out.insert(std::minmax(ws.regions[a].name, ws.regions[b].name));
    return out;
}

const std::string square_pair = legacy_map({"boundary\trect\t0\t0\t200\t100\t0\t0\t255", "a\trect\t0\t0\t100\t100\t255\t0\t0",
                                            "b\tpoly\t100\t0\t100\t100\t0\t255\t0\t0\t0\t100\t0\t100\t100\t0\t100"});

}  // namespace

TEST_CASE("two squares sharing an edge are adjacent locations", "[workspace]") {
    const workspace ws = read_ok(square_pair);
    // Sorted names a, b: vector 01 (b) is p1, 10 (a) is p2; 00 (free space) is empty.
    CHECK(pieces(ws, "a") == std::vector<std::string>{"p2"});
    CHECK(pieces(ws, "b") == std::vector<std::string>{"p1"});
    CHECK(free_space(ws).empty());
    REQUIRE(ws.adjacent.size() == 1);
    CHECK(adjacent(ws, "p1", "p2"));
    CHECK(ws.regions[*ws.find_region("a")].color == 0xff0000);
    CHECK(ws.regions[*ws.find_region("boundary")].boundary);
    CHECK_FALSE(ws.find_region("A"));  // names are case-sensitive
    CHECK(ws.regions[*ws.find_region("b")].where.line == 6);
}

TEST_CASE("squares touching only at a corner are not adjacent", "[workspace]") {
    const workspace ws = read_ok(legacy_map({"boundary\trect\t0\t0\t200\t200\t0\t0\t255", "a\trect\t0\t0\t100\t100\t255\t0\t0",
                                             "b\trect\t100\t100\t100\t100\t0\t255\t0"}));
    // The free space is two squares that also meet only at the corner: two locations.
    CHECK(free_space(ws) == std::vector<std::string>{"p1", "p2"});
    CHECK(pieces(ws, "b") == std::vector<std::string>{"p3"});
    CHECK(pieces(ws, "a") == std::vector<std::string>{"p4"});
    CHECK_FALSE(adjacent(ws, "p3", "p4"));
    CHECK_FALSE(adjacent(ws, "p1", "p2"));
    CHECK(ws.adjacent.size() == 4);
}

TEST_CASE("a region with a hole surrounds the location in the hole", "[workspace]") {
    const std::string text = R"(Regions: # JSON
[
  {"name": "boundary", "type": "rect", "position": [0, 0], "size": [300, 300], "color": [0, 0, 255]},
  {"name": "ring", "type": "poly", "position": [0, 0], "size": [300, 300], "color": [1, 2, 3],
   "points": [[0, 0], [300, 0], [300, 300], [0, 300]],
   "holeList": [[[100, 100], [200, 100], [200, 200], [100, 200]]]}
]
)";
    const workspace ws = read_ok(text);
    CHECK(free_space(ws) == std::vector<std::string>{"p1"});
    CHECK(pieces(ws, "ring") == std::vector<std::string>{"p2"});
    REQUIRE(ws.locations.size() == 2);
    CHECK(ws.locations[1].shape.holes.size() == 1);
    CHECK(ws.locations[0].shape.outer.size() == 4);
    CHECK(adjacent(ws, "p1", "p2"));
    CHECK(ws.regions[1].color == 0x010203);
    CHECK(ws.regions[1].where.line == 4);
}

TEST_CASE("overlapping regions give three pieces", "[workspace]") {
    const workspace ws = read_ok(legacy_map({"boundary\trect\t0\t0\t300\t100\t0\t0\t255", "a\trect\t0\t0\t200\t100\t0\t0\t0",
                                             "b\trect\t100\t0\t200\t100\t0\t0\t0"}));
    // 01 = b only, 10 = a only, 11 = both.
    CHECK(pieces(ws, "a") == std::vector<std::string>{"p2", "p3"});
    CHECK(pieces(ws, "b") == std::vector<std::string>{"p1", "p3"});
    CHECK(ws.locations[2].regions.size() == 2);
    CHECK(adjacent(ws, "p1", "p3"));
    CHECK(adjacent(ws, "p2", "p3"));
    CHECK_FALSE(adjacent(ws, "p1", "p2"));
}

TEST_CASE("free space between rooms is a location adjacent to both", "[workspace]") {
    const workspace ws = read_ok(legacy_map({"boundary\trect\t0\t0\t300\t100\t0\t0\t255", "a\trect\t0\t0\t100\t100\t0\t0\t0",
                                             "b\trect\t200\t0\t100\t100\t0\t0\t0"}));
    CHECK(free_space(ws) == std::vector<std::string>{"p1"});
    CHECK(pieces(ws, "b") == std::vector<std::string>{"p2"});
    CHECK(pieces(ws, "a") == std::vector<std::string>{"p3"});
    CHECK(adjacent(ws, "p1", "p2"));
    CHECK(adjacent(ws, "p1", "p3"));
    CHECK_FALSE(adjacent(ws, "p2", "p3"));
}

TEST_CASE("obstacle pieces are numbered, then removed; Transitions are cross-checked", "[workspace]") {
    const std::string text =
        legacy_map({"boundary\trect\t0\t0\t300\t100\t0\t0\t255", "a\trect\t0\t0\t110\t100\t0\t0\t0", "wall\trect\t100\t0\t100\t100\t0\t0\t0",
                    "b\trect\t200\t0\t100\t100\t0\t0\t0"},
                   "Obstacles:\nwall\n\nTransitions:\na\tb\t100\t0\t100\t100\nA\twall\t100\t0\t100\t100\n");
    workspace_result r = read_workspace(text, "test.regions");
    REQUIRE(r.workspace);
    const workspace& ws = *r.workspace;
    // Sorted a, b, wall: 001 wall (p1), 010 b (p2), 100 a (p3), 101 a and wall (p4). Pieces
    // inside the wall are gone, also where it overlaps a.
    CHECK(pieces(ws, "a") == std::vector<std::string>{"p3"});
    CHECK(pieces(ws, "b") == std::vector<std::string>{"p2"});
    CHECK(pieces(ws, "wall").empty());
    CHECK(ws.locations.size() == 2);
    CHECK(ws.adjacent.empty());
    CHECK(ws.regions[*ws.find_region("wall")].obstacle);
    // The a-b line is contradicted by the map; the a-wall line names an obstacle and is ignored.
    std::vector<std::string> warnings;
    for (const diagnostic& d : r.warnings) warnings.push_back(to_string(d));
    INFO(warnings.size());
    REQUIRE(warnings.size() == 3);
    CHECK(contains(warnings[0], "touches no other location"));
    CHECK(contains(warnings[1], "touches no other location"));
    CHECK(contains(warnings[2], "test.regions:13:1:"));
    CHECK(contains(warnings[2], "Transitions lists 'a' and 'b' as adjacent"));
}

TEST_CASE("a shared edge that Transitions omits is reported", "[workspace]") {
    workspace_result r = read_workspace(square_pair + "Transitions:\na\tboundary\t0\t0\t0\t100\n", "test.regions");
    REQUIRE(r.workspace);
    REQUIRE(r.warnings.size() == 1);
    CHECK(contains(to_string(r.warnings[0]), "'a' and 'b' share a boundary in the map, but Transitions does not list them"));
    // With the pair listed (names are case-insensitive there), nothing is said.
    r = read_workspace(square_pair + "Transitions:\nB\tA\t100\t0\t100\t100\n", "test.regions");
    REQUIRE(r.workspace);
    CHECK(r.warnings.empty());
}

TEST_CASE("edges that nearly meet are adjacent within LTLMoP's one-unit tolerance", "[workspace]") {
    const workspace ws = read_ok(legacy_map({"boundary\trect\t0\t0\t2000\t1000\t0\t0\t255", "a\trect\t0\t0\t1000\t1000\t0\t0\t0",
                                             "b\trect\t1000.5\t0\t999.5\t1000\t0\t0\t0"}));
    // The 0.5-wide free strip between them is thinner than the tolerance: it touches both.
    CHECK(adjacent(ws, pieces(ws, "a").front(), pieces(ws, "b").front()));
}

TEST_CASE("rect regions, legacy lines with any whitespace, and CRLF line ends", "[workspace]") {
    std::string crlf;
    for (char c : square_pair) {
        if (c == '\n') crlf += '\r';
        crlf += c;
    }
    const workspace ws = read_ok(crlf);
    CHECK(pieces(ws, "a") == std::vector<std::string>{"p2"});
    CHECK(adjacent(ws, "p1", "p2"));
    const workspace spaces = read_ok(legacy_map({"boundary rect 0 0 200 100 0 0 255", "a  rect 0 0 100 100 0 0 0", "b\t rect 100 0 100 100 0 0 0"}));
    CHECK(pieces(spaces, "b") == std::vector<std::string>{"p1"});
    REQUIRE(spaces.locations.size() == 2);
    CHECK(spaces.locations[1].shape.outer.size() == 4);

    const workspace json = read_ok(R"(Regions:
[{"name": "Boundary", "type": "rect", "position": [0, 0], "size": [200, 100]},
 {"name": "a", "type": "rect", "position": [0, 0], "size": [100, 100], "height": 3},
 {"name": "b", "type": "poly", "position": [100, 0], "size": [100, 100], "points": [[0, 0], [100, 0], [100, 100], [0, 100]]}]
Thumbnail:
x.png
)");
    CHECK(json.regions[0].boundary);  // "boundary" in any case
    CHECK(pieces(json, "a") == std::vector<std::string>{"p2"});
    CHECK(adjacent(json, "p1", "p2"));
}

TEST_CASE("derived regions: near and between", "[workspace]") {
    CHECK(derived_region{derived_region::kind::near, "r", "", 50}.name() == "near$r$50");
    CHECK(derived_region{derived_region::kind::near, "r", "", 12.5}.name() == "near$r$12.5");
    CHECK(derived_region{derived_region::kind::between, "A", "B", 50}.name() == "between$A$and$B$");

    const std::string text = legacy_map({"boundary\trect\t0\t0\t300\t100\t0\t0\t255", "a\trect\t0\t0\t100\t100\t0\t0\t0",
                                         "b\trect\t200\t0\t100\t100\t0\t0\t0"});
    const workspace ws = read_ok(text, {{derived_region::kind::between, "a", "b", 50}});
    // Sorted a, b, between$a$and$b$: the gap is exactly the between region (p1).
    CHECK(ws.regions.back().derived);
    CHECK(pieces(ws, "between$a$and$b$") == std::vector<std::string>{"p1"});
    CHECK(pieces(ws, "b") == std::vector<std::string>{"p2"});
    CHECK(free_space(ws).empty());

    const workspace near = read_ok(legacy_map({"boundary\trect\t0\t0\t400\t400\t0\t0\t255", "r\trect\t150\t150\t100\t100\t0\t0\t0"}),
                                   {{derived_region::kind::near, "r", "", 50}, {derived_region::kind::near, "r", "", 50}});
    // near$r$50 contains r: its pieces are the ring around r and r itself.
    REQUIRE(near.regions.size() == 3);  // the repeated phrase is one region
    CHECK(free_space(near) == std::vector<std::string>{"p1"});
    CHECK(pieces(near, "near$r$50") == std::vector<std::string>{"p2", "p3"});
    CHECK(pieces(near, "r") == std::vector<std::string>{"p3"});
    CHECK(adjacent(near, "p1", "p2"));
    CHECK(adjacent(near, "p2", "p3"));
    CHECK_FALSE(adjacent(near, "p1", "p3"));

    const diagnostic e = read_error(text, {{derived_region::kind::near, "c", "", 50}});
    CHECK(contains(e.message, "near$c$50: there is no region named 'c'"));
    CHECK(contains(read_error(text, {{derived_region::kind::between, "a", "boundary", 50}}).message, "'boundary'"));
}

TEST_CASE("bad region files give located errors", "[workspace]") {
    CHECK(contains(to_string(read_error(legacy_map({"a\trect\t0\t0\t100\t100\t0\t0\t0"}))), "test.regions:3:1: error: no region named boundary"));

    const diagnostic json = read_error("Regions:\n[\n  {\"name\": \"boundary\",\n   \"type\": \"rect\" \"position\": [0, 0]}\n]\n");
    CHECK(json.where.line == 4);
    CHECK(json.where.column == 28);  // where the parser stopped: the end of "position"
    CHECK(contains(json.message, "bad JSON in Regions"));

    const diagnostic two_points = read_error(
        "Regions:\n[{\"name\": \"boundary\", \"type\": \"rect\", \"position\": [0, 0], \"size\": [9, 9]},\n"
        " {\"name\": \"a\", \"type\": \"poly\", \"position\": [0, 0], \"points\": [[0, 0], [1, 1]]}]\n");
    CHECK(two_points.where.line == 3);
    CHECK(two_points.where.column == 2);
    CHECK(contains(two_points.message, "region 'a': a polygon needs at least 3 points"));

    const diagnostic legacy_two = read_error(legacy_map({"boundary\trect\t0\t0\t200\t100\t0\t0\t255", "a\tpoly\t0\t0\t1\t1\t0\t0\t0\t0\t0\t1\t1"}));
    CHECK(legacy_two.where.line == 5);
    CHECK(contains(legacy_two.message, "at least 3 points"));

    const diagnostic collinear = read_error(legacy_map({"boundary\trect\t0\t0\t200\t100\t0\t0\t255", "a\tpoly\t0\t0\t1\t1\t0\t0\t0\t0\t0\t1\t1\t2\t2"}));
    CHECK(contains(collinear.message, "no area"));

    const diagnostic not_number = read_error(legacy_map({"boundary\trect\t0\t0\tten\t100\t0\t0\t255"}));
    CHECK(not_number.where.line == 4);
    CHECK(not_number.where.column == 19);
    CHECK(contains(not_number.message, "'ten' is not a number"));

    CHECK(contains(read_error("Regions:\n[{\"name\": \"boundary\", \"type\": \"rect\", \"position\": \"here\"}]\n").message, "\"position\" must be [x, y]"));
    CHECK(contains(read_error("Regions:\n[{\"name\": 3}]\n").message, "\"name\""));
    CHECK(contains(read_error("Regions:\n[{\"name\": \"b\", \"type\": \"circle\", \"position\": [0, 0]}]\n").message, "\"type\""));
    CHECK(contains(read_error("Regions:\n{\"name\": \"b\"}\n").message, "JSON array"));
    CHECK(contains(read_error("Regions:\n[{\"name\": \"boundary\", \"type\": \"poly\", \"position\": [0, 0], \"points\": [[0, 0], [1, 0], [1, \"x\"]]}]\n").message,
                   "\"points\""));
    CHECK(contains(read_error(legacy_map({"boundary\trect\t0\t0\t200\t100\t0\t0\t255", "boundary\trect\t0\t0\t200\t100\t0\t0\t255"})).message,
                   "a second region named 'boundary'"));
    CHECK(contains(read_error(legacy_map({"boundary\tcircle\t0\t0\t200\t100\t0\t0\t255"})).message, "'poly' or 'rect'"));
    CHECK(contains(read_error(legacy_map({"boundary\trect\t0\t0"})).message, "needs: name, type"));
    // A bow tie crosses itself.
    CHECK(contains(read_error(legacy_map({"boundary\tpoly\t0\t0\t9\t9\t0\t0\t0\t0\t0\t9\t9\t9\t0\t0\t5"})).message,
                   "not simple: Geometry has invalid self-intersections"));
    CHECK(contains(read_error("no header here\n").message, "header"));
    CHECK(contains(read_error("Background:\nNone\n").message, "Regions"));

    workspace_result missing = read_workspace_file("/nonexistent/map.regions");
    REQUIRE(missing.errors.size() == 1);
    CHECK(contains(to_string(missing.errors[0]), "/nonexistent/map.regions: error: cannot read the file"));
}

// ---------------------------------------------------------------------------------------------
// The corpus of LTLMoP examples.

namespace {

const fs::path corpus_root = fs::path(GR1X_SHARED_DIR) / "corpus" / "ltlmop";

bool have_corpus() {
    if (fs::exists(corpus_root / "firefighting" / "floorplan.regions")) return true;
    WARN("skipped: " << corpus_root << " is not available");
    return false;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

workspace corpus_map(const std::string& relative, const std::vector<derived_region>& derived = {}) {
    workspace_result r = read_workspace_file((corpus_root / relative).string(), derived);
    INFO(relative << (r.errors.empty() ? "" : ": " + to_string(r.errors.front())));
    REQUIRE(r.workspace);
    return std::move(*r.workspace);
}

std::uint32_t piece_number(const std::string& name) { return static_cast<std::uint32_t>(std::stoul(name.substr(1))); }

}  // namespace

TEST_CASE("every corpus region file decomposes, and agrees with its Transitions", "[workspace]") {
    if (!have_corpus()) return;
    std::size_t files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(corpus_root)) {
        if (entry.path().extension() != ".regions") continue;
        ++files;
        workspace_result r = read_workspace_file(entry.path().string());
        INFO(entry.path() << (r.errors.empty() ? "" : ": " + to_string(r.errors.front())));
        REQUIRE(r.workspace);
        // The Transitions that LTLMoP's editor wrote equal the geometric room adjacency (§a.4).
        CHECK(r.warnings.empty());
        CHECK(r.workspace->locations.size() >= 2);
        CHECK_FALSE(r.workspace->adjacent.empty());
    }
    CHECK(files >= 17);
}

TEST_CASE("the firefighting floor plan has the paper's room graph and no free space", "[workspace]") {
    if (!have_corpus()) return;
    const workspace ws = corpus_map("firefighting/floorplan.regions");
    const std::set<std::pair<std::string, std::string>> expected = {
        {"living", "porch"}, {"kitchen", "porch"}, {"deck", "kitchen"}, {"dining", "kitchen"},
        {"bedroom", "deck"}, {"bedroom", "living"}, {"dining", "living"}};
    CHECK(region_graph(ws) == expected);
    CHECK(ws.adjacent.size() == 7);
    CHECK(ws.locations.size() == 6);
    CHECK(free_space(ws).empty());
    CHECK(pieces(ws, "wall1").empty());
}

TEST_CASE("rooms that connect only through free space", "[workspace]") {
    if (!have_corpus()) return;
    for (const char* file : {"DeliverMeals/meals.regions", "robotWaiter/robotWaiter.regions", "CleanRooms/iRobotCreate.regions"}) {
        INFO(file);
        const workspace ws = corpus_map(file);
        const std::vector<std::string> others = free_space(ws);
        REQUIRE_FALSE(others.empty());
        // Every room reaches the free space.
        for (std::uint32_t r = 0; r < ws.regions.size(); ++r) {
            if (ws.regions[r].boundary || ws.regions[r].obstacle) continue;
            bool touches_free = false;
            for (std::uint32_t l : ws.locations_of(r))
                for (const std::string& o : others) touches_free = touches_free || adjacent(ws, ws.locations[l].name, o);
            CHECK(touches_free);
        }
    }
}

TEST_CASE("piece numbers reproduce the RegionMapping stored in the corpus specs", "[workspace]") {
    if (!have_corpus()) return;
    struct example {
        const char* spec;
        std::vector<derived_region> derived;
    };
    using k = derived_region::kind;
    // Not here: hideandseek (Boost splits its free space where two parts meet at one corner;
    // LTLMoP kept one piece, so every later number is one higher) and testing/OMPL (its stored
    // mapping numbers the five rooms p1-p5 by name, from another version of the decomposition).
    const std::vector<example> examples = {
        {"firefighting/firefighting.spec", {}},
        {"unsynth_cases/sys_liveness_unreal.spec", {}},  // unsynth.regions
        {"slurptest/slurptest.spec", {}},
        {"CleanRooms/iRobotCreatewithpickup.spec", {}},
        {"DeliverMeals/meals.spec", {}},
        {"lineFollower/linefollower.spec", {}},
        {"robotWaiter/robotWaiter.spec", {}},
        {"slurp_unsynth/camera.spec", {}},
        {"slurp_unsynth/meals.spec", {}},
        {"ScareTheRobot/SpiderAndNao.spec", {}},
        {"testing/taxi/Taxi.spec", {}},
        {"grocery/grocery.spec", {{k::between, "r1", "r2", 50}, {k::between, "r3", "r4", 50}}},
        {"testing/bears/bears.spec", {{k::near, "bear_colony", "", 40}, {k::between, "bridge", "apple_tree", 50}}},
    };
    std::size_t exact = 0;
    for (const example& ex : examples) {
        INFO(ex.spec);
        const fs::path spec = corpus_root / ex.spec;
        const auto text = detail::read_sectioned_text(slurp(spec), spec.string());
        REQUIRE(text.text);
        const detail::text_header* file = text.text->find("SETTINGS", "RegionFile");
        const detail::text_header* mapping = text.text->find("SPECIFICATION", "RegionMapping");
        REQUIRE(file);
        REQUIRE(mapping);
        const workspace ws = corpus_map(fs::relative(spec.parent_path() / file->data.at(0).text, corpus_root).string(), ex.derived);
        std::uint32_t last = 0;  // our largest number: LTLMoP's larger ones are convex parts it made
        for (const map_location& l : ws.locations) last = std::max(last, piece_number(l.name));

        std::vector<std::pair<std::string, std::set<std::string>>> stored;
        std::set<std::string> original;  // LTLMoP's piece names that convexification left alone
        for (const detail::text_line& line : mapping->data) {
            const std::size_t eq = line.text.find('=');
            REQUIRE(eq != std::string::npos);
            std::string name = line.text.substr(0, eq);
            name.erase(name.find_last_not_of(' ') + 1);
            std::set<std::string> names;
            std::stringstream list(line.text.substr(eq + 1));
            for (std::string p; std::getline(list, p, ',');) {
                p.erase(0, p.find_first_not_of(' '));
                if (p.empty()) continue;
                names.insert(p);
                if (piece_number(p) <= last) original.insert(p);
            }
            stored.emplace_back(name, names);
        }
        for (const auto& [name, theirs] : stored) {
            INFO(name);
            const std::vector<std::string> found = name == "others" ? free_space(ws) : pieces(ws, name);
            std::set<std::string> ours(found.begin(), found.end());
            const bool split = std::any_of(theirs.begin(), theirs.end(), [&](const std::string& p) { return !original.contains(p); });
            if (!split) {
                CHECK(ours == theirs);
                ++exact;
                continue;
            }
            // Convexification renumbered some of this region's pieces; the rest must agree.
            std::set<std::string> kept_ours, kept_theirs;
            for (const std::string& p : ours)
                if (original.contains(p)) kept_ours.insert(p);
            for (const std::string& p : theirs)
                if (original.contains(p)) kept_theirs.insert(p);
            CHECK(kept_ours == kept_theirs);
        }
    }
    CHECK(exact >= 80);
}
