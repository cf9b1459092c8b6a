#pragma once
// Moving numbers across the JS boundary: JS arrays/typed arrays in (copied, length-checked),
// typed arrays out either as views into wasm memory (no copy) or as owned copies.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <emscripten/val.h>

namespace mmrl::wasm {

using emscripten::val;

// Copies a JS Array / typed array of numbers; throws unless it has `expected` entries (-1: any).
inline std::vector<float> floats_from_js(const val& v, int expected, const char* what) {
  if (v.isUndefined() || v.isNull() || v["length"].isUndefined())
    throw std::invalid_argument(std::string(what) + ": expected an array of numbers");
  const int n = v["length"].as<int>();
  if (expected >= 0 && n != expected)
    throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(expected) + " numbers, got " +
                                std::to_string(n));
  return emscripten::convertJSArrayToNumberVector<float>(v);
}

inline std::vector<uint8_t> bytes_from_js(const val& v) {
  if (v.isUndefined() || v.isNull() || v["length"].isUndefined()) throw std::invalid_argument("expected a Uint8Array of bytes");
  std::vector<uint8_t> out(v["length"].as<size_t>());
  val view{emscripten::typed_memory_view(out.size(), out.data())};
  view.call<void>("set", v);
  return out;
}

// A view into wasm memory: valid until memory grows (the next call that may allocate).
template <class T>
val view_of(const T* data, size_t n) {
  return val(emscripten::typed_memory_view(n, data));
}

// An owned copy (safe to keep).
inline val float32_copy(const float* data, size_t n) {
  return val::global("Float32Array").new_(emscripten::typed_memory_view(n, data));
}
inline val int32_copy(const int32_t* data, size_t n) {
  return val::global("Int32Array").new_(emscripten::typed_memory_view(n, data));
}
inline val uint8_copy(const uint8_t* data, size_t n) {
  return val::global("Uint8Array").new_(emscripten::typed_memory_view(n, data));
}

// JS numbers carry integers exactly up to 2^53: seeds are checked, not silently truncated.
inline uint64_t seed_from_js(double seed) {
  if (!(seed >= 0.0) || seed > 9007199254740991.0 || seed != static_cast<double>(static_cast<uint64_t>(seed)))
    throw std::invalid_argument("seed must be a non-negative integer");
  return static_cast<uint64_t>(seed);
}

}  // namespace mmrl::wasm
