#include "ltlmop/geometry.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
// Boost 1.74's Geometry includes a header of Boost.Math that it has itself deprecated; the
// note about it would appear in every build.
#define BOOST_ALLOW_DEPRECATED_HEADERS
// Boost 1.74's round joins trip GCC 12's -Wmaybe-uninitialized inside the headers.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#pragma GCC diagnostic pop

#include <algorithm>
#include <cmath>

namespace gr1x::detail {
namespace {

namespace bg = boost::geometry;
using point = bg::model::d2::point_xy<double>;
// Clockwise and closed: Boost's defaults, which every algorithm (buffer included) supports.
// bg::correct() orients rings whichever way y grows, so file coordinates can go in as they are.
using polygon = bg::model::polygon<point, /*clockwise*/ true, /*closed*/ true>;
using multi_polygon = bg::model::multi_polygon<polygon>;

template <typename Ring>
void append_ring(Ring& ring, const std::vector<map_point>& points) {
    for (const map_point& p : points) bg::append(ring, point(p.x, p.y));
}

template <typename Ring>
std::vector<map_point> ring_points(const Ring& ring) {
    std::vector<map_point> out;
    // The ring is closed: its last point repeats the first, which map_polygon leaves implicit.
    for (std::size_t i = 0; i + 1 < ring.size(); ++i) out.push_back({ring[i].x(), ring[i].y()});
    return out;
}

polygon to_boost(const map_polygon& p) {
    polygon out;
    append_ring(out.outer(), p.outer);
    for (const std::vector<map_point>& hole : p.holes) {
        out.inners().emplace_back();
        append_ring(out.inners().back(), hole);
    }
    bg::correct(out);
    return out;
}

multi_polygon to_boost(const map_shape& s) {
    multi_polygon out;
    for (const map_polygon& p : s) out.push_back(to_boost(p));
    return out;
}

map_polygon from_boost(const polygon& p) {
    map_polygon out;
    out.outer = ring_points(p.outer());
    for (const auto& hole : p.inners()) out.holes.push_back(ring_points(hole));
    return out;
}

map_shape from_boost(const multi_polygon& s) {
    map_shape out;
    for (const polygon& p : s) out.push_back(from_boost(p));
    return out;
}

// Clipping leaves slivers of rounding-error size; they are not places.
void drop_slivers(multi_polygon& s, double min_area) {
    std::erase_if(s, [&](const polygon& p) { return bg::area(p) <= min_area; });
}

using vec = Eigen::Vector2d;
struct segment {
    vec a, b;
};

// Whether the two edges lie along one line (within `tolerance`) and overlap by more than
// `tolerance`. Measuring against the longer edge's line keeps the test symmetric and lets
// a short edge that sits on a long one count, as LTLMoP's splitting of collinear edges does.
bool share_stretch(const segment& e, const segment& f, double tolerance) {
    const bool e_longer = (e.b - e.a).squaredNorm() >= (f.b - f.a).squaredNorm();
    const segment& l = e_longer ? e : f;
    const segment& s = e_longer ? f : e;
    const vec d = l.b - l.a;
    const double length = d.norm();
    if (length <= tolerance) return false;
    const vec u = d / length;
    const vec n(-u.y(), u.x());
    if (std::abs(n.dot(s.a - l.a)) > tolerance || std::abs(n.dot(s.b - l.a)) > tolerance) return false;
    const double t0 = u.dot(s.a - l.a), t1 = u.dot(s.b - l.a);
    const double overlap = std::min(length, std::max(t0, t1)) - std::max(0.0, std::min(t0, t1));
    return overlap > tolerance;
}

void add_edges(std::vector<segment>& out, const std::vector<map_point>& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const map_point& p = ring[i];
        const map_point& q = ring[(i + 1) % ring.size()];
        out.push_back({vec(p.x, p.y), vec(q.x, q.y)});
    }
}

}  // namespace

clean_result clean_polygon(const map_polygon& p) {
    polygon b = to_boost(p);
    // A hand-drawn outline often repeats a point or doubles back (LTLMoP's floorplan wall2 has
    // ... (1,242) (1,241) (1,242) ...); both are harmless to the drawing but invalid for clipping.
    bg::unique(b);
    bg::remove_spikes(b);
    std::erase_if(b.inners(), [](const auto& hole) { return hole.size() < 4 || bg::area(hole) == 0; });
    if (b.outer().size() < 4 || bg::area(b) <= 0) return {{}, "the polygon has no area"};
    std::string why;
    // Boost's first sentence says what is wrong; the rest is segment ids.
    if (!bg::is_valid(b, why)) return {{}, "the polygon is not simple: " + why.substr(0, why.find('.'))};
    return {{from_boost(b)}, std::nullopt};
}

double area(const map_polygon& p) { return bg::area(to_boost(p)); }

double area(const map_shape& s) {
    double total = 0;
    for (const map_polygon& p : s) total += area(p);
    return total;
}

double extent(const map_shape& s) {
    const bg::model::box<point> box = bg::return_envelope<bg::model::box<point>>(to_boost(s));
    return std::max(box.max_corner().x() - box.min_corner().x(), box.max_corner().y() - box.min_corner().y());
}

map_shape offset(const map_shape& s, double distance) {
    // 72 points per circle: at distance 50 a chord strays less than 0.05 from the arc.
    constexpr int points_per_circle = 72;
    const bg::strategy::buffer::distance_symmetric<double> by(distance);
    const bg::strategy::buffer::join_round join(points_per_circle);
    const bg::strategy::buffer::end_round end(points_per_circle);
    const bg::strategy::buffer::point_circle circle(points_per_circle);
    const bg::strategy::buffer::side_straight side;
    multi_polygon out;
    bg::buffer(to_boost(s), out, by, side, join, end, circle);
    return from_boost(out);
}

map_shape between(const map_shape& a, const map_shape& b) {
    const multi_polygon ba = to_boost(a), bb = to_boost(b);
    multi_polygon both = ba;  // the hull needs only the points, so the two may overlap here
    both.insert(both.end(), bb.begin(), bb.end());
    polygon hull;
    bg::convex_hull(both, hull);
    multi_polygon without_a, out;
    bg::difference(hull, ba, without_a);
    bg::difference(without_a, bb, out);
    drop_slivers(out, 1e-12 * bg::area(hull));
    return from_boost(out);
}

std::vector<overlay_piece> overlay(const map_shape& boundary, const std::vector<map_shape>& regions) {
    struct part {
        multi_polygon shape;
        std::vector<std::uint32_t> members;
    };
    const multi_polygon outline = to_boost(boundary);
    const double sliver = 1e-12 * bg::area(outline);
    // Splitting every part by each region in turn, the part outside it before the part inside,
    // keeps the parts sorted by membership vector, with regions[0] the most significant digit,
    // while computing only the vectors that are not empty (never all 2^n of them).
    std::vector<part> parts{{outline, {}}};
    for (std::uint32_t k = 0; k < regions.size(); ++k) {
        const multi_polygon region = to_boost(regions[k]);
        std::vector<part> next;
        for (part& p : parts) {
            multi_polygon outside, inside;
            bg::difference(p.shape, region, outside);
            bg::intersection(p.shape, region, inside);
            drop_slivers(outside, sliver);
            drop_slivers(inside, sliver);
            if (!outside.empty()) next.push_back({std::move(outside), p.members});
            if (!inside.empty()) {
                next.push_back({std::move(inside), std::move(p.members)});
                next.back().members.push_back(k);
            }
        }
        parts = std::move(next);
    }
    double largest = 0;
    for (const part& p : parts)
        for (const polygon& q : p.shape) largest = std::max(largest, bg::area(q));
    std::vector<overlay_piece> out;
    for (const part& p : parts)
        for (const polygon& q : p.shape)
            if (bg::area(q) >= 1e-7 * largest) out.push_back({from_boost(q), p.members});
    return out;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> touching_pairs(const std::vector<map_polygon>& pieces,
                                                                     double tolerance) {
    std::vector<std::vector<segment>> edges(pieces.size());
    std::vector<Eigen::AlignedBox2d> boxes(pieces.size());
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        add_edges(edges[i], pieces[i].outer);
        for (const std::vector<map_point>& hole : pieces[i].holes) add_edges(edges[i], hole);
        for (const segment& s : edges[i]) boxes[i].extend(s.a);
        boxes[i] = Eigen::AlignedBox2d(boxes[i].min() - vec(tolerance, tolerance), boxes[i].max() + vec(tolerance, tolerance));
    }
    std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
    for (std::uint32_t i = 0; i < pieces.size(); ++i)
        for (std::uint32_t j = i + 1; j < pieces.size(); ++j) {
            if (!boxes[i].intersects(boxes[j])) continue;
            const auto shared = [&] {
                for (const segment& e : edges[i])
                    for (const segment& f : edges[j])
                        if (share_stretch(e, f, tolerance)) return true;
                return false;
            };
            if (shared()) out.emplace_back(i, j);
        }
    return out;
}

}  // namespace gr1x::detail
