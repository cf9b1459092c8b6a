#pragma once
// What the trainer steps: n environments at once, restarted from a seed at the start of every
// iteration. Restarting makes a checkpoint (taken between iterations) hold the whole state, so a
// resumed run continues exactly. Tasks adapt VecEnv (task_env.h); tests can plug in toy tasks.
#include <cstdint>
#include <memory>
#include <string>

#include "shared/env/env.h"

namespace mmrl::tasks {

class BatchEnv {
 public:
  virtual ~BatchEnv() = default;
  virtual int size() const = 0;
  virtual int observation_size() const = 0;
  static constexpr int action_size() { return ActionLayout::kSize; }
  virtual std::string name() const = 0;
  virtual std::string observation_layout_json() const = 0;
  virtual float step_seconds() const { return 0.2f; }  // simulated time of one step
  // The i-th env when the batch is made of mmrl Envs (controllers like the baseline read it).
  virtual Env* env(int /*i*/) { return nullptr; }

  // Every env starts a new episode; the same seed gives the same episodes.
  virtual void reset(uint64_t seed, float* obs) = 0;             // size() * observation_size()
  // Finished envs restart on their own; obs is then the new episode's first observation.
  virtual void step(const float* actions, float* obs, StepInfo* infos) = 0;

  // The Gaussian policy acts in a unit-scaled space u; the env receives offset + scale * u.
  // The trajectory features span very different normalized ranges (directions reach about -9..+2),
  // so exploring with one std around 0 would barely turn the character. The mapping is folded into
  // the exported network, so the ONNX policy still outputs the 12 normalized trajectory numbers.
  virtual void action_affine(float* offset, float* scale) const {
    for (int j = 0; j < action_size(); ++j) offset[j] = 0.0f, scale[j] = 1.0f;
  }

  // Curriculum (obstacle task): level shown in logs, and told each iteration's success ratio.
  virtual int level() const { return 0; }
  virtual void set_level(int) {}
  virtual void end_iteration(double /*success_ratio*/) {}
};

}  // namespace mmrl::tasks
