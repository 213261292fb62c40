// SPDX-License-Identifier: MIT
// wasm/bindings/frames.cpp: Embind glue for inbetween/frames.hpp.
//
// The JS layer (wasm/js/frames.js) has checked the options and hands over the method code,
// fixed vectors as Float64Arrays of 3 (initialNormal: empty when not given) and the centre /
// up paths as Curve handles or null. The result crosses as one object of interleaved
// Float64Arrays (3 numbers per u) plus the filled spans and the closing twist; with `out`
// (a Float64Array or Float32Array of 12 numbers per u, checked in JS) the four blocks are
// written into it instead.
#include "common.hpp"

#include "inbetween/frames.hpp"

namespace inbetween::wasm {
namespace {

using JsCurve = Owned<Curve>;

glm::dvec3 vec3(const val& flat) {
    const std::vector<double> v = toVector(flat);
    return v.size() >= 3 ? glm::dvec3(v[0], v[1], v[2]) : glm::dvec3(0.0);
}

constexpr std::pair<const char*, FrameMethod> kMethods[] = {{"frenet", FrameMethod::Frenet},
                                                            {"rotationMinimizing", FrameMethod::RotationMinimizing},
                                                            {"centerOfInterest", FrameMethod::CenterOfInterest}};

val jsFrames(const JsCurve& curve, val us, val method, val center, const JsCurve* centerPath,
             val up, const JsCurve* upPath, val initialNormal, bool closeTwist, double bank, val out) {
    FrameOptions o;
    o.method = enumArg(method, "options.method", kMethods);
    o.center = vec3(center);
    o.centerPath = centerPath ? &centerPath->value : nullptr;
    o.up = vec3(up);
    o.upPath = upPath ? &upPath->value : nullptr;
    if (lengthOf(initialNormal) >= 3) o.initialNormal = vec3(initialNormal);
    o.closeTwist = closeTwist;
    o.bank = bank;
    const FramesResult r = frames(curve.value, toVector(us), o);

    const std::size_t n = r.frames.size();
    std::vector<double> flat(12 * n);  // position, tangent, normal, binormal blocks
    double* p = flat.data();
    double* t = p + 3 * n;
    double* nn = p + 6 * n;
    double* b = p + 9 * n;
    for (std::size_t i = 0; i < n; ++i) {
        const Frame& f = r.frames[i];
        for (int k = 0; k < 3; ++k) {
            p[3 * i + k] = f.position[k];
            t[3 * i + k] = f.tangent[k];
            nn[3 * i + k] = f.normal[k];
            b[3 * i + k] = f.binormal[k];
        }
    }
    val result = val::object();
    if (out.isUndefined()) {
        result.set("position", copyOut(p, 3 * n));
        result.set("tangent", copyOut(t, 3 * n));
        result.set("normal", copyOut(nn, 3 * n));
        result.set("binormal", copyOut(b, 3 * n));
    } else {
        copyOut(p, 12 * n, out);  // the JS layer makes the four arrays views of its blocks
    }
    val filled = val::array();
    int i = 0;
    for (const auto& span : r.filled) {
        val s = val::array();
        s.set(0, span.first);
        s.set(1, span.second);
        filled.set(i++, s);
    }
    result.set("filled", filled);
    result.set("closingTwist", r.closingTwist);
    return result;
}

}  // namespace
}  // namespace inbetween::wasm

EMSCRIPTEN_BINDINGS(inbetween_frames) {
    using namespace emscripten;
    using namespace inbetween::wasm;

    bindFunction<&jsFrames>("frames", "frames", allow_raw_pointers());
}
