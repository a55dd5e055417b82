// LTLMoP region maps (reference/ltlmop.md §a.3, §a.4): reading a .regions file, adding the
// regions of locative phrases, and cutting the map into robot locations the way LTLMoP's
// decomposition numbers them (without its convexification, which splits concave pieces).

#include <gr1x/workspace.hpp>

#include "ltlmop/geometry.hpp"
#include "ltlmop/sectioned_text.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace gr1x {

std::string derived_region::name() const {
    if (type == kind::between) return "between$" + first + "$and$" + second + "$";
    // Shortest form that reads back as the same number: 50, not 50.000000 (LTLMoP writes the
    // number as the sentence gave it).
    char digits[32];
    const auto [end, ec] = std::to_chars(digits, digits + sizeof digits, distance);
    return "near$" + first + "$" + std::string(digits, ec == std::errc() ? end : digits);
}

std::optional<std::uint32_t> workspace::find_region(std::string_view name) const {
    for (std::uint32_t i = 0; i < regions.size(); ++i)
        if (regions[i].name == name) return i;
    return std::nullopt;
}

std::vector<std::uint32_t> workspace::locations_of(std::uint32_t r) const {
    std::vector<std::uint32_t> out;
    for (std::uint32_t i = 0; i < locations.size(); ++i)
        if (std::find(locations[i].regions.begin(), locations[i].regions.end(), r) != locations[i].regions.end())
            out.push_back(i);
    return out;
}

std::string workspace::location_label(std::uint32_t k) const {
    std::string names;
    for (std::uint32_t r : locations.at(k).regions) names += (names.empty() ? "" : "+") + regions[r].name;
    return (names.empty() ? "free space" : names) + " (" + locations[k].name + ")";
}

namespace {

using detail::text_header;
using detail::text_line;
using json = nlohmann::json;

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::string quoted(std::string_view s) {
    std::string out = "'";
    out += s;
    out += '\'';
    return out;
}

std::uint32_t rgb(double r, double g, double b) {
    const auto byte = [](double v) { return static_cast<std::uint32_t>(std::clamp(v, 0.0, 255.0)); };
    return byte(r) << 16 | byte(g) << 8 | byte(b);
}

// The outline of a rect: its corners clockwise on screen (y grows downwards).
map_polygon rectangle(double x, double y, double w, double h) { return {{{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}}, {}}; }

struct token {
    std::string_view text;
    std::uint32_t column = 0;
};

// Legacy lines are tab-separated; any whitespace is accepted.
std::vector<token> split_words(const text_line& line) {
    std::vector<token> out;
    const std::string_view s = line.text;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
        const std::size_t start = i;
        while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
        if (i > start) out.push_back({s.substr(start, i - start), line.column + static_cast<std::uint32_t>(start)});
    }
    return out;
}

std::optional<double> to_number(std::string_view s) {
    double v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

class reader {
public:
    explicit reader(const std::string& file) : file_(file) {}

    workspace_result read(std::string_view text, const std::vector<derived_region>& derived);

private:
    const std::string& file_;
    workspace_result result_;
    workspace ws_;
    std::vector<detail::map_shape> shapes_;  // cleaned, parallel to ws_.regions

    source_location at(std::uint32_t line, std::uint32_t column) const { return {file_, line, column}; }
    void error(source_location where, std::string message) { result_.errors.push_back({std::move(where), std::move(message)}); }
    void warn(source_location where, std::string message) { result_.warnings.push_back({std::move(where), std::move(message)}); }

    void read_json(const text_header& h);
    void read_json_region(const json& j, source_location where);
    void read_legacy(const text_header& h);
    void add_derived(const derived_region& d);
    void decompose();
    void check(const detail::sectioned_text& text);
};

void reader::read_json(const text_header& h) {
    // The data lines were trimmed; joined with newlines they are the JSON text, and a byte
    // offset into it maps back to a line and column of the file.
    std::string joined;
    std::vector<std::size_t> starts;
    for (const text_line& l : h.data) {
        starts.push_back(joined.size());
        joined += l.text;
        joined += '\n';
    }
    const auto where = [&](std::size_t offset) {
        const auto k = static_cast<std::size_t>(std::upper_bound(starts.begin(), starts.end(), offset) - starts.begin()) - 1;
        return at(h.data[k].line, h.data[k].column + static_cast<std::uint32_t>(offset - starts[k]));
    };
    json regions;
    try {
        regions = json::parse(joined);
    } catch (const json::parse_error& e) {
        std::string message = e.what();  // "[json.exception...] parse error at line 1, column 2: WHY"
        if (const std::size_t colon = message.find(": "); colon != std::string::npos) message.erase(0, colon + 2);
        error(where(std::min(e.byte == 0 ? 0 : e.byte - 1, joined.size() - 1)), "bad JSON in Regions: " + message);
        return;
    }
    if (!regions.is_array()) {
        error(where(0), "Regions must be a JSON array of region objects");
        return;
    }
    // Where each element of the array starts: the value of JSON has no positions, so scan the
    // (valid) text for the brackets one level deep, skipping strings.
    std::vector<std::size_t> element_starts;
    int depth = 0;
    bool in_string = false, expect = false;
    for (std::size_t i = 0; i < joined.size(); ++i) {
        const char c = joined[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
            continue;
        }
        if (expect && !std::isspace(static_cast<unsigned char>(c))) element_starts.push_back(i), expect = false;
        if (c == '"') in_string = true;
        else if (c == '[' || c == '{') expect = ++depth == 1;
        else if (c == ']' || c == '}') --depth;
        else if (c == ',') expect = depth == 1;
    }
    for (std::size_t i = 0; i < regions.size(); ++i)
        read_json_region(regions[i], where(i < element_starts.size() ? element_starts[i] : 0));
}

void reader::read_json_region(const json& j, source_location where) {
    if (!j.is_object()) return error(where, "a region must be a JSON object");
    const auto member = [&](const char* key) -> const json* {
        const auto it = j.find(key);
        return it == j.end() ? nullptr : &*it;
    };
    const json* name = member("name");
    if (!name || !name->is_string() || name->get<std::string>().empty())
        return error(where, "a region needs a \"name\" that is a non-empty string");
    map_region r;
    r.name = name->get<std::string>();
    r.where = where;
    const std::string of = "region '" + r.name + "': ";
    const auto pair = [](const json& v) -> std::optional<map_point> {
        if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) return std::nullopt;
        return map_point{v[0].get<double>(), v[1].get<double>()};
    };
    // Points are relative to the region's position (§a.3).
    const auto points = [&](const json& v, map_point origin) -> std::optional<std::vector<map_point>> {
        if (!v.is_array()) return std::nullopt;
        std::vector<map_point> out;
        for (const json& p : v) {
            const auto q = pair(p);
            if (!q) return std::nullopt;
            out.push_back({origin.x + q->x, origin.y + q->y});
        }
        return out;
    };
    const json* position = member("position");
    const auto origin = position ? pair(*position) : std::nullopt;
    if (!origin) return error(where, of + "\"position\" must be [x, y]");
    const json* type = member("type");
    const std::string kind = type && type->is_string() ? type->get<std::string>() : "";
    map_polygon shape;
    if (kind == "rect") {
        const json* size = member("size");
        const auto wh = size ? pair(*size) : std::nullopt;
        if (!wh) return error(where, of + "\"size\" must be [width, height]");
        shape = rectangle(origin->x, origin->y, wh->x, wh->y);
    } else if (kind == "poly") {
        const json* outline = member("points");
        const auto outer = outline ? points(*outline, *origin) : std::nullopt;
        if (!outer) return error(where, of + "\"points\" must be a list of [x, y] pairs");
        if (outer->size() < 3) return error(where, of + "a polygon needs at least 3 points");
        shape.outer = *outer;
        if (const json* holes = member("holeList")) {
            if (!holes->is_array()) return error(where, of + "\"holeList\" must be a list of point lists");
            for (const json& h : *holes) {
                auto hole = points(h, *origin);
                if (!hole) return error(where, of + "\"holeList\" must be a list of point lists");
                shape.holes.push_back(std::move(*hole));
            }
        }
    } else {
        return error(where, of + "\"type\" must be \"poly\" or \"rect\"");
    }
    if (const json* color = member("color")) {
        if (!color->is_array() || color->size() != 3 || !(*color)[0].is_number() || !(*color)[1].is_number() ||
            !(*color)[2].is_number())
            return error(where, of + "\"color\" must be [r, g, b]");
        r.color = rgb((*color)[0].get<double>(), (*color)[1].get<double>(), (*color)[2].get<double>());
    }
    r.shape.push_back(std::move(shape));
    ws_.regions.push_back(std::move(r));
}

// `name type posX posY width height R G B [x1 y1 x2 y2 ...]`, vertices relative to (posX, posY).
void reader::read_legacy(const text_header& h) {
    for (const text_line& line : h.data) {
        const std::vector<token> words = split_words(line);
        const source_location where = at(line.line, line.column);
        if (words.size() < 9) {
            error(where, "a region line needs: name, type, x, y, width, height, red, green, blue");
            continue;
        }
        std::vector<double> numbers;
        bool ok = true;
        for (std::size_t i = 2; i < words.size() && ok; ++i) {
            const auto v = to_number(words[i].text);
            if (!v) {
                error(at(line.line, words[i].column), quoted(words[i].text) + " is not a number");
                ok = false;
            } else {
                numbers.push_back(*v);
            }
        }
        if (!ok) continue;
        map_region r;
        r.name = std::string(words[0].text);
        r.where = where;
        r.color = rgb(numbers[4], numbers[5], numbers[6]);
        if (words[1].text == "rect") {
            r.shape.push_back(rectangle(numbers[0], numbers[1], numbers[2], numbers[3]));
        } else if (words[1].text == "poly") {
            const std::size_t coordinates = numbers.size() - 7;
            if (coordinates % 2 != 0) {
                error(at(line.line, words.back().column), "region '" + r.name + "': the vertex list has an odd number of coordinates");
                continue;
            }
            if (coordinates < 6) {
                error(where, "region '" + r.name + "': a polygon needs at least 3 points");
                continue;
            }
            map_polygon p;
            for (std::size_t i = 7; i + 1 < numbers.size(); i += 2) p.outer.push_back({numbers[0] + numbers[i], numbers[1] + numbers[i + 1]});
            r.shape.push_back(std::move(p));
        } else {
            error(at(line.line, words[1].column), "region '" + r.name + "': the type must be 'poly' or 'rect', not '" +
                                                      std::string(words[1].text) + "'");
            continue;
        }
        ws_.regions.push_back(std::move(r));
    }
}

void reader::add_derived(const derived_region& d) {
    const std::string name = d.name();
    if (ws_.find_region(name)) return;  // the same phrase in two sentences is one region
    const auto base = [&](const std::string& n) -> std::optional<std::uint32_t> {
        const auto r = ws_.find_region(n);
        if (!r || ws_.regions[*r].boundary || ws_.regions[*r].derived) {
            error(at(0, 0), name + ": there is no region named '" + n + "' in the map");
            return std::nullopt;
        }
        return r;
    };
    map_region r;
    r.name = name;
    r.derived = true;
    r.where = at(0, 0);  // it comes from a sentence, not from the file
    if (d.type == derived_region::kind::near) {
        const auto a = base(d.first);
        if (!a) return;
        if (!std::isfinite(d.distance) || d.distance < 0) return error(at(0, 0), name + ": the distance must not be negative");
        r.color = ws_.regions[*a].color;
        // An outward offset of R, R included: LTLMoP maps near$bear_colony$40 to bear_colony's
        // piece and the ring around it.
        r.shape = detail::offset(shapes_[*a], d.distance);
    } else {
        const auto a = base(d.first), b = base(d.second);
        if (!a || !b) return;
        r.shape = detail::between(shapes_[*a], shapes_[*b]);
    }
    shapes_.push_back(r.shape);
    ws_.regions.push_back(std::move(r));
}

void reader::decompose() {
    std::optional<std::uint32_t> boundary;
    std::vector<std::uint32_t> order;  // every region but the boundary, by name as LTLMoP sorts
    for (std::uint32_t i = 0; i < ws_.regions.size(); ++i)
        if (ws_.regions[i].boundary) boundary = i;
        else order.push_back(i);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return ws_.regions[a].name < ws_.regions[b].name; });
    std::vector<detail::map_shape> sorted;
    for (std::uint32_t i : order) sorted.push_back(shapes_[i]);
    const std::vector<detail::overlay_piece> pieces = detail::overlay(shapes_[*boundary], sorted);
    for (std::size_t k = 0; k < pieces.size(); ++k) {
        std::string name = "p";  // (not "p" + ...: GCC 12 warns falsely of -Wrestrict there)
        name += std::to_string(k + 1);
        map_location l{std::move(name), pieces[k].shape, {}};
        for (std::uint32_t m : pieces[k].members) l.regions.push_back(order[m]);
        // Numbered first, removed after: obstacle pieces keep their numbers (§a.3).
        if (std::any_of(l.regions.begin(), l.regions.end(), [&](std::uint32_t r) { return ws_.regions[r].obstacle; })) continue;
        std::sort(l.regions.begin(), l.regions.end());
        ws_.locations.push_back(std::move(l));
    }
    // LTLMoP's tolerance is 1 (pixel); a map drawn in small units gets a proportionally smaller one.
    const double tolerance = std::min(1.0, 1e-3 * detail::extent(shapes_[*boundary]));
    std::vector<map_polygon> shapes;
    for (const map_location& l : ws_.locations) shapes.push_back(l.shape);
    ws_.adjacent = detail::touching_pairs(shapes, tolerance);
}

// Warnings: the user's Transitions that the geometry does not confirm (or the reverse), and
// regions that the robot can neither reach nor leave.
void reader::check(const detail::sectioned_text& text) {
    const std::size_t n = ws_.regions.size();
    std::vector<std::vector<bool>> touches(ws_.locations.size(), std::vector<bool>(ws_.locations.size(), false));
    for (const auto& [i, j] : ws_.adjacent) touches[i][j] = touches[j][i] = true;
    std::vector<std::vector<std::uint32_t>> pieces(n);
    for (std::uint32_t r = 0; r < n; ++r) pieces[r] = ws_.locations_of(r);
    const auto user = [&](std::uint32_t r) { return !ws_.regions[r].boundary && !ws_.regions[r].obstacle && !ws_.regions[r].derived; };

    for (std::uint32_t r = 0; r < n; ++r) {
        const map_region& region = ws_.regions[r];
        if (region.boundary || region.obstacle) continue;
        if (pieces[r].empty()) {
            warn(region.where, "region '" + region.name + "' has no location: it lies outside the boundary or inside an obstacle");
            continue;
        }
        bool any = false;
        for (std::uint32_t p : pieces[r])
            for (std::uint32_t q = 0; q < ws_.locations.size() && !any; ++q)
                any = touches[p][q] && std::find(pieces[r].begin(), pieces[r].end(), q) == pieces[r].end();
        if (!any) warn(region.where, "region '" + region.name + "' touches no other location, so the robot cannot enter or leave it");
    }

    const text_header* transitions = text.find("", "Transitions");
    if (!transitions) return;
    // Regions meet when a piece of one touches, or is, a piece of the other.
    const auto meet = [&](std::uint32_t a, std::uint32_t b) {
        for (std::uint32_t p : pieces[a])
            for (std::uint32_t q : pieces[b])
                if (p == q || touches[p][q]) return true;
        return false;
    };
    std::map<std::string, std::uint32_t> by_name;  // names are case-insensitive here (§a.3)
    for (std::uint32_t r = 0; r < n; ++r)
        if (!ws_.regions[r].derived) by_name.emplace(lower(ws_.regions[r].name), r);
    std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
    for (const text_line& line : transitions->data) {
        const std::vector<token> words = split_words(line);
        if (words.size() < 2) continue;
        std::optional<std::uint32_t> ends[2];
        for (int k = 0; k < 2; ++k) {
            const auto it = by_name.find(lower(words[static_cast<std::size_t>(k)].text));
            if (it == by_name.end())
                warn(at(line.line, words[static_cast<std::size_t>(k)].column),
                     "Transitions names '" + std::string(words[static_cast<std::size_t>(k)].text) + "', which is not a region");
            else
                ends[k] = it->second;
        }
        if (!ends[0] || !ends[1] || !user(*ends[0]) || !user(*ends[1]) || *ends[0] == *ends[1]) continue;
        const auto pair = std::minmax(*ends[0], *ends[1]);
        listed.insert(pair);
        if (!meet(pair.first, pair.second))
            warn(at(line.line, line.column), "Transitions lists '" + ws_.regions[pair.first].name + "' and '" +
                                                 ws_.regions[pair.second].name + "' as adjacent, but they share no boundary in the map");
    }
    for (std::uint32_t a = 0; a < n; ++a)
        for (std::uint32_t b = a + 1; b < n; ++b)
            if (user(a) && user(b) && meet(a, b) && !listed.contains({a, b}))
                warn(at(transitions->line, 1), "'" + ws_.regions[a].name + "' and '" + ws_.regions[b].name +
                                                   "' share a boundary in the map, but Transitions does not list them");
}

workspace_result reader::read(std::string_view text, const std::vector<derived_region>& derived) {
    detail::sectioned_text_result sections = detail::read_sectioned_text(text, file_);
    if (sections.error) {
        result_.errors.push_back(*sections.error);
        return std::move(result_);
    }
    const text_header* regions = sections.text->find("", "Regions");
    if (!regions) {
        error(at(0, 0), "no 'Regions:' header: this is not a region file");
        return std::move(result_);
    }
    // LTLMoP tries JSON first and falls back to the legacy lines; a text that starts like JSON
    // is reported as JSON, so that a typo in it gets a JSON message.
    if (!regions->data.empty() && (regions->data.front().text.starts_with('[') || regions->data.front().text.starts_with('{')))
        read_json(*regions);
    else
        read_legacy(*regions);
    if (!result_.errors.empty()) return std::move(result_);

    std::set<std::string> seen;
    for (map_region& r : ws_.regions) {
        if (!seen.insert(r.name).second) error(r.where, "a second region named '" + r.name + "'");
        r.boundary = lower(r.name) == "boundary";
    }
    const auto boundaries = std::count_if(ws_.regions.begin(), ws_.regions.end(), [](const map_region& r) { return r.boundary; });
    if (boundaries == 0)
        error(at(regions->line, 1), "no region named boundary: LTLMoP needs one as the outline of the workspace");
    else if (boundaries > 1)
        error(at(regions->line, 1), "more than one region is named boundary");
    if (const text_header* obstacles = sections.text->find("", "Obstacles"))
        for (const text_line& line : obstacles->data) {
            const auto r = ws_.find_region(line.text);
            if (!r)
                warn(at(line.line, line.column), "obstacle '" + line.text + "' is not a region");
            else if (!ws_.regions[*r].boundary)
                ws_.regions[*r].obstacle = true;
        }
    for (const map_region& r : ws_.regions) {
        detail::map_shape shape;
        for (const map_polygon& p : r.shape) {
            detail::clean_result c = detail::clean_polygon(p);
            if (c.error) error(r.where, "region '" + r.name + "': " + *c.error);
            shape.insert(shape.end(), c.shape.begin(), c.shape.end());
        }
        shapes_.push_back(std::move(shape));
    }
    if (!result_.errors.empty()) return std::move(result_);
    for (const derived_region& d : derived) add_derived(d);
    if (!result_.errors.empty()) return std::move(result_);
    decompose();
    check(*sections.text);
    result_.workspace = std::move(ws_);
    return std::move(result_);
}

}  // namespace

workspace_result read_workspace(std::string_view text, const std::string& file, const std::vector<derived_region>& derived) {
    try {
        return reader(file).read(text, derived);
    } catch (const std::exception& e) {
        // Boost.Geometry throws on input it cannot clip; the caller gets a diagnostic instead.
        workspace_result r;
        r.errors.push_back({{file, 0, 0}, std::string("the map's geometry could not be decomposed: ") + e.what()});
        return r;
    }
}

workspace_result read_workspace_file(const std::string& path, const std::vector<derived_region>& derived) {
    const auto fail = [&](std::string message) {
        workspace_result r;
        r.errors.push_back({{path, 0, 0}, std::move(message)});
        return r;
    };
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return fail("this is a directory, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) return fail(std::string("cannot read the file: ") + std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) return fail("reading the file failed");
    return read_workspace(text.str(), path, derived);
}

}  // namespace gr1x
