// SPDX-License-Identifier: MIT
// inbetween/shape_rings.hpp: key shapes made of several rings (an SVG path of many subpaths,
// a glyph with holes, an icon with strokes), interpolated ring by ring.
//
// A key is a list of rings (KeyShape: closed rings and open polylines may be mixed). Every
// ring gets a role:
// - Open: an open polyline;
// - Hole: a closed ring whose inside is not filled while just outside it is. Under the
//   NonZero rule: w != 0 and w + s == 0, where s = +-1 is the ring's own winding (the sign of
//   its signed area) and w the winding number of the other rings at it (the sum of the signs
//   of the closed rings holding it); under EvenOdd: inside an odd number of other rings.
//   Its parent is the smallest closed ring holding it;
// - Outer: every other closed ring.
// ("Inside" is tested on the ring's first vertex, by the even-odd rule against the other
// ring alone.) Rings are paired only with rings of the same role, so holes stay holes.
//
// Pairing (tracks). A track is one ring moving through every key. Per role, the number of
// tracks is the largest count of rings of that role in any key; the first key with that count
// gives each track its first ring. The other keys are matched outward from there, each to its
// neighbour (already placed on the tracks): the rings of key k and the tracks are paired by
// the Hungarian assignment of least total cost, the cost of a ring a against a track entry b
//     cost(a, b) = |c_a - c_b|^2 + (r_a - r_b)^2
// where c is the centroid of the ring's outline (by arc length, open or closed) and r its
// RMS radius about c (a degenerate entry: its point, r = 0). So rings pair by position and
// by size.
//
// Different counts: the rule is grow / shrink, not split. A track that has no ring of its
// own in key k is a point there (every vertex at one point p): the ring grows from p or
// shrinks to it, scaled about p, its winding kept (a scaling by a positive factor). p lies in
// the ring's partner in key k:
// - for a hole, the partner is the entry of its parent's track in key k (the outer ring that
//   held it where it was first placed): the hole opens inside the filled ring around it;
// - otherwise the partner is key k's ring of the same role of least cost (any role when key
//   k has none);
// p is the track's centroid in the neighbour key when that lies inside the (closed) partner,
// else the partner's boundary point nearest to it. Splitting (cutting a ring into k pieces of
// equal area, as flubber's separate / combine do) is not done: it changes a key's outline
// into pieces whose cut lines move, where growth keeps every key's rings whole.
//
// Within a track the rings are associated by shapes.hpp's associateShapes (any vertex counts,
// arc length or index, closed rings rotated to their best start) with one change: a closed
// ring is never reversed, so each key comes out with its own winding. A track's points at a
// key time are that key's ring (original vertices bit for bit, inserted ones on its edges),
// or the point p. Over time every vertex follows the same spline weights as
// ShapeInterpolator (linear, Catmull-Rom or natural through the key times), except on a
// track that is a point at some key: with a spline other than linear such a track moves by
// Catmull-Rom with a zero tangent at those keys, so it reaches the point at rest and comes
// out of it the same way round (a non-zero velocity there would carry the ring through the
// point and turn it inside out, a hole into an outline).
//
// The fill rule is the caller's and is kept: the in-between is drawn with the same rule.
// Limits: at most kMaxRingsPerKey rings per key and kMaxShapeRingPoints points over all rings
// of all keys; coordinates within +-kMaxCoordinate. Every function validates its input and
// throws InvalidArgument naming the function and argument.
#pragma once

#include <glm/vec2.hpp>

#include <cstddef>
#include <vector>

#include "inbetween/errors.hpp"
#include "inbetween/shapes.hpp"

namespace inbetween {

inline constexpr std::size_t kMaxRingsPerKey = 256;           // Hungarian assignment: O(n^3)
inline constexpr std::size_t kMaxShapeRingPoints = 1u << 22;  // points over all keys

enum class FillRule { NonZero, EvenOdd };
enum class RingRole { Outer, Hole, Open };

// One key: its rings (>= 1; closed: >= 3 points, open: >= 2, each of non-zero length).
using MultiKeyShape = std::vector<KeyShape>;

struct MultiShapeOptions {
    std::vector<double> times;  // one per key, strictly increasing; empty = k / (K - 1)
    ShapeSpline spline = ShapeSpline::CatmullRom;
    FillRule fillRule = FillRule::NonZero;
    AssociationOptions association;  // within each track (closed rings: reverse ignored)
};

// The role of each ring of one key shape under the fill rule (see above).
std::vector<RingRole> ringRoles(const MultiKeyShape& shape, FillRule fillRule);

struct RingTrack {
    RingRole role = RingRole::Outer;
    bool closed = true;
    std::vector<int> ring;           // per key: its ring index on this track, or -1 (a point)
    std::vector<glm::dvec2> point;   // per key: where the track is a point (unused when ring >= 0)
    ShapeAssociation association;    // keys[k]: key k on the track's common vertices
    int parent = -1;                 // holes: the track of the outer ring around it
};

class MultiShapeInterpolator {
public:
    explicit MultiShapeInterpolator(const std::vector<MultiKeyShape>& keys, const MultiShapeOptions& options = {});

    std::size_t keyCount() const { return times_.size(); }
    std::size_t trackCount() const { return tracks_.size(); }
    // Points over all tracks (the sum of each track's common vertex count).
    std::size_t vertexCount() const { return offsets_.back(); }
    // Track j's points are at [offsets()[j], offsets()[j + 1]) of at(t).
    const std::vector<std::size_t>& offsets() const { return offsets_; }
    const std::vector<RingTrack>& tracks() const { return tracks_; }
    const std::vector<double>& times() const { return times_; }
    ShapeSpline spline() const { return spline_; }
    FillRule fillRule() const { return fillRule_; }

    // The in-between at t (within [times.front(), times.back()], 1e-12 of the span outside
    // clamped): every track's points, one after another. The out form writes vertexCount().
    std::vector<glm::dvec2> at(double t) const;
    void at(double t, glm::dvec2* out) const;

private:
    std::vector<RingTrack> tracks_;
    std::vector<std::size_t> offsets_;
    std::vector<double> times_;
    ShapeSpline spline_;
    FillRule fillRule_;
    std::vector<double> natural_;
    std::vector<std::vector<char>> held_;  // per track, per key: a point there
};

// The least-cost assignment of n rows to distinct columns of an n x m cost matrix (n <= m,
// row-major, finite): column of each row. Hungarian method with potentials, O(n^2 m).
std::vector<int> assignRows(const std::vector<double>& cost, std::size_t n, std::size_t m);

}  // namespace inbetween
