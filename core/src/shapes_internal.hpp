// SPDX-License-Identifier: MIT
// Internal: pieces of the key-frame shape code shared by its sources (association in
// shapes.cpp, time splines in shapes_time.cpp, the interpolators in shapes_interpolator.cpp
// and shapes_rings.cpp).
#pragma once

#include <cstddef>
#include <vector>

#include "inbetween/shapes.hpp"

namespace inbetween::detail {

// >= 2 keys, all open or all closed, enough finite points each (messages name fn).
void validateKeyShapes(const std::vector<KeyShape>& shapes, const char* fn);

// associateShapes with the messages naming fn.
ShapeAssociation associateKeyShapes(const std::vector<KeyShape>& shapes, const AssociationOptions& o, const char* fn);

// Natural cubic spline through (T_i, y_i): the second derivatives are M = G y; G is K x K,
// row-major.
std::vector<double> naturalMatrix(const std::vector<double>& T);

// w[j]: weight of key j at time t (already clamped into [T_0, T_{K-1}]). At a key time the
// weights are exactly 1 and 0, so the in-between there is the key itself, bit for bit.
// held (Catmull-Rom only): keys whose tangent is zero.
void splineWeights(const std::vector<double>& T, ShapeSpline mode, const std::vector<double>& G, double t,
                   std::vector<double>& w, const std::vector<char>* held = nullptr);

// Finite, strictly increasing (messages name fn and arg).
void checkTimes(const std::vector<double>& T, const char* fn, const char* arg);

// options.times checked, or k / (K - 1) when empty.
std::vector<double> keyTimes(const std::vector<double>& given, std::size_t K, const char* fn);

void checkSpline(ShapeSpline spline, const char* fn);

// t checked against [T_0, T_{K-1}] (1e-12 of the span outside allowed) and clamped into it.
double clampTime(const std::vector<double>& T, double t, const char* fn);

}  // namespace inbetween::detail
