// restrict_spec and the deletion-based minimal core.

#include <gr1x/analyze.hpp>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <tuple>

namespace gr1x {

spec restrict_spec(const spec& s, const std::function<bool(conjunct_ref)>& keep) {
    spec out = s;  // variables and the expr store stay, so formulas keep their ids
    for (section sec : all_sections) {
        std::vector<conjunct>& kept = out[sec];
        kept.clear();
        const std::vector<conjunct>& all = s[sec];
        for (std::uint32_t k = 0; k < all.size(); ++k)
            if (keep({sec, k})) kept.push_back(all[k]);
    }
    return out;
}

namespace {

// The sentences among the candidates, in spec order (section, then index, of their first
// conjunct). A sentence is a source line; conjuncts without a line stand alone, except the
// LTLMoP topology, which is one rule of the map and is kept or removed as a whole.
std::vector<std::vector<conjunct_ref>> sentences(const spec& s, std::vector<conjunct_ref> candidates) {
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    std::vector<std::vector<conjunct_ref>> groups;
    std::map<std::tuple<int, std::string, std::uint32_t>, std::size_t> group_of;  // (kind, file, line)
    for (conjunct_ref c : candidates) {
        const conjunct& cj = s[c.in].at(c.index);
        std::tuple<int, std::string, std::uint32_t> key;
        if (cj.text.starts_with("topology:"))
            key = {0, "", 0};
        else if (cj.where.line != 0)
            key = {1, cj.where.file, cj.where.line};
        else
            key = {2, "", static_cast<std::uint32_t>(groups.size())};  // a group of its own
        auto [it, fresh] = group_of.try_emplace(key, groups.size());
        if (fresh) groups.emplace_back();
        groups[it->second].push_back(c);
    }
    return groups;
}

}  // namespace

std::vector<conjunct_ref> minimal_core(const spec& s, const std::vector<conjunct_ref>& candidates,
                                       const std::function<bool(const spec&)>& fails) {
    const std::vector<std::vector<conjunct_ref>> groups = sentences(s, candidates);
    std::set<conjunct_ref> removed;
    auto without = [&](const std::vector<conjunct_ref>& group) {
        return restrict_spec(s, [&](conjunct_ref c) {
            return !removed.contains(c) && std::find(group.begin(), group.end(), c) == group.end();
        });
    };
    // One pass suffices when `fails` is monotone (removing conjuncts never makes a passing
    // spec fail), but not every check is: under init `all`, dropping an initial condition adds
    // initial states. So a kept sentence is confirmed only by a test against the final set (no
    // removal after it), and the others are tested again; when `fails` is monotone each such
    // retest confirms, at one call.
    std::vector<bool> dropped(groups.size(), false);
    constexpr std::size_t untested = ~std::size_t{0};
    std::vector<std::size_t> tested_at(groups.size(), untested);  // removals made before its last test
    std::size_t removals = 0;
    for (bool again = true; again;) {
        again = false;
        for (std::size_t g = 0; g < groups.size(); ++g) {
            if (dropped[g] || tested_at[g] == removals) continue;
            if (fails(without(groups[g]))) {
                removed.insert(groups[g].begin(), groups[g].end());
                dropped[g] = true;
                ++removals;
            } else {
                tested_at[g] = removals;
            }
        }
        for (std::size_t g = 0; g < groups.size(); ++g)
            if (!dropped[g] && tested_at[g] != removals) again = true;
    }
    std::vector<conjunct_ref> core;
    for (std::size_t g = 0; g < groups.size(); ++g)
        if (!dropped[g]) core.insert(core.end(), groups[g].begin(), groups[g].end());
    std::sort(core.begin(), core.end());
    return core;
}

}  // namespace gr1x
