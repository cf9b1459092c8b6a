#include "shared/crowd/member_field.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mmrl {

void MemberField::build(const std::vector<Obstacle>& discs, float cell) {
  if (!(cell > 0.0f)) throw std::invalid_argument("MemberField: cell must be > 0");
  discs_ = discs;
  Vec2 lo(0.0f, 0.0f), hi(0.0f, 0.0f);
  if (!discs.empty()) lo = hi = discs[0].position;
  for (const Obstacle& d : discs) {
    if (!d.position.allFinite()) throw std::invalid_argument("MemberField: a member is not at a finite position");
    lo = lo.cwiseMin(d.position), hi = hi.cwiseMax(d.position);
  }
  origin_ = lo;
  inv_cell_ = 1.0f / cell;
  nx_ = static_cast<int>((hi.x() - lo.x()) * inv_cell_) + 1;
  nz_ = static_cast<int>((hi.y() - lo.y()) * inv_cell_) + 1;
  starts_.assign(static_cast<size_t>(nx_) * nz_ + 1, 0);
  auto cell_of = [&](const Vec2& p) {
    const int x = std::min(nx_ - 1, static_cast<int>((p.x() - origin_.x()) * inv_cell_));
    const int z = std::min(nz_ - 1, static_cast<int>((p.y() - origin_.y()) * inv_cell_));
    return z * nx_ + x;
  };
  for (const Obstacle& d : discs) ++starts_[cell_of(d.position) + 1];
  for (size_t c = 1; c < starts_.size(); ++c) starts_[c] += starts_[c - 1];
  items_.resize(discs.size());
  std::vector<int> fill(starts_.begin(), starts_.end() - 1);
  for (size_t i = 0; i < discs.size(); ++i) items_[fill[cell_of(discs[i].position)]++] = static_cast<int>(i);
}

void MemberField::near(const Vec2& p, float radius, int exclude, std::vector<int>& out) const {
  out.clear();
  if (discs_.empty()) return;
  auto coord = [&](float v, float o, int n) { return std::clamp(static_cast<int>(std::floor((v - o) * inv_cell_)), 0, n - 1); };
  const int x0 = coord(p.x() - radius, origin_.x(), nx_), x1 = coord(p.x() + radius, origin_.x(), nx_);
  const int z0 = coord(p.y() - radius, origin_.y(), nz_), z1 = coord(p.y() + radius, origin_.y(), nz_);
  const float r2 = radius * radius;
  for (int z = z0; z <= z1; ++z)
    for (int x = x0; x <= x1; ++x) {
      const int c = z * nx_ + x;
      for (int k = starts_[c]; k < starts_[c + 1]; ++k) {
        const int i = items_[k];
        if (i != exclude && (discs_[i].position - p).squaredNorm() <= r2) out.push_back(i);
      }
    }
  std::sort(out.begin(), out.end());
}

}  // namespace mmrl
