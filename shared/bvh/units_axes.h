#pragma once
// Inferring a file's length unit and up axis from its rest skeleton.
#include <string>

#include "shared/anim/skeleton.h"
#include "shared/bvh/bvh_import.h"
#include "shared/bvh/role_map.h"

namespace mmrl {

// Hip-joint-to-ankle length (upper leg + lower leg bones), averaged over both legs; file units. 0 if unknown.
double leg_length(const Skeleton& skeleton, const RoleMap& roles);

struct UnitGuess {
  double scale = 1.0;     // file units -> metres
  const char* unit = "";  // "metres", "centimetres", ...
  double leg_metres = 0;  // resulting leg length
};
// Picks the common unit (metres, centimetres, millimetres, inches, CMU units of 0.056444 m)
// that makes the leg closest to an adult's ~0.87 m.
UnitGuess infer_unit(double leg_length_file_units);

// Which axis the rest pose stands along: hips->head and foot->hip both point up.
// Returns Y or Z; sets *confident false when the rest pose points neither way clearly.
UpAxis infer_up_axis(const Skeleton& skeleton, const RoleMap& roles, bool* confident = nullptr);

// Rotation taking Z-up coordinates to Y-up: (x, y, z) -> (x, z, -y).
Quat z_up_to_y_up();

}  // namespace mmrl
