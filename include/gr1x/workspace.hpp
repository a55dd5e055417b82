#pragma once
/// \file
/// Region maps of robot specifications (LTLMoP's .regions files): the regions a person drew,
/// and the robot locations they decompose into. Locations are the pieces of the overlay of
/// all regions inside the boundary (overlaps and the free space no region covers included,
/// obstacles removed); two locations are adjacent when they share a boundary segment of
/// positive length. The polygons are kept so that a map can be drawn.

#include <gr1x/diagnostic.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gr1x {

struct map_point {
    double x = 0;
    double y = 0;  ///< grows downwards, as in the file
};

/// A simple polygon with holes, absolute coordinates; the outer ring is closed implicitly
/// (the last point is not repeated).
struct map_polygon {
    std::vector<map_point> outer;
    std::vector<std::vector<map_point>> holes;
};

/// A region as drawn (or derived from a locative phrase, see derived_region).
struct map_region {
    std::string name;
    std::vector<map_polygon> shape;  ///< one polygon for a drawn region
    bool obstacle = false;
    bool boundary = false;
    bool derived = false;            ///< made for a `near`/`within`/`between` phrase
    std::uint32_t color = 0x808080;  ///< 0xRRGGBB, for drawing
    source_location where;           ///< its entry in the .regions file
};

/// A robot location: one piece of the decomposition.
struct map_location {
    /// "p1", "p2", ... numbered as LTLMoP numbers them before convexification (§a.4), so the
    /// numbers of removed obstacle pieces are missing. LTLMoP then splits each concave piece
    /// into convex ones with new numbers; gr1x does not, so only its convex pieces share names.
    std::string name;
    map_polygon shape;
    std::vector<std::uint32_t> regions;  ///< indices into workspace::regions covering it; empty = free space
};

/// A region that a sentence defines by geometry (reference/ltlmop.md §a.4): `near R` (an
/// outward offset of R by `distance`, 50 when not given), `within D of R` (the same with D),
/// `between A and B` (the convex hull of A and B minus A and B).
struct derived_region {
    enum class kind : std::uint8_t { near, between } type = kind::near;
    std::string first;   ///< R, or A
    std::string second;  ///< B for `between`
    double distance = 50;

    /// LTLMoP's name for it: `near$R$50`, `between$A$and$B$`.
    std::string name() const;
    friend bool operator==(const derived_region&, const derived_region&) = default;
};

struct workspace {
    std::vector<map_region> regions;  ///< file order, boundary and obstacles included; derived ones last
    std::vector<map_location> locations;
    /// Unordered adjacent pairs (i < j) of location indices, sorted; every location is also
    /// implicitly adjacent to itself (the robot may stay). Edges count as shared when they lie
    /// within LTLMoP's tolerance of 1 unit of each other along more than 1 unit (the tolerance
    /// shrinks to 1/1000 of the boundary's size for maps drawn in small units).
    std::vector<std::pair<std::uint32_t, std::uint32_t>> adjacent;

    /// The region named `name` (case-sensitive, as the sentence parser matches names).
    std::optional<std::uint32_t> find_region(std::string_view name) const;
    /// The locations that make up region `r` (in location order).
    std::vector<std::uint32_t> locations_of(std::uint32_t r) const;
    /// How a person reads location `k`: "porch (p3)", "free space (p9)", "kitchen+dining (p5)".
    std::string location_label(std::uint32_t k) const;
};

struct workspace_result {
    std::optional<gr1x::workspace> workspace;  ///< present exactly when `errors` is empty
    std::vector<diagnostic> errors;
    /// Things worth saying that do not stop the analysis: a `Transitions` entry that the
    /// geometry does not confirm (or the reverse), a region that touches nothing.
    std::vector<diagnostic> warnings;
};

/// Reads a .regions file (JSON or legacy tab-separated regions) and decomposes it, adding the
/// `derived` regions before the overlay as LTLMoP does.
workspace_result read_workspace(std::string_view text, const std::string& file, const std::vector<derived_region>& derived = {});
workspace_result read_workspace_file(const std::string& path, const std::vector<derived_region>& derived = {});

}  // namespace gr1x
