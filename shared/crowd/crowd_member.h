#pragma once
// One member of a crowd: the obstacle task (shared/env/obstacle_env.h) whose discs are the other members. It
// observes what an obstacle policy takes - c, the goal, and the sensor over the others (member_sensor.h) -
// and steps like every task (begin, search, start, one call per played frame); the crowd moves the others.
#include "shared/crowd/member_sensor.h"
#include "shared/env/goal_task.h"
#include "shared/env/obstacle_env.h"

namespace mmrl {

struct CrowdConfig {
  ObstacleEnvConfig task;          // sensor, goal scale and step of the obstacle task (its policy's observation)
  float member_radius = 0.3f;      // each member is a disc: two touch closer than twice this
  float goal_horizon = 5.0f;       // m: a farther goal is observed at this distance, in its direction (the
                                   // policies were trained on goals a few metres away)
  float success_radius = 0.5f;     // m: a goal this close is reached (a new one is drawn)
  float spacing = 2.5f;            // m between members at the start, on a jittered grid
  float goal_min = 3.0f, goal_max = 10.0f;  // m: a new goal's distance from where the member stands
  bool avoidance = true;           // false: the sensor is empty (a plane policy or the baseline drives)
  bool foot_lock = true;
  bool full_pose = true;           // false: root and frame only (native figures; nothing to show)
};

class CrowdMember : public GoalTask {
 public:
  CrowdMember(const Database& db, const SearchIndex& index, const CrowdConfig& config, const MemberField& field,
              int self, float max_speed);
  // A random start frame and heading where the member stands (the crowd places members with place()).
  void reset(std::mt19937_64& rng) override;
  void place(int frame, const Vec3& position, float yaw, const Vec3& goal);
  void observe(float* obs) const override;
  bool play_frame(StepInfo& info) override;
  std::string name() const override { return "crowd"; }
  void set_avoidance(bool on) { avoidance_ = on; }
  Vec2 velocity() const;  // world (x, z), m/s, of the frame playing

 private:
  const CrowdConfig* config_;
  const MemberField* field_;
  int self_;
  bool avoidance_;
  mutable MemberSensor sensor_;
};

}  // namespace mmrl
