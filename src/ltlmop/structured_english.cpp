// LTLMoP's structured English (reference/ltlmop.md §b). A sentence becomes a list of word
// tokens and is read by recursive descent over that list: first its form (group, initial
// condition, conditional, macro, requirement), then its Boolean formulas. LTLMoP rewrites the
// text with regexes and then fails on whatever is left; reading tokens lets the message name
// the word or phrase that is wrong.
//
// Deviations from LTLMoP HEAD, all of them accepting more and none changing the meaning of a
// sentence HEAD accepts:
//  * a period that ends the sentence is dropped (HEAD keeps it and fails on "porch.");
//  * as in the 2011 parser (b.8), standalone `do` and `sense` inside a requirement are noise,
//    so `Always do not radio` and `Sense person and do not sense person` are read;
//  * `... starts with true|false` must be the whole rest of the sentence (HEAD looks for the
//    substring, so a proposition named `falsehood` would trigger it);
//  * `Stay there` is also read as a sentence of its own, [](STAY);
//  * the leading keywords (`group`, `if`) are looked for at the start of the sentence only.

#include "ltlmop/structured_english.hpp"

#include "ltlmop/locations.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <map>
#include <optional>
#include <span>
#include <string_view>

namespace gr1x::detail {
namespace {

enum class token_kind : std::uint8_t { word, number, open, close, comma };

struct token {
    token_kind kind = token_kind::word;
    std::string text;   ///< as written: proposition and region names are case-sensitive
    std::string lower;  ///< keywords are not
};
using tokens = std::span<const token>;

// Ends the reading of one sentence; becomes its diagnostic.
struct sentence_error {
    std::string message;
};

std::string lowercase(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

std::vector<token> tokenize(std::string_view text) {
    // HEAD keeps a final period and then fails on "porch."; here it just ends the sentence.
    if (!text.empty() && text.back() == '.') text.remove_suffix(1);
    std::vector<token> out;
    for (std::size_t i = 0; i < text.size();) {
        const char c = text[i];
        if (c == ' ' || c == '\t') {
            ++i;
            continue;
        }
        token t;
        std::size_t j = i + 1;
        if (word_char(c)) {
            while (j < text.size() && word_char(text[j])) ++j;
            const std::string_view w = text.substr(i, j - i);
            if (std::all_of(w.begin(), w.end(), digit)) {
                t.kind = token_kind::number;
                // A distance such as `within 2.5 of r` is one number.
                if (j + 1 < text.size() && text[j] == '.' && digit(text[j + 1])) {
                    j += 2;
                    while (j < text.size() && digit(text[j])) ++j;
                }
            }
        } else if (c == '(') {
            t.kind = token_kind::open;
        } else if (c == ')') {
            t.kind = token_kind::close;
        } else if (c == ',') {
            t.kind = token_kind::comma;
        } else {
            throw sentence_error{"unexpected character '" + std::string(1, c) + "'"};
        }
        t.text = text.substr(i, j - i);
        t.lower = lowercase(t.text);
        out.push_back(std::move(t));
        i = j;
    }
    return out;
}

std::vector<token> without_commas(tokens ts) {
    std::vector<token> out;
    for (const token& t : ts)
        if (t.kind != token_kind::comma) out.push_back(t);
    return out;
}

std::string spelled(tokens ts) {
    std::string out;
    for (const token& t : ts) out += (out.empty() ? "" : " ") + t.text;
    return out;
}

// The number of tokens that spell `phrase` (lower-case words, single spaces) at `at`, or 0.
std::size_t match(tokens ts, std::size_t at, std::string_view phrase) {
    std::size_t n = 0;
    while (!phrase.empty()) {
        const std::size_t space = phrase.find(' ');
        const std::string_view w = phrase.substr(0, space);
        if (at + n >= ts.size() || ts[at + n].kind != token_kind::word || ts[at + n].lower != w) return 0;
        ++n;
        phrase = space == std::string_view::npos ? std::string_view{} : phrase.substr(space + 1);
    }
    return n;
}

// The first place at parenthesis depth 0, from `from` on, where `phrase` is spelled.
std::optional<std::size_t> find_top(tokens ts, std::string_view phrase, std::size_t from = 0) {
    int depth = 0;
    for (std::size_t i = 0; i < ts.size(); ++i) {
        if (ts[i].kind == token_kind::open)
            ++depth;
        else if (ts[i].kind == token_kind::close)
            --depth;
        else if (depth == 0 && i >= from && match(ts, i, phrase))
            return i;
    }
    return std::nullopt;
}

// Edit distance counting a swap of two neighbouring letters as one edit ("dorp" -> "drop"),
// the commonest typo.
std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
        for (std::size_t j = 1; j <= b.size(); ++j) {
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0U : 1U)});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[a.size()][b.size()];
}

// `between A and B`, `within D of|from R`, `near R` (a.4) at `at`.
struct locative {
    derived_region region;
    std::size_t length = 0;
};
std::optional<locative> read_locative(tokens ts, std::size_t at) {
    const auto is = [&](std::size_t k, token_kind kind) { return at + k < ts.size() && ts[at + k].kind == kind; };
    locative l;
    if (match(ts, at, "between") && is(1, token_kind::word) && match(ts, at + 2, "and") && is(3, token_kind::word)) {
        l.region.type = derived_region::kind::between;
        l.region.first = ts[at + 1].text;
        l.region.second = ts[at + 3].text;
        l.length = 4;
    } else if (match(ts, at, "near") && is(1, token_kind::word)) {
        l.region.first = ts[at + 1].text;
        l.length = 2;
    } else if (match(ts, at, "within") && is(1, token_kind::number) &&
               (match(ts, at + 2, "of") || match(ts, at + 2, "from")) && is(3, token_kind::word)) {
        const std::string& d = ts[at + 1].text;
        std::from_chars(d.data(), d.data() + d.size(), l.region.distance);
        l.region.first = ts[at + 3].text;
        l.length = 4;
    } else {
        return std::nullopt;
    }
    return l;
}

// The tense and edge phrases of conditions (b.3). A tense phrase is an optional subject and
// a verb; "not" in the verb negates what the phrase governs.
enum class phrase_kind : std::uint8_t { past, present, rise, fall };
struct phrase {
    phrase_kind kind = phrase_kind::past;
    bool negated = false;
    std::size_t length = 0;

    bool edge() const { return kind == phrase_kind::rise || kind == phrase_kind::fall; }
};

constexpr std::array<std::string_view, 4> subjects = {"the robot ", "you ", "it ", ""};
constexpr std::array<std::string_view, 16> past_verbs = {
    "was in",           "were in",         "was not in",         "were not in",
    "sensed",           "did not sense",   "was sensing",        "were sensing",
    "was not sensing",  "were not sensing", "activated",         "did not activate",
    "was activating",   "were activating", "was not activating", "were not activating"};
constexpr std::array<std::string_view, 12> present_verbs = {
    "is in",      "are in",      "is not in",      "are not in",      "is sensing",    "are sensing",
    "is not sensing", "are not sensing", "is activating", "are activating", "is not activating", "are not activating"};

std::optional<phrase> read_phrase(tokens ts, std::size_t at) {
    if (const std::size_t n = std::max(match(ts, at, "start of"), match(ts, at, "beginning of")))
        return phrase{phrase_kind::rise, false, n};
    if (const std::size_t n = match(ts, at, "end of")) return phrase{phrase_kind::fall, false, n};
    std::optional<phrase> longest;
    const auto try_verbs = [&](std::string_view subject, std::span<const std::string_view> verbs, phrase_kind kind) {
        for (std::string_view verb : verbs) {
            const std::size_t n = match(ts, at, std::string(subject) + std::string(verb));
            if (n && (!longest || n > longest->length)) longest = phrase{kind, verb.find("not ") != std::string_view::npos, n};
        }
    };
    for (std::string_view subject : subjects) {
        try_verbs(subject, past_verbs, phrase_kind::past);
        try_verbs(subject, present_verbs, phrase_kind::present);
    }
    return longest;
}

// What a word names. A region indexes english_vocabulary::regions; a proposition is a variable.
enum class prop_kind : std::uint8_t { sensor, robot, region };
struct named {
    prop_kind kind = prop_kind::sensor;
    std::uint32_t index = 0;
};

constexpr std::uint8_t bit(prop_kind k) { return static_cast<std::uint8_t>(1U << static_cast<unsigned>(k)); }
constexpr std::uint8_t every_kind = bit(prop_kind::sensor) | bit(prop_kind::robot) | bit(prop_kind::region);

std::string_view described(prop_kind k) {
    switch (k) {
        case prop_kind::sensor: return "a sensor";
        case prop_kind::robot: return "a robot proposition";
        case prop_kind::region: return "a region";
    }
    return "";
}

// Which value of a proposition a formula reads: the current one, the next one, or the next one
// of sensors only (set/reset events, and environment safety in the present tense).
enum class clock : std::uint8_t { now, next, sensors_next };

struct formula_rules {
    clock time = clock::now;
    std::uint8_t allowed = every_kind;
    std::string_view allowed_what;  ///< says which kinds `allowed` admits, for the message
    /// Set in a requirement, where `all G` is one conjunct per member (this one); elsewhere
    /// `all G` is the conjunction of the members.
    std::optional<std::size_t> member;
};

struct group {
    std::string name;
    std::vector<std::vector<token>> members;
};

// What a formula mentioned: its first proposition decides the section of a requirement.
struct formula_usage {
    std::optional<player> first;
    std::string sensor, robot;        ///< the first of each side, for messages
    const group* expanded = nullptr;  ///< the `all G` of a requirement, read member by member
    bool any_quantifier = false;      ///< an `any G` in a requirement
};

struct cursor {
    tokens ts;
    std::size_t pos = 0;
    int depth = 0;

    bool done() const { return pos >= ts.size(); }
    bool accept(std::string_view w) {
        if (!match(ts, pos, w)) return false;
        ++pos;
        return true;
    }
};

// The kind of requirement a condition guards, which fixes its tense rules (b.3).
enum class guarded : std::uint8_t { sys_safety, env_safety, liveness };

enum class requirement_type : std::uint8_t { safety, liveness, stay, go_and_stay };
struct requirement {
    requirement_type type = requirement_type::safety;
    std::vector<token> body;
};

// Liveness keywords are tried first, as in HEAD, so that `infinitely often do x` is a goal.
constexpr std::array<std::string_view, 5> liveness_keywords = {"go to", "visit", "infinitely often do",
                                                               "infinitely often sense", "infinitely often"};
constexpr std::array<std::string_view, 5> safety_keywords = {"always do", "always sense", "always", "do", "sense"};

enum class joint : std::uint8_t { none, if_then, unless, iff };

// The shapes named when a sentence has none of them; `lead` is spelled from word `at` on.
struct sentence_form {
    std::string_view lead;
    std::size_t at;
    std::string_view shape;
};
constexpr std::array<sentence_form, 15> sentence_forms = {{
    {"env starts with", 0, "Env starts with ..."},
    {"robot starts in", 0, "Robot starts in R [with ...]"},
    {"robot starts with", 0, "Robot starts with ..."},
    {"if", 0, "If ... then ..."},
    {"always", 0, "Always ..."},
    {"do", 0, "Do ..."},
    {"sense", 0, "Sense ..."},
    {"visit", 0, "Visit ..."},
    {"go to", 0, "Go to R [and stay there]"},
    {"infinitely often", 0, "Infinitely often ..."},
    {"group", 0, "Group G is R1, R2, ..."},
    {"after each time", 0, "After each time ..., visit ..."},
    {"is set on", 1, "P is set on ... and reset on ..."},
    {"is toggled when", 1, "P is toggled when ..."},
    {"stay there", 0, "Stay there"},
}};

std::vector<std::string_view> words_of(std::string_view s) {
    std::vector<std::string_view> out;
    while (!s.empty()) {
        const std::size_t space = s.find(' ');
        out.push_back(s.substr(0, space));
        s = space == std::string_view::npos ? std::string_view{} : s.substr(space + 1);
    }
    return out;
}

// Ranks the forms by how many of their leading words the sentence shares, then by the edit
// distance of those words, and names the three closest.
std::string closest_forms(tokens ts) {
    struct scored {
        std::size_t shared;
        std::size_t distance;
        std::string_view shape;
    };
    std::vector<scored> ranked;
    for (const sentence_form& f : sentence_forms) {
        const std::vector<std::string_view> lead = words_of(f.lead);
        std::size_t shared = 0;
        while (shared < lead.size() && match(ts, f.at + shared, lead[shared])) ++shared;
        std::string written;
        for (std::size_t k = f.at; k < std::min(ts.size(), f.at + lead.size()); ++k) written += (written.empty() ? "" : " ") + ts[k].lower;
        ranked.push_back({shared, edit_distance(written, f.lead), f.shape});
    }
    std::stable_sort(ranked.begin(), ranked.end(), [](const scored& a, const scored& b) {
        return a.shared != b.shared ? a.shared > b.shared : a.distance < b.distance;
    });
    return "\"" + std::string(ranked[0].shape) + "\", \"" + std::string(ranked[1].shape) + "\" or \"" +
           std::string(ranked[2].shape) + "\"";
}

class english_reader {
public:
    english_reader(const english_vocabulary& v, spec& s) : v_(v), s_(s) {
        const auto add = [&](const std::vector<std::uint32_t>& vars, prop_kind kind) {
            for (std::uint32_t var : vars) names_.emplace(s_.variables.at(var).name, named{kind, var});
        };
        add(v_.sensors, prop_kind::sensor);
        add(v_.robot_props, prop_kind::robot);
        for (std::size_t r = 0; r < v_.regions.size(); ++r)
            names_.emplace(v_.regions[r].name, named{prop_kind::region, static_cast<std::uint32_t>(r)});
    }

    /// Reads one sentence; its conjuncts and warnings are added only when it is read whole.
    std::optional<diagnostic> read(const spec_sentence_line& line, std::vector<diagnostic>& warnings) {
        line_ = &line;
        pending_.clear();
        pending_warnings_.clear();
        try {
            sentence(tokenize(line.line.text));
        } catch (const sentence_error& e) {
            return diagnostic{where(), "cannot read \"" + line.line.text + "\": " + e.message};
        }
        for (const auto& [sec, f] : pending_) s_[sec].push_back({f, where(), line.line.text, line.spec_line});
        for (std::string& w : pending_warnings_) warnings.push_back({where(), "\"" + line.line.text + "\": " + std::move(w)});
        return std::nullopt;
    }

private:
    expr_store& e() { return s_.exprs; }
    source_location where() const { return {v_.file, line_->line.line, line_->line.column}; }
    void emit(section sec, expr_id f) { pending_.emplace_back(sec, f); }

    std::optional<named> find(const std::string& name) const {
        const auto it = names_.find(name);
        return it == names_.end() ? std::nullopt : std::optional<named>(it->second);
    }
    const group* find_group(const std::string& name) const {
        const auto it = group_index_.find(name);
        return it == group_index_.end() ? nullptr : &groups_[it->second];
    }

    std::string unknown_word(const std::string& w) const {
        if (find_group(w)) return "'" + w + "' is a group; write 'any " + w + "' or 'all " + w + "'";
        std::string message = "'" + w + "' is not a sensor, action, custom proposition or region";
        const std::string lower = lowercase(w);
        std::optional<std::string> best;
        std::size_t best_distance = std::max<std::size_t>(1, w.size() / 3) + 1;
        const auto consider = [&](const std::string& name) {
            if (name.find('$') != std::string::npos) return;  // derived regions are not typed
            const std::size_t d = edit_distance(lower, lowercase(name));
            if (d < best_distance) {
                best = name;
                best_distance = d;
            }
        };
        for (const auto& entry : names_) consider(entry.first);
        for (const auto& entry : group_index_) consider(entry.first);
        if (best) message += " (did you mean '" + *best + "'?)";
        return message;
    }

    // ---- values

    expr_id value(named n, bool next) {
        if (n.kind == prop_kind::region) return at_any_location(s_, v_.location_variable, v_.regions[n.index].locations, next);
        return e().variable(n.index, expr_type::boolean, next);
    }
    // "Stay there": the location does not change.
    expr_id stay() {
        return e().equal(e().variable(v_.location_variable, expr_type::integer, true),
                         e().variable(v_.location_variable, expr_type::integer, false));
    }
    // Every proposition of `vars` true or false (`... starts with true|false`); none when empty.
    std::optional<expr_id> all_set(const std::vector<std::uint32_t>& vars, bool on) {
        if (vars.empty()) return std::nullopt;
        expr_id f = e().boolean(true);
        for (std::uint32_t var : vars) {
            const expr_id x = e().variable(var, expr_type::boolean, false);
            f = e().conjunction(f, on ? x : e().negation(x));
        }
        return f;
    }

    // ---- Boolean formulas: iff < implies < or < and < not < atom

    expr_id formula(tokens ts, const formula_rules& r, formula_usage& u) {
        if (ts.empty()) throw sentence_error{"a formula is missing"};
        cursor c{ts};
        const expr_id f = equivalence(c, r, u);
        if (!c.done()) throw sentence_error{"unexpected '" + c.ts[c.pos].text + "' after '" + spelled(ts.first(c.pos)) + "'"};
        return f;
    }
    // operand (word operand)*, combined from the left.
    template <class Operand, class Combine>
    expr_id left_associative(cursor& c, std::string_view word, Operand operand, Combine combine) {
        expr_id f = operand();
        while (c.accept(word)) f = combine(f, operand());
        return f;
    }
    expr_id equivalence(cursor& c, const formula_rules& r, formula_usage& u) {
        return left_associative(c, "iff", [&] { return implication(c, r, u); },
                                [&](expr_id a, expr_id b) { return e().equivalence(a, b); });
    }
    expr_id implication(cursor& c, const formula_rules& r, formula_usage& u) {
        const expr_id f = disjunction(c, r, u);
        return c.accept("implies") ? e().implication(f, implication(c, r, u)) : f;
    }
    expr_id disjunction(cursor& c, const formula_rules& r, formula_usage& u) {
        return left_associative(c, "or", [&] { return conjunction(c, r, u); },
                                [&](expr_id a, expr_id b) { return e().disjunction(a, b); });
    }
    expr_id conjunction(cursor& c, const formula_rules& r, formula_usage& u) {
        return left_associative(c, "and", [&] { return negation(c, r, u); },
                                [&](expr_id a, expr_id b) { return e().conjunction(a, b); });
    }
    expr_id negation(cursor& c, const formula_rules& r, formula_usage& u) {
        return c.accept("not") ? e().negation(negation(c, r, u)) : atom(c, r, u);
    }
    expr_id atom(cursor& c, const formula_rules& r, formula_usage& u) {
        // No hand-written sentence nests this deep; the limit keeps the stack bounded.
        constexpr int max_depth = 100;
        if (c.done()) throw sentence_error{"'" + spelled(c.ts) + "' ends where a proposition or region is expected"};
        const token& t = c.ts[c.pos];
        if (t.kind == token_kind::open) {
            if (++c.depth > max_depth) throw sentence_error{"parentheses are nested too deeply"};
            ++c.pos;
            const expr_id f = equivalence(c, r, u);
            if (c.done() || c.ts[c.pos].kind != token_kind::close) throw sentence_error{"a ')' is missing"};
            ++c.pos;
            --c.depth;
            return f;
        }
        if (t.kind != token_kind::word) throw sentence_error{"unexpected '" + t.text + "'"};
        if (t.lower == "true" || t.lower == "false") {
            ++c.pos;
            return e().boolean(t.lower == "true");
        }
        if ((t.lower == "any" || t.lower == "all") && c.pos + 1 < c.ts.size()) return quantified(c, r, u);
        if (const std::optional<locative> l = read_locative(c.ts, c.pos)) {
            c.pos += l->length;
            return derived(l->region, spelled(c.ts.subspan(c.pos - l->length, l->length)), r, u);
        }
        const std::optional<named> n = find(t.text);
        if (!n) throw sentence_error{unknown_word(t.text)};
        ++c.pos;
        return proposition(*n, t.text, r, u);
    }

    expr_id proposition(named n, const std::string& name, const formula_rules& r, formula_usage& u) {
        if (!(r.allowed & bit(n.kind)))
            throw sentence_error{"'" + name + "' is " + std::string(described(n.kind)) + ", but only " + std::string(r.allowed_what) + " may appear here"};
        const player owner = n.kind == prop_kind::sensor ? player::env : player::sys;
        if (!u.first) u.first = owner;
        std::string& first_of_side = owner == player::env ? u.sensor : u.robot;
        if (first_of_side.empty()) first_of_side = name;
        return value(n, r.time == clock::next || (r.time == clock::sensors_next && n.kind == prop_kind::sensor));
    }

    expr_id derived(const derived_region& d, const std::string& phrase_text, const formula_rules& r, formula_usage& u) {
        const std::optional<named> n = find(d.name());
        if (n) return proposition(*n, phrase_text, r, u);
        std::string message = "'" + phrase_text + "' is not a region of the map";
        for (const std::string* name : {&d.first, &d.second})
            if (!name->empty() && !find(*name)) message += "; " + unknown_word(*name);
        throw sentence_error{message};
    }

    // `any G` is the disjunction of the members, `all G` their conjunction, or, in a
    // requirement, one member per conjunct; an empty group is FALSE (b.3).
    expr_id quantified(cursor& c, const formula_rules& r, formula_usage& u) {
        const bool all = c.ts[c.pos].lower == "all";
        const std::string& name = c.ts[c.pos + 1].text;
        const group* g = find_group(name);
        if (!g) throw sentence_error{"'" + name + "' is not a group defined before this sentence (define it with 'Group " + name + " is ...')"};
        c.pos += 2;
        if (all && r.member) {
            if (u.expanded && u.expanded != g) throw sentence_error{"only one 'all' group can be spread over the conjuncts of a requirement"};
            u.expanded = g;
            if (*r.member >= g->members.size()) return e().boolean(false);
            formula_rules inner = r;
            inner.member.reset();
            return formula(g->members[*r.member], inner, u);
        }
        if (!all && r.member) u.any_quantifier = true;
        if (g->members.empty()) return e().boolean(false);
        formula_rules inner = r;
        inner.member.reset();
        expr_id f = formula(g->members[0], inner, u);
        for (std::size_t m = 1; m < g->members.size(); ++m) {
            const expr_id next = formula(g->members[m], inner, u);
            f = all ? e().conjunction(f, next) : e().disjunction(f, next);
        }
        return f;
    }

    // ---- conditions

    // A condition is split at its tense and edge phrases; each phrase governs the formula up to
    // the next phrase, and the `and`/`or` that ends it joins the two (and before or). Text before
    // the first phrase reads the value that `bare` says (b.3).
    expr_id condition(tokens ts, guarded g, clock bare) {
        struct segment {
            std::optional<phrase> p;
            std::size_t at = 0;  ///< where the phrase starts; the body follows it
            std::size_t end = 0;
        };
        std::vector<segment> segments{segment{}};
        int depth = 0;
        for (std::size_t i = 0; i < ts.size();) {
            if (ts[i].kind == token_kind::open) ++depth;
            if (ts[i].kind == token_kind::close) --depth;
            if (const std::optional<phrase> p = depth == 0 ? read_phrase(ts, i) : std::nullopt) {
                segments.back().end = i;
                segments.push_back({p, i, 0});
                i += p->length;
            } else {
                ++i;
            }
        }
        segments.back().end = ts.size();
        if (segments.size() > 1 && segments[0].end == 0) segments.erase(segments.begin());

        const auto phrase_text = [&](const segment& s) { return spelled(ts.subspan(s.at, s.p->length)); };
        expr_id any = e().boolean(false), run = e().boolean(true);
        bool negate_next = false;
        for (std::size_t k = 0; k < segments.size(); ++k) {
            const segment& s = segments[k];
            const std::size_t begin = s.p ? s.at + s.p->length : s.at;
            tokens body = ts.subspan(begin, s.end - begin);
            bool joined_by_and = false;
            if (k + 1 < segments.size()) {
                const segment& next = segments[k + 1];
                if (!body.empty() && (body.back().lower == "and" || body.back().lower == "or")) {
                    joined_by_and = body.back().lower == "and";
                    body = body.first(body.size() - 1);
                } else if (body.empty() && s.p && !s.p->edge() && next.p->edge()) {
                    // `you were activating start of x`: the edge phrase says it all.
                    negate_next = negate_next != s.p->negated;
                    continue;
                } else {
                    throw sentence_error{"the condition needs 'and' or 'or' before '" + phrase_text(next) + "'"};
                }
            }
            if (body.empty()) throw sentence_error{s.p ? "nothing follows '" + phrase_text(s) + "'" : "the condition is empty"};
            expr_id f = s.p ? phrase_value(*s.p, phrase_text(s), body, g) : bare_value(body, bare);
            if ((s.p && s.p->negated) != negate_next) f = e().negation(f);
            negate_next = false;
            run = e().conjunction(run, f);
            if (!joined_by_and) {
                any = e().disjunction(any, run);
                run = e().boolean(true);
            }
        }
        return any;
    }

    expr_id bare_value(tokens body, clock time) {
        formula_rules r;
        r.time = time;
        formula_usage u;
        return formula(body, r, u);
    }

    expr_id phrase_value(const phrase& p, const std::string& text, tokens body, guarded g) {
        if (p.edge()) return edge(p.kind == phrase_kind::rise, text, body, g);
        formula_rules r;
        if (p.kind == phrase_kind::present)
            r.time = g == guarded::sys_safety ? clock::next : g == guarded::env_safety ? clock::sensors_next : clock::now;
        formula_usage u;
        const expr_id f = formula(body, r, u);
        if (p.kind == phrase_kind::present && g == guarded::env_safety && !u.robot.empty())
            pending_warnings_.push_back("an environment assumption cannot see the robot's next step, so '" + text + " " + u.robot +
                                        "' reads the current value, as if it were in the past tense");
        return f;
    }

    // `start of p` is !p & next(p), `end of p` is p & !next(p).
    expr_id edge(bool rise, const std::string& text, tokens body, guarded g) {
        if (g == guarded::liveness)
            throw sentence_error{"'" + text + "' cannot guard a goal, which reads only the current step"};
        if (body.size() != 1 || body[0].kind != token_kind::word)
            throw sentence_error{"'" + text + "' takes a single proposition, not '" + spelled(body) + "'"};
        const std::optional<named> n = find(body[0].text);
        if (!n) throw sentence_error{unknown_word(body[0].text)};
        if (g == guarded::env_safety && n->kind != prop_kind::sensor)
            throw sentence_error{"in an environment assumption '" + text + "' takes a sensor, and '" + body[0].text + "' is " +
                                 std::string(described(n->kind))};
        const expr_id now = value(*n, false), next = value(*n, true);
        return rise ? e().conjunction(e().negation(now), next) : e().conjunction(now, e().negation(next));
    }

    // ---- requirements

    bool noise(const token& t) const { return (t.lower == "do" || t.lower == "sense") && !find(t.text); }

    std::optional<requirement> read_requirement(tokens ts) const {
        const auto body_after = [&](std::size_t n) {
            std::vector<token> body;
            for (const token& t : ts.subspan(n))
                if (!noise(t)) body.push_back(t);
            return body;
        };
        for (std::string_view keyword : liveness_keywords)
            if (const std::size_t n = match(ts, 0, keyword)) {
                std::vector<token> body = body_after(n);
                const std::optional<std::size_t> stay = find_top(body, "stay");
                if (!stay) return requirement{requirement_type::liveness, std::move(body)};
                const std::size_t k = *stay;
                const bool ends = k + 1 == body.size() || (k + 2 == body.size() && match(body, k + 1, "there"));
                if (k == 0 || !match(body, k - 1, "and") || !ends)
                    throw sentence_error{"a goal may end with 'and stay there', but 'stay' cannot appear elsewhere in it"};
                body.resize(k - 1);
                return requirement{requirement_type::go_and_stay, std::move(body)};
            }
        for (std::string_view keyword : safety_keywords)
            if (const std::size_t n = match(ts, 0, keyword)) return requirement{requirement_type::safety, body_after(n)};
        if ((ts.size() == 1 && match(ts, 0, "stay")) || (ts.size() == 2 && match(ts, 0, "stay there")))
            return requirement{requirement_type::stay, {}};
        return std::nullopt;
    }

    struct built_requirement {
        section where = section::sys_trans;
        guarded condition_kind = guarded::sys_safety;
        std::vector<expr_id> formulas;  ///< one per member of an `all G`
        bool and_stay = false;          ///< `go to R and stay there`: also [](R -> STAY) per formula
    };

    built_requirement build(const requirement& req) {
        built_requirement b;
        if (req.type == requirement_type::stay) {
            b.formulas = {stay()};
            return b;
        }
        if (req.body.empty()) throw sentence_error{"the requirement has no formula"};
        const bool safety = req.type == requirement_type::safety;
        // Safety reads every proposition's next value, goals the current one (b.3).
        formula_rules r;
        r.time = safety ? clock::next : clock::now;
        r.member = 0;
        formula_usage u;
        b.formulas.push_back(formula(req.body, r, u));
        for (std::size_t m = 1; u.expanded && m < u.expanded->members.size(); ++m) {
            r.member = m;
            formula_usage again;
            b.formulas.push_back(formula(req.body, r, again));
        }
        const bool env = u.first == player::env;
        if (safety) {
            if (u.any_quantifier)
                throw sentence_error{"'any' cannot be used in a safety requirement (LTLMoP does not support it); use 'all' or join the regions with 'or'"};
            if (!u.sensor.empty() && !u.robot.empty())
                throw sentence_error{"a safety requirement may not mix environment propositions ('" + u.sensor +
                                     "') and robot propositions ('" + u.robot + "')"};
            b.where = env ? section::env_trans : section::sys_trans;
            b.condition_kind = env ? guarded::env_safety : guarded::sys_safety;
        } else {
            if (req.type == requirement_type::go_and_stay && env)
                throw sentence_error{"'and stay there' needs a robot goal, but '" + u.sensor + "' is a sensor"};
            b.where = env ? section::env_liveness : section::sys_liveness;
            b.condition_kind = guarded::liveness;
            b.and_stay = req.type == requirement_type::go_and_stay;
        }
        return b;
    }

    static expr_id combine(expr_store& x, joint j, expr_id condition, expr_id required) {
        switch (j) {
            case joint::none: return required;
            case joint::if_then: return x.implication(condition, required);
            case joint::unless: return x.disjunction(required, condition);
            case joint::iff: return x.equivalence(condition, required);
        }
        return required;
    }

    void conditional(tokens required, joint j, tokens condition_tokens) {
        const std::optional<requirement> req = read_requirement(required);
        if (!req)
            throw sentence_error{"the requirement '" + spelled(required) +
                                 "' is not a safety ('Always ...', 'Do ...', 'Sense ...'), a goal ('Visit ...', "
                                 "'Go to ...', 'Infinitely often ...') or 'stay there'"};
        requirement_sentence(*req, j, condition_tokens);
    }

    void requirement_sentence(const requirement& req, joint j, tokens condition_tokens) {
        const built_requirement b = build(req);
        if (b.and_stay && j == joint::iff) throw sentence_error{"'and stay there' cannot be used with 'if and only if'"};
        const expr_id c = j == joint::none ? e().boolean(true) : condition(condition_tokens, b.condition_kind, clock::now);
        for (expr_id f : b.formulas) {
            emit(b.where, combine(e(), j, c, f));
            // The guard of "stay there" is the current location, like the goal's (b.3).
            if (b.and_stay) emit(section::sys_trans, combine(e(), j, c, e().implication(f, stay())));
        }
    }

    // ---- the other sentence forms

    void sentence(const std::vector<token>& all) {
        const std::vector<token> plain = without_commas(all);  // commas act as spaces (b.1)
        const tokens ts = plain;
        if (ts.empty()) throw sentence_error{"the sentence is empty"};
        if (match(ts, 0, "group")) return group_definition(all);
        for (std::string_view lead : {"environment starts with", "env starts with"})
            if (const std::size_t n = match(ts, 0, lead)) return starts_with(ts.subspan(n), v_.sensors, section::env_init);
        for (std::string_view lead : {"robot starts", "robot start", "you starts", "you start", "starts", "start"})
            if (const std::size_t n = match(ts, 0, lead); n && (match(ts, n, "in") || match(ts, n, "with"))) return robot_starts(ts.subspan(n));
        if (match(ts, 0, "if")) {
            const std::optional<std::size_t> then = find_top(ts, "then");
            if (!then) throw sentence_error{"'If' needs a 'then': 'If ... then ...'"};
            return conditional(ts.subspan(*then + 1), joint::if_then, ts.subspan(1, *then - 1));
        }
        if (match(ts, 0, "after each time")) return after_each_time(all);
        if (match(ts, 1, "is set on")) return set_reset(ts);
        if (match(ts, 1, "is toggled when") || match(ts, 1, "is toggled on")) return toggle(ts);
        if (const std::optional<std::size_t> k = find_top(ts, "unless")) return conditional(ts.first(*k), joint::unless, ts.subspan(*k + 1));
        if (const std::optional<std::size_t> k = find_top(ts, "if and only if")) return conditional(ts.first(*k), joint::iff, ts.subspan(*k + 4));
        if (const std::optional<requirement> req = read_requirement(ts)) return requirement_sentence(*req, joint::none, {});
        throw sentence_error{"this is not a sentence form of LTLMoP's structured English; the closest forms are " + closest_forms(ts)};
    }

    // `Group rooms is living, bedroom, deck`: members are split at commas and `empty` is
    // ignored; a name ending in `s` also gets its singular as an alias (b.3).
    void group_definition(tokens ts) {
        if (ts.size() < 3 || ts[1].kind != token_kind::word || !(match(ts, 2, "is") || match(ts, 2, "are")))
            throw sentence_error{"a group is defined as 'Group NAME is R1, R2, ...'"};
        const std::string& name = ts[1].text;
        if (const std::optional<named> n = find(name)) throw sentence_error{"'" + name + "' is already " + std::string(described(n->kind))};
        if (find_group(name)) throw sentence_error{"the group '" + name + "' is already defined"};
        group g{name, {}};
        std::vector<token> member;
        const auto end_member = [&] {
            if (!member.empty() && !(member.size() == 1 && member[0].lower == "empty")) {
                formula_usage u;
                formula(member, {}, u);  // names an unknown member here rather than at each use
                g.members.push_back(member);
            }
            member.clear();
        };
        for (const token& t : ts.subspan(3)) {
            if (t.kind == token_kind::comma)
                end_member();
            else
                member.push_back(t);
        }
        end_member();
        groups_.push_back(std::move(g));
        const std::size_t index = groups_.size() - 1;
        group_index_.emplace(name, index);
        if (name.size() > 1 && name.back() == 's') {
            const std::string singular = name.substr(0, name.size() - 1);
            if (!find(singular)) group_index_.emplace(singular, index);
        }
    }

    // `Env starts with ...` (sensors only) and `Robot starts with ...` (robot propositions only).
    void starts_with(tokens rest, const std::vector<std::uint32_t>& props, section sec) {
        const bool env = sec == section::env_init;
        if (rest.empty()) throw sentence_error{"nothing follows 'starts with'"};
        if (rest.size() == 1 && (rest[0].lower == "true" || rest[0].lower == "false")) {
            if (const std::optional<expr_id> f = all_set(props, rest[0].lower == "true")) emit(sec, *f);
            return;
        }
        formula_rules r;
        r.allowed = env ? bit(prop_kind::sensor) : bit(prop_kind::robot);
        r.allowed_what = env ? "sensors" : "robot propositions (actions and customs)";
        formula_usage u;
        emit(sec, formula(rest, r, u));
    }

    // `starts in R [with ...]` or `starts with ...`, after the subject.
    void robot_starts(tokens rest) {
        if (match(rest, 0, "with")) return starts_with(rest.subspan(1), v_.robot_props, section::sys_init);
        const std::optional<std::size_t> with = find_top(rest, "with", 1);
        formula_rules r;
        r.allowed = bit(prop_kind::region);
        r.allowed_what = "regions";
        formula_usage u;
        const tokens in = rest.subspan(1, (with ? *with : rest.size()) - 1);
        if (in.empty()) throw sentence_error{"a region must follow 'starts in'"};
        emit(section::sys_init, formula(in, r, u));
        if (with) starts_with(rest.subspan(*with + 1), v_.robot_props, section::sys_init);
    }

    named macro_target(const token& t) const {
        const std::optional<named> n = find(t.text);
        if (!n) throw sentence_error{unknown_word(t.text)};
        if (n->kind != prop_kind::robot)
            throw sentence_error{"'" + t.text + "' is " + std::string(described(n->kind)) +
                                 "; only a robot proposition (an action or a custom) can be set, reset or toggled"};
        return *n;
    }

    // `P is set on SET and reset on RESET`. Events read sensors' next values and the robot's
    // current ones:  (SET & !RESET) -> P',  RESET -> !P',  (P & !RESET) -> P',  (!P & !SET) -> !P'.
    void set_reset(tokens ts) {
        const named p = macro_target(ts[0]);
        const std::optional<std::size_t> reset = find_top(ts, "and reset on", 4);
        if (!reset) throw sentence_error{"a memory is written 'P is set on ... and reset on ...'"};
        const expr_id on = condition(ts.subspan(4, *reset - 4), guarded::sys_safety, clock::sensors_next);
        const expr_id off = condition(ts.subspan(*reset + 3), guarded::sys_safety, clock::sensors_next);
        const expr_id now = value(p, false), next = value(p, true);
        emit(section::sys_trans, e().implication(e().conjunction(on, e().negation(off)), next));
        emit(section::sys_trans, e().implication(off, e().negation(next)));
        emit(section::sys_trans, e().implication(e().conjunction(now, e().negation(off)), next));
        emit(section::sys_trans, e().implication(e().conjunction(e().negation(now), e().negation(on)), e().negation(next)));
    }

    // `P is toggled when|on EVENT`, EVENT read as a system-safety condition:
    // (P & E) -> !P',  (!P & E) -> P',  (P & !E) -> P',  (!P & !E) -> !P'.
    void toggle(tokens ts) {
        const named p = macro_target(ts[0]);
        const expr_id event = condition(ts.subspan(4), guarded::sys_safety, clock::now);
        const expr_id now = value(p, false), next = value(p, true), quiet = e().negation(event);
        emit(section::sys_trans, e().implication(e().conjunction(now, event), e().negation(next)));
        emit(section::sys_trans, e().implication(e().conjunction(e().negation(now), event), next));
        emit(section::sys_trans, e().implication(e().conjunction(now, quiet), next));
        emit(section::sys_trans, e().implication(e().conjunction(e().negation(now), quiet), e().negation(next)));
    }

    // `After each time COND, visit φ` (HEAD only): a memory m, set by COND and cleared by φ,
    // with  [](m' <-> ((COND' | m) & !φ')),  [](!m & m' -> STAY)  and  []<>(m -> φ)  (b.3).
    // m is a new sys Boolean `m_<the words of COND>` (made unique), declared at the sentence.
    void after_each_time(tokens all) {
        std::size_t comma = 3;
        while (comma < all.size() && all[comma].kind != token_kind::comma) ++comma;
        if (comma == all.size()) throw sentence_error{"a comma must end the event: 'After each time ..., visit ...'"};
        const std::vector<token> event_tokens = without_commas(all.subspan(3, comma - 3));
        const std::vector<token> goal_tokens = without_commas(all.subspan(comma + 1));
        const std::optional<requirement> req = read_requirement(goal_tokens);
        if (!req || req->type != requirement_type::liveness)
            throw sentence_error{"'After each time ...,' must be followed by a goal ('visit ...', 'go to ...')"};
        formula_rules now_rules, next_rules;
        next_rules.time = clock::next;
        formula_usage u;
        const expr_id goal_now = formula(req->body, now_rules, u), goal_next = formula(req->body, next_rules, u);
        if (event_tokens.empty()) throw sentence_error{"the event after 'After each time' is empty"};
        const expr_id event = condition(event_tokens, guarded::sys_safety, clock::next);

        std::string name = "m";
        for (const token& t : event_tokens)
            if (t.kind == token_kind::word || t.kind == token_kind::number) name += "_" + t.text;
        const std::string base = name;
        for (int k = 2; s_.find_variable(name); ++k) name = base + "_" + std::to_string(k);
        const auto m = static_cast<std::uint32_t>(s_.variables.size());
        s_.variables.push_back({name, player::sys, expr_type::boolean, 0, 1, where()});
        const expr_id m_now = e().variable(m, expr_type::boolean, false), m_next = e().variable(m, expr_type::boolean, true);

        emit(section::sys_trans, e().equivalence(m_next, e().conjunction(e().disjunction(event, m_now), e().negation(goal_next))));
        emit(section::sys_trans, e().implication(e().conjunction(e().negation(m_now), m_next), stay()));
        emit(section::sys_liveness, e().implication(m_now, goal_now));
    }

    const english_vocabulary& v_;
    spec& s_;
    std::map<std::string, named> names_;  // ordered, so that suggestions do not depend on hashing
    std::vector<group> groups_;
    std::map<std::string, std::size_t> group_index_;
    const spec_sentence_line* line_ = nullptr;
    std::vector<std::pair<section, expr_id>> pending_;
    std::vector<std::string> pending_warnings_;
};

bool skipped(const std::string& text) { return text.empty() || text.front() == '#'; }

}  // namespace

std::vector<derived_region> find_locative_phrases(const std::vector<spec_sentence_line>& lines) {
    std::vector<derived_region> out;
    for (const spec_sentence_line& l : lines) {
        if (skipped(l.line.text)) continue;
        std::vector<token> ts;
        try {
            ts = without_commas(tokenize(l.line.text));
        } catch (const sentence_error&) {
            continue;  // reported when the sentence is read
        }
        for (std::size_t i = 0; i < ts.size(); ++i)
            if (const std::optional<locative> found = read_locative(ts, i)) {
                if (std::find(out.begin(), out.end(), found->region) == out.end()) out.push_back(found->region);
                i += found->length - 1;
            }
    }
    return out;
}

std::vector<diagnostic> translate_structured_english(const std::vector<spec_sentence_line>& lines,
                                                     const english_vocabulary& vocabulary, spec& s,
                                                     std::vector<diagnostic>& warnings) {
    english_reader reader(vocabulary, s);
    std::vector<diagnostic> errors;
    for (const spec_sentence_line& l : lines)
        if (!skipped(l.line.text))
            if (std::optional<diagnostic> d = reader.read(l, warnings)) errors.push_back(std::move(*d));
    return errors;
}

}  // namespace gr1x::detail
