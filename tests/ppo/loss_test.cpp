#include <catch2/catch.hpp>

#include <cmath>

#include "native/ppo/ppo_loss.h"

using namespace mmrl::ppo;

TEST_CASE("clipped surrogate matches a hand computation", "[ppo][loss]") {
  // ratios 1.5 (A>0: clipped to 1.2), 0.5 (A>0: unclipped lower value), 1.5 (A<0: unclipped), 0.9 (A<0: in range)
  const std::vector<float> ratios = {1.5f, 0.5f, 1.5f, 0.9f}, adv = {2.0f, 1.0f, -1.0f, -3.0f};
  std::vector<float> old_lp(4, -1.0f), new_lp(4);
  for (int i = 0; i < 4; ++i) new_lp[i] = old_lp[i] + std::log(ratios[i]);
  const auto t = clipped_surrogate(torch::tensor(new_lp), torch::tensor(old_lp), torch::tensor(adv), 0.2f);
  // per sample: max(-A r, -A clip(r)) = -2*1.2, -1*0.5, 1*1.5, 3*0.9
  const double expected = (-2.4 - 0.5 + 1.5 + 2.7) / 4;
  CHECK(t.loss.item<double>() == Approx(expected).epsilon(1e-5));
  CHECK(t.clip_fraction == Approx(0.75));  // |r-1| > 0.2 for three of four
  double kl = 0;
  for (float r : ratios) kl += (r - 1) - std::log(r);
  CHECK(t.approx_kl == Approx(kl / 4).epsilon(1e-5));
}

TEST_CASE("value loss, plain and clipped", "[ppo][loss]") {
  const auto v_new = torch::tensor(std::vector<float>{1.0f, 3.0f}), v_old = torch::tensor(std::vector<float>{0.0f, 3.0f});
  const auto ret = torch::tensor(std::vector<float>{2.0f, 2.0f});
  CHECK(value_loss(v_new, v_old, ret, 0.2f, false).item<double>() == Approx(0.5 * (1 + 1) / 2));
  // clipped: sample 0 -> v_clip = 0.2, (0.2-2)^2 = 3.24 > 1; sample 1 -> unchanged 1
  CHECK(value_loss(v_new, v_old, ret, 0.2f, true).item<double>() == Approx(0.5 * (3.24 + 1) / 2).epsilon(1e-5));
}

TEST_CASE("Gaussian log-prob and entropy match the closed forms", "[ppo][loss]") {
  const auto log_std = torch::tensor(std::vector<float>{0.0f, std::log(2.0f)});
  const auto mean = torch::tensor(std::vector<float>{0.0f, 1.0f}).unsqueeze(0);
  const auto a = torch::tensor(std::vector<float>{1.0f, 3.0f}).unsqueeze(0);
  const double c = 0.5 * std::log(2 * M_PI);
  CHECK(gaussian_log_prob(a, mean, log_std).item<double>() == Approx((-0.5 - c) + (-0.5 - std::log(2.0) - c)));
  CHECK(gaussian_entropy(log_std).item<double>() == Approx(2 * 0.5 * std::log(2 * M_PI * M_E) + std::log(2.0)));
}

TEST_CASE("cloning loss is the squared error summed over dims, averaged over rows", "[ppo][loss]") {
  const auto mean = torch::tensor(std::vector<float>{0.0f, 1.0f, 2.0f, 2.0f}).view({2, 2});
  const auto labels = torch::tensor(std::vector<float>{1.0f, 3.0f, 2.0f, 5.0f}).view({2, 2});
  CHECK(cloning_loss(mean, labels).item<double>() == Approx(((1.0 + 4.0) + (0.0 + 9.0)) / 2));
}
