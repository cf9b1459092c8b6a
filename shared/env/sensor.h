#pragma once
// The obstacle sensor o: a local occupancy grid around the character, in its root frame.
//
// cells x cells square cells of cell_size metres. Cell (row, col) is sensor[row * cells + col]:
// its centre in the root frame is
//   x (left)    = (col - (cells - 1) / 2) * cell_size
//   z (forward) = (row - (cells - 1) / 2) * cell_size + forward_offset
// so row 0 is the back row, the last row the front one, col 0 the right-most column.
// Value = fraction of the cell inside obstacles, estimated on subsamples x subsamples points
// (1 = binary occupancy of the cell centre). Default 9 x 9 cells of 0.5 m (4.5 m square)
// shifted 1 m forward (the character looks where it goes), 3 x 3 subsamples.
// With `velocity` (default off) two more planes follow the occupancy plane: sensor[n + i] and
// sensor[2n + i] (n = cells * cells) are the obstacle velocity in the root frame, x (left) and
// z (forward), m/s * velocity_scale, averaged over the cell's subsamples (a subsample outside
// every obstacle counts 0, so the planes are occupancy-weighted; the first covering obstacle
// of a subsample gives its velocity). Meant for moving obstacles: one occupancy snapshot cannot
// tell a disc drifting into the path from one drifting away.
#include <vector>

#include "shared/env/obstacle_hash.h"

namespace mmrl {

struct SensorConfig {
  int cells = 9;
  float cell_size = 0.5f;
  float forward_offset = 1.0f;
  int subsamples = 3;
  bool velocity = false;       // add the two obstacle-velocity planes (off: the 81-value layout; measured no gain)
  float velocity_scale = 1.0f; // m/s -> observation
  // s: predicted occupancy planes. The look-ahead planner needs ~2 s of foresight (and fails when it
  // assumes the obstacles stand still), so the policy is shown where the discs will be.
  std::vector<float> lookahead = {0.5f, 1.0f, 1.5f};
  // > 0: after the planes, the `nearest` discs closest to the character (by edge distance), nearest
  // first, kNearestValues each: centre x (left), z (forward) in the root frame (m), velocity x, z in
  // the root frame (m/s), radius (m); missing discs are all zeros. The grid's 0.5 m cells blur what the
  // look-ahead planner decides on (exact edges and speeds); giving them exactly did not lower the
  // student's cloning loss (docs/OBSTACLES.md), so it is off.
  int nearest = 0;
  static constexpr int kNearestValues = 5;
  int now_planes() const { return velocity ? 3 : 1; }
  int planes() const { return now_planes() + static_cast<int>(lookahead.size()); }
  int grid_size() const { return cells * cells * planes(); }
  int size() const { return grid_size() + nearest * kNearestValues; }
};

void validate(const SensorConfig& c);  // throws std::invalid_argument with the reason

// Local cell-centre offset (x, z) of cell (row, col).
Vec2 sensor_cell_center(const SensorConfig& c, int row, int col);

// Fills out[cells * cells * now_planes()] for a character at world ground position `root` (x, z) whose local +Z
// points along world `forward` (unit, x z) and local +X along world `left`.
// `scratch` avoids an allocation per call.
void sense_obstacles(const SensorConfig& c, const ObstacleHash& hash, const Vec2& root, const Vec2& forward,
                     const Vec2& left, float* out, std::vector<int>& scratch);
// The occupancy plane alone (cells * cells values), whatever c.velocity says: the predicted planes.
void sense_occupancy(const SensorConfig& c, const ObstacleHash& hash, const Vec2& root, const Vec2& forward,
                     const Vec2& left, float* out, std::vector<int>& scratch);
// The nearest-discs list (c.nearest * kNearestValues values, see SensorConfig::nearest).
void sense_nearest(const SensorConfig& c, const std::vector<Obstacle>& obstacles, const Vec2& root,
                   const Vec2& forward, const Vec2& left, float* out, std::vector<int>& scratch);

}  // namespace mmrl
