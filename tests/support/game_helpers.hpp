#pragma once
// Helpers for tests that build games from spec text.

#include "support/parse_helpers.hpp"

#include <gr1x/compile.hpp>
#include <gr1x/game.hpp>

#include <map>
#include <string>
#include <vector>

namespace gr1x::test {

inline game compile_text(const std::string& text, input_format format = input_format::structuredslugs,
                         compile_options options = {}) {
    return compile(parse_ok(text, format), options);
}

/// The variable values of state s, in declaration order.
inline std::vector<std::int64_t> values_of(const game& g, node_id s) {
    std::vector<std::int64_t> v;
    for (std::uint32_t var = 0; var < g.layout().variables.size(); ++var) v.push_back(g.value(s, var));
    return v;
}

/// The state whose values are `v`; fails the test when there is none.
inline node_id state_with(const game& g, const std::vector<std::int64_t>& v) {
    for (node_id s = 0; s < g.num_states(); ++s)
        if (values_of(g, s) == v) return s;
    FAIL("no state with the given values");
    return 0;
}

}  // namespace gr1x::test
