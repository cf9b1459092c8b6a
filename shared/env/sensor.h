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
#include <vector>

#include "shared/env/obstacle_hash.h"

namespace mmrl {

struct SensorConfig {
  int cells = 9;
  float cell_size = 0.5f;
  float forward_offset = 1.0f;
  int subsamples = 3;
  // s: predicted occupancy planes. The look-ahead planner needs ~2 s of foresight (and fails when it
  // assumes the obstacles stand still), so the policy is shown where the discs will be.
  std::vector<float> lookahead = {0.5f, 1.0f, 1.5f};
  int planes() const { return 1 + static_cast<int>(lookahead.size()); }  // now, then each lookahead
  int size() const { return cells * cells * planes(); }
};

void validate(const SensorConfig& c);  // throws std::invalid_argument with the reason

// Local cell-centre offset (x, z) of cell (row, col).
Vec2 sensor_cell_center(const SensorConfig& c, int row, int col);

// Fills out[cells * cells] (one occupancy plane) for a character at world ground position `root`
// (x, z) whose local +Z points along world `forward` (unit, x z) and local +X along world `left`.
// `scratch` avoids an allocation per call.
void sense_occupancy(const SensorConfig& c, const ObstacleHash& hash, const Vec2& root, const Vec2& forward,
                     const Vec2& left, float* out, std::vector<int>& scratch);

}  // namespace mmrl
