// SPDX-License-Identifier: MIT
// inbetween/quaternion.hpp: orientations as unit quaternions (glm::dquat) and their
// interpolation: slerp (EQ 54), Bezier quaternion curves built as in Figs. 52-55 and evaluated
// by de Casteljau with slerps (Fig. 56), squad and a Catmull-Rom on quaternions.
//
// Conventions: glm::dquat(w, x, y, z) in C++; flat arrays (and JS) use [x, y, z, w], the
// three.js / gl-matrix order. Rotations act on column vectors (v' = q v q*), angles in
// radians. Functions taking orientations normalize nothing silently: a quaternion whose norm
// is not within 1e-6 of 1 throws, naming the argument (the JS layer does the same).
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <vector>

#include "inbetween/errors.hpp"

namespace inbetween {

using Quat = glm::dquat;

struct AxisAngle {
    glm::dvec3 axis;  // unit
    double angle;     // in [0, pi] for the quaternion with w >= 0; (1, 0, 0), 0 for identity
};

Quat fromAxisAngle(const glm::dvec3& axis, double angle);  // axis non-zero, any length
AxisAngle toAxisAngle(const Quat& q);

// Euler angles, three.js's convention: angles.x, .y, .z are the angles about X, Y and Z
// whatever the order (as THREE.Euler stores them); the order names the intrinsic sequence:
// XYZ means R = Rx(x) Ry(y) Rz(z), ZYX means R = Rz(z) Ry(y) Rx(x). toEuler returns the
// middle angle in [-pi/2, pi/2], the others in (-pi, pi]. Gimbal lock (middle angle within
// ~1e-10 of +-pi/2, where only the sum or difference of the outer two is defined): the angle
// about the order's last axis ("c") is set to 0 and the first takes the whole turn.
enum class EulerOrder { XYZ, XZY, YXZ, YZX, ZXY, ZYX };
Quat fromEuler(const glm::dvec3& angles, EulerOrder order = EulerOrder::XYZ);
glm::dvec3 toEuler(const Quat& q, EulerOrder order = EulerOrder::XYZ);  // gimbal lock: c = 0

Quat fromMatrix(const glm::dmat3& rotation);  // orthonormal, det +1 (within 1e-6)
glm::dmat3 toMatrix(const Quat& q);

// EQ 53: cos(theta) = q1 . q2 (4D dot product).
double dot(const Quat& a, const Quat& b);
// Fig. 51: q or -q, whichever is closer to `reference` (dot >= 0).
Quat closer(const Quat& reference, const Quat& q);

// EQ 54, along the shorter arc when `shortest` (q2 replaced by closer(q1, q2)). Unit length
// and NaN-free for equal, nearly equal, opposite (q2 = -q1) and antipodal-rotation inputs
// (for 180-degree-apart rotations any great arc is a valid answer; documented choice in
// the implementation). u in [0, 1] (extrapolation outside is allowed: any finite u).
// shortest = false with q2 within ~1e-9 of -q1 (the same rotation, "the long way round"):
// the path goes q1 -> q1 k (at u = 1/2) -> q2, one full turn about q1's own z axis.
Quat slerp(const Quat& q1, const Quat& q2, double u, bool shortest = true);
Quat nlerp(const Quat& q1, const Quat& q2, double u, bool shortest = true);
// Batch slerp (shortest arc): q1s, q2s hold n quadruples [x, y, z, w], us n values; out n
// quadruples. Agrees with slerp to ~1e-15; bad input throws after the loop, naming the first
// bad index (out may then be partly written).
void slerpBatch(const double* q1s, const double* q2s, const double* us, std::size_t n, double* out);

Quat exp(const Quat& pure);   // pure quaternion (w must be 0 within 1e-12) -> unit
Quat log(const Quat& unit);   // unit -> pure quaternion (w = 0), angle/2 * axis
Quat pow(const Quat& unit, double t);

// ---- Curves through key orientations ---------------------------------------------------

enum class QuaternionMethod {
    Bezier,      // Figs. 52-55: a_n = slerp(q_n, Bisect(Double(q_n-1, q_n), q_n+1), k),
                 // b_n = Double(a_n, q_n); cubic de Casteljau with slerps (Fig. 56)
    Squad,       // Shoemake's squad with the usual s_i = q_i exp(-(log(q_i^-1 q_i+1) +
                 // log(q_i^-1 q_i-1)) / 4)
    CatmullRom,  // Catmull-Rom on the sphere: the Barry-Goldman pyramid with slerps
};

struct QuaternionCurveOptions {
    QuaternionMethod method = QuaternionMethod::Bezier;
    double k = 1.0 / 3.0;  // EQ 55's factor for the Bezier control points: 1/3 matches the
                           // Catmull-Rom tangent of evenly spaced keys
    bool closed = false;
};

class QuaternionCurve {
public:
    // >= 2 unit keys (>= 3 closed). Consecutive keys are made the closer of q / -q (Fig.
    // 51) before construction; keys() returns them as used.
    QuaternionCurve(const std::vector<Quat>& keys, const QuaternionCurveOptions& options = {});

    int segments() const;
    const std::vector<Quat>& keys() const { return keys_; }
    QuaternionMethod method() const { return options_.method; }
    // The inner control quaternions of segment i (a_i, b_i+1 for Bezier; s_i, s_i+1 for
    // squad; the neighbour keys q_i-1, q_i+2 for CatmullRom). Open curves' end rule: a phantom
    // key beyond each end, the neighbour reflected through the end key (q_-1 = Double(q_1,
    // q_0)); so a_0 = slerp(q_0, q_1, k) and squad's s_0 = q_0. Closed curves wrap.
    std::vector<Quat> controlPoints(int segment) const;

    // u in [0, segments] (segment i on [i, i+1]); clamped within 1e-12, else throws.
    Quat at(double u) const;
    void sample(const double* us, std::size_t n, double* out) const;  // n quadruples
    // Angular velocity omega (world frame, radians per unit u): dq/du = omega q / 2. At a key
    // the segment on the right is used (the left one at u = segments); accuracy ~1e-12.
    glm::dvec3 angularVelocity(double u) const;

    // Constant angular speed: total turning angle and the u at a fraction of it.
    double totalAngle() const;
    double parameterAtFraction(double fraction) const;

private:
    std::vector<Quat> keys_;
    QuaternionCurveOptions options_;
    std::vector<Quat> controls_;   // 2 per segment
    std::vector<double> angleU_, angleS_;  // table for constant angular speed
};

}  // namespace inbetween
