// Obstacle spawning, drift and bounce, and brute-force overlap tests.
#include "shared/env/obstacle_field.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "shared/anim/rng.h"

namespace mmrl {

void validate(const ObstacleFieldConfig& c) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("ObstacleFieldConfig: " + what); };
  if (c.count < 0) fail("count must be >= 0");
  if (!(c.arena > 0.0f) || !std::isfinite(c.arena)) fail("arena must be > 0");
  if (!(c.radius_min > 0.0f) || !(c.radius_max >= c.radius_min)) fail("need 0 < radius_min <= radius_max");
  if (!(2.0f * c.radius_max < c.arena)) fail("obstacles must fit in the arena");
  if (!(c.max_speed >= 0.0f) || !std::isfinite(c.max_speed)) fail("max_speed must be >= 0");
  if (!(c.start_clearance >= 0.0f) || !(c.goal_clearance >= 0.0f)) fail("clearances must be >= 0");
}

std::vector<Obstacle> spawn_obstacles(const ObstacleFieldConfig& c, float speed_factor, const Vec2& start,
                                      const Vec2& goal, std::mt19937_64& g) {
  validate(c);
  if (!(speed_factor >= 0.0f) || !std::isfinite(speed_factor))
    throw std::invalid_argument("spawn_obstacles: speed_factor must be >= 0");
  constexpr float kTwoPi = 6.28318530717959f;
  constexpr int kTries = 1000;  // per obstacle; failing means the clear zones cover the arena
  std::vector<Obstacle> out;
  out.reserve(c.count);
  const float half = 0.5f * c.arena;
  for (int i = 0; i < c.count; ++i) {
    Obstacle o;
    o.radius = rng::uniform(g, c.radius_min, c.radius_max);
    const float lim = half - o.radius;
    int tries = 0;
    do {
      if (++tries > kTries) throw std::runtime_error("spawn_obstacles: no free place for obstacle " + std::to_string(i));
      // One draw per statement: the order of draws inside one expression is up to the compiler (GCC
      // and Emscripten's clang differ), and native and wasm must spawn the same discs. y first is
      // the order the native builds always drew in.
      const float y = rng::uniform(g, -lim, lim);
      const float x = rng::uniform(g, -lim, lim);
      o.position = start + Vec2(x, y);
    } while ((o.position - start).norm() < o.radius + c.start_clearance ||
             (o.position - goal).norm() < o.radius + c.goal_clearance);
    // Overlaps between obstacles are allowed: they drift through each other.
    const float speed = speed_factor * c.max_speed * rng::uniform01(g);
    const float angle = rng::uniform(g, 0.0f, kTwoPi);
    o.velocity = Vec2(std::cos(angle), std::sin(angle)) * speed;
    out.push_back(o);
  }
  return out;
}

void move_obstacles(std::vector<Obstacle>& obstacles, float arena, float dt, const Vec2& centre) {
  const float half = 0.5f * arena;
  for (Obstacle& o : obstacles) {
    o.position += o.velocity * dt;
    const float lim = half - o.radius;
    for (int a = 0; a < 2; ++a) {
      // The walls of this axis (centre 0: exactly +-lim, as before the arena could move).
      const float hi = centre[a] + lim, lo = centre[a] - lim;
      // Mirror the overshoot back inside and flip that velocity component (elastic wall).
      if (o.position[a] > hi) {
        o.position[a] = 2.0f * hi - o.position[a];
        o.velocity[a] = -std::abs(o.velocity[a]);
      } else if (o.position[a] < lo) {
        o.position[a] = 2.0f * lo - o.position[a];
        o.velocity[a] = std::abs(o.velocity[a]);
      }
      o.position[a] = std::min(hi, std::max(lo, o.position[a]));  // very large dt
    }
  }
}

bool disc_overlaps_any(const std::vector<Obstacle>& obstacles, const Vec2& p, float radius) {
  for (const Obstacle& o : obstacles) {
    const float r = o.radius + radius;
    if ((o.position - p).squaredNorm() < r * r) return true;
  }
  return false;
}

int count_points_inside(const std::vector<Obstacle>& obstacles, const Vec2* points, int n) {
  int hits = 0;
  for (int i = 0; i < n; ++i) hits += disc_overlaps_any(obstacles, points[i], 0.0f) ? 1 : 0;
  return hits;
}

}  // namespace mmrl
