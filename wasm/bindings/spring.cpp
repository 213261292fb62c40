// SPDX-License-Identifier: MIT
// wasm/bindings/spring.cpp: Embind glue for inbetween/spring.hpp.
//
// spring() returns the same Owned<Ease> handle as the other ease factories (the Ease class is
// bound in easing.cpp) and writes the spring's derived numbers into the JS object `info`.
#include "common.hpp"

#include "inbetween/spring.hpp"

namespace inbetween::wasm {
namespace {

using JsEase = Owned<Ease>;

JsEase makeSpring(double mass, double stiffness, double damping, double velocity, double restDelta,
                  double duration, val info) {
    SpringOptions o;
    o.mass = mass;
    o.stiffness = stiffness;
    o.damping = damping;
    o.velocity = velocity;
    o.restDelta = restDelta;
    o.duration = duration;
    std::unique_ptr<Spring> s = spring(o);
    info.set("duration", s->duration());
    info.set("settleTime", s->settleTime());
    info.set("dampingRatio", s->dampingRatio());
    info.set("naturalFrequency", s->naturalFrequency());
    return JsEase(Ease(std::move(s)));
}

// { mass, stiffness, damping, velocity, duration } of motion.dev's perceptual mapping.
val fromDurationBounce(double duration, double bounce) {
    const SpringOptions o = springFromDurationBounce(duration, bounce);
    val out = val::object();
    out.set("mass", o.mass);
    out.set("stiffness", o.stiffness);
    out.set("damping", o.damping);
    out.set("velocity", o.velocity);
    out.set("duration", o.duration);
    return out;
}

}  // namespace
}  // namespace inbetween::wasm

EMSCRIPTEN_BINDINGS(inbetween_spring) {
    using namespace emscripten;
    using namespace inbetween::wasm;

    // nullptr: the core's messages keep their own names (both serve ib.spring).
    IB_FUNCTION_AS("spring", makeSpring, nullptr);
    IB_FUNCTION_AS("springFromDurationBounce", fromDurationBounce, nullptr);
}
