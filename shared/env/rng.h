#pragma once
// Draws from mt19937_64 without <random> distributions: their output differs between
// standard libraries, and native and wasm builds must see the same episodes for a seed.
#include <cstdint>
#include <random>

namespace mmrl::rng {

// Uniform in [0, 1) with 24 bits (exactly representable as float).
inline float uniform01(std::mt19937_64& g) { return static_cast<float>(g() >> 40) * (1.0f / 16777216.0f); }
inline float uniform(std::mt19937_64& g, float lo, float hi) { return lo + (hi - lo) * uniform01(g); }
// Uniform integer in [0, n), n > 0 (modulo bias is negligible for database sizes).
inline int index(std::mt19937_64& g, int n) { return static_cast<int>(g() % static_cast<uint64_t>(n)); }

}  // namespace mmrl::rng
