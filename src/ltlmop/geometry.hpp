#pragma once
// Plane geometry for region maps (reference/ltlmop.md §a.4): cleaning drawn polygons, the
// overlay that cuts a map into pieces, offsets and convex hulls for derived regions, and the
// adjacency of pieces. Boost.Geometry does the polygon clipping and Eigen the segment
// arithmetic; both stay inside geometry.cpp, so this header speaks only in map_polygon.

#include <gr1x/workspace.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gr1x::detail {

/// A shape made of disjoint polygons (a drawn region has one).
using map_shape = std::vector<map_polygon>;

/// The drawn polygon `p` made valid for clipping: repeated points and spikes (an edge that
/// doubles back on itself) are removed and the rings oriented. The error says why it cannot
/// be used: no area (fewer than 3 distinct points, or all on a line) or rings that cross.
struct clean_result {
    map_shape shape;
    std::optional<std::string> error;
};
clean_result clean_polygon(const map_polygon& p);

double area(const map_polygon& p);
double area(const map_shape& s);

/// The points within `distance` of `s` (round corners, so it is exactly that set up to the
/// arcs' chords).
map_shape offset(const map_shape& s, double distance);
/// conv(a ∪ b) − a − b.
map_shape between(const map_shape& a, const map_shape& b);

struct overlay_piece {
    map_polygon shape;
    std::vector<std::uint32_t> members;  ///< indices into overlay()'s `regions`, increasing
};

/// Cuts `boundary` by every region in turn. The pieces come in LTLMoP's order: by membership
/// vector over `regions` read as a binary number whose first digit is regions[0] (so all-zeros,
/// the free space, first), and within one vector in the order of its polygons. Pieces with less
/// than 1e-7 times the largest piece's area are dropped.
std::vector<overlay_piece> overlay(const map_shape& boundary, const std::vector<map_shape>& regions);

/// The pairs (i < j) of polygons whose boundaries (outer rings and holes) share a stretch longer
/// than `tolerance` of edges that lie within `tolerance` of each other.
std::vector<std::pair<std::uint32_t, std::uint32_t>> touching_pairs(const std::vector<map_polygon>& pieces,
                                                                     double tolerance);

/// The larger side of the bounding box of `s`.
double extent(const map_shape& s);

}  // namespace gr1x::detail
