#include "shared/env/goal_task.h"

#include <stdexcept>
#include <string>

#include "shared/env/rng.h"

namespace mmrl {

std::vector<int> searchable_start_frames(const Database& db, const char* task) {
  std::vector<int> frames;
  for (int f = 0; f < db.frames; ++f)
    if (f < static_cast<int>(db.searchable.size()) && db.searchable[f]) frames.push_back(f);
  if (frames.empty()) throw std::invalid_argument(std::string(task) + ": the database has no searchable frame");
  return frames;
}

void reset_at_origin(Matcher& matcher, const std::vector<int>& start_frames, std::mt19937_64& g) {
  constexpr float kPi = 3.14159265358979f;
  const int frame = start_frames[rng::index(g, static_cast<int>(start_frames.size()))];
  const float yaw = rng::uniform(g, -kPi, kPi);
  matcher.reset(frame, Vec3::Zero(), yaw);
}

Vec3 sample_goal(float goal_area, float min_distance, std::mt19937_64& g) {
  const float h = 0.5f * goal_area;
  Vec3 goal;
  do {
    const float z = rng::uniform(g, -h, h);  // z first: one draw per statement, the same on every compiler
    goal = Vec3(rng::uniform(g, -h, h), 0.0f, z);
  } while (goal.norm() < min_distance);
  return goal;
}

Vec2 goal_in_root_frame(const Matcher& matcher, const Vec3& goal) {
  const Vec3 l = matcher.to_local(goal);
  return Vec2(l.x(), l.z());
}

void finish_goal_step(float goal_distance, int t, float success_radius, float success_bonus, int max_steps,
                      StepInfo& info) {
  if (goal_distance < success_radius) {
    info.success = true;
    info.done = true;
    if (!info.action_invalid) info.reward += success_bonus;
  } else if (t >= max_steps) {
    info.timeout = true;
    info.done = true;
  }
}

}  // namespace mmrl
