#pragma once
// Portable random numbers: std::mt19937_64 is specified bit-exactly, std:: distributions are not,
// so the same seed gives the same motion natively and under Emscripten.
#include <cstdint>
#include <random>

namespace mmrl::synth {

struct Rng {
  std::mt19937_64 engine;
  explicit Rng(uint64_t seed) : engine(seed) {}

  double uniform() { return static_cast<double>(engine() >> 11) * (1.0 / 9007199254740992.0); }  // [0,1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int integer(int lo, int hi) { return lo + static_cast<int>(uniform() * (hi - lo + 1)); }  // [lo,hi]
  bool chance(double p) { return uniform() < p; }
  double sign() { return chance(0.5) ? 1.0 : -1.0; }
};

}  // namespace mmrl::synth
