// SPDX-License-Identifier: MIT
// Internal: the SVG path parser shared by svgpath.cpp (parseSvgPath) and svgpath_use.cpp
// (fromSvgPath, easeFromSvgPath), whose messages name their own function.
#pragma once

#include <string>
#include <vector>

#include "inbetween/svgpath.hpp"

namespace inbetween::detail {

std::vector<SvgSubpath> parseSvgPathAs(const std::string& d, const SvgPathOptions& options, const char* fn);

}  // namespace inbetween::detail
