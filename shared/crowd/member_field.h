#pragma once
// The crowd's members as discs on the ground (position, velocity, radius), in a uniform grid over their
// bounding box: who a member senses, and who touches whom. Rebuilt once per played frame.
#include <vector>

#include "shared/env/obstacle_field.h"

namespace mmrl {

class MemberField {
 public:
  // `cell` metres per grid cell.
  void build(const std::vector<Obstacle>& discs, float cell);
  // Indices of the discs whose centre lies within `radius` of p (not `exclude`), ascending.
  void near(const Vec2& p, float radius, int exclude, std::vector<int>& out) const;
  const std::vector<Obstacle>& discs() const { return discs_; }

 private:
  std::vector<Obstacle> discs_;
  Vec2 origin_ = Vec2::Zero();
  float inv_cell_ = 1.0f;
  int nx_ = 0, nz_ = 0;
  std::vector<int> starts_, items_;  // CSR: cell c owns items_[starts_[c] .. starts_[c+1])
};

}  // namespace mmrl
