#pragma once
#include <vector>

#include "shared/anim/types.h"

namespace mmrl {

// Gaussian-weighted local linear regression of a series (sigma in frames; window +-3 sigma,
// cut at the ends). Unlike a plain Gaussian blur it keeps straight-line motion exact, also at
// the clip ends, so a constant-velocity walk keeps its speed after smoothing.
std::vector<Vec3> smooth_series(const std::vector<Vec3>& in, float sigma_frames);

}  // namespace mmrl
