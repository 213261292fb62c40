// SPDX-License-Identifier: MIT
// The JS names of the shape enums, shared by the shapes and shape_rings bindings (enumArg).
#pragma once

#include <utility>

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

}  // namespace inbetween::wasm
