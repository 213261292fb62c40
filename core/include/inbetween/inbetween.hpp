// SPDX-License-Identifier: MIT
// inbetween/inbetween.hpp: every public header of the library.
#pragma once

#include "inbetween/errors.hpp"
#include "inbetween/limits.hpp"
#include "inbetween/curves.hpp"
#include "inbetween/arclength.hpp"
#include "inbetween/easing.hpp"
#include "inbetween/spring.hpp"
#include "inbetween/svgpath.hpp"
#include "inbetween/fit.hpp"
#include "inbetween/motion.hpp"
#include "inbetween/css.hpp"
#include "inbetween/quaternion.hpp"
#include "inbetween/frames.hpp"
#include "inbetween/smoothing.hpp"
#include "inbetween/mesh.hpp"
#include "inbetween/surface.hpp"
#include "inbetween/shapes.hpp"
#include "inbetween/deform.hpp"
#include "inbetween/ffd.hpp"
#include "inbetween/morph.hpp"
#include "inbetween/shape3d.hpp"
