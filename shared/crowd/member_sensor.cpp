#include "shared/crowd/member_sensor.h"

#include <algorithm>
#include <cmath>

namespace mmrl {

MemberSensor::MemberSensor(const SensorConfig& config, float max_speed) : config_(config) {
  validate(config);
  const float half = 0.5f * config.cells * config.cell_size;
  reach_ = std::hypot(half, std::abs(config.forward_offset) + half);
  float ahead = 0.0f;
  for (float t : config.lookahead) ahead = std::max(ahead, t);
  gather_ = reach_ + 1.0f + std::max(0.0f, max_speed) * ahead;  // + 1 m: the discs' radius, with room
}

void MemberSensor::sense(const MemberField& field, int self, const Vec2& root, const Vec2& forward, const Vec2& left,
                         float* out) {
  field.near(root, gather_, self, near_);
  const std::vector<Obstacle>& discs = field.discs();
  const int n = config_.cells * config_.cells;
  // Member-centred: the hash's arena is a square around the root holding everything that can touch the grid.
  const float arena = 2.0f * (reach_ + 2.0f);
  for (int p = 0; p < config_.planes(); ++p) {
    const float t = p == 0 ? 0.0f : config_.lookahead[p - 1];
    local_.clear();
    for (int i : near_) {
      Obstacle o = discs[i];
      o.position += o.velocity * t - root;
      if (o.position.norm() < reach_ + o.radius) local_.push_back(o);  // it can touch the grid
    }
    hash_.build(local_, arena, 1.2f);
    sense_occupancy(config_, hash_, Vec2::Zero(), forward, left, out + p * n, scratch_);
  }
}

}  // namespace mmrl
