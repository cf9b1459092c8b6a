// Occupancy grid: gather the obstacles near the sensor once, then cover cell by cell.
#include "shared/env/sensor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mmrl {

void validate(const SensorConfig& c) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("SensorConfig: " + what); };
  if (c.cells < 1 || c.cells > 64) fail("cells must be in 1..64");
  if (!(c.cell_size > 0.0f) || !std::isfinite(c.cell_size)) fail("cell_size must be > 0");
  if (!std::isfinite(c.forward_offset)) fail("forward_offset must be finite");
  if (c.subsamples < 1 || c.subsamples > 16) fail("subsamples must be in 1..16");
  if (c.lookahead.size() > 8) fail("at most 8 lookahead planes");
  for (float t : c.lookahead)
    if (!(t > 0.0f) || !(t <= 5.0f)) fail("lookahead times must be in (0, 5] s");
}

Vec2 sensor_cell_center(const SensorConfig& c, int row, int col) {
  const float mid = 0.5f * static_cast<float>(c.cells - 1);
  return Vec2((col - mid) * c.cell_size, (row - mid) * c.cell_size + c.forward_offset);
}

void sense_occupancy(const SensorConfig& c, const ObstacleHash& hash, const Vec2& root, const Vec2& forward,
                     const Vec2& left, float* out, std::vector<int>& near) {
  const std::vector<Obstacle>& obs = hash.obstacles();
  auto to_world = [&](const Vec2& local) { return root + left * local.x() + forward * local.y(); };
  const float half_grid = 0.5f * c.cells * c.cell_size;
  hash.query_disc(to_world(Vec2(0.0f, c.forward_offset)), half_grid * std::sqrt(2.0f), near);

  const float cell_reach = 0.5f * c.cell_size * std::sqrt(2.0f);  // centre to corner
  const int s = c.subsamples;
  const float weight = 1.0f / static_cast<float>(s * s);
  for (int row = 0; row < c.cells; ++row)
    for (int col = 0; col < c.cells; ++col) {
      const Vec2 centre = to_world(sensor_cell_center(c, row, col));
      // Obstacles that can touch this cell; most cells have none and cost nothing more.
      int touching[16];
      int n = 0;
      bool full = false;
      for (int i : near) {
        const float d = (obs[i].position - centre).norm();
        if (d < obs[i].radius + cell_reach) {
          if (d + cell_reach <= obs[i].radius) full = true;  // the whole cell is inside
          if (n < 16) touching[n++] = i;
        }
      }
      float value = 0.0f;
      if (full) {
        value = 1.0f;
      } else if (n > 0) {
        int inside = 0;
        for (int a = 0; a < s; ++a)
          for (int b = 0; b < s; ++b) {
            // Subsample centres of an s x s split of the cell, in the root frame.
            const float u = ((b + 0.5f) / s - 0.5f) * c.cell_size, v = ((a + 0.5f) / s - 0.5f) * c.cell_size;
            const Vec2 p = centre + left * u + forward * v;
            for (int k = 0; k < n; ++k) {
              const Obstacle& o = obs[touching[k]];
              if ((o.position - p).squaredNorm() < o.radius * o.radius) {
                ++inside;
                break;
              }
            }
          }
        value = inside * weight;
      }
      out[row * c.cells + col] = value;
    }
}

}  // namespace mmrl
