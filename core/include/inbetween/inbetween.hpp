// inbetween/inbetween.hpp: every public header of the library.
#pragma once

#include "inbetween/errors.hpp"
#include "inbetween/curves.hpp"
#include "inbetween/arclength.hpp"
