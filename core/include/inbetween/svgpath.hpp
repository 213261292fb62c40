// SPDX-License-Identifier: MIT
// inbetween/svgpath.hpp: SVG path data (the `d` attribute, CSS path()) in and out.
//
// parseSvgPath reads the full SVG 1.1 / SVG 2 path grammar: M L H V C S Q T A Z in absolute
// and relative form, implicit repeats (pairs after M / m are line-tos), numbers such as
// 1e-3, .5.5 and -.5-.5, arc flags written without separators ("a1 1 0 00.5.5"). The result
// is a list of subpaths of exact Bezier segments: lines, quadratics and cubics as written
// (S and T reflected, H and V as lines), arcs as cubics within a stated tolerance. Bad data
// throws InvalidArgument naming the character offset.
//
// fromSvgPath gives one subpath as a Curve (piecewise polynomial of degree <= 3, the
// segments' own degrees kept exactly: a line in a cubic curve is a cubic with zero top
// coefficients), so arcLength(), motion() and frames work on SVG paths. easeFromSvgPath reads
// a path whose x is time as an ease (GSAP CustomEase, linear() generators).
#pragma once

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "inbetween/curves.hpp"
#include "inbetween/easing.hpp"

namespace inbetween {

struct SvgSubpath {
    // points[0] is the start; segment i uses degrees[i] further points (its control points
    // and its end), so points.size() == 1 + sum(degrees).
    std::vector<glm::dvec2> points;
    std::vector<unsigned char> degrees;  // 1, 2 or 3 per segment
    bool closed = false;                 // ended by Z (the closing line is a segment when needed)

    std::size_t segmentCount() const { return degrees.size(); }
};

struct SvgPathOptions {
    // Arcs become cubics with a distance to the true arc of at most arcTolerance times the
    // path's size (the larger side of the bounding box of every point and control point of
    // the path, arcs' end points included). In [1e-15, 1].
    double arcTolerance = 1e-9;
};

// Limits: d.size() <= 2^28 characters (256 MB); an arc becomes at most 1024 cubics.
// An empty (or all-whitespace) d gives no subpaths; a moveto with nothing after it gives a
// subpath with no segments (kept: a marker could sit on it).
std::vector<SvgSubpath> parseSvgPath(const std::string& d, const SvgPathOptions& = {});

// The subpath `index` of d as a 2D Curve of degree max(degrees) (power basis, each segment
// exact), closed when the subpath is. index < 0 means "the only one": d must then hold
// exactly one subpath with segments.
Curve fromSvgPath(const std::string& d, int index = -1, const SvgPathOptions& = {});

// An ease whose graph is the path: x is time, y is distance, y up (ease space, as
// cubic-bezier()). One subpath; x must never decrease along it (vertical pieces are jumps);
// x is scaled from [x_start, x_end] to [0, 1] and y from [y_start, y_end] to [0, 1] (when
// y_end == y_start, y is only shifted to start at 0).
Ease easeFromSvgPath(const std::string& d, const SvgPathOptions& = {});

// A subpath as a polygon (the start point, then points along each segment ending on its end
// point): lines as they are, each curved segment cut into the fewest equal parameter steps
// whose chords stay within `tolerance` (absolute, > 0) of it (the bound |B''| / 8 per step
// squared, with |B''| bounded by the control polygon's second differences). A closed
// subpath's polygon does not repeat its start. At most 10^6 points per segment.
std::vector<glm::dvec2> flattenSvgSubpath(const SvgSubpath& subpath, double tolerance);

// d text for subpaths: "M x y L ... Q ... C ... Z", numbers with up to `digits` significant
// digits (1..17).
std::string svgPathData(const std::vector<SvgSubpath>& subpaths, int digits = 8);

}  // namespace inbetween
