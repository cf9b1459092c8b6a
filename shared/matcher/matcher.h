#pragma once
// The motion-matching controller: plays database frames, searches with
// [c of the frame now playing, trajectory t given from outside], jumps to the best
// frame with inertialized transitions, and integrates root motion into a world transform.
#include <functional>
#include <vector>

#include "shared/search/search.h"

namespace mmrl {

struct MatcherConfig {
  float search_interval = 0.2f;       // seconds between automatic searches (0 = only when asked)
  float inertialize_halflife = 0.1f;  // seconds
  bool full_pose = true;              // false: fast path, only root + frame index advance
  float transition_cost_bias = 0.0f;  // a search must beat the current frame's cost by this much
};

class Matcher {
 public:
  // A search never returns a frame of the clip playing that lies less than this many frames behind
  // the frame playing: going back there replays what was just shown (a loop; the frozen glide was
  // a search returning the frame just played on every frame: the pose held, the root glided on).
  static constexpr int kRewindFrames = 60;

  Matcher(const Database& db, const SearchIndex& index, MatcherConfig config = {});

  // Starts playing `frame` with the root at `position` facing `yaw` (radians about +Y; 0 = +Z).
  void reset(int frame, const Vec3& position, float yaw);

  // The query that would be searched: current frame's c (normalized) + the given t (normalized, 12).
  void build_query(const float* trajectory12, float* query27) const;
  // Searches with that query and transitions to the result (unless it is the frame playing).
  SearchResult search_and_transition(const float* trajectory12);
  // Transitions to a chosen frame (the batched path: search done elsewhere). No-op for the frame playing.
  void transition_to(int frame);
  // The frames a search may not return now (kRewindFrames); a search done elsewhere that returned
  // one of them is done again with search_excluding_rewinds (same query, no transition).
  FrameExclusion rewind_exclusion() const;
  SearchResult search_excluding_rewinds(const float* query27) const;
  // The batched path: `best` is the best frame anywhere for `query27` (searched elsewhere). Decides
  // as search_and_transition does: a rewind is searched again without those frames; the frame
  // playing is kept if it is keepable (below) and `best` does not beat it by transition_cost_bias, or if
  // `best` lies at most kAdjacentFrames from it in its clip; else it transitions. Returns the result.
  SearchResult take_search_result(SearchResult best, const float* query27);
  // Whether a search may keep playing `frame` (and not transition): it is searchable, or it lies in
  // the unsearchable last second of a clip that ends at rest (clip_ends_at_rest, shared/db/rest.h),
  // whose trajectory (clamped at the clip's last frame) is then what the take shows: the person
  // stays where it ended. Real stop takes end soon after the person comes to rest (CMU: 0.2-0.4 s),
  // so their rest lies in that second; a search there used to leave the clip, and the character
  // never came to rest. A clip's last frame is never kept: the search forced there moves on (else
  // the pose would hold).
  bool keepable(int frame) const;

  // Advances by dt seconds (frames at the database rate). With full_pose the pose output updates.
  // With search_interval > 0 and a trajectory set via set_trajectory, searches automatically.
  void advance(float dt);
  void set_trajectory(const float* trajectory12);  // used by automatic searches
  // Called after every database frame played (each 1/60 s of advance), with the pose of that
  // frame when full_pose: what a viewer sees, for measuring it (shared/quality). Empty: none.
  // A copy of the matcher (a look-ahead) does not inherit it.
  using FrameListener = std::function<void(const Matcher&)>;
  void set_frame_listener(FrameListener listener) { frame_listener_.fn = std::move(listener); }

  int frame() const { return frame_; }
  const Vec3& root_position() const { return root_position_; }
  const Quat& root_rotation() const { return root_rotation_; }
  float root_yaw() const;
  // Current normalized feature of the frame playing (27).
  const float* current_feature() const { return db_->feature(frame_); }

  // Full pose (valid with full_pose): world transforms of every joint, joint 0 = root.
  const std::vector<Vec3>& world_positions() const { return world_positions_; }
  const std::vector<Quat>& world_rotations() const { return world_rotations_; }
  int searches() const { return searches_; }
  int transitions() const { return transitions_; }
  double search_seconds() const { return search_seconds_; }  // wall time spent in searches since reset
  bool has_trajectory() const { return has_trajectory_; }
  const MatcherConfig& config() const { return config_; }
  const Database& database() const { return *db_; }

  // Local <-> world for ground points relative to the current root.
  Vec3 to_local(const Vec3& world_point) const;
  Vec3 to_world(const Vec3& local_point) const;

 private:
  void update_pose();
  void step_root(float dt);         // integrates the playing frame's root velocities for dt
  void next_frame();                // one database frame on, with forced/automatic searches
  SearchResult search_with(const float* trajectory12);
  SearchResult finish_search(const SearchResult& best);  // keep playing (adjacent) or transition
  void inertialize_to(int frame);   // full path: offsets absorb the jump to `frame`
  void decay_offsets(float dt);

  const Database* db_;
  const SearchIndex* index_;
  MatcherConfig config_;
  int frame_ = 0;
  float frame_fraction_ = 0.0f;  // progress through the playing frame, in frames [0, 1)
  float search_timer_ = 0.0f;    // seconds since the last search
  Vec3 root_position_ = Vec3::Zero();
  Quat root_rotation_ = Quat::Identity();
  std::vector<float> trajectory_;
  bool has_trajectory_ = false;
  // Inertialization offsets per joint (Holden's decaying spring offsets); joint 1 carries the
  // hips translation, every joint >= 1 a rotation (scaled angle-axis). Full path only.
  std::vector<Vec3> offset_positions_, offset_velocities_;
  std::vector<Vec3> offset_rotations_, offset_angular_velocities_;
  std::vector<Vec3> local_positions_;
  std::vector<Quat> local_rotations_;
  std::vector<Vec3> world_positions_;
  std::vector<Quat> world_rotations_;
  int searches_ = 0, transitions_ = 0;
  double search_seconds_ = 0.0;
  struct ListenerSlot {  // not copied with the matcher
    FrameListener fn;
    ListenerSlot() = default;
    ListenerSlot(const ListenerSlot&) {}
    ListenerSlot& operator=(const ListenerSlot&) { return *this; }
  } frame_listener_;
};

}  // namespace mmrl
