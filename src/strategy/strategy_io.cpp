#include <gr1x/error.hpp>
#include <gr1x/strategy_io.hpp>

#include <nlohmann/json.hpp>

#include <array>
#include <bit>
#include <ctime>
#include <map>

namespace gr1x {
namespace {

using json = nlohmann::ordered_json;

struct format_entry {
    machine_format format;
    std::string_view name;
};
constexpr std::array<format_entry, 5> formats = {{
    {machine_format::json, "json"},
    {machine_format::aut, "aut"},
    {machine_format::slugs_json, "slugs-json"},
    {machine_format::gr1c_json, "gr1c-json"},
    {machine_format::dot, "dot"},
}};

std::string goal_text(std::uint32_t g) { return g == no_goal ? "-1" : std::to_string(g); }
json goal_json(std::uint32_t g) { return g == no_goal ? json(-1) : json(g); }

std::vector<std::uint32_t> indices_of(const std::vector<variable>& vars, player p) {
    std::vector<std::uint32_t> out;
    for (std::uint32_t v = 0; v < vars.size(); ++v)
        if (vars[v].owner == p) out.push_back(v);
    return out;
}

// Inputs first, then outputs, as LTLMoP and gr1c list them.
std::vector<std::uint32_t> env_then_sys(const std::vector<variable>& vars) {
    std::vector<std::uint32_t> order = indices_of(vars, player::env);
    const std::vector<std::uint32_t> sys = indices_of(vars, player::sys);
    order.insert(order.end(), sys.begin(), sys.end());
    return order;
}

json names(const std::vector<variable>& vars, player p) {
    json out = json::array();
    for (std::uint32_t v : indices_of(vars, p)) out.push_back(vars[v].name);
    return out;
}

json state_json(const std::vector<variable>& vars, const std::vector<std::int64_t>& values, bool inputs_only) {
    json out = json::object();
    for (std::uint32_t v = 0; v < vars.size(); ++v) {
        if (inputs_only && vars[v].owner != player::env) continue;
        if (vars[v].type == expr_type::boolean)
            out[vars[v].name] = values[v] != 0;
        else
            out[vars[v].name] = values[v];
    }
    return out;
}

std::string valuation_text(const std::vector<variable>& vars, const std::vector<std::int64_t>& values, bool inputs_only) {
    std::string out;
    for (std::uint32_t v : env_then_sys(vars)) {
        if (inputs_only && vars[v].owner != player::env) continue;
        out += (out.empty() ? "" : ", ") + vars[v].name + ":" + std::to_string(values[v]);
    }
    return "<" + out + ">";
}

std::string successors_text(const std::vector<std::uint32_t>& successors) {
    if (successors.empty()) return "\tWith no successors.\n";
    std::string out = "\tWith successors : ";
    for (std::size_t k = 0; k < successors.size(); ++k) out += (k ? ", " : "") + std::to_string(successors[k]);
    return out + "\n";
}

// Graphviz labels: integer values as name=value, true Booleans by name.
std::string dot_escape(const std::string& s) {
    std::string out;
    for (char ch : s) {
        if (ch == '"' || ch == '\\') out += '\\';
        out += ch;
    }
    return out;
}

std::string dot_valuation(const std::vector<variable>& vars, const std::vector<std::int64_t>& values, bool inputs_only) {
    std::string out;
    for (std::uint32_t v : env_then_sys(vars)) {
        if (inputs_only && vars[v].owner != player::env) continue;
        std::string item;
        if (vars[v].type == expr_type::integer)
            item = vars[v].name + "=" + std::to_string(values[v]);
        else if (values[v] != 0)
            item = vars[v].name;
        if (!item.empty()) out += (out.empty() ? "" : ", ") + item;
    }
    return dot_escape(out);
}

// Our format: the header, then each node's id followed by `fields(node)`.
template <class Machine, class Fields>
std::string write_json(const Machine& m, std::string_view type, Fields&& fields) {
    json out = {{"type", type}, {"init", init_mode_name(m.init)}, {"inputs", names(m.variables, player::env)},
                {"outputs", names(m.variables, player::sys)}, {"nodes_before_reduction", m.nodes_before_reduction}};
    json nodes = json::array();
    for (std::size_t n = 0; n < m.nodes.size(); ++n) {
        json node = {{"id", n}};
        node.update(fields(m.nodes[n]));
        nodes.push_back(std::move(node));
    }
    out["nodes"] = std::move(nodes);
    return out.dump(1) + "\n";
}

// A node's label: its number, what its memory means, and its valuation when anything is true.
std::string dot_label(std::size_t n, const std::string& memory, const std::string& valuation) {
    return "label=\"" + std::to_string(n) + "\\n" + memory + (valuation.empty() ? "" : "\\n" + valuation) + "\"";
}

template <class Machine, class Label>
std::string write_dot(const Machine& m, std::string_view name, Label&& label) {
    std::string out = "digraph " + std::string(name) + " {\n  \"\" [shape=none, label=\"\"];\n";
    for (std::size_t n = 0; n < m.nodes.size(); ++n) {
        out += "  " + std::to_string(n) + " [" + label(n) + "];\n";
        if (m.nodes[n].initial) out += "  \"\" -> " + std::to_string(n) + ";\n";
        for (std::uint32_t t : m.nodes[n].successors) out += "  " + std::to_string(n) + " -> " + std::to_string(t) + ";\n";
    }
    return out + "}\n";
}

// slugs' bit names and values for integers: name@0.lo.hi, name@1, ... holding value - lo, LSB first.
json slugs_variables(const std::vector<variable>& vars) {
    json out = json::array();
    for (const variable& v : vars) {
        if (v.type == expr_type::boolean) {
            out.push_back(v.name);
            continue;
        }
        const std::uint64_t bits = std::bit_width(static_cast<std::uint64_t>(v.high - v.low));
        for (std::uint64_t b = 0; b < bits; ++b) {
            // Appended piece by piece: GCC 12 misreports "." + std::to_string(...) (-Wrestrict).
            std::string bit = v.name;
            bit += '@';
            bit += std::to_string(b);
            if (b == 0) {
                bit += '.';
                bit += std::to_string(v.low);
                bit += '.';
                bit += std::to_string(v.high);
            }
            out.push_back(bit);
        }
    }
    return out;
}

json slugs_state(const std::vector<variable>& vars, const std::vector<std::int64_t>& values) {
    json out = json::array();
    for (std::size_t k = 0; k < vars.size(); ++k) {
        if (vars[k].type == expr_type::boolean) {
            out.push_back(values[k] != 0 ? 1 : 0);
            continue;
        }
        const auto offset = static_cast<std::uint64_t>(values[k] - vars[k].low);
        const std::uint64_t bits = std::bit_width(static_cast<std::uint64_t>(vars[k].high - vars[k].low));
        for (std::uint64_t b = 0; b < bits; ++b) out.push_back((offset >> b) & 1U);
    }
    return out;
}

json gr1c_variables(const std::vector<variable>& vars, player p) {
    json out = json::array();
    for (std::uint32_t v : indices_of(vars, p)) {
        json entry = json::object();
        if (vars[v].type == expr_type::boolean)
            entry[vars[v].name] = "boolean";
        else
            entry[vars[v].name] = json::array({vars[v].low, vars[v].high});
        out.push_back(entry);
    }
    return out;
}

std::string utc_now() {
    const std::time_t now = std::time(nullptr);
    std::tm parts{};
    gmtime_r(&now, &parts);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &parts);
    return text;
}

// Reading gr1x's JSON back.
struct read_failure {
    std::string message;
};

std::vector<std::int64_t> read_state(const json& state, const spec& s, bool inputs_only) {
    if (!state.is_object()) throw read_failure{"a node's \"state\" is not an object"};
    std::vector<std::int64_t> values(s.variables.size());
    for (std::uint32_t v = 0; v < s.variables.size(); ++v) {
        const variable& var = s.variables[v];
        values[v] = var.low;
        if (inputs_only && var.owner != player::env) continue;
        auto it = state.find(var.name);
        if (it == state.end()) throw read_failure{"a node's state has no value for '" + var.name + "'"};
        if (it->is_boolean())
            values[v] = it->get<bool>() ? 1 : 0;
        else if (it->is_number_integer())
            values[v] = it->get<std::int64_t>();
        else
            throw read_failure{"the value of '" + var.name + "' is neither a Boolean nor an integer"};
    }
    if (state.size() != (inputs_only ? indices_of(s.variables, player::env).size() : s.variables.size()))
        throw read_failure{"a node's state names variables the specification does not declare"};
    return values;
}

std::uint32_t read_goal(const json& node, const char* key) {
    const std::int64_t g = node.at(key).get<std::int64_t>();
    if (g < -1 || g > 0xfffffffe) throw read_failure{std::string("\"") + key + "\" is out of range"};
    return g < 0 ? no_goal : static_cast<std::uint32_t>(g);
}

template <class Node>
void read_nodes(const json& in, const spec& s, std::vector<Node>& nodes) {
    if (in.at("inputs") != names(s.variables, player::env) || in.at("outputs") != names(s.variables, player::sys))
        throw read_failure{"its inputs and outputs are not those of the specification"};
    const json& list = in.at("nodes");
    for (std::size_t k = 0; k < list.size(); ++k) {
        const json& n = list[k];
        if (n.at("id").get<std::int64_t>() != static_cast<std::int64_t>(k))
            throw read_failure{"node ids must be 0, 1, 2, ... in order"};
        Node node;
        bool inputs_only = false;  // a counterstrategy's deadlock node shows only the inputs
        if constexpr (requires { node.deadlock; }) {
            node.deadlock = n.at("deadlock").get<bool>();
            inputs_only = node.deadlock;
        }
        node.values = read_state(n.at("state"), s, inputs_only);
        node.initial = n.at("initial").get<bool>();
        for (const json& t : n.at("successors")) {
            const std::int64_t id = t.get<std::int64_t>();
            if (id < 0 || static_cast<std::size_t>(id) >= list.size())
                throw read_failure{"node " + std::to_string(k) + " has a successor that does not exist"};
            node.successors.push_back(static_cast<std::uint32_t>(id));
        }
        if constexpr (requires { node.rank; }) {
            node.goal = read_goal(n, "goal");
            node.rank = read_goal(n, "rank");
        } else {
            node.blocked_goal = read_goal(n, "blocked_goal");
            node.env_goal = read_goal(n, "env_goal");
        }
        nodes.push_back(std::move(node));
    }
}

}  // namespace

std::optional<machine_format> machine_format_from_name(std::string_view name) {
    for (const format_entry& e : formats)
        if (e.name == name) return e.format;
    return std::nullopt;
}

std::string_view machine_format_name(machine_format f) {
    for (const format_entry& e : formats)
        if (e.format == f) return e.name;
    return "?";
}

const std::vector<machine_format>& strategy_formats() {
    static const std::vector<machine_format> all = {machine_format::json, machine_format::aut, machine_format::slugs_json,
                                                    machine_format::gr1c_json, machine_format::dot};
    return all;
}

const std::vector<machine_format>& counterstrategy_formats() {
    static const std::vector<machine_format> all = {machine_format::json, machine_format::aut, machine_format::dot};
    return all;
}

std::string write(const strategy& m, machine_format f) {
    const std::vector<variable>& vars = m.variables;
    switch (f) {
        case machine_format::json:
            return write_json(m, "strategy", [&](const strategy::node& node) {
                return json{{"state", state_json(vars, node.values, false)}, {"initial", node.initial},
                            {"goal", node.goal}, {"rank", node.rank}, {"successors", node.successors}};
            });
        case machine_format::aut: {
            std::string out;
            for (std::size_t n = 0; n < m.nodes.size(); ++n)
                out += "State " + std::to_string(n) + " with rank " + std::to_string(m.nodes[n].goal) + " -> " +
                       valuation_text(vars, m.nodes[n].values, false) + "\n" + successors_text(m.nodes[n].successors);
            return out;
        }
        case machine_format::slugs_json: {
            json nodes = json::object();
            for (std::size_t n = 0; n < m.nodes.size(); ++n)
                nodes[std::to_string(n)] = {{"rank", m.nodes[n].goal},
                                            {"state", slugs_state(vars, m.nodes[n].values)},
                                            {"trans", m.nodes[n].successors}};
            json out = {{"version", 0}, {"slugs", "0.0.1"}, {"variables", slugs_variables(vars)}, {"nodes", nodes}};
            return out.dump(1) + "\n";
        }
        case machine_format::gr1c_json: {
            const std::vector<std::uint32_t> order = env_then_sys(vars);
            json nodes = json::object();
            for (std::size_t n = 0; n < m.nodes.size(); ++n) {
                json state = json::array();
                for (std::uint32_t v : order) state.push_back(m.nodes[n].values[v]);
                json trans = json::array();
                for (std::uint32_t t : m.nodes[n].successors) trans.push_back(std::to_string(t));
                nodes[std::to_string(n)] = {{"state", state}, {"mode", m.nodes[n].goal}, {"rgrad", m.nodes[n].rank},
                                            {"initial", m.nodes[n].initial}, {"trans", trans}};
            }
            json out = {{"version", 1}, {"gr1c", "gr1x 0.1.0"}, {"date", utc_now()}, {"extra", ""},
                        {"ENV", gr1c_variables(vars, player::env)}, {"SYS", gr1c_variables(vars, player::sys)},
                        {"nodes", nodes}};
            return out.dump(1) + "\n";
        }
        case machine_format::dot:
            return write_dot(m, "strategy", [&](std::size_t n) {
                const strategy::node& node = m.nodes[n];
                return dot_label(n, "goal " + std::to_string(node.goal) + ", rank " + std::to_string(node.rank),
                                 dot_valuation(vars, node.values, false));
            });
    }
    throw usage_error("no writer for this strategy format");
}

std::string write(const counterstrategy& m, machine_format f) {
    const std::vector<variable>& vars = m.variables;
    switch (f) {
        case machine_format::json:
            return write_json(m, "counterstrategy", [&](const counterstrategy::node& node) {
                return json{{"state", state_json(vars, node.values, node.deadlock)}, {"initial", node.initial},
                            {"deadlock", node.deadlock}, {"blocked_goal", goal_json(node.blocked_goal)},
                            {"env_goal", goal_json(node.env_goal)}, {"successors", node.successors}};
            });
        case machine_format::aut: {
            std::string out;
            for (std::size_t n = 0; n < m.nodes.size(); ++n) {
                const counterstrategy::node& node = m.nodes[n];
                out += "State " + std::to_string(n) + " with rank (" + goal_text(node.env_goal) + "," +
                       goal_text(node.blocked_goal) + ") -> " + valuation_text(vars, node.values, node.deadlock) + "\n" +
                       successors_text(node.successors);
            }
            return out;
        }
        case machine_format::dot:
            return write_dot(m, "counterstrategy", [&](std::size_t n) {
                const counterstrategy::node& node = m.nodes[n];
                if (node.deadlock) return "shape=box, " + dot_label(n, "deadlock", dot_valuation(vars, node.values, true));
                std::string memory = node.blocked_goal == no_goal ? "forcing a deadlock" : "blocks goal " + std::to_string(node.blocked_goal);
                if (node.env_goal != no_goal) memory += ", serves assumption " + std::to_string(node.env_goal);
                return dot_label(n, memory, dot_valuation(vars, node.values, false));
            });
        case machine_format::slugs_json:
        case machine_format::gr1c_json: break;
    }
    throw usage_error("no writer for this counterstrategy format");
}

machine_file read_machine_json(std::string_view text, const spec& s) {
    machine_file out;
    try {
        const json in = json::parse(text);
        const std::string type = in.at("type").get<std::string>();
        const std::string init = in.value("init", std::string("ae"));
        if (init != "ae" && init != "all") throw read_failure{"\"init\" is neither \"ae\" nor \"all\""};
        const init_mode mode = init == "all" ? init_mode::all : init_mode::ae;
        auto read = [&](auto m) {
            m.variables = s.variables;
            m.init = mode;
            read_nodes(in, s, m.nodes);
            m.nodes_before_reduction = in.value("nodes_before_reduction", m.nodes.size());
            out.machine = std::move(m);
        };
        if (type == "strategy") {
            read(strategy{});
        } else if (type == "counterstrategy") {
            read(counterstrategy{});
        } else {
            out.error = "\"type\" is neither \"strategy\" nor \"counterstrategy\"";
        }
    } catch (const json::parse_error& e) {
        out.syntax_error = true;
        out.error = std::string("not JSON: ") + e.what();
    } catch (const json::exception& e) {
        out.error = std::string("not a gr1x machine file: ") + e.what();
    } catch (const read_failure& e) {
        out.error = e.message;
    }
    return out;
}

}  // namespace gr1x
