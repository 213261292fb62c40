// SPDX-License-Identifier: MIT
// inbetween/limits.hpp: the coordinate range every topic accepts.
//
// Positions, offsets and sizes lie within +-kMaxCoordinate (1e150). The algorithms square and
// multiply coordinates (lengths, cross products, Gauss-Legendre speeds); within this range
// those stay finite with room to spare, where coordinates near the double range (1e308)
// would overflow to Infinity / NaN. Beyond it a call throws InvalidArgument (RangeError in
// JS) stating the range.
#pragma once

#include "inbetween/errors.hpp"

namespace inbetween {

inline constexpr double kMaxCoordinate = 1e150;
inline constexpr const char* kMaxCoordinateText = "1e150";  // as messages print it

// A Curve's Bezier control points (and the tangents of the interpolating families) lie within
// +-kMaxCurveControl: room for tangents a few times the size of points within kMaxCoordinate,
// while squared lengths of control-point differences stay far from overflow.
inline constexpr double kMaxCurveControl = 1e152;
inline constexpr const char* kMaxCurveControlText = "1e152";

}  // namespace inbetween
