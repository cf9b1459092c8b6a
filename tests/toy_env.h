#pragma once
// A point-mass stand-in for the plane task, so trainer tests run without a motion database:
// the agent moves by its first two action dims (clamped, 1 m/s max) towards a random goal.
// Same reward shape as the plane task: exp(-distance) per step, bonus and end inside 0.5 m.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "native/tasks/batch_env.h"

namespace mmrl::test {

class ToyGoalEnv : public tasks::BatchEnv {
 public:
  explicit ToyGoalEnv(int n, int max_steps = 40) : n_(n), max_steps_(max_steps), state_(n) {}
  int size() const override { return n_; }
  int observation_size() const override { return 4; }
  std::string name() const override { return "toy"; }
  std::string observation_layout_json() const override { return "{\"toy\":[\"goal_x\",\"goal_z\",\"bias\",\"t\"]}"; }
  float step_seconds() const override { return 0.2f; }

  void reset(uint64_t seed, float* obs) override {
    rng_.seed(seed);
    for (int i = 0; i < n_; ++i) start(i), observe(i, obs);
  }
  void step(const float* actions, float* obs, StepInfo* infos) override {
    for (int i = 0; i < n_; ++i) {
      State& s = state_[i];
      const float* a = actions + i * action_size();
      const float vx = std::clamp(a[0], -1.0f, 1.0f), vz = std::clamp(a[1], -1.0f, 1.0f);
      s.gx -= vx * 0.2f * 2.0f;
      s.gz -= vz * 0.2f * 2.0f;
      s.t += 1;
      const float dist = std::hypot(s.gx, s.gz);
      StepInfo info;
      info.reward = std::exp(-dist);
      info.success = dist < 0.5f;
      info.timeout = !info.success && s.t >= max_steps_;
      info.done = info.success || info.timeout;
      if (info.success) info.reward += 10.0f;
      infos[i] = info;
      if (info.done) start(i);
      observe(i, obs);
    }
  }

 private:
  struct State { float gx = 0, gz = 0; int t = 0; };
  void start(int i) {
    std::uniform_real_distribution<float> u(-2.5f, 2.5f);
    State& s = state_[i];
    do { s.gx = u(rng_), s.gz = u(rng_); } while (std::hypot(s.gx, s.gz) < 1.0f);
    s.t = 0;
  }
  void observe(int i, float* obs) const {
    const State& s = state_[i];
    float* o = obs + i * 4;
    o[0] = s.gx * 0.2f + 3.0f;  // offset and scale: the normalizer has something to undo
    o[1] = s.gz * 0.2f;
    o[2] = 1.0f;
    o[3] = s.t / static_cast<float>(max_steps_);
  }
  int n_, max_steps_;
  std::vector<State> state_;
  std::mt19937_64 rng_;
};

}  // namespace mmrl::test
