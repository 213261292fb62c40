// inbetween/frames.hpp: coordinate frames carried along a path (a camera or any object).
//
// Every frame is right-handed and orthonormal: binormal = tangent x normal.
// - Frenet (EQ 56, Figs. 58-59): tangent = P'/|P'|, binormal = P' x P'' / |.|, normal =
//   binormal x tangent (towards the centre of curvature). In EQ 56's names w = tangent,
//   u = binormal and v = w x u = -normal. Where P' x P'' vanishes (straight runs,
//   inflection points: Figs. 60-61) the frame is undefined: it is filled by rotating the
//   neighbouring defined frames about the tangent, interpolating the angle between them
//   (Fig. 60), and the filled u spans are reported.
// - Center of interest (EQ 57-58): tangent = the view direction from the position to the
//   centre (a fixed point, or a COI path at the same parameter), binormal = tangent x up
//   (the right vector), normal = binormal x tangent (the camera's up). `up` is a fixed
//   vector or an up path U(s) giving up = U(s) - P(s) (EQ 58).
// - Rotation-minimizing (Wang, Juettler, Zheng, Liu 2008, double reflection): no rotation
//   about the tangent between samples; for a closed curve sampled over its whole domain the
//   leftover twist can be spread linearly so the frame closes; optional banking rotates the
//   normal about the tangent by bank * (signed curvature in the osculating plane), as roads
//   and coasters lean into turns.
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
    // first tangent); default: the Frenet normal there, or any perpendicular if undefined.
    std::optional<glm::dvec3> initialNormal;
    bool closeTwist = false;  // closed curves sampled from uMin to uMax: spread the twist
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
