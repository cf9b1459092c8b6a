#pragma once
// Uniform spatial hash of the obstacles over the arena: each cell lists the discs whose
// bounding box touches it, so point and disc queries look at a handful of obstacles instead
// of all of them. Rebuilt once per RL step (100 discs: a few microseconds).
#include <vector>

#include "shared/env/obstacle_field.h"

namespace mmrl {

class ObstacleHash {
 public:
  // `cell` metres per hash cell (about the largest obstacle diameter works best); the arena is the
  // square of side `arena` centred on `centre`.
  void build(const std::vector<Obstacle>& obstacles, float arena, float cell = 1.0f, const Vec2& centre = Vec2::Zero());

  // Indices of obstacles that overlap the disc (center, radius) — exact test, each index once.
  void query_disc(const Vec2& center, float radius, std::vector<int>& out) const;
  bool point_inside(const Vec2& p) const;  // inside any obstacle
  int count_points_inside(const Vec2* points, int n) const;
  const std::vector<Obstacle>& obstacles() const { return *obstacles_; }

 private:
  int cell_coord(float v, int axis) const;  // clamped to the grid

  const std::vector<Obstacle>* obstacles_ = nullptr;
  float half_ = 0.0f, cell_ = 1.0f, inv_cell_ = 1.0f;
  Vec2 centre_ = Vec2::Zero();
  int side_ = 0;                     // cells per side
  std::vector<int> starts_, items_;  // CSR: cell c owns items_[starts_[c] .. starts_[c+1])
  mutable std::vector<unsigned> stamp_;  // per obstacle, to report each once per query
  mutable unsigned query_ = 0;
};

}  // namespace mmrl
