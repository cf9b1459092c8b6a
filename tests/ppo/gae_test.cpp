#include <catch2/catch.hpp>

#include "native/ppo/gae.h"

using mmrl::ppo::compute_gae;

TEST_CASE("GAE matches a hand computation with an episode end", "[ppo][gae]") {
  // One env, three steps; the episode ends after step 1, step 2 starts a new one and is cut
  // by the rollout's end (bootstrapped from last value 4).
  const float rewards[] = {1, 2, 3}, values[] = {0.5f, 1.0f, 2.0f}, dones[] = {0, 1, 0}, last[] = {4};
  const float g = 0.9f, l = 0.8f;
  float adv[3], ret[3];
  compute_gae(rewards, values, dones, last, 3, 1, g, l, adv, ret);
  const float d2 = 3 + g * 4 - 2.0f;     // 4.6
  const float d1 = 2 - 1.0f;             // terminal: no bootstrap, no carry
  const float d0 = 1 + g * 1.0f - 0.5f;  // 1.4
  CHECK(adv[2] == Approx(d2));
  CHECK(adv[1] == Approx(d1));
  CHECK(adv[0] == Approx(d0 + g * l * d1));
  for (int t = 0; t < 3; ++t) CHECK(ret[t] == Approx(adv[t] + values[t]));
}

TEST_CASE("GAE keeps envs apart in a time-major batch", "[ppo][gae]") {
  // Two envs, two steps: index t*2+i. Env 0 ends at t=0; env 1 never ends.
  const float rewards[] = {1, 0, 0, 1}, values[] = {0, 0, 0, 0}, dones[] = {1, 0, 0, 0}, last[] = {10, 10};
  float adv[4], ret[4];
  compute_gae(rewards, values, dones, last, 2, 2, 1.0f, 1.0f, adv, ret);
  CHECK(adv[0] == Approx(1));       // env 0, t=0: terminal
  CHECK(adv[2] == Approx(10));      // env 0, t=1: new episode, bootstrapped
  CHECK(adv[3] == Approx(1 + 10));  // env 1, t=1
  CHECK(adv[1] == Approx(0 + 11));  // env 1, t=0: carries the next advantage (gamma=lambda=1)
}
