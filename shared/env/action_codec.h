#pragma once
// Between the 12 normalized action numbers and the raw trajectory they stand for
// (root-local metres and unit facings, layout of feature::kTrajPos..kTrajDir; see env.h).
#include "shared/db/database.h"
#include "shared/env/env.h"

namespace mmrl {

void encode_action(const Database& db, const float* raw12, float* action12);  // raw -> normalized
void decode_action(const Database& db, const float* action12, float* raw12);  // normalized -> raw

// The trajectory an action asks for, in world space around the matcher's root:
// out12 = 3 future points (x,z) then 3 facings (x,z), for overlays.
void action_to_world(const Matcher& m, const float* action12, float* out12);

// Half the database's range of each of the 12 normalized action numbers (at least 1e-3): the unit
// a policy's actions are scaled by (the trainer explores in it) and noise is measured in.
void action_unit_scale(const Database& db, float* scale12);

}  // namespace mmrl
