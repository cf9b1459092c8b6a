#include "native/eval/noisy_controller.h"

#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <vector>

#include "shared/anim/rng.h"

namespace mmrl::eval {

Controller with_action_noise(Controller inner, float noise, uint64_t seed) {
  if (!(noise >= 0.0f) || !std::isfinite(noise)) throw std::invalid_argument("action noise must be a finite value >= 0");
  if (noise == 0.0f) return inner;
  auto rng = std::make_shared<std::mt19937_64>(seed);
  return [inner = std::move(inner), noise, rng](BatchEnv& batch, const float* obs, int n, float* actions) {
    inner(batch, obs, n, actions);
    const int A = BatchEnv::action_size();
    std::vector<float> offset(A), scale(A);
    batch.action_affine(offset.data(), scale.data());
    mmrl::rng::Normal normal;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < A; ++j) actions[i * A + j] += noise * scale[j] * normal(*rng);
  };
}

}  // namespace mmrl::eval
