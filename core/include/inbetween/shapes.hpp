// SPDX-License-Identifier: MIT
// inbetween/shapes.hpp: key-frame shape interpolation (Figs. 76-80, Fig. 124).
//
// Key shapes are 2D polylines (open curves) or polygons (closed rings), all open or all
// closed, with any vertex counts. Interpolating them takes two steps:
// 1. Association (Fig. 124): every key is given the same number of vertices, in
//    correspondence. With equal counts (Fig. 77) vertex i of one key goes with vertex
//    sigma(i) of the next (`ShapeAssociationMode::Index`); otherwise (`ArcLength`) each key is
//    parameterized by normalized arc length s in [0, 1] and the union of all keys'
//    breakpoints becomes the common vertex set: a key that has no vertex at a breakpoint gets
//    one inserted on its edge there. Every original vertex of every key is kept, unmoved.
//    For closed rings the start vertex and the direction are chosen to minimize the distance
//    moved: the cost of starting ring B at arc-length offset k/M (both rings resampled at M
//    uniform arc-length positions, centroids removed) is sum_i |A_i - B_{i+k}|^2 =
//    const - 2 sum_i A_i . B_{i+k}, a cyclic cross-correlation computed for every k at once
//    with an FFT (O(M log M); the reversed direction is a cyclic convolution, from the same
//    transforms), then refined between samples by a parabola through the three costs around
//    the minimum. Open curves try both directions (start to start, or start to end).
//    Removing the centroids does not change which alignment wins (the sampled centroid of a
//    cyclic shift is the same for every k), it only keeps the FFT's round-off small.
//    More than two keys: each key is aligned to the previous one and the maps are chained,
//    so all keys share one parameterization (shape 0's normalized arc length).
//    The pair search always runs on the two shapes in a canonical order (by vertex count,
//    then coordinates), so swapping two inputs gives the same pairs, swapped, with ties
//    broken the same way.
// 2. Interpolation over time (Figs. 76-77): key k sits at time times[k]; each common vertex
//    moves along a spline through its key positions: linear, Catmull-Rom (cubic Hermite with
//    tangents (P_{k+1} - P_{k-1}) / (t_{k+1} - t_{k-1}), one-sided at the ends: works for
//    uneven times) or a natural cubic spline in t (C2, zero second derivative at the ends).
//    All three are linear in the key positions, so at(t) is sum_k w_k(t) key_k: the weights
//    are computed once per call, and two keys give linear interpolation in every mode.
// 3. Moving point constraints (Fig. 80): a pin makes one common vertex follow a path (keys
//    (t, x, y), interpolated with the same spline mode, held before the first and after the
//    last key). The difference between the path and the unpinned in-between at the pinned
//    vertices is spread to their neighbours with Wendland's C2 kernel
//    phi(r) = (1 - r)^4 (4 r + 1) (r = distance / pinRadius, 0 beyond), the distance measured
//    along the shape in the mean normalized arc length of the keys (closed rings: chord
//    distance on a circle of circumference 1). The kernel weights of the pins are solved for
//    (a small symmetric positive definite system, Cholesky) so every pin is met exactly and
//    the displacement fades smoothly to zero at pinRadius from the pins.
// Conventions: points are glm::dvec2; a closed ring does not repeat its first vertex (a
// repeated one is kept as a zero-length edge); consecutive duplicate points are allowed, a
// shape of zero length is not. Every function validates its input and throws
// InvalidArgument naming the function, the argument and the rule; inputs are not modified.
#pragma once

#include <glm/vec2.hpp>

#include <cstddef>
#include <utility>
#include <vector>

#include "inbetween/errors.hpp"

namespace inbetween {

struct KeyShape {
    std::vector<glm::dvec2> points;  // >= 2 points open, >= 3 closed
    bool closed = false;
};

enum class ShapeAssociationMode {
    Auto,       // Index when every key has the same vertex count, else ArcLength
    ArcLength,  // union of normalized arc-length breakpoints (Fig. 124)
    Index       // one to one (Fig. 77): needs equal vertex counts
};

enum class ShapeSpline { Linear, CatmullRom, Natural };

struct AssociationOptions {
    ShapeAssociationMode mode = ShapeAssociationMode::Auto;
    bool rotate = true;   // closed rings: search the start (else vertex 0 goes with vertex 0)
    bool reverse = true;  // also try the reversed direction (open and closed)
    int samples = 0;      // ArcLength search resolution M: a power of two >= 8; 0 = automatic
                          // (the next power of two >= max(64, largest vertex count))
};

// How key k sits on the common parameterization.
struct ShapeAlignment {
    double offset = 0.0;    // key k's normalized arc length at common vertex 0
    int shift = 0;          // key k's original vertex at common vertex 0 (-1: none there)
    bool reversed = false;  // key k runs against shape 0's direction
};

struct ShapeAssociation {
    bool closed = false;
    bool byIndex = false;                       // the mode actually used
    std::vector<double> parameter;              // per common vertex: shape 0's normalized arc
                                                // length, increasing in [0, 1) ([0, 1] open)
    std::vector<std::vector<glm::dvec2>> keys;  // keys[k][i]: key k at common vertex i
    std::vector<std::vector<int>> original;     // original vertex of key k at common vertex i,
                                                // or -1 where one was inserted
    std::vector<ShapeAlignment> alignment;      // per key (key 0: offset 0, not reversed)
    std::vector<double> cost;  // per consecutive pair: mean squared distance at the chosen
                               // alignment (on the search's samples, centroids removed)
    std::size_t size() const { return parameter.size(); }
};

// Associates every key with a common vertex set (step 1 above). shapes: >= 2 keys, all open
// or all closed, finite points, non-zero length.
ShapeAssociation associateShapes(const std::vector<KeyShape>& shapes, const AssociationOptions& options = {});

struct ShapeInterpolatorOptions {
    std::vector<double> times;  // one per key, strictly increasing; empty = k / (K - 1)
    ShapeSpline spline = ShapeSpline::CatmullRom;
    AssociationOptions association;
    double pinRadius = 0.15;  // in normalized arc length, (0, 1]
};

// A moving point constraint (Fig. 80): common vertex `index` follows the path through
// (times[j], positions[j]) (>= 1 key, times finite and strictly increasing).
struct MovingPoint {
    std::size_t index = 0;
    std::vector<double> times;
    std::vector<glm::dvec2> positions;
};

class ShapeInterpolator {
public:
    explicit ShapeInterpolator(const std::vector<KeyShape>& shapes, const ShapeInterpolatorOptions& options = {});

    std::size_t vertexCount() const { return assoc_.size(); }
    std::size_t keyCount() const { return assoc_.keys.size(); }
    bool closed() const { return assoc_.closed; }
    ShapeSpline spline() const { return spline_; }
    double pinRadius() const { return pinRadius_; }
    const std::vector<double>& times() const { return times_; }
    const ShapeAssociation& association() const { return assoc_; }
    const std::vector<MovingPoint>& pins() const { return pins_; }

    // Replaces the pins (an empty list removes them). Indices < vertexCount(), distinct.
    void setPins(const std::vector<MovingPoint>& pins);

    // The in-between at time t (within [times.front(), times.back()], 1e-12 of the span
    // allowed outside and clamped): vertexCount() points. The out form writes them to `out`.
    std::vector<glm::dvec2> at(double t) const;
    void at(double t, glm::dvec2* out) const;

    // The common vertex holding original vertex `vertex` of key `shape`.
    std::size_t commonIndex(std::size_t shape, std::size_t vertex) const;

private:
    struct PinState {
        std::vector<double> weights;  // spline weight matrix for the pin path (natural only)
        std::vector<std::pair<std::size_t, double>> support;  // (vertex, kernel value)
    };
    void weightsAt(double t, std::vector<double>& w) const;

    ShapeAssociation assoc_;
    std::vector<double> times_;
    ShapeSpline spline_;
    double pinRadius_;
    std::vector<double> natural_;  // K x K: second derivatives per unit key (natural spline)
    std::vector<double> sigma_;    // per common vertex: mean normalized arc length
    std::vector<MovingPoint> pins_;
    std::vector<PinState> pinState_;
    std::vector<double> cholesky_;  // m x m lower factor of the pins' kernel matrix
};

}  // namespace inbetween
