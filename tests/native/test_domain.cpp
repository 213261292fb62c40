// SPDX-License-Identifier: MIT
// The parameter-domain rule every topic shares (core/src/check.hpp clampIntoDomain): a
// parameter outside its domain [lo, hi] by less than 1e-12 * (hi - lo) is round-off and is
// clamped, so it gives exactly the value at the end; 1e-11 * (hi - lo) outside, NaN and
// Infinity throw, naming the function, the argument and the domain. Checked on each kind of
// domain: a curve's [0, segments], a quaternion curve's, an ease's and a fraction's [0, 1].
#include "helpers.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "inbetween/easing.hpp"
#include "inbetween/frames.hpp"
#include "inbetween/mesh.hpp"
#include "inbetween/quaternion.hpp"
#include "inbetween/shape3d.hpp"

using namespace inbetween;
using th::dvec3;
using th::message;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

TEST_CASE("curve parameters: round-off past an end is clamped, more is refused", "[domain][errors]") {
    const Curve c = catmullRom(std::vector<dvec3>{{0, 0, 0}, {1, 2, 0}, {3, 1, 1}, {4, 4, 0}});  // u in [0, 3]
    const double in = 3.0 * 5e-13, out = 3.0 * 1e-11;  // inside / outside the 1e-12 * 3 slack
    CHECK(c.point(3.0 + in) == c.point(3.0));
    CHECK(c.point(-in) == c.point(0.0));
    CHECK(c.derivative(3.0 + in, 1) == c.derivative(3.0, 1));
    const std::vector<double> us{-in, 1.5, 3.0 + in};
    std::vector<double> pts(9);
    c.points(us.data(), us.size(), pts.data());
    CHECK(dvec3(pts[6], pts[7], pts[8]) == c.point(3.0));
    CHECK(dvec3(pts[0], pts[1], pts[2]) == c.point(0.0));
    CHECK(startsWith(message([&] { c.point(3.0 + out); }), "Curve: u must lie in [0, 3] (got 3.0000000000"));
    CHECK(startsWith(message([&] { c.point(-out); }), "Curve: u must lie in [0, 3] (got -3"));
    CHECK(message([&] { c.point(kNaN); }) == "Curve: u must be finite (got NaN)");
    CHECK(message([&] { c.point(kInf); }) == "Curve: u must be finite (got Infinity)");
    // Batches name the index.
    const std::vector<double> bad{0.0, 3.0 + out};
    CHECK(startsWith(message([&] { c.points(bad.data(), bad.size(), pts.data()); }), "Curve: us[1] must lie in [0, 3]"));
    CHECK(startsWith(message([&] { frames(c, bad); }), "frames: us[1] must lie in [0, 3]"));
    CHECK(startsWith(message([&] { frames(c, {kNaN}); }), "frames: us[0] must be finite (got NaN)"));
    const FramesResult f = frames(c, {3.0 + in, 3.0});
    CHECK(f.frames[0].position == f.frames[1].position);
}

TEST_CASE("quaternion curve parameters and fractions share the rule", "[domain][errors]") {
    std::vector<Quat> keys;
    for (int i = 0; i < 5; ++i) keys.push_back(fromAxisAngle(dvec3(0, 0, 1), 0.4 * i * i));  // u in [0, 4]
    const QuaternionCurve q(keys);
    const double in = 4.0 * 5e-13, out = 4.0 * 1e-11;
    CHECK(q.at(4.0 + in) == q.at(4.0));
    CHECK(q.at(-in) == q.at(0.0));
    CHECK(q.angularVelocity(4.0 + in) == q.angularVelocity(4.0));
    CHECK(q.parameterAtFraction(1.0 + 5e-13) == q.parameterAtFraction(1.0));
    CHECK(startsWith(message([&] { q.at(4.0 + out); }), "QuaternionCurve.at: u must lie in [0, 4] (got 4.0000000000"));
    CHECK(startsWith(message([&] { q.angularVelocity(-out); }), "QuaternionCurve.angularVelocity: u must lie in [0, 4]"));
    CHECK(startsWith(message([&] { q.parameterAtFraction(1.0 + 1e-11); }),
                     "QuaternionCurve.parameterAtFraction: fraction must lie in [0, 1]"));
    CHECK(message([&] { q.at(kNaN); }) == "QuaternionCurve.at: u must be finite (got NaN)");
}

TEST_CASE("eases, arc-length fractions and 3D in-betweens: t in [0, 1] with round-off", "[domain][errors]") {
    const Ease e = easeSine();
    CHECK(e->at(1.0 + 5e-13) == 1.0);
    CHECK(e->at(-5e-13) == 0.0);
    CHECK(e->velocity(1.0 + 5e-13) == e->velocity(1.0));
    CHECK(startsWith(message([&] { e->at(1.0 + 1e-11); }), "DistanceTime::at: t must lie in [0, 1] (got 1.0000000000"));
    CHECK(message([&] { e->acceleration(kNaN); }) == "DistanceTime::acceleration: t must be finite (got NaN)");
    // sample() checks its blocks on a fast path; a bad element is named by its index, also
    // past the first block of 512.
    std::vector<double> ts(1000, 0.5), out(1000);
    ts[999] = 1.0 + 5e-13;
    e->sample(ts.data(), ts.size(), out.data());
    CHECK(out[999] == 1.0);
    ts[700] = -1e-11;
    CHECK(startsWith(message([&] { e->sample(ts.data(), ts.size(), out.data()); }),
                     "DistanceTime::sample: ts[700] must lie in [0, 1] (got -1e-11)"));

    const ArcLengthTable table(catmullRom(std::vector<dvec3>{{0, 0, 0}, {1, 2, 0}, {3, 1, 1}}));
    CHECK(table.parameterAtFraction(1.0 + 5e-13) == table.parameterAtFraction(1.0));
    CHECK(startsWith(message([&] { table.parameterAtFraction(1.0 + 1e-11); }), "ArcLengthTable: fraction must lie in [0, 1]"));
    CHECK(message([&] { table.parameterAtFraction(kNaN); }) == "ArcLengthTable: fraction must be finite (got NaN)");

    const StarInterpolator s(uvSphere(1.0, 8, 4), cube(1.0, 1), {42});
    CHECK(s.at(1.0 + 5e-13).positions == s.at(1.0).positions);
    CHECK(startsWith(message([&] { s.at(1.0 + 1e-11); }), "StarInterpolator.at: t must lie in [0, 1]"));
}
