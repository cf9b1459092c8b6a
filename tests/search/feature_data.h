#pragma once
// Hand-built feature databases for search tests and benchmarks (features + searchable flags only).
#include <cmath>
#include <random>

#include "shared/search/search_benchmark.h"

#include "shared/db/database.h"

namespace mmrl::test {

enum class FeatureKind { Uniform, Clustered, MotionLike, Locomotion };

// Locomotion-like: a few latent variables per clip (speed, turn rate, gait phase) drive all 27
// dims the way they do in mocap (feet follow the phase, trajectory follows speed and turning), so
// the features lie near a low-dimensional manifold and c and t are correlated.
inline void locomotion_features(Database& db, std::mt19937_64& rng) {
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  const float dt = 1.0f / 60.0f;
  int f = 0;
  while (f < db.frames) {
    int len = std::min(db.frames - f, 600 + static_cast<int>(rng() % 1200));
    db.range_starts.push_back(f);
    db.range_stops.push_back(f + len);
    // Piecewise targets for speed/turn, followed smoothly: a take of walking, turning, stopping.
    std::vector<float> speed(len + 61), turn(len + 61), phase(len + 61);
    float s = 1.5f * uni(rng), w = 0.0f, ts = s, tw = 0.0f, ph = 6.283f * uni(rng);
    for (int i = 0; i < len + 61; ++i) {
      if (rng() % 90 == 0) ts = uni(rng) < 0.15f ? 0.0f : 0.3f + 3.0f * uni(rng);
      if (rng() % 70 == 0) tw = uni(rng) < 0.4f ? 0.0f : 3.0f * (uni(rng) - 0.5f);
      s += (ts - s) * 0.05f;
      w += (tw - w) * 0.05f;
      ph += dt * 6.283f * (0.8f + 0.6f * s);
      speed[i] = s, turn[i] = w, phase[i] = ph;
    }
    for (int i = 0; i < len; ++i) {
      float* x = &db.features[static_cast<size_t>(f + i) * feature::kDims];
      float a = 0.1f + 0.25f * std::min(speed[i], 2.0f);  // stride amplitude
      float c = std::cos(phase[i]), sn = std::sin(phase[i]);
      float wv = 6.283f * (0.8f + 0.6f * speed[i]);
      x[0] = 0.1f + 0.02f * turn[i], x[1] = 0.1f + 0.05f * std::max(0.0f, sn), x[2] = a * c;
      x[3] = -0.1f + 0.02f * turn[i], x[4] = 0.1f + 0.05f * std::max(0.0f, -sn), x[5] = -a * c;
      x[6] = 0.3f * turn[i], x[7] = 0.05f * wv * c, x[8] = speed[i] - a * wv * sn;
      x[9] = 0.3f * turn[i], x[10] = -0.05f * wv * c, x[11] = speed[i] + a * wv * sn;
      x[12] = 0.5f * speed[i] * turn[i], x[13] = 0.1f * c * speed[i], x[14] = speed[i];
      // Integrate the future root path in the current root frame.
      float px = 0, pz = 0, yaw = 0;
      for (int k = 1, slot = 0; k <= 60; ++k) {
        yaw += turn[i + k] * dt;
        px += std::sin(yaw) * speed[i + k] * dt;
        pz += std::cos(yaw) * speed[i + k] * dt;
        if (k % 20 == 0) {
          x[15 + 2 * slot] = px, x[16 + 2 * slot] = pz;
          x[21 + 2 * slot] = std::sin(yaw), x[22 + 2 * slot] = std::cos(yaw);
          ++slot;
        }
      }
      if (i >= len - 60) db.searchable[f + i] = 0;
    }
    f += len;
  }
  db.clip_names.resize(db.range_starts.size(), "clip");
  // Normalize per block like the database does (so every block weighs the same).
  for (const auto& b : feature::kBlocks) {
    double sq = 0;
    size_t n = static_cast<size_t>(db.frames) * b.dims;
    float mean[feature::kDims];
    for (int d = b.begin; d < b.begin + b.dims; ++d) {
      double m = 0;
      for (int g = 0; g < db.frames; ++g) m += db.features[g * feature::kDims + d];
      mean[d] = static_cast<float>(m / db.frames);
    }
    for (int g = 0; g < db.frames; ++g)
      for (int d = b.begin; d < b.begin + b.dims; ++d) {
        double t = db.features[g * feature::kDims + d] - mean[d];
        sq += t * t;
      }
    float scale = static_cast<float>(std::sqrt(sq / n)) + 1e-6f;
    for (int g = 0; g < db.frames; ++g)
      for (int d = b.begin; d < b.begin + b.dims; ++d)
        db.features[g * feature::kDims + d] = (db.features[g * feature::kDims + d] - mean[d]) / scale;
  }
}

// Motion-like: clips of 5-10 s whose dims are smooth sums of sinusoids (frames near in time are
// near in feature space, as in mocap); the last 60 frames of a clip are not searchable, plus a
// few random gaps.
inline Database feature_database(int frames, FeatureKind kind, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  Database db;
  db.frames = frames;
  db.features.resize(static_cast<size_t>(frames) * feature::kDims);
  db.searchable.assign(frames, 1);
  if (kind == FeatureKind::Uniform) {
    for (auto& v : db.features) v = normal(rng);
  } else if (kind == FeatureKind::Clustered) {
    std::vector<float> centers(24 * feature::kDims);
    for (auto& v : centers) v = 2.0f * normal(rng);
    for (int f = 0; f < frames; ++f) {
      int c = static_cast<int>(rng() % 24);
      for (int d = 0; d < feature::kDims; ++d)
        db.features[f * feature::kDims + d] = centers[c * feature::kDims + d] + 0.15f * normal(rng);
    }
  } else if (kind == FeatureKind::Locomotion) {
    locomotion_features(db, rng);
  } else {
    int f = 0;
    while (f < frames) {
      int len = std::min(frames - f, 300 + static_cast<int>(rng() % 300));
      db.range_starts.push_back(f);
      db.range_stops.push_back(f + len);
      float amp[feature::kDims][3], freq[feature::kDims][3], phase[feature::kDims][3], base[feature::kDims];
      for (int d = 0; d < feature::kDims; ++d) {
        base[d] = 0.7f * normal(rng);
        for (int k = 0; k < 3; ++k)
          amp[d][k] = 0.6f * uni(rng), freq[d][k] = 0.5f + 2.0f * uni(rng), phase[d][k] = 6.283f * uni(rng);
      }
      for (int i = 0; i < len; ++i) {
        float t = i / 60.0f;
        for (int d = 0; d < feature::kDims; ++d) {
          float v = base[d];
          for (int k = 0; k < 3; ++k) v += amp[d][k] * std::sin(6.283f * freq[d][k] * t + phase[d][k]);
          db.features[static_cast<size_t>(f + i) * feature::kDims + d] = v;
        }
        if (i >= len - 60) db.searchable[f + i] = 0;
      }
      f += len;
    }
    db.clip_names.resize(db.range_starts.size(), "clip");
  }
  for (int f = 0; f < frames; ++f)
    if (rng() % 50 == 0) db.searchable[f] = 0;
  return db;
}

}  // namespace mmrl::test
