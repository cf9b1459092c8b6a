#pragma once
// RL environments over the matcher. One RL step: query = [c now, action t], search,
// jump to the best frame, play `step_seconds` with the matcher's fast path.
// Observation and action layouts are described by ObservationLayout (written into ONNX metadata).
//
// Layouts (every value in the character root's local frame: +Z forward, +X left, metres):
//   action a (12, ActionLayout) = the trajectory part t of the 27-d query, in the database's
//     normalized feature space (raw - feature_mean[d]) / feature_scale[d], d = 15..26:
//       a[0..5]  = feature::kTrajPos: future root positions (x,z) at +20, +40, +60 frames
//                  ordered x20, z20, x40, z40, x60, z60;
//       a[6..11] = feature::kTrajDir: future root facing (x,z) at the same frames, same order.
//     NaN/inf actions are rejected (not searched); other values are clamped to the
//     database's normalized range (feature_min/max).
//   observation s = {c, g} (plane task, PlaneEnv):
//       s[0..14]  = c: normalized feature dims 0..14 of the frame now playing
//                   (left/right foot position, left/right foot velocity, hip velocity; 3 each);
//       s[15..16] = g: goal (x,z) in the root frame, metres * goal_obs_scale.
//   Other tasks append their own slices; ObservationLayout::to_json is the reference.
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "shared/matcher/matcher.h"

namespace mmrl {

struct StepInfo {
  float reward = 0.0f;
  bool done = false;
  bool success = false;
  bool timeout = false;
  bool collision = false;
  int hits = 0;             // obstacle task: trajectory points inside obstacles
  bool action_invalid = false;  // NaN/inf action rejected (not searched)
};

// Named slices of the observation vector, in order.
struct ObservationLayout {
  struct Slice { std::string name; int begin, size; std::string description; };
  std::vector<Slice> slices;
  // Numbers a consumer needs to rebuild the observation (e.g. goal_obs_scale); written as "params".
  std::vector<std::pair<std::string, double>> params;
  int size() const { return slices.empty() ? 0 : slices.back().begin + slices.back().size; }
  const Slice* find(const std::string& name) const;  // nullptr if the layout has no slice of that name
  std::string to_json() const;
};

struct ActionLayout {  // the 12 trajectory dims of the feature, normalized
  static constexpr int kSize = 12;
  static std::string to_json();
  // Same, plus the database's mean/scale/min/max of the 12 dims (to denormalize) and its id.
  static std::string to_json(const Database& db);
};

// Interface shared by the plane and obstacle tasks, so VecEnv, trainer and wasm treat them alike.
class Env {
 public:
  virtual ~Env() = default;
  virtual const ObservationLayout& observation_layout() const = 0;
  int observation_size() const { return observation_layout().size(); }
  static constexpr int action_size() { return ActionLayout::kSize; }

  virtual void reset(std::mt19937_64& rng) = 0;
  virtual void observe(float* obs) const = 0;

  // One RL step in three parts, so that the batched trainer (one search for all envs) and the page
  // (which plays a step over several render frames) run exactly the step the single env runs:
  //   begin_step: sanitize the action and build the query [c now, t]. False (info.action_invalid)
  //     when the action is rejected: nothing is searched, start_step gets a default SearchResult
  //     and the frame playing keeps playing;
  //   start_step: transition to the searched frame;
  //   play_frame: plays one database frame of the step, the world moving with it. True when the
  //     step is over (its last frame, or an event that ends it early, like a collision); info then
  //     holds the reward and how the episode ends, if it does.
  virtual bool begin_step(const float* action, float* query27, StepInfo& info) = 0;
  virtual void start_step(const SearchResult& result, StepInfo& info) = 0;
  virtual bool play_frame(StepInfo& info) = 0;
  // start_step, then play_frame until the step is over.
  void end_step(const SearchResult& result, StepInfo& info);
  // All three, searching with search_index() (brute force when there is none).
  StepInfo step(const float* action);

  virtual Matcher& matcher() = 0;
  virtual const Matcher& matcher() const = 0;
  virtual std::string name() const = 0;

  // Additive hooks with defaults, so every task need not implement them.
  virtual const SearchIndex* search_index() const { return nullptr; }  // used by step()
  virtual bool target(Vec3& /*world*/) const { return false; }        // world goal, if the task has one
  virtual float step_seconds() const { return 0.2f; }                  // seconds played per RL step
};

}  // namespace mmrl
