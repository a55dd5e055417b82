#pragma once
/// \file
/// Scalable benchmark families: specifications whose game grows with a few integer
/// parameters, each with a realizable variant and an unrealizable one (the switch
/// `unrealizable`). Every family is written as structuredslugs text; the robot families are
/// also written directly as an LTLMoP `.spec` in structured English with its `.regions` map.
///
///     gr1x::generated_spec g = gr1x::generate("arbiter", {{"clients", 4}});
///     auto parsed = gr1x::parse_string(g.structuredslugs, gr1x::input_format::structuredslugs, "arbiter4");

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gr1x {

struct family_parameter {
    std::string name;
    std::int64_t default_value = 0;
    std::int64_t min = 0;
    std::int64_t max = 0;
    std::string help;
    bool flag = false;  ///< a yes/no switch: 0 or 1
};

struct family_info {
    std::string name;
    std::string help;
    std::vector<family_parameter> parameters;
    bool robot = false;  ///< also written as an LTLMoP .spec and .regions
};

/// The families, in a fixed order.
const std::vector<family_info>& families();

struct generated_spec {
    std::string structuredslugs;
    std::optional<std::string> ltlmop_spec;     ///< robot families only
    std::optional<std::string> ltlmop_regions;  ///< the map the .spec names in RegionFile
    bool realizable = true;                     ///< what the family is designed to be
};

/// The member of `family` with the given parameters (missing ones take their defaults).
/// `region_file` is the name the .spec's RegionFile line gives the map, relative to the .spec's
/// folder. Throws usage_error for an unknown family, an unknown parameter, or a value out of
/// its range or inconsistent with the others.
generated_spec generate(std::string_view family, const std::map<std::string, std::int64_t>& parameters,
                        const std::string& region_file = "map.regions");

}  // namespace gr1x
