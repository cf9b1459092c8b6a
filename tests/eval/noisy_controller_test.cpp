#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "native/eval/noisy_controller.h"
#include "toy_env.h"

using namespace mmrl;

namespace {

// The toy task with per-dim action scales, which the noise must follow.
struct ScaledToyEnv : test::ToyGoalEnv {
  using ToyGoalEnv::ToyGoalEnv;
  void action_affine(float* offset, float* scale) const override {
    for (int j = 0; j < action_size(); ++j) offset[j] = 0.0f, scale[j] = 0.5f + j;
  }
};

std::vector<float> act(const eval::Controller& c, tasks::BatchEnv& env, int n) {
  std::vector<float> obs(static_cast<size_t>(n) * env.observation_size(), 0.0f), a(static_cast<size_t>(n) * 12);
  c(env, obs.data(), n, a.data());
  return a;
}

}  // namespace

TEST_CASE("action noise follows each dim's scale and its seed", "[ppo][eval]") {
  const int n = 4000;
  ScaledToyEnv env(n);
  const eval::Controller constant = [](tasks::BatchEnv&, const float*, int rows, float* a) {
    for (int k = 0; k < rows * 12; ++k) a[k] = 1.0f;
  };
  CHECK(act(eval::with_action_noise(constant, 0.0f, 3), env, n) == act(constant, env, n));
  const std::vector<float> a = act(eval::with_action_noise(constant, 0.2f, 3), env, n);
  for (int j = 0; j < 12; ++j) {
    double mean = 0, var = 0;
    for (int i = 0; i < n; ++i) mean += a[i * 12 + j] / n;
    for (int i = 0; i < n; ++i) var += (a[i * 12 + j] - mean) * (a[i * 12 + j] - mean) / n;
    INFO("dim " << j);
    CHECK(mean == Approx(1.0).margin(0.05 * (0.5 + j)));
    CHECK(std::sqrt(var) == Approx(0.2 * (0.5 + j)).epsilon(0.05));
  }
  CHECK(act(eval::with_action_noise(constant, 0.2f, 3), env, n) == a);   // same seed, same noise
  CHECK(act(eval::with_action_noise(constant, 0.2f, 4), env, n) != a);   // another seed, other noise
  CHECK_THROWS_WITH(eval::with_action_noise(constant, -1.0f, 3), Catch::Contains("action noise"));
}
