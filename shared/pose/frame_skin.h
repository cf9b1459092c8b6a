#pragma once
// The skinning matrices of a database frame posed on a root (a character's position and facing): the
// inspector's ghost poses of the candidates a search weighed, drawn where the character stands.
#include <vector>

#include "shared/db/database.h"

namespace mmrl {

// rest: the mesh's rest positions (rest_positions); out: joints * kSkinFloats. Throws on a frame out of range.
void frame_skin(const Database& db, const std::vector<Vec3>& rest, int frame, const Quat& root_rotation,
                const Vec3& root_position, float* out);

}  // namespace mmrl
