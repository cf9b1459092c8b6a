#include <catch2/catch.hpp>

#include <cstring>
#include <random>

#include "shared/anim/rng.h"

using namespace mmrl;

// The native build's standard library is libstdc++: the portable normal must draw exactly what its
// std::normal_distribution<float> draws, so figures measured with it hold for this code (and for
// the wasm build, which runs the same portable code over another standard library).
TEST_CASE("rng::Normal draws what libstdc++'s normal_distribution<float> draws, bit for bit", "[anim][rng]") {
  for (uint64_t seed : {1ull, 7ull, 1000003ull}) {
    std::mt19937_64 a(seed), b(seed);
    rng::Normal mine;
    std::normal_distribution<float> theirs(0.0f, 1.0f);
    for (int i = 0; i < 100000; ++i) {
      const float x = mine(a), y = theirs(b);
      INFO("seed " << seed << " draw " << i);
      REQUIRE(std::memcmp(&x, &y, sizeof x) == 0);
    }
    CHECK(a() == b());  // and the engines are left in the same state
  }
}

TEST_CASE("rng draws: ranges and the same sequence for a seed", "[anim][rng]") {
  std::mt19937_64 g(3);
  for (int i = 0; i < 10000; ++i) {
    const float u = rng::uniform01(g);
    CHECK(u >= 0.0f);
    CHECK(u < 1.0f);
    const int k = rng::index(g, 7);
    CHECK(k >= 0);
    CHECK(k < 7);
    const double d = rng::uniform01_double(g);
    CHECK(d >= 0.0);
    CHECK(d < 1.0);
  }
  uint64_t s1 = 5, s2 = 5;
  CHECK(rng::splitmix64(s1) == rng::splitmix64(s2));
  CHECK(s1 == s2);
  CHECK(rng::splitmix64(s1) != rng::splitmix64(s2 += 1));
}
