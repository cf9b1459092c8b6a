#pragma once
// RL environments over the matcher. One RL step: query = [c now, action t], search,
// jump to the best frame, play `step_seconds` with the matcher's fast path.
// Observation and action layouts are described by ObservationLayout (written into ONNX metadata).
#include <cstdint>
#include <random>
#include <string>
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
  int size() const { return slices.empty() ? 0 : slices.back().begin + slices.back().size; }
  std::string to_json() const;
};

struct ActionLayout {  // the 12 trajectory dims of the feature, normalized
  static constexpr int kSize = 12;
  static std::string to_json();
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

  // Split step for batching: sanitize + build the query; then finish with the searched frame.
  // Returns false (and fills info.action_invalid) when the action is rejected.
  virtual bool begin_step(const float* action, float* query27, StepInfo& info) = 0;
  virtual void end_step(const SearchResult& result, StepInfo& info) = 0;
  // Convenience: single-env step using the matcher's own index.
  StepInfo step(const float* action);

  virtual Matcher& matcher() = 0;
  virtual const Matcher& matcher() const = 0;
  virtual std::string name() const = 0;
};

}  // namespace mmrl
