// The benchmark families of gr1x generate. Each family is one function that writes its
// structuredslugs text (and, for the robot families, its LTLMoP .spec and .regions); the
// helpers below hold what several families share. Every variant is designed so that its verdict
// follows from a short argument, given in the family's comment; the tests confirm it with the
// solver.

#include <gr1x/error.hpp>
#include <gr1x/generate.hpp>

#include <algorithm>

namespace gr1x {
namespace {

using parameter_values = std::map<std::string, std::int64_t>;

std::string num(std::int64_t n) { return std::to_string(n); }

std::string join(const std::vector<std::string>& parts, std::string_view separator) {
    std::string out;
    for (const std::string& p : parts) out += (out.empty() ? "" : std::string(separator)) + p;
    return out;
}

// A structuredslugs file, section by section; empty sections are left out (an empty
// liveness section means the single goal TRUE).
struct slugs_text {
    std::vector<std::string> comment;
    std::vector<std::string> input, output, env_init, sys_init, env_trans, sys_trans, env_liveness, sys_liveness;

    std::string str() const {
        std::string out;
        for (const std::string& line : comment) out += "# " + line + "\n";
        const std::pair<const char*, const std::vector<std::string>*> sections[] = {
            {"INPUT", &input},         {"OUTPUT", &output},       {"ENV_INIT", &env_init},
            {"SYS_INIT", &sys_init},   {"ENV_TRANS", &env_trans}, {"SYS_TRANS", &sys_trans},
            {"ENV_LIVENESS", &env_liveness}, {"SYS_LIVENESS", &sys_liveness}};
        for (const auto& [name, lines] : sections) {
            if (lines->empty()) continue;
            out += std::string("\n[") + name + "]\n";
            for (const std::string& line : *lines) out += line + "\n";
        }
        return out;
    }
};

std::string integer(const std::string& name, std::int64_t values) { return name + ":0..." + num(values - 1); }

// The header every member carries: what it is, and which variant with why.
std::vector<std::string> header(const std::string& what, bool unrealizable, const std::string& unrealizable_why,
                                const std::string& realizable_why) {
    return {what + ", " + (unrealizable ? "unrealizable: " + unrealizable_why : "realizable: " + realizable_why),
            "written by gr1x generate"};
}

// The integer `v` changes by at most one per step.
std::string one_step(const std::string& v) { return v + "' <= " + v + " + 1 & " + v + " <= " + v + "' + 1"; }

// Room k of a ring of n rooms is next to rooms k-1 and k+1 (mod n); the robot moves to one of
// them or stays. The same graph as ring_regions draws.
std::vector<std::string> ring_moves(const std::string& room, std::int64_t n) {
    std::vector<std::string> lines;
    for (std::int64_t k = 0; k < n; ++k)
        lines.push_back(room + " = " + num(k) + " -> (" + room + "' = " + num(k) + " | " + room + "' = " +
                        num((k + 1) % n) + " | " + room + "' = " + num((k + n - 1) % n) + ")");
    return lines;
}

// An LTLMoP map of rooms in a ring (reference/ltlmop.md §a.3), drawn so that decomposition
// yields exactly the rooms and the ring's adjacency: rooms[0] is a tall room on the left, then
// the top row left to right, a tall room on the right, and the bottom row right to left, around
// a wall (an obstacle) that keeps the two rows apart. The rooms cover the boundary, so there is
// no free space to become an extra location. Needs at least 4 rooms.
std::string ring_regions(const std::vector<std::string>& rooms) {
    const std::int64_t n = static_cast<std::int64_t>(rooms.size());
    const std::int64_t top = (n - 1) / 2, bottom = n - 2 - top;  // top >= bottom >= 1
    const std::int64_t inner = 100 * top;  // rooms 100 wide; with one room fewer below, its last one is wider
    auto rect = [](const std::string& name, std::int64_t x, std::int64_t y, std::int64_t w, std::int64_t h,
                   const std::string& color) {
        return "  {\"name\": \"" + name + "\", \"type\": \"rect\", \"position\": [" + num(x) + ", " + num(y) +
               "], \"size\": [" + num(w) + ", " + num(h) + "], \"color\": [" + color + "]}";
    };
    const std::string palette[] = {"255, 200, 120", "120, 200, 255", "160, 120, 80", "120, 255, 140", "255, 120, 200",
                                   "200, 160, 255"};
    auto color = [&](std::int64_t k) { return palette[k % 6]; };
    std::vector<std::string> regions = {rect("boundary", 0, 0, inner + 200, 300, "0, 0, 0"),
                                        rect(rooms[0], 0, 0, 100, 300, color(0))};
    for (std::int64_t k = 0; k < top; ++k) regions.push_back(rect(rooms[1 + k], 100 + 100 * k, 0, 100, 100, color(1 + k)));
    regions.push_back(rect(rooms[1 + top], 100 + inner, 0, 100, 300, color(1 + top)));
    for (std::int64_t k = 0; k < bottom; ++k) {
        const std::int64_t right = 100 + inner - 100 * k, left = k + 1 == bottom ? 100 : right - 100;
        regions.push_back(rect(rooms[2 + top + k], left, 200, right - left, 100, color(2 + top + k)));
    }
    regions.push_back(rect("wall", 100, 100, inner, 100, "60, 60, 60"));
    return "# Rooms in a ring, written by gr1x generate.\n\nBackground: # Relative path of background image file\nNone\n\n"
           "Obstacles: # Names of regions to treat as obstacles\nwall\n\nRegions: # Stored as JSON string\n[\n" +
           join(regions, ",\n") + "\n]\n";
}

// An LTLMoP .spec in structured English.
std::string ltlmop_spec(const std::vector<std::string>& comment, const std::vector<std::string>& sensors,
                        const std::vector<std::string>& actions, const std::vector<std::string>& customs,
                        const std::string& region_file, const std::vector<std::string>& sentences) {
    std::string out;
    for (const std::string& line : comment) out += "# " + line + "\n";
    out += "\n======== SETTINGS ========\n\nActions: # List of action propositions and their state (enabled = 1, "
           "disabled = 0)\n";
    for (const std::string& a : actions) out += a + ", 1\n";
    out += "\nCompileOptions:\nparser: structured\n\nCustoms: # List of custom propositions\n";
    for (const std::string& c : customs) out += c + "\n";
    out += "\nRegionFile: # Relative path of region description file\n" + region_file +
           "\n\nSensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)\n";
    for (const std::string& s : sensors) out += s + ", 1\n";
    out += "\n======== SPECIFICATION ========\n\nSpec: # Specification in structured English\n";
    for (const std::string& s : sentences) out += s + "\n";
    return out;
}

std::vector<std::string> numbered(const std::string& prefix, std::int64_t from, std::int64_t to) {
    std::vector<std::string> names;
    for (std::int64_t k = from; k < to; ++k) names.push_back(prefix + num(k));
    return names;
}

// gridworld: the robot crosses lanes of traffic. Obstacle i (1..k) drives back and forth in row
// 2i-1, one cell per step or standing still; even rows are free. The robot moves one cell along
// one axis (or stays), must never share a cell with an obstacle, and must visit the corners
// (0,0) and (w-1,h-1) infinitely often. Obstacles keep to lanes because free ones as fast as
// the robot can guard a corner or corner the robot, so whether a free grid is winnable would
// depend on the sizes in ways no one could predict.
// Realizable: each obstacle returns to column 0 infinitely often. The robot waits in column
// w-1 below a lane (safe, in an even row) until the lane's obstacle is in column 0, enters the
// lane (w >= 3 keeps the obstacle two cells away) and leaves it upwards on the next step; it
// comes down the same way and walks home along row 0.
// Unrealizable: no such assumption. An obstacle that starts in the robot's column and copies
// its column every step (it moves first) keeps the robot out of its lane forever.
generated_spec gridworld(const parameter_values& p, const std::string&) {
    const std::int64_t w = p.at("width"), h = p.at("height"), k = p.at("obstacles");
    const bool unrealizable = p.at("unrealizable") != 0;
    if (h < 2 * k + 1)
        throw usage_error("gridworld: " + num(k) + " obstacles need a height of at least " + num(2 * k + 1) +
                          " (one lane per obstacle in the odd rows, the goal row above them), got " + num(h));
    slugs_text t;
    t.comment = header("gridworld " + num(w) + " x " + num(h) + ", obstacles " + num(k), unrealizable,
                       "obstacles need not leave the robot's column", "each obstacle visits column 0 infinitely often");
    t.output = {integer("x", w), integer("y", h)};
    t.sys_init = {"x = 0", "y = 0"};
    t.sys_trans = {one_step("x") + " & " + one_step("y"), "x' = x | y' = y"};
    t.sys_liveness = {"x = 0 & y = 0", "x = " + num(w - 1) + " & y = " + num(h - 1)};
    for (std::int64_t i = 1; i <= k; ++i) {
        const std::string o = "ob" + num(i), lane = num(2 * i - 1);
        t.input.push_back(integer(o, w));
        t.env_trans.push_back(one_step(o));
        t.sys_trans.push_back("!(y' = " + lane + " & x' = " + o + "')");
        if (!unrealizable) t.env_liveness.push_back(o + " = 0");
    }
    return {t.str(), std::nullopt, std::nullopt, !unrealizable};
}

// patrol: a robot patrols n rooms in a ring and must visit every room infinitely often. Sensor
// j closes room b_j (spread around the ring; the robot must not be in a closed room, and a room
// is not closed while the robot is in it) and, with a actions, makes the robot do action
// j mod a, during which the robot stays where it is.
// Realizable: infinitely often no sensor is on. The robot waits where it is (never closed
// under it) and moves one room towards its goal whenever all sensors are off.
// Unrealizable: sensor 0 is left out of that assumption, so once the robot has left room b_0
// the environment can keep it closed forever.
generated_spec patrol(const parameter_values& p, const std::string& region_file) {
    const std::int64_t n = p.at("rooms"), k = p.at("sensors"), a = p.at("actions");
    const bool unrealizable = p.at("unrealizable") != 0;
    if (k > n) throw usage_error("patrol: at most one sensor per room: " + num(k) + " sensors for " + num(n) + " rooms");
    if (a > k) throw usage_error("patrol: every action needs a sensor: " + num(a) + " actions for " + num(k) + " sensors");
    const std::vector<std::string> rooms = numbered("room", 0, n), sensors = numbered("sensor", 0, k),
                                   actions = numbered("action", 0, a);
    auto closed = [&](std::int64_t j) { return (2 * j + 1) * n / (2 * k); };
    const std::vector<std::string> comment =
        header("patrol: rooms " + num(n) + " (a ring), sensors " + num(k) + ", actions " + num(a), unrealizable,
               "sensor0 may close " + rooms[static_cast<std::size_t>(closed(0))] + " forever",
               "infinitely often no sensor is on");
    std::vector<std::string> english = {"Env starts with false", "Robot starts in room0 with false"};
    slugs_text t;
    t.comment = comment;
    t.input = sensors;
    t.output = {integer("room", n)};
    t.output.insert(t.output.end(), actions.begin(), actions.end());
    t.sys_init = {"room = 0"};
    t.sys_trans = ring_moves("room", n);
    for (std::int64_t j = 0; j < k; ++j) {
        const std::string& s = sensors[static_cast<std::size_t>(j)];
        const std::string b = num(closed(j));
        t.env_init.push_back("!" + s);
        t.env_trans.push_back("room = " + b + " -> !" + s + "'");
        t.sys_trans.push_back(s + "' -> room' != " + b);
        english.push_back("If you were in room" + b + " then do not " + s);
        english.push_back("If you are sensing " + s + " then always not room" + b);
    }
    for (std::int64_t m = 0; m < a; ++m) {
        const std::string& act = actions[static_cast<std::size_t>(m)];
        std::vector<std::string> slugs_triggers, english_triggers;
        for (std::int64_t j = m; j < k; j += a) {
            slugs_triggers.push_back(sensors[static_cast<std::size_t>(j)] + "'");
            english_triggers.push_back("you are sensing " + sensors[static_cast<std::size_t>(j)]);
        }
        t.sys_init.push_back("!" + act);
        t.sys_trans.push_back(act + "' <-> (" + join(slugs_triggers, " | ") + ")");
        t.sys_trans.push_back(act + "' -> room' = room");
        english.push_back("Do " + act + " if and only if " + join(english_triggers, " or "));
        english.push_back("If you are activating " + act + " then stay there");
    }
    std::vector<std::string> slugs_quiet, english_quiet;
    for (std::int64_t j = unrealizable ? 1 : 0; j < k; ++j) {
        slugs_quiet.push_back("!" + sensors[static_cast<std::size_t>(j)]);
        english_quiet.push_back("not " + sensors[static_cast<std::size_t>(j)]);
    }
    if (!slugs_quiet.empty()) {
        t.env_liveness.push_back(join(slugs_quiet, " & "));
        english.push_back("Infinitely often " + join(english_quiet, " and "));
    }
    for (std::int64_t r = 0; r < n; ++r) {
        t.sys_liveness.push_back("room = " + num(r));
        english.push_back("Visit " + rooms[static_cast<std::size_t>(r)]);
    }
    return {t.str(),
            ltlmop_spec(comment, sensors, actions, {}, region_file, english),
            ring_regions(rooms), !unrealizable};
}

// firefighting: the seed paper's fire-fighting robot (Raman & Kress-Gazit, Listing 1) in a
// ring of n rooms, the porch one of them. It picks up hazardous items and may enter the porch
// only to drop them there, radios (and stays where it is) while it sees a person, and patrols
// every other room while it neither carries an item nor radios.
// Realizable: Listing 1's assumptions that no person and no item appear right after the robot
// was in the porch; the robot is in the porch for at most two steps and never has to stay there.
// Unrealizable: the paper's Example 2, without the assumption about persons: a person seen on
// the first step makes the robot radio and stay in the porch, which it must leave.
generated_spec firefighting(const parameter_values& p, const std::string& region_file) {
    const std::int64_t n = p.at("rooms");
    const bool unrealizable = p.at("unrealizable") != 0;
    std::vector<std::string> rooms = numbered("room", 1, n);
    rooms.insert(rooms.begin(), "porch");
    const std::vector<std::string> comment =
        header("the fire-fighting robot of Raman & Kress-Gazit in " + num(n) + " rooms", unrealizable,
               "Example 2 (no assumption that the porch is free of persons)",
               "Listing 1 with the rooms patrolled and the items dropped in the porch");
    std::vector<std::string> english = {"Env starts with false", "Robot starts in porch with false"};
    if (!unrealizable) english.push_back("If you were in porch then do not person");
    english.insert(english.end(),
                   {"If you were in porch then do not hazardous_item",
                    "Do pick_up if and only if you are sensing hazardous_item and you are not activating carrying_item",
                    "carrying_item is set on pick_up and reset on drop",
                    "Do drop if and only if you are in porch and you are activating carrying_item",
                    "If you did not activate carrying_item then always not porch",
                    "Do radio if and only if you are sensing person",
                    "If you are activating radio or you were activating radio then stay there",
                    "If you are activating carrying_item and you are not activating radio then visit porch"});
    slugs_text t;
    t.comment = comment;
    t.input = {"person", "hazardous_item"};
    t.output = {integer("room", n), "pick_up", "drop", "radio", "carrying_item"};
    t.env_init = {"!person", "!hazardous_item"};
    t.sys_init = {"room = 0", "!pick_up", "!drop", "!radio", "!carrying_item"};
    if (!unrealizable) t.env_trans.push_back("room = 0 -> !person'");
    t.env_trans.push_back("room = 0 -> !hazardous_item'");
    t.sys_trans = ring_moves("room", n);
    t.sys_trans.insert(t.sys_trans.end(),
                       {"pick_up' <-> (hazardous_item' & !carrying_item')",
                        // carrying_item is set on pick_up and reset on drop (LTLMoP's four conjuncts)
                        "(pick_up & !drop) -> carrying_item'", "drop -> !carrying_item'",
                        "(carrying_item & !drop) -> carrying_item'", "(!carrying_item & !pick_up) -> !carrying_item'",
                        "drop' <-> (room' = 0 & carrying_item')", "!carrying_item -> room' != 0",
                        "radio' <-> person'", "(radio' | radio) -> room' = room"});
    t.sys_liveness = {"(carrying_item & !radio) -> room = 0"};
    for (std::int64_t r = 1; r < n; ++r) {
        t.sys_liveness.push_back("(!carrying_item & !radio) -> room = " + num(r));
        english.push_back("If you are not activating carrying_item and you are not activating radio then visit " +
                          rooms[static_cast<std::size_t>(r)]);
    }
    return {t.str(),
            ltlmop_spec(comment, {"person", "hazardous_item"}, {"pick_up", "drop", "radio"}, {"carrying_item"},
                        region_file, english),
            ring_regions(rooms), !unrealizable};
}

// arbiter: Piterman, Pnueli and Sa'ar's arbiter with n clients and a four-phase handshake: a
// request stays up until granted and down until the grant is withdrawn, a client infinitely
// often lowers a granted request; grants are mutually exclusive, rise only on a request and
// stay while it does.
// Realizable: every client infinitely often has request = grant (round robin).
// Unrealizable: a pending request must be granted at the very next step, and two clients may
// request at once.
generated_spec arbiter(const parameter_values& p, const std::string&) {
    const std::int64_t n = p.at("clients");
    const bool unrealizable = p.at("unrealizable") != 0;
    slugs_text t;
    t.comment = header("the PPS arbiter with " + num(n) + " clients", unrealizable,
                       "a request must be granted at the next step", "every request is eventually granted");
    const std::vector<std::string> r = numbered("r", 0, n), g = numbered("g", 0, n);
    t.input = r;
    t.output = g;
    for (std::size_t i = 0; i < r.size(); ++i) {
        t.env_init.push_back("!" + r[i]);
        t.sys_init.push_back("!" + g[i]);
        t.env_trans.push_back("(" + r[i] + " & !" + g[i] + ") -> " + r[i] + "'");
        t.env_trans.push_back("(!" + r[i] + " & " + g[i] + ") -> !" + r[i] + "'");
        t.env_liveness.push_back("!(" + r[i] + " & " + g[i] + ")");
        for (std::size_t j = i + 1; j < g.size(); ++j) t.sys_trans.push_back("!(" + g[i] + "' & " + g[j] + "')");
        t.sys_trans.push_back("(!" + r[i] + " & !" + g[i] + ") -> !" + g[i] + "'");
        t.sys_trans.push_back("(" + r[i] + " & " + g[i] + ") -> " + g[i] + "'");
        if (unrealizable) t.sys_trans.push_back("(" + r[i] + " & !" + g[i] + ") -> " + g[i] + "'");
        t.sys_liveness.push_back(r[i] + " <-> " + g[i]);
    }
    return {t.str(), std::nullopt, std::nullopt, !unrealizable};
}

// lift: the lift controller of Piterman, Pnueli and Sa'ar with n floors: a pressed button stays
// pressed until the lift is at its floor, the lift moves one floor at a time and only while a
// button is pressed, and every pressed button is served.
// Realizable: the lift sweeps up and down.
// Unrealizable: a pressed button must be served at the very next step, and two buttons may be
// pressed at once.
generated_spec lift(const parameter_values& p, const std::string&) {
    const std::int64_t n = p.at("floors");
    const bool unrealizable = p.at("unrealizable") != 0;
    slugs_text t;
    t.comment = header("the PPS lift with " + num(n) + " floors", unrealizable,
                       "a pressed button must be served at the next step", "every pressed button is eventually served");
    const std::vector<std::string> b = numbered("b", 0, n);
    t.input = b;
    t.output = {integer("floor", n)};
    t.sys_init = {"floor = 0"};
    t.sys_trans = {one_step("floor"), "!(" + join(b, " | ") + ") -> floor' = floor"};
    for (std::int64_t i = 0; i < n; ++i) {
        const std::string& button = b[static_cast<std::size_t>(i)];
        t.env_init.push_back("!" + button);
        t.env_trans.push_back("(" + button + " & floor = " + num(i) + ") -> !" + button + "'");
        t.env_trans.push_back("(" + button + " & floor != " + num(i) + ") -> " + button + "'");
        if (unrealizable) t.sys_trans.push_back(button + " -> floor' = " + num(i));
        t.sys_liveness.push_back(button + " -> floor = " + num(i));
    }
    return {t.str(), std::nullopt, std::nullopt, !unrealizable};
}

struct family_entry {
    family_info info;
    generated_spec (*make)(const parameter_values&, const std::string& region_file);
};

const family_parameter unrealizable_switch{"unrealizable", 0, 0, 1, "the unrealizable variant", true};

const std::vector<family_entry>& entries() {
    static const std::vector<family_entry> list = {
        {{"gridworld",
          "a robot on a width x height grid visits two corners infinitely often, crossing lanes in which obstacles "
          "drive one cell per step; unrealizable: the obstacles need not leave the robot's column",
          {{"width", 4, 3, 1000, "columns"},
           {"height", 3, 3, 1000, "rows (at least 2 * obstacles + 1)"},
           {"obstacles", 1, 1, 100, "obstacles, one lane each"},
           unrealizable_switch}},
         gridworld},
        {{"patrol",
          "a robot patrols rooms in a ring while sensors close rooms and force actions (it stays while acting); "
          "unrealizable: one sensor may close its room forever",
          {{"rooms", 6, 4, 10000, "rooms in the ring"},
           {"sensors", 2, 1, 1000, "sensors, each closing one room (at most rooms)"},
           {"actions", 1, 0, 1000, "actions, each forced by some sensors (at most sensors)"},
           unrealizable_switch},
          true},
         patrol},
        {{"firefighting",
          "the seed paper's fire-fighting robot (Listing 1) in a ring of rooms: carry hazardous items to the porch, "
          "radio on persons, patrol the rooms; unrealizable: the paper's Example 2",
          {{"rooms", 6, 4, 10000, "rooms, the porch included"}, unrealizable_switch},
          true},
         firefighting},
        {{"arbiter",
          "Piterman-Pnueli-Sa'ar's arbiter: mutually exclusive grants, every request eventually granted; "
          "unrealizable: grant at the next step while two may request at once",
          {{"clients", 3, 2, 64, "clients, each with a request and a grant"}, unrealizable_switch}},
         arbiter},
        {{"lift",
          "Piterman-Pnueli-Sa'ar's lift: buttons as inputs, the floor as output, one floor per step, every pressed "
          "button served; unrealizable: serve a button at the very next step",
          {{"floors", 4, 2, 1000, "floors, each with a button"}, unrealizable_switch}},
         lift},
    };
    return list;
}

}  // namespace

const std::vector<family_info>& families() {
    static const std::vector<family_info> infos = [] {
        std::vector<family_info> out;
        for (const family_entry& e : entries()) out.push_back(e.info);
        return out;
    }();
    return infos;
}

generated_spec generate(std::string_view family, const std::map<std::string, std::int64_t>& parameters,
                        const std::string& region_file) {
    std::vector<std::string> names;
    for (const family_entry& e : entries()) {
        names.push_back(e.info.name);
        if (e.info.name != family) continue;
        parameter_values values;
        std::vector<std::string> known;
        for (const family_parameter& p : e.info.parameters) {
            values[p.name] = p.default_value;
            known.push_back(p.name);
        }
        for (const auto& [name, value] : parameters) {
            const auto p = std::find_if(e.info.parameters.begin(), e.info.parameters.end(),
                                        [&](const family_parameter& q) { return q.name == name; });
            if (p == e.info.parameters.end())
                throw usage_error(e.info.name + " has no parameter '" + name + "'; its parameters are " + join(known, ", "));
            if (value < p->min || value > p->max)
                throw usage_error(e.info.name + ": " + name + " must be in " + num(p->min) + ".." + num(p->max) +
                                  ", got " + num(value));
            values[name] = value;
        }
        return e.make(values, region_file);
    }
    throw usage_error("unknown family '" + std::string(family) + "'; the families are " + join(names, ", "));
}

}  // namespace gr1x
