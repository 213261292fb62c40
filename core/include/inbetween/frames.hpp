// SPDX-License-Identifier: MIT
// inbetween/frames.hpp: coordinate frames carried along a path (a camera or any object).
//
// Every frame is right-handed and orthonormal: binormal = tangent x normal.
// - Frenet (EQ 56, Figs. 58-59): tangent = P'/|P'|, binormal = P' x P'' / |.|, normal =
//   binormal x tangent (towards the centre of curvature). In EQ 56's names w = tangent,
//   u = binormal and v = w x u = -normal. Where P' x P'' vanishes (straight runs,
//   inflection points: Figs. 60-61) the frame is undefined: it is filled by rotating the
//   neighbouring defined frames about the tangent, interpolating the angle between them
//   (Fig. 60), and the filled u spans are reported. Precisely: undefined where
//   |P' x P''| <= 1e-9 |P'| |P''| or the curvature is below 1e-9 / sizeScale; the last
//   defined frame before a run is transported through it without twist (double reflection)
//   and the angle from that to the next defined normal about the tangent is spread
//   linearly in cumulative chord length; runs at an end transport their one neighbour; with
//   no defined frame (a straight line) the normal starts as the coordinate axis least
//   aligned with the tangent (Gram-Schmidt). Sign (Fig. 61): each defined frame takes the
//   sign of (normal, binormal) nearest to the frame carried from its predecessor, so the
//   frame never flips 180 degrees at an inflection; after an odd number of inflections the
//   normal points away from the centre of curvature. Where P' = 0 (a cusp) the tangent is
//   the first non-zero higher derivative's direction; samples where every derivative
//   vanishes borrow a neighbour's tangent; a curve with no tangent at any u throws.
// - Center of interest (EQ 57-58): tangent = the view direction from the position to the
//   centre (a fixed point, or a COI path at the same parameter), binormal = tangent x up
//   (the right vector), normal = binormal x tangent (the camera's up). `up` is a fixed
//   vector or an up path U(s) giving up = U(s) - P(s) (EQ 58). The centre at the position
//   throws; where up is parallel to the view the previous frame's binormal is kept (made
//   perpendicular to the tangent; leading such frames take the first good one's, and with
//   none at all the axis least aligned with the tangent is used).
// - Rotation-minimizing (Wang, Juettler, Zheng, Liu 2008, double reflection): no rotation
//   about the tangent between samples; for a closed curve sampled over its whole domain the
//   leftover twist can be spread linearly (in cumulative chord length) so the frame closes;
//   optional banking rotates the normal about the tangent by bank * (signed curvature in the
//   osculating plane), as roads and coasters lean into turns: the signed curvature is
//   kappa_vec . binormal (kappa_vec the curvature vector), so a positive bank tilts the
//   normal towards the centre of a turn (+-curvature for a planar path with the normal out
//   of its plane, 0 over a hill).
#pragma once

#include <glm/vec3.hpp>

#include <optional>
#include <utility>
#include <vector>

#include "inbetween/curves.hpp"

namespace inbetween {

struct Frame {
    glm::dvec3 position;
    glm::dvec3 tangent;
    glm::dvec3 normal;
    glm::dvec3 binormal;
};

enum class FrameMethod { Frenet, RotationMinimizing, CenterOfInterest };

struct FrameOptions {
    FrameMethod method = FrameMethod::Frenet;
    // CenterOfInterest: a fixed centre, or a COI curve evaluated at the same u (its domain
    // must contain every u).
    glm::dvec3 center{0.0, 0.0, 0.0};
    const Curve* centerPath = nullptr;
    // CenterOfInterest: the up vector (default +y), or an up path (EQ 58).
    glm::dvec3 up{0.0, 1.0, 0.0};
    const Curve* upPath = nullptr;
    // RotationMinimizing: the first frame's normal (projected onto the plane normal to the
    // first tangent; before banking); default: the Frenet normal there, or the axis least
    // aligned with the tangent (Gram-Schmidt) if undefined.
    std::optional<glm::dvec3> initialNormal;
    bool closeTwist = false;  // closed curves (closed() or ends meeting) sampled from exactly
                              // uMin to uMax: spread the twist; otherwise throws
    double bank = 0.0;        // banking factor (radians per unit curvature), 0 = none
};

struct FramesResult {
    std::vector<Frame> frames;                      // one per u, in order
    std::vector<std::pair<double, double>> filled;  // Frenet: u spans that were undefined
    double closingTwist = 0.0;                      // RMF: angle spread when closeTwist
};

// The curve must be 3D or 2D (2D curves are treated as lying in z = 0). `us` non-empty,
// finite, in the domain, and non-decreasing for RotationMinimizing (frames are transported
// in order). Degenerate inputs (a zero tangent everywhere, centre at the position, up
// parallel to the view) throw or fall back as documented in the implementation, never NaN.
FramesResult frames(const Curve& curve, const std::vector<double>& us, const FrameOptions& options = {});

}  // namespace inbetween
