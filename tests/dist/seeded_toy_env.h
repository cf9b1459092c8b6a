#pragma once
// The toy goal task (tests/toy_env.h) seeded the way the real batches are (env i: its own rng,
// seed + i, as VecEnv), so a batch of 2E envs and two batches of E envs seeded at seed and
// seed + E play the same episodes; with a curriculum: goals farther away at higher levels, the
// level going up after an iteration with more than 40% successes (as the obstacle task's).
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "native/tasks/batch_env.h"

namespace mmrl::test {

class SeededToyEnv : public tasks::BatchEnv {
 public:
  explicit SeededToyEnv(int n, int max_steps = 40) : n_(n), max_steps_(max_steps), state_(n), rngs_(n) {}
  int size() const override { return n_; }
  int observation_size() const override { return 4; }
  std::string name() const override { return "seeded-toy"; }
  std::string observation_layout_json() const override { return "{\"toy\":[\"goal_x\",\"goal_z\",\"level\",\"t\"]}"; }

  void reset(uint64_t seed, float* obs) override {
    for (int i = 0; i < n_; ++i) rngs_[i].seed(seed + i), start(i), observe(i, obs);
  }
  void step(const float* actions, float* obs, StepInfo* infos) override {
    for (int i = 0; i < n_; ++i) {
      State& s = state_[i];
      const float* a = actions + i * action_size();
      s.gx -= std::clamp(a[0], -1.0f, 1.0f) * 0.4f;
      s.gz -= std::clamp(a[1], -1.0f, 1.0f) * 0.4f;
      s.t += 1;
      const float dist = std::hypot(s.gx, s.gz);
      StepInfo info;
      info.success = dist < 0.5f;
      info.reward = std::exp(-dist) + (info.success ? 10.0f : 0.0f);
      info.timeout = !info.success && s.t >= max_steps_;
      info.done = info.success || info.timeout;
      infos[i] = info;
      if (info.done) start(i);
      observe(i, obs);
    }
  }
  int level() const override { return level_; }
  void set_level(int level) override { level_ = level; }
  void end_iteration(double success_ratio) override {
    if (success_ratio > 0.4 && level_ < 10) ++level_;
  }

 private:
  struct State { float gx = 0, gz = 0; int t = 0; };
  void start(int i) {
    const float reach = 2.0f + 0.2f * level_;
    std::uniform_real_distribution<float> u(-reach, reach);
    State& s = state_[i];
    do { s.gx = u(rngs_[i]), s.gz = u(rngs_[i]); } while (std::hypot(s.gx, s.gz) < 1.0f);
    s.t = 0;
  }
  void observe(int i, float* obs) const {
    const State& s = state_[i];
    float* o = obs + i * 4;
    o[0] = s.gx * 0.2f + 3.0f;
    o[1] = s.gz * 0.2f;
    o[2] = 0.1f * level_;
    o[3] = s.t / static_cast<float>(max_steps_);
  }
  int n_, max_steps_, level_ = 0;
  std::vector<State> state_;
  std::vector<std::mt19937_64> rngs_;
};

}  // namespace mmrl::test
