#pragma once
// Portable random numbers. std::mt19937_64 is specified bit-exactly, the std:: distributions are
// not (libstdc++ and Emscripten's libc++ draw differently), and native and wasm builds must see the
// same episodes, motion and benchmark queries for a seed. So every draw in the core goes through here.
#include <cmath>
#include <cstdint>
#include <random>

namespace mmrl::rng {

// Uniform in [0, 1) with 24 bits (exactly representable as float).
inline float uniform01(std::mt19937_64& g) { return static_cast<float>(g() >> 40) * (1.0f / 16777216.0f); }
inline float uniform(std::mt19937_64& g, float lo, float hi) { return lo + (hi - lo) * uniform01(g); }
// Uniform in [0, 1) with 53 bits.
inline double uniform01_double(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * (1.0 / 9007199254740992.0); }
// Uniform integer in [0, n), n > 0 (modulo bias is negligible for database sizes).
inline int index(std::mt19937_64& g, int n) { return static_cast<int>(g() % static_cast<uint64_t>(n)); }
// Standard normal draws, exactly as libstdc++'s std::normal_distribution<float> makes them from
// mt19937_64 (Marsaglia's polar method over generate_canonical<float> uniforms, pairs with the
// second one saved), written out so that Emscripten's libc++ draws the same numbers, and the
// figures measured natively with std::normal_distribution stay the figures of this code.
class Normal {
 public:
  float operator()(std::mt19937_64& g) {
    if (saved_) {
      saved_ = false;
      return value_;
    }
    float x, y, r2;
    do {
      x = static_cast<float>(2.0f * canonical(g) - 1.0);
      y = static_cast<float>(2.0f * canonical(g) - 1.0);
      r2 = x * x + y * y;
    } while (r2 > 1.0 || r2 == 0.0);
    const float mult = std::sqrt(-2 * std::log(r2) / r2);
    value_ = x * mult;
    saved_ = true;
    return y * mult;
  }

 private:
  static float canonical(std::mt19937_64& g) {  // [0, 1)
    const float u = static_cast<float>(g()) / 18446744073709551616.0f;
    return u >= 1.0f ? std::nextafter(1.0f, 0.0f) : u;
  }
  bool saved_ = false;
  float value_ = 0.0f;
};

// SplitMix64: one 64-bit hash step of a counter (seeds derived from seeds).
inline uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// The synthesizer's draws, in doubles.
struct Stream {
  std::mt19937_64 engine;
  explicit Stream(uint64_t seed) : engine(seed) {}
  double uniform() { return uniform01_double(engine); }  // [0,1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int integer(int lo, int hi) { return lo + static_cast<int>(uniform() * (hi - lo + 1)); }  // [lo,hi]
  bool chance(double p) { return uniform() < p; }
  double sign() { return chance(0.5) ? 1.0 : -1.0; }
};

}  // namespace mmrl::rng
