// Counting-sort build of the uniform grid and its point/disc queries.
#include "shared/env/obstacle_hash.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mmrl {

int ObstacleHash::cell_coord(float v, int axis) const {
  const int c = static_cast<int>(std::floor((v - centre_[axis] + half_) * inv_cell_));
  return std::min(side_ - 1, std::max(0, c));
}

void ObstacleHash::build(const std::vector<Obstacle>& obstacles, float arena, float cell, const Vec2& centre) {
  if (!(arena > 0.0f) || !(cell > 0.0f)) throw std::invalid_argument("ObstacleHash: arena and cell must be > 0");
  if (!centre.allFinite()) throw std::invalid_argument("ObstacleHash: the arena's centre must be finite");
  obstacles_ = &obstacles;
  centre_ = centre;
  half_ = 0.5f * arena;
  cell_ = cell;
  inv_cell_ = 1.0f / cell;
  side_ = std::max(1, static_cast<int>(std::ceil(arena / cell)));
  starts_.assign(static_cast<size_t>(side_) * side_ + 1, 0);
  // Two passes: count per cell, then fill (no per-cell vectors to allocate).
  auto for_cells = [&](const Obstacle& o, auto fn) {
    const int x0 = cell_coord(o.position.x() - o.radius, 0), x1 = cell_coord(o.position.x() + o.radius, 0);
    const int z0 = cell_coord(o.position.y() - o.radius, 1), z1 = cell_coord(o.position.y() + o.radius, 1);
    for (int z = z0; z <= z1; ++z)
      for (int x = x0; x <= x1; ++x) fn(z * side_ + x);
  };
  for (const Obstacle& o : obstacles) for_cells(o, [&](int c) { ++starts_[c + 1]; });
  for (size_t c = 1; c < starts_.size(); ++c) starts_[c] += starts_[c - 1];
  items_.resize(starts_.back());
  std::vector<int> fill(starts_.begin(), starts_.end() - 1);
  for (size_t i = 0; i < obstacles.size(); ++i)
    for_cells(obstacles[i], [&](int c) { items_[fill[c]++] = static_cast<int>(i); });
  stamp_.assign(obstacles.size(), 0u);
  query_ = 0;
}

void ObstacleHash::query_disc(const Vec2& center, float radius, std::vector<int>& out) const {
  out.clear();
  if (!obstacles_) throw std::logic_error("ObstacleHash: query before build");
  const std::vector<Obstacle>& obs = *obstacles_;
  if (++query_ == 0) {  // stamp wrapped: start over
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    query_ = 1;
  }
  // Obstacles stay inside the arena, so a query box outside it is clamped to the border cells.
  const int x0 = cell_coord(center.x() - radius, 0), x1 = cell_coord(center.x() + radius, 0);
  const int z0 = cell_coord(center.y() - radius, 1), z1 = cell_coord(center.y() + radius, 1);
  for (int z = z0; z <= z1; ++z)
    for (int x = x0; x <= x1; ++x) {
      const int c = z * side_ + x;
      for (int k = starts_[c]; k < starts_[c + 1]; ++k) {
        const int i = items_[k];
        if (stamp_[i] == query_) continue;
        stamp_[i] = query_;
        const float r = obs[i].radius + radius;
        if ((obs[i].position - center).squaredNorm() < r * r) out.push_back(i);
      }
    }
}

bool ObstacleHash::point_inside(const Vec2& p) const {
  if (!obstacles_) throw std::logic_error("ObstacleHash: query before build");
  // Nothing outside the arena.
  if (std::abs(p.x() - centre_.x()) > half_ || std::abs(p.y() - centre_.y()) > half_) return false;
  const int c = cell_coord(p.y(), 1) * side_ + cell_coord(p.x(), 0);
  const std::vector<Obstacle>& obs = *obstacles_;
  for (int k = starts_[c]; k < starts_[c + 1]; ++k) {
    const Obstacle& o = obs[items_[k]];
    if ((o.position - p).squaredNorm() < o.radius * o.radius) return true;
  }
  return false;
}

int ObstacleHash::count_points_inside(const Vec2* points, int n) const {
  int hits = 0;
  for (int i = 0; i < n; ++i) hits += point_inside(points[i]) ? 1 : 0;
  return hits;
}

}  // namespace mmrl
