#pragma once
// What a database must hold to be played, beyond its file structure: every number finite and in a
// plausible range, unit rotations, and searchable frames whose look-ahead stays inside their clip.
// The loader checks values; `db build` also checks that a task can use the database at all.
#include <string>
#include <vector>

#include "shared/db/database.h"

namespace mmrl {

// Bounds a value check holds a database to (the synthesizer and CMU data stay far inside them).
constexpr float kMaxRootSpeed = 50.0f;          // m/s, root velocity in the root frame
constexpr float kMaxRootAngularSpeed = 100.0f;  // rad/s
constexpr float kMaxLocalOffset = 100.0f;       // m: skeleton offsets and the hips relative to the root
constexpr float kMaxWorldPosition = 1e6f;       // m: root positions

// Throws std::runtime_error("<field>: frame F (clip 'X') ...") for the first bad value.
void check_database_values(const Database& db);

// Throws when no frame is searchable (no task can use the database); returns warnings for clips
// too short to hold a searchable frame (they are only played through, never jumped to).
std::vector<std::string> check_database_usable(const Database& db);

}  // namespace mmrl
