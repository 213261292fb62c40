// SPDX-License-Identifier: MIT
// wasm/bindings/fit.cpp: Embind glue for inbetween/fit.hpp.
//
// fitPositionTime returns the fitted Curve as an Owned<Curve> (the same type the curve
// factories return, so the JS Curve wrapper owns it) and writes the rest of the FitResult
// (controlPoints, knots, residuals, rms, exact) into the JS object `info`.
#include "common.hpp"

#include "inbetween/fit.hpp"

namespace inbetween::wasm {
namespace {

using JsCurve = Owned<Curve>;

// times: n numbers; positions: n * dim numbers, interleaved (dim 1, 2 or 3; checked in JS).
JsCurve makeFit(val times, val positions, int dim, int degree, int controlPoints, val info) {
    const std::vector<double> t = toVector(times);
    const std::vector<double> p = toVector(positions);
    const std::size_t count = dim > 0 ? p.size() / static_cast<std::size_t>(dim) : 0;
    FitOptions o;
    o.degree = degree;
    o.controlPoints = controlPoints;
    FitResult r = fitPositionTime(t, PointList(p.data(), count, dim), o);
    info.set("controlPoints", copyOut(r.controlPoints, dim));
    info.set("knots", copyOut(r.knots));
    info.set("residuals", copyOut(r.residuals));
    info.set("rms", r.rms);
    info.set("exact", r.exact);
    return JsCurve(std::move(r.curve));
}

}  // namespace
}  // namespace inbetween::wasm

EMSCRIPTEN_BINDINGS(inbetween_fit) {
    using namespace emscripten;
    using namespace inbetween::wasm;

    IB_FUNCTION("fitPositionTime", makeFit);
}
