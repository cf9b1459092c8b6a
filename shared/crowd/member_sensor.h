#pragma once
// The obstacle task's sensor (shared/env/sensor.h) over the other members of a crowd: the same occupancy
// planes - now, then moved on by each member's velocity for every lookahead time - so the obstacle policy
// sees the others the way it saw its discs.
#include <vector>

#include "shared/crowd/member_field.h"
#include "shared/env/obstacle_hash.h"
#include "shared/env/sensor.h"

namespace mmrl {

class MemberSensor {
 public:
  // max_speed: the fastest a member moves (m/s), for how far to look for members that may enter the sensor.
  MemberSensor(const SensorConfig& config, float max_speed);
  // Fills config.size() values for member `self` at ground position `root`, facing `forward`, left `left`.
  void sense(const MemberField& field, int self, const Vec2& root, const Vec2& forward, const Vec2& left,
             float* out);
  float reach() const { return reach_; }  // m from the root to the sensor's farthest corner

 private:
  SensorConfig config_;
  float reach_, gather_;
  std::vector<int> near_, scratch_;
  std::vector<Obstacle> local_;
  ObstacleHash hash_;
};

}  // namespace mmrl
