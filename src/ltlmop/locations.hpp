#pragma once
// Formulas over the robot's location, which LTLMoP specs keep in one sys integer variable
// (0 .. count-1) instead of LTLMoP's region bits.

#include <gr1x/spec.hpp>

#include <cstdint>
#include <vector>

namespace gr1x::detail {

/// `location = k` (its next value when `next`).
inline expr_id at_location(spec& s, std::uint32_t var, std::uint32_t k, bool next) {
    return s.exprs.equal(s.exprs.variable(var, expr_type::integer, next), s.exprs.integer(k));
}

/// The robot is in one of `locations`; false for none.
inline expr_id at_any_location(spec& s, std::uint32_t var, const std::vector<std::uint32_t>& locations, bool next) {
    expr_id any = s.exprs.boolean(false);
    for (std::uint32_t k : locations) any = s.exprs.disjunction(any, at_location(s, var, k, next));
    return any;
}

/// LTLMoP's region bit encoding: ceil(log2 count) bits, bit 0 the most significant.
inline std::uint32_t location_bits(std::uint32_t count) {
    std::uint32_t bits = 0;
    while ((std::uint64_t{1} << bits) < count) ++bits;
    return bits;
}

/// The locations whose code has bit `bit` set.
inline std::vector<std::uint32_t> locations_with_bit(std::uint32_t count, std::uint32_t bit) {
    std::vector<std::uint32_t> out;
    const std::uint32_t bits = location_bits(count);
    for (std::uint32_t k = 0; k < count; ++k)
        if ((k >> (bits - 1 - bit)) & 1U) out.push_back(k);
    return out;
}

}  // namespace gr1x::detail
