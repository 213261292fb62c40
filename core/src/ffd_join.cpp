// SPDX-License-Identifier: MIT
// Joining two box lattices along a face (Fig. 95): C0 by sharing the face's control points,
// C1 by putting the neighbours on each side on one line with the derivative weights of EQ 72's
// clamped B-spline ends; and measuring the continuity a join reached.
#include "inbetween/ffd.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "check.hpp"
#include "ffd_internal.hpp"

namespace inbetween {

namespace {

using glm::dvec3;
using detail::fail;

const char* axisName(int a) { return a == 0 ? "s" : a == 1 ? "t" : "u"; }

double maxAbs(const glm::dmat3& m) {
    double v = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) v = std::max(v, std::fabs(m[c][r]));
    return v;
}

struct JoinGeometry {
    int f, g, h;                // face axis, the other two
    double wa, wb;              // derivative weights: k_a and k_b / lambda
};

JoinGeometry checkJoin(const Lattice& a, const Lattice& b, const JoinOptions& o, const char* fn) {
    if (a.kind() != LatticeKind::Box || b.kind() != LatticeKind::Box)
        fail(fn, ": both lattices must be boxes (got ", a.kind() == LatticeKind::Box ? "box" : "cylinder", " and ",
             b.kind() == LatticeKind::Box ? "box" : "cylinder", ")");
    const int f = static_cast<int>(o.face);
    if (f < 0 || f > 2) fail(fn, ": face must be s, t or u (got ", f, ")");
    if (o.samples < 2 || o.samples > 64) fail(fn, ": samples must be in [2, 64] (got ", o.samples, ")");
    const int g = (f + 1) % 3, h = (f + 2) % 3;
    const LatticeOptions &oa = a.options(), &ob = b.options();
    const dvec3 axA[3] = {oa.s, oa.t, oa.u}, axB[3] = {ob.s, ob.t, ob.u};
    const double size = std::max({glm::length(oa.s), glm::length(oa.t), glm::length(oa.u)});
    const double tol = 1e-9 * size;
    if (glm::length(ob.origin - (oa.origin + axA[f])) > tol)
        fail(fn, ": b's origin must be a's origin + a.", axisName(f), " (off by ",
             glm::length(ob.origin - (oa.origin + axA[f])), ")");
    for (int x : {g, h})
        if (glm::length(axA[x] - axB[x]) > tol)
            fail(fn, ": a.", axisName(x), " and b.", axisName(x), " must be equal (differ by ",
                 glm::length(axA[x] - axB[x]), ")");
    const double lambda = glm::dot(axB[f], axA[f]) / glm::dot(axA[f], axA[f]);
    if (!(lambda > 0.0) || glm::length(axB[f] - lambda * axA[f]) > 1e-9 * glm::length(axB[f]))
        fail(fn, ": b.", axisName(f), " must point the same way as a.", axisName(f));
    const auto ca = a.counts(), cb = b.counts();
    for (int x : {g, h}) {
        if (ca[x] != cb[x])
            fail(fn, ": a and b need the same divisions along ", axisName(x), " (got ", ca[x] - 1, " and ", cb[x] - 1, ")");
        if (oa.degree[x] != ob.degree[x])
            fail(fn, ": a and b need the same degree along ", axisName(x), " (got ", oa.degree[x], " and ",
                 ob.degree[x], ")");
    }
    // End derivatives of a clamped B-spline: F'(1) = d/(1 - u_last interior) (P_n - P_{n-1}),
    // F'(0) = d/u_first interior (P_1 - P_0) (d * divisions for Bernstein).
    const int da = oa.degree[f], db = ob.degree[f];
    const double spansA = ca[f] - da, spansB = cb[f] - db;
    JoinGeometry jg;
    jg.f = f;
    jg.g = g;
    jg.h = h;
    jg.wa = da * spansA;
    jg.wb = db * spansB / lambda;
    return jg;
}

std::size_t at(const std::array<int, 3>& counts, int f, int g, int h, int vf, int vg, int vh) {
    int c[3];
    c[f] = vf;
    c[g] = vg;
    c[h] = vh;
    return (static_cast<std::size_t>(c[0]) * counts[1] + c[1]) * counts[2] + c[2];
}

ContinuityReport measure(const Lattice& a, const Lattice& b, const JoinGeometry& jg, int samples) {
    ContinuityReport rep;
    const LatticeOptions& ob = b.options();
    const dvec3 axB[3] = {ob.s, ob.t, ob.u};
    const double size = std::max({glm::length(a.options().s), glm::length(a.options().t), glm::length(a.options().u)});
    double jmax = 0.0;
    for (int p = 0; p < samples; ++p)
        for (int q = 0; q < samples; ++q) {
            const double vp = static_cast<double>(p) / (samples - 1), vq = static_cast<double>(q) / (samples - 1);
            const dvec3 x = ob.origin + vp * axB[jg.g] + vq * axB[jg.h];
            rep.positionGap = std::max(rep.positionGap, glm::length(a.deform(x) - b.deform(x)));
            const glm::dmat3 ja = a.jacobian(x), jb = b.jacobian(x);
            rep.derivativeJump = std::max(rep.derivativeJump, maxAbs(ja - jb));
            jmax = std::max({jmax, maxAbs(ja), maxAbs(jb)});
            ++rep.samples;
        }
    rep.relativeJump = jmax > 0.0 ? rep.derivativeJump / jmax : rep.derivativeJump;
    const bool c0 = rep.positionGap <= 1e-9 * size;
    rep.continuity = !c0 ? -1 : rep.relativeJump <= 1e-9 ? 1 : 0;
    return rep;
}

}  // namespace

ContinuityReport joinLattices(Lattice& a, Lattice& b, const JoinOptions& o) {
    const JoinGeometry jg = checkJoin(a, b, o, "joinLattices");
    const auto ca = a.counts(), cb = b.counts();
    std::vector<dvec3> pa = a.controlPoints(), pb = b.controlPoints();
    const int last = ca[jg.f] - 1;
    for (int vg = 0; vg < ca[jg.g]; ++vg)
        for (int vh = 0; vh < ca[jg.h]; ++vh) {
            const std::size_t iA = at(ca, jg.f, jg.g, jg.h, last - 1, vg, vh);
            const std::size_t iQa = at(ca, jg.f, jg.g, jg.h, last, vg, vh);
            const std::size_t iQb = at(cb, jg.f, jg.g, jg.h, 0, vg, vh);
            const std::size_t iB = at(cb, jg.f, jg.g, jg.h, 1, vg, vh);
            const dvec3 A = pa[iA];
            if (o.keepA) {
                // Fig. 95: B on the line through A and Q, wa (Q - A) = wb (B - Q).
                const dvec3 Q = pa[iQa];
                pb[iQb] = Q;
                pb[iB] = Q + (jg.wa / jg.wb) * (Q - A);
            } else {
                const dvec3 B = pb[iB];
                const dvec3 Q = (jg.wa * A + jg.wb * B) / (jg.wa + jg.wb);
                pa[iQa] = Q;
                pb[iQb] = Q;
            }
        }
    ffd_detail::requireControlPoints(pb, "joinLattices", "b's joined control points");
    a.setControlPoints(pa);
    b.setControlPoints(pb);
    return measure(a, b, jg, o.samples);
}

ContinuityReport latticeContinuity(const Lattice& a, const Lattice& b, const JoinOptions& o) {
    const JoinGeometry jg = checkJoin(a, b, o, "latticeContinuity");
    return measure(a, b, jg, o.samples);
}

}  // namespace inbetween
