// SPDX-License-Identifier: MIT
// What the shapes and shape_rings bindings share: the JS names of the shape enums (enumArg)
// and one key ring read from its flat coordinates.
#pragma once

#include <utility>
#include <vector>

#include "common.hpp"

#include "inbetween/shape_rings.hpp"
#include "inbetween/shapes.hpp"

namespace inbetween::wasm {

inline constexpr std::pair<const char*, ShapeSpline> kSplines[] = {
    {"linear", ShapeSpline::Linear}, {"catmullRom", ShapeSpline::CatmullRom}, {"natural", ShapeSpline::Natural}};
inline constexpr std::pair<const char*, ShapeAssociationMode> kAssociationModes[] = {
    {"auto", ShapeAssociationMode::Auto}, {"arcLength", ShapeAssociationMode::ArcLength},
    {"index", ShapeAssociationMode::Index}};
inline constexpr std::pair<const char*, FillRule> kFillRules[] = {{"nonzero", FillRule::NonZero},
                                                                  {"evenodd", FillRule::EvenOdd}};

// A ring of a key shape from a flat [x0, y0, x1, y1, ...] array; scratch is reused across calls.
inline KeyShape keyShapeIn(const val& flat, bool closed, std::vector<double>& scratch) {
    copyIn(flat, scratch);
    KeyShape r;
    r.closed = closed;
    r.points.resize(scratch.size() / 2);
    for (std::size_t i = 0; i < r.points.size(); ++i) r.points[i] = glm::dvec2(scratch[2 * i], scratch[2 * i + 1]);
    return r;
}

}  // namespace inbetween::wasm
