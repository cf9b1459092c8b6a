#pragma once
// A crowd: members (crowd_member.h) that each walk to goals of their own and sense the others as the obstacle
// task's moving discs, so an obstacle policy steers them around each other. Members act when their step is
// over (the batch the page's policy runs on), and their first steps are staggered so that about one in
// per-step-frames acts on any frame. It counts collisions between members (two discs starting to overlap),
// arrivals and their time, and keeps the pose shown and its skinning matrices for every member.
#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "shared/crowd/crowd_member.h"
#include "shared/db/features.h"
#include "shared/pose/display_pose.h"

namespace mmrl {

// A member's last search, for the inspector: its query and the frame its step started on (the matched
// frame, or the frame playing when nothing beat it or the action was rejected).
struct MemberSearch {
  std::array<float, feature::kDims> query{};
  int frame = -1;         // -1: no step started yet
  bool rejected = false;  // the action had NaN/inf: not searched, the query is the one before
  bool searched = false;  // query holds a search's query
  int steps = 0;          // steps this member started
};

struct CrowdStats {
  double seconds = 0;          // simulated
  int collisions = 0;          // pairs of members that started to overlap
  int colliding_pairs = 0;     // pairs overlapping now
  int arrivals = 0;            // goals reached
  double time_to_target = 0;   // mean s from a goal given to it reached
  int steps = 0;               // RL steps started
  double collisions_per_minute() const { return seconds > 0 ? collisions * 60.0 / seconds : 0.0; }
};

class Crowd {
 public:
  Crowd(const Database& db, const SearchIndex& index, int members, uint64_t seed, CrowdConfig config = {});
  Crowd(const Crowd&) = delete;
  Crowd& operator=(const Crowd&) = delete;

  int size() const { return static_cast<int>(members_.size()); }
  int observation_size() const { return layout_.size(); }
  const ObservationLayout& observation_layout() const { return layout_; }
  float half_extent() const { return half_; }  // goals are drawn in [-half, half]^2

  // Members whose step is over, ascending: each needs an action (act_idle) before the next frame plays.
  const std::vector<int>& idle() const { return idle_; }
  void observe_idle(float* out) const;          // idle().size() x observation_size()
  void baseline_idle(float* out12) const;       // the baseline's actions for them, idle().size() x 12
  void act_idle(const float* actions12);        // starts their steps (NaN/inf: rejected, that member plays on)
  void play_frame();                            // every member plays one database frame; throws while any is idle

  void set_goal(int member, float x, float z);  // the goal's clock starts now
  void set_avoidance(bool on);
  void set_foot_lock(bool on);
  bool avoidance() const { return config_.avoidance; }
  const CrowdStats& stats() const { return stats_; }
  void clear_stats();

  const CrowdMember& member(int i) const { return *members_.at(i); }
  Vec3 goal(int i) const { return members_.at(i)->goal(); }
  bool colliding(int i) const { return colliding_.at(i) != 0; }
  const MemberSearch& last_search(int i) const { return searches_.at(i); }
  // Every member's pose shown, as skinning matrices: size() x joints x kSkinFloats (full pose only).
  const std::vector<float>& skin() const { return skin_; }
  // size() x 4: x, z, yaw, speed (m/s) of each root.
  const std::vector<float>& roots() const { return roots_; }
  const DisplayPose& display(int i) const { return displays_.at(i); }
  float frame_seconds() const { return 1.0f / db_->fps; }

 private:
  Vec3 draw_goal(const Vec3& from);
  void refresh();  // discs, field, idle list, roots, collisions, skin

  const Database* db_;
  const SearchIndex* index_;
  CrowdConfig config_;
  ObservationLayout layout_;
  float half_ = 0.0f;
  std::mt19937_64 rng_;
  MemberField field_;
  std::vector<std::unique_ptr<CrowdMember>> members_;
  std::vector<DisplayPose> displays_;
  std::vector<StepInfo> info_;
  std::vector<MemberSearch> searches_;
  std::vector<char> stepping_;
  std::vector<int> hold_;        // frames to play before a first step (the stagger)
  std::vector<double> goal_time_;
  std::vector<int> idle_;
  std::vector<Obstacle> discs_;
  std::vector<uint64_t> pairs_, previous_pairs_;
  std::vector<char> colliding_;
  std::vector<float> skin_, roots_;
  std::vector<int> near_;
  CrowdStats stats_;
  double time_sum_ = 0;
};

}  // namespace mmrl
