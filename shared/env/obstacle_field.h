#pragma once
// Moving disc obstacles on the ground plane (x, z): spawning with clearances, constant-velocity
// drift with elastic bounces off the walls of a square arena, and point/disc queries.
//
// Defaults (documented in docs/OBSTACLES.md): 100 discs of radius 0.3..0.6 m in a 16 m x 16 m
// arena centred on the start, speed uniform in [0, max_speed] m/s times the level's factor,
// nothing spawned within 1.5 m of the start or 1 m of the goal (gap between disc edge and point).
#include <cstdint>
#include <random>
#include <vector>

#include "shared/anim/types.h"

namespace mmrl {

struct Obstacle {
  Vec2 position = Vec2::Zero();  // world (x, z), metres
  Vec2 velocity = Vec2::Zero();  // m/s
  float radius = 0.5f;
};

struct ObstacleFieldConfig {
  int count = 100;
  float arena = 16.0f;            // side of the square arena (centred on the start), metres
  float radius_min = 0.3f, radius_max = 0.6f;
  float max_speed = 0.8f;         // m/s before the level's speed factor
  float start_clearance = 1.5f;   // free gap around the start
  float goal_clearance = 1.0f;    // free gap around the goal
};

void validate(const ObstacleFieldConfig& c);  // throws std::invalid_argument with the reason

// `count` discs inside the arena centred on `start`, clear of start and goal. Throws if they cannot
// be placed.
std::vector<Obstacle> spawn_obstacles(const ObstacleFieldConfig& c, float speed_factor, const Vec2& start,
                                      const Vec2& goal, std::mt19937_64& rng);

// Moves every disc by velocity * dt and reflects it off the walls of the arena centred on `centre`
// (the disc stays inside).
void move_obstacles(std::vector<Obstacle>& obstacles, float arena, float dt, const Vec2& centre = Vec2::Zero());

// Brute-force queries (100 discs: cheaper than a hash rebuild for a single test).
bool disc_overlaps_any(const std::vector<Obstacle>& obstacles, const Vec2& p, float radius);
int count_points_inside(const std::vector<Obstacle>& obstacles, const Vec2* points, int n);

}  // namespace mmrl
